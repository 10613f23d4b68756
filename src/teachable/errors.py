"""Every exception teachable raises on purpose. User-facing text is made from these at the
CLI and web boundary; inside the agent, outcomes such as "no plan" are values, not errors."""


class TeachableError(Exception):
    """Base class of every error teachable raises on purpose, with a message saying what
    was wrong and how to fix it (a file, an option, a sentence)."""


class WorldFileError(TeachableError):
    """A world file is missing or malformed; the message names the file, the entry and the fault."""

    def __init__(self, path: str, entry: str, problem: str) -> None:
        self.path, self.entry, self.problem = path, entry, problem
        where = f"{path}: {entry}: " if entry else f"{path}: "
        super().__init__(where + problem)


class DomainError(TeachableError):
    """A domain (its models, lexicon or messages) is unknown or inconsistent."""


class ModelError(DomainError):
    """An action model is malformed (bad atom, unknown variable, unknown primitive)."""


class MemoryFileError(TeachableError):
    """The memory database cannot be opened, is not a teachable memory, or is damaged."""


class MemoryBusy(MemoryFileError):
    """Another process holds the memory file locked for longer than the agent waits."""


class MemoryReadOnly(MemoryFileError):
    """The memory file (or its folder) cannot be written."""


class ScriptFileError(TeachableError):
    """A script given to `teachable run` cannot be read."""


class TooLarge(TeachableError):
    """A PDDL export would exceed the size it was allowed (the strips profile grows with the
    square of the entities when a wildcard delete must be expanded per value)."""


class ParseFailure(TeachableError):
    """Raised inside the language layer when a sentence matches no sentence form.

    The agent turns it into an "I don't understand" message; it never reaches the user as a
    traceback."""

    def __init__(self, text: str, column: int | None = None, word: str | None = None) -> None:
        self.text, self.column, self.word = text, column, word
        super().__init__(text)
