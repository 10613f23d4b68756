"""The tabletop arm, taught through the same agent as the office robot: its world, its
dynamics (every primitive and its refusals), its models against its dynamics, and the three
kinds of task (goal-based, blended with a missing model, procedural) through `teachable run
--world tabletop` and the API. Learned tasks stay in the memory of their domain."""

from __future__ import annotations

import json
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
from conftest import actions, json_actions, json_questions, questions, run_script, tell_all
from hypothesis import example, given, settings
from hypothesis import strategies as st

from teachable import Agent
from teachable.cli import main
from teachable.domains import load_domain
from teachable.domains.tabletop.dynamics import TabletopSimulator
from teachable.domains.worlds import find_world
from teachable.language.grounding import (
    Concept,
    Grounded,
    Grounding,
    Unseen,
    ground_noun_phrase,
)
from teachable.language.parser import parse_noun_phrase
from teachable.memory.store import Memory
from teachable.reasoning.library import ModelLibrary
from teachable.world.atoms import State, atom
from teachable.world.calls import Arg, TaskCall
from teachable.world.entities import SELF, World
from teachable.world.simulator import Outcome, Pose
from teachable.world.worldfile import load_world

GOAL_Q = "What is the goal or first subtask?"
NEXT_Q = "What do I do next?"
READY = "I am ready for a new task."
BLOCKS = ("red-block", "blue-block", "green-block", "yellow-block")
STACK = [
    "Stack the red block on the blue block.",
    "The goal is that the red block is on the blue block.",
]
STORE = [
    "Store the red block.",
    "The goal is that the red block is in the pantry and the pantry is closed.",
    "Open the pantry.",
]
SHOW = [
    "Show the blocks.",
    "Point to the red block.",
    "Point to the blue block.",
    "You are done.",
]
# Where the search may put the yellow block to clear the red one: the table or the garbage.
YELLOW_AWAY = {
    "put-down(yellow-block)",
    "put-down(yellow-block,table)",
    "put-down(yellow-block,garbage)",
}


@pytest.fixture(scope="module")
def world() -> World:
    return load_world(find_world("tabletop"))


@pytest.fixture
def sim(world: World) -> TabletopSimulator:
    return TabletopSimulator(world)


def call(name: str, *args: str, **roles: str) -> TaskCall:
    """call("put-down", "red-block", on="blue-block"): entity arguments."""
    return TaskCall(
        name, tuple(Arg("", a) for a in args) + tuple(Arg(r, v) for r, v in roles.items())
    )


def do(sim: TabletopSimulator, name: str, *args: str, **roles: str) -> Outcome:
    return sim.execute(call(name, *args, **roles))


def steps(sim: TabletopSimulator, *calls: TaskCall) -> None:
    for c in calls:
        outcome = sim.execute(c)
        assert outcome.ok, (c, outcome)


def facts(state: State) -> set[str]:
    return {str(a) for a in state}


# --- the world ----------------------------------------------------------------------------------


def test_the_world_is_found_by_name_and_belongs_to_the_tabletop(world: World) -> None:
    assert world.name == "tabletop" and world.domain == "tabletop"
    assert find_world("tabletop").parent == load_domain("tabletop").folder / "worlds"
    ids = set(world.entities)
    assert {*BLOCKS, "table", "pantry", "garbage", "workspace", SELF} <= ids
    assert [e.id for e in world.entities.values() if e.kind == "location"] == ["workspace"]


def test_the_blocks_have_colours_and_sizes(world: World) -> None:
    static = world.static_state()
    for block, colour in zip(BLOCKS, ("red", "blue", "green", "yellow"), strict=True):
        assert atom(colour, block) in static
        assert atom("block", block) in static
    sizes = {b: {p for p in ("large", "small") if atom(p, b) in static} for b in BLOCKS}
    assert all(len(s) == 1 for s in sizes.values())
    assert {"large", "small"} == set().union(*sizes.values())


