"""The English parser: sentences to exact frames, and ParseFailure for everything else."""

from __future__ import annotations

import logging
import re
import time
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from lark import Lark

from teachable.errors import ParseFailure
from teachable.language import parser
from teachable.language.frames import (
    NUMBER_WORDS,
    ArgValue,
    Clause,
    CommandFrame,
    DoneFrame,
    Frame,
    FrameArg,
    GoalFrame,
    NounPhrase,
    Number,
    Quoted,
    StopFrame,
)
from teachable.language.parser import parse, parse_noun_phrase

SODA = NounPhrase("the soda", "soda", (), "the")
GARBAGE = NounPhrase("the garbage", "garbage", (), "the")
PACKAGE = NounPhrase("the package", "package", (), "the")
STAPLER = NounPhrase("the stapler", "stapler", (), "the")
FRIDGE = NounPhrase("the fridge", "fridge", (), "the")
DAVID = NounPhrase("David", "david")


def obj(value: ArgValue) -> FrameArg:
    return FrameArg("", value)


def cmd(text: str, verb: str, *args: FrameArg, particle: str | None = None) -> CommandFrame:
    return CommandFrame(text, verb, particle, args)


def bare(text: str) -> NounPhrase:
    """A one-word noun phrase without a determiner: "David", "left"."""
    return NounPhrase(text, text.lower())


