"""The transformer methods of the questions to the robot (grammar.lark's `question`
rules): what it can do and is doing, where things are, how it does a task, and why it did
or did not do something. parser.py's transformer takes them over."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from lark import Token, Transformer, v_args

from teachable.language.asked import is_hand
from teachable.language.frames import CommandFrame, NounPhrase, QuestionFrame
from teachable.language.verbs import base_form

YOU = NounPhrase("you", "you")  # the robot asked about
HERE = NounPhrase("here", "here")  # where it stands

SEEN = "seen"  # as in "Is the soda seen?": the lexicon names its predicate (visible)


@v_args(inline=True)
class QuestionForms(Transformer[Token, object]):
    """`text` is the original sentence (set by the parser's transformer)."""

    text: str

    def ask_abilities(self, *words: Token) -> QuestionFrame:
        return QuestionFrame(self.text.strip(), "abilities")

    def ask_doing(self, *words: Token) -> QuestionFrame:
        return QuestionFrame(self.text.strip(), "doing")

    def ask_time(self, *words: Token) -> QuestionFrame:
        return QuestionFrame(self.text.strip(), "time")

    def ask_holding(self, *words: Token) -> QuestionFrame:
        return QuestionFrame(self.text.strip(), "holding")

    def ask_where(self, subject: NounPhrase) -> QuestionFrame:
        return QuestionFrame(self.text.strip(), "where", subject)

    def ask_contents(self, relation: str, place: NounPhrase) -> QuestionFrame:
        return QuestionFrame(self.text.strip(), "contents", place, relation)

    def ask_who(self, relation: str, place: NounPhrase) -> QuestionFrame:
        return QuestionFrame(self.text.strip(), "who", place, relation)

    def ask_seen(self, subject: NounPhrase) -> QuestionFrame:
        """ "Do you see the soda?": whether it is visible."""
        return QuestionFrame(self.text.strip(), "whether", subject, SEEN)

    def ask_visible(self, *words: Token) -> QuestionFrame:
        """ "What do you see?": what is in view."""
        return QuestionFrame(self.text.strip(), "visible")

    def ask_where_speaker(self, *words: Token) -> QuestionFrame:
        """ "Where am I?": the instructor is no thing of the world."""
        return QuestionFrame(self.text.strip(), "where_speaker")

    def ask_where_in(self, kind: Token, subject: NounPhrase, relation: str) -> QuestionFrame:
        """ "What room is David in?": where it is."""
        return QuestionFrame(self.text.strip(), "where", subject)

    def ask_where_self(self, *words: Token) -> QuestionFrame:
        """ "Where are we?": where the robot is, the instructor beside it."""
        return QuestionFrame(self.text.strip(), "where", YOU)

    def ask_known(self, subject: NounPhrase) -> QuestionFrame:
        """ "Who is David?", "What is the mug?", "Do you know David?": what it knows of it."""
        return QuestionFrame(self.text.strip(), "known", subject)

    def ask_known_who(self, subject: NounPhrase) -> QuestionFrame:
        """ "Who is David?", "Who is here?": as "What is ...?", of people."""
        return QuestionFrame(self.text.strip(), "known", subject, "who")

    def ask_did_thing(self, *words: Token | str) -> QuestionFrame:
        """ "What did you pick up?": the things the session's steps of that verb were done to."""
        return QuestionFrame(self.text.strip(), "did_thing", task=" ".join(map(str, words)).lower())

    def ask_has(
        self, thing: NounPhrase, relation: str | None = None, place: NounPhrase | None = None
    ) -> QuestionFrame:
        """ "Do you have the mug (in your hand)?", "Do you have anything?": whether it holds
        it; "Do you have anything in the fridge?": whether anything is there."""
        if place is not None and relation is not None and not is_hand(place):
            return QuestionFrame(self.text.strip(), "whether", thing, relation, place)
        return QuestionFrame(self.text.strip(), "whether", YOU, "has", thing)

    def ask_has_of(self, holder: NounPhrase, thing: NounPhrase) -> QuestionFrame:
        """ "Does David have the package?"."""
        return QuestionFrame(self.text.strip(), "whether", holder, "has", thing)

    def ask_finished(self, *words: Token) -> QuestionFrame:
        """ "Have you finished?", "Are you done?": whether the task at hand is over."""
        return QuestionFrame(self.text.strip(), "finished")

    def ask_count(self, *words: Token) -> QuestionFrame:
        """ "How many rooms are there?": the things of a kind it knows of."""
        named = [w for w in words if w.type == "WORD"]
        *modifiers, head = (w.lower() for w in named)
        text = self.text[named[0].start_pos : named[-1].end_pos]
        return QuestionFrame(self.text.strip(), "count", NounPhrase(text, head, tuple(modifiers)))

    def ask_learned(self, *words: Token) -> QuestionFrame:
        """ "What did you learn?", "What have you learned?": the tasks taught."""
        return QuestionFrame(self.text.strip(), "learned")

    def ask_did_what(self, *words: Token) -> QuestionFrame:
        """ "What did you do?", "What have you done so far?": the session's tasks and steps."""
        return QuestionFrame(self.text.strip(), "did_what")

    def ask_did_last(self, *words: Token) -> QuestionFrame:
        """ "What did you just do?": the last task or command, and its steps."""
        return QuestionFrame(self.text.strip(), "did_last")

    def ask_been(self, *words: Token) -> QuestionFrame:
        """ "Where have you been?": the places it went to in this session."""
        return QuestionFrame(self.text.strip(), "been")

    def ask_where_put(self, verb: Token, thing: NounPhrase) -> QuestionFrame:
        """ "Where did you put the soda?": where it is now, if a step of this session moved
        it."""
        return QuestionFrame(self.text.strip(), "where_put", thing, task=verb.lower())

    def ask_did(self, command: CommandFrame) -> QuestionFrame:
        """ "Did you close the fridge?": whether a step of this session did that."""
        return QuestionFrame(self.text.strip(), "did", command=command)

    def ask_did_perfect(self, command: CommandFrame) -> QuestionFrame:
        """ "Have you opened the fridge?": "Did you open the fridge?"."""
        verb = base_form(command.verb) or command.verb
        return QuestionFrame(self.text.strip(), "did", command=replace(command, verb=verb))

    def ask_been_to(self, relation: str, place: NounPhrase) -> QuestionFrame:
        """ "Have you been to the kitchen?": whether it was there in this session."""
        return QuestionFrame(self.text.strip(), "been_to", place, relation)

    def ask_remembered(self, *words: Token) -> QuestionFrame:
        """ "What do you remember?": the values it keeps in its memory and holds for the task."""
        return QuestionFrame(self.text.strip(), "remembered")

    def ask_task(self, name: str, *rest: Any) -> QuestionFrame:
        """ "How do you discard something?", "What do you know about discarding?"."""
        return QuestionFrame(self.text.strip(), "task", task=name)

    def ask_goal(self, *items: Token | str) -> QuestionFrame:
        """ "What is the goal of deliver?" (after its determiner)."""
        return QuestionFrame(self.text.strip(), "goal", task=str(items[-1]))

    def task_name(self, word: Token) -> str:
        return word.lower()

    def ask_why(self, *items: Token | CommandFrame) -> QuestionFrame:
        """ "Why did you approach the garbage?"; "Why?" (of the last action)."""
        command = next((i for i in items if isinstance(i, CommandFrame)), None)
        return QuestionFrame(self.text.strip(), "why", command=command)

    def ask_why_not(self, *items: Token | CommandFrame) -> QuestionFrame:
        """ "Why didn't you open the fridge?"."""
        command = next(i for i in items if isinstance(i, CommandFrame))
        return QuestionFrame(self.text.strip(), "why_not", command=command, negated=True)

    def ask_would(self, *items: Token | CommandFrame) -> QuestionFrame:
        """ "What would you do to discard the mug?": a dry run."""
        command = next(i for i in items if isinstance(i, CommandFrame))
        return QuestionFrame(self.text.strip(), "would", command=command)

    # -- what it holds, what is here, what became of a thing, what it learns and does next

    def ask_holding_in(self, *items: Token | str | NounPhrase) -> QuestionFrame:
        """ "What do you have in your gripper?": what it holds, or what is in the place."""
        *_, relation, place = (None, None, *items)
        if not isinstance(place, NounPhrase):  # "What have you got?"
            return QuestionFrame(self.text.strip(), "holding")
        return QuestionFrame(self.text.strip(), "holding", place, str(relation))

    def ask_kind_in(self, kind: Token, *items: Token | str | NounPhrase) -> QuestionFrame:
        """ "Which block is on the table?": the things of the kind there."""
        *_, relation, place = items
        assert isinstance(place, NounPhrase)
        thing = NounPhrase(str(kind), kind.lower())
        return QuestionFrame(self.text.strip(), "kind_in", thing, str(relation), place)

    def ask_around(self, *words: Token) -> QuestionFrame:
        """ "What is around?": what is where the robot stands."""
        return QuestionFrame(self.text.strip(), "known", HERE)

    def ask_around_who(self, *words: Token) -> QuestionFrame:
        """ "Who is nearby?": who is where the robot stands."""
        return QuestionFrame(self.text.strip(), "known", HERE, "who")

    def ask_place_here(self, kind: Token, *words: Token) -> QuestionFrame:
        """ "What room is this?": the place of that kind where the robot stands."""
        place = NounPhrase(str(kind), kind.lower())
        return QuestionFrame(self.text.strip(), "place_here", place)

    def ask_holding_kind(self, kind: Token, *words: Token) -> QuestionFrame:
        """ "Which block are you holding?", "Which block do you have?": the one held."""
        thing = NounPhrase(str(kind), kind.lower())
        return QuestionFrame(self.text.strip(), "held_kind", thing, object=YOU)

    def ask_here(self, subject: NounPhrase, negated: bool, *words: Token) -> QuestionFrame:
        """ "Is the mug here?", "Is David around?": whether it is where the robot is."""
        return QuestionFrame(self.text.strip(), "here", subject, negated=negated)

    def ask_happened(self, *items: Token | NounPhrase) -> QuestionFrame:
        """ "What happened to the soda?", "What did you do to the mug?"."""
        thing = items[-1]
        assert isinstance(thing, NounPhrase)
        return QuestionFrame(self.text.strip(), "happened", thing)

    def ask_where_did(self, said: NounPhrase) -> QuestionFrame:
        """ "Where did the soda go?": the noun phrase took the verb along (asked.py)."""
        return QuestionFrame(self.text.strip(), "where_did", said)

    def ask_did_first(self, *words: Token) -> QuestionFrame:
        """ "What did you do first?": the session's first task or command."""
        return QuestionFrame(self.text.strip(), "did_first")

    def ask_did_before(self, *words: Token) -> QuestionFrame:
        """ "What did you do before that?": the task before the one last told of."""
        return QuestionFrame(self.text.strip(), "did_before")

    def ask_learning(self, *words: Token) -> QuestionFrame:
        """ "What are you learning?": the task being taught, if any."""
        return QuestionFrame(self.text.strip(), "learning")

    def ask_next(self, *words: Token) -> QuestionFrame:
        """ "What's next?": in a lesson, the question it waits on; else that it waits."""
        return QuestionFrame(self.text.strip(), "next")
