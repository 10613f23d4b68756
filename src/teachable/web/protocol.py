"""The websocket protocol: what a page may send, and how a message goes out.

A page sends `{"text": "..."}`, one utterance a frame. Anything else (not JSON, not an object,
no "text", not a string, too long) is answered on that socket alone with
`{"type": "error", "error": "..."}` and the connection stays open."""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any

from teachable.web.schema import MAX_TEXT

MAX_FRAME = MAX_TEXT + 2_000  # room for the JSON around (and escapes in) the longest text
EXAMPLE = '{"text": "Discard the soda."}'
_JSON_TYPES = {
    dict: "an object",
    list: "an array",
    int: "a number",
    float: "a number",
    bool: "true or false",
    type(None): "null",
}


@dataclass(frozen=True, slots=True)
class BadFrame:
    """Why a frame was not an utterance, in words for the instructor."""

    reason: str

    def message(self) -> dict[str, Any]:
        return error(self.reason)


def error(text: str) -> dict[str, Any]:
    """The message that tells one page what went wrong with what it sent."""
    return {"type": "error", "error": text}


def read_frame(frame: str | bytes | None) -> str | BadFrame:
    """The utterance in a text frame, or why there is none."""
    if not isinstance(frame, str):
        return BadFrame(
            f"Send text frames with JSON such as {EXAMPLE}; binary frames are not read."
        )
    if len(frame) > MAX_FRAME:
        return BadFrame(
            f"That frame is too long ({len(frame):,} characters); the limit is {MAX_FRAME:,}."
        )
    try:
        data = json.loads(frame)
    except (ValueError, RecursionError):
        return BadFrame(f"That frame is not JSON. Send an object such as {EXAMPLE}.")
    if not isinstance(data, dict) or "text" not in data:
        return BadFrame(f'That frame has no "text". Send an object such as {EXAMPLE}.')
    text = data["text"]
    if not isinstance(text, str):
        shown = _JSON_TYPES.get(type(text), type(text).__name__)
        return BadFrame(f'"text" must be a string, not {shown}: {EXAMPLE}.')
    if len(text) > MAX_TEXT:
        return BadFrame(
            f"That message is too long ({len(text):,} characters); the limit is {MAX_TEXT:,}."
        )
    return text


def encode(message: dict[str, Any]) -> str:
    """A message as one websocket text frame (non-ASCII kept as is)."""
    return json.dumps(message, ensure_ascii=False)
