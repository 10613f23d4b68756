"""`python -m teachable` is the `teachable` command."""

from teachable.cli import console

console()
