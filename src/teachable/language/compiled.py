"""A lark LALR parser built once per grammar text and kept in the user's cache folder.

Building the tables of grammar.lark takes about 100 ms, more than everything else a
one-line `teachable run` does. Loading them back the way `Lark.load` does (unpickling
and deserializing every one of about 1,400 parser states, then making a lexer for each)
takes 80 ms more; so the tables are kept in a form that is read on demand instead: each
state's actions as its own `marshal` record, decoded the first time the parser is in that
state, and each state's lexer made the first time it is needed (`on_demand.py`). A
sentence visits a few dozen states, so loading costs a few milliseconds.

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
import os
import sys
import tempfile
import zlib
from contextlib import suppress
from pathlib import Path
from typing import Any, cast

import lark
from lark import Lark
from lark.grammar import Rule
from lark.lexer import TerminalDef

from teachable.language.on_demand import PLUGINS

FORMAT = 3  # bump when what is written changes
MAGIC = b"teachable-lalr\n"
SUFFIX = ".lalr"


def cache_folder() -> Path | None:
    """Where parsers are kept, or None when the cache is turned off."""
    chosen = os.environ.get("TEACHABLE_CACHE")
    if chosen is not None:
        return Path(chosen) if chosen else None
    from platformdirs import user_cache_dir

    return Path(user_cache_dir("teachable", appauthor=False))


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
    payload = marshal.dumps({"data": data, "memo": memo})
    return MAGIC + zlib.crc32(payload).to_bytes(4, "big") + payload


def _load(kept: bytes) -> Lark:
    """The parser `_dump` wrote; ValueError for anything else."""
    head = len(MAGIC)
    payload = kept[head + 4 :]
    if kept[:head] != MAGIC or zlib.crc32(payload).to_bytes(4, "big") != kept[head : head + 4]:
        raise ValueError("not a kept parser, or a damaged one")
    whole = marshal.loads(payload)
    loaded = Lark._load_from_dict(whole["data"], whole["memo"], _plugins=PLUGINS)  # type: ignore[no-untyped-call]
    return cast(Lark, loaded)


def _keep(parser: Lark, path: Path) -> None:
    """Write the parser to `path` whole or not at all; any failure leaves no file behind."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, temporary = tempfile.mkstemp(prefix=path.name, suffix=".part", dir=path.parent)
    except OSError:
        return
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(_dump(parser))
        os.replace(temporary, path)
    except Exception:
        with suppress(OSError):
            os.unlink(temporary)
