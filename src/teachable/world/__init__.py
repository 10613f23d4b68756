"""Entities, atoms and states: the uniform representation every domain shares."""
