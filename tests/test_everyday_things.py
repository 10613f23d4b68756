"""The things a command names, in everyday words: "both X and Y" as "X and Y", where a thing
is taken from ("out of the fridge", "from the pantry"), sets with a destination, corrections
("I meant the copy room, sorry."), fillers ("Um, ...") and words that are nearly known."""

from __future__ import annotations

from pathlib import Path

from conftest import actions, errors, questions, tell_all

from teachable import Agent
from teachable.language.frames import StepsFrame
from teachable.language.parser import parse

GOAL_Q = "What is the goal or first subtask?"


def said(events: list) -> str:
    return " ".join(e.text for e in events if e.type != "instructor")


# -- "both X and Y" --------------------------------------------------------------------------


def test_both_before_things_joined_by_and_reads_as_the_things() -> None:
    for verb in ("Put", "Throw", "Move"):
        with_both = parse(f"{verb} both the soda and the mug in the garbage.")
        plain = parse(f"{verb} the soda and the mug in the garbage.")
        assert isinstance(with_both, StepsFrame) and isinstance(plain, StepsFrame)
        assert [s.args for s in with_both.steps] == [s.args for s in plain.steps], verb


def test_both_things_go_to_the_one_destination() -> None:
    events = Agent().tell("Put both the soda and the mug in the garbage.")
    assert actions(events)[-1] == "put-down(mug,garbage)"
    assert "put-down(soda,garbage)" in actions(events)
    assert errors(events) == [] and questions(events) == []


def test_both_with_a_verb_to_learn_starts_the_same_lesson_as_and() -> None:
    for sentence in (
        "Bring both the stapler and the mug to the main office.",
        "Throw away both the papers and the soda.",
    ):
        agent, other = Agent(), Agent()
        events = agent.tell(sentence)
        plain = other.tell(sentence.replace("both ", ""))
        assert questions(events) == questions(plain) == [GOAL_Q], sentence
        assert actions(events) == actions(plain) == [], sentence


def test_several_things_for_a_task_to_learn_are_not_taught_inside_each_other() -> None:
    agent = Agent()
    events = agent.tell("Bring both the soda and the mug to the main office.")
    assert "say the rest again: 'bring the mug to the main office'" in said(events)
    assert questions(events) == [GOAL_Q]
    tell_all(agent, ["Pick up the soda.", "Go to the main office.", "Put it down."])
    events = agent.tell("You are done.")
    assert events[-1].text == "I am ready for a new task."
    events = agent.tell("Bring the mug to the main office.")
    assert actions(events)[-1] == "put-down(mug)" and questions(events) == []


def test_both_on_the_tabletop() -> None:
    events = Agent(world="tabletop").tell(
        "Put both the green block and the blue block in the pantry."
    )
    assert actions(events)[-2:] == ["pick-up(blue-block)", "put-down(blue-block,pantry)"]
    assert "put-down(green-block,pantry)" in actions(events)


def test_both_alone_is_still_the_things_named_together() -> None:
    agent = Agent()
    events = tell_all(agent, ["Open the fridge and the pantry.", "Close both."])
    assert actions(events)[-1] == "close(pantry)"
    assert "close(fridge)" in actions(events)


# -- where a thing is taken from -------------------------------------------------------------


def test_out_of_a_closed_container_opens_it_and_picks_the_thing_up() -> None:
    for sentence, thing, holder in (
        ("Take the milk out of the fridge.", "milk", "fridge"),
        ("Get the juice out of the pantry.", "juice", "pantry"),
        ("Remove the milk from the fridge.", "milk", "fridge"),
        ("Grab the apple out of the pantry.", "apple", "pantry"),
    ):
        agent = Agent()
        events = agent.tell(sentence)
        assert actions(events)[-1] == f"pick-up({thing})", sentence
        assert questions(events) == [] and errors(events) == [], sentence
        assert agent.learned_tasks() == []
        assert "Yes" in said(agent.tell(f"Is the {holder} open?")), sentence


def test_out_of_an_open_container_picks_the_thing_up() -> None:
    agent = Agent()
    events = tell_all(agent, ["Open the fridge.", "Grab the milk out of the fridge."])
    assert actions(events)[-1] == "pick-up(milk)"
    events = tell_all(agent, ["Put the milk in the pantry.", "Take the milk out of the pantry."])
    assert actions(events)[-1] == "pick-up(milk)"


def test_a_thing_known_elsewhere_is_not_seen_where_it_is_taken_from() -> None:
    events = Agent().tell("Take the soda out of the fridge.")
    assert errors(events) == ["I don't see a soda in the fridge."]
    assert actions(events) == []
    events = Agent().tell("Take the mug off the table.")
    assert errors(events) == ["I don't see a mug on the table."]


def test_out_of_inside_a_lesson_is_a_step_of_it() -> None:
    agent = Agent()
    events = tell_all(agent, ["Fetch the milk.", "Take the milk out of the fridge."])
    assert "pick-up(milk)" in actions(events)
    assert questions(events)[-1] == "What do I do next?"


# -- sets with a destination -----------------------------------------------------------------


