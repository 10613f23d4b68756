"""The English people type (issue 10), one mechanism a test: requests around commands,
goals in many forms, several steps and sentences, pronouns, narrowed noun phrases, other
words for tasks, questions answered, prerequisites at the top level, and no task learned
from a word that is not a verb. The paraphrase suite (benchmarks/understanding.py) measures
the rate; the last test keeps it from falling back."""

from __future__ import annotations

import shutil
import sqlite3
import sys
from pathlib import Path

import pytest
from conftest import DISCARD, actions, questions, tell_all

from teachable import Agent
from teachable.language.requests import plain_request, sentences
from teachable.memory.schema import SCHEMA_VERSION
from teachable.world.atoms import parse_atom

FIXTURES = Path(__file__).resolve().parent / "fixtures"


def errors(events: list) -> list[str]:  # type: ignore[type-arg]
    return [e.text for e in events if e.type == "error"]


@pytest.mark.parametrize(
    "said",
    [
        "Could you grab the stapler?",
        "Would you mind picking up the stapler?",
        "OK, can you please pick up the stapler, thanks!",
        "Hey robot, pick up the stapler right away.",
        "I need you to pick up the stapler for me.",
        "Let's pick up the stapler.",
        "Maybe you could pick up the stapler?",
    ],
)
def test_requests_around_a_command_are_the_command(said: str) -> None:
    agent = Agent()
    agent.tell("Go to the copy room.")
    assert actions(agent.tell(said)) == ["pick-up(stapler)"]
    assert agent.learned_tasks() == []


def test_quoted_text_is_never_touched_by_the_request_reader() -> None:
    assert (
        plain_request("Say 'Could you help, please?' for me.") == "Say 'Could you help, please?'."
    )
    assert plain_request("The soda's in the garbage.") == "The soda is in the garbage."
    assert plain_request("Go to David's office.") == "Go to David's office."
    assert sentences("Go to the hallway. Say 'Hi. Bye.' Then stop.") == [
        "Go to the hallway.",
        "Say 'Hi. Bye.'",
        "Then stop.",
    ]


@pytest.mark.parametrize(
    "goal",
    [
        "The only goal is that the soda is in the garbage.",
        "Your goal is that the soda is in the garbage.",
        "Goal: the soda is in the garbage.",
        "The goal is to have the soda in the garbage.",
        "The soda should be in the garbage.",
        "The soda needs to end up in the garbage.",
        "I want the soda in the garbage.",
        "Make sure that the soda ends up in the garbage.",
        "The goal's that the soda's in the garbage.",
    ],
)
def test_a_goal_in_other_words_teaches_the_same_task(goal: str) -> None:
    agent = Agent()
    agent.tell("Discard the soda.")
    events = agent.tell(goal)
    assert actions(events)[-1] == "put-down(soda,garbage)"
    (tcn,) = agent.learned_tasks()
    assert [str(lit) for lit in tcn.goal or ()] == ["in(?arg1,?arg2)"]
    assert questions(agent.tell("Discard the mug.")) == []


def test_subjects_joined_and_negated_states_by_their_complement() -> None:
    agent = Agent()
    tell_all(agent, ["Approach the fridge.", "Open the fridge.", "Secure the fridge."])
    events = agent.tell("The fridge shouldn't be open.")
    assert actions(events) == ["close(fridge)"]
    assert [str(lit) for lit in agent.learned_tasks()[0].goal or ()] == ["closed(?arg1)"]
    agent = Agent()
    agent.tell("Clear the kitchen.")
    events = agent.tell("The soda and the mug should be in the garbage.")
    assert {parse_atom("in(soda, garbage)"), parse_atom("in(mug, garbage)")} <= agent.state


