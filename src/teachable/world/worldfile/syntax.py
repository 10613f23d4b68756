"""What a world file may hold: its keys and fields, the form of ids, and the words that
cannot be written as categories or properties."""

from __future__ import annotations

import re
from collections.abc import Mapping

ROBOT_NAMES = ("you", "robot", "yourself")

ID_RULE = 'ids are lower-case words joined by hyphens, such as "main-office"'
ID = re.compile(r"[a-z][a-z0-9]*(?:-[a-z0-9]+)*")

TOP_LEVEL_KEYS = (
    "name",
    "domain",
    "description",
    "clock",
    "robot",
    "location",
    "object",
    "person",
    "event",
)
ENTRY_KINDS = ("location", "object", "person", "event")
_COMMON = ("id", "names", "categories", "properties", "proper")
FIELDS: Mapping[str, tuple[str, ...]] = {
    "location": (*_COMMON, "connects", "position"),
    "object": (*_COMMON, "in", "on", "closed", "open"),
    "person": (*_COMMON, "in", "holding"),
    "event": (*_COMMON, "finished"),  # "the meeting": finished or not, heard of anywhere
    "robot": ("start", "names"),
}
# Predicates the loader or the dynamics set: they cannot be written as categories/properties.
RESERVED = frozenset(
    {
        *ENTRY_KINDS,
        "robot",
        "visible",
        "grabbed",
        "near",
        "at",
        "in",
        "on",
        "open",
        "closed",
        "holding",
        "arm-free",
        "connected",
        "event",
        "finished",
    }
)

MAX_ENTITIES = 20_000
"""Locations, objects and persons in one world: larger ones are refused (docs/worlds.md gives
the load and response times that set this bound)."""
