"""The office robot's true dynamics: perception and every primitive, with its refusals."""

from __future__ import annotations

from collections import Counter

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from teachable.domains.office.dynamics import OfficeSimulator
from teachable.domains.worlds import find_world
from teachable.world.atoms import atom
from teachable.world.calls import Arg, TaskCall
from teachable.world.entities import SELF, World
from teachable.world.simulator import Outcome, Pose, Simulator
from teachable.world.worldfile import load_world

OK = Outcome(ok=True)


@pytest.fixture(scope="module")
def world() -> World:
    return load_world(find_world("office"))


@pytest.fixture
def sim(world: World) -> OfficeSimulator:
    return OfficeSimulator(world)


def call(name: str, *args: str, **roles: str) -> TaskCall:
    """call("put-down", "soda", in_="garbage"): entity arguments; a trailing _ is dropped."""
    return TaskCall(
        name,
        tuple(Arg("", a) for a in args) + tuple(Arg(r.rstrip("_"), v) for r, v in roles.items()),
    )


def do(sim: OfficeSimulator, name: str, *args: str, **roles: str) -> Outcome:
    return sim.execute(call(name, *args, **roles))


def steps(sim: OfficeSimulator, *calls: TaskCall) -> None:
    for c in calls:
        outcome = sim.execute(c)
        assert outcome.ok, (c, outcome)


def refused(reason: str) -> Outcome:
    return Outcome(ok=False, reason=reason)


def test_is_a_simulator(sim: OfficeSimulator) -> None:
    s: Simulator = sim
    assert s.primitives() == {
        "pick-up",
        "put-down",
        "approach",
        "go-to",
        "find",
        "give",
        "say",
        "open",
        "close",
        "drive",
        "turn",
        "rotate",
        "face",
        "scan",
        "explore",
        "press",
        "switch-on",
        "switch-off",
        "pour",
        "fill",
        "wait",
    }
    assert s.pose == Pose()
    assert sim.trail == ["kitchen"]


# --- Perception --------------------------------------------------------------------------------


def test_soda_is_visible_in_the_kitchen_at_start(sim: OfficeSimulator) -> None:
    beliefs = sim.perceive()
    assert atom("visible", "soda") in beliefs
    assert atom("in", "soda", "kitchen") in beliefs
    assert atom("at", SELF, "kitchen") in beliefs
    assert atom("arm-free", SELF) in beliefs
    assert atom("on", "package", "table") in beliefs
    assert atom("closed", "fridge") in beliefs
    assert atom("visible", "soda") in sim.true_state()


def test_the_milk_is_hidden_until_the_fridge_is_opened(sim: OfficeSimulator) -> None:
    assert atom("visible", "milk") not in sim.perceive()
    assert atom("in", "milk", "fridge") not in sim.perceive()
    assert atom("in", "milk", "fridge") in sim.true_state()
    assert atom("visible", "fridge") in sim.perceive()
    steps(sim, call("approach", "fridge"), call("open", "fridge"))
    assert atom("visible", "milk") in sim.perceive()
    assert atom("in", "milk", "fridge") in sim.perceive()
    assert atom("open", "fridge") in sim.perceive()


def test_david_is_not_visible_from_the_kitchen(sim: OfficeSimulator) -> None:
    beliefs = sim.perceive()
    assert atom("visible", "david") not in beliefs
    assert atom("in", "david", "main-office") not in beliefs
    assert atom("in", "david", "main-office") in sim.true_state()
    # but the agent knows who David is, and the building's map
    assert atom("person", "david") in beliefs
    assert atom("connected", "kitchen", "hallway") in beliefs


def test_nothing_is_perceived_of_unseen_things(sim: OfficeSimulator) -> None:
    for s in (sim, _moved(sim)):
        beliefs = s.perceive()
        visible = {a.args[0] for a in beliefs if a.pred == "visible"}
        for a in beliefs:
            if a.pred in ("in", "on", "open", "closed", "holding", "contains", "switched-off"):
                assert a.args[0] in visible, a
        assert beliefs <= s.true_state()


def _moved(sim: OfficeSimulator) -> OfficeSimulator:
    steps(
        sim,
        call("pick-up", "package"),
        call("go-to", "main-office"),
        call("give", "package", to="david"),
    )
    return sim


