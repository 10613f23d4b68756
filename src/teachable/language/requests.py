"""What a person wraps around a command: "Could you grab the stapler, please?" is "grab the
stapler". Requests, openers and thanks are taken off both ends, and a few short forms are
written out ("the soda's in the garbage" -> "the soda is in the garbage"), before the
grammar reads the sentence. Quoted texts are never touched.

The phrases are English, kept as data in english.toml beside this file."""

from __future__ import annotations

import functools
import re

from teachable.errors import ParseFailure
from teachable.language.clauses import in_order
from teachable.language.english import english
from teachable.language.frames import QuestionFrame
from teachable.language.parser import parse
from teachable.language.verbs import base_form, is_verb

_TOKEN = re.compile(
    r"""["“”][^"“”]*["“”]|['‘’](?:[^'‘’]|['‘’](?=\w))*['‘’](?!\w)|\d+(?:\.\d+)?|[\w'’-]+|[^\w\s]"""
)
_QUOTE = tuple("\"“”'‘’")
TOKEN = _TOKEN  # a word, a number, a quoted text or a mark: for other readers of the words


def sentences(text: str) -> list[str]:
    """The sentences of an utterance, split after ".", "!" or "?" outside quotes when
    another word follows: "Go to the copy room. Pick up the stapler." is two."""
    out: list[str] = []
    start = 0
    for m in _TOKEN.finditer(text):
        token, rest = m.group(0), text[m.end() :].lstrip()
        ends = token in (".", "!", "?") or (
            token.startswith(_QUOTE) and token[-2:-1] in (".", "!", "?") and rest[:1].isupper()
        )
        if ends and _label_only(text[start : m.end()]):
            continue  # "1. Pick up the soda.": the number is the step's, not a sentence
        if ends and rest and (rest[:1].isalpha() or rest[:1] in _QUOTE):
            out.append(text[start : m.end()].strip())
            start = m.end()
    out.append(text[start:].strip())
    return [s for s in out if s]


_ASKED_WHETHER = re.compile(r"^(\w+)\s+(.+?)\s+(?:if|whether)\s+([^\"'“”‘’]+?)\s*[.?!]*$", re.I)


def asked_whether(text: str) -> str:
    """ "Ask David if he wants a soda." -> 'Ask David "Do you want a soda?"': a question
    to put to someone, said of them in the third person, as the words to say."""
    found = _ASKED_WHETHER.match(text.strip())
    words = english().mind
    if found is None or found.group(1).lower() not in words["ask"]:
        return text
    verb, person, said = found.groups()
    first, *rest = said.split()
    if first.lower() in words["third_person"] and rest:
        head, *tail = rest
        if head.lower() in ("is", "was"):
            said = " ".join(["Are" if head.lower() == "is" else "Were", "you", *tail])
        else:
            said = " ".join(["Do", "you", base_form(head.lower()) or head, *tail])
    return f'{verb} {person} "{said[:1].upper()}{said[1:]}?"'


def adds(text: str) -> bool:
    """Whether the sentence says "also", "too" or the like outside quotes: a goal said so
    is one more goal of the task just taught."""
    low = tuple(_low(t.group(0)) for t in _TOKEN.finditer(text))
    return any(
        low[i : i + len(phrase)] == phrase
        for phrase in english().additions
        for i in range(len(low) - len(phrase) + 1)
    )


def plain_request(text: str) -> str:
    """The sentence without what only makes it polite, a question to put to someone said
    as the words to say (`asked_whether`)."""
    return _timeless(_existential(_embedded(asked_whether(_in_turn(text, in_order(_plain(text)))))))


def _timeless(text: str) -> str:
    """ "What are you currently doing?" -> "What are you doing?": in a question, words of
    the present change nothing."""
    asking = english().asking
    first = _QUESTION_WORD.match(text)
    if first is None or _low(first.group(0)) not in asking.wh | asking.never_commands:
        return text
    text = _question_words("timeless").sub("", text)
    if _low(first.group(0)) in asking.places_asked:  # "Where are you located?"
        return _question_words("where_tails", end=True).sub("", text)
    return _question_words("here_words", end=True).sub(" here", text)  # "Is it nearby?"


