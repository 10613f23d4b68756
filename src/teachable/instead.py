"""What is said in place of a step taken back: "No, the soda.", "No, on the table.",
"Oops, I meant the soda.", "No, not the mug, the soda." say the last step again with one
thing or place changed; "Put it back." takes back the step that moved it.

The thing said in place is put where the step named the thing it is most like (a person for
a person, a container for a container), or where it named the one said after "not"; a
place said with its preposition takes the place of the step's own."""

from __future__ import annotations

from dataclasses import replace

from teachable.correcting import Checkpoint, Corrector, Undone
from teachable.errors import ParseFailure
from teachable.language import messages
from teachable.language.english import english
from teachable.language.frames import (
    ArgValue,
    CommandFrame,
    CorrectionFrame,
    Frame,
    FrameArg,
    NounPhrase,
    StepsFrame,
)
from teachable.language.grounding import Grounded, distinguishing
from teachable.language.interpret import Command, Interpreter, Overrides, Problem
from teachable.language.parser import parse_noun_phrase
from teachable.language.phrasing import Phrasing
from teachable.language.taking_back import TakenBack
from teachable.questioning import Clarification
from teachable.world.atoms import Atom, State

Place = tuple[int, int]  # a step of the sentence, and an argument of that step
Said = tuple[tuple[CommandFrame, ...], Overrides]  # steps said again, what "it" was then


