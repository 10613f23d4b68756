"""The paper's dialogs (Figures 2, 5 and 6), each asserting the questions the agent asks,
the actions it takes, the world it leaves and what it learned."""

from __future__ import annotations

from pathlib import Path

from conftest import DELIVER, DISCARD, TOUR, actions, errors, questions, tell_all

from teachable import Agent
from teachable.world.atoms import format_state

GOAL_Q = "What is the goal or first subtask?"
NEXT_Q = "What do I do next?"
READY = "I am ready for a new task."
TOUR_ACTIONS = [
    "go-to(main-office)",
    "say(This is the main office.)",
    "go-to(copy-room)",
    "say(Here is where you can print papers.)",
]


def state_of(agent: Agent) -> list[str]:
    return format_state(agent.state)


# -- Figure 5: the tour, a procedural task ---------------------------------------------------


def test_tour_is_taught_with_the_papers_questions() -> None:
    agent = Agent()
    events = tell_all(agent, TOUR)
    assert questions(events) == [GOAL_Q, NEXT_Q, NEXT_Q, NEXT_Q, NEXT_Q]
    assert actions(events) == TOUR_ACTIONS
    assert events[-1].text == READY
    assert errors(events) == []
    tcn = agent.learned_tasks()[0]
    assert [sg.key() for sg in tcn.subgoals] == [
        "perform go-to(main-office)",
        "perform say('This is the main office.')",
        "perform go-to(copy-room)",
        "perform say('Here is where you can print papers.')",
    ]
    assert tcn.goal is None
    assert [s.kind for s in tcn.slots] == ["concept"]


def test_tour_is_repeated_without_questions() -> None:
    agent = Agent()
    tell_all(agent, [*TOUR, "Go to the kitchen."])
    again = agent.tell("Lead a tour.")
    assert questions(again) == []
    assert actions(again) == TOUR_ACTIONS
    assert again[-1].text == READY
    assert "at(self,copy-room)" in state_of(agent)


def test_tour_is_repeated_in_a_new_process(memory_file: Path) -> None:
    tell_all(Agent(memory=memory_file), TOUR)
    again = Agent(memory=memory_file).tell("Lead a tour.")
    assert questions(again) == []
    assert actions(again) == TOUR_ACTIONS


# -- Figure 6: deliver without the model of pick-up, a blended task ----------------------------


def test_deliver_without_pick_up_model_asks_once_then_plans() -> None:
    agent = Agent(without_models=["pick-up"])
    events = tell_all(agent, DELIVER)
    assert questions(events) == [GOAL_Q, NEXT_Q]
    assert actions(events) == ["pick-up(package)", "find(david)", "give(package,david)"]
    assert "holding(david,package)" in state_of(agent)
    assert events[-1].text == READY


def test_deliver_learns_the_papers_subgoals_and_rules() -> None:
    agent = Agent(without_models=["pick-up"])
    tell_all(agent, DELIVER)
    (tcn,) = agent.learned_tasks()
    assert [sg.key() for sg in tcn.subgoals] == [
        "perform pick-up(?arg1)",
        "holding(?arg2, ?arg1)",
    ]
    shown = agent.show("deliver")
    assert shown is not None
    assert "1. perform pick-up(arg1)" in shown
    assert "2. holding(arg2, arg1)" in shown
    assert (
        "if task=deliver(e1, e2) and grabbed(e1) and visible(e2) then do give(e1, to: e2)" in shown
    )
    assert "if task=deliver(e1, e2) and grabbed(e1) and not visible(e2) then do find(e2)" in shown


def test_deliver_generalizes_to_soda_and_bethany() -> None:
    agent = Agent(without_models=["pick-up"])
    tell_all(agent, DELIVER)
    events = tell_all(agent, ["Go to the copy room.", "Deliver the soda to Bethany."])
    assert questions(events) == []
    assert actions(events) == [
        "go-to(copy-room)",
        "find(soda)",
        "pick-up(soda)",
        "find(bethany)",
        "give(soda,bethany)",
    ]
    assert "holding(bethany,soda)" in state_of(agent)
    shown = agent.show("deliver")
    assert shown is not None
    assert "subgoal=pick-up(e1)" in shown and "not visible(e1) then do find(e1)" in shown


