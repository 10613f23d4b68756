"""The office robot's primitives beyond the paper's, those Rosie has: scan, explore, face and
turn by degrees, press, switch on and off, pour, fill, wait, and say to someone. Each is
checked by what the agent says, by the world's truth after it (the simulator's), and, for
those that change a relation (contains, empty, switched-on, switched-off, heard), by a goal
over that relation taught once and reached by search, then repeated with no question on
another thing."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import actions, errors, questions, tell_all

from teachable import Agent
from teachable.cli import render
from teachable.domains import load_domain
from teachable.domains.worlds import find_world
from teachable.language.frames import CommandFrame, GoalFrame
from teachable.language.interpret import Command, Goal
from teachable.language.parser import parse
from teachable.memory.store import Memory
from teachable.reasoning.library import ModelLibrary
from teachable.world.atoms import Atom, Literal, atom, parse_atom
from teachable.world.calls import Arg, TaskCall
from teachable.world.entities import SELF, World
from teachable.world.worldfile import load_world, parse_world

OFFICE = load_domain("office")


def said(agent: Agent, line: str) -> list[str]:
    """What the agent answers to one line, as the chat prints it."""
    return [render(e) for e in agent.tell(line)[1:]]


def meaning(agent: Agent, line: str) -> Command:
    frame = parse(line)
    assert isinstance(frame, CommandFrame), frame
    meant = agent.interpreter.command(frame, agent.beliefs, {})
    assert isinstance(meant, Command), meant
    return meant


def holds(agent: Agent, *facts: str) -> bool:
    """Whether each fact is true in the world (the simulator's truth, not the beliefs)."""
    truth = {str(a) for a in agent.state}
    return all(f.replace(" ", "") in truth for f in facts)


# --- the words: commands and their synonyms ----------------------------------------------------


@pytest.mark.parametrize(
    ("line", "call"),
    [
        ("Look around.", "scan()"),
        ("Scan.", "scan()"),
        ("Look.", "scan()"),
        ("Explore.", "explore()"),
        ("Wander around.", "explore()"),
        ("Face north.", "face(north)"),
        ("Orient west.", "face(west)"),
        ("Turn 90 degrees.", "rotate(90)"),
        ("Rotate 45 degrees.", "rotate(45)"),
        ("Turn right by 30 degrees.", "rotate(right, by: 30)"),
        ("Press the blue button.", "press(blue-button)"),
        ("Push the button.", "press(blue-button)"),
        ("Hit the blue button.", "press(blue-button)"),
        ("Turn on the light.", "switch-on(kitchen-light)"),
        ("Switch on the light.", "switch-on(kitchen-light)"),
        ("Power on the light.", "switch-on(kitchen-light)"),
        ("Turn off the light.", "switch-off(kitchen-light)"),
        ("Turn the light off.", "switch-off(kitchen-light)"),
        ("Switch the light off.", "switch-off(kitchen-light)"),
        ("Turn out the light.", "switch-off(kitchen-light)"),
        ("Pour the carton into the mug.", "pour(milk, in: mug)"),
        ("Pour the milk in the mug.", "pour(milk, in: mug)"),
        ("Pour the mug into the sink.", "pour(mug, in: sink)"),
        ("Fill the mug with water.", "fill(mug, with: water)"),
        ("Fill up the mug with coffee.", "fill(mug, with: coffee)"),
        ("Wait.", "wait()"),
        ("Pause.", "wait()"),
        (
            "Tell Bethany 'The meeting starts at noon.'",
            "say('The meeting starts at noon.', to: bethany)",
        ),
        ("Say 'Hi.' to David.", "say('Hi.', to: david)"),
    ],
)
def test_each_command_names_its_primitive(line: str, call: str) -> None:
    meant = meaning(Agent(), line)
    assert meant.kind == "primitive" and meant.call.readable() == call, meant


def test_a_word_of_a_primitive_keeps_its_other_readings() -> None:
    """ "turn" still turns left, "look for" still finds, and "turn the mug" is still a task
    to teach: the particle reading is taken only where the grammar's reading names nothing."""
    agent = Agent()
    for line, call in [("Turn left.", "turn(left)"), ("Look for the soda.", "find(soda)")]:
        assert meaning(agent, line).call.readable() == call
    assert questions(agent.tell("Turn the mug.")) == ["What is the goal or first subtask?"]


# --- each primitive: what the agent says, and the world after it ----------------------------


def test_scan_looks_around_and_changes_nothing() -> None:
    agent = Agent()
    before = agent.state
    assert said(agent, "Look around.") == ["  (I look around.)"]
    assert agent.state == before
    assert {"water-cooler", "blue-button", "sink", "kitchen-light"} <= {
        a.args[0] for a in agent.beliefs if a.pred == "visible"
    }


def test_scan_is_a_step_the_search_does_not_plan_with() -> None:
    """The world shows the room as the robot looks around; the model has no effects (find
    brings into view what a plan needs), so a task of looking around is a procedure."""
    scan = next(m for m in OFFICE.models if m.name == "scan")
    assert scan.pre and not scan.has_effects
    agent = Agent()
    tell_all(agent, ["Survey the kitchen.", "Go to the hallway.", "Go to the kitchen."])
    events = tell_all(agent, ["Look around.", "You are done."])
    assert actions(events) == ["scan()"] and questions(events) == ["What do I do next?"]
    assert {"soda", "water-cooler", "blue-button"} <= {
        a.args[0] for a in agent.beliefs if a.pred == "visible"
    }
    again = agent.tell("Survey the kitchen.")
    assert actions(again) == ["go-to(hallway)", "go-to(kitchen)", "scan()"]


def test_explore_goes_to_the_nearest_room_not_visited_then_looks_around() -> None:
    agent = Agent()
    rooms = []
    for _ in range(6):
        assert said(agent, "Explore.") == ["  (I explore.)"]
        rooms.append(next(a.args[1] for a in agent.state if a.pred == "at" and a.args[0] == SELF))
    # the hallway first, then the rooms off it in the map's order; then it stays
    assert rooms == [
        "hallway",
        "conference-room",
        "copy-room",
        "main-office",
        "main-office",
        "main-office",
    ]
    rooms_of_the_world = {e.id for e in agent.world.entities.values() if e.kind == "location"}
    assert set(agent.simulator.trail) == rooms_of_the_world  # type: ignore[attr-defined]


def test_face_and_turn_by_degrees_change_the_heading() -> None:
    agent = Agent()
    assert said(agent, "Face north.") == ["  (I face north.)"]
    assert agent.simulator.pose.heading == 90.0
    assert said(agent, "Turn 90 degrees.") == ["  (I turn 90 degrees.)"]
    assert agent.simulator.pose.heading == 180.0  # west: degrees turn to the left
    assert said(agent, "Turn right by 45 degrees.") == ["  (I turn right by 45 degrees.)"]
    assert agent.simulator.pose.heading == 135.0
    said(agent, "Turn south.")  # a compass direction: faces it
    assert agent.simulator.pose.heading == 270.0
    assert said(agent, "Face forward.") == [
        "! I can't face forward: I can only face north, south, east or west."
    ]
    assert said(agent, "Turn forward by 10 degrees.") == [
        "! I can't turn forward by 10 degrees: I can only turn left or right by degrees."
    ]
    assert agent.simulator.pose.heading == 270.0


def test_press_the_cooler_button_fills_what_stands_in_the_cooler() -> None:
    agent = Agent()
    assert said(agent, "Press the blue button.") == [
        "  (I approach the blue button.)",
        "  (I press the blue button.)",
    ]
    assert holds(agent, "empty(mug)")  # nothing stood in the cooler
    tell_all(agent, ["Pick up the mug.", "Put the mug in the water cooler."])
    assert said(agent, "Push the button.") == [
        "  (I approach the blue button.)",
        "  (I press the blue button.)",
    ]
    assert holds(agent, "contains(mug, water)", "in(mug, water-cooler)")
    assert not holds(agent, "empty(mug)")
    assert "contains(mug,water)" in {str(a) for a in agent.beliefs}
    assert errors(agent.tell("Press the mug.")) == [
        "I can't press the mug: the mug can't be pressed."
    ]


def test_switching_a_light_on_and_off() -> None:
    agent = Agent()
    assert holds(agent, "switched-off(kitchen-light)", "switched-off(lamp)")
    assert said(agent, "Turn on the light.") == ["  (I turn on the light.)"]
    assert holds(agent, "switched-on(kitchen-light)") and not holds(
        agent, "switched-off(kitchen-light)"
    )
    assert errors(agent.tell("Switch on the light.")) == [
        "I can't turn on the light: the light is already on."
    ]
    assert said(agent, "Turn the light off.") == ["  (I turn off the light.)"]
    assert holds(agent, "switched-off(kitchen-light)")
    assert errors(agent.tell("Turn on the soda.")) == [
        "I can't turn on the soda: the soda can't be switched on."
    ]


def test_pour_moves_the_liquid() -> None:
    agent = Agent()
    agent.tell("The milk is in the fridge.")  # it has not seen it, and find opens nothing
    done = actions(agent.tell("Pour the carton into the mug."))
    # it opens the fridge it believes the milk is in, takes the milk and goes near the mug,
    # in either order
    assert done[:2] == ["approach(fridge)", "open(fridge)"] and done[-1] == "pour(milk,mug)"
    assert sorted(done[2:4]) == ["approach(mug)", "pick-up(milk)"]
    assert holds(agent, "contains(mug, milk)", "grabbed(milk)")
    tell_all(agent, ["Put the milk on the table.", "Pick up the mug."])
    assert said(agent, "Pour the mug into the sink.") == [
        "  (I approach the sink.)",
        "  (I pour the mug into the sink.)",
    ]
    assert holds(agent, "empty(mug)") and not holds(agent, "contains(mug, milk)")
    assert errors(agent.tell("Pour the mug into the garbage.")) == [
        "I can't pour the mug into the garbage: I can't pour anything into the garbage."
    ]


def test_fill_at_a_source_in_view_or_the_nearest_one() -> None:
    agent = Agent()
    assert said(agent, "Fill the mug with water.") == [
        "  (I pick up the mug.)",
        "  (I fill the mug with water.)",
    ]
    assert holds(agent, "contains(mug, water)", "grabbed(mug)")
    assert errors(agent.tell("Fill the mug with water.")) == [
        "I can't fill the mug with water: the mug already has water in it."
    ]
    # from another room, it takes the glass to the kitchen's coffee machine
    tell_all(agent, ["Go to the main office.", "Put down the mug.", "Pick up the glass."])
    assert said(agent, "Fill the glass with coffee.") == ["  (I fill the glass with coffee.)"]
    assert holds(
        agent, "contains(glass, coffee)", "at(self, kitchen)", "near(self, coffee-machine)"
    )
    assert errors(agent.tell("Fill the glass with the soda.")) == [
        "I can't fill the glass with the soda: the soda is not something to fill it with."
    ]


def test_wait_takes_a_step_and_changes_nothing() -> None:
    agent = Agent()
    before = agent.state
    events = agent.tell("Wait.")
    assert actions(events) == ["wait()"] and [render(e) for e in events[1:]] == ["  (I wait.)"]
    assert agent.state == before


def test_saying_something_to_a_person_makes_them_hear_it() -> None:
    agent = Agent()
    assert said(agent, "Tell Bethany 'The meeting starts at noon.'") == [
        "  (I find Bethany.)",
        "  (I say 'The meeting starts at noon.' to Bethany.)",
    ]
    assert Atom("heard", ("bethany", "The meeting starts at noon.")) in agent.state
    assert Atom("heard", ("bethany", "The meeting starts at noon.")) in agent.beliefs
    # said to no one in particular, everyone in view hears it; those elsewhere do not
    tell_all(agent, ["Go to the main office.", "Say 'Hello, David.'"])
    assert Atom("heard", ("david", "Hello, David.")) in agent.state
    assert Atom("heard", ("bethany", "Hello, David.")) not in agent.state
    assert errors(agent.tell("Say 'Hi.' to the desk.")) == [
        "I can't say 'Hi.' to the desk: the desk is not a person."
    ]


# --- goals over the new relations, in English ------------------------------------------------


@pytest.mark.parametrize(
    ("sentence", "literals"),
    [
        ("The goal is that the mug is full of water.", ["contains(mug,water)"]),
        ("The mug should be filled with coffee.", ["contains(mug,coffee)"]),
        ("The goal is that the mug is empty.", ["empty(mug)"]),
        ("The goal is that the light is switched on.", ["switched-on(kitchen-light)"]),
        ("The goal is that the light is turned on.", ["switched-on(kitchen-light)"]),
        ("The goal is that the light is lit.", ["switched-on(kitchen-light)"]),
        ("The goal is that the light is off.", ["switched-off(kitchen-light)"]),
        ("The light should be switched off.", ["switched-off(kitchen-light)"]),
        ("The goal is that the light is not switched on.", ["switched-off(kitchen-light)"]),
        (
            "The goal is that the mug is full of milk and the light is switched on.",
            ["contains(mug,milk)", "switched-on(kitchen-light)"],
        ),
    ],
)
def test_goals_over_the_new_relations_parse_and_ground(sentence: str, literals: list[str]) -> None:
    agent = Agent()
    frame = parse(sentence)
    assert isinstance(frame, GoalFrame)
    goal = agent.interpreter.goal(frame, agent.beliefs, {})
    assert isinstance(goal, Goal) and [str(lit) for lit in goal.literals] == literals


def _taught_then_repeated(
    memory: Memory, lesson: list[str], again: list[str], world: str | World = "office"
) -> tuple[Agent, list[str]]:
    """Teach in one agent; then, in a new one with the same memory (a fresh world), say
    `again`: its actions, which must come with no question."""
    teacher = Agent(world=world, memory=memory)
    taught = tell_all(teacher, lesson)
    assert questions(taught) == ["What is the goal or first subtask?"], taught
    assert taught[-1].text == "I am ready for a new task."
    agent = Agent(world=world, memory=memory)
    events = tell_all(agent, again)
    assert questions(events) == [] and errors(events) == [], events
    assert events[-1].text == "I am ready for a new task."
    return agent, actions(events)


def test_a_goal_that_a_vessel_contains_water_is_reached_by_search_and_repeated(
    tmp_path: Path,
) -> None:
    memory = Memory(tmp_path / "m.sqlite")
    teacher = Agent(memory=memory)
    assert said(teacher, "Refill the mug.") == ["What is the goal or first subtask?"]
    assert said(teacher, "The goal is that the mug is full of water.") == [
        "  (I pick up the mug.)",
        "  (I fill the mug with water.)",
        "I am ready for a new task.",
    ]
    assert holds(teacher, "contains(mug, water)")
    # in a new world, with the same memory: the glass is on David's desk; the sink's tap is
    # the first source of water in the kitchen
    agent = Agent(memory=memory)
    events = agent.tell("Refill the glass.")
    assert questions(events) == [] and errors(events) == []
    assert actions(events) == ["find(glass)", "pick-up(glass)", "fill(glass,water)"]
    assert holds(agent, "near(self, sink)", "at(self, kitchen)")  # the tap is the nearest
    assert events[-1].text == "I am ready for a new task."
    assert holds(agent, "contains(glass, water)") and not holds(agent, "contains(mug, water)")


def test_refill_repeats_on_a_second_mug(tmp_path: Path) -> None:
    """A world with two mugs: taught on the green one, done on the blue one."""
    text = find_world("office").read_text(encoding="utf-8") + (
        '\n[[object]]\nid = "blue-mug"\nnames = ["mug"]\nproperties = ["grabbable", "blue",'
        ' "vessel"]\non = "table"\n'
    )
    path = tmp_path / "two-mugs.toml"
    path.write_text(text, encoding="utf-8")
    world = load_world(path)
    assert parse_world(text, str(path)).entities["blue-mug"].categories == ("mug",)
    memory = Memory(tmp_path / "m.sqlite")
    lesson = ["Refill the green mug.", "The goal is that the green mug is full of water."]
    agent, done = _taught_then_repeated(memory, lesson, ["Refill the blue mug."], world)
    assert done == ["pick-up(blue-mug)", "fill(blue-mug,water)"]
    assert holds(agent, "contains(blue-mug, water)") and holds(agent, "empty(mug)")


def test_without_the_model_of_fill_the_search_uses_the_cooler_button(tmp_path: Path) -> None:
    """Press's conditional effect is what explains putting the mug in the cooler first."""
    agent = Agent(without_models=["fill"])
    events = tell_all(agent, ["Refill the mug.", "The goal is that the mug is full of water."])
    assert questions(events) == ["What is the goal or first subtask?"]
    done = actions(events)
    assert sorted(done[:2]) == ["approach(water-cooler)", "pick-up(mug)"]  # either order
    assert done[2:] == ["put-down(mug,water-cooler)", "approach(blue-button)", "press(blue-button)"]
    assert holds(agent, "contains(mug, water)")


def test_a_goal_that_a_vessel_contains_milk_is_reached_by_pouring() -> None:
    agent = Agent()
    told = [
        "The milk is in the fridge.",
        "Whiten the mug.",
        "The goal is that the mug is full of milk.",
    ]
    events = tell_all(agent, told)
    assert actions(events)[-1] == "pour(milk,mug)" and events[-1].text == (
        "I am ready for a new task."
    )
    assert holds(agent, "contains(mug, milk)")


def test_a_goal_that_a_vessel_is_empty_is_reached_by_pouring_it_out(tmp_path: Path) -> None:
    memory = Memory(tmp_path / "m.sqlite")
    teacher = Agent(memory=memory)
    tell_all(teacher, ["Fill the mug with water."])
    events = tell_all(teacher, ["Empty the mug.", "The goal is that the mug is empty."])
    assert questions(events) == ["What is the goal or first subtask?"]
    assert actions(events) == ["pour(mug,sink)"]  # filled at the sink, it is near it
    assert holds(teacher, "empty(mug)")
    agent = Agent(memory=memory)
    tell_all(agent, ["Go to the main office.", "Pick up the glass.", "Fill the glass with coffee."])
    events = agent.tell("Empty the glass.")
    assert questions(events) == [] and errors(events) == []
    assert actions(events)[-1] in ("pour(glass,sink)", "pour(glass,mug)")
    assert holds(agent, "empty(glass)")


def test_goals_that_a_light_is_on_or_off_are_reached_and_repeated(tmp_path: Path) -> None:
    memory = Memory(tmp_path / "m.sqlite")
    lesson = ["Brighten the light.", "The goal is that the light is switched on."]
    agent, done = _taught_then_repeated(memory, lesson, ["Brighten the lamp."])
    assert done == ["find(lamp)", "switch-on(lamp)"]
    assert holds(agent, "switched-on(lamp)", "switched-off(kitchen-light)")
    lesson = ["Darken the light.", "The goal is that the light is off."]
    teacher = Agent(memory=memory)
    tell_all(teacher, ["Turn on the light."])
    events = tell_all(teacher, lesson)
    assert actions(events) == ["switch-off(kitchen-light)"]
    assert holds(teacher, "switched-off(kitchen-light)")


def test_a_reminder_taught_as_a_procedure_keeps_who_heard_what(tmp_path: Path) -> None:
    """A reminder taught by its step is said each time it is asked for: that someone heard
    it is a record of the act, which nothing undoes, not a state that makes it needless."""
    memory = Memory(tmp_path / "m.sqlite")
    teacher = Agent(memory=memory)
    events = tell_all(
        teacher,
        [
            "Remind Bethany 'The meeting starts at noon.'",
            "Tell Bethany 'The meeting starts at noon.'",
            "You are done.",
        ],
    )
    assert questions(events) == ["What is the goal or first subtask?", "What do I do next?"]
    agent = Agent(memory=memory)
    events = agent.tell("Remind David 'Lunch is ready, David.'")
    assert questions(events) == [] and actions(events) == [
        "find(david)",
        "say(Lunch is ready, David.,david)",
    ]
    assert Atom("heard", ("david", "Lunch is ready, David.")) in agent.state
    assert actions(agent.tell("Remind David 'Lunch is ready, David.'")) == [
        "say(Lunch is ready, David.,david)"
    ]
    assert actions(agent.tell("Remind David 'The soup is cold.'")) == [
        "say(The soup is cold.,david)"
    ]
    # what was heard, a text with a comma, is stored and read back whole
    stored = Memory(tmp_path / "m.sqlite").episodes("office")
    assert any(
        Atom("heard", ("david", "Lunch is ready, David.")) in (e.end_state or frozenset())
        for e in stored
    )


def test_the_models_predict_what_the_world_does() -> None:
    """Each new model's effects, on a call the world accepts, are what is perceived after."""
    sim = Agent().simulator
    library = ModelLibrary(OFFICE.models)
    for call in [
        TaskCall("pick-up", (Arg("", "mug"),)),
        TaskCall("fill", (Arg("", "mug"), Arg("with", "water"))),
        TaskCall("approach", (Arg("", "sink"),)),
        TaskCall("pour", (Arg("", "mug"), Arg("in", "sink"))),
        TaskCall("switch-on", (Arg("", "kitchen-light"),)),
    ]:
        before = sim.perceive()
        step = library.step(call, before)
        assert step is not None, call
        assert sim.execute(call).ok, call
        after = sim.perceive()
        add, delete, _ = step.effects_in(before)
        assert add <= after, call
        assert not {d for d in delete if "_" not in d.args and d not in add} & after, call
    assert Literal(atom("empty", "mug")).holds(sim.perceive())


def test_goals_said_with_contains_and_a_state_word_on_are_reached_by_search() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the kitchen.", "Brew the mug."])
    brewed = agent.tell("The goal is that the mug contains water.")
    assert questions(brewed) == [] and "fill(mug,water)" in actions(brewed)
    tell_all(agent, ["Light the lamp."])
    lit = agent.tell("The goal is that the lamp is on.")
    assert questions(lit) == [] and "switch-on(lamp)" in actions(lit)
    assert parse_atom("switched-on(lamp)") in agent.state


def test_a_goal_that_someone_heard_the_message_is_reached_by_search() -> None:
    agent = Agent()
    agent.tell("Remind Bethany 'The meeting starts at noon.'")
    taught = agent.tell("The goal is that Bethany heard the message.")
    assert questions(taught) == [] and "say(The meeting starts at noon.,bethany)" in actions(taught)
    again = agent.tell("Remind David 'Lunch is ready.'")
    assert questions(again) == [] and "say(Lunch is ready.,david)" in actions(again)
