"""teachable's benchmarks: instructions needed, response time as the world grows, search
against pyperplan and Fast Downward, memories of 1,000 and 10,000 learned tasks, whole
`teachable run` processes of the dialog scripts, and how much of the English a person types
is understood.

    python benchmarks/run.py [--quick] [--out results.json] [--only search,...]

prints Markdown tables and writes the figures as JSON (docs/benchmarks.md explains each
part and holds the latest table). `--quick` uses small sizes and fewer runs, to finish in
under a minute; it is what CI runs (the understanding part runs whole in both)."""

from __future__ import annotations

import argparse
import contextlib
import json
import multiprocessing as mp
import os
import platform
import resource
import shlex
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))

import dialogs
import gripper
import planners
import understanding

from teachable.agent import Agent
from teachable.domains.office.worldgen import generate_world, split_entities
from teachable.domains.worlds import find_world
from teachable.language.frames import CommandFrame
from teachable.language.parser import parse
from teachable.memory.store import Memory
from teachable.pddl import Export, ExportedAction, TooLarge, export, read_plan, replay
from teachable.reasoning.models import ActionModel
from teachable.tasks.episode import Lesson
from teachable.world.atoms import Literal, State, parse_literal
from teachable.world.entities import World
from teachable.world.worldfile import load_world, parse_world

JSON = dict[str, Any]

# -- settings -------------------------------------------------------------------------------


@dataclass(frozen=True)
class Settings:
    response_sizes: tuple[int, ...] = (10, 100, 1000, 10_000)
    response_runs: dict[int, int] | None = None  # runs per size (default 3; 1 for 10,000)
    search_sizes: tuple[int, ...] = (10, 100, 1000)
    gripper_balls: tuple[int, ...] = (10, 20, 40, 60, 80)
    search_runs: int = 5
    timeout: float = 300.0  # seconds one planner run may take
    budget: float = 60.0  # seconds of runs per planner and problem before it stops repeating
    memory_tasks: int | tuple[int, ...] = (1000, 10_000)
    memory_runs: int = 5
    process_runs: int = 10  # runs of each `teachable run` process, after one to warm up
    seed: int = 1

    def memory_sizes(self) -> tuple[int, ...]:
        return (self.memory_tasks,) if isinstance(self.memory_tasks, int) else self.memory_tasks

    def runs_for(self, size: int) -> int:
        if self.response_runs and size in self.response_runs:
            return self.response_runs[size]
        return 1 if size >= 10_000 else 3


FULL = Settings()
QUICK = Settings(
    response_sizes=(10, 100),
    response_runs={10: 1, 100: 1},
    search_sizes=(10, 100),
    gripper_balls=(10,),
    search_runs=1,
    timeout=20.0,
    budget=20.0,
    memory_tasks=50,
    memory_runs=2,
    process_runs=3,
)


def generated(size: int, seed: int) -> World:
    rooms, objects, people = split_entities(size)
    return parse_world(generate_world(rooms, objects, people, seed), f"generated-{size}.toml")


def office() -> World:
    return load_world(find_world("office"))


def _median(xs: Sequence[float]) -> float | None:
    return statistics.median(xs) if xs else None


def _p95(xs: Sequence[float]) -> float | None:
    if not xs:
        return None
    ordered = sorted(xs)
    return ordered[min(len(ordered) - 1, round(0.95 * (len(ordered) - 1)))]


# -- 1. instruction efficiency --------------------------------------------------------------


def bench_dialogs(world: World | None = None) -> list[JSON]:
    """Utterances to teach each dialog of the suite and to repeat it (goal: 0)."""
    world = world or office()
    rows = []
    for d in dialogs.DIALOGS:
        if not d.fits(world):
            continue
        played = dialogs.play(d, world)
        rows.append(
            {
                "dialog": d.name,
                "teach_utterances": len(d.teach),
                "paper_utterances": d.paper,
                "figure": d.figure,
                "taught": played.taught,
                "repeat_same_utterances": played.same_questions,
                "repeat_same_done": played.same_done,
                "repeat_new_utterances": played.new_questions,
                "repeat_new_done": played.new_done if d.new is not None else None,
            }
        )
    return rows


