"""The files the command line reads and writes besides the world: the memory (opened with
what was done to it or found damaged said on stderr), scripts, the chat's history, and the
log that keeps internal errors' tracebacks off the terminal."""

from __future__ import annotations

import argparse
import contextlib
import logging
import os
import sys
import tempfile
from pathlib import Path

from teachable.agent import Agent
from teachable.errors import ScriptFileError
from teachable.memory.knowledge import Kept
from teachable.memory.store import Memory, default_memory_path


def memory_path(args: argparse.Namespace) -> str:
    return str(args.memory) if args.memory else str(default_memory_path())


def open_memory(path: str, read_only: bool) -> Memory:
    """The memory, after saying on stderr what was done to it or found damaged in it."""
    memory = Memory(path, read_only=read_only)
    for notice in memory.notices:
        print(f"teachable: {notice}", file=sys.stderr)
    if memory.read_only:
        print(
            f"teachable: {memory.path} is open read-only: I will use what it holds, and "
            "forget what I learn when I stop.",
            file=sys.stderr,
        )
    warn(memory)
    return memory


def warn(memory: Memory) -> None:
    for problem in memory.problems:
        print(f"teachable: warning: {problem}; the rest of the memory is in use.", file=sys.stderr)


def read_script(path: str) -> list[str]:
    """The utterances of a script: one a line; blank lines and `#` comments skipped."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ScriptFileError(f"{path}: no such script file") from None
    except (OSError, UnicodeDecodeError) as e:
        raise ScriptFileError(f"{path}: cannot read the script: {e}") from None
    return [ln.strip() for ln in text.splitlines() if ln.strip() and not ln.strip().startswith("#")]


def unsaved(agent: Agent) -> int:
    """At the end: write what still waits for a locked memory file, or say it is lost."""
    knowledge = agent.knowledge
    if knowledge.waiting and knowledge.flush() is not Kept.SAVED:
        tasks = ", ".join(sorted({lesson.tcn.key for lesson in knowledge.waiting}))
        print(
            f"teachable: {agent.memory.path} is still locked by another process: what I "
            f"learned of {tasks} could not be written and is lost.",
            file=sys.stderr,
        )
        return 1
    return 0


def line_editing() -> None:
    """Line editing and a history kept across chats, where readline exists."""
    try:
        import atexit
        import readline
    except ImportError:
        return
    history = default_memory_path().with_name("history")
    try:
        history.parent.mkdir(parents=True, exist_ok=True)
        readline.read_history_file(history)
    except OSError:
        pass
    readline.set_history_length(1000)
    atexit.register(_save_history, readline, history)


def _save_history(readline: object, history: Path) -> None:
    with contextlib.suppress(OSError):
        readline.write_history_file(str(history))  # type: ignore[attr-defined]


def existing_memory(args: argparse.Namespace) -> Memory | None:
    """The memory to read from, or None when there is no file yet (nothing is created)."""
    path = memory_path(args)
    if path != ":memory:" and not Path(path).expanduser().exists():
        return None
    return Memory(path, read_only=path != ":memory:")  # looking changes nothing


def log_to_file() -> Path:
    """Send teachable's log (internal errors, with their tracebacks) to a file, not the
    terminal; the file is made only when something is written to it."""
    path = Path(os.environ.get("TEACHABLE_LOG") or default_memory_path().with_name("errors.log"))
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError:
        path = Path(tempfile.gettempdir()) / "teachable-errors.log"
    handler = logging.FileHandler(path, delay=True, encoding="utf-8")
    handler.setFormatter(logging.Formatter("%(asctime)s %(name)s: %(message)s"))
    root = logging.getLogger("teachable")
    root.handlers = [handler]
    root.propagate = False
    return path
