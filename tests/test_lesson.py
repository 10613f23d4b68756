"""Retrospective learning as a pure function, on hand-built episodes and a tiny domain:
a step that explains becomes a policy rule, one that does not becomes a procedural subgoal,
and a step the instructor named inside a procedure stays a step of its own."""

from __future__ import annotations

from teachable.learning.lesson import learn
from teachable.learning.retrospective import learn_policy
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.models import model_from_data
from teachable.tasks.episode import Episode, EpisodeStep
from teachable.tasks.tcn import TCN, Slot, Subgoal
from teachable.world.atoms import Atom, Literal, parse_atom, parse_literal
from teachable.world.calls import Arg, TaskCall

# pick-up and put-down-in, as the office models them, without perception or rooms.
PICK = model_from_data(
    "pick-up",
    {
        "params": [{"var": "?o", "type": "object"}],
        "pre": ["grabbable(?o)", "arm-free(self)"],
        "add": ["grabbed(?o)"],
        "delete": ["in(?o, _)", "arm-free(self)"],
    },
)
PUT = model_from_data(
    "put-down",
    {
        "params": [
            {"var": "?o", "type": "object"},
            {"var": "?d", "role": "in", "type": "receptacle"},
        ],
        "pre": ["grabbed(?o)"],
        "add": ["in(?o, ?d)", "arm-free(self)"],
        "delete": ["grabbed(?o)"],
    },
)
KINDS = {"soda": ("object",), "garbage": ("receptacle",)}
STATIC = {"object(soda)", "grabbable(soda)", "receptacle(garbage)"}


def state(*atoms: str) -> frozenset[Atom]:
    return frozenset(parse_atom(a) for a in (*STATIC, *atoms))


def call(name: str, *args: tuple[str, str]) -> TaskCall:
    return TaskCall(name, tuple(Arg(role, value) for role, value in args))


PICK_SODA = call("pick-up", ("", "soda"))
PUT_SODA = call("put-down", ("", "soda"), ("in", "garbage"))
START = state("arm-free(self)", "in(soda, table)")
HOLDING = state("grabbed(soda)")
DONE = state("arm-free(self)", "in(soda, garbage)")
GOAL = (parse_literal("in(?arg1, ?arg2)"),)


def discard(goal: tuple[Literal, ...] | None = GOAL) -> TCN:
    slots = (Slot("?arg1"), Slot("?arg2", explicit=False, description=("receptacle",)))
    return TCN("discard", "test", slots, goal=goal)


def episode(tcn: TCN, *steps: EpisodeStep) -> Episode:
    return Episode(tcn.key, call("discard", ("", "soda")), START, steps, DONE)


BINDING = {"?arg1": "soda", "?arg2": "garbage"}


def test_steps_that_explain_become_policy_rules() -> None:
    tcn = discard()
    key = tcn.current_subgoals()[0].tag
    run = episode(tcn, EpisodeStep(PICK_SODA, key, START), EpisodeStep(PUT_SODA, key, HOLDING))
    learned = learn_policy(tcn, run, BINDING, ModelLibrary((PICK, PUT)), 4, KINDS)
    assert [sg.atoms for sg in learned.tcn.subgoals] == [GOAL]  # no procedural subgoal
    assert sorted(str(r.action) for r in learned.policy) == [
        "pick-up(?arg1)",
        "put-down(?arg1, in: ?arg2)",
    ]
    by_action = {str(r.action): r for r in learned.policy}
    put = by_action["put-down(?arg1, in: ?arg2)"]
    assert parse_literal("grabbed(?arg1)") in put.conditions
    assert put.distance == 0 and by_action["pick-up(?arg1)"].distance == 1


def test_a_step_the_models_cannot_explain_becomes_a_procedural_subgoal() -> None:
    tcn = discard()
    key = tcn.current_subgoals()[0].tag
    run = episode(tcn, EpisodeStep(PICK_SODA, key, START), EpisodeStep(PUT_SODA, key, HOLDING))
    without_pick = ModelLibrary((PICK.without_effects(), PUT))
    learned = learn_policy(tcn, run, BINDING, without_pick, 4, KINDS)
    first, last = learned.tcn.subgoals
    assert first.perform == call("pick-up", ("", "?arg1"))
    assert parse_literal("grabbed(?arg1)") in first.expect  # what it was seen to bring about
    assert last.atoms == GOAL
    assert [str(r.action) for r in learned.policy] == ["put-down(?arg1, in: ?arg2)"]


def test_without_a_goal_the_steps_told_are_procedural_subgoals_in_order() -> None:
    tcn = discard(goal=None)
    run = episode(
        tcn,
        EpisodeStep(PICK_SODA, None, START, instructed=True),
        EpisodeStep(PUT_SODA, None, HOLDING, instructed=True),
    )
    learned = learn_policy(tcn, run, BINDING, ModelLibrary((PICK, PUT)), 4, KINDS)
    assert [str(sg.perform) for sg in learned.tcn.subgoals] == [
        "pick-up(?arg1)",
        "put-down(?arg1, in: ?arg2)",
    ]
    assert learned.policy == ()


def test_an_instructed_step_of_a_procedure_is_kept_though_a_model_explains_it() -> None:
    put_subgoal = Subgoal(perform=call("put-down", ("", "?arg1"), ("in", "?arg2")), id=1)
    tcn = discard()
    nodes = (put_subgoal, Subgoal(GOAL, id=2))
    tcn = TCN(tcn.name, tcn.domain, tcn.slots, tcn.goal, subgoals=nodes)
    key = put_subgoal.tag
    chosen = episode(tcn, EpisodeStep(PICK_SODA, key, START), EpisodeStep(PUT_SODA, key, HOLDING))
    told = episode(
        tcn,
        EpisodeStep(PICK_SODA, key, START, instructed=True),
        EpisodeStep(PUT_SODA, key, HOLDING),
    )
    library = ModelLibrary((PICK, PUT))
    by_agent = learn_policy(tcn, chosen, BINDING, library, 4, KINDS)
    by_instructor = learn_policy(tcn, told, BINDING, library, 4, KINDS)
    # Chosen by the agent, pick-up is explained by the procedural step it made possible.
    assert [str(r.action) for r in by_agent.policy] == ["pick-up(?arg1)"]
    assert by_agent.policy[0].procedural_subgoal
    assert len(by_agent.tcn.subgoals) == 2
    # Named by the instructor, it is a step of the procedure in its own right.
    assert by_instructor.policy == ()
    assert str(by_instructor.tcn.subgoals[0].perform) == "pick-up(?arg1)"
    assert len(by_instructor.tcn.subgoals) == 3


def test_a_lesson_carries_only_new_rules_and_the_preconditions_every_run_shares() -> None:
    tcn = discard()
    key = tcn.current_subgoals()[0].tag
    run = episode(tcn, EpisodeStep(PICK_SODA, key, START), EpisodeStep(PUT_SODA, key, HOLDING))
    library = ModelLibrary((PICK, PUT))
    first = learn(tcn, run, BINDING, library, 4, KINDS)
    assert first.episode == run and len(first.policy) == 2
    assert first.tcn.preconditions is not None
    assert parse_literal("arm-free(self)") in first.tcn.preconditions
    again = learn(first.tcn, run, BINDING, library, 4, KINDS, known_policy=first.policy)
    assert again.policy == ()  # the same rules are not kept twice
    assert again.tcn.preconditions == first.tcn.preconditions
