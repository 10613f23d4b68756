"""The command line: chat, run a script, list and show what was learned, serve the web page."""

from __future__ import annotations

import argparse
import contextlib
import json
import logging
import os
import re
import sys
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from teachable.agent import Agent
from teachable.domains.worlds import DEFAULT_WORLD
from teachable.errors import ScriptFileError, TeachableError
from teachable.events import Event
from teachable.memory.knowledge import Kept
from teachable.memory.store import Memory, default_memory_path
from teachable.reasoning.search import DEFAULT_DEPTH
from teachable.tasks.describe import describe
from teachable.world.atoms import format_state, parse_literal


def render(event: Event) -> str:
    """One transcript line: instructor `> ...`, actions in parentheses, errors with `!`."""
    if event.type == "instructor":
        return f"> {event.text}"
    if event.type == "action":
        return f"  ({event.text})"
    if event.type == "error":
        return f"! {event.text}"
    return event.text


def _agent_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--world", default=DEFAULT_WORLD, help="a shipped world name or a world file")
    _memory_option(p)
    p.add_argument(
        "--without-model",
        action="append",
        default=[],
        metavar="PRIMITIVE",
        help="start without the effects of this primitive's action model (repeatable)",
    )
    p.add_argument(
        "--search-depth",
        type=int,
        default=DEFAULT_DEPTH,
        metavar="N",
        help=f"the longest plan the internal search looks for (default {DEFAULT_DEPTH})",
    )


def _memory_option(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--memory",
        default=None,
        metavar="PATH",
        help=f"the memory file (default {default_memory_path()}; ':memory:' keeps nothing)",
    )
    p.add_argument(
        "--read-only",
        action="store_true",
        help="use the tasks of an existing memory file without writing to it: what is "
        "learned is kept only until the agent stops",
    )


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(
        prog="teachable", description="Teach a robot new tasks in plain English."
    )
    sub = top.add_subparsers(dest="command")
    chat = sub.add_parser("chat", help="talk to the agent (the default)")
    _agent_options(chat)
    run = sub.add_parser("run", help="feed a script of utterances to the agent")
    run.add_argument("script", help="a text file: one utterance a line, '#' comments")
    _agent_options(run)
    run.add_argument("--json", action="store_true", help="print one JSON object")
    tasks = sub.add_parser("tasks", help="list the learned tasks")
    _memory_option(tasks)
    show = sub.add_parser("show", help="print a learned task's TCN and rules")
    show.add_argument("task")
    _memory_option(show)
    web = sub.add_parser("web", help="serve the web page: chat, map and learned tasks")
    _agent_options(web)
    web.add_argument(
        "--host",
        default="127.0.0.1",
        help="the address to listen on (default 127.0.0.1: only this machine; 0.0.0.0: all)",
    )
    web.add_argument("--port", action=_Port, default=8000, help="0 to 65535; 0 picks a free port")
    web.add_argument(
        "--allow-host",
        action="append",
        default=[],
        metavar="NAME",
        help="a Host name the page may be opened by, besides loopback names (repeatable; off "
        "loopback the default is this machine's own names and addresses)",
    )
    pddl = sub.add_parser(
        "export-pddl", help="write the agent's search problem as PDDL domain and problem files"
    )
    _agent_options(pddl)
    pddl.add_argument("--goal", required=True, help='literals, e.g. "in(soda, garbage)"')
    pddl.add_argument(
        "--profile",
        choices=("adl", "strips"),
        default="adl",
        help="adl (Fast Downward; the default) or strips (pyperplan)",
    )
    pddl.add_argument("outdir", help="the folder for domain.pddl and problem.pddl")
    gen = sub.add_parser("generate-world", help="write a generated office world file")
    gen.add_argument("--rooms", type=int, default=None)
    gen.add_argument("--objects", type=int, default=None)
    gen.add_argument("--people", type=int, default=None)
    gen.add_argument(
        "--entities", type=int, default=None, help="a total, split into rooms, objects, people"
    )
    gen.add_argument("--seed", type=int, default=0)
    gen.add_argument("out", help="the world file to write, e.g. big.toml")
    return top


