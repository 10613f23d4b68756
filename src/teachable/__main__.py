"""The `teachable` program (also `python -m teachable`)."""

from __future__ import annotations

from typing import NoReturn

from teachable import collector


def main() -> NoReturn:
    """The command line, imported and started as the process's own (see `collector`)."""
    collector.whole_process()
    with collector.lasting():
        from teachable.cli import console
    console()


if __name__ == "__main__":
    main()
