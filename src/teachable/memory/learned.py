"""The learned tasks of a domain, read from memory on demand.

At start nothing is read but the rowid of the last task written: the tasks the file holds up
to it are those it held when loaded. A task's TCN is decoded when it is first asked for, by
identity (`in`, `[]`, `get`: a query by its key) or by name (`named`: a query of the name's
keys), and kept; the whole list of keys and names is read only to go through every task. A
task the file holds damaged is then named in the memory's problems and is not there, as if
it had never been read: the mapping holds what an eager read of every TCN would hold, in the
same order (the file's, then the tasks known since, in the order they came), and costs a
memory of thousands of tasks nothing until a task is used.

A task is looked up by its key, `signature_key` of its identity (the table's primary key);
the decoded TCN's own identity must be the one asked for. A task another process writes
while the agent runs is not seen (nor one it writes anew: its rowid is past the last)."""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Iterator, MutableMapping, Sequence
from dataclasses import replace
from typing import cast

from teachable.memory.index import Shape, read_shape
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
        self._upto = last_task(memory) if memory is not None else 0
        self._decoded: dict[str, TCN] = {}
        self._added: dict[str, str] = {}  # key -> name: tasks known since loading, in order
        self._removed: set[str] = set()  # the file's tasks taken out (or moved to _added)
        self._kept: set[str] = set()  # the file's tasks set anew in place (rows written again)
        self._index: dict[object, object] = {}  # what the file's index said (it does not change)

    def _file_keys(self, name: str | None = None) -> list[tuple[str, str]]:
        """The key and name of the tasks of the file as loaded (of one name), in order,
        without those taken out since."""
        if self.memory is None:
            return []
        rows = task_keys(self.memory, self.domain, name)
        return [
            (key, n)
            for key, n, rowid in rows
            if (rowid <= self._upto or key in self._kept)
            and key not in self._removed
            and key not in self._added
        ]

    def _listing(self) -> list[tuple[str, str]]:
        """Every task, in order: key and name."""
        return [*self._file_keys(), *self._added.items()]

    def _remove(self, key: str) -> None:
        self._decoded.pop(key, None)
        self._added.pop(key, None)
        self._kept.discard(key)
        self._removed.add(key)

    def _read(self, key: str) -> TCN | None:
        """The TCN, decoded on first use; None (and out of the index) if it is damaged."""
        found = self._decoded.get(key)
        if found is not None or key in self._added or key in self._removed:
            return found
        tcn = self.memory.tcn(self.domain, key, self._upto) if self.memory is not None else None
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
        if key not in self._added and key not in self._kept:
            in_file = self.memory is not None and key not in self._removed
            if (
                in_file
                and self.memory is not None
                and has_task(self.memory, self.domain, key, self._upto)
            ):
                self._kept.add(key)  # where the file has it
            else:
                self._added[key] = tcn.name  # after the others
        self._decoded[key] = tcn

    def __delitem__(self, identity: Signature) -> None:
        if identity not in self:
            raise KeyError(identity)
        self._remove(signature_key(*identity))

    def __iter__(self) -> Iterator[Signature]:
        for key, _ in self._listing():
            tcn = self._read(key)
            if tcn is not None:
                yield tcn.identity

    def __len__(self) -> int:
        return sum(1 for _ in self)

    def named(self, name: str) -> list[TCN]:
        """The tasks of this name, in order; only they are decoded."""
        keys = [k for k, _ in self._file_keys(name)] + [
            k for k, n in self._added.items() if n == name
        ]
        found = (self._read(k) for k in keys)
        return [t for t in found if t is not None and t.name == name]  # as the name column says

    def shapes_changing(self, preds: Iterable[str]) -> dict[str, list[Shape]]:
        """The file's shapes that change each predicate (asked of the file once)."""
        preds = list(preds)
        missing = [p for p in preds if ("changing", p) not in self._index]
        if missing and self.memory is not None:
            for pred, shapes in changing(self.memory, self.domain, missing).items():
                self._index["changing", pred] = shapes
        return {p: cast(list[Shape], self._index.get(("changing", p), [])) for p in preds}

    def changed(self) -> list[str]:
        """Every predicate some shape of the file changes."""
        if "changed" not in self._index:
            memory = self.memory
            self._index["changed"] = changed(memory, self.domain) if memory is not None else []
        return cast(list[str], self._index["changed"])

    def unindexed(self) -> list[tuple[tuple[int, str, str], TCN]]:
        """The tasks the file's index does not say (those known since loading, and those
        it holds unindexed), each with its place in the order."""
        keys: list[tuple[tuple[int, str, str], str]] = []
        if self.memory is not None and self.memory.indexed:
            if "unshaped" not in self._index:
                self._index["unshaped"] = unshaped(self.memory, self.domain, self._upto)
            for key in cast(list[str], self._index["unshaped"]):
                if key not in self._removed and key not in self._added and key not in self._kept:
                    keys.append(((0, "", ""), key))
        keys += [((0, "", ""), k) for k in self._kept]
        keys += [((1, f"{i:09}", ""), k) for i, k in enumerate(self._added)]
        out = []
        for place, key in keys:
            tcn = self._read(key)
            if tcn is not None:
                out.append((place if place[0] else (0, tcn.name, key), tcn))
        return out

    def of_shape(self, digest: str) -> Iterator[tuple[tuple[int, str, str], TCN]]:
        """The file's tasks of a shape, in order, each with its place (those known anew
        since loading are in `unindexed`)."""
        if self.memory is None:
            return
        limit, seen = 4, 0
        while True:
            if ("shape", digest, limit) not in self._index:
                found = of_shape_keys(self.memory, self.domain, digest, self._upto, limit)
                self._index["shape", digest, limit] = found
            keys = cast(list[str], self._index["shape", digest, limit])
            for key in keys[seen:]:
                if key in self._kept or key in self._added or key in self._removed:
                    continue
                tcn = self._read(key)
                if tcn is not None:
                    yield (0, tcn.name, key), tcn
            if len(keys) < limit:
                return
            seen, limit = len(keys), limit * 4

    def models(self, model: Callable[[TCN], ActionModel | None]) -> list[ActionModel]:
        """`model` of every task, in order, None left out: what `[model(t) for t in
        self.values()]` gives. A task stored as another is but for its name (the same text
        with the one name for the other, at the same places) has that one's model under its
        own name, and is not decoded: a TCN that reads so is decodable and the same task
        renamed, and a model depends on nothing but the TCN."""
        stored = task_bodies(self.memory, self.domain) if self.memory is not None else {}
        seen: dict[str, tuple[Roles, ActionModel | None]] = {}
        out = []
        for key, name in self._listing():
            tcn = self._decoded.get(key)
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
        for key in set(keys):
            self._remove(key)