COMMANDS = [
    cmd("Pick up the soda.", "pick", obj(SODA), particle="up"),
    cmd("Pick the soda up.", "pick", obj(SODA), particle="up"),
    cmd("Put down the stapler.", "put", obj(STAPLER), particle="down"),
    cmd("Put the stapler down.", "put", obj(STAPLER), particle="down"),
    cmd("Put the soda in the garbage.", "put", obj(SODA), FrameArg("in", GARBAGE)),
    cmd("Put the soda into the garbage.", "put", obj(SODA), FrameArg("into", GARBAGE)),
    cmd("Put the soda onto the garbage.", "put", obj(SODA), FrameArg("onto", GARBAGE)),
    cmd("Put the soda on the garbage.", "put", obj(SODA), FrameArg("on", GARBAGE)),
    cmd("Put the soda inside the garbage.", "put", obj(SODA), FrameArg("inside", GARBAGE)),
    cmd("Put the soda under the garbage.", "put", obj(SODA), FrameArg("under", GARBAGE)),
    cmd("Put the soda behind the garbage.", "put", obj(SODA), FrameArg("behind", GARBAGE)),
    cmd("Put the soda next to the garbage.", "put", obj(SODA), FrameArg("next to", GARBAGE)),
    cmd(
        "Put the soda in front of the garbage.", "put", obj(SODA), FrameArg("in front of", GARBAGE)
    ),
    cmd("Take the soda out of the garbage.", "take", obj(SODA), FrameArg("out of", GARBAGE)),
    cmd("Take the soda from the garbage.", "take", obj(SODA), FrameArg("from", GARBAGE)),
    cmd("Take the soda off the garbage.", "take", obj(SODA), FrameArg("off", GARBAGE)),
    cmd(
        "Put the stapler down on the garbage.",
        "put",
        obj(STAPLER),
        FrameArg("on", GARBAGE),
        particle="down",
    ),
    cmd(
        "Put down the stapler near the garbage.",
        "put",
        obj(STAPLER),
        FrameArg("near", GARBAGE),
        particle="down",
    ),
    cmd("Deliver the package to David.", "deliver", obj(PACKAGE), FrameArg("to", DAVID)),
    cmd(
        "Deliver the green box to the office.",
        "deliver",
        obj(NounPhrase("the green box", "box", ("green",), "the")),
        FrameArg("to", NounPhrase("the office", "office", (), "the")),
    ),
    cmd(
        "Go to the copy room.",
        "go",
        FrameArg("to", NounPhrase("the copy room", "room", ("copy",), "the")),
    ),
    cmd(
        "Go into the kitchen.",
        "go",
        FrameArg("into", NounPhrase("the kitchen", "kitchen", (), "the")),
    ),
    cmd(
        "Go toward the kitchen.",
        "go",
        FrameArg("toward", NounPhrase("the kitchen", "kitchen", (), "the")),
    ),
    cmd(
        "Go towards the kitchen.",
        "go",
        FrameArg("towards", NounPhrase("the kitchen", "kitchen", (), "the")),
    ),
    cmd("Wait for David.", "wait", FrameArg("for", DAVID)),
    cmd("Wait at the garbage.", "wait", FrameArg("at", GARBAGE)),
    cmd("Lead a tour.", "lead", obj(NounPhrase("a tour", "tour", (), "a"))),
    cmd("Find David.", "find", obj(DAVID)),
    cmd("Find David Smith.", "find", obj(NounPhrase("David Smith", "smith", ("david",)))),
    cmd(
        "Find David Smith in the kitchen.",
        "find",
        obj(NounPhrase("David Smith", "smith", ("david",))),
        FrameArg("in", NounPhrase("the kitchen", "kitchen", (), "the")),
    ),
    cmd("Approach the garbage.", "approach", obj(GARBAGE)),
    cmd("Open the fridge.", "open", obj(FRIDGE)),
    cmd("Close the fridge.", "close", obj(FRIDGE)),
    cmd("Grab the soda.", "grab", obj(SODA)),
    cmd("Discard the mug.", "discard", obj(NounPhrase("the mug", "mug", (), "the"))),
    cmd("Frobnicate the soda.", "frobnicate", obj(SODA)),
    cmd("Give the package to David.", "give", obj(PACKAGE), FrameArg("to", DAVID)),
    cmd("Give David the package.", "give", obj(DAVID), obj(PACKAGE)),
    cmd(
        "Give David Smith the package.",
        "give",
        obj(NounPhrase("David Smith", "smith", ("david",))),
        obj(PACKAGE),
    ),
    cmd("Say 'This is the main office.'", "say", obj(Quoted("This is the main office."))),
    cmd(
        'Say "Here is where you can print papers."',
        "say",
        obj(Quoted("Here is where you can print papers.")),
    ),
    cmd(
        "Say ‘Here is where you make copies.’", "say", obj(Quoted("Here is where you make copies."))
    ),
    cmd("Say “Hello, David!”", "say", obj(Quoted("Hello, David!"))),
    cmd("Say 'I don't know.'", "say", obj(Quoted("I don't know."))),
    cmd("Say ‘It’s David’s mug.’", "say", obj(Quoted("It’s David’s mug."))),
    cmd("Say 'hello' to David.", "say", obj(Quoted("hello")), FrameArg("to", DAVID)),
    cmd("Say 'Hello'.", "say", obj(Quoted("Hello"))),
    cmd("Drive forward 2 meters.", "drive", obj(bare("forward")), obj(Number(2.0, "meters"))),
    cmd("Drive 2.5 meters forward.", "drive", obj(Number(2.5, "meters")), obj(bare("forward"))),
    cmd("Drive forward two meters.", "drive", obj(bare("forward")), obj(Number(2.0, "meters"))),
    cmd("Drive one meter.", "drive", obj(Number(1.0, "meter"))),
    cmd("Drive 3.", "drive", obj(Number(3.0))),
    cmd(
        "Turn 90 degrees to the left.",
        "turn",
        obj(Number(90.0, "degrees")),
        FrameArg("to", NounPhrase("the left", "left", (), "the")),
    ),
    cmd("Turn left.", "turn", obj(bare("left"))),
    cmd("Turn around.", "turn", obj(bare("around"))),
    cmd(
        "Turn the chair around.",
        "turn",
        obj(NounPhrase("the chair", "chair", (), "the")),
        obj(bare("around")),
    ),
    cmd("Go around the desk.", "go", FrameArg("around", NounPhrase("the desk", "desk", (), "the"))),
    cmd(
        "Put the chair around the desk.",
        "put",
        obj(NounPhrase("the chair", "chair", (), "the")),
        FrameArg("around", NounPhrase("the desk", "desk", (), "the")),
    ),
    cmd("Put the soda away.", "put", obj(SODA), particle="away"),
    cmd(
        "Go up to the desk.",
        "go",
        FrameArg("to", NounPhrase("the desk", "desk", (), "the")),
        particle="up",
    ),
    cmd("Look for David.", "look", FrameArg("for", DAVID)),
    cmd("Go back.", "go", particle="back"),
    cmd("Back up.", "back", particle="up"),
    cmd(
        "Go back to the office.",
        "go",
        FrameArg("to", NounPhrase("the office", "office", (), "the")),
        particle="back",
    ),
    cmd("Go down the hall.", "go", obj(NounPhrase("the hall", "hall", (), "the")), particle="down"),
    cmd("Pick it up.", "pick", obj(bare("it")), particle="up"),
    cmd(
        "Pick the green one up.",
        "pick",
        obj(NounPhrase("the green one", "one", ("green",), "the")),
        particle="up",
    ),
    cmd(
        "Go to the back office.",
        "go",
        FrameArg("to", NounPhrase("the back office", "office", ("back",), "the")),
    ),
    cmd(
        "Go to the next room.",
        "go",
        FrameArg("to", NounPhrase("the next room", "room", ("next",), "the")),
    ),
    cmd("Find the two boxes.", "find", obj(NounPhrase("the two boxes", "boxes", ("two",), "the"))),
    cmd(
        "Go to the copy-room.",
        "go",
        FrameArg("to", NounPhrase("the copy-room", "copy-room", (), "the")),
    ),
    cmd(
        "Go to David's office.",
        "go",
        FrameArg("to", NounPhrase("David's office", "office", ("david's",))),
    ),
    cmd("Go home.", "go", obj(bare("home"))),
    cmd("Halt.", "halt"),
    cmd(
        "Find the red mug in the kitchen.",
        "find",
        obj(NounPhrase("the red mug", "mug", ("red",), "the")),
        FrameArg("in", NounPhrase("the kitchen", "kitchen", (), "the")),
    ),
    cmd("Turn on the light.", "turn", FrameArg("on", NounPhrase("the light", "light", (), "the"))),
    cmd("Lead my tour.", "lead", obj(NounPhrase("my tour", "tour", (), "my"))),
    cmd("Find an apple.", "find", obj(NounPhrase("an apple", "apple", (), "an"))),
    cmd("Find this mug.", "find", obj(NounPhrase("this mug", "mug", (), "this"))),
    cmd("Find some soda.", "find", obj(NounPhrase("some soda", "soda", (), "some"))),
]