def test_the_initial_state(sim: TabletopSimulator) -> None:
    truth = facts(sim.true_state())
    assert "on(yellow-block,red-block)" in truth
    for block in ("red-block", "blue-block", "green-block"):
        assert f"on({block},table)" in truth
    assert {"closed(pantry)", "in(pantry,workspace)", "in(garbage,workspace)"} <= truth
    assert "arm-free(self)" in truth
    assert sim.pose == Pose()


def test_everything_is_visible_and_clear_where_nothing_is_on_it(sim: TabletopSimulator) -> None:
    beliefs = facts(sim.perceive())
    for thing in (*BLOCKS, "table", "pantry", "garbage"):
        assert f"visible({thing})" in beliefs
    assert {"clear(yellow-block)", "clear(blue-block)", "clear(green-block)"} <= beliefs
    assert "clear(red-block)" not in beliefs  # the yellow block is on it
    assert "clear(table)" in beliefs  # the table always has room
    assert "clear(pantry)" not in beliefs  # not a surface
    assert sim.perceive() <= sim.true_state()


def test_what_is_in_the_closed_pantry_is_not_seen(sim: TabletopSimulator) -> None:
    steps(
        sim,
        call("open", "pantry"),
        call("pick-up", "green-block"),
        call("put-down", "green-block", **{"in": "pantry"}),
    )
    assert {"visible(green-block)", "in(green-block,pantry)"} <= facts(sim.perceive())
    steps(sim, call("close", "pantry"))
    seen = sim.perceive() - sim.world.static_state()
    assert not {a for a in seen if "green-block" in a.args}  # known to exist, but not seen
    assert {"in(green-block,pantry)", "clear(green-block)"} <= facts(sim.true_state())
    assert do(sim, "pick-up", "green-block") == Outcome(False, "I don't see the green block")
    assert do(sim, "point", "green-block") == Outcome(False, "I don't see the green block")


# --- the primitives -----------------------------------------------------------------------------


def test_pick_up_and_put_down_on_the_table(sim: TabletopSimulator) -> None:
    assert do(sim, "pick-up", "yellow-block").ok
    truth = facts(sim.true_state())
    assert {"grabbed(yellow-block)", "clear(red-block)"} <= truth
    assert "arm-free(self)" not in truth and "clear(yellow-block)" not in truth
    assert not any(a.startswith("on(yellow-block") for a in truth)
    assert do(sim, "put-down", "yellow-block").ok
    truth = facts(sim.true_state())
    assert {"on(yellow-block,table)", "clear(yellow-block)", "arm-free(self)"} <= truth


def test_stacking_covers_a_block(sim: TabletopSimulator) -> None:
    steps(sim, call("pick-up", "green-block"), call("put-down", "green-block", on="blue-block"))
    truth = facts(sim.true_state())
    assert "on(green-block,blue-block)" in truth and "clear(blue-block)" not in truth


def test_put_in_the_garbage_and_take_it_out_again(sim: TabletopSimulator) -> None:
    steps(
        sim,
        call("pick-up", "blue-block"),
        call("put-down", "blue-block", **{"in": "garbage"}),
    )
    assert {"in(blue-block,garbage)", "visible(blue-block)"} <= facts(sim.perceive())
    steps(sim, call("pick-up", "blue-block"))
    assert "in(blue-block,garbage)" not in facts(sim.true_state())


def test_open_close_and_point(sim: TabletopSimulator) -> None:
    assert do(sim, "open", "pantry").ok
    assert "open(pantry)" in facts(sim.perceive())
    assert do(sim, "close", "pantry").ok
    assert "closed(pantry)" in facts(sim.perceive())
    assert do(sim, "point", "red-block").ok and do(sim, "point", "garbage").ok
    assert sim.pointed == ["red-block", "garbage"]


def _holding_blue(sim: TabletopSimulator) -> None:
    steps(sim, call("pick-up", "blue-block"))


def _store_green(sim: TabletopSimulator) -> None:
    steps(
        sim,
        call("open", "pantry"),
        call("pick-up", "green-block"),
        call("put-down", "green-block", **{"in": "pantry"}),
        call("close", "pantry"),
    )


def _nothing(sim: TabletopSimulator) -> None:
    pass