def _on_the_table(agent: Agent) -> None:
    tell_all(agent, ["Pick up the soda.", "Put it on the table."])


def test_a_set_with_where_its_members_are_and_where_they_go() -> None:
    for sentence in (
        "Put everything on the table in the garbage.",
        "Put anything on the table in the garbage.",
        "Put whatever is on the table in the garbage.",
        "Put anything that is on the table in the garbage.",
        "Throw all the things on the table in the garbage.",
    ):
        agent = Agent()
        _on_the_table(agent)
        events = agent.tell(sentence)
        done = actions(events)
        assert "put-down(soda,garbage)" in done and "put-down(package,garbage)" in done, sentence
        assert errors(events) == [] and questions(events) == [], sentence
        assert agent.learned_tasks() == [], sentence


def test_a_set_said_by_where_it_is_taken_from() -> None:
    agent = Agent()
    _on_the_table(agent)
    events = agent.tell("Put everything from the table in the garbage.")
    assert "put-down(soda,garbage)" in actions(events)
    assert "put-down(package,garbage)" in actions(events)
    agent = Agent()
    events = tell_all(agent, ["Open the pantry.", "Put everything out of the pantry on the table."])
    for thing in ("apple", "cereal", "juice"):
        assert f"put-down({thing},table)" in actions(events)
    assert errors(events) == []


def test_whatever_is_somewhere_is_each_thing_there() -> None:
    agent = Agent()
    events = agent.tell("Pick up whatever is on the table.")
    assert actions(events) == ["pick-up(package)"]
    assert errors(events) == []


def test_a_set_and_its_destination_on_the_tabletop() -> None:
    agent = Agent(world="tabletop")
    events = agent.tell("Put all the blocks on the table in the pantry.")
    done = actions(events)
    for block in ("red", "blue", "green"):
        assert f"put-down({block}-block,pantry)" in done
    assert errors(events) == []


def test_a_learned_task_over_a_set_with_a_destination() -> None:
    agent = Agent(world="tabletop")
    tell_all(
        agent,
        [
            "Move the blue block to the pantry.",
            "Pick up the blue block.",
            "Put it in the pantry.",
            "You are done.",
        ],
    )
    events = agent.tell("Move all the blocks on the table to the pantry.")
    done = actions(events)
    assert "put-down(green-block,pantry)" in done and "put-down(red-block,pantry)" in done
    assert questions(events) == []


def test_a_task_taught_over_a_set_with_a_destination_is_done_for_the_others() -> None:
    agent = Agent(world="tabletop")
    events = agent.tell("Move all the blocks on the table to the pantry.")
    assert questions(events) == [GOAL_Q]
    events = tell_all(agent, ["Pick up the blue block.", "Put it in the pantry.", "You are done."])
    done = actions(events)
    for block in ("blue", "green", "red"):
        assert f"put-down({block}-block,pantry)" in done
    assert events[-1].text == "I am ready for a new task."


def test_anything_alone_is_still_one_thing() -> None:
    events = Agent().tell("Pick up anything.")
    assert actions(events) == []


# -- corrections in everyday words -------------------------------------------------------------


def test_a_move_corrected_goes_straight_to_the_place_meant() -> None:
    for correction in (
        "Oops, I meant the conference room.",
        "I meant the conference room, sorry.",
        "Sorry, I meant the conference room.",
        "No, the conference room.",
    ):
        agent = Agent()
        events = tell_all(agent, ["Go to the copy room.", correction])
        assert actions(events) == ["go-to(copy-room)", "go-to(conference-room)"], correction
        assert "as they were" not in said(events), correction
        assert "conference room" in said(agent.tell("Where are you?"))


def test_a_move_corrected_in_a_lesson_is_learned_as_meant() -> None:
    agent = Agent()
    tell_all(
        agent,
        [
            "Lead a tour.",
            "Go to the main office.",
            "I meant the copy room, sorry.",
            "Say 'Hi.'",
            "You are done.",
            "Go to the kitchen.",
        ],
    )
    events = agent.tell("Lead a tour.")
    assert actions(events) == ["go-to(copy-room)", "say(Hi.)"]
    assert questions(events) == []


def test_a_step_that_changed_nothing_is_corrected_too() -> None:
    for correction in ("Sorry, I meant the red one.", "No, the red one.", "I meant the red one."):
        agent = Agent(world="tabletop")
        events = tell_all(agent, ["Point to the blue block.", correction])
        assert actions(events) == ["point(blue-block)", "point(red-block)"], correction
        assert errors(events) == [], correction


def test_a_thing_corrected_is_put_back_first() -> None:
    agent = Agent(world="tabletop")
    events = tell_all(agent, ["Pick up the blue block.", "Sorry, I meant the green one."])
    assert actions(events) == [
        "pick-up(blue-block)",
        "put-down(blue-block)",
        "pick-up(green-block)",
    ]