# -- 2. response time -----------------------------------------------------------------------


def _response_in(world: World, runs: int) -> JSON:
    times: list[float] = []
    per_dialog: dict[str, list[float]] = {}
    for _ in range(runs):
        for d in dialogs.DIALOGS:
            if d.fits(world):
                played = dialogs.play(d, world)
                times += played.times
                per_dialog.setdefault(d.name, []).extend(played.times)
    peak_kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return {
        "tells": len(times),
        "median_s": _median(times),
        "p95_s": _p95(times),
        "max_s": max(times) if times else None,
        "peak_rss_mib": round(peak_kib / 1024, 1),
        "dialog_medians_s": {k: _median(v) for k, v in per_dialog.items()},
    }


def _child(target: Callable[..., JSON], args: tuple[Any, ...], out: Any) -> None:
    out.put(target(*args))


def _in_child(target: Callable[..., JSON], *args: Any) -> JSON:
    """Run in a fresh forked process, so that its peak memory is its own."""
    ctx = mp.get_context("fork")
    queue = ctx.Queue()
    proc = ctx.Process(target=_child, args=(target, args, queue))
    proc.start()
    result: JSON = queue.get()
    proc.join()
    return result


def _warm_up() -> None:
    """What a process does once, whatever it is told, done before the worlds are forked:
    loading the parser, wordfreq's table of English and the lexicon of verbs (the part
    `processes` times whole processes, these included)."""
    from teachable.language.grounding import is_english
    from teachable.language.verbs import is_verb

    parse("Discard the soda.")
    is_english("discard")
    is_verb("discard")


def bench_response(settings: Settings) -> list[JSON]:
    """Median and 95th percentile of Agent.tell over every dialog that fits the world."""
    _warm_up()
    baseline = round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1)
    worlds: list[tuple[str, int, Callable[[], World]]] = [("office", 0, office)]
    for size in settings.response_sizes:
        worlds.append((f"generated-{size}", size, lambda s=size: generated(s, settings.seed)))
    rows = []
    for name, size, make in worlds:
        world = make()
        runs = settings.runs_for(size) if size else settings.runs_for(20)
        start = time.perf_counter()
        row = _in_child(_response_in, world, runs)
        rows.append(
            {
                "world": name,
                "entities": len(world.entities) - 1,
                "runs": runs,
                **row,
                "baseline_rss_mib": baseline,
                "wall_s": round(time.perf_counter() - start, 1),
            }
        )
        print(f"  response: {name} done in {rows[-1]['wall_s']} s", file=sys.stderr)
    return rows


# -- 3. search ------------------------------------------------------------------------------

OFFICE_GOALS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("discard", ("in(soda, garbage)",)),
    ("deliver", ("holding(david, package)",)),
    ("fetch", ("holding(bethany, milk)",)),
    ("tidy", ("in(soda, garbage)", "in(mug, garbage)", "holding(david, package)")),
    (
        "errands",
        (
            "in(soda, garbage)",
            "in(mug, garbage)",
            "holding(david, package)",
            "holding(bethany, milk)",
        ),
    ),
)
OFFICE_DEPTH = 16


@dataclass(frozen=True)
class Problem:
    name: str
    family: str  # "office" | "gripper"
    entities: int
    state: State
    goal: tuple[Literal, ...]
    models: tuple[ActionModel, ...]
    strips: Export | None  # for pyperplan; None when the compilation is too large
    adl: Export  # for Fast Downward
    strategy: str
    max_depth: int


STRIPS_LIMIT = 400_000  # literals: past this pyperplan is not given the problem


def _strips(
    state: State, goal: tuple[Literal, ...], models: Sequence[ActionModel]
) -> Export | None:
    try:
        return export(state, goal, models, "strips", limit=STRIPS_LIMIT)
    except TooLarge:
        return None


