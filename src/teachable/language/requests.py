"""What a person wraps around a command: "Could you grab the stapler, please?" is "grab the
stapler". Requests, openers and thanks are taken off both ends, and a few short forms are
written out ("the soda's in the garbage" -> "the soda is in the garbage"), before the
grammar reads the sentence. Quoted texts are never touched.

The phrases are English, kept as data in english.toml beside this file."""

from __future__ import annotations

import functools
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path

_TOKEN = re.compile(
    r"""["“”][^"“”]*["“”]|['‘’](?:[^'‘’]|['‘’](?=\w))*['‘’](?!\w)|\d+(?:\.\d+)?|[\w'’-]+|[^\w\s]"""
)
_QUOTE = tuple("\"“”'‘’")


@dataclass(frozen=True)
class English:
    openers: tuple[tuple[str, ...], ...]  # longest first
    closers: tuple[tuple[str, ...], ...]
    contractions: dict[str, str]
    copula_s: frozenset[str]


@functools.cache
def english() -> English:
    data = tomllib.loads(Path(__file__).with_name("english.toml").read_text(encoding="utf-8"))

    def phrases(key: str) -> tuple[tuple[str, ...], ...]:
        split = {tuple(p.lower().split()) for p in data[key]}
        return tuple(sorted(split, key=lambda p: (-len(p), p)))

    return English(
        openers=phrases("openers"),
        closers=phrases("closers"),
        contractions={k.lower(): v for k, v in data["contractions"].items()},
        copula_s=frozenset(data["copula_s"]["followed_by"]),
    )


def plain_request(text: str) -> str:
    """The sentence without what only makes it polite; the text itself when nothing is
    taken off. Quoted texts stay exactly as they were."""
    tokens = list(_TOKEN.finditer(text))
    words = english()
    first, last = 0, len(tokens)
    end = ""
    while last > first and tokens[last - 1].group(0) in (".", "!", "?"):
        end = end or tokens[last - 1].group(0)
        last -= 1
    changed = True
    while changed:
        changed = False
        for phrase in words.openers:
            if last - first > len(phrase) and _matches(tokens[first : first + len(phrase)], phrase):
                first += len(phrase)
                while first < last and tokens[first].group(0) in (",", ":", "-"):
                    first += 1
                changed = True
                break
        for phrase in words.closers:
            if last - first > len(phrase) and _matches(tokens[last - len(phrase) : last], phrase):
                last -= len(phrase)
                while last > first and tokens[last - 1].group(0) in (",", "-"):
                    last -= 1
                changed = True
                break
    if first >= last:
        return text
    kept = tokens[first:last]
    out: list[str] = []
    for i, m in enumerate(kept):
        if i:
            out.append(text[kept[i - 1].end() : m.start()])
        out.append(_written_out(m.group(0), kept[i + 1].group(0) if i + 1 < len(kept) else ""))
    return "".join(out) + end


def _matches(tokens: list[re.Match[str]], phrase: tuple[str, ...]) -> bool:
    return all(_low(t.group(0)) == w for t, w in zip(tokens, phrase, strict=True))


def _low(token: str) -> str:
    return token.lower().replace("’", "'")


def _written_out(token: str, following: str) -> str:
    if token.startswith(_QUOTE):
        return token
    words = english()
    low = _low(token)
    if low in words.contractions:
        return words.contractions[low]
    if low.endswith("'s") and len(low) > 2 and following.lower() in words.copula_s:
        return token[:-2] + " is"
    return token
