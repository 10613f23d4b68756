"""lark's LALR parser and contextual lexer, with each part made the first time it is used.

lark loads a kept parser by decoding all of its states (about 1,400 for grammar.lark) and
making a lexer for each; a sentence needs a few dozen. These subclasses, given to lark
through its `_plugins` option (the hook lark-cython uses), keep lark's parsing and lexing
as they are and only defer the making:

- `TableOnDemand`: the parse table's states stay `marshal` records (as `compiled.py`
  wrote them) until the parser first enters them.
- `LexersOnDemand`: a state's lexer is made when the parser first needs it, shared by the
  states that accept the same terminals, as lark's own contextual lexer shares them.
- `KeywordLexer`: a word that is one of the state's keywords ("the", "to") takes the
  keyword's type through a dict, where lark compiles one regular expression of every
  keyword of the state (about 1.5 ms for each new state). A word or keyword that is not
  ASCII, or flags other than case, go through lark's own expression, so the outcome is
  lark's in every case.
"""

from __future__ import annotations

import marshal
from collections.abc import Collection, Iterator, Mapping
from copy import copy
from typing import Any

from lark.common import LexerConf
from lark.grammar import Rule
from lark.lexer import (
    AbstractBasicLexer,
    BasicLexer,
    CallChain,
    ContextualLexer,
    PatternRE,
    PatternStr,
    Scanner,
    TerminalDef,
    Token,
    UnlessCallback,
)
from lark.parsers.lalr_analysis import IntParseTable, Reduce, Shift
from lark.parsers.lalr_parser import LALR_Parser, _Parser

# -- the parse table --------------------------------------------------------------------------


class StateOnDemand(Mapping[str, tuple[Any, Any]]):
    """One parser state's actions, decoded when first looked into; the decoded dict then
    takes its place in the table, so later lookups are plain dict lookups. Its terminals
    (`keys`) are known without decoding: the contextual lexer asks every state for them."""

    __slots__ = ("_accepts", "_decoded", "_record", "_state", "_table")

    def __init__(self, table: States, state: int, record: bytes, accepts: tuple[str, ...]):
        self._table, self._state, self._record, self._accepts = table, state, record, accepts
        self._decoded: dict[str, tuple[Any, Any]] | None = None

    def decoded(self) -> dict[str, tuple[Any, Any]]:
        if self._decoded is None:
            tokens, memo = self._table.tokens, self._table.memo
            self._decoded = {
                tokens[token]: (Reduce, Rule.deserialize(arg, memo)) if kind == 1 else (Shift, arg)
                for token, (kind, arg) in marshal.loads(self._record).items()
            }
            self._table[self._state] = self._decoded
        return self._decoded

    def __getitem__(self, terminal: str) -> tuple[Any, Any]:
        return self.decoded()[terminal]

    def __iter__(self) -> Iterator[str]:
        return iter(self.decoded())

    def __len__(self) -> int:
        return len(self._accepts)

    def keys(self) -> Any:
        return self._accepts


class States(dict[int, Any]):
    """The parse table's states: each a `StateOnDemand` until it is first used."""

    def __init__(self, data: dict[str, Any], memo: dict[int, Any]) -> None:
        super().__init__()
        self.tokens: list[str] = data["tokens"]
        self.memo = memo
        accepts = data["accepts"]
        for state, record in data["states"].items():
            self[state] = StateOnDemand(self, state, record, accepts[state])


class TableOnDemand(LALR_Parser):
    """lark's LALR parser over a table whose states are decoded when first used."""

    @classmethod
    def deserialize(  # type: ignore[override]
        cls, data: dict[str, Any], memo: dict[int, Any], callbacks: Any, debug: bool = False
    ) -> TableOnDemand:
        inst = cls.__new__(cls)
        states = States(data, memo)
        table = IntParseTable(states, data["start_states"], data["end_states"])  # type: ignore[no-untyped-call]
        inst._parse_table = table  # type: ignore[assignment]
        inst.parser = _Parser(inst._parse_table, callbacks, debug)
        return inst


# -- the lexers -------------------------------------------------------------------------------


class Keywords:
    """What lark's UnlessCallback does for a regex terminal (WORD) that also matches some
    string terminals (the keywords): a token whose whole text is a keyword takes the first
    such keyword's type. Looked up by lower-cased text for ASCII words; any other word asks
    lark's own scanner of the keywords, made only then."""

    def __init__(self, keywords: list[TerminalDef], g_regex_flags: int, re_: Any) -> None:
        self.keywords, self.g_regex_flags, self.re_ = keywords, g_regex_flags, re_
        self.by_text: dict[str, list[tuple[str, str | None]]] = {}
        for terminal in keywords:
            value, flags = terminal.pattern.value, set(terminal.pattern.flags)
            exact = None if flags == {"i"} else value  # None: any case
            self.by_text.setdefault(value.lower(), []).append((terminal.name, exact))
        self._scanner: Any = None

    @staticmethod
    def fits(keywords: list[TerminalDef], g_regex_flags: int) -> bool:
        """Whether a dict gives the same answers as the regular expression."""
        return not g_regex_flags and all(
            t.pattern.value.isascii() and set(t.pattern.flags) <= {"i"} for t in keywords
        )

    def __call__(self, token: Token) -> Token:
        text = token.value
        if not text.isascii():
            if self._scanner is None:
                self._scanner = UnlessCallback(
                    _scanner(self.keywords, self.g_regex_flags, self.re_, use_bytes=False)
                )
            return self._scanner(token)  # type: ignore[no-any-return]
        for name, exact in self.by_text.get(text.lower(), ()):
            if exact is None or exact == text:
                token.type = name
                break
        return token