def test_several_steps_in_one_sentence_are_steps_of_the_episode() -> None:
    agent = Agent()
    agent.tell("Lead a tour.")
    events = agent.tell("Go to the main office and say 'This is the main office.'")
    assert actions(events) == ["go-to(main-office)", "say(This is the main office.)"]
    assert questions(events) == ["What do I do next?"]  # only after the last step
    tell_all(agent, ["Go to the copy room. Then say 'Printers.'", "You are done."])
    tour = agent.learned_tasks()[0]
    assert [str(sg.perform) for sg in tour.subgoals] == [
        "go-to(main-office)",
        "say('This is the main office.')",
        "go-to(copy-room)",
        "say('Printers.')",
    ]


def test_pronouns_refer_to_what_was_named_and_not_to_the_other_argument() -> None:
    agent = Agent()
    events = agent.tell("Pick up the soda and put it in the garbage.")
    assert actions(events)[-1] == "put-down(soda,garbage)"
    agent = Agent()
    tell_all(agent, ["Pick up the soda.", "Approach the garbage."])
    assert actions(agent.tell("Put it in the garbage.")) == ["put-down(soda,garbage)"]
    agent = Agent()
    assert "nothing was named before it" in errors(agent.tell("Pick up it."))[0]


def test_a_thing_named_by_where_it_is() -> None:
    agent = Agent(world="tabletop")
    assert actions(agent.tell("Pick up the block that is on the red block.")) == [
        "pick-up(yellow-block)"
    ]
    agent = Agent()
    agent.tell("Go to the main office.")
    assert actions(agent.tell("Pick up the book on the desk.")) == ["pick-up(book)"]
    assert actions(Agent().tell("Pick up the can of soda.")) == ["pick-up(soda)"]


def test_another_word_for_a_task_is_taught_kept_and_offered(tmp_path: Path) -> None:
    memory = tmp_path / "m.sqlite"
    agent = Agent(memory=memory)
    tell_all(agent, DISCARD)
    said = agent.tell("Junk means discard.")
    assert said[-1].text == "Now 'junk' means discard to me."
    assert actions(Agent(memory=memory).tell("Junk the mug."))[-1] == "put-down(mug,garbage)"
    offered = Agent(memory=memory).tell("Get rid of the mug.")
    assert questions(offered) == ["I don't know how to get rid of. Do you mean discard?"]
    agent = Agent(memory=memory)
    agent.tell("Get rid of the mug.")
    assert "put-down(mug,garbage)" in actions(agent.tell("Yes."))
    agent = Agent(memory=memory)
    agent.tell("Discrad the mug.")  # a slip of the keyboard is offered too
    assert questions(agent.tell("No.")) == ["What is the goal or first subtask?"]
    assert [r.tcn.name for r in agent.stack] == ["discrad"]
    assert errors(Agent().tell("Toss means dance."))[0].startswith("I don't know how to dance")


def test_questions_are_answered_from_beliefs_and_change_nothing() -> None:
    agent = Agent()
    state = agent.state
    assert agent.tell("Where is the soda?")[1].text == "The soda is in the kitchen."
    assert agent.tell("What is in the fridge?")[1].text == (
        "I can't see inside the fridge: it is closed."
    )
    assert agent.tell("Where are you?")[1].text == "I am in the kitchen."
    assert "Discard the soda." in agent.tell("What can you do?")[1].text
    assert agent.tell("What are you doing?")[1].text.startswith("Nothing right now")
    assert errors(agent.tell("What is the meaning of life?"))[0].startswith("I can't answer")
    assert agent.state == state and agent.learned_tasks() == []
    tell_all(agent, DISCARD)
    assert agent.tell("What is the goal of discard?")[1].text == (
        "To discard something, I make sure that it is in the garbage."
    )


@pytest.mark.parametrize("said", ["Can you?", "I'd like a soda.", "What can can do?", "Is is."])
def test_no_task_is_learned_from_a_word_that_is_not_a_verb(said: str) -> None:
    agent = Agent()
    events = agent.tell(said)
    assert actions(events) == [] and not agent.stack and agent.learned_tasks() == []


