"""Gripper (the IPC 1998 domain): a robot with two grippers carries n balls from room A to
room B. Written twice, as teachable action models and as the classic PDDL, so that the same
problem goes to teachable's search and to the external planners. Its plans are long (about
four steps per ball), where the office problems are short."""

from __future__ import annotations

from teachable.reasoning.models import ActionModel, Param
from teachable.world.atoms import Atom, Literal, State, parse_literal


def _lits(*texts: str) -> tuple[Literal, ...]:
    return tuple(parse_literal(t) for t in texts)


def _atoms(*texts: str) -> tuple[Atom, ...]:
    return tuple(parse_literal(t).atom for t in texts)


MODELS: tuple[ActionModel, ...] = (
    ActionModel(
        "move",
        (Param("?from", types=("room",)), Param("?to", role="to", types=("room",))),
        pre=_lits("at-robby(?from)"),
        add=_atoms("at-robby(?to)"),
        delete=_atoms("at-robby(?from)"),
    ),
    ActionModel(
        "pick",
        (
            Param("?obj", types=("ball",)),
            Param("?room", role="in", types=("room",)),
            Param("?gripper", role="with", types=("gripper",)),
        ),
        pre=_lits("at(?obj, ?room)", "at-robby(?room)", "free(?gripper)"),
        add=_atoms("carry(?obj, ?gripper)"),
        delete=_atoms("at(?obj, ?room)", "free(?gripper)"),
    ),
    ActionModel(
        "drop",
        (
            Param("?obj", types=("ball",)),
            Param("?room", role="in", types=("room",)),
            Param("?gripper", role="with", types=("gripper",)),
        ),
        pre=_lits("carry(?obj, ?gripper)", "at-robby(?room)"),
        add=_atoms("at(?obj, ?room)", "free(?gripper)"),
        delete=_atoms("carry(?obj, ?gripper)"),
    ),
)

DOMAIN = """(define (domain gripper-strips)
  (:requirements :strips)
  (:predicates (room ?r) (ball ?b) (gripper ?g) (at-robby ?r) (at ?b ?r) (free ?g)
               (carry ?o ?g))
  (:action move
    :parameters (?from ?to)
    :precondition (and (room ?from) (room ?to) (at-robby ?from))
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick
    :parameters (?obj ?room ?gripper)
    :precondition (and (ball ?obj) (room ?room) (gripper ?gripper)
                       (at ?obj ?room) (at-robby ?room) (free ?gripper))
    :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))
  (:action drop
    :parameters (?obj ?room ?gripper)
    :precondition (and (ball ?obj) (room ?room) (gripper ?gripper)
                       (carry ?obj ?gripper) (at-robby ?room))
    :effect (and (at ?obj ?room) (free ?gripper) (not (carry ?obj ?gripper)))))
"""


def balls(n: int) -> list[str]:
    return [f"ball{i}" for i in range(1, n + 1)]


def state(n: int) -> State:
    """All balls in room A with the robot, both grippers free."""
    texts = ["room(rooma)", "room(roomb)", "gripper(left)", "gripper(right)"]
    texts += ["at-robby(rooma)", "free(left)", "free(right)"]
    for b in balls(n):
        texts += [f"ball({b})", f"at({b}, rooma)"]
    return frozenset(parse_literal(t).atom for t in texts)


def goal(n: int) -> tuple[Literal, ...]:
    return tuple(parse_literal(f"at({b}, roomb)") for b in balls(n))


def problem(n: int) -> str:
    objects = " ".join(["rooma", "roomb", *balls(n), "left", "right"])
    init = [
        "(room rooma)",
        "(room roomb)",
        "(gripper left)",
        "(gripper right)",
        "(at-robby rooma)",
        "(free left)",
        "(free right)",
    ]
    for b in balls(n):
        init += [f"(ball {b})", f"(at {b} rooma)"]
    goals = " ".join(f"(at {b} roomb)" for b in balls(n))
    return (
        f"(define (problem gripper-{n}) (:domain gripper-strips)\n"
        f"  (:objects {objects})\n  (:init {' '.join(init)})\n  (:goal (and {goals})))\n"
    )