def test_leaving_a_room_forgets_where_its_things_are(sim: OfficeSimulator) -> None:
    steps(sim, call("go-to", "hallway"))
    beliefs = sim.perceive()
    assert atom("in", "soda", "kitchen") not in beliefs
    assert atom("visible", "soda") not in beliefs
    assert atom("at", SELF, "hallway") in beliefs


def test_locations_and_the_robot_are_never_visible(sim: OfficeSimulator) -> None:
    visible = {a.args[0] for a in sim.true_state() if a.pred == "visible"}
    assert visible == {
        *("soda", "garbage", "fridge", "table", "package", "pantry", "mug"),
        *("water-cooler", "water", "blue-button", "coffee-machine", "coffee", "sink"),
        "kitchen-light",
    }


def test_what_the_robot_holds_and_what_visible_persons_hold_is_visible(
    sim: OfficeSimulator,
) -> None:
    steps(sim, call("pick-up", "package"), call("go-to", "main-office"))
    assert atom("visible", "package") in sim.perceive()
    assert atom("grabbed", "package") in sim.perceive()
    steps(sim, call("give", "package", to="david"))
    assert atom("holding", "david", "package") in sim.perceive()
    assert atom("visible", "package") in sim.perceive()
    steps(sim, call("go-to", "hallway"))
    assert atom("visible", "package") not in sim.perceive()
    assert atom("holding", "david", "package") not in sim.perceive()
    assert atom("holding", "david", "package") in sim.true_state()


# --- pick-up -----------------------------------------------------------------------------------


def test_pick_up(sim: OfficeSimulator) -> None:
    assert do(sim, "pick-up", "soda") == OK
    state = sim.true_state()
    assert atom("grabbed", "soda") in state
    assert atom("in", "soda", "kitchen") not in state
    assert atom("arm-free", SELF) not in state
    assert atom("visible", "soda") in state


def test_pick_up_from_a_surface(sim: OfficeSimulator) -> None:
    assert do(sim, "pick-up", "package") == OK
    assert atom("on", "package", "table") not in sim.true_state()


def test_pick_up_while_holding_something_else(sim: OfficeSimulator) -> None:
    steps(sim, call("go-to", "copy-room"), call("pick-up", "stapler"), call("go-to", "kitchen"))
    assert do(sim, "pick-up", "soda") == refused("I am holding the stapler")
    assert atom("in", "soda", "kitchen") in sim.true_state()


@pytest.mark.parametrize(
    ("thing", "reason"),
    [
        ("stapler", "I don't see the stapler"),
        ("milk", "I don't see the milk"),
        ("table", "the table can't be picked up"),
        ("fridge", "the fridge can't be picked up"),
        ("david", "David can't be picked up"),
        ("kitchen", "the kitchen can't be picked up"),
    ],
)
def test_pick_up_refusals(sim: OfficeSimulator, thing: str, reason: str) -> None:
    before = sim.true_state()
    assert do(sim, "pick-up", thing) == refused(reason)
    assert sim.true_state() == before


def test_pick_up_twice(sim: OfficeSimulator) -> None:
    steps(sim, call("pick-up", "soda"))
    assert do(sim, "pick-up", "soda") == refused("I am already holding the soda")


def test_pick_up_what_a_person_holds(sim: OfficeSimulator) -> None:
    _moved(sim)
    assert do(sim, "pick-up", "package") == refused("David is holding the package")


# --- put-down ----------------------------------------------------------------------------------


def test_put_down_in_the_room(sim: OfficeSimulator) -> None:
    steps(sim, call("pick-up", "soda"), call("go-to", "hallway"))
    assert do(sim, "put-down", "soda") == OK
    state = sim.true_state()
    assert atom("in", "soda", "hallway") in state
    assert atom("grabbed", "soda") not in state
    assert atom("arm-free", SELF) in state


def test_put_the_soda_in_the_garbage_needs_near(sim: OfficeSimulator) -> None:
    steps(sim, call("pick-up", "soda"))
    assert do(sim, "put-down", "soda", in_="garbage") == refused("I am not near the garbage")
    assert do(sim, "approach", "garbage") == OK
    assert do(sim, "put-down", "soda", in_="garbage") == OK
    state = sim.true_state()
    assert atom("in", "soda", "garbage") in state
    assert atom("arm-free", SELF) in state
    assert atom("visible", "soda") in state  # the garbage is always open