@pytest.mark.parametrize("frame", COMMANDS, ids=lambda frame: frame.text)
def test_command(frame: CommandFrame) -> None:
    assert parse(frame.text) == frame


def clause(
    subject: NounPhrase, relation: str, target: NounPhrase | None = None, negated: bool = False
) -> Clause:
    return Clause(subject, relation, target, negated)


GOALS = [
    ("The goal is that the soda is in the garbage.", clause(SODA, "in", GARBAGE)),
    ("The goal is that the soda is on the garbage.", clause(SODA, "on", GARBAGE)),
    ("The goal is that the soda is inside the garbage.", clause(SODA, "inside", GARBAGE)),
    ("The goal is that the soda is at the garbage.", clause(SODA, "at", GARBAGE)),
    ("The goal is that the soda is near the garbage.", clause(SODA, "near", GARBAGE)),
    ("The goal is that the soda is under the garbage.", clause(SODA, "under", GARBAGE)),
    ("The goal is that the soda is next to the garbage.", clause(SODA, "next to", GARBAGE)),
    ("The goal is that David is holding the package.", clause(DAVID, "holding", PACKAGE)),
    ("The goal is that David has the package.", clause(DAVID, "has", PACKAGE)),
    ("The goal is that the fridge is closed.", clause(FRIDGE, "closed")),
    ("The goal is that the fridge is open.", clause(FRIDGE, "open")),
    ("The goal is that the soda is grabbed.", clause(SODA, "grabbed")),
    ("The goal is that the soda is visible.", clause(SODA, "visible")),
    (
        "The goal is that the light is off.",
        clause(NounPhrase("the light", "light", (), "the"), "off"),
    ),
    (
        "The goal is that the laundry is done.",
        clause(NounPhrase("the laundry", "laundry", (), "the"), "done"),
    ),
    (
        "The goal is that you are in the kitchen.",
        clause(bare("you"), "in", NounPhrase("the kitchen", "kitchen", (), "the")),
    ),
    ("The goal is that the fridge is not open.", clause(FRIDGE, "open", negated=True)),
    ("The goal is that the soda isn't in the garbage.", clause(SODA, "in", GARBAGE, negated=True)),
    (
        "The goal is that the mugs are in the garbage.",
        clause(NounPhrase("the mugs", "mugs", (), "the"), "in", GARBAGE),
    ),
    ("The goal is the soda is in the garbage.", clause(SODA, "in", GARBAGE)),
    ("The goal is for the soda to be in the garbage.", clause(SODA, "in", GARBAGE)),
    ("The goal is for David to have the package.", clause(DAVID, "has", PACKAGE)),
    # "that" after "The goal is" is the conjunction; a second "that" is the determiner
    (
        "The goal is that that box is open.",
        clause(NounPhrase("that box", "box", (), "that"), "open"),
    ),
]


