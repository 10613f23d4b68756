"""TOML documents kept in the cache folder (kept.py): read back as tomllib parsed them, parsed
again when the text changed or the kept file is damaged, and never a fault of their own."""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest

from teachable import kept
from teachable.domains import load_models
from teachable.language.lexicon import load_lexicon
from teachable.world.worldfile import load_world

TEXT = """
name = "office"
[[verb]]
task = "discard"
words = ["throw away", "toss"]
weights = [1.5, -0.0, 2]
[nested.table]
flag = true
"""


@pytest.fixture
def folder(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("TEACHABLE_CACHE", str(tmp_path / "cache"))
    return tmp_path / "cache"


def test_a_document_is_kept_and_read_back_as_tomllib_parses_it(
    folder: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    first = kept.toml(TEXT)
    assert first == tomllib.loads(TEXT)
    assert len(list(folder.glob("toml-*.marshal"))) == 1

    def parse_again(text: str) -> None:
        raise AssertionError("parsed again")

    monkeypatch.setattr(tomllib, "loads", parse_again)
    assert kept.toml(TEXT) == first  # read back, not parsed
    monkeypatch.undo()
    monkeypatch.setenv("TEACHABLE_CACHE", str(folder))
    changed = TEXT.replace("toss", "bin")
    assert kept.toml(changed)["verb"][0]["words"] == ["throw away", "bin"]
    assert len(list(folder.glob("toml-*.marshal"))) == 2


def test_a_damaged_document_is_parsed_again_and_replaced(folder: Path) -> None:
    kept.toml(TEXT)
    [path] = folder.glob("toml-*.marshal")
    for damage in (b"", path.read_bytes()[:-3], path.read_bytes()[:-1] + b"\x00", b"x" * 40):
        path.write_bytes(damage)
        assert kept.toml(TEXT) == tomllib.loads(TEXT)
    assert kept._read(path.read_bytes()) == tomllib.loads(TEXT)


def test_bad_toml_raises_tomllib_s_error_and_dates_are_not_kept(folder: Path) -> None:
    with pytest.raises(tomllib.TOMLDecodeError):
        kept.toml("name = ")
    assert kept.toml("when = 2026-12-16")["when"].year == 2026
    assert not list(folder.glob("toml-*.marshal"))  # neither was kept


def test_no_cache_folder_or_one_that_cannot_be_written(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("TEACHABLE_CACHE", "")
    assert kept.cache_folder() is None
    assert kept.toml(TEXT) == tomllib.loads(TEXT)
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder", encoding="utf-8")
    monkeypatch.setenv("TEACHABLE_CACHE", str(blocker / "cache"))
    assert kept.toml(TEXT) == tomllib.loads(TEXT)


def test_only_the_documents_written_last_are_kept(
    folder: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(kept, "KEEP", 3)
    for i in range(5):
        kept.toml(f"n = {i}")
    assert len(list(folder.glob("toml-*.marshal"))) == 3


def test_models_lexicon_and_world_read_back_are_the_ones_parsed(
    folder: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import teachable.domains.office as office

    home = Path(office.__file__).parent

    def read() -> tuple[object, ...]:
        return (
            load_models(home / "models.toml"),
            load_lexicon(home / "lexicon.toml"),
            load_world(home / "worlds" / "office.toml"),
        )

    first, again = read(), read()  # parsed and kept, then read back
    assert len(list(folder.glob("toml-*.marshal"))) == 3
    monkeypatch.setenv("TEACHABLE_CACHE", "")
    assert first == again == read()