def office_problems(sizes: Sequence[int], seed: int) -> list[Problem]:
    out = []
    for size in sizes:
        world = generated(size, seed)
        agent = Agent(world=world)
        beliefs = agent.beliefs
        models = agent.library().models
        for name, texts in OFFICE_GOALS:
            ids = {x for t in texts for x in parse_literal(t).atom.args}
            if not ids <= set(world.entities):
                continue
            goal = tuple(parse_literal(t) for t in texts)
            out.append(
                Problem(
                    f"office-{size}/{name}",
                    "office",
                    size,
                    beliefs,
                    goal,
                    models,
                    _strips(beliefs, goal, models),
                    export(beliefs, goal, models, "adl"),
                    "astar",
                    OFFICE_DEPTH,
                )
            )
    return out


def gripper_problems(ns: Sequence[int]) -> list[Problem]:
    out = []
    for n in ns:
        state, goal = gripper.state(n), gripper.goal(n)
        actions = {
            m.name: ExportedAction(m.name, m, tuple(p.var for p in m.params))
            for m in gripper.MODELS
        }
        classic = Export(gripper.DOMAIN, gripper.problem(n), "strips", actions, (), {})
        out.append(
            Problem(
                f"gripper-{n}",
                "gripper",
                2 * n + 4,
                state,
                goal,
                gripper.MODELS,
                classic,
                replace(classic, profile="adl"),
                "greedy",
                10_000,
            )
        )
    return out


def _again(done: Sequence[planners.Run], budget: float) -> bool:
    return all(r.plan is not None for r in done) and sum(r.seconds for r in done) < budget


def _valid(p: Problem, ex: Export, lines: list[str] | None) -> bool | None:
    """Whether an external plan is valid for teachable: replayed with teachable's models
    from the same state, the goal holds."""
    if lines is None:
        return None
    try:
        return replay(p.state, p.goal, read_plan(ex, lines)) is not None
    except ValueError:
        return False


def bench_search(settings: Settings, problems: Sequence[Problem] | None = None) -> list[JSON]:
    """Each problem solved by the three planners in turn, several rounds: medians."""
    if problems is None:
        problems = [
            *office_problems(settings.search_sizes, settings.seed),
            *gripper_problems(settings.gripper_balls),
        ]
    rows = []
    for p in problems:
        runs: dict[str, list[planners.Run]] = {"teachable": [], "pyperplan": [], "fd": []}
        for _ in range(settings.search_runs):
            # alternating, so that a slow phase of the machine hits all three alike; a
            # planner that found no plan (in time) is not run again on the problem, nor one
            # that has already spent its time budget on it (its median is then of fewer runs)
            runs["teachable"].append(
                planners.teachable(p.state, p.goal, p.models, p.max_depth, p.strategy)
            )
            if p.strips is None:
                note = f"the STRIPS compilation exceeds {STRIPS_LIMIT} literals"
                runs["pyperplan"] = [planners.Run(0.0, None, note)]
            elif _again(runs["pyperplan"], settings.budget):
                runs["pyperplan"].append(
                    planners.pyperplan(
                        p.strips.domain, p.strips.problem, p.strategy, settings.timeout
                    )
                )
            if _again(runs["fd"], settings.budget):
                runs["fd"].append(
                    planners.fast_downward(
                        p.adl.domain, p.adl.problem, p.strategy, settings.timeout
                    )
                )
        row: JSON = {"problem": p.name, "family": p.family, "entities": p.entities}
        row["runs"] = {k: len([r for r in v if r.plan is not None]) for k, v in runs.items()}
        row["algorithm"] = "A* + FF" if p.strategy == "astar" else "lazy greedy + FF"
        for key, label in (
            ("teachable", "teachable"),
            ("pyperplan", "pyperplan"),
            ("fd", "fast_downward"),
        ):
            solved = [r for r in runs[key] if r.plan is not None]
            row[f"{label}_s"] = _median([r.seconds for r in solved]) if solved else None
            row[f"{label}_plan_length"] = (
                len(solved[0].plan) if solved and solved[0].plan is not None else None
            )
            if not solved:
                row[f"{label}_note"] = runs[key][-1].note
        strips_plan = runs["pyperplan"][-1].plan
        row["pyperplan_plan_valid"] = _valid(p, p.strips, strips_plan) if p.strips else None
        row["fast_downward_plan_valid"] = _valid(p, p.adl, runs["fd"][-1].plan)
        if p.strips is not None and p.strips.left_out:
            row["pyperplan_left_out"] = list(p.strips.left_out)
        t = row["teachable_s"]
        for label in ("pyperplan", "fast_downward"):
            other = row[f"{label}_s"]
            row[f"ratio_{label}"] = float(f"{t / other:.3g}") if t is not None and other else None
        rows.append(row)
        print(f"  search: {p.name} done", file=sys.stderr)
    return rows


