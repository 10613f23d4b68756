"""The examples in docs/ and the README are executed: transcripts, Python and world files
(docs/domains.md is run by test_domains_contract.py, docs/benchmarks.md by test_benchmarks.py)."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest

from teachable import Agent
from teachable.cli import render
from teachable.world.entities import World

DOCS = Path(__file__).resolve().parent.parent / "docs"
README = DOCS.parent / "README.md"
FENCE = re.compile(r"^```(\w+)\n(.*?)^```", re.MULTILINE | re.DOTALL)


def blocks(path: Path, kind: str) -> list[str]:
    return [body for k, body in FENCE.findall(path.read_text(encoding="utf-8")) if k == kind]


def agent_for(options: list[str]) -> Agent:
    kwargs: dict[str, object] = {"without_models": []}
    it = iter(options)
    for opt in it:
        value = next(it)
        if opt == "--without-model":
            kwargs["without_models"].append(value)  # type: ignore[attr-defined]
        elif opt == "--search-depth":
            kwargs["search_depth"] = int(value)
        elif opt == "--world":
            kwargs["world"] = value
        else:
            raise AssertionError(f"unknown option {opt} in a transcript")
    return Agent(**kwargs)  # type: ignore[arg-type]


def check_transcript(body: str, agent: Agent | None) -> Agent:
    lines = body.splitlines()
    if lines and lines[0].startswith("# continue"):
        assert agent is not None, "'# continue' needs a block before it"
        lines = lines[1:]
    else:
        options = shlex.split(lines[0][1:]) if lines and lines[0].startswith("# ") else []
        lines = lines[1:] if options else lines
        agent = agent_for(options)
    got: list[str] = []
    for line in lines:
        if line.startswith("> "):
            got.extend(render(e) for e in agent.tell(line[2:]))
    assert got == lines, "\n".join(got)
    return agent


TRANSCRIPT_DOCS = ["language.md", "teaching.md"]


@pytest.mark.parametrize("name", TRANSCRIPT_DOCS)
def test_transcripts_in_docs(name: str) -> None:
    agent: Agent | None = None
    found = blocks(DOCS / name, "transcript")
    assert found, f"{name} has no transcript"
    for body in found:
        agent = check_transcript(body, agent)


def test_python_examples_in_api_doc_and_readme() -> None:
    for path in (DOCS / "api.md", README):
        namespace: dict[str, object] = {}
        for body in blocks(path, "python"):
            exec(compile(body, str(path), "exec"), namespace)


def test_python_example_in_worlds_doc(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """It loads "my-lab.toml": the complete example further down the page."""
    path = DOCS / "worlds.md"
    (tmp_path / "my-lab.toml").write_text(blocks(path, "toml")[0], encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    namespace: dict[str, object] = {}
    for body in blocks(path, "python"):
        exec(compile(body, str(path), "exec"), namespace)
    assert getattr(namespace["world"], "name", None) == "lab"
    world = namespace["world"]
    assert isinstance(world, World) and world.clock.takes["go-to"] == 120