def test_put_down_into_the_closed_pantry_is_refused(sim: OfficeSimulator) -> None:
    steps(sim, call("pick-up", "soda"), call("approach", "pantry"))
    assert do(sim, "put-down", "soda", in_="pantry") == refused("the pantry is closed")
    steps(sim, call("open", "pantry"), call("put-down", "soda", in_="pantry"))
    assert atom("in", "soda", "pantry") in sim.true_state()


def test_put_down_on_the_table(sim: OfficeSimulator) -> None:
    steps(sim, call("pick-up", "soda"), call("approach", "table"))
    assert do(sim, "put-down", "soda", on="table") == OK
    assert atom("on", "soda", "table") in sim.true_state()


def test_put_down_in_the_current_room_by_name(sim: OfficeSimulator) -> None:
    steps(sim, call("pick-up", "soda"))
    assert do(sim, "put-down", "soda", in_="hallway") == refused("I am not in the hallway")
    assert do(sim, "put-down", "soda", in_="kitchen") == OK
    assert atom("in", "soda", "kitchen") in sim.true_state()


@pytest.mark.parametrize(
    ("role", "place", "reason"),
    [
        ("in", "table", "the table is not a container"),
        ("on", "fridge", "the fridge is not a surface"),
        ("on", "kitchen", "the kitchen is not a surface"),
        ("in", "box", "I don't see the box"),
        ("on", "desk", "I don't see the desk"),
    ],
)
def test_put_down_refusals(sim: OfficeSimulator, role: str, place: str, reason: str) -> None:
    steps(sim, call("pick-up", "soda"))
    if place in ("table", "fridge"):
        steps(sim, call("approach", place))
    before = sim.true_state()
    assert do(sim, "put-down", "soda", **{role: place}) == refused(reason)
    assert sim.true_state() == before


def test_put_down_what_is_not_held(sim: OfficeSimulator) -> None:
    assert do(sim, "put-down", "soda") == refused("I am not holding the soda")
    steps(sim, call("approach", "garbage"))
    assert do(sim, "put-down", "soda", in_="garbage") == refused("I am not holding the soda")


def test_put_a_container_in_itself(sim: OfficeSimulator) -> None:
    steps(sim, call("go-to", "conference-room"), call("pick-up", "box"), call("approach", "box"))
    assert do(sim, "put-down", "box", in_="box") == refused("I can't put the box in itself")


# --- approach, go-to ---------------------------------------------------------------------------


def test_approach_replaces_near(sim: OfficeSimulator) -> None:
    assert do(sim, "approach", "soda") == OK
    assert atom("near", SELF, "soda") in sim.true_state()
    assert do(sim, "approach", "garbage") == OK
    nears = [a for a in sim.true_state() if a.pred == "near"]
    assert nears == [atom("near", SELF, "garbage")]


def test_approach_refusals(sim: OfficeSimulator) -> None:
    assert do(sim, "approach", "david") == refused("I don't see David")
    assert do(sim, "approach", "milk") == refused("I don't see the milk")
    assert do(sim, "approach", "kitchen") == refused("the kitchen is a location; I can go to it")


def test_go_to_walks_through_the_hallway(sim: OfficeSimulator) -> None:
    steps(sim, call("approach", "soda"))
    outcome = do(sim, "go-to", "copy-room")
    assert outcome == Outcome(ok=True, path=("hallway", "copy-room"))
    state = sim.true_state()
    assert atom("at", SELF, "copy-room") in state
    assert atom("at", SELF, "kitchen") not in state
    assert not any(a.pred == "near" for a in state)
    assert sim.trail == ["kitchen", "hallway", "copy-room"]
    assert {"stapler", "papers", "printer"} <= {a.args[0] for a in state if a.pred == "visible"}


def test_go_to_where_the_robot_is(sim: OfficeSimulator) -> None:
    steps(sim, call("approach", "soda"))
    before = sim.true_state()
    assert do(sim, "go-to", "kitchen") == OK
    assert sim.true_state() == before
    assert sim.trail == ["kitchen"]


def test_go_to_refuses_what_is_not_a_location(sim: OfficeSimulator) -> None:
    assert do(sim, "go-to", "soda") == refused("the soda is not a location")
    assert do(sim, "go-to", "david") == refused("David is not a location")


# --- find --------------------------------------------------------------------------------------


def test_find_looks_only_where_the_robot_is(sim: OfficeSimulator) -> None:
    """The world's find does not know where to go: it says what is missing here, changing
    nothing, and the agent looks for it (teachable/finding.py, tests/test_find.py)."""
    before = sim.true_state()
    assert do(sim, "find", "david") == Outcome(
        ok=False, reason="I don't see David here", missing="david"
    )
    assert sim.true_state() == before and sim.trail == ["kitchen"]
    steps(sim, call("go-to", "main-office"))
    assert do(sim, "find", "david") == OK


