"""Atoms (ground or with variables) and literals. A state is a frozenset of ground atoms.

Variables are strings that start with "?"; the wildcard "_" matches any entity. The readable
forms take an optional naming of the variables (`?arg1` -> `e1`), used term by term."""

from __future__ import annotations

import json
import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from functools import lru_cache

WILDCARD = "_"
_ATOM = re.compile(r"^\s*(not\s+)?([a-z][\w-]*)\s*\(\s*(.*?)\s*\)\s*$", re.IGNORECASE | re.DOTALL)
_PLAIN = re.compile(r"[\w?.'-]+")  # an id, a variable, a word: written as it is
_TERM = re.compile(r'\s*("(?:[^"\\]|\\.)*"|[^,"]*?)\s*(,|$)', re.DOTALL)

State = frozenset["Atom"]
Naming = Callable[[str], str]  # a variable -> how a text names it


@dataclass(frozen=True, order=True, slots=True)
class Atom:
    """A predicate over entities: a property (one argument) or a relation (two)."""

    pred: str
    args: tuple[str, ...]

    def __str__(self) -> str:
        return f"{self.pred}({','.join(map(written, self.args))})"

    def readable(self, naming: Naming | None = None) -> str:
        """`in(soda, garbage)`; with a naming, each variable as it names it."""
        args = self.args if naming is None else (named(a, naming) for a in self.args)
        return f"{self.pred}({', '.join(map(written, args))})"

    def substitute(self, binding: Mapping[str, str]) -> Atom:
        return Atom(self.pred, tuple(binding.get(a, a) for a in self.args))

    def matches(self, ground: Atom) -> bool:
        """Whether this atom (possibly with wildcards) covers the ground atom."""
        return (
            self.pred == ground.pred
            and len(self.args) == len(ground.args)
            and all(a in (WILDCARD, g) for a, g in zip(self.args, ground.args, strict=True))
        )

    @property
    def variables(self) -> tuple[str, ...]:
        return tuple(a for a in self.args if is_variable(a))


@dataclass(frozen=True, order=True, slots=True)
class Literal:
    """An atom that must hold (positive) or must not hold (negative) in a state."""

    atom: Atom
    positive: bool = True

    def __str__(self) -> str:
        return str(self.atom) if self.positive else f"not {self.atom}"

    def readable(self, naming: Naming | None = None) -> str:
        text = self.atom.readable(naming)
        return text if self.positive else f"not {text}"

    def substitute(self, binding: Mapping[str, str]) -> Literal:
        return Literal(self.atom.substitute(binding), self.positive)

    def holds(self, state: State) -> bool:
        present = holds_pattern(self.atom, state)
        return present if self.positive else not present


def is_variable(term: str) -> bool:
    return term.startswith("?")


def written(term: str) -> str:
    """A term as the text forms write it: an id, a variable or a word as it is, and any
    other text (something said: `heard(bethany, "Hello, Bethany.")`) in double quotes, with
    JSON's escapes, so that the text form reads back as the same atom."""
    return term if _PLAIN.fullmatch(term) else json.dumps(term, ensure_ascii=False)


def named(term: str, naming: Naming | None) -> str:
    """A term as a text shows it: a variable as the naming names it, anything else as is."""
    return naming(term) if naming is not None and is_variable(term) else term


def holds_pattern(pattern: Atom, state: State) -> bool:
    """Whether a ground atom, or a pattern with wildcards, is present in the state."""
    if WILDCARD not in pattern.args:
        return pattern in state
    return any(pattern.matches(a) for a in state)


def atom(pred: str, *args: str) -> Atom:
    return Atom(pred, tuple(args))


@lru_cache(maxsize=1 << 16)  # a memory of many tasks reads the same literals many times
def parse_literal(text: str) -> Literal:
    """Read `pred(a, b)` or `not pred(a)`; raises ValueError with the faulty text."""
    m = _ATOM.match(text)
    if not m:
        raise ValueError(f"'{text}' is not of the form pred(a, b) or not pred(a)")
    negated, pred, inner = m.groups()
    if '"' in inner:
        args = _terms(text, inner)
    elif "(" in inner or ")" in inner:
        raise ValueError(f"'{text}' is not of the form pred(a, b) or not pred(a)")
    else:
        args = tuple(a.strip() for a in inner.split(",")) if inner.strip() else ()
    if any(not a for a in args):
        raise ValueError(f"'{text}' has an empty argument")
    return Literal(Atom(pred.lower(), args), positive=not negated)


def _terms(text: str, inner: str) -> tuple[str, ...]:
    """The arguments of an atom's text form where some are quoted texts."""
    out: list[str] = []
    at = 0
    while at < len(inner):
        m = _TERM.match(inner, at)
        if m is None or m.end() == at:
            raise ValueError(f"'{text}' has an argument that is not a word or a quoted text")
        term = m.group(1)
        if term.startswith('"'):
            out.append(json.loads(term))
        elif "(" in term or ")" in term:
            raise ValueError(f"'{text}' is not of the form pred(a, b) or not pred(a)")
        else:
            out.append(term)
        at = m.end()
        if m.group(2) == "," and at == len(inner):
            out.append("")  # a comma at the end: an empty argument
    return tuple(out)


def parse_atom(text: str) -> Atom:
    lit = parse_literal(text)
    if not lit.positive:
        raise ValueError(f"'{text}' is negated where a plain atom is expected")
    return lit.atom


def format_state(state: Iterable[Atom]) -> list[str]:
    """The sorted, space-free form used in transcripts and JSON (`in(soda,garbage)`)."""
    return sorted(str(a) for a in state)