class Instead:
    """Steps said again otherwise, from the checkpoint a correction goes back to."""

    def __init__(self, corrector: Corrector, interpreter: Interpreter, phrasing: Phrasing) -> None:
        self.corrector = corrector
        self.interpreter = interpreter
        self.phrasing = phrasing

    def put_back(self, frame: CommandFrame, command: Command) -> CorrectionFrame | None:
        """ "Put it back.", "Put the mug back.", for a task not known by these words: the
        last step taken back, when it moved each thing named; else why not, as a correction
        that says it. None when the verb is no word of English's `back`."""
        call = command.call
        if (
            command.kind != "new"
            or call.name.replace("-", " ") not in english().taking_back["back"]
        ):
            return None
        changed = self.corrector.changed()
        things = [a.value for a in call.args if a.kind == "entity"]
        if changed and all(t in changed for t in things):
            return CorrectionFrame(frame.text)
        named = messages.alternatives([self.phrasing.entity(t) for t in things], "and")
        return CorrectionFrame(
            frame.text, refused=messages.say("not_put_back", what=named or "anything")
        )

    def said(self, frame: CorrectionFrame, beliefs: State) -> Said | Problem:
        """The steps said in the place of the one a correction takes back, and what their
        pronouns refer to; why not, when one of them can't be taken ("No, put it on the
        shelf.", with no shelf): then nothing is taken back."""
        if frame.refused:
            return Problem(frame.refused)
        said = self.steps(frame, beliefs) if frame.meant is not None else (frame.steps, {})
        if isinstance(said, Problem):
            return said
        for step in said[0]:
            meant = self.interpreter.command(step, beliefs, said[1])
            if isinstance(meant, Problem):
                return meant
        return said

    def marked(self, frame: CorrectionFrame, back: TakenBack) -> CorrectionFrame:
        """The correction with what its form left out: "Wrong one." asks which one was
        meant; "... instead of the mug" names what the step to replace named."""
        instead_of = frame.instead_of
        if back.replaced:
            try:
                instead_of = FrameArg("", parse_noun_phrase(back.replaced))
            except ParseFailure:  # "Instead of picking it up, ...": the last step
                instead_of = None
        return replace(frame, which=back.which, instead=back.instead, instead_of=instead_of)

    def replaces(self, frame: CorrectionFrame, beliefs: State) -> bool:
        """Whether there is a step for what is said "instead" to replace: a step taken
        back, that named what "instead of" names; with none, what is said is the command."""
        point = self.corrector.latest()
        if point is None or not frame.instead or frame.meant is not None:
            return point is not None or not frame.instead
        old = frame.instead_of
        if old is None:
            return True
        referents = self.interpreter.referents
        now, referents.last = referents.last, point.named  # "it" as when the step was said
        try:
            return bool(self._places(_steps(point.frame), old, old, beliefs))
        finally:
            referents.last = now

    def which(self, point: Checkpoint | None, beliefs: State, what: str) -> Clarification | None:
        """After "Wrong one." (`what` "thing") or "Wrong place." ("place"): the step taken
        back, held up by "Which one did you mean?", among the things alike to the one it
        acted on (or the place it named) that it could be done on. None when the step named
        no such thing, or one nothing is like."""
        steps = _steps(point.frame) if point is not None else ()
        place = what == "place"
        for i, step in enumerate(steps):
            for arg in sorted(step.args, key=lambda a: bool(a.role) != place):  # the one meant
                old = self._entity(arg.value, beliefs)
                if old is None or not isinstance(arg.value, NounPhrase):
                    continue
                if place and not arg.role and self.interpreter.entities[old].kind != "location":
                    continue  # "Wrong place." after "Pick up the mug.": no place named
                needed = self._needed(step, old, beliefs)
                others = [
                    e
                    for e, entity in self.interpreter.entities.items()
                    if e != old
                    and entity.kind == self.interpreter.entities[old].kind
                    and needed <= self._afforded(e)
                    and isinstance(self.interpreter.command(step, beliefs, {arg.value: e}), Command)
                ]
                if not others:
                    return None
                options = messages.alternatives(
                    distinguishing(
                        tuple(others), self.interpreter.entities, self.interpreter.affordances
                    )
                )
                asked = messages.say("which_meant", old=self.phrasing.entity(old), options=options)
                return Clarification(step, arg.value, tuple(others), asked, {}, steps[i + 1 :])
        return None

    def _afforded(self, thing: str) -> frozenset[str]:
        """What the models test of a thing that it always is ("grabbable")."""
        static = self.interpreter.static
        return frozenset(p for p in self.interpreter.affordances if Atom(p, (thing,)) in static)

    def _needed(self, step: CommandFrame, old: str, beliefs: State) -> frozenset[str]:
        """What the step's action needs a thing to be that the one it acted on always is
        (picking up: grabbable); for a task of no model, what that one affords."""
        command = self.interpreter.command(step, beliefs, {})
        name = command.call.name if isinstance(command, Command) else ""
        models = [m for m in self.interpreter.models if m.name == name]
        tested = {t for m in models for p in m.params for t in p.types} | {
            lit.atom.pred
            for m in models
            for lit in m.pre
            if lit.positive and len(lit.atom.args) == 1
        }
        afforded = self._afforded(old)
        return frozenset(afforded & tested) or afforded

    def undo(self, beliefs: State, said: Said | None = None) -> Undone:
        """The last step taken back, and "it" what the step acted on; of what it changed, not
        what the first step `said` in its place changes anyway."""
        point = self.corrector.latest()
        first = self.interpreter.command(said[0][0], beliefs, said[1]) if said and said[0] else None
        instead = first.call if isinstance(first, Command) and first.kind == "primitive" else None
        undone = self.corrector.undo(instead)
        if undone.ok:
            self.refer_to(point, beliefs)
        return undone

    def refer_to(self, point: Checkpoint | None, beliefs: State) -> None:
        """After a step is taken back, "it" is what the step acted on ("Pick up the mug."
        ... "No, put it on the table."), else what it was before the step."""
        if point is None:
            return
        referents = self.interpreter.referents
        referents.last = {k: list(v) for k, v in point.named.items()}
        acted = [
            self._entity(a.value, beliefs)
            for s in _steps(point.frame)
            for a in s.args
            if not a.role
        ]
        for thing in reversed(acted):
            if thing is not None:
                referents.note(thing)

    def steps(self, frame: CorrectionFrame, beliefs: State) -> Said | Problem:
        """The step taken back, said again with `frame.meant` in its place, and what its
        pronouns referred to then."""
        point = self.corrector.latest()
        steps = _steps(point.frame) if point is not None else ()
        meant = frame.meant
        assert meant is not None
        if not steps:
            return Problem(messages.say("meant_no_step"))
        places = self._places(steps, meant, frame.instead_of, beliefs)
        if not places:
            old = frame.instead_of.value if frame.instead_of is not None else meant.value
            return Problem(messages.say("meant_not_named", what=_shown(old)))
        out = list(steps)
        for i, j in places:
            args = list(out[i].args)
            args[j] = FrameArg(meant.role or args[j].role, meant.value)
            out[i] = replace(out[i], args=tuple(args))
        assert point is not None
        referents = self.interpreter.referents
        now, referents.last = referents.last, point.named  # "it" as when the step was said
        try:
            overrides = {
                a.value: e
                for s in out
                for a in s.args
                if isinstance(a.value, NounPhrase)
                and referents.pronoun(a.value) is not None
                and (e := self._entity(a.value, beliefs)) is not None
            }
        finally:
            referents.last = now
        if not meant.role:  # "No, the table." after "Put it in the garbage.": "on the table"
            for i, j in places:
                out[i] = self._fitted(out[i], j, beliefs, overrides)
        return tuple(out), overrides

    def _fitted(
        self, step: CommandFrame, j: int, beliefs: State, overrides: Overrides
    ) -> CommandFrame:
        """The step with the preposition of its argument `j` one that the thing there is of
        a type for, in the models of the step's task, where its own is not."""
        arg = step.args[j]
        command = self.interpreter.command(step, beliefs, overrides)
        thing = self._entity(arg.value, beliefs)
        if not arg.role or not isinstance(command, Command) or thing is None:
            return step
        entity = self.interpreter.entities[thing]
        kinds = {entity.kind, *entity.categories, *entity.properties}
        roles = [
            p.role
            for m in self.interpreter.models
            if m.name == command.call.name
            for p in m.params
            if p.role and (not p.types or kinds & set(p.types))
        ]
        if not roles or arg.role in roles:
            return step
        args = list(step.args)
        args[j] = replace(arg, role=roles[0])
        return replace(step, args=tuple(args))

    def _places(
        self,
        steps: tuple[CommandFrame, ...],
        meant: FrameArg,
        instead_of: FrameArg | None,
        beliefs: State,
    ) -> list[Place]:
        """Where in the steps the thing (or place) said goes."""
        args = [(i, j, a) for i, s in enumerate(steps) for j, a in enumerate(s.args)]
        if instead_of is not None:  # "not the mug": wherever the mug was named
            old = self._entity(instead_of.value, beliefs)
            return [
                (i, j)
                for i, j, a in args
                if (not instead_of.role or a.role == instead_of.role)
                and (
                    _shown(a.value) == _shown(instead_of.value)
                    or (old is not None and self._entity(a.value, beliefs) == old)
                )
            ]
        if meant.role:  # "on the table": the step's place, of the same preposition first
            placed = [(i, j, a) for i, j, a in args if a.role]
            same = [(i, j) for i, j, a in placed if a.role == meant.role]
            return same[:1] or [(i, j) for i, j, _ in placed][-1:]
        new = self._entity(meant.value, beliefs)
        scored = [(self._likeness(new, a.value, beliefs), -i, j) for i, j, a in args]
        best = max(scored, default=None)  # the most alike; of a step, its place last named
        return [(-best[1], best[2])] if best is not None and best[0] > 0 else []

    def _entity(self, value: ArgValue, beliefs: State) -> str | None:
        if not isinstance(value, NounPhrase):
            return None
        g = self.interpreter.ground(value, beliefs, {})
        return g.entity if isinstance(g, Grounded) else None

    def _likeness(self, new: str | None, value: ArgValue, beliefs: State) -> int:
        """How alike the thing said and the one the step named are: of one kind, then of
        the categories and properties they share; 0 for what is no thing."""
        old = self._entity(value, beliefs)
        entities = self.interpreter.entities
        if new is None or old is None or old == new:
            return 1 if isinstance(value, NounPhrase) and old != new else 0
        a, b = entities[new], entities[old]
        shared = set(a.categories) & set(b.categories) | set(a.properties) & set(b.properties)
        return 1 + 4 * (a.kind == b.kind) + len(shared)


def _shown(value: ArgValue) -> str:
    return value.text.lower() if isinstance(value, NounPhrase) else str(value)


def _steps(frame: Frame) -> tuple[CommandFrame, ...]:
    if isinstance(frame, StepsFrame):
        return frame.steps
    return (frame,) if isinstance(frame, CommandFrame) else ()