def test_deliver_is_repeated_in_a_new_process(memory_file: Path) -> None:
    tell_all(Agent(memory=memory_file, without_models=["pick-up"]), DELIVER)
    agent = Agent(memory=memory_file, without_models=["pick-up"])
    events = tell_all(agent, ["Go to the copy room.", "Deliver the soda to Bethany."])
    assert questions(events) == []
    assert "holding(bethany,soda)" in state_of(agent)


# -- Figure 2: discard, a goal-based task ----------------------------------------------------


def test_discard_with_search_depth_two_is_the_papers_dialog() -> None:
    agent = Agent(search_depth=2)
    events = tell_all(agent, [*DISCARD, "Pick up the soda."])
    assert questions(events) == [GOAL_Q, NEXT_Q]
    assert actions(events) == ["pick-up(soda)", "approach(garbage)", "put-down(soda,garbage)"]
    assert "in(soda,garbage)" in state_of(agent)
    assert events[-1].text == READY


def test_discard_with_the_default_search_needs_only_the_goal() -> None:
    agent = Agent()
    events = tell_all(agent, DISCARD)
    assert questions(events) == [GOAL_Q]
    assert sorted(actions(events)) == sorted(
        ["pick-up(soda)", "approach(garbage)", "put-down(soda,garbage)"]
    )
    assert "in(soda,garbage)" in state_of(agent)


def test_discard_the_mug_needs_no_question_and_rules_read_like_the_paper() -> None:
    agent = Agent(search_depth=2)
    tell_all(agent, [*DISCARD, "Pick up the soda."])
    events = agent.tell("Discard the mug.")
    assert questions(events) == []
    assert "in(mug,garbage)" in state_of(agent)
    shown = agent.show("discard")
    assert shown is not None
    assert "if task=discard(e1) and garbage(e2) then goal=in(e1, e2)" in shown
    assert (
        "if task=discard(e1) and garbage(e2) and grabbed(e1) and near(self, e2) "
        "and not closed(e2) then do put-down(e1, in: e2)"
    ) in shown
    assert "then do approach(e2)" in shown
    assert "then propose pick-up(e1)" in shown


def test_discard_in_a_new_process_and_from_another_room(memory_file: Path) -> None:
    tell_all(Agent(memory=memory_file, search_depth=2), [*DISCARD, "Pick up the soda."])
    agent = Agent(memory=memory_file)
    events = tell_all(agent, ["Go to the copy room.", "Discard the stapler."])
    assert questions(events) == []
    assert "in(stapler,garbage)" in state_of(agent)


# -- hierarchy: a learned task as a step of another -------------------------------------------


def test_learned_task_as_a_step_of_a_procedure_repeated_without_questions() -> None:
    agent = Agent()
    tell_all(agent, DISCARD)
    events = tell_all(
        agent,
        ["Clean the kitchen.", "Discard the mug.", "Close the fridge.", "You are done."],
    )
    assert questions(events)[0] == GOAL_Q
    assert "in(mug,garbage)" in state_of(agent)
    agent2 = Agent(memory=agent.memory)
    assert {t.name for t in agent2.learned_tasks()} == {"discard", "clean"}
    (clean,) = [t for t in agent2.learned_tasks() if t.name == "clean"]
    assert next(sg.key() for sg in clean.subgoals) == "perform discard(mug)"


def test_learned_task_lets_a_bounded_search_reach_further() -> None:
    """With a search depth of 2, the three primitive steps of discarding are out of reach,
    but the learned task discard is one step: the search uses it as a step."""
    agent = Agent(search_depth=2)
    tell_all(agent, [*DISCARD, "Pick up the soda."])
    events = tell_all(
        agent,
        ["Approach the fridge.", "Tidy the mug.", "The goal is that the mug is in the garbage."],
    )
    assert questions(events) == [GOAL_Q]
    assert actions(events) == [
        "approach(fridge)",
        "pick-up(mug)",
        "approach(garbage)",
        "put-down(mug,garbage)",
    ]
    shown = agent.show("tidy")
    assert shown is not None and "then do discard(e1)" in shown
    again = tell_all(agent, ["Approach the fridge.", "Tidy the package."])
    assert questions(again) == []
    assert "in(package,garbage)" in state_of(agent)


