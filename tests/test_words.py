"""Words a new user types that the agent first took wrongly or not at all (issue 10): verbs
near a learned task by WordNet's links, a yes said in parts, a primitive's word taught as
another task's, and arguments in another order than the model's."""

from __future__ import annotations

import pytest
from conftest import DELIVER, DISCARD, actions, errors, questions, tell_all

from teachable import Agent
from teachable.language.thesaurus import near, source
from teachable.language.utterance import yes_or_no

wordnet = pytest.mark.skipif(source() is None, reason="WordNet's verbs are not installed")


@wordnet
@pytest.mark.parametrize(
    ("word", "task"),
    [
        ("throw-away", "discard"),  # one sense
        ("chuck", "discard"),  # throw away, a kind of abandon, a kind of discard
        ("ditch", "discard"),
        ("take", "deliver"),  # in the verb group of bring, of which deliver is a kind
        ("bring", "deliver"),
    ],
)
def test_verbs_near_a_task_by_wordnet(word: str, task: str) -> None:
    assert near(word, task)


@wordnet
@pytest.mark.parametrize(("word", "task"), [("move", "deliver"), ("recycle", "discard")])
def test_verbs_too_general_or_unrelated_are_not_near(word: str, task: str) -> None:
    assert not near(word, task)


@wordnet
def test_chuck_is_offered_as_discard_not_learned() -> None:
    agent = Agent()
    tell_all(agent, DISCARD)
    assert questions(agent.tell("Chuck the mug.")) == [
        "I don't know how to chuck. Do you mean discard?"
    ]
    assert actions(agent.tell("Yes.")) == ["pick-up(mug)", "put-down(mug,garbage)"]
    assert not agent.stack


@wordnet
def test_take_to_a_person_is_offered_as_deliver() -> None:
    agent = Agent()
    tell_all(agent, DELIVER)
    agent.tell("Go to the kitchen.")
    assert questions(agent.tell("Take the soda to Bethany.")) == [
        "I don't know how to take. Do you mean deliver?"
    ]
    assert actions(agent.tell("Yes, I do."))[-1] == "give(soda,bethany)"


@pytest.mark.parametrize(
    ("said", "meant"),
    [
        ("Yes, I do.", True),
        ("No, I don't.", False),
        ("Yeah, sure, thanks.", True),
        ("Yes, please.", True),
        ("yes, no", None),
        ("Thanks.", None),
        ("Yes, put it away.", None),
    ],
)
def test_a_yes_or_a_no_in_parts(said: str, meant: bool | None) -> None:
    assert yes_or_no(said) is meant


def test_a_primitive_word_taught_as_a_task_means_it_where_the_task_fits() -> None:
    agent = Agent()
    tell_all(agent, DISCARD)
    assert agent.tell("Toss means discard.")[-1].text == "Now 'toss' means discard to me."
    assert actions(agent.tell("Toss the mug.")) == ["pick-up(mug)", "put-down(mug,garbage)"]
    agent.tell("Pick up the package.")
    agent.tell("Approach the table.")
    # the task takes no place: the primitive's reading stays
    assert actions(agent.tell("Toss the package onto the table.")) == ["put-down(package,table)"]


def test_a_learned_task_word_is_not_taught_again() -> None:
    agent = Agent()
    tell_all(agent, DISCARD)
    tell_all(agent, DELIVER)
    assert errors(agent.tell("Deliver means discard.")) == [
        "'deliver' already names something I know how to do."
    ]


def test_arguments_in_the_order_their_kinds_say() -> None:
    assert actions(Agent().tell("Drive two meters forward.")) == ["drive(forward,2)"]
    assert actions(Agent().tell("Drive forward two meters.")) == ["drive(forward,2)"]


def test_the_speaker_as_first_object_is_no_argument_of_a_primitive() -> None:
    agent = Agent(world="tabletop")
    assert actions(agent.tell("Show me the red block.")) == ["point(red-block)"]
    # a verb that names no primitive keeps it: a task to learn
    assert questions(Agent().tell("Show me the mug.")) == ["What is the goal or first subtask?"]