@pytest.mark.parametrize(("text", "expected"), GOALS, ids=[text for text, _ in GOALS])
def test_goal(text: str, expected: Clause) -> None:
    assert parse(text) == GoalFrame(text, (expected,))


@pytest.mark.parametrize(
    ("text", "verb_phrase", "args"),
    [
        ("Turn on the light.", "turn on", (obj(NounPhrase("the light", "light", (), "the")),)),
        ("Look around.", "look around", ()),
        ("Look for the soda.", "look for", (obj(SODA),)),
    ],
)
def test_the_word_after_the_verb_can_be_read_as_its_particle(
    text: str, verb_phrase: str, args: tuple[FrameArg, ...]
) -> None:
    """The grammar's particles are up, down, away, off, out, back and over; the interpreter
    may read a preposition or a lone word right after the verb as one too, when the
    domain's lexicon has the verb phrase ("turn on", "look around")."""
    frame = parse(text)
    assert isinstance(frame, CommandFrame)
    particled = frame.particled()
    assert particled is not None
    assert (particled.verb_phrase, particled.args) == (verb_phrase, args)
    for other in ("Pick up the soda.", "Put the soda in the garbage.", "Turn the mug."):
        command = parse(other)
        assert isinstance(command, CommandFrame) and command.particled() is None, other


def test_goal_with_several_clauses() -> None:
    text = (
        "The goal is that David is holding the package and the fridge is closed"
        " and you are near David."
    )
    assert parse(text) == GoalFrame(
        text,
        (
            clause(DAVID, "holding", PACKAGE),
            clause(FRIDGE, "closed"),
            clause(bare("you"), "near", DAVID),
        ),
    )


DONE = [
    "You are done.",
    "You're done",
    "You’re done.",
    "You are finished.",
    "Done.",
    "Finished!",
    "That's it.",
    "That’s it",
    "That is all.",
    "That's all",
    "You are all done.",
    "All done.",
]


@pytest.mark.parametrize("text", DONE)
def test_done(text: str) -> None:
    assert parse(text) == DoneFrame(text)


