"""Lists of words read from other packages' data (wordfreq's English, lemminflect's verbs),
made once and kept in the user's cache folder as an SQLite file asked one word at a time.

Importing wordfreq and reading its table of English takes about 200 ms, and lemminflect's
table of verbs about 40 ms: more than all else a process does when it is first taught a
task. A list is named by what it is made from (the data file's path, size and time), so an
upgraded package gives a new list; it is written whole to a temporary name and renamed, and
a folder that cannot be written only costs making the list in memory (see `compiled.py`
for the folder)."""

from __future__ import annotations

import hashlib
import importlib.util
import os
import sqlite3
import tempfile
import threading
from collections.abc import Callable, Container, Iterable, Mapping
from contextlib import suppress
from functools import cache
from pathlib import Path

from teachable.kept import cache_folder

FORMAT = 1  # bump when what is written changes


class KeptWords(Container[str]):
    """A list of words in an SQLite file, asked one word at a time."""

    def __init__(self, db: sqlite3.Connection) -> None:
        self.db = db
        self.lock = threading.Lock()  # the web server asks from several threads

    def __contains__(self, word: object) -> bool:
        if not isinstance(word, str):
            return False
        with self.lock:
            found = self.db.execute("SELECT 1 FROM words WHERE word = ?", (word,)).fetchone()
        return found is not None

    def __bool__(self) -> bool:
        with self.lock:
            return self.db.execute("SELECT 1 FROM words LIMIT 1").fetchone() is not None


class KeptLinks:
    """A relation from words to words (a verb's senses, a sense's kinds) in an SQLite
    file, asked one word at a time: `get` as a dict of frozensets gives it."""

    def __init__(self, db: sqlite3.Connection) -> None:
        self.db = db
        self.lock = threading.Lock()
        self.asked: dict[str, frozenset[str]] = {}  # the answers so far: few words are asked

    def get(self, key: str, default: frozenset[str] = frozenset()) -> frozenset[str]:
        found = self.asked.get(key)
        if found is None:
            with self.lock:
                rows = self.db.execute("SELECT value FROM links WHERE key = ?", (key,))
                found = self.asked[key] = frozenset(r[0] for r in rows)
        return found or default


def kept_words(kind: str, source: Path, make: Callable[[], Iterable[str]]) -> Container[str]:
    """The words `make` gives from `source`, from the cache folder when it holds them."""
    path = _kept_path(kind, source)
    if path is None:
        return frozenset(make())
    db = _opened(path, "words")
    if db is not None:
        return KeptWords(db)
    words = frozenset(make())
    _keep(path, "words", ("word",), ((w,) for w in words))
    return words


Links = Mapping[str, frozenset[str]] | KeptLinks  # what `kept_links` gives


def kept_links(kind: str, source: Path, make: Callable[[], Mapping[str, frozenset[str]]]) -> Links:
    """The relation `make` gives from `source`, from the cache folder when it holds it."""
    path = _kept_path(kind, source)
    if path is None:
        return make()
    db = _opened(path, "links")
    if db is not None:
        return KeptLinks(db)
    links = make()
    rows = ((key, value) for key, values in links.items() for value in values)
    _keep(path, "links", ("key", "value"), rows)
    return links


def _kept_path(kind: str, source: Path) -> Path | None:
    """Where what is made from `source` is kept: named by the file's path, size and time;
    None when there is no cache folder or no such file."""
    folder = cache_folder()
    try:
        stat = source.stat()
    except OSError:
        return None
    if folder is None:
        return None
    described = repr((FORMAT, kind, str(source), stat.st_size, stat.st_mtime_ns))
    return folder / f"{kind}-{hashlib.sha256(described.encode()).hexdigest()[:32]}.sqlite"


def _opened(path: Path, table: str) -> sqlite3.Connection | None:
    try:
        db = sqlite3.connect(f"{path.as_uri()}?mode=ro", uri=True, check_same_thread=False)
        db.execute(f"SELECT 1 FROM {table} LIMIT 1")
        return db
    except sqlite3.Error:
        return None


def _keep(
    path: Path, table: str, columns: tuple[str, ...], rows: Iterable[tuple[str, ...]]
) -> None:
    """Write the table (its columns its primary key) whole to a temporary name, then rename
    it: all of it or nothing."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, temporary = tempfile.mkstemp(prefix=path.name, suffix=".part", dir=path.parent)
        os.close(fd)
    except OSError:
        return
    typed = ", ".join(f"{c} TEXT" for c in columns)
    marks = ", ".join("?" for _ in columns)
    try:
        db = sqlite3.connect(temporary)
        with db:
            key = ", ".join(columns)
            db.execute(f"CREATE TABLE {table} ({typed}, PRIMARY KEY ({key})) WITHOUT ROWID")
            db.executemany(f"INSERT OR IGNORE INTO {table} VALUES ({marks})", rows)
        db.close()
        os.replace(temporary, path)
    except (OSError, sqlite3.Error):
        with suppress(OSError):
            os.unlink(temporary)


def _data(package: str, *parts: str) -> Path | None:
    spec = importlib.util.find_spec(package)
    if spec is None or spec.origin is None:
        return None
    return Path(spec.origin).parent.joinpath(*parts)


@cache
def english_words(min_zipf: float) -> Container[str] | None:
    """The words of wordfreq's English list made only of ASCII letters, at least `min_zipf`
    frequent: for such a word, in lower case, `zipf_frequency(word, "en")` is its frequency
    in the list (wordfreq's tokenizer leaves it whole), and 0 when it is not in the list.
    None when wordfreq is not installed."""
    source = _data("wordfreq", "data", "large_en.msgpack.gz")
    if source is None:
        return None

    def make() -> Iterable[str]:
        from wordfreq import get_frequency_dict, zipf_frequency

        by_frequency: dict[float, list[str]] = {}
        for w, f in get_frequency_dict("en", "best").items():
            if w.isascii() and w.isalpha():
                by_frequency.setdefault(f, []).append(w)
        for plain in by_frequency.values():  # the words of one frequency share their zipf
            if zipf_frequency(plain[0], "en") >= min_zipf:
                yield from plain

    return kept_words(f"english-{min_zipf}", source, make)


@cache
def verb_table() -> Path | None:
    """lemminflect's table of English lemmas and their inflections (found once: `is_verb`
    asks for it each time it is called, and finding a package's files is a search of the
    import path, 0.2 ms)."""
    return _data("lemminflect", "resources", "lemma_lu.csv.gz")
