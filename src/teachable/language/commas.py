"""The comma after a condition said first, when it is left out: "If David is not in the
main office say 'He is out.'" is "If David is not in the main office, say 'He is out.'".

The grammar needs the comma (or "then"): a noun phrase reads on as far as it can, so
without it "the main office say" would be one phrase. Only a sentence that opens with a
condition word (english.toml's `[conditions]`) and does not parse as it is, is tried again
with a comma before each verb in turn, and taken when that reads as a condition and its
step. A noun that is also a verb ("the table") is no place for it: "If the soda is on the,"
does not read."""

from __future__ import annotations

from teachable.errors import ParseFailure
from teachable.language.english import english
from teachable.language.frames import ConditionFrame, LoopFrame, TriggerFrame
from teachable.language.parser import parse
from teachable.language.requests import TOKEN, low_word
from teachable.language.verbs import is_verb

_QUOTES = tuple("\"“”'‘’")


def comma_after_condition(text: str) -> str:
    """The sentence with the comma its condition needs; else the text itself."""
    spans = list(TOKEN.finditer(text))
    words = [low_word(m.group(0)) for m in spans]
    if not words or words[0] not in english().condition_openers:
        return text
    if "," in words or "then" in words:
        return text  # said with its comma: what fails is something else
    try:
        parse(text)
        return text
    except ParseFailure:
        pass
    quoted = next((i for i, w in enumerate(words) if w.startswith(_QUOTES)), len(words))
    for i in range(3, quoted):  # a verb after a clause, the first that reads
        if not is_verb(words[i]):
            continue
        tried = text[: spans[i].start()].rstrip() + ", " + text[spans[i].start() :]
        try:
            frame = parse(tried)
        except ParseFailure:
            continue
        if isinstance(frame, ConditionFrame | LoopFrame | TriggerFrame):
            return tried
    return text
