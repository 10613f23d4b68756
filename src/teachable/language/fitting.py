"""Whether a command's words and arguments name a primitive task: the verb phrase's senses
in the domain's lexicon, each with its roles renamed, tried against the primitives' models
(their roles and the kinds of their arguments), and why words that nearly fit do not.

Arguments without a preposition may come in another order than the model's when their kinds
say which is which: "Drive two meters forward." is "Drive forward 2 meters." (a direction,
then a distance), as English lets the measure come first."""

from __future__ import annotations

import itertools
from collections.abc import Iterator, Sequence

from teachable.language import messages
from teachable.language.english import english
from teachable.language.lexicon import Lexicon
from teachable.language.meanings import Problem
from teachable.reasoning.models import ActionModel
from teachable.world.atoms import Atom, State
from teachable.world.calls import Arg, TaskCall

Signature = tuple[str, tuple[tuple[str, str], ...]]


class Primitives:
    """The primitive tasks of a domain, as a command can name them."""

    def __init__(self, lexicon: Lexicon, models: Sequence[ActionModel], static: State) -> None:
        self.lexicon = lexicon
        self.models = models
        self.signatures: set[Signature] = {m.signature for m in models}
        self.names = {m.name for m in models}
        self.static = static

    def fit(
        self, phrase: str, args: list[Arg], speaker: bool = False
    ) -> tuple[TaskCall | None, Problem | None]:
        """The primitive call the words name, if the arguments fit one of its models; and
        otherwise, when the roles fit but a concept stands where a thing is needed, why.
        With `speaker`, the senses said to the one who speaks ("show me ...")."""
        near_miss = None
        senses = [v for v in self.lexicon.senses(phrase) if v.speaker == speaker]
        arities = [len(sig) for name, sig in self.signatures if any(v.task == name for v in senses)]
        if arities and len(args) < min(arities):
            return None, Problem(messages.say("too_few", verb=phrase))
        fitting: list[TaskCall] = []
        for sense in senses:
            shaped = [Arg(sense.roles.get(a.role, a.role), a.value, a.kind) for a in args]
            if sense.double_object and len(shaped) == 2 and all(not a.role for a in shaped):
                p, o = shaped
                shaped = [o, Arg(sense.double_object, p.value, p.kind)]
            call = TaskCall(sense.task, tuple(shaped))
            if call.signature in self.signatures:
                fitting.append(call)
                continue
            reordered = self._reordered(call)
            if reordered is not None:  # "drive two meters forward"
                fitting.append(reordered)
                continue
            roles = tuple(a.role for a in shaped)
            renamed = any(a.role != b.role for a, b in zip(args, shaped, strict=True))
            for name, sig in self.signatures:
                if name == sense.task and tuple(r for r, _ in sig) == roles and near_miss is None:
                    # "Drive in a square" reads as go-to only by renaming "in": no near miss
                    near_miss = None if renamed else self._kind_miss(phrase, shaped, sig)
        if fitting:  # "Go to the garbage": approach it, since go-to takes a place
            return next((c for c in fitting if self._types_fit(c)), fitting[0]), None
        told = None if speaker else self._without_speaker(args)
        if told is not None:  # "Show me the red block."
            return self.fit(phrase, told, speaker=True)[0], near_miss
        return None, near_miss

    @staticmethod
    def _without_speaker(args: list[Arg]) -> list[Arg] | None:
        """The arguments without a first object that names the one who speaks ("me"), when
        another object follows it."""
        if len(args) < 2 or args[0].role or args[1].role or args[0].kind != "concept":
            return None
        return args[1:] if args[0].value in english().speaker else None

    def _reordered(self, call: TaskCall) -> TaskCall | None:
        """The call with its arguments without a preposition in the one other order whose
        kinds fit a model of the task, if exactly one does; those of one kind keep their
        order."""
        plain = [i for i, a in enumerate(call.args) if not a.role]
        kinds = {a.kind for a in call.args if not a.role}
        if len(plain) < 2 or len(kinds) < 2:
            return None
        found: set[TaskCall] = set()
        for order in self._orders([call.args[i] for i in plain]):
            args = list(call.args)
            for i, a in zip(plain, order, strict=True):
                args[i] = a
            moved = TaskCall(call.name, tuple(args))
            if moved != call and moved.signature in self.signatures:
                found.add(moved)
        return found.pop() if len(found) == 1 else None

    @staticmethod
    def _orders(args: list[Arg]) -> Iterator[tuple[Arg, ...]]:
        for order in itertools.permutations(args):
            same_kind_in_order = all(
                [a for a in order if a.kind == k] == [a for a in args if a.kind == k]
                for k in {a.kind for a in args}
            )
            if same_kind_in_order:
                yield order

    def _types_fit(self, call: TaskCall) -> bool:
        """Whether the call's things have the types one of its models asks for."""
        for model in self.models:
            if model.signature != call.signature:
                continue
            if all(
                not p.types or any(Atom(t, (a.value,)) in self.static for t in p.types)
                for p, a in zip(model.params, call.args, strict=True)
                if a.kind == "entity"
            ):
                return True
        return False

    @staticmethod
    def _kind_miss(verb: str, args: list[Arg], sig: tuple[tuple[str, str], ...]) -> Problem | None:
        """Why words that fit a primitive's roles do not fit its kinds: a concept where a
        thing is needed ("Pick up a unicorn"), or where words to say are ("Say hello")."""
        for a, (_, kind) in zip(args, sig, strict=True):
            if a.kind != "concept" or kind == "concept":
                continue
            if kind == "text":
                return Problem(messages.say("quote", verb=verb, words=a.value.replace("-", " ")))
            return Problem(messages.say("unseen", what=messages.indefinite(a.value.split("-"))))
        return None
