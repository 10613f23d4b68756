"""The LALR parser kept in the cache folder: loaded when it holds this grammar, built again
when the grammar changed, the file is damaged, or the folder cannot be written."""

from __future__ import annotations

import marshal
from pathlib import Path
from typing import Any

import pytest

from teachable.language import compiled, parser, wordlists

GRAMMAR = """
start: WORD+
%import common.WORD
%import common.WS
%ignore WS
"""


@pytest.fixture
def folder(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("TEACHABLE_CACHE", str(tmp_path / "cache"))
    return tmp_path / "cache"


def test_a_parser_is_kept_and_loaded_back(folder: Path) -> None:
    first = compiled.lalr_parser(GRAMMAR)
    kept = list(folder.glob("parser-*.lalr"))
    assert len(kept) == 1
    again = compiled.lalr_parser(GRAMMAR)
    assert again is not first
    assert again.parse("pick up") == first.parse("pick up")
    assert list(folder.iterdir()) == kept  # no temporary file left


def test_a_changed_grammar_gets_its_own_parser(folder: Path) -> None:
    compiled.lalr_parser(GRAMMAR)
    changed = GRAMMAR.replace("WORD+", "WORD+ NUMBER?") + "%import common.NUMBER\n"
    parsed = compiled.lalr_parser(changed).parse("drive 3")
    assert len(list(folder.glob("parser-*.lalr"))) == 2
    assert [str(t) for t in parsed.children] == ["drive", "3"]


def test_a_damaged_file_is_built_again_and_replaced(folder: Path) -> None:
    compiled.lalr_parser(GRAMMAR)
    [kept] = folder.glob("parser-*.lalr")
    kept.write_bytes(b"not a parser")
    assert compiled.lalr_parser(GRAMMAR).parse("a b").children
    assert kept.read_bytes() != b"not a parser"


def test_a_folder_that_cannot_be_written_only_costs_the_build(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    blocked = tmp_path / "file"
    blocked.write_text("", encoding="utf-8")
    monkeypatch.setenv("TEACHABLE_CACHE", str(blocked / "cache"))
    assert compiled.lalr_parser(GRAMMAR).parse("a").children
    monkeypatch.setenv("TEACHABLE_CACHE", "")
    assert compiled.cache_folder() is None
    assert compiled.lalr_parser(GRAMMAR).parse("a").children


SENTENCES = (
    "Pick up the soda.",
    "The goal is that the soda is in the garbage.",
    "Could you grab the stapler, please?",
    "Whenever you see David, say hello.",
    "At 8:15, go to the kitchen.",
    'Remember "blue" as the color.',
    "PICK UP THE SODA.",  # keywords in capitals
    "pick up the café",  # a word that is not ASCII
    "Go tſ the kitchen.",  # a long s, which a regular expression's IGNORECASE folds to s
    "",
    "x",
    "Put the soda in.",
    "Pick up the soda. Then go.",
)


def _outcome(parser: object, text: str, start: str) -> object:
    from lark.exceptions import UnexpectedInput

    try:
        return parser.parse(text, start=start)  # type: ignore[attr-defined]
    except UnexpectedInput as error:
        return (type(error).__name__, error.column, getattr(error, "token", None))


def test_the_sentence_parser_loaded_from_the_cache_reads_the_same(folder: Path) -> None:
    """The states and lexers made on demand give lark's answers, failures included, in any
    order of sentences (an error must leave nothing half made behind)."""
    grammar = (Path(parser.__file__).parent / "grammar.lark").read_text(encoding="utf-8")
    options = {"lexer": "contextual", "start": ["sentence", "statement", "noun_phrase", "fact"]}
    built = compiled.lalr_parser(grammar, maybe_placeholders=True, **options)
    loaded = compiled.lalr_parser(grammar, maybe_placeholders=True, **options)
    assert type(loaded.parser.parser).__name__ == "TableOnDemand"
    for text in (*SENTENCES, *reversed(SENTENCES)):
        for start in options["start"]:
            assert _outcome(loaded, text, start) == _outcome(built, text, start), (text, start)


def _fields(obj: Any) -> Any:
    """An object of lark's as its class and every attribute, nested objects included."""
    if isinstance(obj, list | tuple):
        return [_fields(x) for x in obj]
    names = [*getattr(type(obj), "__slots__", ()), *getattr(obj, "__dict__", {})]
    if not names:
        return obj
    return type(obj).__name__, {n: _fields(getattr(obj, n)) for n in names if hasattr(obj, n)}


def test_the_memo_kept_as_shared_nodes_is_lark_s_own() -> None:
    """The terminals and rules decoded from the packed table are those lark decodes from its
    own form, field by field; the grammar's many repeated symbols are written once."""
    from lark import Lark
    from lark.grammar import Rule
    from lark.lexer import TerminalDef
    from lark.utils import SerializeMemoizer

    grammar = (Path(parser.__file__).parent / "grammar.lark").read_text(encoding="utf-8")
    built = Lark(grammar, parser="lalr", start=["sentence", "noun_phrase"], maybe_placeholders=True)
    _, memo = built.memo_serialize([TerminalDef, Rule])
    packed = compiled._packed(memo)
    assert "nodes" in packed and len(marshal.dumps(packed)) < len(marshal.dumps(memo)) / 2
    lark_s = SerializeMemoizer.deserialize(memo, {"Rule": Rule, "TerminalDef": TerminalDef}, {})
    ours = compiled._unpacked(marshal.loads(marshal.dumps(packed)))
    assert ours.keys() == lark_s.keys()
    assert all(_fields(ours[k]) == _fields(lark_s[k]) for k in lark_s)


def test_a_memo_that_does_not_pack_is_kept_as_lark_wrote_it() -> None:
    memo = {0: {"name": "A", "pattern": {"@": 3}, "priority": 0, "__type__": "TerminalDef"}}
    assert compiled._packed(memo) is memo


def test_which_keywords_a_word_terminal_swallows_is_kept_with_the_parser(folder: Path) -> None:
    """The kept parser brings, for every regex and string terminal, whether the expression
    matches the whole string, as the lexer would find it a pair at a time."""
    import re

    from lark.lexer import PatternRE, PatternStr

    grammar = (Path(parser.__file__).parent / "grammar.lark").read_text(encoding="utf-8")
    options = {"lexer": "contextual", "start": ["sentence", "noun_phrase"]}
    compiled.lalr_parser(grammar, maybe_placeholders=True, **options)  # built and kept
    loaded = compiled.lalr_parser(grammar, maybe_placeholders=True, **options)
    terminals = loaded.terminals
    regexes = [t for t in terminals if isinstance(t.pattern, PatternRE)]
    strings = [t for t in terminals if isinstance(t.pattern, PatternStr)]
    kept = loaded.parser.lexer.swallows  # type: ignore[attr-defined]
    assert len(kept) == len(regexes) * len(strings) and any(kept.values())
    for r in regexes:
        for s in strings:
            m = re.match(r.pattern.to_regexp(), s.pattern.value)
            assert kept[r.name, s.name] == (bool(m) and m.group(0) == s.pattern.value)


def test_a_kept_parser_of_another_format_is_built_again(
    folder: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    compiled.lalr_parser(GRAMMAR)
    monkeypatch.setattr(compiled, "FORMAT", compiled.FORMAT + 1)
    assert compiled.lalr_parser(GRAMMAR).parse("a").children
    assert len(list(folder.glob("parser-*.lalr"))) == 2  # the new format under its own name


# -- word lists kept in the cache folder ------------------------------------------------------


def test_a_word_list_is_kept_and_asked_from_the_file(folder: Path, tmp_path: Path) -> None:
    source = tmp_path / "words.txt"
    source.write_text("x", encoding="utf-8")
    made = wordlists.kept_words("test", source, lambda: ["fetch", "tidy"])
    assert made == frozenset({"fetch", "tidy"})
    kept = wordlists.kept_words("test", source, lambda: pytest.fail("made again"))
    assert isinstance(kept, wordlists.KeptWords)
    assert "tidy" in kept and "mug" not in kept and 5 not in kept and bool(kept)
    [path] = folder.glob("test-*.sqlite")
    path.write_bytes(b"not a database" * 100)  # damaged: made again and replaced
    assert "fetch" in wordlists.kept_words("test", source, lambda: ["fetch"])
    assert "fetch" in wordlists.kept_words("test", source, lambda: pytest.fail("made again"))
    source.write_text("changed", encoding="utf-8")  # a new source gives a new list
    assert "mug" in wordlists.kept_words("test", source, lambda: ["mug"])


def test_english_words_agree_with_wordfreq(folder: Path) -> None:
    from wordfreq import zipf_frequency

    from teachable.language.grounding import ENGLISH_ZIPF, is_english

    for _ in range(2):  # made, then read from the cache folder
        wordlists.english_words.cache_clear()
        is_english.cache_clear()
        for word in ("discard", "Tidy", "MUG", "xyzzyq", "a", "naïve", "e-mail", "don't", "3d"):
            assert is_english(word) == (zipf_frequency(word, "en") >= ENGLISH_ZIPF), word


def test_wordnet_kept_in_the_cache_folder_gives_what_the_file_gives(
    folder: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from teachable.language import thesaurus

    if thesaurus.source() is None:
        pytest.skip("WordNet (Debian's wordnet-base) is not installed")
    new = ["chuck", "toss", "ditch", "take", "move", "fetch", "grab", "carry", "tidy", "drop"]
    known = ["discard", "deliver", "bring", "clean", "pick", "put", "go", "lead"]
    pairs = [(a, b) for a in new for b in known]

    def answers() -> list[bool]:
        thesaurus._senses.cache_clear()
        return [thesaurus.near(a, b) for a, b in pairs]

    monkeypatch.setenv("TEACHABLE_CACHE", "")
    from_file = answers()
    monkeypatch.setenv("TEACHABLE_CACHE", str(folder))
    assert answers() == from_file  # read and kept
    assert len(list(folder.glob("wordnet-*.sqlite"))) == 3
    thesaurus._read.cache_clear()
    assert answers() == from_file  # asked of the kept files, the file not read
    assert thesaurus._read.cache_info().currsize == 0
    assert any(from_file) and not all(from_file)


# -- lark without `regex` ---------------------------------------------------------------------

_BUILT_TABLES = """
import hashlib, sys
from pathlib import Path
if sys.argv[1] == "with":
    import regex, lark  # lark finds `regex`
else:
    import teachable.language  # lark is imported with `regex` hidden
import lark.utils
from lark import Lark
import teachable.language.parser as parser
grammar = (Path(parser.__file__).parent / "grammar.lark").read_text(encoding="utf-8")
built = Lark(grammar, parser="lalr", lexer="contextual", maybe_placeholders=True,
             start=["sentence", "statement", "noun_phrase", "fact"])
terminals = sorted(
    (t.name, type(t.pattern).__name__, t.pattern.value, sorted(t.pattern.flags),
     t.pattern.max_width, t.pattern.min_width, t.priority)
    for t in built.terminals
)
print(lark.utils._has_regex, hashlib.sha256(repr(terminals).encode()).hexdigest())
"""


def test_lark_imported_without_regex_builds_the_same_parser() -> None:
    """Hiding `regex` from lark (language/__init__.py) changes nothing lark builds from
    grammar.lark: `regex` only changes how the widths of the terminals' expressions are
    found (lark's own build orders its states differently in each process, so the terminals
    are what is compared); `regex` is still there for those that import it after."""
    import subprocess
    import sys

    def built(how: str) -> list[str]:
        run = [sys.executable, "-c", _BUILT_TABLES, how]
        return subprocess.run(run, capture_output=True, text=True, check=True).stdout.split()

    with_regex, without = built("with"), built("without")
    assert with_regex[0] == "True" and without[0] == "False"
    assert with_regex[1] == without[1]
    import regex  # noqa: F401  (importable: the hiding is undone)