def test_down_there_in_the_room_it_stands_in_is_down() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the copy room.", "Pick up the stapler."])
    events = agent.tell("Put it down there.")
    assert actions(events) == ["put-down(stapler)"] and not agent.stack
    agent.tell("Pick it up.")
    assert actions(agent.tell("Put the stapler down here.")) == ["put-down(stapler)"]


def test_down_there_after_a_container_is_into_it() -> None:
    agent = Agent()
    tell_all(agent, ["Pick up the soda.", "Put the soda in the garbage.", "Pick up the mug."])
    assert actions(agent.tell("Put it down there.")) == ["put-down(mug,garbage)"]


def test_him_with_no_one_named_is_the_one_person_in_view() -> None:
    agent = Agent()
    tell_all(agent, ["Go to the main office.", "Pick up the book."])
    assert actions(agent.tell("Give it to him.")) == ["give(book,david)"]
    # no one in view: it still asks
    agent = Agent()
    agent.tell("Pick up the soda.")
    assert errors(agent.tell("Give it to her.")) == [
        "I don't know what 'her' is: nothing was named before it. Please name it."
    ]


@pytest.mark.parametrize(
    ("said", "done"),
    [
        (
            "After you pick up the soda, approach the garbage.",
            ["pick-up(soda)", "approach(garbage)"],
        ),
        ("Approach the garbage after picking up the soda.", ["pick-up(soda)", "approach(garbage)"]),
        (
            "Once you've picked up the soda, approach the garbage.",
            ["pick-up(soda)", "approach(garbage)"],
        ),
        ("Before going to the hallway, grab the soda.", ["pick-up(soda)", "go-to(hallway)"]),
        # "it" is the pantry, named by the step done second
        ("Before you open the pantry, approach it.", ["approach(pantry)", "open(pantry)"]),
    ],
)
def test_steps_said_out_of_order_are_done_in_order(said: str, done: list[str]) -> None:
    assert actions(Agent().tell(said)) == done


@pytest.mark.parametrize(
    "said",
    [
        "Go to the hallway after the meeting.",  # no command in the clause
        "Once you have the mug, go to the hallway.",  # a state, not a step
    ],
)
def test_a_clause_that_is_no_step_is_not_taken_as_one(said: str) -> None:
    agent = Agent()
    events = agent.tell(said)
    assert not actions(events) and not agent.stack and errors(events)


def test_steps_out_of_order_inside_a_task_are_its_steps_in_order() -> None:
    agent = Agent()
    agent.tell("Lead a tour.")
    events = agent.tell("After you go to the main office, say 'This is the main office.'")
    assert actions(events) == ["go-to(main-office)", "say(This is the main office.)"]
    assert questions(events) == ["What do I do next?"]


def test_a_primitive_verb_with_where_the_thing_is_from_picks_that_thing() -> None:
    agent = Agent()
    agent.tell("Go to the main office.")
    events = agent.tell("Grab the book from the desk.")
    assert actions(events) == ["pick-up(book)"] and not agent.stack


def test_a_direction_after_go_is_no_verb() -> None:
    agent = Agent()
    assert actions(agent.tell("Go forward 3 meters.")) == ["drive(forward,3)"]
    assert not agent.stack


def test_two_objects_a_person_first_are_the_learned_task_with_to() -> None:
    agent = Agent()
    tell_all(agent, DELIVER)
    agent.tell("Go to the kitchen.")
    assert actions(agent.tell("Deliver Bethany the soda."))[-1] == "give(soda,bethany)"
    assert not agent.stack


@pytest.mark.parametrize(
    ("said", "answer"),
    [
        ("Can you see the soda?", "Yes: the soda is visible."),
        ("Do you see the soda?", "Yes: the soda is visible."),
        ("Do you see the milk?", "I don't know where the milk is: I have not seen it."),
    ],
)
def test_asked_what_it_sees_it_answers_and_learns_nothing(said: str, answer: str) -> None:
    agent = Agent()
    events = agent.tell(said)
    assert [e.text for e in events if e.type == "message"] == [answer]
    assert not agent.stack and not actions(events)


