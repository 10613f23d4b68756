"""How much of the English a person types the agent understands (issue 10): every case of the
paraphrase suite (benchmarks/paraphrases.py) told to a fresh agent, its outcome compared with
the meaning it must get.

    python benchmarks/understanding.py [--failures] [--class N] [--world W]

prints a Markdown table per class, per world and overall and, with --failures, each case that
was not understood or was understood wrongly.

A case is **understood** when the paraphrase has the canonical wording's outcome (the
primitive actions done, whether the agent ends waiting and the question it waits with, its
task stack, the learned tasks with their goals and subgoals, the world's true state), or, for
a question, when the answer matches and nothing changed; **not understood** when the agent
said it did not understand, or asked, and did nothing else (no action, no task started or
learned, the world as it was); **wrong** otherwise: a different outcome that is not a clear
refusal. The score is (understood - wrong) / cases: a wrong meaning counts double against the
rate of understanding."""

from __future__ import annotations

import argparse
import re
import sys
import time
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))

import paraphrases
from paraphrases import CLASSES, Case

from teachable import Agent

UNDERSTOOD = "understood"
NOT_UNDERSTOOD = "not understood"
WRONG = "wrong"
INVALID = "invalid"  # the case itself is broken: its context or canonical wording fails

# What an agent says when it did not understand or cannot answer (whatever the event type).
REFUSAL = re.compile(
    r"(?i)\b(do not|don't|didn't|did not|can't|cannot|could not|couldn't)\s+"
    r"(understand|follow|parse|answer)\b|did you mean|\brephrase|\breword"
    r"|not sure what you mean|\bwhat do you mean\b"
)

Action = tuple[str, tuple[str, ...]]
Learned = tuple[str, str, tuple[str, ...]]  # key, goal, subgoals
Running = tuple[str, str, str]  # task name, TCN key, call


@dataclass(frozen=True)
class Snapshot:
    """What the public API shows of an agent at one moment."""

    waiting: bool
    stack: tuple[Running, ...]
    learned: tuple[Learned, ...]
    state: frozenset[str]


@dataclass(frozen=True)
class Played:
    """Lines told to a fresh agent after a context: what it did while hearing them."""

    context_problems: tuple[str, ...]  # errors or a crash while hearing the context
    before: Snapshot  # after the context
    after: Snapshot
    actions: tuple[Action, ...]
    replies: tuple[tuple[str, str], ...]  # (type, text) of every event not the instructor's
    crashed: str = ""
    untold: int = 0  # lines not told after a refusal

    @property
    def question(self) -> str | None:
        """The question the agent is left waiting with, if it waits."""
        if not self.after.waiting:
            return None
        asked = [text for kind, text in self.replies if kind == "question"]
        return asked[-1] if asked else None

    @property
    def changed(self) -> bool:
        return bool(self.actions) or not _same(self.before, self.after)

    @property
    def refused(self) -> bool:
        """It said it did not understand (an error, or words to that effect) or asked."""
        return any(
            kind in ("error", "question") or REFUSAL.search(text) for kind, text in self.replies
        )

    def outcome(self, any_order: bool = False) -> tuple[Any, ...]:
        actions: Any = tuple(sorted(self.actions)) if any_order else self.actions
        a = self.after
        return (actions, a.waiting, self.question, a.stack, a.learned, a.state)


def _goal(goal: Iterable[object] | None) -> str:
    return "-" if goal is None else " and ".join(str(lit) for lit in goal)


def _snapshot(agent: Agent) -> Snapshot:
    stack: list[Running] = []
    for run in getattr(agent, "stack", ()):
        tcn = getattr(run, "tcn", None)
        stack.append(
            (
                str(getattr(tcn, "name", "")),
                str(getattr(tcn, "key", "")),
                str(getattr(run, "call", "")),
            )
        )
    learned = sorted(
        (t.key, _goal(t.goal), tuple(sg.key() for sg in t.subgoals)) for t in agent.learned_tasks()
    )
    return Snapshot(
        bool(agent.waiting), tuple(stack), tuple(learned), frozenset(str(a) for a in agent.state)
    )


# A yes/no question: its last sentence opens with an auxiliary ("Do you mean discard?").
YES_NO = re.compile(
    r"(?i)(?:^|[.!?:]\s+)(do|does|did|is|are|was|were|should|shall|can|could|would|will|may"
    r"|have|has|shall)\b[^.!?]*\?\s*$"
)


