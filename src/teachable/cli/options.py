"""The command line's options: one parser, the options every agent command shares, and the
checks that make a bad value one line and exit status 2."""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from typing import Any

from teachable.domains.worlds import DEFAULT_WORLD
from teachable.memory.store import default_memory_path
from teachable.reasoning.limits import AGENT_BUDGET, DEFAULT_DEPTH


def agent_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--world", default=DEFAULT_WORLD, help="a shipped world name or a world file")
    memory_option(p)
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
    p.add_argument(
        "--search-budget",
        type=int,
        default=AGENT_BUDGET,
        metavar="N",
        help=f"the states one search may expand before the agent asks instead "
        f"(default {AGENT_BUDGET:,})",
    )


def memory_option(p: argparse.ArgumentParser) -> None:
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
    agent_options(chat)
    run = sub.add_parser("run", help="feed a script of utterances to the agent")
    run.add_argument("script", help="a text file: one utterance a line, '#' comments")
    agent_options(run)
    run.add_argument("--json", action="store_true", help="print one JSON object")
    tasks = sub.add_parser("tasks", help="list the learned tasks")
    memory_option(tasks)
    show = sub.add_parser("show", help="print a learned task's TCN and rules")
    show.add_argument("task")
    memory_option(show)
    web = sub.add_parser("web", help="serve the web page: chat, map and learned tasks")
    agent_options(web)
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
    agent_options(pddl)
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
