"""The benchmark's pieces on tiny sizes, the shape of its JSON, and the focused search it
relies on at scale (same answers as searching the whole problem)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))

import gripper
import run

from teachable import Agent
from teachable.reasoning import search as searching
from teachable.reasoning.search import Status, goal_holds, search
from teachable.world.atoms import parse_literal

TINY = run.Settings(
    response_sizes=(10,),
    response_runs={10: 1, 20: 1},
    search_sizes=(10,),
    gripper_balls=(3,),
    search_runs=1,
    timeout=60.0,
    memory_tasks=3,
    memory_runs=1,
)


def test_dialog_rows_count_teaching_and_repeating_utterances() -> None:
    rows = run.bench_dialogs()
    by_name = {r["dialog"]: r for r in rows}
    assert {"discard", "tour", "deliver, without the pick-up model"} <= set(by_name)
    assert by_name["tour"]["teach_utterances"] == 6 and by_name["tour"]["paper_utterances"] == 6
    for r in rows:
        assert r["taught"], r
        assert r["repeat_same_done"] and r["repeat_same_utterances"] == 0, r
        assert r["repeat_new_done"] in (True, None), r


def test_response_rows_have_median_percentile_and_memory() -> None:
    rows = run.bench_response(TINY)
    assert [r["world"] for r in rows] == ["office", "generated-10"]
    for r in rows:
        assert r["tells"] > 0
        assert 0 < r["median_s"] <= r["p95_s"] <= r["max_s"]
        assert r["peak_rss_mib"] > 0


def test_search_rows_compare_the_three_planners_on_the_same_problem() -> None:
    problems = run.office_problems((10,), seed=1)[:1] + run.gripper_problems((3,))
    rows = run.bench_search(TINY, problems)
    assert [r["problem"] for r in rows] == ["office-10/discard", "gripper-3"]
    for r in rows:
        for key in ("teachable_s", "pyperplan_s", "fast_downward_s"):
            assert key in r
        assert r["teachable_plan_length"] is not None
        assert r["pyperplan_plan_valid"] is True
        if r["fast_downward_s"] is not None:
            assert r["fast_downward_plan_valid"] is True


def test_memory_rows_compare_with_an_empty_memory() -> None:
    rows = run.bench_memory(TINY)
    measures = {r["measure"]: r for r in rows}
    assert set(measures) == {"startup", "retrieval", "decision", "build"}
    assert measures["startup"]["tasks"] == 3
    assert measures["decision"]["seconds"] > 0


def test_the_json_has_the_five_lists(tmp_path: Path) -> None:
    out = tmp_path / "bench.json"
    assert run.main(["--quick", "--only", "memory_scale", "--out", str(out)]) == 0
    data = json.loads(out.read_text())
    assert {"dialogs", "response", "search", "memory_scale", "understanding"} <= set(data)
    assert data["machine"]["nproc"] >= 1
    assert data["memory_scale"] and data["search"] == [] and data["understanding"] == []


def test_gripper_models_solve_what_the_pddl_describes() -> None:
    result = search(gripper.state(4), gripper.goal(4), gripper.MODELS, 100, strategy="greedy")
    assert result.found
    current = gripper.state(4)
    for step in result.plan:
        assert step.applicable(current)
        current = step.apply(current)
    assert goal_holds(gripper.goal(4), current)
    assert "(:action pick" in gripper.DOMAIN and "(at ball4 rooma)" in gripper.problem(4)


# -- the focused search gives the answers of the whole search --------------------------------


@pytest.fixture(scope="module")
def big() -> Agent:
    return Agent(world=run.generated(150, seed=3))


def _whole(agent: Agent, texts: tuple[str, ...], depth: int, without: str = "") -> Status:
    models = [m.without_effects() if m.name == without else m for m in agent.library().models]
    goal = tuple(parse_literal(t) for t in texts)
    usable = [m for m in models if m.has_effects]
    return searching._solve(agent.beliefs, goal, usable, depth, 200_000, "astar").status


@pytest.mark.parametrize(
    ("texts", "depth", "without", "status"),
    [
        (("in(soda, garbage)",), 8, "", Status.FOUND),
        (("in(soda, garbage)",), 2, "", Status.DEPTH),
        (("holding(david, package)",), 8, "pick-up", Status.NO_PLAN),
        (("holding(bethany, milk)", "in(mug, garbage)"), 10, "", Status.FOUND),
    ],
)
def test_focused_search_agrees_with_the_whole_search(
    big: Agent, texts: tuple[str, ...], depth: int, without: str, status: Status
) -> None:
    assert len(big.world.entities) > searching.SMALL_PROBLEM
    models = [m.without_effects() if m.name == without else m for m in big.library().models]
    goal = tuple(parse_literal(t) for t in texts)
    result = search(big.beliefs, goal, models, depth)
    assert result.status is status
    assert _whole(big, texts, depth, without) is status
    if result.found:
        current = big.beliefs
        for step in result.plan:
            assert step.applicable(current)
            current = step.apply(current)
        assert goal_holds(goal, current)
        assert len(result.plan) <= depth


def test_understanding_rows_per_class_world_and_overall() -> None:
    from paraphrases import refuse, same

    cases = [
        same(1, "Pick up the soda.", "Pick up the soda."),
        refuse(9, "The the the.", world="tabletop"),
    ]
    rows = run.bench_understanding(cases)
    assert [(r["part"], r["label"]) for r in rows] == [
        ("class", "1 requests and politeness"),
        ("class", "9 never learn from a misparse"),
        ("world", "office"),
        ("world", "tabletop"),
        ("overall", "overall"),
    ]
    assert rows[-1]["cases"] == 2 and rows[-1]["score"] == 1.0 and rows[-1]["invalid"] == 0
    assert "### Understanding of the paraphrase suite" in run.markdown(
        {"machine": run.machine(), "quick": True, "understanding": rows}
    )


def test_the_start_floor_makes_the_packages_count_of_value_classes() -> None:
    """benchmarks/start_floor.py measures what the required parts cost at a start: it makes
    as many dataclasses as a start of the program does (within a few, as the package grows),
    counted in a fresh process that imports what the program imports."""
    import subprocess

    import start_floor

    count = (
        "import dataclasses, sys, teachable.cli; print(sum(1 for n, m in list(sys.modules.items())"
        " if n.startswith('teachable') for v in vars(m).values() if isinstance(v, type)"
        " and dataclasses.is_dataclass(v) and v.__module__ == n))"
    )
    made = subprocess.run([sys.executable, "-c", count], capture_output=True, text=True)
    assert abs(int(made.stdout) - start_floor.CLASSES) <= 15, made.stderr
    out = subprocess.run(
        [sys.executable, str(Path(start_floor.__file__))], capture_output=True, text=True
    )
    assert out.returncode == 0 and f"{start_floor.CLASSES} dataclasses" in out.stdout