@pytest.mark.parametrize(
    ("setup", "bad", "reason"),
    [
        (_nothing, call("pick-up", "red-block"), "the yellow block is on the red block"),
        (_holding_blue, call("pick-up", "green-block"), "I am holding the blue block"),
        (_holding_blue, call("pick-up", "blue-block"), "I am already holding the blue block"),
        (_nothing, call("pick-up", "table"), "the table can't be picked up"),
        (_nothing, call("pick-up", "pantry"), "the pantry can't be picked up"),
        (_store_green, call("pick-up", "green-block"), "I don't see the green block"),
        (_nothing, call("put-down", "red-block"), "I am not holding the red block"),
        (
            _holding_blue,
            call("put-down", "blue-block", on="red-block"),
            "the yellow block is on the red block",
        ),
        (
            _holding_blue,
            call("put-down", "blue-block", on="blue-block"),
            "I can't put the blue block on itself",
        ),
        (_holding_blue, call("put-down", "blue-block", on="pantry"), "the pantry is not a surface"),
        (
            _holding_blue,
            call("put-down", "blue-block", **{"in": "pantry"}),
            "the pantry is closed",
        ),
        (
            _holding_blue,
            call("put-down", "blue-block", **{"in": "red-block"}),
            "the red block is not a container",
        ),
        (
            _holding_blue,
            call("put-down", "blue-block", **{"in": "workspace"}),
            "the workspace is not a container",
        ),
        (_holding_blue, call("open", "pantry"), "I am holding the blue block"),
        (_nothing, call("close", "pantry"), "the pantry is already closed"),
        (_nothing, call("open", "garbage"), "the garbage can't be opened"),
        (_nothing, call("close", "red-block"), "the red block can't be closed"),
        (
            _nothing,
            call("point", "workspace"),
            "I can only point to things; the workspace is all around me",
        ),
        (_nothing, call("point", SELF), "I can't point to myself"),
        (_nothing, call("go-to", "workspace"), "I don't know how to do go-to(workspace)"),
        (_nothing, call("pick-up", "soda"), "I don't know what 'soda' is"),
        (_nothing, call("point", "red-block", to="blue-block"), "I don't know how to do"),
    ],
)
def test_refusals_in_the_robots_voice(
    sim: TabletopSimulator, setup: Callable[[TabletopSimulator], None], bad: TaskCall, reason: str
) -> None:
    setup(sim)
    before = sim.true_state()
    outcome = sim.execute(bad)
    assert not outcome.ok and outcome.reason.startswith(reason), outcome
    assert sim.true_state() == before


# --- the models agree with the dynamics ---------------------------------------------------------


def _all_calls(world: World) -> list[TaskCall]:
    things = sorted(e for e, ent in world.entities.items() if ent.kind != "robot")
    out = []
    for x in things:
        out += [call(name, x) for name in ("pick-up", "put-down", "open", "close", "point")]
        for y in things:
            out += [call("put-down", x, on=y), call("put-down", x, **{"in": y})]
    return out


def _check_models_against_world(sim: TabletopSimulator, calls: list[TaskCall]) -> None:
    """A call is possible by the models exactly when the world does it; what the models
    predict is what the arm then perceives (opening and closing the pantry aside, which
    also show or hide what is inside, blocks stacked there included)."""
    library = ModelLibrary(load_domain("tabletop").models)
    beliefs = sim.perceive()
    for c in calls:
        step = library.step(c, beliefs)
        trial = sim.copy()
        outcome = trial.execute(c)
        assert outcome.ok == (step is not None), (c, outcome, sorted(facts(beliefs)))
        if step is None:
            continue
        predicted, after = step.apply(beliefs), trial.perceive()
        if c.name in ("open", "close"):
            # Closing hides what is inside, and what stands on it: all that was seen of them.
            hidden = {a.args[0] for a in predicted - after if a.pred == "visible"}
            gone = {a for a in predicted - after if a.pred != "in" and a.args[0] not in hidden}
            assert gone == set(), (c, gone)
            # Opening shows what is inside: where each thing is, and how the things now seen
            # stand on each other ("on(blue-block, green-block)" in the pantry).
            shown = {a.args[0] for a in after - predicted if a.pred == "visible"}
            unforeseen = {
                a
                for a in after - predicted
                if a.pred not in {"in", "visible", "clear"} and a.args[0] not in shown
            }
            assert unforeseen == set(), (c, unforeseen)
        else:
            assert predicted == after, (c, predicted ^ after)
        assert after <= trial.true_state()