def port_number(text: str) -> int:
    """A TCP port for `--port`: 0 (a free one) to 65535; else ValueError, in words."""
    try:
        port = int(text)
    except ValueError:
        raise ValueError(f"--port {text!r} is not a number") from None
    if not 0 <= port <= 65535:
        raise ValueError(f"--port {port} is not a port: give 1 to 65535, or 0 for a free port")
    return port


class _Port(argparse.Action):
    """`--port`, checked as it is parsed: a bad one is one line on stderr and exit status 2
    (argparse's own errors would print the usage first)."""

    def __call__(
        self,
        parser: argparse.ArgumentParser,
        namespace: argparse.Namespace,
        values: str | Sequence[Any] | None,
        option_string: str | None = None,
    ) -> None:
        try:
            setattr(namespace, self.dest, port_number(str(values)))
        except ValueError as e:
            parser.exit(2, f"teachable: {e}\n")


def _memory_path(args: argparse.Namespace) -> str:
    return str(args.memory) if args.memory else str(default_memory_path())


def _make_agent(args: argparse.Namespace) -> Agent:
    memory = _open_memory(_memory_path(args), args.read_only)
    return Agent(
        world=args.world,
        memory=memory,
        without_models=args.without_model,
        search_depth=args.search_depth,
    )


def _open_memory(path: str, read_only: bool) -> Memory:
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
    _warn(memory)
    return memory


def _warn(memory: Memory) -> None:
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


def cmd_run(args: argparse.Namespace) -> int:
    lines = read_script(args.script)
    agent = _make_agent(args)
    events: list[Event] = []
    for line in lines:
        events.extend(agent.tell(line))
    _unsaved(agent)
    if args.json:
        out = {"events": [e.to_json() for e in events], "state": format_state(agent.state)}
        print(json.dumps(out, ensure_ascii=False))
    else:
        for e in events:
            print(render(e))
    return 0


def cmd_chat(args: argparse.Namespace) -> int:
    # Bytes that are not UTF-8 reach the agent as lone surrogates, which it refuses clearly.
    if hasattr(sys.stdin, "reconfigure"):
        sys.stdin.reconfigure(errors="surrogateescape")
    agent = _make_agent(args)
    _line_editing()
    print(f"teachable: the {agent.world.name} world; memory in {agent.memory.path}.")
    example = agent.domain.lexicon.examples["task"]
    print(f"Teach me a task, e.g. '{example}'  Ctrl-D or 'quit' ends the chat.")
    while True:
        try:
            line = input("> ")
        except (EOFError, KeyboardInterrupt):
            print()
            return _unsaved(agent)
        if line.strip().lower() in {"quit", "exit", "bye"}:
            return _unsaved(agent)
        for e in agent.tell(line)[1:]:
            print(render(e))


def _unsaved(agent: Agent) -> int:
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


def _line_editing() -> None:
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


def _existing_memory(args: argparse.Namespace) -> Memory | None:
    """The memory to read from, or None when there is no file yet (nothing is created)."""
    path = _memory_path(args)
    if path != ":memory:" and not Path(path).expanduser().exists():
        return None
    return Memory(path, read_only=path != ":memory:")  # looking changes nothing


def cmd_tasks(args: argparse.Namespace) -> int:
    memory = _existing_memory(args)
    if memory is None:
        print("No tasks learned yet.")
        return 0
    tcns = memory.all_tcns()
    _warn(memory)
    if not tcns:
        print("No tasks learned yet.")
    for t in tcns:
        print(f"{t.key}  [{t.domain}, {t.kind}, {len(t.subgoals)} subgoal(s)]")
    return 0


def cmd_show(args: argparse.Namespace) -> int:
    memory = _existing_memory(args)
    found = [t for t in memory.all_tcns() if t.name == args.task] if memory else []
    if memory is None or not found:
        known = sorted({t.name for t in memory.all_tcns()}) if memory else []
        hint = f" The learned tasks are: {', '.join(known)}." if known else ""
        print(f"No task '{args.task}' has been learned.{hint}", file=sys.stderr)
        return 1
    texts = [describe(t, memory.policy(t.domain), memory.proposals(t.domain), t.key) for t in found]
    _warn(memory)
    print("\n\n".join(texts))
    return 0