@functools.cache
def _question_words(key: str, end: bool = False) -> re.Pattern[str]:
    """The phrases of [asking] `key` after a word (and, with `end`, last in the sentence)."""
    phrases = sorted(getattr(english().asking, key), key=len, reverse=True)
    tail = r"(?=\s*[.?!]*\s*$)" if end else r"\b"
    return re.compile(r",?\s+(?:" + "|".join(map(re.escape, phrases)) + ")" + tail, re.I)


def _embedded(text: str) -> str:
    """ "Tell me where the soda is." -> "where is the soda?", "tell me what you did" ->
    "what did you do": a question said inside a sentence, as a question."""
    head = _QUESTION_WORD.match(text)
    if head is None or _low(head.group(0)) not in _embedding_starts():
        return text  # most sentences: no question inside
    words = _QUESTION_WORD.findall(text)
    asking = english().asking
    low = tuple(_low(w) for w in words)
    opening = next((p for p in asking.embedding if low[: len(p)] == p), None)
    if opening is None or len(low) <= len(opening) + 1 or low[len(opening)] not in asking.wh:
        return text
    wh, rest = words[len(opening)], words[len(opening) + 1 :]
    written = english().embedded_contractions  # "what you're holding": "what you are ..."
    rest = [part for w in rest for part in written.get(_low(w), w).split()]
    end = "?"
    if rest and _low(rest[0]) in asking.infinitive:  # "how to discard"
        rest = ["do", "you", *rest[1:]]
    elif copula := [j for j, w in enumerate(rest) if j and _low(w) in asking.copulas]:
        j = copula[-1]  # "where the soda is", "which room David is in": "is" goes first
        said = [[*rest[:i], rest[j], *rest[i:j], *rest[j + 1 :]] for i in range(j)]
        rest = next((r for r in said if _asks(" ".join([wh, *r, end]))), said[0])
    elif len(rest) > 1 and _low(rest[0]) in asking.subjects:  # "what you did"
        verb = _low(rest[1])
        if verb in asking.auxiliaries:  # "what you have done"; "what you did": do
            rest = [rest[1], rest[0], *(rest[2:] or [base_form(verb) or verb])]
        else:
            base = base_form(verb) or verb
            rest = ["did" if base != verb else "do", rest[0], base, *rest[2:]]
    return " ".join([wh, *rest]) + end


@functools.cache
def _embedding_starts() -> frozenset[str]:
    return frozenset(phrase[0] for phrase in english().asking.embedding)


def _asks(text: str) -> bool:
    """Whether the text reads as a question to the robot ("what time is it?")."""
    try:
        return isinstance(parse(text), QuestionFrame)
    except ParseFailure:
        return False


_QUESTION_WORD = re.compile(r"[\w'’-]+")


_EXISTENTIAL = re.compile(r"^(\w+)\s+(\w+)\s+(?=\w)")


def _existential(text: str) -> str:
    """ "Is there a mug on the table?" -> "Is a mug on the table?": a question of being
    somewhere, read as the question whether the thing is there."""
    found = _EXISTENTIAL.match(text)
    asking = english().asking
    if found is None or found.group(1).lower() not in asking.copulas:
        return text
    if found.group(2).lower() not in asking.existential:
        return text
    return found.group(1) + " " + text[found.end() :]


_TURN = re.compile(r"^\W*(first|then|next|after that|and then|afterwards|second|secondly)\b", re.I)
_GOAL = re.compile(r"^(the|your)\s+goal\s+is\b", re.I)


def _in_turn(said: str, plain: str) -> str:
    """ "First, the goal is ...", "Then the goal is ...": a goal in turn, which the opener
    said and taking it off would lose ("the next goal is ...")."""
    if _TURN.match(said) and _GOAL.match(plain):
        return _GOAL.sub(lambda m: f"{m.group(1)} next goal is", plain, count=1)
    return plain


