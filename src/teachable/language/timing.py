"""The transformer methods of time and lasting goals (grammar.lark's `timed`, `trigger`,
`unwatch`, `lasting` rules and the clock's `!` lines): "At 8:15, ...", "After five
minutes, ...", "... until 9:00", "Whenever you see ..., ...", "the soda is always in the
fridge", "Never leave the fridge open.", "! It is 9:00.", "! Ten minutes pass."; and loops
whose condition is said first ("While the fridge is closed, open it."). parser.py's
transformer takes them over."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from lark import Token, Transformer, v_args

from teachable.errors import ParseFailure
from teachable.language.frames import (
    CLOCK,
    Clause,
    ClockFrame,
    CommandFrame,
    FactFrame,
    GoalFrame,
    LoopFrame,
    NounPhrase,
    Number,
    StepsFrame,
    TimedFrame,
    TriggerFrame,
    UnwatchFrame,
    state_of,
)
from teachable.world.clock import parse_time

Predicate = tuple[str, NounPhrase | None]


@v_args(inline=True)
class TimingForms(Transformer[Token, object]):
    """`text` is the original sentence (set by the parser's transformer)."""

    text: str

    def lasting(self, word: Token) -> str:
        return word.lower()

    def wish_stays(
        self, subjects: tuple[NounPhrase, ...], predicate: Predicate
    ) -> tuple[Clause, ...]:
        """ "the fridge stays closed", "the soda should remain in the fridge": kept."""
        relation, obj = predicate
        return tuple(Clause(s, relation, obj, lasting="always") for s in subjects)

    def clock_time(self, time: Token | int, half: str | None = None) -> int:
        if isinstance(time, int):
            return time  # noon, midnight
        seconds = parse_time(f"{time} {half}" if half else str(time))
        if seconds is None:
            raise ParseFailure(self.text)  # "25:99" is no time of day
        return seconds

    def noon(self, word: Token) -> int:
        return 0 if word.lower() == "midnight" else 12 * 3600

    def half(self, word: Token) -> str:
        return word.lower().replace(".", "")

    def at_time(self, seconds: int) -> tuple[str, int | Number]:
        return "at", seconds

    def after_time(self, number: Number) -> tuple[str, int | Number]:
        return "after", number

    def timed(self, when: tuple[str, int | Number], body: CommandFrame | StepsFrame) -> TimedFrame:
        kind, value = when
        if kind == "at" and isinstance(value, int):
            return TimedFrame(self.text.strip(), body, at=value)
        assert isinstance(value, Number)
        return TimedFrame(self.text.strip(), body, after=value)

    def repeated_until_time(self, body: CommandFrame, seconds: int) -> LoopFrame:
        return LoopFrame(self.text.strip(), body, 0, (), True, clock=seconds)

    def repeated_first(self, test: str, *items: Any) -> LoopFrame:
        """ "While the package is on the table, pick it up and put it in the garbage."."""
        body = next(i for i in items if isinstance(i, CommandFrame | StepsFrame))
        clauses = tuple(c for item in items if isinstance(item, tuple) for c in item)
        return LoopFrame(self.text.strip(), body, 0, clauses, test == "until", first=True)

    def trigger(self, *items: Any) -> TriggerFrame:
        clauses = tuple(c for item in items if isinstance(item, tuple) for c in item)
        body = next(i for i in items if isinstance(i, CommandFrame | StepsFrame))
        return TriggerFrame(self.text.strip(), clauses, body)

    def unwatch(self, *items: Any) -> UnwatchFrame:
        """ "Stop watching for David."; "Stop watching." (every rule ends)."""
        thing = next((i for i in items if isinstance(i, NounPhrase)), None)
        return UnwatchFrame(self.text.strip(), thing)

    def event_verb(self, *words: Token) -> str:
        return " ".join(w.lower() for w in words)

    def event_clause(self, subjects: tuple[NounPhrase, ...], verb: str) -> tuple[Clause, ...]:
        """ "David arrives": the verb is the relation (the domain's lexicon names it)."""
        return tuple(Clause(subject, verb) for subject in subjects)

    def lasting_wish(self, lasting: str, verb: Token, *items: Any) -> GoalFrame:
        """ "Never leave the fridge open.": kept from holding; "Always keep the soda in the
        fridge.": kept holding."""
        clauses: list[Clause] = []
        for item in items:
            if isinstance(item, NounPhrase):  # "the fridge open"
                if (clause := state_of(item)) is None:
                    raise ParseFailure(self.text)
                clauses.append(clause)
            elif isinstance(item, tuple):
                clauses.extend(item)
        kept = tuple(
            replace(c, lasting=lasting, negated=c.negated != (lasting == "never")) for c in clauses
        )
        return GoalFrame(self.text.strip(), kept, only=True)

    def at_clock(self, seconds: int) -> Predicate:
        return CLOCK, NounPhrase(str(seconds), str(seconds))

    def time_passes(self, number: Number) -> ClockFrame:
        return ClockFrame(self.text.strip(), passes=number)

    def clock_fact(self, frame: FactFrame) -> FactFrame | ClockFrame:
        """ "It is 9:00." / "The time is 9:00.": the clock, not a fact about a thing."""
        times = [c for c in frame.clauses if c.relation == CLOCK and c.object is not None]
        if times and len(times) == len(frame.clauses):
            assert times[0].object is not None
            return ClockFrame(frame.text, at=int(times[0].object.head))
        return frame
