"""Every shipped domain passes the same checks: the core relies only on the uniform
representation (entities, predicates, primitive tasks with action models) and on the
Simulator contract, so a domain that passes them can be taught through the same agent.

The domains are found with `teachable.domains.available()`; nothing here names one. The
calls that exercise each primitive are derived from the domain's own action models (a step
the models say is possible now, or after a short plan found by search); the taught task is
the domain's own example in its lexicon's [examples] table. docs/domains.md describes the
contract; its code blocks are checked at the end of this file."""

from __future__ import annotations

import ast
import itertools
import re
import tomllib
from collections.abc import Iterator
from dataclasses import dataclass, replace
from pathlib import Path

import pytest

from teachable import Agent
from teachable.domains import Domain, available, load_domain, load_models, make_domain
from teachable.domains.worlds import DEFAULT_WORLD, find_world
from teachable.finding import Finder
from teachable.language.frames import CommandFrame, NounPhrase
from teachable.language.interpret import Command, Interpreter
from teachable.language.lexicon import EXAMPLES, load_lexicon
from teachable.language.parser import parse
from teachable.memory.store import Memory
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.models import ActionModel, Step, bindings, ground, model_from_data
from teachable.reasoning.search import ground_reachable, search
from teachable.tasks.teaching import Unbound, elaborate
from teachable.world.atoms import WILDCARD, State
from teachable.world.calls import TaskCall
from teachable.world.entities import World
from teachable.world.simulator import Outcome, Pose, Simulator
from teachable.world.worldfile import load_world, parse_world

ROOT = Path(__file__).resolve().parent.parent
DOMAINS = available()

# Values tried for arguments that are not entities (a text to say, a number, a concept word
# such as a direction); entity arguments come from the models.
VALUES: dict[str, tuple[str, ...]] = {
    "text": ("Hello.",),
    "number": ("1",),
    "concept": ("forward", "left", "right", "around", "up", "down", "backward", "north"),
}
PLAN_DEPTH = 6
PLAN_NODES = 20_000


def worlds_of(domain: Domain) -> list[Path]:
    return sorted((domain.folder / "worlds").glob("*.toml"))


WORLDS = [(name, path) for name in DOMAINS for path in worlds_of(load_domain(name))]


def world_id(item: tuple[str, Path]) -> str:
    return f"{item[0]}/{item[1].stem}"


@pytest.fixture(params=DOMAINS)
def domain(request: pytest.FixtureRequest) -> Domain:
    return load_domain(request.param)


@pytest.fixture(params=WORLDS, ids=world_id)
def world(request: pytest.FixtureRequest) -> World:
    return load_world(request.param[1])


# --- the domain and its worlds ------------------------------------------------------------------


def test_there_are_several_domains() -> None:
    assert len(DOMAINS) >= 2, DOMAINS


def test_the_domain_loads(domain: Domain) -> None:
    assert domain.models, f"{domain.name} has no action models"
    assert (domain.folder / "models.toml").is_file()
    assert (domain.folder / "lexicon.toml").is_file()
    assert domain.folder.name == domain.name
    again = make_domain(domain.name, domain.folder, domain.make_simulator)
    assert again.models == domain.models and again.lexicon == domain.lexicon
    assert worlds_of(domain), f"{domain.name} ships no world in {domain.folder / 'worlds'}"


def test_its_worlds_load_and_are_found_by_name(world: World) -> None:
    domain = load_domain(world.domain)
    assert world.domain in DOMAINS
    assert Path(world.source).parent == domain.folder / "worlds"
    assert find_world(Path(world.source).stem) == Path(world.source)
    assert Agent(world=world).domain.name == world.domain


def test_the_simulator_keeps_the_contract(world: World) -> None:
    domain = load_domain(world.domain)
    sim = domain.make_simulator(world)
    for method in ("true_state", "perceive", "execute", "primitives"):
        assert callable(getattr(sim, method, None)), f"{world.domain}: no {method}()"
    assert sim.world is world
    assert sim.primitives() == domain.primitives
    assert isinstance(sim.pose, Pose)
    assert world.static_state() <= sim.perceive()
    refused = sim.execute(TaskCall("no-such-primitive"))
    assert not refused.ok and refused.reason


def test_beliefs_are_a_subset_of_the_truth(world: World) -> None:
    sim = load_domain(world.domain).make_simulator(world)
    assert sim.perceive() <= sim.true_state()


# --- every primitive once -----------------------------------------------------------------------


@dataclass(frozen=True)
class Exercise:
    """A way to do one model's task: a plan that makes it possible, then the call."""

    plan: tuple[TaskCall, ...]
    call: TaskCall


def _entity_part(model: ActionModel) -> ActionModel:
    """The model over its entity arguments only: what grounding and search can bind."""
    return replace(model, params=tuple(p for p in model.params if p.kind == "entity"))