def _plain(text: str) -> str:
    """The sentence without what only makes it polite; the text itself when nothing is
    taken off. Quoted texts stay exactly as they were."""
    tokens = list(_TOKEN.finditer(text))
    low = tuple(_low(t.group(0)) for t in tokens)  # the words to match phrases against
    words = english()
    first, last = 0, len(tokens)
    end = ""
    while last > first and tokens[last - 1].group(0) in (".", "!", "?"):
        end = end or tokens[last - 1].group(0)
        last -= 1
    changed = True
    gerund = False
    while changed:
        changed = False
        for phrase in words.gerund_openers:
            if last - first > len(phrase) and low[first : first + len(phrase)] == phrase:
                first += len(phrase)
                gerund = True
        for phrase in words.end_openers:  # "When you're done, the soda should be ..."
            if last - first > len(phrase) and low[first : first + len(phrase)] == phrase:
                after = first + len(phrase) + (tokens[first + len(phrase)].group(0) == ",")
                if after < last and not is_verb(tokens[after].group(0)):
                    first, changed = after, True
        for kind, phrase in words.social.by_first.get(low[first] if first < last else "", ()):
            after = first + len(phrase)  # "Good job, now ...", "Hello, ..."
            if kind not in words.social.before_commands:
                continue
            if last - after > 1 and low[first:after] == phrase and low[after] == ",":
                first, changed = after + 1, True
                break
        for phrase in words.opening.get(low[first] if first < last else "", ()):
            if _opens_condition(low, first):
                break  # "So long as the soda is ...": the condition's own "so"
            if last - first > len(phrase) and low[first : first + len(phrase)] == phrase:
                if _asks_seen(phrase, low[first + len(phrase) : first + len(phrase) + 2]):
                    continue  # "Can you see the soda?", "Would you like a soda?"
                first += len(phrase)
                while first < last and tokens[first].group(0) in (",", ":", "-"):
                    first += 1
                changed = True
                break
        for phrase in words.closing.get(low[last - 1] if last > first else "", ()):
            if last - first > len(phrase) and low[last - len(phrase) : last] == phrase:
                last -= len(phrase)
                while last > first and tokens[last - 1].group(0) in (",", "-"):
                    last -= 1
                changed = True
                break
        if not changed and ((label := _label(low, first, last)) or _narrated(low, first, last)):
            first, changed = first + (label or 1), True  # "Step 1:", "You pick up ..."
    if first >= last:
        return text
    if (
        last - first > 2
        and _low(tokens[first].group(0)) in words.light_verbs
        and _low(tokens[first + 1].group(0)) not in _NOT_AFTER_LIGHT
        and is_verb(tokens[first + 1].group(0))
    ):
        first += 1  # "Go find the stapler." -> "find the stapler."
    kept, kept_low = tokens[first:last], low[first:last]
    narrators = words.narrating["subjects"]
    out: list[str] = []
    skip = 0
    for i, m in enumerate(kept):
        if i:
            out.append(text[kept[i - 1].end() : m.start()])
        word = _written_out(m.group(0), kept[i + 1].group(0) if i + 1 < len(kept) else "")
        phrasal = _phrasal(kept_low, i)
        if phrasal is not None:  # "get rid of" -> "get-rid-of", anywhere in the sentence
            verb, n = phrasal
            out.append(verb)
            skip = n - 1
            continue
        narrated = (
            i and kept_low[i] in narrators and _narrated(kept_low, i, len(kept), kept_low[i - 1])
        )
        if skip or narrated or (i and _back(kept_low, i)):
            skip = max(skip - 1, 0)
            out.pop()  # the space before a word taken into a verb of several words, or
            continue  # before "you" narrating a step, or "back" in "Turn it back on"
        if i == 0 and gerund:
            word = base_form(word) or word  # "picking up the mug" -> "pick up the mug"
        out.append(word)
    return "".join(out) + end


