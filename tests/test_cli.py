"""The command line as a user runs it: `teachable run`, `tasks`, `show`, `chat`, and the
exit status and one-line messages for bad files."""

from __future__ import annotations

import gc
import os
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import DELIVER, DISCARD, TOUR, json_actions, json_questions, run_cli, run_script

GOAL_Q = "What is the goal or first subtask?"
NEXT_Q = "What do I do next?"


def test_run_json_has_events_and_the_true_state(tmp_path: Path) -> None:
    result = run_script(
        tmp_path, ["Pick up the soda.", "Approach the garbage."], "--memory", ":memory:"
    )
    assert [e["type"] for e in result["events"]] == ["instructor", "action", "instructor", "action"]
    first = result["events"][1]
    assert first == {
        "type": "action",
        "text": "I pick up the soda.",
        "name": "pick-up",
        "args": ["soda"],
    }
    assert "grabbed(soda)" in result["state"]
    assert "near(self,garbage)" in result["state"]
    assert result["state"] == sorted(result["state"])
    assert all(" " not in atom for atom in result["state"])


def test_run_skips_blank_lines_and_comments(tmp_path: Path) -> None:
    script = tmp_path / "s.txt"
    script.write_text("# a comment\n\nSay 'hello'\n   \n# another\n", encoding="utf-8")
    out = run_cli("run", str(script), "--memory", ":memory:")
    assert out.stdout.splitlines() == ["> Say 'hello'", "  (I say 'hello')"]


def test_run_reports_refusals_and_exits_zero(tmp_path: Path) -> None:
    result = run_script(
        tmp_path,
        ["Go to the copy room.", "Pick up the stapler.", "Pick up the printer."],
        "--memory",
        ":memory:",
    )
    errors = [e["text"] for e in result["events"] if e["type"] == "error"]
    assert errors == ["I can't pick up the printer: the printer can't be picked up."]


def test_tour_taught_in_one_process_runs_in_another(tmp_path: Path) -> None:
    memory = str(tmp_path / "m.sqlite")
    taught = run_script(tmp_path, TOUR, "--memory", memory)
    assert json_questions(taught) == [GOAL_Q, NEXT_Q, NEXT_Q, NEXT_Q, NEXT_Q]
    again = run_script(tmp_path, ["Lead a tour."], "--memory", memory, name="again.txt")
    assert json_questions(again) == []
    assert json_actions(again) == [
        "go-to(main-office)",
        "say(This is the main office.)",
        "go-to(copy-room)",
        "say(Here is where you can print papers.)",
    ]


def test_deliver_across_two_processes(tmp_path: Path) -> None:
    memory = str(tmp_path / "m.sqlite")
    options = ("--memory", memory, "--without-model", "pick-up")
    taught = run_script(tmp_path, DELIVER, *options)
    assert json_questions(taught) == [GOAL_Q, NEXT_Q]
    assert json_actions(taught) == ["pick-up(package)", "find(david)", "give(package,david)"]
    again = run_script(
        tmp_path, ["Go to the copy room.", "Deliver the soda to Bethany."], *options, name="b.txt"
    )
    assert json_questions(again) == []
    assert "holding(bethany,soda)" in again["state"]


def test_discard_across_two_processes_with_search_depth(tmp_path: Path) -> None:
    memory = str(tmp_path / "m.sqlite")
    taught = run_script(
        tmp_path, [*DISCARD, "Pick up the soda."], "--memory", memory, "--search-depth", "2"
    )
    assert json_questions(taught) == [GOAL_Q, NEXT_Q]
    again = run_script(tmp_path, ["Discard the mug."], "--memory", memory, name="b.txt")
    assert json_questions(again) == []
    assert "in(mug,garbage)" in again["state"]


def test_tasks_and_show_print_what_was_learned(tmp_path: Path) -> None:
    memory = str(tmp_path / "m.sqlite")
    run_script(tmp_path, DELIVER, "--memory", memory, "--without-model", "pick-up")
    listing = run_cli("tasks", "--memory", memory).stdout
    assert "deliver(entity, to:entity)" in listing and "blended" in listing
    shown = run_cli("show", "deliver", "--memory", memory).stdout
    assert "1. perform pick-up(arg1)" in shown
    assert "if task=deliver(e1, e2) and grabbed(e1) and not visible(e2) then do find(e2)" in shown
    missing = run_cli("show", "juggle", "--memory", memory, check=False)
    assert missing.returncode == 1
    assert "No task 'juggle' has been learned. The learned tasks are: deliver." in missing.stderr


def test_tasks_with_an_empty_memory(tmp_path: Path) -> None:
    assert run_cli("tasks", "--memory", str(tmp_path / "m.sqlite")).stdout == (
        "No tasks learned yet.\n"
    )


def test_chat_reads_lines_until_end_of_input(tmp_path: Path) -> None:
    out = run_cli("chat", "--memory", str(tmp_path / "m.sqlite"), stdin="Discard the soda.\nquit\n")
    assert "What is the goal or first subtask?" in out.stdout