def _with_values(model: ActionModel, binding: dict[str, str]) -> Iterator[dict[str, str]]:
    """The binding of the entity arguments, with the values in VALUES for the others."""
    others = [p for p in model.params if p.kind != "entity"]
    for values in itertools.product(*(VALUES[p.kind] for p in others)):
        yield {**binding, **{p.var: v for p, v in zip(others, values, strict=True)}}


def _steps_now(model: ActionModel, beliefs: State) -> Iterator[Step]:
    """Ground steps of the model possible in the beliefs; arguments that are not entities
    take the values in VALUES."""
    for b in bindings(_entity_part(model), beliefs):
        for full in _with_values(model, b):
            step = ground(model, full, beliefs)
            if step.applicable(beliefs):
                yield step


def exercises(domain: Domain, model: ActionModel, beliefs: State) -> Iterator[Exercise]:
    """Calls of the model to try: possible now, or after a plan found with the models (a
    model with arguments that are not entities, such as a text to say to someone, is
    grounded over its entity arguments, then given the values in VALUES)."""
    now = list(_steps_now(model, beliefs))
    for step in now:
        yield Exercise((), step.call)
    if now:
        return
    part = _entity_part(model)
    for step in ground_reachable((*domain.models, part), beliefs):
        binding = part.binding_for(step.call) if step.call.name == model.name else None
        if binding is None or any(
            replace(lit, positive=not lit.positive) in step.pre for lit in step.pre
        ):
            continue  # not this model's, or never possible (pouring the mug into itself)
        found = search(beliefs, step.pre, domain.models, PLAN_DEPTH, PLAN_NODES)
        if found.found:
            for full in _with_values(model, binding):
                yield Exercise(tuple(s.call for s in found.plan), model.call(full))


def _predicted_changes_happen(step: Step, before: State, after: State) -> None:
    """Each atom the model's step adds is perceived after it, and each ground atom it
    deletes is not. (A delete with a wildcard, such as visible(_) when the robot leaves a
    room, only says what the agent can no longer count on.)"""
    add, delete, _ = step.effects_in(before)
    for a in add:
        assert a in after, f"{step.call}: the model adds {a}, which is not perceived after it"
    for d in delete:
        if WILDCARD in d.args or d in add:
            continue
        assert d not in after, f"{step.call}: the model deletes {d}, but it is perceived after it"


def _try(domain: Domain, world: World, ex: Exercise) -> tuple[Simulator, State, Outcome]:
    """Run the plan (which the world must accept) then the call, in a new simulator: the
    simulator, the beliefs before the call, and the call's outcome."""
    sim = domain.make_simulator(world)
    library = ModelLibrary(domain.models)
    # A find the world says is missing where the robot is: the agent's search is part of it.
    finder = Finder(sim, domain.models, sim.perceive)
    for call in ex.plan:
        before = sim.perceive()
        step = library.step(call, before)
        assert step is not None, f"{call} was planned but the models say it is not possible"
        outcome = finder.execute(call, before)
        assert outcome.ok, f"{call} was planned with the models, but the world says: {outcome}"
        _predicted_changes_happen(step, before, sim.perceive())
    before = sim.perceive()
    return sim, before, finder.execute(ex.call, before)


def sentence(domain: Domain, world: World, call: TaskCall) -> str:
    """The call in the domain's words: its lexicon's phrase template, or (as the agent does
    without one) the task's name followed by its arguments and their prepositions."""
    template = domain.lexicon.phrase(call.name, tuple(a.role for a in call.args))
    if template is None:
        template = " ".join(
            [call.name.replace("-", " ")]
            + [f"{a.role} {{{i}}}" if a.role else f"{{{i}}}" for i, a in enumerate(call.args)]
        )
    shown = [
        world.entities[a.value].describe()
        if a.kind == "entity"
        else (f"'{a.value}'" if a.kind == "text" else a.value)
        for a in call.args
    ]
    text = template.format(*shown)
    return text[0].upper() + text[1:] + "."


