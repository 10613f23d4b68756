"""How far the agent searches by default, apart from the search itself so that the front ends
can name it without importing the search (the command line starts faster)."""

DEFAULT_DEPTH = 8  # the longest plan the internal search looks for (`--search-depth`)