def test_the_models_agree_with_the_dynamics_at_the_start(
    sim: TabletopSimulator, world: World
) -> None:
    _check_models_against_world(sim, _all_calls(world))


@settings(max_examples=25, deadline=None)
@given(st.lists(st.integers(min_value=0, max_value=10_000), min_size=1, max_size=10))
@example([4559, 1048, 344, 0, 4228, 54])  # a block on another, both in the pantry, shut
@example([548, 503, 629, 0, 10000])  # a block shut in the pantry is no longer seen bare
def test_the_models_agree_with_the_dynamics_anywhere(choices: list[int]) -> None:
    world = load_world(find_world("tabletop"))
    sim = TabletopSimulator(world)
    calls = _all_calls(world)
    for choice in choices:
        accepted = [c for c in calls if sim.copy().execute(c).ok]
        sim.execute(accepted[choice % len(accepted)])
    _check_models_against_world(sim, calls)


# --- the dialogs, through `teachable run --world tabletop --json` -------------------------------


def utterances(result: dict[str, Any]) -> Iterator[tuple[str, list[dict[str, Any]]]]:
    """Each instructor line of a JSON transcript with the events that answered it."""
    current: tuple[str, list[dict[str, Any]]] | None = None
    for e in result["events"]:
        if e["type"] == "instructor":
            if current is not None:
                yield current
            current = (e["text"], [])
        elif current is not None:
            current[1].append(e)
    if current is not None:
        yield current


def test_goal_based_stack_through_the_cli(tmp_path: Path) -> None:
    lines = [*STACK, "Stack the green block on the yellow block."]
    result = run_script(tmp_path, lines, "--world", "tabletop", "--memory", ":memory:")
    assert json_questions(result) == [GOAL_Q]
    said = dict(utterances(result))
    first = json_actions({"events": said[STACK[1]]})
    assert first[0] == "pick-up(yellow-block)"
    assert first[1] in YELLOW_AWAY
    assert first[2:] == ["pick-up(red-block)", "put-down(red-block,blue-block)"]
    assert json_actions({"events": said[lines[2]]}) == [
        "pick-up(green-block)",
        "put-down(green-block,yellow-block)",
    ]
    assert {"on(red-block,blue-block)", "on(green-block,yellow-block)"} <= set(result["state"])
    assert [e["text"] for e in result["events"] if e["type"] == "message"] == [READY, READY]


def test_the_goal_can_be_given_as_the_first_instruction_only(tmp_path: Path) -> None:
    """No subtask is named: the agent plans to move the yellow block away by itself."""
    agent = Agent(world="tabletop")
    events = tell_all(agent, STACK)
    assert questions(events) == [GOAL_Q]
    assert [e.type for e in events].count("error") == 0
    assert "on(red-block,blue-block)" in facts(agent.state)
    assert "on(yellow-block,red-block)" not in facts(agent.state)


def test_blended_store_without_the_model_of_open_through_the_cli(tmp_path: Path) -> None:
    lines = [*STORE, "Store the green block."]
    result = run_script(
        tmp_path, lines, "--world", "tabletop", "--without-model", "open", "--memory", ":memory:"
    )
    said = dict(utterances(result))
    assert json_questions({"events": said[STORE[0]]}) == [GOAL_Q]
    # no model says what opening does: the search fails, and the agent asks
    assert [e["type"] for e in said[STORE[1]]] == ["question"]
    assert json_questions({"events": said[STORE[1]]}) == [NEXT_Q]
    taught = json_actions({"events": said[STORE[2]]})
    assert taught[:2] == ["open(pantry)", "pick-up(yellow-block)"]
    assert taught[2] in YELLOW_AWAY
    assert taught[3:] == ["pick-up(red-block)", "put-down(red-block,pantry)", "close(pantry)"]
    assert json_questions({"events": said[lines[3]]}) == []
    assert json_actions({"events": said[lines[3]]}) == [
        "open(pantry)",
        "pick-up(green-block)",
        "put-down(green-block,pantry)",
        "close(pantry)",
    ]
    state = set(result["state"])
    assert {"in(red-block,pantry)", "in(green-block,pantry)", "closed(pantry)"} <= state
    assert json_questions(result) == [GOAL_Q, NEXT_Q]