def test_find_opens_nothing(sim: OfficeSimulator) -> None:
    """The milk in the closed fridge is not in view, and find does not open the fridge."""
    assert do(sim, "find", "milk").missing == "milk"
    assert atom("closed", "fridge") in sim.true_state()
    steps(sim, call("approach", "fridge"), call("open", "fridge"))
    assert do(sim, "find", "milk") == OK
    assert do(sim, "pick-up", "milk") == OK


def test_find_what_is_visible_changes_nothing(sim: OfficeSimulator) -> None:
    steps(sim, call("approach", "garbage"))
    before = sim.true_state()
    assert do(sim, "find", "soda") == OK
    assert sim.true_state() == before


def test_find_what_a_person_holds(sim: OfficeSimulator) -> None:
    _moved(sim)
    steps(sim, call("go-to", "kitchen"))
    assert do(sim, "find", "package").missing == "package"
    steps(sim, call("go-to", "main-office"))
    assert do(sim, "find", "package") == OK
    assert atom("holding", "david", "package") in sim.perceive()


def test_find_a_location_is_go_to(sim: OfficeSimulator) -> None:
    assert do(sim, "find", "conference-room") == Outcome(
        ok=True, path=("hallway", "conference-room")
    )
    assert atom("visible", "bethany") in sim.perceive()


def test_find_myself(sim: OfficeSimulator) -> None:
    assert do(sim, "find", SELF) == refused("I can't find myself")


# --- give --------------------------------------------------------------------------------------


def test_give_the_package_to_david(sim: OfficeSimulator) -> None:
    steps(sim, call("pick-up", "package"), call("go-to", "main-office"))
    assert do(sim, "give", "package", to="david") == OK
    state = sim.true_state()
    assert atom("holding", "david", "package") in state
    assert atom("grabbed", "package") not in state
    assert atom("arm-free", SELF) in state
    assert atom("holding", "david", "package") in sim.perceive()


def test_give_refusals(sim: OfficeSimulator) -> None:
    assert do(sim, "give", "package", to="david") == refused("I am not holding the package")
    steps(sim, call("pick-up", "package"))
    assert do(sim, "give", "package", to="david") == refused("I don't see David")
    assert do(sim, "give", "package", to="table") == refused("the table is not a person")


# --- open, close -------------------------------------------------------------------------------


def test_open_and_close_the_fridge(sim: OfficeSimulator) -> None:
    assert do(sim, "open", "fridge") == refused("I am not near the fridge")
    steps(sim, call("approach", "fridge"))
    assert do(sim, "open", "fridge") == OK
    state = sim.true_state()
    assert atom("open", "fridge") in state
    assert atom("closed", "fridge") not in state
    assert atom("visible", "milk") in state
    assert do(sim, "open", "fridge") == refused("the fridge is already open")
    assert do(sim, "close", "fridge") == OK
    state = sim.true_state()
    assert atom("closed", "fridge") in state
    assert atom("open", "fridge") not in state
    assert atom("visible", "milk") not in state
    assert do(sim, "close", "fridge") == refused("the fridge is already closed")


def test_open_refusals(sim: OfficeSimulator) -> None:
    steps(sim, call("approach", "garbage"))
    assert do(sim, "open", "garbage") == refused("the garbage can't be opened")
    assert do(sim, "close", "garbage") == refused("the garbage can't be closed")
    # what is already so is said before what is out of reach: nothing to do either way
    assert do(sim, "close", "pantry") == refused("the pantry is already closed")
    assert do(sim, "open", "pantry") == refused("I am not near the pantry")


# --- say, drive, turn --------------------------------------------------------------------------


def test_say_changes_nothing(sim: OfficeSimulator) -> None:
    before = sim.true_state()
    assert sim.execute(TaskCall("say", (Arg("", "This is the kitchen.", "text"),))) == OK
    assert sim.true_state() == before
    assert sim.said == ["This is the kitchen."]


def drive(direction: str, distance: str) -> TaskCall:
    return TaskCall("drive", (Arg("", direction, "concept"), Arg("", distance, "number")))


def turn(direction: str) -> TaskCall:
    return TaskCall("turn", (Arg("", direction, "concept"),))