def test_missing_script_world_and_memory_give_one_line_and_status_two(tmp_path: Path) -> None:
    cases = [
        (["run", str(tmp_path / "none.txt")], "none.txt: no such script file"),
        (["run", __file__, "--world", str(tmp_path / "w.toml")], "w.toml"),
        (["run", __file__, "--world", "atlantis"], "atlantis"),
    ]
    bad_memory = tmp_path / "bad.sqlite"
    bad_memory.write_bytes(b"this is not a database" * 100)
    cases.append((["run", __file__, "--memory", str(bad_memory)], "not a usable teachable memory"))
    for args, needle in cases:
        done = run_cli(*args, check=False)
        assert done.returncode == 2, (args, done.stderr)
        lines = done.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("teachable: ") and needle in lines[0]
        assert "Traceback" not in done.stderr


def test_malformed_world_file_names_file_entry_and_fault(tmp_path: Path) -> None:
    world = tmp_path / "w.toml"
    world.write_text(
        'domain = "office"\n[robot]\nstart = "kitchen"\n[[location]]\nid = "kitchen"\n'
        '[[object]]\nid = "soda"\nin = "kichen"\n',
        encoding="utf-8",
    )
    done = run_cli("run", __file__, "--world", str(world), check=False)
    assert done.returncode == 2
    assert "w.toml" in done.stderr and "soda" in done.stderr and "kichen" in done.stderr


def test_unknown_without_model_is_a_clear_error(tmp_path: Path) -> None:
    done = run_cli("run", __file__, "--without-model", "fly", check=False)
    assert done.returncode == 2
    assert "no primitive task 'fly'" in done.stderr


def test_a_procedure_built_of_a_learned_task_across_two_processes(tmp_path: Path) -> None:
    memory = str(tmp_path / "m.sqlite")
    run_script(tmp_path, DISCARD, "--memory", memory)
    taught = run_script(
        tmp_path,
        ["Clean the kitchen.", "Discard the mug.", "Discard the package.", "You are done."],
        "--memory",
        memory,
        name="clean.txt",
    )
    assert json_questions(taught) == [GOAL_Q, NEXT_Q, NEXT_Q]
    again = run_script(tmp_path, ["Clean the kitchen."], "--memory", memory, name="again.txt")
    assert json_questions(again) == []
    assert {"in(mug,garbage)", "in(package,garbage)"} <= set(again["state"])


def test_chat_is_the_default_command_with_options(tmp_path: Path) -> None:
    out = run_cli("--world", "tabletop", "--memory", str(tmp_path / "m.sqlite"), stdin="quit\n")
    assert "tabletop" in out.stdout
    assert "Stack the red block on the blue block." in out.stdout


def test_tasks_and_show_do_not_create_a_memory_file(tmp_path: Path) -> None:
    missing = tmp_path / "none.sqlite"
    assert run_cli("tasks", "--memory", str(missing)).stdout == "No tasks learned yet.\n"
    assert run_cli("show", "discard", "--memory", str(missing), check=False).returncode == 1
    assert not missing.exists()


def _into_a_reader_that_left(*args: str) -> subprocess.CompletedProcess[str]:
    """`teachable ARGS | head -1`, with the reader gone before teachable writes: a process
    exits without reading its end of the pipe, so every write to stdout finds the pipe
    closed (with a real `head -1`, whether a write comes after it left depends on timing)."""
    read, write = os.pipe()
    try:
        reader = subprocess.Popen([sys.executable, "-c", "pass"], stdin=read)
        os.close(read)
        assert reader.wait(timeout=60) == 0
        return subprocess.run(
            [sys.executable, "-m", "teachable", *args],
            stdout=write,
            stderr=subprocess.PIPE,
            text=True,
            timeout=300,
        )
    finally:
        os.close(write)


@pytest.mark.parametrize("command", ["show", "run --json"])
def test_output_into_a_closed_pipe_stops_quietly_with_status_one(
    tmp_path: Path, command: str
) -> None:
    memory = str(tmp_path / "m.sqlite")
    script = tmp_path / "discard.txt"
    script.write_text("\n".join(DISCARD) + "\n", encoding="utf-8")
    if command == "show":
        run_cli("run", str(script), "--memory", memory)
        done = _into_a_reader_that_left("show", "discard", "--memory", memory)
    else:
        done = _into_a_reader_that_left("run", str(script), "--json", "--memory", ":memory:")
    assert done.stderr == ""
    assert done.returncode == 1


def test_web_refuses_a_port_out_of_range_in_one_line() -> None:
    """`teachable web --port 99999` served on 34463 (99999 mod 65536) instead."""
    for port, says in [
        ("99999", "--port 99999 is not a port: give 1 to 65535, or 0 for a free port"),
        ("65536", "--port 65536 is not a port"),
        ("-1", "--port -1 is not a port"),
        ("eighty", "--port 'eighty' is not a number"),
    ]:
        try:  # before the fix it served (on loopback) instead: stop it soon
            done = subprocess.run(
                [sys.executable, "-m", "teachable", "web", "--port", port, "--memory", ":memory:"],
                capture_output=True,
                text=True,
                timeout=60,
            )
        except subprocess.TimeoutExpired:
            pytest.fail(f"teachable web --port {port} served instead of refusing the port")
        assert done.returncode == 2, (port, done.stderr)
        lines = done.stderr.splitlines()
        assert len(lines) == 1 and lines[0].startswith(f"teachable: {says}"), done.stderr
        assert done.stdout == ""