def test_every_model_of_every_primitive_runs_once_in_the_world(world: World) -> None:
    """For each action model, some call the models say is possible (now or after a plan)
    is accepted by the world; the changes the model predicts are perceived; the beliefs stay
    a subset of the truth; and the call, said in the lexicon's words, means the same call."""
    domain = load_domain(world.domain)
    start = domain.make_simulator(world).perceive()
    interpreter = Interpreter(world, domain.lexicon, domain.models, dict)
    library = ModelLibrary(domain.models)
    for model in domain.models:
        accepted = None
        tried: list[str] = []
        for ex in itertools.islice(exercises(domain, model, start), 40):
            sim, before, outcome = _try(domain, world, ex)
            tried.append(f"{ex.call}: {outcome.reason or 'ok'}")
            if outcome.ok:
                accepted = ex.call
                break
        assert accepted is not None, (
            f"{domain.name}: no call of {model.signature} is accepted by the world; "
            f"tried {tried or 'nothing: the models never make it possible'}"
        )
        after = sim.perceive()
        step = library.step(accepted, before)
        assert step is not None
        _predicted_changes_happen(step, before, after)
        assert after <= sim.true_state()
        said = sentence(domain, world, accepted)
        frame = parse(said)
        assert isinstance(frame, CommandFrame), said
        meant = interpreter.command(frame, before, {})
        assert meant == Command(accepted, "primitive"), f"'{said}' means {meant}"


def test_every_model_has_a_verb(domain: Domain) -> None:
    """Each model's signature can be said: a verb names its task, and its phrase template
    (when there is one for its roles) has a place for every argument. That the words mean
    the model's call is checked on a real call above."""
    for model in domain.models:
        senses = [v for v in domain.lexicon.verbs if v.task == model.name]
        assert senses, f"{domain.name}: no [[verb]] has task = '{model.name}'"
        template = domain.lexicon.phrase(model.name, tuple(p.role for p in model.params))
        if template is not None:
            placeholders = set(re.findall(r"\{(\d+)\}", template))
            assert placeholders == {str(i) for i in range(len(model.params))}, template


def test_every_verb_names_a_primitive(domain: Domain) -> None:
    for verb in domain.lexicon.verbs:
        assert verb.task in domain.primitives, f"{domain.name}: verb for unknown '{verb.task}'"
        for word in verb.words:
            assert word == word.lower().strip() and word, f"{domain.name}: verb word {word!r}"


def test_the_beliefs_stay_true_while_the_robot_acts(world: World) -> None:
    """A walk of steps the models choose: every one is accepted, and the beliefs stay a
    subset of the truth."""
    domain = load_domain(world.domain)
    sim = domain.make_simulator(world)
    for _ in range(12):
        beliefs = sim.perceive()
        steps = [s for m in domain.models for s in itertools.islice(_steps_now(m, beliefs), 3)]
        changing = [s for s in steps if s.apply(beliefs) != beliefs] or steps
        if not changing:
            break
        step = sorted(changing, key=lambda s: str(s.call))[0]
        outcome = sim.execute(step.call)
        assert outcome.ok, f"{step.call}: the models say it is possible; the world: {outcome}"
        assert sim.perceive() <= sim.true_state()


# --- a taught task, repeated with no question --------------------------------------------------


def test_the_domain_gives_its_own_example_sentences(domain: Domain) -> None:
    for key, default in EXAMPLES.items():
        assert domain.lexicon.examples[key] != default, (
            f"{domain.name}: give an example '{key}' in the [examples] table of lexicon.toml"
        )


def test_the_example_command_is_a_primitive_the_world_does(world: World) -> None:
    domain = load_domain(world.domain)
    events = Agent(world=world).tell(domain.lexicon.examples["command"])
    assert [e.type for e in events[1:]] and all(e.type == "action" for e in events[1:]), events


def _other_argument(agent: Agent, task: str) -> str:
    """The example task with its first argument replaced by another visible thing with the
    same affordances (the one-argument facts the models' types and preconditions test)."""
    frame = parse(task)
    assert isinstance(frame, CommandFrame)
    np = next(a.value for a in frame.args if isinstance(a.value, NounPhrase))
    command = agent.interpreter.command(frame, agent.beliefs, {})
    assert isinstance(command, Command)
    named = set(command.call.entities())
    first = command.call.args[0].value
    tested = {
        lit.atom.pred
        for m in agent.domain.models
        for lit in m.pre
        if len(lit.atom.args) == 1 and lit.positive
    } | {t for m in agent.domain.models for p in m.params for t in p.types}
    static = agent.world.static_state()
    wanted = {a.pred for a in static if a.args == (first,) and a.pred in tested}
    visible = {a.args[0] for a in agent.beliefs if a.pred == "visible"}
    others = [
        e
        for e in sorted(agent.world.entities)
        if e not in named and e in visible and wanted <= {a.pred for a in static if a.args == (e,)}
    ]
    assert others, f"nothing like {first} to repeat '{task}' with"
    return task.replace(np.text, agent.world.entities[others[0]].describe())