def cmd_web(args: argparse.Namespace) -> int:
    from teachable.web.server import serve

    return serve(_make_agent(args), args.host, args.port, args.allow_host)


_LITERAL = re.compile(r"(?:not\s+)?[A-Za-z][\w-]*\s*\([^()]*\)")


def cmd_export_pddl(args: argparse.Namespace) -> int:
    from teachable.pddl import export

    text = args.goal.strip()
    found = _LITERAL.findall(text)
    rest = _LITERAL.sub(" ", text).replace(",", " ").replace(";", " ").split()
    if not found or any(w.lower() != "and" for w in rest):
        print(
            f"teachable: the goal {text!r} is not a list of literals such as "
            '"in(soda, garbage), not closed(fridge)"',
            file=sys.stderr,
        )
        return 2
    goal = tuple(parse_literal(lit) for lit in found)
    agent = _make_agent(args)
    ex = export(agent.beliefs, goal, agent.library().models, args.profile)
    out = Path(args.outdir)
    out.mkdir(parents=True, exist_ok=True)
    (out / "domain.pddl").write_text(ex.domain, encoding="utf-8")
    (out / "problem.pddl").write_text(ex.problem, encoding="utf-8")
    print(f"wrote {out / 'domain.pddl'} and {out / 'problem.pddl'} ({len(ex.actions)} actions)")
    for why in ex.left_out:
        print(f"left out: {why}")
    return 0


def cmd_generate_world(args: argparse.Namespace) -> int:
    from teachable.domains.office.worldgen import split_entities, write_world

    try:
        if args.entities is not None:
            rooms, objects, people = split_entities(args.entities)
        else:
            rooms, objects, people = 5, 15, 2
        rooms = args.rooms if args.rooms is not None else rooms
        objects = args.objects if args.objects is not None else objects
        people = args.people if args.people is not None else people
        path = write_world(args.out, rooms, objects, people, args.seed)
    except ValueError as e:
        print(f"teachable: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"teachable: cannot write {args.out}: {e}", file=sys.stderr)
        return 2
    print(f"wrote {path}: {rooms} rooms, {objects} objects, {people} people (seed {args.seed})")
    return 0


COMMANDS = {
    "chat": cmd_chat,
    "run": cmd_run,
    "tasks": cmd_tasks,
    "show": cmd_show,
    "web": cmd_web,
    "export-pddl": cmd_export_pddl,
    "generate-world": cmd_generate_world,
}


def main(argv: Sequence[str] | None = None) -> int:
    """The `teachable` command. Its exit status is 0 when done, 1 when `show` knows no such
        task or an internal error happened (its traceback goes to a log file whose path the
    message names), 2 for a user's error (a missing script, a bad world file, ...).

        When the reader of the output goes away early (`teachable show X | head -1`), the command
        stops quietly with status 1, as Python's documentation recommends for a closed pipe
        (https://docs.python.org/3/library/signal.html#note-on-sigpipe): no traceback, and the
        rest of the output goes to devnull so that the flush at exit does not fail again."""
    try:
        try:
            return _main(argv)
        finally:
            sys.stdout.flush()  # a closed pipe shows here, inside the try, not at exit
    except BrokenPipeError:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 1


def _main(argv: Sequence[str] | None) -> int:
    words = list(sys.argv[1:] if argv is None else argv)
    if not words or (words[0].startswith("-") and words[0] not in ("-h", "--help")):
        words = ["chat", *words]  # chat is the default: `teachable --world tabletop`
    args = parser().parse_args(words)
    log_file = _log_to_file()
    try:
        return COMMANDS[args.command](args)
    except TeachableError as e:
        print(f"teachable: {e}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        raise  # the reader went away: main ends quietly
    except Exception as e:  # a bug: one line here, the traceback in the log
        logging.getLogger("teachable").exception("internal error in %s", words)
        print(
            f"teachable: internal error ({type(e).__name__}: {e}). The details are in "
            f"{log_file}; please report them.",
            file=sys.stderr,
        )
        return 1


def _log_to_file() -> Path:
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


if __name__ == "__main__":
    sys.exit(main())