def test_a_command_outside_a_task_first_makes_its_preconditions_hold() -> None:
    assert actions(Agent().tell("Open the pantry.")) == ["approach(pantry)", "open(pantry)"]


def test_a_version_2_memory_is_migrated_and_keeps_its_tasks(tmp_path: Path) -> None:
    path = tmp_path / "old.sqlite"
    shutil.copyfile(FIXTURES / "memory-v2.sqlite", path)
    agent = Agent(memory=path)
    assert [t.name for t in agent.learned_tasks()] == ["discard", "lead"]
    assert questions(agent.tell("Discard the mug.")) == []
    agent.tell("Junk means discard.")
    with sqlite3.connect(path) as db:
        version = db.execute("SELECT value FROM meta WHERE key='schema_version'").fetchone()
        assert version == (str(SCHEMA_VERSION),)
        assert db.execute("SELECT word, task FROM synonym").fetchall() == [("junk", "discard")]


def test_the_paraphrase_suite_does_not_fall_back() -> None:
    """The floors, a little under the rates at the end of session 9: classes 1-9 at 99% (468
    of 470 understood, 1 wrong; 90% when they were written), the held-out everyday wordings
    of classes 10-23 at 97% (194 of 200, none wrong; 17% when written, 67% after their first
    fixes) and of classes 24-37 at 76% (138 of 172, 8 wrong; 10% when written, before the
    mechanisms they measure)."""
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))
    import understanding
    from understanding import Judged

    report = understanding.run_suite()

    def part(judged: list[Judged]) -> understanding.Row:
        return understanding._row("part", judged)

    first = part([j for j in report.judged if j.case.cls <= 9])
    assert first.score >= 0.96, first
    assert first.wrong <= 3, first
    everyday = part([j for j in report.judged if 10 <= j.case.cls <= 23])
    assert everyday.cases >= 120, everyday
    assert everyday.score >= 0.92, everyday
    assert everyday.wrong <= 3, everyday
    second = part([j for j in report.judged if j.case.cls >= 24])
    assert second.cases >= 150, second
    assert second.score >= 0.7, second
    assert second.wrong <= 11, second


def test_which_one_is_answered_by_where_it_is() -> None:
    agent = Agent(world="tabletop")
    assert questions(agent.tell("Point to the small block.")) == [
        "Which one do you mean: the green block or the yellow block?"
    ]
    assert actions(agent.tell("The one on the table.")) == ["point(green-block)"]
    agent.tell("Point to the block.")
    assert actions(agent.tell("The one on the red block.")) == ["point(yellow-block)"]


def test_the_same_with_another_thing_and_the_other_one() -> None:
    agent = Agent()
    tell_all(agent, DISCARD)
    assert actions(agent.tell("Do the same with the mug.")) == [
        "pick-up(mug)",
        "put-down(mug,garbage)",
    ]
    assert "nothing yet" not in agent.tell("Same for the package, please.")[-1].text
    assert parse_atom("in(package, garbage)") in agent.state
    assert errors(Agent().tell("Do the same with the mug.")) == [
        "I have not done anything yet that I could do the same with."
    ]
    agent = Agent()
    tell_all(agent, ["Go to the room.", "The copy room."])
    assert actions(agent.tell("Go to the other one.")) == ["go-to(conference-room)"]
    table = Agent(world="tabletop")
    table.tell("Point to the red block.")
    assert actions(table.tell("Point to the other large block.")) == ["point(blue-block)"]


def test_a_compound_noun_names_the_thing_its_words_point_to() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the kitchen."])
    assert "put-down(soda,garbage)" in actions(agent.tell("Put the soda in the trash can."))
    assert actions(agent.tell("Approach the kitchen table.")) == ["approach(table)"]
    assert actions(agent.tell("Pick up the red mug.")) == []  # a property never goes
