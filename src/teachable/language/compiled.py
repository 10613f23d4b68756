"""A lark LALR parser built once per grammar text and kept in the user's cache folder.

Building the tables of grammar.lark takes about 100 ms, more than everything else a
one-line `teachable run` does. Loading them back the way `Lark.load` does (unpickling
and deserializing every one of about 1,400 parser states, then making a lexer for each)
takes 80 ms more; so the tables are kept in a form that is read on demand instead: each
state's actions as its own `marshal` record, decoded the first time the parser is in that
state, and each state's lexer made the first time it is needed (`on_demand.py`); the
terminals and rules, which lark decodes field by field, are a table of distinct objects made
in one loop. A sentence visits a few dozen states, so loading costs about 13 ms.

The cache file is named by a hash of the grammar's text, the options, lark's and Python's
versions, so a changed grammar (or an upgraded lark) never loads an old parser: it is built
again and kept under its own name. A file that cannot be read (damaged, cut short: a CRC of
its payload is checked) is ignored and replaced; a folder that cannot be written is no
fault either: the parser is built as without a cache. A file is written whole to a
temporary name and then renamed, so that another process never reads half of it.

The folder is `platformdirs.user_cache_dir("teachable")`, or `$TEACHABLE_CACHE` when set (an
empty value turns the cache off)."""

from __future__ import annotations

import hashlib
import marshal
import sys
from contextlib import suppress
from pathlib import Path
from typing import Any, cast

import lark
from lark import Lark
from lark.grammar import Rule
from lark.lexer import TerminalDef
from lark.utils import SerializeMemoizer

from teachable.kept import cache_folder, framed, unframed, write_whole
from teachable.language.on_demand import PLUGINS, LexersOnDemand, swallowed

FORMAT = 5  # bump when what is written changes
MAGIC = b"teachable-lalr\n"
SUFFIX = ".lalr"


def cache_key(grammar: str, options: dict[str, Any]) -> str:
    described = repr(
        (FORMAT, grammar, sorted(options.items()), lark.__version__, sys.version_info[:2])
    )
    return hashlib.sha256(described.encode("utf-8")).hexdigest()[:32]


def lalr_parser(grammar: str, **options: Any) -> Lark:
    """`Lark(grammar, parser="lalr", **options)`, from the cache when it holds this grammar."""
    options = {"parser": "lalr", **options}
    folder = cache_folder()
    path = folder / f"parser-{cache_key(grammar, options)}{SUFFIX}" if folder else None
    if path is not None:
        with suppress(Exception):  # missing, damaged or unreadable: built again below
            return _load(path.read_bytes())
    built = Lark(grammar, **options)
    if path is not None:
        _keep(built, path)
    return built


# -- the file ---------------------------------------------------------------------------------


def _dump(parser: Lark) -> bytes:
    """lark's own serialized form of the parser, with each state's actions a record of its
    own and each state's accepted terminals beside them, so that neither is decoded whole."""
    data, memo = parser.memo_serialize([TerminalDef, Rule])
    table = data["parser"]["parser"]
    states = table["states"]
    names = table["tokens"]
    table["accepts"] = {state: tuple(names[t] for t in acts) for state, acts in states.items()}
    table["states"] = {state: marshal.dumps(actions) for state, actions in states.items()}
    conf = parser.lexer_conf
    swallows = swallowed(conf.terminals, conf.g_regex_flags, conf.re_module)
    kept = {"data": data, "memo": _packed(memo), "swallows": swallows}
    return framed(MAGIC, marshal.dumps(kept))


def _load(kept: bytes) -> Lark:
    """The parser `_dump` wrote; ValueError for anything else."""
    whole = marshal.loads(unframed(MAGIC, kept))
    # lark's own decoding of the memo passes objects through as they are
    memo = _unpacked(whole["memo"])
    loaded = cast(Lark, Lark._load_from_dict(whole["data"], memo, _plugins=PLUGINS))  # type: ignore[no-untyped-call]
    lexer = getattr(loaded.parser, "lexer", None)
    if isinstance(lexer, LexersOnDemand):
        lexer.swallows.update(whole["swallows"])
    return loaded


def _keep(parser: Lark, path: Path) -> None:
    """Write the parser to `path` whole or not at all; any failure leaves no file behind."""
    with suppress(Exception):  # a parser that cannot be written is built again next time
        write_whole(path, _dump(parser))