# -- 4. memory scale ------------------------------------------------------------------------


def _memory_with(path: Path, tasks: int, world: World) -> None:
    """A memory file holding `tasks` learned tasks: discard, taught once, and renamed
    copies of it (each with its own rules and episode), as many tasks as a long-used robot
    might know."""
    memory = Memory(path)
    agent = Agent(world=world, memory=memory)
    for line in dialogs.DISCARD:
        agent.tell(line)
    (tcn,) = memory.tcns("office")
    policy, proposals = memory.policy("office"), memory.proposals("office")
    episode = memory.episodes("office", tcn.key)[0]
    for i in range(1, tasks):
        copy = replace(tcn, name=f"chore-{i}")
        key = copy.key
        memory.learn(
            Lesson(
                copy,
                tuple(replace(r, task=key) for r in policy if r.task == tcn.key),
                tuple(replace(r, task=key) for r in proposals if r.task == tcn.key),
                replace(episode, task=key),
            )
        )
    memory.close()


def _measure_memory(path: Path, world: World, runs: int) -> JSON:
    startup, retrieval, decision = [], [], []
    frame = parse("Discard the mug.")
    assert isinstance(frame, CommandFrame)
    for _ in range(runs):
        start = time.perf_counter()
        agent = Agent(world=world, memory=str(path))
        startup.append(time.perf_counter() - start)
        start = time.perf_counter()
        command = agent.interpreter.command(frame, agent.beliefs, {})
        found = agent.tcns.get(command.call.signature) if hasattr(command, "call") else None
        retrieval.append(time.perf_counter() - start)
        if found is not None:
            start = time.perf_counter()
            events = agent.tell("Discard the mug.")
            took = time.perf_counter() - start
            acts = sum(1 for e in events if e.type == "action")
            decision.append(took / max(1, acts))
        agent.memory.close()
    return {
        "startup_s": _median(startup),
        "retrieval_s": _median(retrieval),
        "decision_s": _median(decision),
        "tasks": len(Memory(str(path)).tcns("office")),
    }


def bench_memory(settings: Settings) -> list[JSON]:
    """Each size of memory against an empty one and one holding only discard."""
    world = office()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        one, empty = Path(tmp, "one.sqlite"), Path(tmp, "empty.sqlite")
        _memory_with(one, 1, world)
        Memory(empty).close()
        _measure_memory(one, world, 1)  # what the process does once (the parser) is not timed
        m_one = _measure_memory(one, world, settings.memory_runs)
        m_empty = _measure_memory(empty, world, settings.memory_runs)
        for tasks in settings.memory_sizes():
            big = Path(tmp, f"big-{tasks}.sqlite")
            start = time.perf_counter()
            _memory_with(big, tasks, world)
            built = time.perf_counter() - start
            m_big = _measure_memory(big, world, settings.memory_runs)
            rows += _memory_rows(m_big, m_one, m_empty, built)
            print(f"  memory_scale: {tasks} tasks done", file=sys.stderr)
    return rows


