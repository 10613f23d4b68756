"""The command line: chat, run a script, list and show what was learned, serve the web page."""

from __future__ import annotations

import argparse
import atexit
import contextlib
import json
import logging
import os
import re
import sys
import threading
from collections.abc import Sequence
from pathlib import Path
from typing import NoReturn

from teachable import collector
from teachable.agent import Agent
from teachable.cli.files import (
    existing_memory,
    line_editing,
    log_to_file,
    memory_path,
    open_memory,
    read_script,
    unsaved,
    warn,
)
from teachable.cli.options import parser
from teachable.errors import TeachableError
from teachable.events import Event
from teachable.language.parser import load as load_parser
from teachable.tasks.describe import describe
from teachable.world.atoms import format_state, parse_literal


def render(event: Event) -> str:
    """One transcript line: instructor `> ...`, actions in parentheses, a change to the
    world (a `!` line) in brackets, errors with `!`."""
    if event.type == "instructor":
        return f"> {event.text}"
    if event.type == "action":
        return f"  ({event.text})"
    if event.type == "world":
        return f"  [{event.text}]"
    if event.type == "error":
        return f"! {event.text}"
    return event.text


def _make_agent(args: argparse.Namespace) -> Agent:
    """The agent of `run` and `chat`, with its parser loaded before the first line: all of it
    lives as long as the process (see `collector`)."""
    with collector.lasting():
        memory = open_memory(memory_path(args), args.read_only)
        agent = Agent(
            world=args.world,
            memory=memory,
            without_models=args.without_model,
            search_depth=args.search_depth,
            search_budget=args.search_budget,
        )
        load_parser()
    return agent


def cmd_run(args: argparse.Namespace) -> int:
    lines = read_script(args.script)
    agent = _make_agent(args)
    events: list[Event] = []
    for line in lines:
        events.extend(agent.tell(line))
    unsaved(agent)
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
    line_editing()
    print(f"teachable: the {agent.world.name} world; memory in {agent.memory.path}.")
    example = agent.domain.lexicon.examples["task"]
    print(f"Teach me a task, e.g. '{example}'  Ctrl-D or 'quit' ends the chat.")
    while True:
        try:
            line = input("> ")
        except (EOFError, KeyboardInterrupt):
            print()
            return unsaved(agent)
        if line.strip().lower() in {"quit", "exit", "bye"}:
            return unsaved(agent)
        for e in agent.tell(line)[1:]:
            print(render(e))


def cmd_tasks(args: argparse.Namespace) -> int:
    memory = existing_memory(args)
    if memory is None:
        print("No tasks learned yet.")
        return 0
    tcns = memory.all_tcns()
    warn(memory)
    if not tcns:
        print("No tasks learned yet.")
    for t in tcns:
        print(f"{t.key}  [{t.domain}, {t.kind}, {len(t.subgoals)} subgoal(s)]")
    return 0


def cmd_show(args: argparse.Namespace) -> int:
    memory = existing_memory(args)
    found = [t for t in memory.all_tcns() if t.name == args.task] if memory else []
    if memory is None or not found:
        known = sorted({t.name for t in memory.all_tcns()}) if memory else []
        hint = f" The learned tasks are: {', '.join(known)}." if known else ""
        print(f"No task '{args.task}' has been learned.{hint}", file=sys.stderr)
        return 1
    texts = [describe(t, memory.policy(t.domain), memory.proposals(t.domain), t.key) for t in found]
    warn(memory)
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


def console() -> NoReturn:
    """The `teachable` program: `main`, then an exit that does not take the interpreter
    apart. Freeing every module and object one by one takes about 30 ms after a one-line
    `teachable run`, a sixth of the whole process, and nothing of it is needed: what must
    outlive the process is written by then (the memory commits each change as it is made,
    as it must to survive a kill). What an orderly exit does besides is done here: the
    `atexit` handlers (the log's flush, the chat's history), the flush of the output. With
    another thread still running, the exit is Python's own, which waits for it."""
    code = main()
    if threading.active_count() > 1:
        sys.exit(code)
    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(OSError, ValueError):
            stream.flush()
    os._exit(code)


def _main(argv: Sequence[str] | None) -> int:
    words = list(sys.argv[1:] if argv is None else argv)
    if not words or (words[0].startswith("-") and words[0] not in ("-h", "--help")):
        words = ["chat", *words]  # chat is the default: `teachable --world tabletop`
    args = parser().parse_args(words)
    log_file = log_to_file()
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


if __name__ == "__main__":
    console()