def test_a_task_with_two_arguments_generalizes_to_both() -> None:
    agent = Agent()
    events = tell_all(
        agent,
        [
            "Bring the red box to the main office.",
            "The goal is that the box is in the main office.",
        ],
    )
    assert questions(events) == [GOAL_Q]
    assert "in(box,main-office)" in state_of(agent)
    (tcn,) = agent.learned_tasks()
    assert [(s.role, s.kind) for s in tcn.explicit_slots] == [("", "entity"), ("to", "entity")]
    again = tell_all(agent, ["Bring the stapler to the conference room."])
    assert questions(again) == []
    assert "in(stapler,conference-room)" in state_of(agent)


def test_a_procedural_step_already_done_is_skipped() -> None:
    agent = Agent()
    tell_all(agent, [*TOUR, "Go to the main office."])
    again = agent.tell("Lead a tour.")
    assert questions(again) == []
    assert actions(again) == TOUR_ACTIONS[1:]


def test_a_goal_that_already_holds_is_learned_and_used_later() -> None:
    agent = Agent()
    events = tell_all(agent, ["Secure the fridge.", "The goal is that the fridge is closed."])
    assert questions(events) == [GOAL_Q]
    assert actions(events) == []
    assert events[-1].text == READY
    again = tell_all(agent, ["Approach the fridge.", "Open the fridge.", "Secure the fridge."])
    assert questions(again) == []
    assert actions(again)[-1] == "close(fridge)"
    assert "closed(fridge)" in state_of(agent)


def test_stop_gives_up_the_task_and_learns_nothing() -> None:
    agent = Agent()
    events = tell_all(agent, ["Clean the fridge.", "Open the fridge.", "Stop."])
    assert events[-1].text.startswith(
        "I have stopped trying to clean the fridge, so I have learned nothing of it."
    )
    assert agent.learned_tasks() == []
    assert questions(agent.tell("Clean the fridge.")) == [GOAL_Q]


def test_stop_answers_a_which_question_too() -> None:
    agent = Agent()
    tell_all(agent, ["Discard the soda.", "Go to the room."])
    events = agent.tell("Never mind.")
    assert events[-1].text.startswith("I have stopped trying to discard the soda")
    assert agent.clarifying is None and not agent.stack


def test_a_subtask_that_taught_nothing_is_no_step_of_its_parent() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "Clean the kitchen.",
            "Inspect the fridge.",
            "You are done.",
            "Approach the fridge.",
            "You are done.",
        ],
    )
    (clean,) = agent.learned_tasks()
    assert [sg.key() for sg in clean.subgoals] == ["perform approach(fridge)"]


def test_a_concept_argument_names_a_task_of_its_own() -> None:
    agent = Agent()
    tell_all(agent, TOUR)
    events = agent.tell("Lead a visit.")
    assert questions(events) == [GOAL_Q]
    tell_all(agent, ["Go to the conference room.", "You are done.", "Go to the kitchen."])
    assert actions(agent.tell("Lead a tour.")) == TOUR_ACTIONS
    assert actions(agent.tell("Lead a visit.")) == ["go-to(conference-room)"]


def test_a_patrol_through_rooms_is_repeated_in_order() -> None:
    """Each go-to only sets up the next by leaving a room: no reason, so a procedure."""
    agent = Agent()
    route = ["Go to the copy room.", "Go to the main office.", "Go to the kitchen."]
    tell_all(agent, ["Patrol the hallway.", *route, "You are done."])
    (patrol,) = agent.learned_tasks()
    assert len(patrol.subgoals) == 3 and all(sg.procedural for sg in patrol.subgoals)
    assert actions(agent.tell("Patrol the hallway.")) == [
        "go-to(copy-room)",
        "go-to(main-office)",
        "go-to(kitchen)",
    ]


def test_an_instructed_step_whose_purpose_holds_is_done_as_told() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the main office.", "Greet David."])
    events = agent.tell("Find David.")
    assert actions(events) == ["find(david)"]