class KeywordLexer(BasicLexer):
    """lark's BasicLexer, with `Keywords` where lark would compile the state's keywords
    into one expression, and which string terminals a regex terminal swallows asked once
    per pair for the whole grammar (`swallows`, shared by all the lexers of a parser)."""

    swallows: dict[tuple[str, str], bool]

    def _build_scanner(self) -> Scanner:
        terminals, self.callback = self._unless(list(self.terminals))
        for type_, f in self.user_callbacks.items():  # as lark's own `_build_scanner`
            if type_ in self.callback:
                chain = CallChain(self.callback[type_], f, _typed(type_))  # type: ignore[no-untyped-call]
                self.callback[type_] = chain
            else:
                self.callback[type_] = f
        return _scanner(terminals, self.g_regex_flags, self.re, self.use_bytes)

    def _unless(self, terminals: list[TerminalDef]) -> tuple[list[TerminalDef], dict[str, Any]]:
        """lark's `_create_unless`, with its answers kept and `Keywords` for its scanner."""
        regexes = [t for t in terminals if isinstance(t.pattern, PatternRE)]
        strings = [t for t in terminals if isinstance(t.pattern, PatternStr)]
        embedded: set[str] = set()
        callback: dict[str, Any] = {}
        for retok in regexes:
            unless = []
            for strtok in strings:
                if strtok.priority != retok.priority or not self._swallows(retok, strtok):
                    continue
                unless.append(strtok)
                if frozenset(strtok.pattern.flags) <= frozenset(retok.pattern.flags):
                    embedded.add(strtok.name)
            if unless:
                if Keywords.fits(unless, self.g_regex_flags) and not self.use_bytes:
                    callback[retok.name] = Keywords(unless, self.g_regex_flags, self.re)
                else:
                    scanner = _scanner(unless, self.g_regex_flags, self.re, self.use_bytes)
                    callback[retok.name] = UnlessCallback(scanner)
        return [t for t in terminals if t.name not in embedded], callback

    def _swallows(self, retok: TerminalDef, strtok: TerminalDef) -> bool:
        key = (retok.name, strtok.name)
        known = self.swallows.get(key)
        if known is None:
            s = strtok.pattern.value
            m = self.re.match(retok.pattern.to_regexp(), s, self.g_regex_flags)
            known = self.swallows[key] = bool(m) and m.group(0) == s
        return known


def swallowed(
    terminals: Collection[TerminalDef], flags: int, re_: Any
) -> dict[tuple[str, str], bool]:
    """For each regex terminal and string terminal, whether the expression matches the whole
    string: what `KeywordLexer._swallows` asks a pair at a time (about 1 ms of the first
    sentence of a process), all at once, for the kept parser to write beside its tables."""
    strings = [t for t in terminals if isinstance(t.pattern, PatternStr)]
    out: dict[tuple[str, str], bool] = {}
    for retok in terminals:
        if isinstance(retok.pattern, PatternRE):
            pattern = re_.compile(retok.pattern.to_regexp(), flags)
            for strtok in strings:
                m = pattern.match(strtok.pattern.value)
                out[retok.name, strtok.name] = bool(m) and m.group(0) == strtok.pattern.value
    return out


def _scanner(terminals: list[TerminalDef], flags: int, re_: Any, use_bytes: bool) -> Scanner:
    return Scanner(terminals, flags, re_, use_bytes)  # type: ignore[no-untyped-call]


def _typed(type_: str) -> Any:
    return lambda t: t.type == type_


class Lexers(dict[int, AbstractBasicLexer]):
    """Each parser state's lexer, made when the parser first reaches the state."""

    def __init__(self, owner: LexersOnDemand) -> None:
        super().__init__()
        self.owner = owner
        self.by_terminals: dict[frozenset[str], AbstractBasicLexer] = {}

    def __missing__(self, state: int) -> AbstractBasicLexer:
        owner = self.owner
        key = frozenset(owner.accepts[state])
        lexer = self.by_terminals.get(key)
        if lexer is None:
            names = set(key) | set(owner.conf.ignore) | set(owner.always_accept)
            lexer = self.by_terminals[key] = owner.lexer_of(names)
        self[state] = lexer
        return lexer


class LexersOnDemand(ContextualLexer):
    """lark's contextual lexer, making each state's lexer only when it is first needed."""

    def __init__(
        self,
        conf: LexerConf,
        states: dict[int, Collection[str]],
        always_accept: Collection[str] = (),
    ) -> None:
        self.conf, self.accepts, self.always_accept = conf, states, always_accept
        self.lexers = Lexers(self)
        self.swallows: dict[tuple[str, str], bool] = {}
        self._root: AbstractBasicLexer | None = None

    def lexer_of(self, names: Collection[str]) -> BasicLexer:
        by_name = self.conf.terminals_by_name
        conf = copy(self.conf)
        conf.terminals = [by_name[n] for n in names if n in by_name]
        conf.skip_validation = True  # checked when the parser was built
        lexer = KeywordLexer(conf)
        lexer.swallows = self.swallows
        return lexer

    @property
    def root_lexer(self) -> AbstractBasicLexer:  # type: ignore[override]
        """The lexer of every terminal, which lark's errors use to name an unexpected word."""
        if self._root is None:
            self._root = self.lexer_of([t.name for t in self.conf.terminals])
        return self._root


PLUGINS = {"LALR_Parser": TableOnDemand, "ContextualLexer": LexersOnDemand}
