"""From one finished task run to what it teaches: the TCN with its subgoals and
preconditions, the new policy rules and the proposals. Pure: it reads the episode and the
models and writes nothing; the executive hands the lesson to memory."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import replace

from teachable.learning.retrospective import learn_policy, learn_preconditions, merge_rules
from teachable.reasoning.library import ModelLibrary
from teachable.reasoning.limits import NODE_LIMIT
from teachable.tasks.episode import Episode, Lesson
from teachable.tasks.rules import PolicyRule, ProposalRule
from teachable.tasks.tcn import TCN


def learn(
    tcn: TCN,
    episode: Episode,
    binding: Mapping[str, str],
    library: ModelLibrary,
    depth: int,
    kinds: Mapping[str, tuple[str, ...]],
    known_policy: Sequence[PolicyRule] = (),
    known_proposals: Sequence[ProposalRule] = (),
    proposals: Sequence[ProposalRule] = (),
    budget: int = NODE_LIMIT,
) -> Lesson:
    """The lesson of a run of `tcn` (Algorithm 1, then the task's preconditions).

    `known_policy` and `known_proposals` are what memory holds already: the lesson carries
    only rules that are new. `proposals` are the subtasks the instructor named in the run."""
    learned = learn_policy(tcn, episode, binding, library, depth, kinds, budget)
    taught = learned.tcn
    pre = learn_preconditions(taught, episode, binding, library)
    if pre is not None and taught.preconditions is not None:
        # Each run shows conditions enough for the task; what they share is needed.
        pre = tuple(lit for lit in taught.preconditions if lit in set(pre))
    taught = replace(taught, preconditions=pre if pre is not None else taught.preconditions)
    rules = merge_rules(known_policy, learned.policy)
    new_proposals = tuple(p for p in proposals if p not in known_proposals)
    return Lesson(taught, rules, new_proposals, episode)
