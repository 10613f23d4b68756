"""Commands that say the structure of a task rather than a step of it: "Repeat the following
tasks three times." and "Complete the following tasks." begin a loop whose body is said
next; "Turn right four times." is a loop of one step; "Repeat." ends the body. They parse
as commands (their words are in english.toml, [structure]); this reads them as loops."""

from __future__ import annotations

from dataclasses import replace

from teachable.language.english import english
from teachable.language.frames import (
    NUMBER_WORDS,
    CommandFrame,
    Frame,
    FrameArg,
    LoopFrame,
    NounPhrase,
    Number,
    RepeatFrame,
)


def structured(frame: Frame) -> Frame:
    """The frame, or the loop a command says."""
    if isinstance(frame, LoopFrame) and frame.body is not None:
        if isinstance(frame.body, CommandFrame) and _the_following(
            frame.body
        ):  # "Repeat the following tasks until ..."
            return replace(frame, body=None)
        return frame
    if not isinstance(frame, CommandFrame):
        return frame
    counted = _trailing_count(frame)
    if isinstance(counted, LoopFrame):
        return counted
    words = english().structure
    times = _times(frame.args[-1]) if frame.args else None
    if times is not None:
        body = replace(frame, args=frame.args[:-1])
        return LoopFrame(frame.text, None if _the_following(body) else body, times)
    if frame.verb in words.repeat and not frame.args and frame.particle is None:
        return RepeatFrame(frame.text)
    if _the_following(frame) and frame.verb in words.sequence | words.repeat:
        return LoopFrame(frame.text, None, 1 if frame.verb in words.sequence else 0)
    return frame


def _the_following(frame: CommandFrame) -> bool:
    """ "Repeat the following tasks", "Complete the following steps", "Repeat this"."""
    words = english().structure
    if frame.verb not in words.repeat | words.sequence or len(frame.args) != 1:
        return False
    value = frame.args[0].value
    if not isinstance(value, NounPhrase) or frame.args[0].role:
        return False
    if frame.verb in words.repeat and value.determiner is None and value.head in ("this", "that"):
        return True
    if value.head in words.following and not value.modifiers:  # "Do the following twice."
        return True
    return value.head in words.steps and any(m in words.following for m in value.modifiers)


def _times(arg: FrameArg) -> int | None:
    """ "three times", "for four times", "twice": how often; None if the argument is not."""
    words = english().structure
    value = arg.value
    if arg.role not in ("", "for"):
        return None
    if isinstance(value, Number) and value.unit in words.times and value.value >= 1:
        return int(value.value)
    if isinstance(value, NounPhrase) and not value.modifiers and value.determiner is None:
        return words.counts.get(value.head)
    return None


def _trailing_count(frame: CommandFrame) -> CommandFrame | LoopFrame:
    """ "Repeat the following tasks twice.", "Repeat this three times.": a count the noun
    phrase took along as its last words."""
    words = english().structure
    if not frame.args or not isinstance(frame.args[-1].value, NounPhrase):
        return frame
    np = frame.args[-1].value
    count = None
    if np.head in words.counts and np.modifiers:
        count, rest = words.counts[np.head], np.modifiers
    elif np.head in words.times and np.modifiers and np.modifiers[-1] in NUMBER_WORDS:
        count, rest = NUMBER_WORDS[np.modifiers[-1]], np.modifiers[:-1]
    if count is None:
        return frame
    if rest:
        kept = NounPhrase(np.text.rsplit(" ", 1)[0], rest[-1], rest[:-1], np.determiner)
        args = (*frame.args[:-1], replace(frame.args[-1], value=kept))
    else:  # "this three times": "this" alone
        kept = NounPhrase(np.determiner or "", np.determiner or "", (), None)
        args = (*frame.args[:-1], replace(frame.args[-1], value=kept))
    body = replace(frame, args=args)
    return LoopFrame(frame.text, None if _the_following(body) else body, count)
