"""The agent explains itself, from what it learned and decided, never from canned text:
why it did a subtask (why.py), why it did not (why_not.py), how it does a learned task
(describing.py), and what it would do for a command, without doing it (rehearsal.py).
Nothing here changes the world, the beliefs or the memory."""
