"""How far the agent searches by default, apart from the search itself so that the front ends
can name it without importing the search (the command line starts faster)."""

DEFAULT_DEPTH = 8  # the longest plan the internal search looks for (`--search-depth`)

NODE_LIMIT = 200_000  # states a search may expand unless told otherwise
AGENT_BUDGET = 1_000
"""States one search of the agent may expand (`--search-budget`): the longest search then
takes 0.5 to 0.8 s on a 2-core machine (a four-part goal in the office), so that an utterance
is answered within a second; a search that runs out of budget is a search that failed, and
the agent asks. The tasks of the test suite need at most 90 (a search that fails, 440)."""