def _memory_rows(m_big: JSON, m_one: JSON, m_empty: JSON, built: float) -> list[JSON]:
    rows = []
    for what, base, label in (
        ("startup_s", m_empty, "empty memory"),
        ("retrieval_s", m_empty, "empty memory"),
        ("decision_s", m_one, "memory holding only discard"),
    ):
        value, reference = m_big[what], base[what]
        rows.append(
            {
                "measure": what.removesuffix("_s"),
                "tasks": m_big["tasks"],
                "seconds": value,
                "baseline": label,
                "baseline_seconds": reference,
                "ratio": float(f"{value / reference:.3g}") if value and reference else None,
            }
        )
    rows.append({"measure": "build", "tasks": m_big["tasks"], "seconds": built})
    return rows


# -- 5. whole processes ----------------------------------------------------------------------


def _scripts() -> list[tuple[str, tuple[str, ...], list[str]]]:
    """The scripts timed as whole processes: one line, then each teaching dialog (the lines
    before it included), with the options its dialog needs."""
    out: list[tuple[str, tuple[str, ...], list[str]]] = [
        ("one line (Go to the main office.)", ("Go to the main office.",), [])
    ]
    for d in dialogs.DIALOGS:
        options = [f"--search-depth={d.search_depth}"]
        options += [f"--without-model={m}" for m in d.without_models]
        out.append((f"teach {d.name}", (*d.before, *d.teach), options))
    return out


def _timed_runs(command: list[str], runs: int, env: dict[str, str]) -> tuple[list[float], str]:
    """Wall-clock seconds of each run of the command: by hyperfine when it is installed,
    else by /usr/bin/time, else by timing the subprocess from Python."""
    hyperfine = shutil.which("hyperfine")
    if hyperfine:
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp, "h.json")
            subprocess.run(
                [hyperfine, "-N", "--warmup", "1", "--runs", str(runs), "--export-json",
                 str(out), "--output", "null", shlex.join(command)],
                check=True, env=env, capture_output=True,
            )  # fmt: skip
            return json.loads(out.read_text())["results"][0]["times"], "hyperfine"
    subprocess.run(command, check=True, env=env, capture_output=True)  # warm up
    times = []
    gnu_time = Path("/usr/bin/time")
    for _ in range(runs):
        if gnu_time.exists():
            done = subprocess.run(
                [str(gnu_time), "-f", "%e", *command], env=env, capture_output=True, text=True
            )
            times.append(float(done.stderr.strip().splitlines()[-1]))
        else:
            start = time.perf_counter()
            subprocess.run(command, check=True, env=env, capture_output=True)
            times.append(time.perf_counter() - start)
    return times, "/usr/bin/time" if gnu_time.exists() else "python"


def bench_processes(settings: Settings) -> list[JSON]:
    """Whole `python -m teachable run SCRIPT --memory :memory:` processes, start-up
    included, with the .pyc files Python writes for an installed package."""
    import teachable

    src = str(Path(teachable.__file__).resolve().parent.parent)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, lines, options in _scripts():
            script = Path(tmp, "script.txt")
            script.write_text("\n".join(lines) + "\n", encoding="utf-8")
            command = [sys.executable, "-m", "teachable", "run", str(script)]
            command += ["--memory", ":memory:", *options]
            times, tool = _timed_runs(command, settings.process_runs, env)
            rows.append(
                {
                    "script": name,
                    "lines": len(lines),
                    "runs": len(times),
                    "median_s": _median(times),
                    "min_s": min(times),
                    "max_s": max(times),
                    "tool": tool,
                }
            )
    return rows


# -- 6. understanding ------------------------------------------------------------------------