# -- the queries of the index (memory/index.py) ----------------------------------------------


def last_task(memory: Memory) -> int:
    """The rowid of the last task written (0 when there is none): what the file held when
    it was loaded is the tasks up to it."""
    rows = memory.rows("SELECT max(rowid) FROM tcn", ())
    return int(rows[0][0] or 0) if rows else 0


def has_task(memory: Memory, domain: str, key: str, upto: int) -> bool:
    query = "SELECT 1 FROM tcn WHERE domain=? AND key=? AND rowid<=?"
    return bool(memory.rows(query, (domain, key, upto)))


def task_keys(memory: Memory, domain: str, name: str | None = None) -> list[tuple[str, str, int]]:
    """The key, name and rowid of every task of the domain (of one name), in the order of
    `Memory.tcns`, without reading their TCNs."""
    where, params = ("AND name=? ", (domain, name)) if name is not None else ("", (domain,))
    query = f"SELECT key, name, rowid FROM tcn WHERE domain=? {where}ORDER BY name, key"
    return [(str(k), str(n), int(r)) for k, n, r in memory.rows(query, params)]


def task_bodies(memory: Memory, domain: str) -> dict[str, str]:
    """Every task's stored description (JSON, not decoded), by key."""
    rows = memory.rows("SELECT key, body FROM tcn WHERE domain=?", (domain,))
    return {str(key): str(body) for key, body in rows}


def unshaped(memory: Memory, domain: str, upto: int) -> list[str]:
    """The keys of the tasks that are not indexed, in order."""
    query = "SELECT key FROM tcn WHERE domain=? AND shape IS NULL AND rowid<=? ORDER BY name, key"
    return [str(r[0]) for r in memory.rows(query, (domain, upto))]


def of_shape_keys(memory: Memory, domain: str, digest: str, upto: int, limit: int) -> list[str]:
    """The keys of the first `limit` tasks of a shape, in order."""
    query = "SELECT key FROM tcn WHERE domain=? AND shape=? AND rowid<=? ORDER BY name, key LIMIT ?"
    return [str(r[0]) for r in memory.rows(query, (domain, digest, upto, limit))]


def changing(memory: Memory, domain: str, preds: Sequence[str]) -> dict[str, list[Shape]]:
    """The shapes whose models add or delete each predicate (a damaged one left out)."""
    out: dict[str, list[Shape]] = {p: [] for p in preds}
    for at in range(0, len(preds), 400):
        part = preds[at : at + 400]
        query = (
            "SELECT c.pred, s.shape, s.changes, s.deletes, s.reads FROM shape_change c "
            "JOIN shape s ON s.domain = c.domain AND s.shape = c.shape WHERE c.domain=? "
            f"AND c.pred IN ({', '.join('?' * len(part))}) ORDER BY c.pred, s.shape"
        )
        for pred, *row in memory.rows(query, (domain, *part)):
            try:
                out[str(pred)].append(read_shape(tuple(row)))
            except (ValueError, TypeError, KeyError):
                continue
    return out


def changed(memory: Memory, domain: str) -> list[str]:
    """Every predicate some shape changes."""
    query = "SELECT DISTINCT pred FROM shape_change WHERE domain=? ORDER BY pred"
    return [str(r[0]) for r in memory.rows(query, (domain,))]
