"""The runner of the paraphrase suite (benchmarks/understanding.py) judges cases as it says:
the canonical sentence itself is understood, a sentence refused is not understood, another
meaning is wrong, and the score counts a wrong meaning twice. The suite's own rate is not
asserted here: it measures the agent, not the runner."""

from __future__ import annotations

import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))

import paraphrases
import understanding
from paraphrases import Case, answers, refuse, same, starts
from understanding import (
    INVALID,
    NOT_UNDERSTOOD,
    UNDERSTOOD,
    WRONG,
    Played,
    Snapshot,
    judge,
    play,
    run_suite,
)


def verdict(case: Case) -> str:
    report = run_suite([case])
    (judged,) = report.judged + report.invalid
    return judged.verdict


# -- with the agent -------------------------------------------------------------------------


def test_the_canonical_sentence_itself_is_understood() -> None:
    assert verdict(same(1, "Pick up the soda.", "Pick up the soda.")) == UNDERSTOOD
    ctx, goal = paraphrases.G_SODA
    assert verdict(same(2, goal, goal, ctx)) == UNDERSTOOD
    tour = same(3, ("Go to the main office.", "You are done."), ("Go to the main office.",
                "You are done."), "Lead a tour.")  # fmt: skip
    assert verdict(tour) == UNDERSTOOD


def test_a_nonsense_sentence_is_not_understood() -> None:
    assert verdict(same(1, "The the the.", "Pick up the soda.")) == NOT_UNDERSTOOD
    # inside a task, where the agent asks its question again
    ctx, goal = paraphrases.G_SODA
    assert verdict(same(2, "The the the.", goal, ctx)) == NOT_UNDERSTOOD


def test_a_sentence_that_does_something_else_is_wrong() -> None:
    assert verdict(same(1, "Pick up the mug.", "Pick up the soda.")) == WRONG
    # a task started under another name is wrong, not a refusal
    assert verdict(same(9, "Fetch the stapler.", "Lead a tour.")) == WRONG
    # the same actions, but a task left started
    assert verdict(same(1, "Pick up the soda.", "Discard the soda.")) == WRONG


def test_after_a_refusal_the_rest_is_not_told() -> None:
    case = same(3, ("The the the.", "Pick up the soda."), "Pick up the soda.")
    (judged,) = run_suite([case]).judged
    assert judged.verdict == NOT_UNDERSTOOD
    assert "1 line(s) after the refusal not told" in judged.happened


def test_a_confirmation_is_told_only_when_a_yes_no_question_is_asked() -> None:
    p = play("office", (), ("Pick up the soda.",), confirm="Yes.")
    assert p.actions == (("pick-up", ("soda",)),)
    assert [kind for kind, _ in p.replies] == ["action"]  # "Yes." was never said
    assert understanding._yes_no(("question", "I don't know how to chuck. Do you mean discard?"))
    assert not understanding._yes_no(("question", "What do I do next?"))
    assert not understanding._yes_no(("question", "Which one do you mean: the red or the blue?"))


def test_refused_and_starts_cases() -> None:
    assert verdict(refuse(9, "The the the.")) == UNDERSTOOD
    assert verdict(refuse(9, "Pick up the soda.")) == WRONG
    assert verdict(starts(6, "Fetch the stapler.", "fetch", "stapler")) == UNDERSTOOD
    assert verdict(starts(6, "Fetch the stapler.", "fetch", "mug")) == WRONG
    assert verdict(starts(6, "The the the.", "fetch")) == NOT_UNDERSTOOD


def test_a_case_whose_canonical_wording_fails_is_invalid_and_not_counted() -> None:
    report = run_suite([same(1, "Pick up the soda.", "Pick up the spoon.")])
    assert [j.verdict for j in report.invalid] == [INVALID]
    assert report.overall.cases == 0
    assert understanding.check_cases([same(1, "x", "Pick up the spoon.")])
    assert understanding.check_cases([refuse(9, "x", "Pick up the spoon.")])
    assert understanding.check_cases([same(1, "x", "Pick up the soda.")]) == []