def bench_understanding(cases: Sequence[understanding.Case] | None = None) -> list[JSON]:
    """The paraphrase suite (benchmarks/paraphrases.py, issue 10): per class, per world and
    overall, the cases understood, not understood and understood wrongly, and the score
    (understood - wrong) / cases. The overall row also has the suite's time and the number
    of cases that could not be judged (a context or canonical wording that fails)."""
    report = understanding.run_suite(cases)
    rows: list[JSON] = [{"part": "class", **r.to_json()} for r in report.classes]
    rows += [{"part": "world", **r.to_json()} for r in report.worlds]
    rows.append(
        {
            "part": "overall",
            **report.overall.to_json(),
            "invalid": len(report.invalid),
            "seconds": round(report.seconds, 2),
            **parse_times(cases),
        }
    )
    return rows


def parse_times(cases: Sequence[understanding.Case] | None = None) -> JSON:
    """How long reading one sentence takes (politeness taken off, then the grammar), over
    every sentence the suite says, the parser already built: the median and 95th percentile
    in milliseconds (the goal of issue 10: a median under 2 ms)."""
    from teachable.errors import ParseFailure
    from teachable.language.parser import parse
    from teachable.language.requests import plain_request, sentences

    said = [
        s
        for case in (cases or understanding.paraphrases.CASES)
        for line in case.said
        for s in sentences(line)
    ]
    times = []
    for text in said * 3:
        start = time.perf_counter()
        with contextlib.suppress(ParseFailure):
            parse(plain_request(text))
        times.append((time.perf_counter() - start) * 1000)
    times.sort()
    return {
        "sentences": len(said),
        "parse_median_ms": round(statistics.median(times), 3),
        "parse_p95_ms": round(times[int(len(times) * 0.95)], 3),
    }


# -- output ---------------------------------------------------------------------------------


def machine() -> JSON:
    cpu = platform.processor() or "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {
        "nproc": os.cpu_count(),
        "cpu": cpu,
        "python": platform.python_version(),
        "platform": platform.platform(),
    }


def _s(x: float | None) -> str:
    if x is None:
        return "–"
    return f"{x * 1000:.1f} ms" if x < 1 else f"{x:.2f} s"


def _n(x: object) -> str:
    return "–" if x is None else str(x)


def _repeat(utterances: int | None, done: bool | None) -> str:
    if done is None:
        return "–"
    return f"{_n(utterances)}{'' if done else ' (not done)'}"


