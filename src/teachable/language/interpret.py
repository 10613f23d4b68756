"""From frames to what they mean here: a task call, or a goal over entities (goals.py
reads goal sentences; meanings.py holds the values both give).

Outcomes are values: the meaning, a problem to tell the instructor about, or a question
(which of several things is meant)."""

from __future__ import annotations

from collections.abc import Callable, Collection, Mapping, Sequence
from dataclasses import replace

from teachable.language import messages, places, restrictions
from teachable.language.english import english, seconds_in, seconds_of
from teachable.language.fitting import Primitives
from teachable.language.frames import (
    CommandFrame,
    FrameArg,
    GoalFrame,
    NounPhrase,
    Number,
    Quoted,
    Restriction,
)
from teachable.language.goals import predicate_types, read_goal
from teachable.language.grounding import (
    Ambiguous,
    Concept,
    Grounded,
    Grounding,
    UnknownWord,
    Unowned,
    Unresolved,
    Unseen,
    distinguishing,
    ground_noun_phrase,
    is_english,
    word_index,
)
from teachable.language.known import POSSESSIVE, Naming, owned, possessive, unowned
from teachable.language.lexicon import Lexicon
from teachable.language.meanings import Command, Goal, Offer, Overrides, Phrases, Problem, Which
from teachable.language.offers import dative, offered, said_again, undoing
from teachable.language.places import current_location, here_is, where_it_is, without_here
from teachable.language.referents import Referents
from teachable.language.restrictions import hinted, holding_up, is_locative, narrow, placing
from teachable.language.spelling import near, unknown_word
from teachable.language.verbs import is_verb
from teachable.reasoning.match import facts
from teachable.reasoning.models import ActionModel
from teachable.tasks.tcn import TCN, identity_of, tasks_named
from teachable.world.atoms import Atom, Literal, State
from teachable.world.calls import Arg, TaskCall
from teachable.world.entities import Entity, World

__all__ = ["Command", "Goal", "Interpreter", "Offer", "Overrides", "Phrases", "Problem", "Which"]