def test_a_taught_task_is_repeated_with_no_question(world: World, tmp_path: Path) -> None:
    domain = load_domain(world.domain)
    task, goal = domain.lexicon.examples["task"], domain.lexicon.examples["goal"]
    memory = Memory(tmp_path / "memory.sqlite")
    teacher = Agent(world=world, memory=memory)
    asked = [e.text for e in teacher.tell(task) if e.type == "question"]
    assert asked == ["What is the goal or first subtask?"]
    taught = teacher.tell(goal)
    assert [e.type for e in taught if e.type in ("question", "error")] == [], taught
    assert taught[-1].text == "I am ready for a new task."
    assert any(e.type == "action" for e in taught)

    # the same task on another argument, in a new world, with the same memory
    agent = Agent(world=world, memory=memory)
    again = _other_argument(agent, task)
    frame = parse(again)
    assert isinstance(frame, CommandFrame)
    command = agent.interpreter.command(frame, agent.beliefs, {})
    assert isinstance(command, Command) and command.kind == "learned", command
    tcn = agent.tcns[command.call.signature]
    binding = elaborate(tcn, command.call, agent.beliefs)
    assert not isinstance(binding, Unbound)
    events = agent.tell(again)
    assert [e.type for e in events if e.type in ("question", "error")] == [], events
    assert any(e.type == "action" for e in events)
    assert events[-1].text == "I am ready for a new task."
    assert tcn.goal is not None
    assert all(lit.substitute(binding).holds(agent.state) for lit in tcn.goal)


# --- docs/domains.md ----------------------------------------------------------------------------

DOC = ROOT / "docs" / "domains.md"
FENCE = re.compile(r"^```(\w+)\n(.*?)^```", re.MULTILINE | re.DOTALL)
QUOTE = re.compile(r"^# (src/teachable/\S+)( \(excerpt\))?\n")


def doc_blocks(kind: str) -> list[str]:
    return [body for k, body in FENCE.findall(DOC.read_text(encoding="utf-8")) if k == kind]


def _quoted(body: str) -> str | None:
    """A block that starts with `# src/teachable/<path>` quotes that file: the whole of it,
    or with `(excerpt)` a part; the text must be the file's, word for word."""
    m = QUOTE.match(body)
    if m is None:
        return None
    path = ROOT / m.group(1)
    text = path.read_text(encoding="utf-8")
    rest = body[m.end() :]
    if m.group(2):
        assert rest in text, f"docs/domains.md quotes {m.group(1)}, but the text differs"
    else:
        assert rest == text, f"docs/domains.md quotes all of {m.group(1)}, but it differs"
    return m.group(1)


def test_the_doc_has_toml_and_python_examples() -> None:
    assert len(doc_blocks("toml")) >= 3
    assert doc_blocks("python")


def test_toml_blocks_in_the_doc_are_valid(tmp_path: Path) -> None:
    """Each block parses; a world loads, a lexicon loads, action models load."""
    for n, body in enumerate(doc_blocks("toml")):
        quoted = _quoted(body)
        data = tomllib.loads(body)
        name = Path(quoted).name if quoted else ""
        if "domain" in data:
            parse_world(body, f"docs/domains.md block {n + 1}")
        elif name == "lexicon.toml" or {"verb", "relations"} & set(data):
            path = tmp_path / f"lexicon{n}.toml"
            path.write_text(body, encoding="utf-8")
            assert load_lexicon(path).verbs or not data.get("verb")
        else:
            path = tmp_path / f"models{n}.toml"
            path.write_text(body, encoding="utf-8")
            models = load_models(path)
            assert models and all(isinstance(m, ActionModel) for m in models)
            for table_name, table in data.items():
                model_from_data(table_name, table)


def test_python_blocks_in_the_doc_run() -> None:
    """Complete examples run; quoted excerpts are the file's text and are valid Python."""
    namespace: dict[str, object] = {}
    for body in doc_blocks("python"):
        quoted = _quoted(body)
        if quoted is None:
            exec(compile(body, str(DOC), "exec"), namespace)
            continue
        m = QUOTE.match(body)
        assert m is not None
        source = body[m.end() :]
        ast.parse(_dedent_methods(source))


def _dedent_methods(source: str) -> str:
    """An excerpt of methods of a class, made parseable on its own."""
    if source.startswith("    "):
        return "class _Excerpt:\n" + source
    return source


def test_the_doc_transcripts_are_what_the_agent_says() -> None:
    from teachable.cli import render

    found = doc_blocks("transcript")
    assert found
    for body in found:
        lines = body.splitlines()
        options = lines[0][2:].split() if lines[0].startswith("# ") else []
        lines = lines[1:] if options else lines
        world = DEFAULT_WORLD
        without: list[str] = []
        for opt, value in zip(options[::2], options[1::2], strict=True):
            if opt == "--world":
                world = value
            elif opt == "--without-model":
                without.append(value)
        agent = Agent(world=world, without_models=without)
        got: list[str] = []
        for line in lines:
            if line.startswith("> "):
                got.extend(render(e) for e in agent.tell(line[2:]))
        assert got == lines, "\n".join(got)
