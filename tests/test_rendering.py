"""How the agent puts things into words: variables named from the data as a text is made
(?arg1 is e1 in the paper's rules, arg1 in a TCN), articles and plurals (from inflect)."""

from __future__ import annotations

import subprocess
import sys

import pytest

from teachable.language import messages
from teachable.language.grounding import Concept, Grounded, Unseen, ground_noun_phrase
from teachable.language.parser import parse_noun_phrase
from teachable.tasks.describe import describe, subgoal_line, subgoal_text
from teachable.tasks.rules import (
    PolicyRule,
    ProposalRule,
    goal_text,
    paper_name,
    policy_text,
    precondition_text,
    proposal_text,
    tcn_name,
)
from teachable.tasks.tcn import TCN, Slot, Subgoal
from teachable.web.views import graph
from teachable.world.atoms import Literal, atom
from teachable.world.calls import Arg, TaskCall
from teachable.world.entities import Entity

# -- variables named from the data ----------------------------------------------------------


def lit(pred: str, *args: str, positive: bool = True) -> Literal:
    return Literal(atom(pred, *args), positive)


def call(name: str, *args: str | Arg) -> TaskCall:
    return TaskCall(name, tuple(a if isinstance(a, Arg) else Arg("", a) for a in args))


ASK = call("say", Arg("", "Is ?arg1 the arg2?", "text"))  # a text that looks like slots
PUT = call("put-down", "?arg1", Arg("in", "?arg2"))
GOAL = (lit("in", "?arg1", "?arg2"),)
DISCARD = TCN(
    name="discard",
    domain="office",
    slots=(Slot("?arg1"), Slot("?arg2", explicit=False, description=("garbage",))),
    goal=GOAL,
    subgoals=(
        Subgoal(perform=ASK),
        Subgoal(perform=call("pick-up", "?arg1"), expect=(lit("grabbed", "?arg1"),)),
        Subgoal(atoms=GOAL),
    ),
    subtasks=(ASK, call("pick-up", "?arg1"), PUT),
    preconditions=(lit("visible", "?arg1"), lit("closed", "?arg2", positive=False)),
)


@pytest.mark.parametrize(
    ("var", "paper", "tcn"),
    [("?arg1", "e1", "arg1"), ("?arg12", "e12", "arg12"), ("?x2", "x2", "x2"), ("?o", "?o", "?o")],
)
def test_the_namings_of_a_variable(var: str, paper: str, tcn: str) -> None:
    assert (paper_name(var), tcn_name(var)) == (paper, tcn)


def test_a_naming_names_the_variables_term_by_term_and_nothing_else() -> None:
    assert lit("on", "?x1", "?arg1").readable(paper_name) == "on(x1, e1)"
    assert lit("closed", "?arg2", positive=False).readable(tcn_name) == "not closed(arg2)"
    assert lit("near", "self", "?arg2").readable() == "near(self, ?arg2)"
    assert PUT.readable(paper_name) == "put-down(e1, in: e2)"
    assert str(PUT) == PUT.readable() == "put-down(?arg1, in: ?arg2)"
    assert ASK.readable(paper_name) == "say('Is ?arg1 the arg2?')"
    text_slot = call("announce", Arg("", "?arg1", "text"))
    assert text_slot.readable(tcn_name) == "announce(arg1)"
    assert str(text_slot) == "announce(?arg1)"


def test_a_subgoal_text_is_its_key_with_the_variables_named() -> None:
    mixed = Subgoal(atoms=(lit("in", "apple", "?arg1"), lit("in", "?arg1", "box")))
    for sg in (*DISCARD.subgoals, mixed):
        assert subgoal_text(sg) == sg.key()
    # in the key's order ("?arg1" before "apple"), not the order of the named texts
    assert subgoal_text(mixed, tcn_name) == "in(arg1, box) and in(apple, arg1)"
    assert subgoal_line(DISCARD.subgoals[1]) == "perform pick-up(arg1) (done once grabbed(arg1))"


def test_the_rules_name_the_slots_and_describe_only_the_implicit_ones_they_use() -> None:
    under_pick_up = PolicyRule(
        task=DISCARD.key,
        subgoal="perform pick-up(?arg1)",
        conditions=(lit("on", "?x1", "?arg1"), lit("block", "?x1")),
        action=call("pick-up", "?x1"),
        distance=1,
        procedural_subgoal=True,
    )
    assert policy_text(under_pick_up, DISCARD) == (
        "if task=discard(e1) and subgoal=pick-up(e1) and block(x1) and on(x1, e1) "
        "then do pick-up(x1)"
    )
    put = PolicyRule(DISCARD.key, "in(?arg1, ?arg2)", (lit("grabbed", "?arg1"),), PUT, 0)
    assert policy_text(put, DISCARD) == (
        "if task=discard(e1) and garbage(e2) and grabbed(e1) then do put-down(e1, in: e2)"
    )
    propose = ProposalRule(DISCARD.key, (lit("visible", "?arg1"),), call("pick-up", "?arg1"))
    assert proposal_text(propose, DISCARD) == (
        "if task=discard(e1) and visible(e1) then propose pick-up(e1)"
    )
    assert goal_text(DISCARD) == "if task=discard(e1) and garbage(e2) then goal=in(e1, e2)"
    assert precondition_text(DISCARD) == (
        "if garbage(e2) and not closed(e2) and visible(e1) then propose discard(e1)"
    )


def test_describe_names_the_slots_and_leaves_texts_alone() -> None:
    text = describe(DISCARD, [], [], DISCARD.key)
    assert text.splitlines()[:9] == [
        "task discard(arg1)",
        "  slots:",
        "    arg1: entity (explicit)",
        "    arg2: implicit, described by garbage(arg2)",
        "  goal: in(arg1, arg2)",
        "  subgoals:",
        "    1. perform say('Is ?arg1 the arg2?')",
        "    2. perform pick-up(arg1) (done once grabbed(arg1))",
        "    3. in(arg1, arg2)",
    ]
    assert "  subtasks: say('Is ?arg1 the arg2?'), pick-up(arg1), put-down(arg1, in: arg2)" in (
        text.splitlines()
    )


def test_the_graph_finds_the_slots_of_a_node_in_its_data_not_its_label() -> None:
    g = graph(DISCARD, [])
    assert [(s.label, s.slots) for s in g.subgoals] == [
        ("say('Is ?arg1 the arg2?')", []),
        ("pick-up(arg1)", ["arg1"]),
        ("in(arg1, arg2)", ["arg1", "arg2"]),
    ]
    assert [(s.label, s.slots) for s in g.subtasks] == [
        ("say('Is ?arg1 the arg2?')", []),
        ("pick-up(arg1)", ["arg1"]),
        ("put-down(arg1, in: arg2)", ["arg1", "arg2"]),
    ]
    assert (g.task, g.goal, [s.var for s in g.slots]) == (
        "discard(arg1)",
        "in(arg1, arg2)",
        ["arg1", "arg2"],
    )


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


def test_one_of_a_unit_is_said_in_the_singular() -> None:
    from teachable import Agent

    events = Agent().tell("Drive forward 1 meter.")
    assert [e.text for e in events if e.type == "action"] == ["I drive forward 1 meter."]
