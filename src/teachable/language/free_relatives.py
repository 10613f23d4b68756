"""The transformer method of a set said by what is true of its members, with no head noun
(grammar.lark's `free_np`): "whatever is on the table", "anything that is on the table" are
"every thing that is on the table", so that a command on them is done to each (structure.py);
and "anything on the table" so too. parser.py's transformer takes the method over."""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import replace

from lark import Token, Transformer, v_args

from teachable.language.english import english
from teachable.language.frames import CommandFrame, FrameArg, NounPhrase, Restriction

Said = Token | str | NounPhrase | Restriction


@v_args(inline=True)
class FreeRelativeForms(Transformer[Token, object]):
    """`text` is the original sentence (set by the parser's transformer)."""

    text: str

    def free_np(self, first: Token, *items: Said | tuple[Said, ...]) -> NounPhrase:
        """Every thing, where the clause says, of the kind its words after "is" say ("whatever
        is green": every green thing)."""
        said: list[Said] = []
        for item in items:
            said.extend(item if isinstance(item, tuple) else (item,))
        where: list[Restriction] = []
        modifiers: list[str] = []
        end = first.end_pos or 0
        for i, item in enumerate(said):
            if isinstance(item, Restriction):
                where.append(item)
            elif isinstance(item, NounPhrase) and i and isinstance(said[i - 1], str):
                where.append(Restriction(str(said[i - 1]), item))
            if isinstance(item, Restriction | NounPhrase):
                np = item.place if isinstance(item, Restriction) else item
                at = self.text.find(np.text, end)
                end = at + len(np.text) if at >= 0 else end
            elif isinstance(item, Token) and item.type == "RELATIVE":
                modifiers.append(item.lower())
                end = max(end, item.end_pos or end)
        text = self.text[first.start_pos or 0 : end]
        return NounPhrase(text, "thing", tuple(modifiers), "every", tuple(where))


def every_placed(frame: CommandFrame, relations: Collection[str]) -> CommandFrame:
    """ "Put anything on the table in the garbage.": "anything" (english.toml's
    `every_placed`) followed by a place it can be in or on is every thing; said alone ("Pick
    up anything.") it stays one thing, as English has it. "Pick up something on the table.":
    another indefinite word (`indefinite`, not a person's) so placed is a thing there, any one."""
    words = english().structure
    args = list(frame.args)
    for i, arg in enumerate(args[:-1]):
        np, after = arg.value, args[i + 1]
        if not isinstance(np, NounPhrase) or np.determiner is not None or np.modifiers:
            continue
        if np.head in words.every_placed and after.role in relations:
            args[i] = FrameArg(arg.role, replace(np, head="thing", determiner="every"))
            return replace(frame, args=tuple(args))
        placed = after.role in relations or after.role in english().sources
        if np.head in words.indefinite and np.head not in words.people and placed:
            args[i] = FrameArg(arg.role, replace(np, head="thing", determiner="a"))
            return replace(frame, args=tuple(args))
    return frame