def test_blended_store_learns_a_procedural_subgoal_then_a_policy() -> None:
    agent = Agent(world="tabletop", without_models=["open"])
    tell_all(agent, STORE)
    (store,) = agent.learned_tasks()
    assert store.name == "store"
    first, second = store.subgoals
    assert first.perform is not None and str(first.perform) == "open(?arg2)"
    assert second.atoms == store.goal and second.perform is None
    assert [s.description for s in store.implicit_slots] == [("pantry",)]
    shown = agent.show("store")
    assert shown is not None and "then do pick-up(e1)" in shown


def test_procedural_show_through_the_cli(tmp_path: Path) -> None:
    lines = [*SHOW, "Show the blocks."]
    result = run_script(tmp_path, lines, "--world", "tabletop", "--memory", ":memory:")
    assert json_questions(result) == [GOAL_Q, NEXT_Q, NEXT_Q]
    said = list(utterances(result))
    assert json_actions({"events": said[-1][1]}) == ["point(red-block)", "point(blue-block)"]
    assert json_questions({"events": said[-1][1]}) == []
    assert said[-1][1][-1]["text"] == READY


def test_procedural_show_is_kept_as_constants() -> None:
    agent = Agent(world="tabletop")
    tell_all(agent, SHOW)
    (show,) = agent.learned_tasks()
    assert [str(sg.perform) for sg in show.subgoals] == ["point(red-block)", "point(blue-block)"]
    assert show.goal is None
    assert show.slots[0].kind == "concept"


