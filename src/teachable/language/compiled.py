"""A lark LALR parser built once per grammar text and kept in the user's cache folder.

Building the tables of grammar.lark takes about 100 ms, more than everything else a
one-line `teachable run` does; loading them back takes a few. The cache file is named by a
hash of the grammar's text, the options, lark's and Python's versions, so a changed grammar
(or an upgraded lark) never loads an old parser: it is built again and kept under its own
name. A cache file that cannot be read (damaged, from another lark) is ignored and replaced;
a folder that cannot be written is no fault either: the parser is built as without a cache.
A file is written whole to a temporary name and then renamed, so that another process never
reads half of it.

The folder is `platformdirs.user_cache_dir("teachable")`, or `$TEACHABLE_CACHE` when set (an
empty value turns the cache off)."""

from __future__ import annotations

import hashlib
import os
import sys
import tempfile
from contextlib import suppress
from pathlib import Path
from typing import Any

import lark
from lark import Lark

FORMAT = 1  # bump when what is written changes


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
    path = folder / f"parser-{cache_key(grammar, options)}.pickle" if folder else None
    if path is not None:
        try:
            with path.open("rb") as f:
                return Lark.load(f)
        except Exception:  # missing, damaged or unreadable: built again below
            pass
    built = Lark(grammar, **options)
    if path is not None:
        _keep(built, path)
    return built


def _keep(parser: Lark, path: Path) -> None:
    """Write the parser to `path` whole or not at all; any failure leaves no file behind."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, temporary = tempfile.mkstemp(prefix=path.name, suffix=".part", dir=path.parent)
    except OSError:
        return
    try:
        with os.fdopen(fd, "wb") as f:
            parser.save(f)
        os.replace(temporary, path)
    except Exception:
        with suppress(OSError):
            os.unlink(temporary)