def test_a_relation_said_the_other_way_round() -> None:
    agent = Agent()
    agent.tell("Deliver the package to David.")
    events = agent.tell("The package should end up with David.")
    assert actions(events)[-1] == "give(package,david)" and not agent.stack
    table = Agent(world="tabletop")
    assert actions(table.tell("Point to the block under the yellow block.")) == ["point(red-block)"]
    assert actions(table.tell("Point to the block beneath the yellow one.")) == ["point(red-block)"]


def test_another_thing_for_the_same_verb_is_done_after_it_or_refused_with_why() -> None:
    agent = Agent()
    open_both = agent.tell("Open the fridge and the pantry.")
    assert actions(open_both) == [
        "approach(fridge)",
        "open(fridge)",
        "approach(pantry)",
        "open(pantry)",
    ]
    agent.tell("Go to the copy room.")
    events = agent.tell("Grab the papers and the stapler.")
    assert actions(events) == ["pick-up(papers)"]  # the one arm keeps the papers
    assert errors(events) == [
        "I can't grab the stapler as well: I would have to undo what I just did."
    ]


def test_a_fact_said_as_the_goal_it_is_asked_for_is_taken_as_the_goal() -> None:
    agent = Agent()
    tell_all(agent, ["Approach the fridge.", "Open the fridge.", "Secure the fridge."])
    events = agent.tell("The fridge isn't open.")
    assert [e.text for e in events if e.type == "message"][:2] == [
        "No, I see that the fridge is open.",
        "So I take it as the goal.",
    ]
    assert actions(events) == ["close(fridge)"] and not agent.stack


@pytest.mark.parametrize(
    ("said", "answer"),
    [
        ("Where am I?", "I don't know where you are: you are not someone I can see."),
        ("Do you see David?", "I don't know where David is: I have not seen them."),
    ],
)
def test_questions_about_the_speaker_and_persons(said: str, answer: str) -> None:
    agent = Agent()
    events = agent.tell(said)
    assert [e.text for e in events if e.type == "message"] == [answer]
    assert not agent.stack and not actions(events)


def test_what_it_sees_is_listed_without_the_room() -> None:
    agent = Agent()
    (answer,) = [e.text for e in agent.tell("What do you see?") if e.type == "message"]
    assert answer.startswith("I see ") and "the soda" in answer and "kitchen" not in answer


@pytest.mark.parametrize(
    ("said", "done"),
    [
        ("Switch the light on.", ["switch-on(kitchen-light)"]),
        ("Turn the light on.", ["switch-on(kitchen-light)"]),
    ],
)
def test_on_at_the_end_is_the_verb_s_particle(said: str, done: list[str]) -> None:
    assert actions(Agent().tell(said)) == done


@wordnet
def test_an_adjective_no_thing_has_is_read_as_its_synonym() -> None:
    agent = Agent(world="tabletop")
    assert actions(agent.tell("Pick up the big blue block.")) == ["pick-up(blue-block)"]
    assert errors(Agent(world="tabletop").tell("Pick up the huge green block.")) == [
        "I don't see a huge green block."
    ]


def test_a_relative_clause_says_what_the_thing_is_like() -> None:
    agent = Agent(world="tabletop")
    said = "Point to the large block that is on the table and is blue."
    assert actions(agent.tell(said)) == ["point(blue-block)"]


@pytest.mark.parametrize(
    ("context", "said", "done"),
    [
        (["Discard the soda."], "The garbage should contain the soda.", "put-down(soda,garbage)"),
        (
            ["Discard the soda."],
            "When you're done, the soda should be in the garbage.",
            "put-down(soda,garbage)",
        ),
        (["Discard the soda."], "The goal: the soda is in the garbage.", "put-down(soda,garbage)"),
        (
            ["Deliver the package to David."],
            "David should end up with the package.",
            "give(package,david)",
        ),
        (
            ["Bring the red box to the main office."],
            "The goal is that it is there.",
            "put-down(box)",
        ),
    ],
)
def test_goals_in_other_words(context: list[str], said: str, done: str) -> None:
    agent = Agent()
    tell_all(agent, context)
    assert actions(agent.tell(said))[-1] == done and not agent.stack
