"""The transformer methods of the questions to the robot (grammar.lark's `question`
rules): what it can do and is doing, where things are, how it does a task, and why it did
or did not do something. parser.py's transformer takes them over."""

from __future__ import annotations

from typing import Any

from lark import Token, Transformer, v_args

from teachable.language.frames import CommandFrame, NounPhrase, QuestionFrame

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

    def ask_task(self, name: str, *rest: Any) -> QuestionFrame:
        """ "How do you discard something?", "What do you know about discarding?"."""
        return QuestionFrame(self.text.strip(), "task", task=name)

    def ask_goal(self, name: str) -> QuestionFrame:
        """ "What is the goal of deliver?"."""
        return QuestionFrame(self.text.strip(), "goal", task=name)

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
