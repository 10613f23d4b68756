"""The transformer methods of several steps in one sentence (grammar.lark's `steps`): "Pick
up the papers and put them on the table.", "Go to the hallway and then to the main office"
(the verb left out), "Grab the papers and the stapler." (another thing for the same verb);
and a command not to be done ("Don't open the fridge."). parser.py's transformer takes them
over."""

from __future__ import annotations

from dataclasses import replace

from lark import Token, Transformer, v_args

from teachable.language.frames import CommandFrame, FrameArg, NounPhrase, StepsFrame


class _Also:
    """ "and the stapler": the thing the command before it is done to next; "and the mug
    in the garbage": with where it goes."""

    def __init__(self, np: NounPhrase, places: tuple[FrameArg, ...]) -> None:
        self.np = np
        self.places = places


@v_args(inline=True)
class StepForms(Transformer[Token, object]):
    """`text` is the original sentence (set by the parser's transformer)."""

    text: str

    def steps(self, *items: CommandFrame | tuple[FrameArg, ...] | _Also) -> StepsFrame:
        """The commands in order; an elided one takes the verb of the one before it, and a
        noun phrase alone the verb and the other arguments of the one before it."""
        out: list[CommandFrame] = []
        for item in items:
            if isinstance(item, CommandFrame):
                out.append(item)
            elif isinstance(item, _Also) and out and out[-1].args:
                before = out[-1]
                first, *rest = before.args
                if item.places:  # its own place, and the place of those said without one
                    rest = list(item.places)
                    _shared(out, before, item.places)
                args = (replace(first, value=item.np), *rest)
                out.append(replace(before, args=args, also=True))
            elif isinstance(item, tuple) and out:
                out.append(CommandFrame(out[-1].text, out[-1].verb, out[-1].particle, item))
        return StepsFrame(self.text.strip(), tuple(out))

    def negated(self, *items: Token | CommandFrame) -> CommandFrame:
        """ "Don't open the fridge.": the command, not to be done (object_states.py)."""
        command = items[-1]
        assert isinstance(command, CommandFrame)
        return replace(command, text=self.text.strip(), negated=True)

    def elided(self, *args: FrameArg) -> tuple[FrameArg, ...]:
        return args

    def also_object(self, np: NounPhrase, *places: FrameArg) -> _Also:
        return _Also(np, places)


def _shared(out: list[CommandFrame], last: CommandFrame, places: tuple[FrameArg, ...]) -> None:
    """ "Put the soda and the mug in the garbage": the commands of the same verb just before,
    each of one thing and no place, take the place said after the last thing."""
    for i in range(len(out) - 1, -1, -1):
        command = out[i]
        if command.verb_phrase != last.verb_phrase or len(command.args) != 1:
            return
        if command.args[0].role:
            return
        out[i] = replace(command, args=(*command.args, *places))
        if not command.also:
            return