def test_web_takes_allow_host_more_than_once_and_port_zero() -> None:
    from teachable.cli import parser

    args = parser().parse_args(["web", "--allow-host", "robot.lab", "--allow-host", "10.0.0.5"])
    assert args.allow_host == ["robot.lab", "10.0.0.5"] and args.port == 8000
    assert parser().parse_args(["web", "--port", "0"]).port == 0


_CONSOLE = """
import atexit, sys, threading, time
atexit.register(lambda: print("exit handler ran"))
if sys.argv[1] == "thread":
    threading.Thread(target=lambda: (time.sleep(0.2), print("thread done"))).start()
sys.argv = ["teachable", "run", sys.argv[2], "--memory", ":memory:"]
from teachable.cli import console
console()
"""


@pytest.mark.parametrize("with_thread", [False, True])
def test_the_program_s_quick_exit_keeps_what_an_orderly_exit_does(
    tmp_path: Path, with_thread: bool
) -> None:
    """`console` skips taking the interpreter apart, not the exit handlers, the output, the
    exit status or another thread's end."""
    script = tmp_path / "s.txt"
    script.write_text("Say 'hello'\n", encoding="utf-8")
    how = "thread" if with_thread else "alone"
    done = subprocess.run(
        [sys.executable, "-c", _CONSOLE, how, str(script)], capture_output=True, text=True
    )
    lines = done.stdout.splitlines()
    assert done.returncode == 0, done.stderr
    transcript = [line for line in lines if line.startswith((">", " "))]
    assert transcript == ["> Say 'hello'", "  (I say 'hello')"]
    assert lines[-1] == "exit handler ran"
    assert ("thread done" in lines) == with_thread
    missing = subprocess.run(
        [sys.executable, "-c", _CONSOLE, how, str(tmp_path / "none.txt")],
        capture_output=True,
        text=True,
    )
    assert missing.returncode == 2 and "no such script file" in missing.stderr


_PROGRAM = """
import atexit, gc, sys
atexit.register(lambda: print("frozen:", gc.get_freeze_count() > 0, "collecting:", gc.isenabled()))
sys.argv = ["teachable", "run", sys.argv[1], "--memory", ":memory:"]
from teachable.__main__ import main
main()
"""


def test_only_the_program_freezes_what_its_start_made(tmp_path: Path) -> None:
    """The `teachable` program freezes what its start made out of the cycle collector's
    sight and collects again after; `main` called in a process of its caller's (tests, a
    library user) freezes nothing and leaves the collector as it was."""
    script = tmp_path / "s.txt"
    script.write_text("Say 'hello'\n", encoding="utf-8")
    done = subprocess.run(
        [sys.executable, "-c", _PROGRAM, str(script)], capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[-1] == "frozen: True collecting: True"
    assert "(I say 'hello')" in done.stdout
    from teachable.cli import main

    before = gc.get_freeze_count()
    assert main(["run", str(script), "--memory", ":memory:"]) == 0
    assert gc.get_freeze_count() == before and gc.isenabled()


def test_the_package_names_its_agent_and_event_and_nothing_else() -> None:
    """`from teachable import Agent, Event` works though the package imports them only when
    asked; a name it does not have is an AttributeError that says so."""
    import teachable
    from teachable.agent import Agent
    from teachable.events import Event

    assert teachable.Agent is Agent and teachable.Event is Event
    with pytest.raises(AttributeError, match="has no attribute 'Agnet'"):
        _ = teachable.Agnet  # type: ignore[attr-defined]


def test_run_and_chat_import_no_web_stack_and_no_regex(tmp_path: Path) -> None:
    """The command line's start-up pays only for what it uses: `run` and `chat` import
    nothing of the web page's stack, and lark is imported without `regex` (once the cache
    folder holds the word lists, which the first run ever makes with wordfreq)."""
    script = tmp_path / "s.txt"
    script.write_text("Discard the soda.\nThe goal is that the soda is in the garbage.\n")
    heavy = ("fastapi", "starlette", "uvicorn", "pydantic", "websockets", "regex", "wordfreq")
    code = (
        "import sys\n"
        "from teachable.cli import main\n"
        f"main(['run', {str(script)!r}, '--memory', ':memory:'])\n"
        "main(['chat', '--memory', ':memory:'])\n"
        f"print(sorted(m for m in {heavy!r} if m in sys.modules))\n"
    )
    env = {**os.environ, "TEACHABLE_CACHE": str(tmp_path / "cache")}
    for _ in range(2):  # the first fills the cache folder
        done = subprocess.run(
            [sys.executable, "-c", code],
            input="Go to the kitchen.\n",
            capture_output=True,
            text=True,
            timeout=300,
            check=True,
            env=env,
        )
    assert "(I put the soda in the garbage.)" in done.stdout
    assert "(I go to the kitchen.)" in done.stdout
    assert done.stdout.splitlines()[-1] == "[]"