@pytest.mark.parametrize(
    "text",
    [
        "pick up the soda",
        "PICK UP THE SODA!",
        "Pick up the soda?",
        "Pick up the soda ...",
        "Please pick up the soda.",
        "Now pick up the soda.",
        "Then pick up the soda.",
        "Then, pick up the soda.",
        "OK, pick up the soda.",
        "Ok, now pick up the soda.",
        "Pick up the soda, please.",
        "Please pick up the soda please",
        "  Pick   up\tthe soda.  ",
    ],
)
def test_normalization(text: str) -> None:
    frame = parse(text)
    assert isinstance(frame, CommandFrame)
    assert (frame.verb, frame.particle, len(frame.args)) == ("pick", "up", 1)
    value = frame.args[0].value
    assert isinstance(value, NounPhrase)
    assert (value.head, value.modifiers, value.determiner) == ("soda", (), "the")
    assert value.text.lower() == "the soda"
    assert frame.text == text.strip()


def test_text_fields_keep_the_original_case() -> None:
    frame = parse("Deliver The Green Box to David Smith.")
    assert frame == cmd(
        "Deliver The Green Box to David Smith.",
        "deliver",
        obj(NounPhrase("The Green Box", "box", ("green",), "the")),
        FrameArg("to", NounPhrase("David Smith", "smith", ("david",))),
    )


def test_quoted_text_keeps_case_and_punctuation() -> None:
    frame = parse("SAY 'Hello, World!  How are you?'")
    assert frame == cmd(
        "SAY 'Hello, World!  How are you?'", "say", obj(Quoted("Hello, World!  How are you?"))
    )


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("the green one", NounPhrase("the green one", "one", ("green",), "the")),
        ("The green one.", NounPhrase("The green one", "one", ("green",), "the")),
        ("green one", NounPhrase("green one", "one", ("green",))),
        ("the one", NounPhrase("the one", "one", (), "the")),
        ("the red mug", NounPhrase("the red mug", "mug", ("red",), "the")),
        ("David", DAVID),
        ("David Smith", NounPhrase("David Smith", "smith", ("david",))),
        ("it", bare("it")),
        ("the big red mug, please", NounPhrase("the big red mug", "mug", ("big", "red"), "the")),
    ],
)
def test_noun_phrase(text: str, expected: NounPhrase) -> None:
    assert parse_noun_phrase(text) == expected


@pytest.mark.parametrize(
    "text", ["", "  ", "the", "in the kitchen", "Pick up the soda.", "the 'mug'"]
)
def test_noun_phrase_failure(text: str) -> None:
    with pytest.raises(ParseFailure):
        parse_noun_phrase(text)


@pytest.mark.parametrize(
    ("text", "column", "word"),
    [
        ("", 1, None),
        ("   ", 1, None),
        ("the the the", 9, "the"),
        ("The goal is that", 17, None),
        ("The goal is that the soda", 26, None),
        ("'", 1, "'"),
        ('"', 1, '"'),
        ("Say 'hello", 5, "'hello"),
        ("Go to the % room.", 11, "%"),
        ("Put the soda in.", 16, None),
        ("The soda was in the garbage.", 14, "in"),  # neither a fact nor a goal
        ("Pick up the soda. Put it down.", 19, "Put"),
        ("Go to the kitchen, and then", 28, None),  # a second step is missing
    ],
)
def test_failure_names_the_word(text: str, column: int | None, word: str | None) -> None:
    with pytest.raises(ParseFailure) as info:
        parse(text)
    assert (info.value.text, info.value.column, info.value.word) == (text, column, word)


@pytest.mark.parametrize(
    "text",
    [
        "a" * 100_000,
        "Pick up the " + "very " * 20_000 + "soda.",
        "Say '" + "x" * 100_000 + "'",
        "\x00",
        "🙂",
    ],
)
def test_long_or_strange_input_fails_quickly(text: str) -> None:
    start = time.perf_counter()
    with pytest.raises(ParseFailure):
        parse(text)
    assert time.perf_counter() - start < 1.0


