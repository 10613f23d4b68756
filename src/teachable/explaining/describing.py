"""A learned task in plain English, for "How do you discard something?", "What do you
know about discarding?" and "What is the goal of deliver?": its goal (or its goal graph:
branches with their conditions, loops, steps in order), the steps it was taught, the rules
it learned for each step, what it needs from the world before it starts, and the things it
finds by itself. `teachable show` keeps the rules' own syntax; this says what they mean."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from teachable.executive import Executive
from teachable.language import messages
from teachable.language.saying import NUMBERED, Saying
from teachable.tasks.graph import is_structured
from teachable.tasks.rules import PolicyRule
from teachable.tasks.tcn import END, NEXT, TCN, Condition, Subgoal
from teachable.world.atoms import Literal
from teachable.world.calls import Arg, TaskCall

LETTERS = "XYZUVW"  # the things of a task with several, as in "deliver X to Y"


class Describer:
    def __init__(self, executive: Executive, saying: Saying) -> None:
        self.executive = executive
        self.saying = saying

    def goal(self, tcn: TCN) -> str:
        """ "To discard something, I make sure that it is in the garbage."."""
        names = self.names(tcn)
        head = self.head(tcn, names)
        nodes = tcn.current_subgoals()
        if tcn.goal and not is_structured(nodes):
            goal = self.saying.clauses(tcn.goal, names)
            kept = any(n.keep for n in nodes)
            text = messages.say("describe_keep" if kept else "describe_goal", head=head, goal=goal)
            first = [self.saying.call(n.perform, names) for n in nodes if n.perform]
            if first:
                text += messages.say("describe_first", steps=messages.alternatives(first, "and"))
            return text + "."
        if not nodes:
            return messages.say("describe_untaught", head=head)
        if not is_structured(nodes) and all(n.perform for n in nodes):
            done = [self.saying.call(n.perform, names) for n in nodes if n.perform]
            return _ended(messages.say("describe_steps", head=head, steps=_then(done)))
        parts = "; ".join(self._graph(nodes, names))
        return _ended(messages.say("describe_graph", head=head, parts=parts))

    def how(self, tcn: TCN) -> str:
        """The goal, then the rest of what was learned, in plain sentences."""
        names = self.names(tcn)
        said = [self.goal(tcn)]
        found = [names[s.var] for s in tcn.implicit_slots if s.var in names]
        if found:
            key = "describe_found" if len(found) == 1 else "describe_found_all"
            said.append(
                messages.say(key, things=messages.alternatives(found, "and"), head=self.head(tcn))
            )
        if tcn.preconditions:
            pre = self.saying.clauses(tcn.preconditions, names)
            said.append(messages.say("describe_pre", conditions=pre))
        elif tcn.preconditions is None and tcn.goal:
            said.append(messages.say("describe_pre_unknown"))
        groups = self._rules(tcn, names)
        if len(groups) == 1 and not groups[0][0].startswith(messages.say("describe_to", step="")):
            said.append(messages.say("describe_rules", rules="; ".join(groups[0][1])))
        elif groups:
            said.append(messages.say("describe_rules_for"))
            said += [
                messages.say("describe_rules_of", node=_capital(node), rules="; ".join(rules))
                for node, rules in groups
            ]
        if tcn.kind == "procedural" and not is_structured(tcn.subgoals):
            said.append(messages.say("describe_procedure"))
        return " ".join(said)

    # -- names -----------------------------------------------------------------------------

    def names(self, tcn: TCN) -> dict[str, str]:
        """How the slots are spoken of: one thing commanded is "it", several are X, Y, ...;
        an implicit slot by its description ("the garbage")."""
        out: dict[str, str] = {}
        things = [s for s in tcn.explicit_slots if s.kind == "entity"]
        for i, s in enumerate(things):
            out[s.var] = "it" if len(things) == 1 else LETTERS[i % len(LETTERS)]
        for s in tcn.implicit_slots:
            if s.description:
                out[s.var] = "the " + " ".join(s.description).replace("-", " ")
        return out

    def head(self, tcn: TCN, names: Mapping[str, str] | None = None) -> str:
        """ "discard something", "deliver X to Y", "lead a tour"."""
        names = self.names(tcn) if names is None else names
        args = []
        for s in tcn.explicit_slots:
            if s.kind == "concept":
                args.append(Arg(s.role, s.concept, "concept"))
            elif s.kind == "entity":
                word = names[s.var] if names[s.var] != "it" else "something"
                args.append(Arg(s.role, word, "word"))
            else:
                args.append(Arg(s.role, "...", "word"))
        return self.saying.phrasing.phrase(TaskCall(tcn.name, tuple(args)))

    # -- the goal graph --------------------------------------------------------------------

    def _graph(self, nodes: Sequence[Subgoal], names: Mapping[str, str]) -> list[str]:
        """Each part of the graph in order: a step or goal, a branch with its condition (and
        the other branch), a loop with its body."""
        parts: list[str] = []
        i = 0
        while i < len(nodes):
            node = nodes[i]
            back = (j for j, n in enumerate(nodes) if node.id in (n.goto, n.otherwise))
            last = max(back, default=-1)
            if node.empty and node.when is not None and last > i:  # a loop and its body
                inner = {**_it(node.when.literals), **names}
                body = self._graph(nodes[i + 1 : last + 1], inner)
                loop = self._loop(node.when, names)
                parts.append(messages.say("describe_loop", loop=loop, body=", then ".join(body)))
                i = last + 1
                continue
            if node.when is not None and not node.serves:
                step = self._node(node, {**_it(node.when.literals), **names}, len(nodes) > 1)
                said = messages.say("describe_if", condition=self._condition(node.when, names))
                said += step
                other = nodes[i + 1] if i + 1 < len(nodes) else None
                if other is not None and node.goto not in (NEXT, other.id) and other.when is None:
                    said += messages.say("describe_otherwise", then=self._node(other, names, True))
                    i += 1
            else:
                said = self._node(node, names, len(nodes) > 1)
            parts.append(said)
            i += 1
        return parts

    def _node(self, node: Subgoal, names: Mapping[str, str], several: bool) -> str:
        if node.perform is not None:
            said = {**_anything(node.perform.args), **names}
            return "I " + self.saying.call(node.perform, said)
        if not node.atoms:
            return messages.say("describe_nothing")
        goal = self.saying.clauses(node.atoms, names)
        only = several and node.goto == END
        return messages.say("describe_only" if only else "describe_make", goal=goal)

    def _condition(self, c: Condition, names: Mapping[str, str]) -> str:
        said = self.saying.condition(c, {**_anything(c.literals), **names})
        key = "describe_unless" if c.negated else "describe_once" if c.wait else "describe_when"
        return messages.say(key, condition=said)

    def _loop(self, c: Condition, names: Mapping[str, str]) -> str:
        if c.times:
            return messages.say("describe_times", times=messages.english().number_to_words(c.times))
        said = self.saying.condition(c, {**_anything(c.literals), **names})
        if c.each:
            said = self.saying.clauses(c.literals, {**_it(c.literals), **names})
            whole, _, rest = said.partition("it is ")
            if not whole:  # "everything that is grabbable and in the kitchen"
                return messages.say("describe_every", condition=rest)
            return messages.say("describe_each", condition=said)
        return messages.say("describe_until" if c.negated else "describe_while", condition=said)

    # -- the rules ----------------------------------------------------------------------------

    def _rules(self, tcn: TCN, names: Mapping[str, str]) -> list[tuple[str, list[str]]]:
        """For each node the policy serves (said as "the goal that ..." or "to pick up X"),
        each step it may choose, by the simplest of its rules: "I pick it up when I am
        arm-free and it is grabbable and visible"."""
        policy = self.executive.knowledge.policy_of(tcn.key)
        chosen: dict[str, dict[str, PolicyRule]] = {}
        for rule in sorted(policy, key=lambda r: (-r.distance, len(r.conditions))):
            chosen.setdefault(rule.subgoal, {}).setdefault(str(rule.action), rule)
        nodes = {n.key(): n for n in tcn.current_subgoals()}
        out = []
        for key, rules in chosen.items():
            node = nodes.get(key)
            if node is not None and node.perform is not None:
                said = messages.say("describe_to", step=self.saying.call(node.perform, names))
            elif node is not None:
                said = messages.say("describe_for", goal=self.saying.clauses(node.atoms, names))
            else:
                said = key
            out.append((said, [self._rule(rule, names) for rule in rules.values()]))
        return out

    def _rule(self, rule: PolicyRule, names: Mapping[str, str]) -> str:
        """ "I approach something when it is closed and openable": a rule's own variable is
        "something" in its step, and "it" in its conditions when it is the only one."""
        own = set(_variables(rule.conditions)) | set(_variables(rule.action.args))
        own -= set(names)
        step = self.saying.call(rule.action, {**dict.fromkeys(own, "something"), **names})
        if not rule.conditions:
            return messages.say("describe_rule_always", step=step)
        terms = {t for lit in rule.conditions for t in lit.atom.args}
        terms |= {a.value for a in rule.action.args}
        alone = len(own) == 1 and all(names.get(t) != "it" for t in terms)
        word = "it" if alone and set(_variables(rule.action.args)) & own else "something"
        said = {**dict.fromkeys(own, word), **names}
        conditions = self.saying.clauses(rule.conditions, said)
        return messages.say("describe_rule", step=step, conditions=conditions)


def _anything(items: Sequence[Literal] | Sequence[Arg]) -> dict[str, str]:
    """A variable that is no slot (?x1, ?c1) is "something"."""
    return dict.fromkeys(_variables(items), "something")


def _it(items: Sequence[Literal]) -> dict[str, str]:
    """What a condition found is "it" in what follows ("if a mug is on the table, I put it
    in the garbage")."""
    return dict.fromkeys(_variables(items), "it")


def _variables(items: Sequence[Literal] | Sequence[Arg]) -> list[str]:
    values = [a.value for a in items if isinstance(a, Arg)]
    values += [x for lit in items if isinstance(lit, Literal) for x in lit.atom.args]
    return [v for v in values if NUMBERED.match(v)]  # a value held (?answer) says its name


def _capital(text: str) -> str:
    return text[:1].upper() + text[1:]


def _ended(text: str) -> str:
    """No period after a quoted sentence that ends with its own: "I say 'Done.'"."""
    return text[:-1] if text.endswith((".'.", "!'.", "?'.")) else text


def _then(steps: Sequence[str]) -> str:
    return messages.alternatives(list(steps), "and then")
