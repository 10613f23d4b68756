"""How the agent puts things into words: articles and plurals (from inflect)."""

from __future__ import annotations

import subprocess
import sys

import pytest

from teachable.language import messages
from teachable.language.grounding import Concept, Grounded, Unseen, ground_noun_phrase
from teachable.language.parser import parse_noun_phrase
from teachable.world.entities import Entity

# -- articles and plurals -------------------------------------------------------------------


@pytest.mark.parametrize(
    ("words", "expected"),
    [
        (["hour"], "an hour"),
        (["unicorn"], "a unicorn"),
        (["user"], "a user"),
        (["apple"], "an apple"),
        (["red", "box"], "a red box"),
        (["orange", "box"], "an orange box"),
    ],
)
def test_the_indefinite_article_is_by_sound(words: list[str], expected: str) -> None:
    assert messages.indefinite(words) == expected


KITCHEN = {
    e.id: e
    for e in (
        Entity("knife", "object", names=("knife",), properties=("sharp",)),
        Entity("red-box", "object", names=("box",), properties=("red",)),
        Entity("red-block", "object", names=("block",), properties=("red",)),
        Entity("kitchen", "location", names=("kitchen",)),
    )
}


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("the knives", Concept("knives")),
        ("the sharp knives", Concept("sharp-knives")),
        ("the boxes", Concept("boxes")),
        ("the blocks", Concept("blocks")),
        ("the red blocks", Concept("red-blocks")),
        ("the unicorns", None),  # nothing of that kind here: "I don't see ..."
        ("the knife", Grounded("knife")),
    ],
)
def test_a_plural_of_a_known_kind_grounds_as_a_concept(text: str, expected: object) -> None:
    np = parse_noun_phrase(text)
    got = ground_noun_phrase(np, KITCHEN, set(KITCHEN), {"knife", "box", "block"})
    assert got == (expected if expected is not None else Unseen(np))


def test_inflect_is_imported_only_when_an_article_or_plural_is_needed() -> None:
    """Starting the agent and a dialog that needs no article leave inflect unimported."""
    code = (
        "import sys\n"
        "from teachable import Agent\n"
        "agent = Agent()\n"
        "agent.tell('Discard the soda.')\n"
        "print('inflect' in sys.modules)\n"
        "agent.tell('Pick up the unicorn.')\n"
        "print('inflect' in sys.modules)\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=300, check=True
    )
    assert done.stdout.split() == ["False", "True"]