# -- the memo as shared nodes -----------------------------------------------------------------
#
# lark serializes its terminals and rules (the memo) as nested dicts, a `__type__` in each,
# and decodes them one field at a time: about 10 ms for the 1,218 of grammar.lark, half
# of loading. Here each distinct object is a node of one table, written once however often
# it occurs (the symbol `noun_phrase` is in hundreds of rules), with the fields its class
# deserializes (`__serialize_fields__`); a field holds a node, a list of nodes or a plain
# value, as the same field does in every object of its class, else the memo is kept as
# lark wrote it. The objects are made as lark's `Serialize.deserialize` makes them.

_OBJECT, _OBJECTS, _PLAIN = 0, 1, 2


def _namespace() -> dict[str, Any]:
    """The classes lark may make while decoding the memo, by name."""
    namespace: dict[str, Any] = {"Rule": Rule, "TerminalDef": TerminalDef}
    for cls in list(namespace.values()):
        namespace.update((c.__name__, c) for c in getattr(cls, "__serialize_namespace__", ()))
    return namespace


def _is_object(value: Any) -> bool:
    return isinstance(value, dict) and "__type__" in value


def _kind(value: Any) -> int | None:
    """The kind of a field's value; None for an empty list, which is either."""
    if _is_object(value):
        return _OBJECT
    if isinstance(value, list) and not value:
        return None
    if isinstance(value, list) and all(map(_is_object, value)):
        return _OBJECTS
    if isinstance(value, dict) or (isinstance(value, list) and any(map(_is_object, value))):
        raise ValueError("a field holds a reference or mixes objects and values")
    return _PLAIN


def _packed(memo: dict[int, Any]) -> Any:
    """`memo` as its classes (with the kind of each field), its distinct objects as nodes,
    and the node of each memo id; lark's form when a field is not of one kind throughout."""
    namespace = _namespace()
    kinds: dict[str, list[int | None]] = {}
    names: dict[str, int] = {}
    nodes: list[tuple[Any, ...]] = []
    seen: dict[bytes, int] = {}

    def node(obj: dict[str, Any]) -> int:
        name = obj["__type__"]
        fields = namespace[name].__serialize_fields__
        known = kinds.setdefault(name, [None] * len(fields))
        for i, kind in enumerate(map(_kind, (obj[f] for f in fields))):
            if known[i] is None:
                known[i] = kind
            elif kind is not None and kind != known[i]:
                raise ValueError(f"the {name} objects differ in the kinds of their fields")
        values = tuple(
            node(obj[f]) if k == _OBJECT else [node(v) for v in obj[f]] if k == _OBJECTS else obj[f]
            for f, k in zip(fields, known, strict=True)
        )
        entry = (names.setdefault(name, len(names)), *values)
        key = marshal.dumps(entry)
        if key not in seen:
            seen[key] = len(nodes)
            nodes.append(entry)
        return seen[key]

    try:
        ids = {memo_id: node(obj) for memo_id, obj in memo.items()}
    except (ValueError, KeyError, TypeError):
        return memo
    classes = [
        (name, tuple(_PLAIN if k is None else k for k in kinds[name]))
        for name in sorted(names, key=names.__getitem__)
    ]
    return {"classes": classes, "nodes": nodes, "ids": ids}


def _unpacked(packed: Any) -> dict[int, Any]:
    """The memo's objects from `_packed`'s table (or by lark's own decoding of its form)."""
    namespace = _namespace()
    if "nodes" not in packed:
        return SerializeMemoizer.deserialize(packed, namespace, {})
    plans = []
    for name, kinds in packed["classes"]:
        cls = namespace[name]
        plans.append((cls, tuple(zip(cls.__serialize_fields__, kinds, strict=True))))
    made: list[Any] = []
    for cls_index, *values in packed["nodes"]:
        cls, fields = plans[cls_index]
        inst = cls.__new__(cls)
        for (field, kind), value in zip(fields, values, strict=True):
            if kind == _OBJECT:
                value = made[value]
            elif kind == _OBJECTS:
                value = [made[i] for i in value]
            setattr(inst, field, value)
        if hasattr(inst, "_deserialize"):
            inst._deserialize()
        made.append(inst)
    return {memo_id: made[i] for memo_id, i in packed["ids"].items()}