class Interpreter:
    def __init__(
        self,
        world: World,
        lexicon: Lexicon,
        models: Sequence[ActionModel],
        learned: Callable[[], Mapping[tuple[str, tuple[tuple[str, str], ...]], TCN]],
        synonyms: Callable[[], Mapping[str, str]] = dict,
        told: Callable[[], Collection[Atom]] = frozenset,
    ) -> None:
        self.world = world
        self.lexicon = lexicon
        self.models = models
        self.learned = learned
        self.synonyms = synonyms  # verb phrases taught as other words for tasks
        self.primitives = Primitives(lexicon, models, world.static_state())
        self.primitive_names = self.primitives.names
        # Properties the models test: what things afford, not how they look.
        self.affordances = frozenset(
            {lit.atom.pred for m in models for lit in m.pre if len(lit.atom.args) == 1}
            | {t for m in models for p in (*m.params, *m.extra) for t in p.types}
        )
        self.arity: dict[str, int] = {}
        for m in models:
            for lit in (*m.pre, *(Literal(a) for a in (*m.add, *m.delete))):
                self.arity.setdefault(lit.atom.pred, len(lit.atom.args))
        for a in world.static_state() | world.initial:
            self.arity.setdefault(a.pred, len(a.args))
        words: set[str] = set(lexicon.words) | set(self.arity)
        for e in world.entities.values():
            words |= e.words
        self.vocabulary = frozenset(words)
        self.referents = Referents(world)
        self.types = predicate_types(models)  # "the garbage contains the soda": not a liquid
        self.static = world.static_state()
        self.last_call: TaskCall | None = None
        self.hints: tuple[Atom, ...] = ()  # "from the fridge": where the last command's thing is
        self.named: set[str] = set()  # what the command being read names, for its pronouns
        self.naming = Naming(world.entities, told, self.arity)  # "The fork is a utensil."
        word_index(self.naming.entities())  # the kinds told before are words from the start

    @property
    def entities(self) -> Mapping[str, Entity]:
        """The world's entities, named also by the kinds told of them."""
        return self.naming.entities()

    # -- noun phrases ----------------------------------------------------------------------

    def ground(self, np: NounPhrase, beliefs: State, overrides: Overrides) -> Grounding:
        if np in overrides:
            return Grounded(overrides[np])
        if self.referents.pronoun(np) is not None:
            # never a place its own phrase names: "Take it out of the fridge." is not the fridge
            places = (self.ground(r.place, beliefs, overrides) for r in np.where)
            named = {*self.named, *(g.entity for g in places if isinstance(g, Grounded))}
            meant = self.referents.resolve(np, exclude=named)
            if meant is None:  # "him", no one named yet: the one person in view
                meant = self.referents.present(np, beliefs, exclude=self.named)
            return Grounded(meant) if meant is not None else Unresolved(np.text)
        if "other" in np.modifiers:
            return self._other(np, beliefs)
        if np.where:
            base = replace(np, where=())
            if base in overrides:  # the answer to "Which one?" about the phrase before
                return Grounded(overrides[base])
            return self._restricted(np, beliefs, overrides)
        visible = {a.args[0] for a in facts(beliefs, "visible")}
        g = ground_noun_phrase(np, self.entities, visible, self.vocabulary)
        split = possessive(np) if not isinstance(g, Grounded | Ambiguous) else None
        if split is None:
            return g
        relation = self.lexicon.relations.get(POSSESSIVE, POSSESSIVE)  # "David's mug"
        return owned(np, split, lambda p: self.ground(p, beliefs, overrides), relation, beliefs)

    def _restricted(
        self,
        np: NounPhrase,
        beliefs: State,
        overrides: Overrides,
        among: Collection[str] | None = None,
    ) -> Grounding:
        """ "the block on the red block": the things the words fit (of `among`, when it
        answers "Which one?"), narrowed to those where the phrase says."""
        base = replace(np, where=())
        g = ground_noun_phrase(base, self.entities, set(), self.vocabulary, among=among)
        if among is not None and not isinstance(g, Grounded | Ambiguous):
            g = Ambiguous(np, tuple(sorted(among)))  # "the one on the table": the words say little
        if isinstance(g, Grounded):
            candidates: list[str] = [g.entity]
        elif isinstance(g, Ambiguous):
            candidates = list(g.candidates)
        else:
            return g
        for r in np.where:
            place = self.ground(r.place, beliefs, overrides)
            if not isinstance(place, Grounded):
                return place
            inverse = self.lexicon.inverse.get(r.relation)  # "the block under the yellow one"
            if inverse is not None:
                candidates = holding_up(candidates, place.entity, inverse, beliefs)
                continue
            relation = placing(r.relation, self.lexicon.relations)
            room = self.world.entities[place.entity].kind == "location"
            narrowed = narrow(candidates, place.entity, relation, beliefs, through=room)
            found = hinted(candidates, narrowed, r.relation, place.entity, beliefs, self.types)
            candidates, self.hints = found or (narrowed, self.hints)  # "from the fridge"
        if len(candidates) == 1:
            return Grounded(candidates[0])
        return Ambiguous(np, tuple(candidates)) if candidates else Unseen(np)

    def _other(self, np: NounPhrase, beliefs: State) -> Grounding:
        """ "the other large block", "the other one": what fits, but not what was named last."""
        rest = replace(np, modifiers=tuple(m for m in np.modifiers if m != "other"))
        pool: tuple[str, ...] = ()
        if rest.head not in ("one", "thing") or rest.modifiers:
            g = ground_noun_phrase(rest, self.entities, set(), self.vocabulary)
            pool = g.candidates if isinstance(g, Ambiguous) else ()
            pool = (g.entity,) if isinstance(g, Grounded) else pool
        left = self.referents.others(pool)
        if len(left) == 1:
            return Grounded(left[0])
        return Ambiguous(np, tuple(left)) if left else Unseen(np)

    def ground_among(self, np: NounPhrase, beliefs: State, among: Collection[str]) -> Grounding:
        """The answer to "Which one do you mean?": one of `among`."""
        if np.where:
            return self._restricted(np, beliefs, {}, among)
        return ground_noun_phrase(np, self.entities, set(), self.vocabulary, among=among)

    def is_person(self, entity: str) -> bool:
        known = self.entities.get(entity)
        return known is not None and known.kind == "person"

    def is_place_np(self, np: NounPhrase) -> bool:
        return self.referents.pronoun(np) == "place"

    def is_place_pronoun(self, word: str) -> bool:
        return self.referents.pronoun(NounPhrase(word, word)) == "place"

    @property
    def place_role(self) -> str:
        return self.referents.place_role

    def note(self, call: TaskCall) -> None:
        """Remember what a command named, for the pronouns of what follows."""
        self.last_call = call
        # the thing acted on last, so that it is "it" next ("Put the soda on the table." then
        # "Pick it up."): a place it went to is "there"
        for a in sorted(call.args, key=lambda a: not a.role):
            if a.kind == "entity":
                self.referents.note(a.value, a.role)
        self.referents.also = False  # named together only with what this command named

    def note_entities(self, named: Mapping[str, object]) -> None:
        for entity in named:
            self.referents.note(entity)

    def problem_of(self, g: Grounding) -> Problem | Which | None:
        if isinstance(g, Unresolved):
            return Problem(messages.say("pronoun", word=g.word))
        if isinstance(g, UnknownWord):
            return Problem(unknown_word(g.word, g.near))
        if isinstance(g, Unseen):  # "I don't see a soda (in the fridge)."
            what = restrictions.unseen_there(g.phrase.words, g.phrase.where, self.lexicon.relations)
            return Problem(messages.say("unseen", what=what))
        if isinstance(g, Unowned):
            return Problem(unowned(g, self.entities))
        if isinstance(g, Ambiguous):
            options = messages.alternatives(
                distinguishing(g.candidates, self.entities, self.affordances)
            )
            return Which(g.phrase, g.candidates, messages.say("which", options=options))
        return None

    # -- commands --------------------------------------------------------------------------

    def command(
        self, frame: CommandFrame, beliefs: State, overrides: Overrides
    ) -> Command | Problem | Which | Offer:
        self.referents.also, self.hints = frame.also, ()  # "and the pantry": named together
        meant = self.synonyms().get(frame.verb_phrase)
        if meant is not None:  # "Toss the mug." after "Toss means discard."
            verb, _, particle = meant.partition(" ")
            taught = replace(frame, verb=verb, particle=particle or None)
            if not self.lexicon.senses(frame.verb_phrase):
                return self.command(taught, beliefs, overrides)
            heard = self.command(taught, beliefs, overrides)  # a primitive's word too: its
            if isinstance(heard, Command) and heard.kind == "learned":  # task where it fits
                return heard
        unknown = not is_english(frame.verb) and frame.verb not in self.vocabulary
        if not self._known_verb(frame) and not unknown and not is_verb(frame.verb):
            return Problem(messages.say("not_a_verb", text=frame.text, verb=frame.verb))
        frame = places.particle_before_place(frame, self.is_place_np)
        args = self._args(frame, beliefs, overrides)
        if isinstance(args, Which) and self.lexicon.senses(frame.verb_phrase):
            narrowed = self._as_restriction(frame)  # "the block on the table": not "which?"
            if narrowed is not None:
                return self.command(narrowed, beliefs, overrides)
        if not isinstance(args, list):
            return args
        phrase = frame.verb_phrase
        fitted, near_miss = self.primitives.fit(phrase, args)
        reading = self.lexicon.particle_reading(frame, args) if fitted is None else None
        fitted = self.primitives.fit(*reading)[0] if reading is not None else fitted  # "turn on"
        room = current_location(self.lexicon.values, beliefs)
        here = without_here(args, room)
        if fitted is None and here is not None:  # "Put it down there", in the room it is in
            fitted = self.primitives.fit(phrase, here)[0]
        here = where_it_is(frame, args, room, self.is_place_np, self.entities)
        if fitted is None and here is not None:  # "Wait here.", "Stay there."
            fitted = self.primitives.fit(phrase, here)[0]
        if fitted is not None:  # "and the stapler": not when it undoes the step before it
            why = undoing(self.models, self.last_call, fitted, beliefs) if frame.also else None
            return (
                Problem(messages.say("not_as_well", said=said_again(frame)))
                if why
                else (Command(fitted, "primitive"))
            )
        name = phrase.replace(" ", "-")
        call = TaskCall(name, tuple(args))
        if identity_of(call) in self.learned():
            return Command(call, "learned")
        shifted = dative(call, self.entities, self.learned())  # "Deliver Bethany the soda."
        if shifted is not None:
            return Command(shifted, "learned")
        if near_miss is not None:
            return near_miss
        primitive = (
            name in self.primitive_names
            or (  # "Grab the book from the desk."
                bool(self.lexicon.senses(phrase))
                and all(a.role in english().sources for a in frame.args[1:])
            )
        )
        narrowed = self._as_restriction(frame) if primitive else None
        if narrowed is not None:  # "Pick up the mug in the kitchen": which mug
            return self.command(narrowed, beliefs, overrides)
        offer = offered(frame, call, self.learned())  # "Discrad the mug.": do you mean discard?
        if offer is None and unknown:
            return Problem(unknown_word(frame.verb, near(frame.verb, self.vocabulary) or ""))
        return offer or Command(call, "new")

    def _known_verb(self, frame: CommandFrame) -> bool:
        """Whether the verb names a primitive or a learned task (whatever English says)."""
        if self.lexicon.senses(frame.verb_phrase):
            return True
        return self.knows_learned(frame.verb_phrase)

    def knows_task(self, words: str) -> bool:
        """Whether a verb phrase names a primitive or a learned task ("pick up", "discard")."""
        return bool(self.lexicon.senses(words)) or self.knows_learned(words)

    def knows_learned(self, words: str) -> bool:
        return bool(tasks_named(self.learned(), words.replace(" ", "-")))  # by the index

    def _args(
        self, frame: CommandFrame, beliefs: State, overrides: Overrides
    ) -> list[Arg] | Problem | Which:
        """The arguments grounded: names first, then pronouns, which refer to none of the
        things the same command names ("Put it in the garbage": it is not the garbage)."""
        order = sorted(
            range(len(frame.args)),
            key=lambda i: (self._pronoun_rank(frame.args[i].value), i),
        )
        grounded: dict[int, Arg] = {}
        self.named = set()
        for i in order:
            arg = self._arg(frame.args[i], beliefs, overrides)
            if not isinstance(arg, Arg):
                return arg
            grounded[i] = arg
            if arg.kind == "entity":
                self.named.add(arg.value)
        self.named = set()
        return self._placed(frame, [grounded[i] for i in range(len(frame.args))])

    def _pronoun_rank(self, value: object) -> int:
        """Names first (0), then "there" (1), then "it" and the others (2)."""
        if not isinstance(value, NounPhrase):
            return 0
        kind = self.referents.pronoun(value)
        return 0 if kind is None else (1 if kind == "place" else 2)

    def _as_restriction(self, frame: CommandFrame) -> CommandFrame | None:
        """The command with a locative phrase after a thing read as where that thing is
        ("Pick up the book on the desk", "... from the copy room"), when there is one."""
        args = list(frame.args)
        for i in range(1, len(args)):
            before, pp = args[i - 1], args[i]
            place = pp.value
            there = isinstance(place, NounPhrase) and self.referents.pronoun(place) == "place"
            if isinstance(before.value, NounPhrase) and isinstance(place, NounPhrase) and there:
                if pp.role:
                    continue  # "in there": where the thing goes, not where it is
                where = (*before.value.where, Restriction("at", place))  # "the book there"
                args[i - 1 : i + 1] = [FrameArg(before.role, replace(before.value, where=where))]
                return replace(frame, args=tuple(args))
            if (
                isinstance(before.value, NounPhrase)
                and isinstance(pp.value, NounPhrase)
                and pp.role
                and (
                    is_locative(pp.role, self.lexicon.relations) or pp.role in self.lexicon.inverse
                )
            ):
                np = replace(
                    before.value, where=(*before.value.where, Restriction(pp.role, pp.value))
                )
                args[i - 1 : i + 1] = [FrameArg(before.role, np)]
                return replace(frame, args=tuple(args))
        return None

    def _placed(self, frame: CommandFrame, args: list[Arg]) -> list[Arg]:
        """ "Put the mug there": a place named by a pronoun after a direct object is where
        the object goes, as it was named before ("in the fridge")."""
        out = list(args)
        for i, (fa, arg) in enumerate(zip(frame.args, args, strict=True)):
            value = fa.value
            if (
                i > 0
                and not arg.role
                and isinstance(value, NounPhrase)
                and self.referents.pronoun(value) == "place"
                and not out[0].role
            ):
                kind = (
                    self.world.entities[arg.value].kind if arg.value in self.world.entities else ""
                )
                role = "" if kind == "location" else self.referents.place_role
                out[i] = Arg(role, arg.value, arg.kind)
        return out

    def _arg(self, fa: FrameArg, beliefs: State, overrides: Overrides) -> Arg | Problem | Which:
        role = self.lexicon.role(fa.role)
        value = fa.value
        if isinstance(value, Quoted):
            return Arg(role, value.text, "text")
        if isinstance(value, Number):
            return Arg(role, f"{seconds_of(value.value, value.unit) or value.value:g}", "number")
        if time := seconds_in(value.determiner, (*value.modifiers, value.head)):
            return Arg(role, str(time), "number")  # "for a minute"
        here = (
            None
            if fa.role or not self.is_place_np(value)
            else here_is(value, self.lexicon.values, beliefs)
        )
        g = here or self.ground(value, beliefs, overrides)  # "Wait here.": where it is
        if isinstance(g, Grounded):  # a thing, or words held ("Say the message to David.")
            return Arg(role, g.entity, g.kind(self.entities))
        if isinstance(g, Concept):
            return Arg(role, g.word, "concept")
        problem = self.problem_of(g)
        assert problem is not None
        return problem

    # -- goals -----------------------------------------------------------------------------

    def goal(
        self, frame: GoalFrame, beliefs: State, overrides: Overrides
    ) -> Goal | Problem | Which:
        """The goal a goal sentence states, over the entities its phrases name."""
        return read_goal(self, frame, beliefs, overrides)
