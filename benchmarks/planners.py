"""The three planners, each timed on the same problem.

- teachable: `teachable.reasoning.search.search` in this process, grounding included.
- pyperplan 2.1 as a library (parse, ground, search) in a worker process, timed inside the
  worker so that the worker's start-up is not counted; the worker is what lets a run be
  stopped at a time limit. pyperplan reads the "strips" export (see teachable.pddl).
- Fast Downward from the up-fast-downward wheel, through the driver script the wheel ships
  (`up_fast_downward/downward/fast-downward.py`, the command unified-planning's engine
  runs), timed end to end: process start, translator and search. It reads the "adl" export.

Every planner gets the same algorithm: A* with the FF heuristic on the office problems
(teachable's default), greedy best-first search with FF (lazy, with preferred operators
where the planner has them) on gripper, where A* does not finish."""

from __future__ import annotations

import importlib.util
import multiprocessing as mp
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from teachable.reasoning.models import ActionModel
from teachable.reasoning.search import forget_groundings, search
from teachable.world.atoms import Literal, State

FD_CONFIGS = {
    "astar": "astar(ff())",
    "greedy": "lazy_greedy([ff()],preferred=[ff()])",
}


@dataclass(frozen=True)
class Run:
    """One timed run: seconds, and the plan (None when the planner found none in time)."""

    seconds: float
    plan: list[str] | None
    note: str = ""


def teachable(
    state: State,
    goal: Sequence[Literal],
    models: Sequence[ActionModel],
    max_depth: int,
    strategy: str,
) -> Run:
    forget_groundings()  # each run grounds the problem, as the other planners do
    start = time.perf_counter()
    result = search(state, goal, models, max_depth, strategy=strategy)
    seconds = time.perf_counter() - start
    if not result.found:
        return Run(seconds, None, result.status.value)
    return Run(seconds, [str(s.call) for s in result.plan])


def _pyperplan_worker(
    domain: str,
    problem: str,
    strategy: str,
    out: mp.Queue,  # type: ignore[type-arg]
) -> None:
    from pyperplan import grounding
    from pyperplan.heuristics.relaxation import hFFHeuristic
    from pyperplan.pddl.parser import Parser
    from pyperplan.search import astar_search, greedy_best_first_search

    with tempfile.TemporaryDirectory() as tmp:
        d, p = Path(tmp, "domain.pddl"), Path(tmp, "problem.pddl")
        d.write_text(domain)
        p.write_text(problem)
        start = time.perf_counter()
        parser = Parser(str(d), str(p))
        task = grounding.ground(parser.parse_problem(parser.parse_domain()))
        find = astar_search if strategy == "astar" else greedy_best_first_search
        plan = find(task, hFFHeuristic(task))
        seconds = time.perf_counter() - start
    out.put((seconds, None if plan is None else [op.name for op in plan]))


def pyperplan(domain: str, problem: str, strategy: str, timeout: float) -> Run:
    ctx = mp.get_context("fork")
    queue = ctx.Queue()
    worker = ctx.Process(target=_pyperplan_worker, args=(domain, problem, strategy, queue))
    worker.start()
    try:
        seconds, plan = queue.get(timeout=timeout)
    except Exception:  # queue.Empty: the time limit passed
        worker.kill()
        worker.join()
        return Run(timeout, None, f"no answer within {timeout:g} s")
    worker.join()
    return Run(seconds, plan, "" if plan is not None else "no plan")


def fast_downward_driver() -> Path | None:
    """The driver script of the up-fast-downward wheel, or None if it is not installed.
    Found without importing the package, which would import unified-planning (the engine
    glue, not needed to run the driver)."""
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        return None
    for folder in spec.submodule_search_locations:
        path = Path(folder, "downward", "fast-downward.py")
        if path.is_file():
            return path
    return None


def fast_downward(domain: str, problem: str, strategy: str, timeout: float) -> Run:
    driver = fast_downward_driver()
    if driver is None:
        return Run(0.0, None, "up-fast-downward is not installed")
    with tempfile.TemporaryDirectory() as tmp:
        Path(tmp, "domain.pddl").write_text(domain)
        Path(tmp, "problem.pddl").write_text(problem)
        command = [
            sys.executable,
            str(driver),
            "--plan-file",
            "plan",
            "domain.pddl",
            "problem.pddl",
            "--search",
            FD_CONFIGS[strategy],
        ]
        start = time.perf_counter()
        try:
            done = subprocess.run(command, cwd=tmp, capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return Run(timeout, None, f"no answer within {timeout:g} s")
        seconds = time.perf_counter() - start
        plan_file = Path(tmp, "plan")
        if done.returncode != 0 or not plan_file.is_file():
            tail = (done.stdout + done.stderr).strip().splitlines()[-1:] or [""]
            return Run(seconds, None, f"exit {done.returncode}: {tail[0][:120]}")
        lines = [ln for ln in plan_file.read_text().splitlines() if not ln.startswith(";")]
    return Run(seconds, lines)
