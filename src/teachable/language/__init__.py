"""From English to semantic frames, and from message structures back to English."""

import sys


def _lark_without_regex() -> None:
    """Import lark with the third-party `regex` module hidden from it.

    lark imports `regex` whenever it is installed (wordfreq installs it): about 15 ms of
    every start, a tenth of a one-line `teachable run`. lark uses it only in parsers built
    with `regex=True` and for Unicode categories (`\\p{L}`) in terminals, and grammar.lark
    has neither (tests/test_compiled.py builds it both ways and compares). `regex` is
    importable again right after, for wordfreq. When either is already imported, nothing
    is done: lark then has what it found."""
    if "lark" in sys.modules or "regex" in sys.modules:
        return
    sys.modules["regex"] = None  # type: ignore[assignment]  # `import regex` fails, as if absent
    try:
        import lark  # noqa: F401
    finally:
        del sys.modules["regex"]


_lark_without_regex()