def _yes_no(reply: tuple[str, str]) -> bool:
    kind, text = reply
    return kind == "question" and YES_NO.search(text) is not None


def _refusal(events: Sequence[tuple[str, str]], pending: str | None) -> bool:
    """Whether one line's replies are a refusal that a person would not follow up: an error
    or words of not understanding, with no new question (a question of its own, such as "Do
    you mean discard?", is answered by the next line)."""
    said_no = any(kind == "error" or REFUSAL.search(text) for kind, text in events)
    asked = [text for kind, text in events if kind == "question"]
    return said_no and (not asked or asked[-1] == pending)


def play(
    world: str, context: Sequence[str], lines: Sequence[str], confirm: str | None = None
) -> Played:
    """Tell `context`, then `lines`, to a fresh agent with an in-memory memory, then
    `confirm` if the agent ends asking a yes/no question. After a line that changed nothing
    and was refused, the rest is not told: a person would reword it rather than go on as if
    it had been understood."""
    agent = Agent(world=world, memory=":memory:")
    problems: list[str] = []
    pending: str | None = None
    try:
        for line in context:
            for e in agent.tell(line):
                if e.type == "error":
                    problems.append(f"{line!r}: {e.text}")
                elif e.type == "question":
                    pending = e.text
    except Exception as exc:  # a crash in the context makes the case invalid
        problems.append(f"{type(exc).__name__}: {exc}")
    pending = pending if agent.waiting else None
    before = _snapshot(agent)
    actions: list[Action] = []
    replies: list[tuple[str, str]] = []
    crashed = ""
    untold = 0
    todo = list(lines)
    try:
        while todo:
            line = todo.pop(0)
            snap = _snapshot(agent)
            heard: list[tuple[str, str]] = []
            for e in agent.tell(line):
                if e.type == "instructor":
                    continue
                heard.append((e.type, e.text))
                if e.type == "action":
                    actions.append((str(e.name), tuple(str(a) for a in e.args)))
            replies += heard
            unchanged = not any(k == "action" for k, _ in heard) and _same(snap, _snapshot(agent))
            if unchanged and _refusal(heard, pending):
                untold = len(todo)
                break
            asked = [text for kind, text in heard if kind == "question"]
            pending = (asked[-1] if asked else pending) if agent.waiting else None
            if not todo and confirm is not None and replies and _yes_no(replies[-1]):
                todo, confirm = [confirm], None
    except Exception as exc:  # a crash is never an understanding
        crashed = f"{type(exc).__name__}: {exc}"
    after = _snapshot(agent)
    close = getattr(getattr(agent, "memory", None), "close", None)
    if callable(close):
        close()
    return Played(
        tuple(problems),
        before,
        after,
        tuple(actions),
        tuple(replies),
        crashed,
        untold,
    )


def _same(a: Snapshot, b: Snapshot) -> bool:
    return (a.stack, a.learned, a.state) == (b.stack, b.learned, b.state)


# -- describing what happened, compactly ----------------------------------------------------


def _short(text: str, n: int = 90) -> str:
    return text if len(text) <= n else text[: n - 1] + "…"


def describe(p: Played) -> str:
    parts: list[str] = []
    if p.crashed:
        parts.append(f"crashed ({_short(p.crashed)})")
    if p.actions:
        parts.append("did " + ", ".join(f"{n}({','.join(a)})" for n, a in p.actions))
    started = [r for r in p.after.stack if r not in p.before.stack]
    if started:
        parts.append("started " + ", ".join(call for _, _, call in started))
    ended = [r for r in p.before.stack if r not in p.after.stack]
    if ended:
        parts.append("ended " + ", ".join(call for _, _, call in ended))
    learned = [t for t in p.after.learned if t not in p.before.learned]
    if learned:
        parts.append(
            "learned "
            + "; ".join(
                f"{key} goal {goal}" + (f" subgoals [{', '.join(sub)}]" if sub else "")
                for key, goal, sub in learned
            )
        )
    said = [f"{kind}: {_short(text)}" for kind, text in p.replies if kind != "action"]
    if said:
        parts.append("said " + " / ".join(said))
    if p.question:
        parts.append("waits")
    if p.untold:
        parts.append(f"({p.untold} line(s) after the refusal not told)")
    return "; ".join(parts) or "nothing"


# -- judging --------------------------------------------------------------------------------


@dataclass(frozen=True)
class Judged:
    case: Case
    verdict: str
    happened: str
    expected: str