def test_the_transcript_in_words(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    script = tmp_path / "stack.txt"
    script.write_text("\n".join([*STACK, "Point to the green block."]) + "\n", encoding="utf-8")
    assert main(["run", str(script), "--world", "tabletop", "--memory", ":memory:"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[:3] == [f"> {STACK[0]}", GOAL_Q, f"> {STACK[1]}"]
    assert out[3] == "  (I pick up the yellow block.)"
    assert out[-4:] == [
        "  (I put the red block on the blue block.)",
        READY,
        "> Point to the green block.",
        "  (I point to the green block.)",
    ]


def test_json_output_is_one_object(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    script = tmp_path / "pick.txt"
    script.write_text("Pick up the green block.\n", encoding="utf-8")
    assert main(["run", str(script), "--world", "tabletop", "--memory", ":memory:", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert json_actions(result) == ["pick-up(green-block)"]
    assert "grabbed(green-block)" in result["state"]


# --- what the agent says and does with the arm's words ------------------------------------------


def test_a_named_subtask_in_a_task_first_makes_its_preconditions_hold() -> None:
    """Told to pick up the red block, while teaching or outside any task, the agent moves the
    yellow block off it first."""
    agent = Agent(world="tabletop")
    events = agent.tell("Pick up the red block.")
    top = actions(events)
    assert top[0] == "pick-up(yellow-block)" and top[1] in YELLOW_AWAY
    assert top[2:] == ["pick-up(red-block)"]
    agent = Agent(world="tabletop")
    tell_all(agent, ["Fetch the red block.", "Pick up the red block."])
    done = actions(agent.transcript)
    assert done[0] == "pick-up(yellow-block)" and done[1] in YELLOW_AWAY
    assert done[2:] == ["pick-up(red-block)"]
    assert agent.transcript[-2].text == "I pick up the red block."


@pytest.mark.parametrize(
    ("line", "text"),
    [
        (
            "Put the yellow block on top of the green block.",
            "I put the yellow block on the green block.",
        ),
        ("Put the yellow block into the garbage.", "I put the yellow block in the garbage."),
        ("Drop the yellow block.", "I put down the yellow block."),
        ("Point at the garbage.", "I point to the garbage."),
        ("Open the cupboard.", "I open the pantry."),
    ],
)
def test_sentence_forms(line: str, text: str) -> None:
    agent = Agent(world="tabletop")
    if line.startswith(("Put", "Drop")):
        assert actions(agent.tell("Lift the yellow block.")) == ["pick-up(yellow-block)"]
    events = agent.tell(line)
    assert [e.type for e in events].count("error") == 0, events
    assert [e.text for e in events if e.type == "action"] == [text]


def test_refusals_reach_the_instructor_in_words() -> None:
    agent = Agent(world="tabletop")
    events = agent.tell("Pick up the table.")
    assert [e.text for e in events if e.type == "error"] == [
        "I can't pick up the table: the table can't be picked up."
    ]
    events = agent.tell("Point to the workspace.")
    assert [e.text for e in events if e.type == "error"] == [
        "I can't point to the workspace: I can only point to things; "
        "the workspace is all around me."
    ]


def test_a_goal_about_the_arm_and_clear_blocks() -> None:
    agent = Agent(world="tabletop")
    tell_all(agent, ["Uncover the red block.", "The goal is that the red block is clear."])
    assert "clear(red-block)" in facts(agent.state)
    tell_all(agent, ["Hold the blue block.", "The goal is that you are holding the blue block."])
    assert "grabbed(blue-block)" in facts(agent.state)


def test_a_size_names_two_blocks_and_the_agent_asks_which() -> None:
    agent = Agent(world="tabletop")
    assert questions(agent.tell("Point to the large block.")) == [
        "Which one do you mean: the blue block or the red block?"
    ]
    assert actions(agent.tell("the blue one")) == ["point(blue-block)"]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("the blocks", Concept("blocks")),
        ("the red blocks", Concept("red-blocks")),
        ("the unicorns", None),  # nothing of that kind here: "I don't see ..."
        ("the red block", Grounded("red-block")),
    ],
)
def test_a_plural_of_a_known_kind_is_a_concept(
    world: World, text: str, expected: Grounding | None
) -> None:
    np = parse_noun_phrase(text)
    got = ground_noun_phrase(np, world.entities, set(world.entities), {"block", "blocks"})
    assert got == (expected if expected is not None else Unseen(np))


def test_help_texts_use_the_arms_examples() -> None:
    events = Agent(world="tabletop").tell("You are done.")
    assert "Stack the red block on the blue block." in events[-1].text


# --- learned tasks stay in the memory of their domain -------------------------------------------


def test_tasks_taught_in_the_office_are_not_known_on_the_table(tmp_path: Path) -> None:
    path = tmp_path / "memory.sqlite"
    office = Agent(world="office", memory=path)
    tell_all(office, ["Discard the soda.", "The goal is that the soda is in the garbage."])
    assert [t.name for t in office.learned_tasks()] == ["discard"]
    office.memory.close()

    table = Agent(world="tabletop", memory=path)
    assert table.learned_tasks() == []
    events = table.tell("Discard the red block.")
    assert questions(events) == [GOAL_Q]  # a new task here, even with the same name
    tell_all(table, ["The goal is that the red block is in the garbage."])
    assert "in(red-block,garbage)" in facts(table.state)
    table.memory.close()

    memory = Memory(path)
    by_domain = {(t.domain, t.name) for t in memory.all_tcns()}
    assert by_domain == {("office", "discard"), ("tabletop", "discard")}
    office_rules = {r.action.name for r in memory.policy("office")}
    assert "approach" in office_rules  # the office policy still has its own steps
    assert all(r.action.name != "approach" for r in memory.policy("tabletop"))
    memory.close()

    again = Agent(world="office", memory=path)
    assert questions(again.tell("Discard the mug.")) == []
    assert "in(mug,garbage)" in facts(again.state)