def test_the_report_counts_per_class_and_scores_wrong_twice() -> None:
    cases = [
        same(1, "Pick up the soda.", "Pick up the soda."),
        same(1, "Pick up the mug.", "Pick up the soda."),
        same(1, "The the the.", "Pick up the soda."),
        same(5, "Pick up the soda.", "Pick up the soda.", world="office"),
        same(4, "Pick up the green block.", "Pick up the green block.", world="tabletop"),
    ]
    report = run_suite(cases)
    first = report.classes[0]
    assert (first.cls, first.cases, first.understood, first.not_understood, first.wrong) == (
        1, 3, 1, 1, 1)  # fmt: skip
    assert first.score == 0.0
    assert [r.cls for r in report.classes] == [1, 4, 5]
    assert [(r.label, r.cases) for r in report.worlds] == [("office", 4), ("tabletop", 1)]
    assert report.overall.score == pytest.approx((3 - 1) / 5)
    assert [j.case.said for j in report.failures] == [("Pick up the mug.",), ("The the the.",)]
    data = report.to_json()
    assert data["overall"]["cases"] == 5 and data["classes"][0]["class"] == 1
    assert {f["verdict"] for f in data["failures"]} == {WRONG, NOT_UNDERSTOOD}
    table = understanding.markdown(report, failures=True)
    assert "| 1 requests and politeness | 3 | 1 | 1 | 1 | 0% |" in table
    assert "Pick up the mug." in table


def test_the_command_line_prints_a_table(capsys: pytest.CaptureFixture[str]) -> None:
    assert understanding.main(["--class", "8", "--world", "tabletop", "--failures"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("| class | cases | understood | not understood | wrong | score |")
    assert "8 prerequisites of a command" in out and "tabletop" in out


# -- the judgement alone, on made-up runs ---------------------------------------------------

START = Snapshot(False, (), (), frozenset({"at(self,kitchen)"}))


def made(replies: tuple[tuple[str, str], ...] = (), **after: Any) -> Played:
    snap = replace(START, **after)
    actions = tuple((t, ()) for kind, t in replies if kind == "action")
    return Played((), START, snap, actions, replies)


def test_an_answer_is_understood_only_when_it_matches_and_nothing_changed() -> None:
    case = answers("Where is the soda?", r"kitchen", unlike=(r"garbage",))
    assert judge(case, made((("message", "The soda is in the kitchen."),))).verdict == UNDERSTOOD
    assert judge(case, made((("message", "It is in the garbage kitchen."),))).verdict == WRONG
    assert judge(case, made((("message", "I have not seen it."),))).verdict == WRONG
    refused = made((("error", "I don't understand 'Where is the soda?' ... kitchen"),))
    assert judge(case, refused).verdict == NOT_UNDERSTOOD
    assert judge(case, made((("message", "I can't answer that yet."),))).verdict == NOT_UNDERSTOOD
    started = made((("question", "What is the goal?"),), waiting=True,
                   stack=(("where", "where(entity)", "where(soda)"),))  # fmt: skip
    assert judge(case, started).verdict == WRONG
    moved = made((("message", "kitchen"),), state=frozenset({"at(self,hallway)"}))
    assert judge(case, moved).verdict == WRONG


def test_a_crash_is_never_understood() -> None:
    case = refuse(9, "x")
    crashed = Played((), START, START, (), (("error", "boom"),), crashed="RuntimeError: boom")
    assert judge(case, crashed).verdict == WRONG


def test_the_suite_is_well_formed() -> None:
    cases = paraphrases.CASES
    assert len(cases) >= 330
    assert {c.cls for c in cases} == set(paraphrases.CLASSES)
    assert sum(c.world == "tabletop" for c in cases) >= 40
    # the held-out everyday wordings (benchmarks/everyday.py) are in the suite, in their classes
    held_out = paraphrases.EVERYDAY  # appended by paraphrases.py (imported through it)
    assert [c for c in cases if 10 <= c.cls <= 23] == held_out and len(held_out) >= 120
    assert {c.cls for c in held_out} == set(range(10, 24))
    # and their second part (benchmarks/everyday2.py), after them
    second = paraphrases.EVERYDAY2
    assert [c for c in cases if c.cls >= 24] == second and len(second) >= 150
    assert {c.cls for c in second} == set(range(24, 38))
    assert cases[-len(second) :] == second
    assert len({(c.world, c.context, c.said) for c in cases}) == len(cases), "duplicates"
    with pytest.raises(ValueError):
        Case(1, "office", (), ("x",))  # no expected meaning
    with pytest.raises(ValueError):
        Case(1, "office", (), ("x",), canonical=("y",), refused=True)


def test_every_context_and_canonical_wording_of_the_suite_works() -> None:
    """The cases themselves are sound: each context and canonical wording runs without an
    error and does something (the paraphrases are not told)."""
    assert understanding.check_cases() == []
