"""The search problem as PDDL: what the export writes, and external planners' plans checked
with teachable's own models from the same state."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest
from pyperplan import grounding
from pyperplan.heuristics.relaxation import hFFHeuristic
from pyperplan.pddl.parser import Parser
from pyperplan.search import astar_search

from teachable import Agent
from teachable.cli import main
from teachable.pddl import TooLarge, export, read_plan, replay, to_pddl
from teachable.world.atoms import Literal, State, parse_literal


def office() -> tuple[State, tuple, Agent]:
    agent = Agent()
    return agent.beliefs, agent.library().models, agent


def goal(*texts: str) -> tuple[Literal, ...]:
    return tuple(parse_literal(t) for t in texts)


def pyperplan_plan(tmp: Path, domain: str, problem: str) -> list[str] | None:
    (tmp / "d.pddl").write_text(domain)
    (tmp / "p.pddl").write_text(problem)
    parser = Parser(str(tmp / "d.pddl"), str(tmp / "p.pddl"))
    task = grounding.ground(parser.parse_problem(parser.parse_domain()))
    plan = astar_search(task, hFFHeuristic(task))
    return None if plan is None else [op.name for op in plan]


def test_the_adl_domain_has_negations_conditional_effects_and_universal_deletes() -> None:
    state, models, _ = office()
    domain, problem = to_pddl(state, goal("in(soda, garbage)"), models)
    assert ":negative-preconditions" in domain and ":conditional-effects" in domain
    # approach deletes near(self, _): every near fact of the robot, whatever the object
    assert "(forall (?w0) (not (near self ?w0)))" in domain
    # open makes visible what is inside: forall ?y when in(?y, ?x)
    assert "(forall (?y) (when (and (in ?y ?x)) (and (visible ?y))))" in domain
    assert "(not (closed ?d))" in domain  # put-down in a receptacle that is not closed
    assert "(or (t-object ?x) (person ?x))" in domain  # a parameter of two types
    assert "(:goal (and (in soda garbage)))" in problem
    assert "(at self kitchen)" in problem


@pytest.mark.parametrize(
    "texts",
    [
        ("in(soda, garbage)",),
        ("holding(david, package)",),
        ("holding(bethany, milk)",),
        ("in(soda, garbage)", "not visible(mug)"),
    ],
)
def test_pyperplan_solves_the_strips_export_and_teachable_accepts_its_plan(
    tmp_path: Path, texts: tuple[str, ...]
) -> None:
    state, models, _ = office()
    g = goal(*texts)
    ex = export(state, g, models, "strips")
    conditional = {"open", "close", "press", "pour"}
    assert {f"{m}: conditional effects" for m in conditional} | {
        "say: a parameter is not an entity"  # say 'Hello.' to David
    } == set(ex.left_out)
    lines = pyperplan_plan(tmp_path, ex.domain, ex.problem)
    assert lines is not None
    steps = replay(state, g, read_plan(ex, lines))
    assert steps is not None, lines
    assert len(steps) == len(lines)


def test_the_complement_of_a_negated_fact_is_kept_right() -> None:
    """find needs `not visible(x)` and hides everything else: the strips export keeps
    not-visible true exactly when visible is false, in the problem and in every action."""
    state, models, _ = office()
    ex = export(state, goal("holding(david, package)"), models, "strips")
    assert "(not-visible david)" in ex.problem and "(not-visible soda)" not in ex.problem
    find_soda = ex.domain.split("(:action find-object-soda")[1].split("(:action")[0]
    assert "(visible soda)" in find_soda and "(not (not-visible soda))" in find_soda
    assert "(not (visible mug))" in find_soda and "(not-visible mug)" in find_soda


def test_a_plan_teachable_would_refuse_is_caught(tmp_path: Path) -> None:
    state, models, _ = office()
    g = goal("in(soda, garbage)")
    ex = export(state, g, models, "strips")
    # putting the soda in the garbage before approaching it: not applicable
    bad = ["(pick-up soda)", "(put-down-in soda garbage)"]
    assert replay(state, g, read_plan(ex, bad)) is None
    with pytest.raises(ValueError, match="no action"):
        read_plan(ex, ["(fly soda)"])


def test_a_size_limit_stops_a_huge_export() -> None:
    state, models, _ = office()
    with pytest.raises(TooLarge):
        export(state, goal("in(soda, garbage)"), models, "strips", limit=50)


def _fast_downward() -> Path | None:
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        return None
    path = Path(next(iter(spec.submodule_search_locations)), "downward", "fast-downward.py")
    return path if path.is_file() else None


@pytest.mark.skipif(_fast_downward() is None, reason="up-fast-downward is not installed")
def test_fast_downward_solves_the_adl_export_and_teachable_accepts_its_plan(
    tmp_path: Path,
) -> None:
    state, models, _ = office()
    g = goal("in(milk, garbage)", "closed(fridge)")
    ex = export(state, g, models, "adl")
    (tmp_path / "domain.pddl").write_text(ex.domain)
    (tmp_path / "problem.pddl").write_text(ex.problem)
    driver = _fast_downward()
    assert driver is not None
    files = ["--plan-file", "plan", "domain.pddl", "problem.pddl"]
    done = subprocess.run(
        [sys.executable, str(driver), *files, "--search", "astar(ff())"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stdout[-2000:]
    lines = (tmp_path / "plan").read_text().splitlines()
    assert replay(state, g, read_plan(ex, lines)) is not None, lines


def test_the_command_writes_domain_and_problem(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "pddl"
    args = ["export-pddl", "--memory", ":memory:", "--goal", "in(soda, garbage)", str(out)]
    assert main(args) == 0
    assert "(define (domain teachable)" in (out / "domain.pddl").read_text()
    assert "(in soda garbage)" in (out / "problem.pddl").read_text()
    assert main([*args[:-1], "--profile", "strips", str(out)]) == 0
    assert "left out: open: conditional effects" in capsys.readouterr().out
    assert main(["export-pddl", "--memory", ":memory:", "--goal", "soda garbage", str(out)]) == 2
    assert "not a list of literals" in capsys.readouterr().err