def _answer_text(p: Played) -> str:
    return "\n".join(text for kind, text in p.replies if kind not in ("error", "action"))


def _started(case: Case, p: Played) -> bool:
    if p.actions or p.after.learned != p.before.learned or not p.after.waiting:
        return False
    if p.after.stack[: len(p.before.stack)] != p.before.stack:
        return False
    new = p.after.stack[len(p.before.stack) :]
    if len(new) != 1:
        return False
    name, _, call = new[0]
    known = {key for key, _, _ in p.after.learned}
    return (
        name == case.starts and new[0][1] not in known and all(w in call for w in case.starts_args)
    )


def works(canonical: Played) -> bool:
    """Whether a canonical wording does something, without an error: else the case cannot
    be judged by it."""
    return (
        not canonical.context_problems
        and not canonical.crashed
        and canonical.changed
        and not any(kind == "error" for kind, _ in canonical.replies)
    )


def judge(case: Case, p: Played, canonical: Played | None = None) -> Judged:
    """The verdict on one case, given its run and (for `canonical`) the canonical run."""
    happened = describe(p)
    if p.context_problems:
        return Judged(case, INVALID, "context: " + "; ".join(p.context_problems), "")
    if case.kind == "canonical":
        assert canonical is not None
        if not works(canonical):
            return Judged(case, INVALID, happened, "canonical fails: " + describe(canonical))
        expected = f"as {' / '.join(case.canonical or ())!r}: {describe(canonical)}"
        if not p.crashed and p.outcome(case.any_order) == canonical.outcome(case.any_order):
            return Judged(case, UNDERSTOOD, happened, expected)
    elif case.kind == "answer":
        expected = "an answer matching " + ", ".join(case.answer or ())
        if case.unlike:
            expected += " and not " + ", ".join(case.unlike)
        expected += ", changing nothing"
        text = _answer_text(p)
        if (
            not p.crashed
            and not p.changed
            and not REFUSAL.search(text)
            and not any(kind == "error" for kind, _ in p.replies)
            and all(re.search(rx, text) for rx in case.answer or ())
            and not any(re.search(rx, text) for rx in case.unlike)
        ):
            return Judged(case, UNDERSTOOD, happened, expected)
    elif case.kind == "refused":
        expected = "a refusal (it says it did not understand, or asks), changing nothing"
        if not p.crashed and not p.changed and p.refused:
            return Judged(case, UNDERSTOOD, happened, expected)
        return Judged(case, WRONG, happened, expected)
    else:
        expected = f"it starts learning a new task {case.starts}" + (
            f" of {', '.join(case.starts_args)}" if case.starts_args else ""
        )
        if not p.crashed and _started(case, p):
            return Judged(case, UNDERSTOOD, happened, expected)
    if not p.crashed and not p.changed and p.refused:
        return Judged(case, NOT_UNDERSTOOD, happened, expected)
    return Judged(case, WRONG, happened, expected)


# -- the report -----------------------------------------------------------------------------


@dataclass(frozen=True)
class Row:
    label: str
    cases: int
    understood: int
    not_understood: int
    wrong: int
    cls: int | None = None  # the class of a class's row

    @property
    def score(self) -> float:
        return (self.understood - self.wrong) / self.cases if self.cases else 0.0

    def to_json(self) -> dict[str, Any]:
        return {
            **({"class": self.cls} if self.cls is not None else {}),
            "label": self.label,
            "cases": self.cases,
            "understood": self.understood,
            "not_understood": self.not_understood,
            "wrong": self.wrong,
            "score": round(self.score, 4),
        }


def _row(label: str, judged: Sequence[Judged], cls: int | None = None) -> Row:
    n = Counter(j.verdict for j in judged)
    return Row(label, len(judged), n[UNDERSTOOD], n[NOT_UNDERSTOOD], n[WRONG], cls)


@dataclass(frozen=True)
class Report:
    classes: tuple[Row, ...]
    worlds: tuple[Row, ...]
    overall: Row
    judged: tuple[Judged, ...]  # every valid case
    invalid: tuple[Judged, ...] = field(default=())
    seconds: float = 0.0

    @property
    def failures(self) -> tuple[Judged, ...]:
        return tuple(j for j in self.judged if j.verdict != UNDERSTOOD)

    def to_json(self) -> dict[str, Any]:
        return {
            "classes": [row.to_json() for row in self.classes],
            "worlds": [row.to_json() for row in self.worlds],
            "overall": self.overall.to_json(),
            "invalid": len(self.invalid),
            "seconds": round(self.seconds, 2),
            "failures": [
                {
                    "class": j.case.cls,
                    "world": j.case.world,
                    "context": list(j.case.context),
                    "said": list(j.case.said),
                    "verdict": j.verdict,
                    "expected": j.expected,
                    "happened": j.happened,
                }
                for j in self.failures
            ],
        }


