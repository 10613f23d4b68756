"""The learned tasks of a domain, read from memory on demand.

At start only an index is read: the key and the name of each task (two columns of the tcn
table, no JSON). A task's TCN is decoded when it is first asked for, by identity (`in`,
`[]`, `get`) or by name (`named`), and kept. A task the file holds damaged is then named in
the memory's problems and is not there, as if it had never been read: the mapping holds
what an eager read of every TCN would hold, in the same order, and costs a memory of
thousands of tasks nothing until a task is used. Iterating over every task decodes them all.

A task is looked up by its key, `signature_key` of its identity (the table's primary key);
the decoded TCN's own identity must be the one asked for."""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Iterator, MutableMapping
from dataclasses import replace

from teachable.memory.store import Memory
from teachable.reasoning.models import ActionModel
from teachable.tasks.tcn import TCN, Signature, signature_key

Roles = tuple[tuple[str, str], ...]


def _quoted(name: str) -> str:
    """The name as the stored JSON writes it."""
    plain = name.isascii() and name.isprintable() and '"' not in name and "\\" not in name
    return f'"{name}"' if plain else json.dumps(name, ensure_ascii=False)


class LearnedTasks(MutableMapping[Signature, TCN]):
    """Identity -> TCN, as a dict of every readable TCN of the domain would be."""

    def __init__(self, memory: Memory | None = None, domain: str = "") -> None:
        self.memory = memory
        self.domain = domain
        self._order: dict[str, str] = {}  # every task, in order: key -> name
        self._names: dict[str, list[str]] = {}  # name -> keys, in order
        self._decoded: dict[str, TCN] = {}
        for key, name in memory.task_index(domain) if memory is not None else ():
            self._add(key, name)

    def _add(self, key: str, name: str) -> None:
        self._order[key] = name
        self._names.setdefault(name, []).append(key)

    def _remove(self, key: str) -> None:
        name = self._order.pop(key)
        self._decoded.pop(key, None)
        keys = self._names[name]
        keys.remove(key)
        if not keys:
            del self._names[name]

    def _read(self, key: str) -> TCN | None:
        """The TCN, decoded on first use; None (and out of the index) if it is damaged."""
        found = self._decoded.get(key)
        if found is not None or key not in self._order:
            return found
        tcn = self.memory.tcn(self.domain, key) if self.memory is not None else None
        if tcn is None:
            self._remove(key)
            return None
        self._decoded[key] = tcn
        return tcn

    def __getitem__(self, identity: Signature) -> TCN:
        tcn = self._read(signature_key(*identity))
        if tcn is None or tcn.identity != identity:
            raise KeyError(identity)
        return tcn

    def __contains__(self, identity: object) -> bool:
        if not isinstance(identity, tuple) or len(identity) != 2:
            return False
        tcn = self._read(signature_key(*identity))
        return tcn is not None and tcn.identity == identity

    def __setitem__(self, identity: Signature, tcn: TCN) -> None:
        key = tcn.key
        if key not in self._order:
            self._add(key, tcn.name)
        self._decoded[key] = tcn

    def __delitem__(self, identity: Signature) -> None:
        if identity not in self:
            raise KeyError(identity)
        self._remove(signature_key(*identity))

    def __iter__(self) -> Iterator[Signature]:
        for key in list(self._order):
            tcn = self._read(key)
            if tcn is not None:
                yield tcn.identity

    def __len__(self) -> int:
        return sum(1 for _ in self)

    def named(self, name: str) -> list[TCN]:
        """The tasks of this name, in order; only they are decoded."""
        found = (self._read(k) for k in list(self._names.get(name, ())))
        return [t for t in found if t is not None and t.name == name]  # as the name column says

    def models(self, model: Callable[[TCN], ActionModel | None]) -> list[ActionModel]:
        """`model` of every task, in order, None left out: what `[model(t) for t in
        self.values()]` gives. A task stored as another is but for its name (the same text
        with the one name for the other, at the same places) has that one's model under its
        own name, and is not decoded: a TCN that reads so is decodable and the same task
        renamed, and a model depends on nothing but the TCN."""
        stored = self.memory.task_bodies(self.domain) if self.memory is not None else {}
        seen: dict[str, tuple[Roles, ActionModel | None]] = {}
        out = []
        for key in list(self._order):
            name, tcn = self._order[key], self._decoded.get(key)
            shape = None
            if tcn is None and key in stored:
                named = f'"name": {_quoted(name)}'
                shape = stored[key].replace(named, '"name": ?')
                like = seen.get(shape) if named in stored[key] else None
                if like is not None and signature_key(name, like[0]) == key:
                    if like[1] is not None:
                        out.append(replace(like[1], name=name))
                    continue
            tcn = self._read(key)
            if tcn is None:
                continue
            made = model(tcn)
            if shape is not None:
                seen.setdefault(shape, (tcn.identity[1], made))
            if made is not None:
                out.append(made)
        return out

    def drop_keys(self, keys: Iterable[str]) -> None:
        """Take out the tasks with these keys (read or not)."""
        for key in set(keys) & self._order.keys():
            self._remove(key)