def markdown(results: JSON) -> str:
    m = results["machine"]
    out = [
        f"Measured on {m['nproc']} cores, {m['cpu']}, Python {m['python']} "
        f"({'quick' if results['quick'] else 'full'} run).",
        "",
    ]
    if results.get("dialogs"):
        out += [
            "### Instruction efficiency (office world)",
            "",
            "| dialog | utterances to teach | paper | to repeat, same arguments "
            "| to repeat, new arguments |",
            "|---|---|---|---|---|",
        ]
        for r in results["dialogs"]:
            same = _repeat(r["repeat_same_utterances"], r["repeat_same_done"])
            new = _repeat(r["repeat_new_utterances"], r["repeat_new_done"])
            paper = f"{r['paper_utterances']} ({r['figure']})" if r["paper_utterances"] else "–"
            out.append(f"| {r['dialog']} | {r['teach_utterances']} | {paper} | {same} | {new} |")
        out.append("")
    if results.get("response"):
        out += [
            "### Response time of Agent.tell (learning included), every dialog that fits",
            "",
            "| world | entities | tells | median | 95th percentile | max | peak RSS |",
            "|---|---|---|---|---|---|---|",
        ]
        for r in results["response"]:
            out.append(
                f"| {r['world']} | {r['entities']} | {r['tells']} | {_s(r['median_s'])} | "
                f"{_s(r['p95_s'])} | {_s(r['max_s'])} | {r['peak_rss_mib']} MiB |"
            )
        out.append("")
    if results.get("search"):
        out += [
            "### Search: median time (plan length)",
            "",
            "| problem | algorithm | teachable | pyperplan | Fast Downward | teachable/pyperplan "
            "| teachable/FD |",
            "|---|---|---|---|---|---|---|",
        ]
        for r in results["search"]:
            cells = []
            for label in ("teachable", "pyperplan", "fast_downward"):
                cells.append(f"{_s(r[label + '_s'])} ({_n(r[label + '_plan_length'])})")
            out.append(
                f"| {r['problem']} | {r['algorithm']} | {' | '.join(cells)} | "
                f"{_n(r['ratio_pyperplan'])} | {_n(r['ratio_fast_downward'])} |"
            )
        out.append("")
    if results.get("memory_scale"):
        out += [
            "### Memory scale",
            "",
            "| measure | tasks | time | baseline | baseline time | ratio |",
            "|---|---|---|---|---|---|",
        ]
        for r in results["memory_scale"]:
            out.append(
                f"| {r['measure']} | {r['tasks']} | {_s(r['seconds'])} | {r.get('baseline', '–')} "
                f"| {_s(r.get('baseline_seconds'))} | {_n(r.get('ratio'))} |"
            )
        out.append("")
    if results.get("processes"):
        out += [
            "### Whole `teachable run` processes (start-up included)",
            "",
            "| script | lines | runs | median | min | max | timed by |",
            "|---|---|---|---|---|---|---|",
        ]
        for r in results["processes"]:
            out.append(
                f"| {r['script']} | {r['lines']} | {r['runs']} | {_s(r['median_s'])} | "
                f"{_s(r['min_s'])} | {_s(r['max_s'])} | {r['tool']} |"
            )
        out.append("")
    if results.get("understanding"):
        out += [
            "### Understanding of the paraphrase suite",
            "",
            "| class | cases | understood | not understood | wrong | score |",
            "|---|---|---|---|---|---|",
        ]
        for r in results["understanding"]:
            label = f"**{r['label']}**" if r["part"] == "overall" else r["label"]
            out.append(
                f"| {label} | {r['cases']} | {r['understood']} | {r['not_understood']} "
                f"| {r['wrong']} | {r['score']:.0%} |"
            )
        overall = results["understanding"][-1]
        out += [
            "",
            f"score = (understood - wrong) / cases; {overall['seconds']} s"
            + (f"; {overall['invalid']} cases could not be judged" if overall["invalid"] else ""),
            "",
            f"Reading one sentence ({overall['sentences']} sentences of the suite): median "
            f"{overall['parse_median_ms']} ms, 95th percentile {overall['parse_p95_ms']} ms.",
            "",
        ]
    return "\n".join(out)


PARTS = ("dialogs", "response", "search", "memory_scale", "processes", "understanding")


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="small sizes and fewer runs (CI)")
    ap.add_argument("--out", default=None, help="write the results as JSON to this file")
    ap.add_argument("--only", default=",".join(PARTS), help=f"parts to run, of {','.join(PARTS)}")
    args = ap.parse_args(argv)
    settings = QUICK if args.quick else FULL
    wanted = [p.strip() for p in args.only.split(",") if p.strip()]
    unknown = [p for p in wanted if p not in PARTS]
    if unknown:
        ap.error(f"unknown part {unknown[0]!r}; the parts are {', '.join(PARTS)}")
    results: JSON = {"machine": machine(), "quick": args.quick}
    started = time.perf_counter()
    for part in PARTS:
        if part not in wanted:
            results[part] = []
            continue
        print(f"{part} ...", file=sys.stderr)
        if part == "dialogs":
            results[part] = bench_dialogs()
        elif part == "response":
            results[part] = bench_response(settings)
        elif part == "search":
            results[part] = bench_search(settings)
        elif part == "memory_scale":
            results[part] = bench_memory(settings)
        elif part == "processes":
            results[part] = bench_processes(settings)
        else:
            results[part] = bench_understanding()
    results["seconds"] = round(time.perf_counter() - started, 1)
    print(markdown(results))
    if args.out:
        out = Path(args.out)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(results, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