def test_longest_accepted_input_parses_quickly() -> None:
    text = "Find the " + "big " * ((parser.MAX_LENGTH - 20) // 4) + "mug."
    assert len(text) <= parser.MAX_LENGTH
    start = time.perf_counter()
    frame = parse(text)
    assert time.perf_counter() - start < 1.0
    assert isinstance(frame, CommandFrame)
    assert isinstance(frame.args[0].value, NounPhrase)
    assert frame.args[0].value.head == "mug"


def test_every_number_word_of_the_grammar_has_a_value() -> None:
    grammar = (Path(parser.__file__).parent / "grammar.lark").read_text(encoding="utf-8")
    rule = re.search(r"^!_number_word:(.*?)\n\n", grammar, re.MULTILINE | re.DOTALL)
    assert rule is not None
    words = re.findall(r'"(\w+)"i', rule.group(1))
    assert sorted(words) == sorted(NUMBER_WORDS)
    for word, value in NUMBER_WORDS.items():
        assert parse(f"Drive {word} meters") == cmd(
            f"Drive {word} meters", "drive", obj(Number(float(value), "meters"))
        )


VOCABULARY = [
    "the", "a", "that", "goal", "is", "are", "not", "and", "you", "you're", "done", "that's", "it",
    "all", "pick", "up", "down", "put", "in", "into", "to", "next", "of", "out", "off", "around",
    "soda", "garbage", "David", "green", "one", "two", "2", "3.5", "meters", "please", "now", "ok",
    ",", ".", "!", "?", "'", '"', "‘", "’", "“", "”", "'hello'", "don't", "copy-room", "holding",
]  # fmt: skip
WORDS = st.lists(st.sampled_from(VOCABULARY) | st.text(max_size=3), max_size=14).map(" ".join)


@settings(max_examples=200, deadline=None)
@given(st.one_of(WORDS, st.text(), st.binary().map(lambda b: b.decode("utf-8", "replace"))))
def test_parse_returns_a_frame_or_raises_parse_failure(text: str) -> None:
    start = time.perf_counter()
    try:
        frame: Frame = parse(text)
    except ParseFailure as failure:
        assert failure.text == text
        assert failure.column is None or 1 <= failure.column <= len(text) + 1
        assert failure.word is None or failure.word in text
    else:
        assert isinstance(frame, Frame)  # any of the frames, "No." a correction among them
        assert frame.text == text.strip()
    try:
        phrase = parse_noun_phrase(text)
    except ParseFailure:
        pass
    else:
        assert phrase.text in text
    assert time.perf_counter() - start < 2.0


def test_the_grammar_has_only_the_intended_conflicts(caplog: pytest.LogCaptureFixture) -> None:
    """Shift/reduce conflicts only where a noun phrase or a number's unit may go on (WORD,
    "one"; "of" is none: "the can of soda" is read to its end, and a place said in a relative
    clause has no "of" of its own), where a comma may join another step or clause or end the
    sentence before "please" (COMMA), where "and" joins subjects before it joins clauses
    (AND: "the soda and the mug are ..."), where "and that" joins clauses (THAT), and where
    "there is" begins a clause of being somewhere (IS, ARE: "there is a mug on the table",
    never the place "there" said to be something); any other is a new ambiguity that lark
    would settle silently."""
    grammar = (Path(parser.__file__).parent / "grammar.lark").read_text(encoding="utf-8")
    with caplog.at_level(logging.DEBUG, logger="lark"):
        Lark(
            grammar,
            parser="lalr",
            lexer="contextual",
            start=["sentence", "statement", "noun_phrase", "fact"],
            debug=True,
        )
    conflicts = {
        record.args[0]
        for record in caplog.records
        if record.msg.startswith("Shift/Reduce") and isinstance(record.args, tuple)
    }
    assert conflicts == {"WORD", "ONE", "COMMA", "AND", "THAT", "IS", "ARE"}


def test_the_lark_parser_is_built_once() -> None:
    assert parser._lark() is parser._lark()


@pytest.mark.parametrize("text", ["Stop.", "cancel", "Never mind.", "Please abort"])
def test_stop(text: str) -> None:
    assert parse(text) == StopFrame(text)