def run_suite(cases: Sequence[Case] | None = None) -> Report:
    """Judge every case (the whole suite by default); the canonical runs are shared between
    cases with the same world, context and canonical lines."""
    cases = paraphrases.CASES if cases is None else cases
    start = time.perf_counter()
    canon: dict[tuple[str, tuple[str, ...], tuple[str, ...]], Played] = {}
    judged: list[Judged] = []
    invalid: list[Judged] = []
    for case in cases:
        reference = None
        if case.canonical is not None:
            key = (case.world, case.context, case.canonical)
            if key not in canon:
                canon[key] = play(case.world, case.context, case.canonical)
            reference = canon[key]
        j = judge(case, play(case.world, case.context, case.said, case.confirm), reference)
        (invalid if j.verdict == INVALID else judged).append(j)
    classes = tuple(
        _row(f"{c} {CLASSES[c]}", [j for j in judged if j.case.cls == c], c)
        for c in sorted({j.case.cls for j in judged})
    )
    worlds = tuple(
        _row(w, [j for j in judged if j.case.world == w])
        for w in paraphrases.WORLDS
        if any(j.case.world == w for j in judged)
    )
    return Report(
        classes,
        worlds,
        _row("overall", judged),
        tuple(judged),
        tuple(invalid),
        time.perf_counter() - start,
    )


def check_cases(cases: Sequence[Case] | None = None) -> list[str]:
    """What is broken in the cases themselves (not in the agent's understanding): a context
    that gives an error, a canonical wording that fails or does nothing. Only contexts and
    canonical wordings are told, never the paraphrases."""
    cases = paraphrases.CASES if cases is None else cases
    problems: list[str] = []
    seen: dict[tuple[str, tuple[str, ...], tuple[str, ...]], Played] = {}
    for case in cases:
        lines = case.canonical or ()
        key = (case.world, case.context, lines)
        if key not in seen:
            seen[key] = play(case.world, case.context, lines)
        p = seen[key]
        if p.context_problems:
            problems.append(f"{case.said!r}: the context fails: {'; '.join(p.context_problems)}")
        elif case.canonical is not None and not works(p):
            problems.append(f"{case.said!r}: the canonical wording fails: {describe(p)}")
    return problems


# -- output ---------------------------------------------------------------------------------


def markdown(report: Report, failures: bool = False) -> str:
    out = [
        "| class | cases | understood | not understood | wrong | score |",
        "|---|---|---|---|---|---|",
    ]
    for row in (*report.classes, *report.worlds, report.overall):
        label = f"**{row.label}**" if row is report.overall else row.label
        out.append(
            f"| {label} | {row.cases} | {row.understood} | {row.not_understood} | "
            f"{row.wrong} | {row.score:.0%} |"
        )
    out += [
        "",
        f"score = (understood - wrong) / cases; {len(report.judged)} cases in "
        f"{report.seconds:.1f} s.",
    ]
    if report.invalid:
        out.append(f"{len(report.invalid)} invalid cases (context or canonical wording fails):")
        out += [f"- {j.case.said!r}: {j.happened} {j.expected}" for j in report.invalid]
    if failures:
        out += ["", f"### Failures ({len(report.failures)})", ""]
        for j in report.failures:
            c = j.case
            out.append(f"- **{j.verdict}** [{c.cls} {c.world}] said {' / '.join(c.said)!r}")
            if c.context:
                out.append(f"  - context: {' / '.join(c.context)}")
            out.append(f"  - expected: {j.expected}")
            out.append(f"  - happened: {j.happened}")
    return "\n".join(out)


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--failures", action="store_true", help="list every failing case")
    ap.add_argument("--class", dest="cls", type=int, action="append", help="only class N")
    ap.add_argument("--world", choices=paraphrases.WORLDS, help="only cases of this world")
    args = ap.parse_args(argv)
    cases = [
        c
        for c in paraphrases.CASES
        if (not args.cls or c.cls in args.cls) and (args.world is None or c.world == args.world)
    ]
    print(markdown(run_suite(cases), failures=args.failures))
    return 0


if __name__ == "__main__":
    sys.exit(main())
