"""The websocket protocol: what a page may send, and how a message goes out.

A page sends `{"text": "..."}`, one utterance a frame. Anything else (not JSON, not an object,
no "text", not a string, too long, not encodable as UTF-8) is answered on that socket alone
with `{"type": "error", "error": "..."}` and the connection stays open.

`encode` writes the JSON of every message the server sends, on the websocket and over HTTP:
it never fails on a character that UTF-8 cannot carry, nor on NaN."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from typing import Any

from teachable.web.schema import MAX_TEXT, unencodable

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
    if (why := unencodable(text)) is not None:
        return BadFrame(why)
    return text


def encode(message: Any) -> str:
    """A message as JSON text that can always be sent as UTF-8: non-ASCII is kept as is, but
    a lone surrogate is written as a JSON escape ("\\ud800"), and NaN or an infinity as null
    (as pydantic writes them), so that no text can stop a page's messages or a response."""
    try:
        text = _dumps(message)
    except ValueError:  # NaN or an infinity
        message = _finite(message)
        text = _dumps(message)
    if unencodable(text) is None:
        return text
    return _dumps(message, ascii_only=True)


def _dumps(data: Any, ascii_only: bool = False) -> str:
    return json.dumps(data, ensure_ascii=ascii_only, allow_nan=False, separators=(",", ":"))


def _finite(data: Any) -> Any:
    if isinstance(data, float):
        return data if math.isfinite(data) else None
    if isinstance(data, dict):
        return {k: _finite(v) for k, v in data.items()}
    if isinstance(data, list | tuple):
        return [_finite(v) for v in data]
    return data
