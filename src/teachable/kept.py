"""What teachable makes from files and keeps in the user's cache folder, so that a process
reads it back instead of making it again: the cache folder itself, and TOML documents read
once (the kept parser and word lists are in language/compiled.py and language/wordlists.py).

Every start reads four TOML files (the domain's models and lexicon, the world, the English
phrases): about 5 ms of parsing, where reading back what was parsed takes a tenth of a
millisecond. A document is kept under a hash of its text, so an edited file is parsed
again; a kept file that cannot be read is ignored and written again, and a folder that
cannot be written is no fault: the text is parsed as without a cache. The folder keeps the
`KEEP` documents written last, so editing a world file over and over does not fill it.

The folder is `platformdirs.user_cache_dir("teachable")`, or `$TEACHABLE_CACHE` when set (an
empty value turns the cache off)."""

from __future__ import annotations

import hashlib
import marshal
import os
import tempfile
import zlib
from contextlib import suppress
from pathlib import Path
from typing import Any

FORMAT = 1  # bump when what is written changes
MAGIC = b"teachable-toml\n"
KEEP = 64  # TOML documents kept, the most recently written


def cache_folder() -> Path | None:
    """Where what is made is kept, or None when the cache is turned off."""
    chosen = os.environ.get("TEACHABLE_CACHE")
    if chosen is not None:
        return Path(chosen) if chosen else None
    from platformdirs import user_cache_dir

    return Path(user_cache_dir("teachable", appauthor=False))


def framed(magic: bytes, payload: bytes) -> bytes:
    """`payload` behind `magic` and its CRC, as every file kept in the folder is written."""
    return magic + zlib.crc32(payload).to_bytes(4, "big") + payload


def unframed(magic: bytes, kept: bytes) -> bytes:
    """The payload `framed` wrote; ValueError for another kind of file or a damaged one."""
    head = len(magic)
    payload = kept[head + 4 :]
    if kept[:head] != magic or zlib.crc32(payload).to_bytes(4, "big") != kept[head : head + 4]:
        raise ValueError(f"not a kept {magic.decode().strip()} file, or a damaged one")
    return payload


def write_whole(path: Path, data: bytes) -> bool:
    """Write `data` to `path` whole or not at all: to a temporary name, then renamed, so
    that another process never reads half of it. False (and no file) on any failure."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, temporary = tempfile.mkstemp(prefix=path.name, suffix=".part", dir=path.parent)
    except OSError:
        return False
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(temporary, path)
        return True
    except Exception:
        with suppress(OSError):
            os.unlink(temporary)
        return False


def toml(text: str) -> dict[str, Any]:
    """`tomllib.loads(text)`, read back from the cache folder when this text was parsed
    before. Raises what `tomllib.loads` raises (`TOMLDecodeError`, a `ValueError`)."""
    folder = cache_folder()
    key = hashlib.sha256(repr((FORMAT, text)).encode("utf-8", "surrogatepass")).hexdigest()
    path = folder / f"toml-{key[:32]}.marshal" if folder is not None else None
    if path is not None:
        with suppress(Exception):  # missing, damaged or unreadable: parsed again below
            return _read(path.read_bytes())
    import tomllib

    doc = tomllib.loads(text)
    if path is not None:
        _keep(doc, path)
    return doc


def _read(kept: bytes) -> dict[str, Any]:
    doc = marshal.loads(unframed(MAGIC, kept))
    if not isinstance(doc, dict):
        raise ValueError("not a kept TOML document")
    return doc


def _keep(doc: dict[str, Any], path: Path) -> None:
    """Write `doc` to `path` whole or not at all, then forget the documents used longest
    ago. A document marshal cannot write (TOML dates and times) is not kept."""
    try:
        payload = marshal.dumps(doc)
    except ValueError:
        return
    if not write_whole(path, framed(MAGIC, payload)):
        return
    with suppress(OSError):
        kept = sorted(path.parent.glob("toml-*.marshal"), key=lambda p: p.stat().st_mtime_ns)
        for old in kept[:-KEEP]:
            old.unlink()