def test_undo_after_opening_closes_again() -> None:
    agent = Agent()
    events = tell_all(agent, ["Open the fridge.", "Undo that."])
    assert actions(events)[-1] == "close(fridge)"
    assert "No" in said(agent.tell("Is the fridge open?"))
    events = tell_all(agent, ["Open the pantry.", "No, the fridge."])
    assert actions(events)[-3:] == ["close(pantry)", "approach(fridge)", "open(fridge)"]


# -- fillers and words nearly known ----------------------------------------------------------------


def test_fillers_before_a_sentence_are_dropped() -> None:
    for sentence, done in (
        ("Um, pick up the soda.", "pick-up(soda)"),
        ("Uh, go to the copy room.", "go-to(copy-room)"),
        ("Well, open the fridge.", "open(fridge)"),
        ("Hmm, well, open the pantry.", "open(pantry)"),
    ):
        events = Agent().tell(sentence)
        assert actions(events)[-1] == done, sentence
        assert errors(events) == [], sentence
    assert "kitchen" in said(Agent().tell("Um, where is the soda?"))


def test_a_filler_inside_a_lesson_is_dropped_too() -> None:
    agent = Agent()
    events = tell_all(agent, ["Discard the soda.", "Uh, pick up the soda."])
    assert actions(events) == ["pick-up(soda)"]
    assert agent.learned_tasks() == []


NEAR = (
    ("Pick up teh soda.", "teh", "the"),
    ("Go to the kichen.", "kichen", "kitchen"),
    ("Open the fridg.", "fridg", "fridge"),
    ("Put the mug on the tabel.", "tabel", "table"),
    ("Give the package to Dvaid.", "dvaid", "david"),
    ("Discard the sodaa.", "sodaa", "soda"),
)


def test_a_word_nearly_known_is_named_with_the_word_it_is_like() -> None:
    for sentence, word, known in NEAR:
        agent = Agent()
        events = agent.tell(sentence)
        assert actions(events) == [], sentence
        assert questions(events) == [], sentence
        assert errors(events) == [
            f"I don't know the word '{word}'. Did you mean '{known}'? Say it so."
        ], sentence
        assert agent.learned_tasks() == []


def test_a_word_nearly_known_on_the_tabletop_and_in_a_lesson() -> None:
    agent = Agent(world="tabletop")
    assert "Did you mean 'block'?" in said(agent.tell("Pick up the red blcok."))
    agent = Agent()
    events = tell_all(agent, ["Discard the soda.", "Pick up the sdoa."])
    assert "Did you mean 'soda'?" in said(events)
    assert actions(events) == []
    events = agent.tell("Pick up the soda.")
    assert actions(events) == ["pick-up(soda)"]


def test_words_of_their_own_are_not_taken_for_misspellings() -> None:
    for sentence in ("Lead a tour.", "Greet David.", "Lead a visit."):
        events = Agent().tell(sentence)
        assert questions(events) == [GOAL_Q], sentence
    events = Agent().tell("Pick up the stapler.")
    assert actions(events)[-1] == "pick-up(stapler)"
    events = Agent(world="tabletop").tell("Put all the blocks in the pantry.")
    assert "Did you mean" not in said(events)


def test_a_set_on_a_slot_of_the_task_taught_is_learned_and_runs_after_a_restart(
    tmp_path: Path,
) -> None:
    memory = tmp_path / "memory.sqlite"
    agent = Agent(memory=memory)
    events = tell_all(
        agent,
        ["Clean the table.", "Put everything on the table in the garbage.", "You are done."],
    )
    assert "put-down(package,garbage)" in actions(events)
    assert errors(events) == []
    again = Agent(memory=memory)
    events = tell_all(again, ["Pick up the soda.", "Put it on the table.", "Clean the table."])
    assert actions(events)[-1] == "put-down(soda,garbage)"
    assert questions(events) == [] and errors(events) == []


def test_undo_closes_what_a_step_opened_on_its_way() -> None:
    for lines in (
        ["Pick up the soda.", "Put it in the fridge.", "Undo that."],
        ["Get the milk from the fridge.", "Undo that."],
    ):
        agent = Agent()
        events = tell_all(agent, lines)
        assert actions(events)[-1] == "close(fridge)", lines
        assert "No" in said(agent.tell("Is the fridge open?")), lines
    assert "in the fridge" in said(agent.tell("Where is the milk?"))


def test_a_verb_nearly_known_is_named_with_the_verb_it_is_like() -> None:
    agent = Agent()
    events = tell_all(agent, ["Discard the soda.", "Pcik up the soda."])
    assert "I don't know the word 'pcik'. Did you mean 'pick'?" in said(events)
    assert actions(events) == []
    assert "Did you mean 'open'?" in said(Agent().tell("Opne the fridge."))
    assert said(Agent().tell("Blorp the soda.")) == "I don't know the word 'blorp'."


def test_a_filler_alone_is_acknowledged_not_taught() -> None:
    for filler in ("Um.", "Well.", "Uh..."):
        agent = Agent()
        events = agent.tell(filler)
        assert questions(events) == [] and errors(events) == [], filler
        assert agent.learned_tasks() == []
    events = Agent().tell("Um... pick up the soda.")
    assert actions(events) == ["pick-up(soda)"] and errors(events) == []