def test_drive_and_turn(sim: OfficeSimulator) -> None:
    before = sim.true_state()
    steps(sim, drive("forward", "2"))
    assert sim.pose == Pose(2.0, 0.0, 0.0)
    steps(sim, turn("left"), drive("forward", "1.5"))
    assert sim.pose == Pose(2.0, 1.5, 90.0)
    steps(sim, turn("around"))
    assert sim.pose.heading == 270.0
    steps(sim, drive("backward", "1.5"), turn("right"))
    assert sim.pose == Pose(2.0, 3.0, 180.0)
    assert sim.true_state() == before


def test_driving_in_a_square_comes_back(sim: OfficeSimulator) -> None:
    for _ in range(4):
        steps(sim, drive("forward", "1"), turn("right"))
    assert sim.pose == Pose(0.0, 0.0, 0.0)


def test_drive_and_turn_refusals(sim: OfficeSimulator) -> None:
    assert sim.execute(drive("sideways", "1")) == refused("I can only drive forward or backward")
    assert sim.execute(drive("forward", "far")) == refused("'far' is not a distance")
    assert sim.execute(drive("forward", "inf")) == refused("'inf' is not a distance")
    assert sim.execute(turn("up")) == refused("I can only turn left, right or around")
    assert sim.pose == Pose()


# --- malformed calls ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("bad", "reason"),
    [
        (TaskCall("pick-up"), "I don't know how to do pick-up()"),
        (call("pick-up", "soda", "mug"), "I don't know how to do pick-up(soda, mug)"),
        (call("fly", "soda"), "I don't know how to do fly(soda)"),
        (
            call("put-down", "soda", under="table"),
            "I don't know how to do put-down(soda, under: table)",
        ),
        (call("give", "soda", "david"), "I don't know how to do give(soda, david)"),
        (call("say", "soda"), "I don't know how to do say(soda)"),
        (TaskCall("turn", (Arg("", "left"),)), "I don't know how to do turn(left)"),
        (call("go-to", "kichen"), "I don't know what 'kichen' is"),
        (call("give", "soda", to="dave"), "I don't know what 'dave' is"),
    ],
)
def test_malformed_calls_are_refused(sim: OfficeSimulator, bad: TaskCall, reason: str) -> None:
    before = sim.true_state()
    assert sim.execute(bad) == refused(reason)
    assert sim.true_state() == before


# --- Invariants under random calls -------------------------------------------------------------

_NAMES = ["pick-up", "put-down", "approach", "go-to", "find", "give", "open", "close", "say"]


@st.composite
def _calls(draw: st.DrawFn, ids: list[str]) -> TaskCall:
    name = draw(st.sampled_from(_NAMES))
    first = Arg("", draw(st.sampled_from(ids)))
    extra = draw(
        st.one_of(
            st.just(()),
            st.tuples(
                st.builds(Arg, st.sampled_from(["in", "on", "to", ""]), st.sampled_from(ids))
            ),
        )
    )
    return TaskCall(name, (first, *extra))


_OFFICE = load_world(find_world("office"))


@settings(max_examples=200, deadline=None)
@given(st.lists(_calls(sorted(_OFFICE.entities)), max_size=25))
def test_random_calls_keep_the_world_consistent(calls: list[TaskCall]) -> None:
    sim = OfficeSimulator(_OFFICE)
    for c in calls:
        outcome = sim.execute(c)
        assert isinstance(outcome, Outcome)
        assert outcome.ok or outcome.reason
        state = sim.true_state()
        preds = Counter(a.pred for a in state)
        assert preds["at"] == 1
        assert preds["near"] <= 1
        visible = {a.args[0] for a in state if a.pred == "visible"}
        assert all(a.args[1] in visible for a in state if a.pred == "near")
        assert preds["grabbed"] <= 1
        assert (preds["arm-free"] == 1) == (preds["grabbed"] == 0)
        for e in _OFFICE.entities.values():
            if e.kind == "object":
                places = [
                    a
                    for a in state
                    if (a.pred in ("in", "on", "grabbed") and a.args[0] == e.id)
                    or (a.pred == "holding" and a.args[1] == e.id)
                ]
                assert len(places) == 1, (e.id, places)
            if "openable" in e.properties:
                assert (atom("open", e.id) in state) != (atom("closed", e.id) in state)
        assert sim.perceive() <= state
        assert sim.trail[-1] == sim.room