_NOT_AFTER_LIGHT = frozenset(
    [
        "to",
        "and",
        "back",
        "home",
        "there",
        "here",
        "up",
        "down",
        "over",
        "out",
        "away",
        "off",
        "in",
        "into",
        "on",
        "near",
        "ahead",
        "forward",  # "Go forward 3 meters." is no command "forward"
        "forwards",
        "backward",
        "backwards",
        "left",
        "right",
        "straight",
        "around",
    ]
)


def _opens_condition(low: tuple[str, ...], at: int) -> bool:
    return any(low[at : at + len(p)] == p for p in english().condition_phrases if len(p) > 1)


def _label(low: tuple[str, ...], first: int, last: int) -> int:
    """How many words at `first` only number a step ("Step 1:", "2.", "Step two -"), or 0."""
    said = english().narrating
    at = first + (first < last and low[first] in said["labels"])
    numbered = at + 1 < last and (low[at].isdigit() or low[at] in said["numbers"])
    return at + 2 - first if numbered and low[at + 1] in said["marks"] else 0


def _label_only(piece: str) -> bool:
    if len(piece.split()) > 2:  # a label is "1." or "Step 1."
        return False
    low = tuple(_low(t.group(0)) for t in _TOKEN.finditer(piece))
    return bool(low) and _label(low, 0, len(low)) == len(low)


def _narrated(low: tuple[str, ...], at: int, last: int, before: str = "") -> bool:
    """Whether word `at` is the subject of a step narrated ("You pick up the soda."), at the
    start or after a joiner (`before`), with the step's verb after it."""
    said, words = english().narrating, english()
    if at + 1 >= last or low[at] not in said["subjects"]:
        return False
    if before and before not in said["joiners"]:
        return False
    verb = low[at + 1]
    if verb in said["adverbs"]:  # "You first pick up the soda.": the opener goes next
        return at + 2 < last and is_verb(low[at + 2])
    return is_verb(verb) and base_form(verb) not in words.clause_not and verb not in words.modals


def _back(low: tuple[str, ...], i: int) -> bool:
    """Whether word i is "back" before a particle or a place ("Turn it back on."), or a word
    that stresses "here" or "there" ("Wait right here."): the command means the same
    without it."""
    words = english()
    after = low[i + 1] if i + 1 < len(low) else ""
    return (low[i] in words.back and after in words.back_before) or (
        low[i] in words.emphasis and after in words.emphasis_before
    )


def _asks_seen(opener: tuple[str, ...], following: tuple[str, ...]) -> bool:
    """Whether the words after a request's opener make it a question: what the robot
    perceives ("Can you see the soda?") or wants ("Would you like a soda?", not "Would you
    like to ...")."""
    words = english()
    if opener[-1] != "you" or not following:
        return False
    if following[0] in words.perceiving:
        return True
    return following[0] in words.wishes and following[1:2] != ("to",)


def _phrasal(low: tuple[str, ...], i: int) -> tuple[str, int] | None:
    """The verb of several words that starts at word i (of the words `low`, as `_low`
    makes them), as one word, and its length."""
    for words, verb in _by_first().get(low[i], ()):
        if low[i : i + len(words)] == words:
            return verb, len(words)
    return None


@functools.cache
def _by_first() -> dict[str, tuple[tuple[tuple[str, ...], str], ...]]:
    """The verbs of several words by their first word, in the order english.toml has them."""
    out: dict[str, list[tuple[tuple[str, ...], str]]] = {}
    for said, verb in english().phrasal_verbs.items():
        words = tuple(said.split())
        out.setdefault(words[0], []).append((words, verb))
    return {k: tuple(v) for k, v in out.items()}


def _low(token: str) -> str:
    return token.lower().replace("’", "'")


low_word = _low  # a word as phrases are matched against it


def _written_out(token: str, following: str) -> str:
    if token.startswith(_QUOTE):
        return token
    words = english()
    low = _low(token)
    if low in words.contractions:
        return words.contractions[low]
    if low.endswith("'s") and len(low) > 2 and following.lower() in words.copula_s:
        return token[:-2] + " is"
    return token
