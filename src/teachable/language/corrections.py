"""The transformer methods of corrections and edits (grammar.lark's `_correcting` rules):
"No, put it on the table.", "Forget the last step of the tour.", "In the tour, say
'Welcome.' first.", "Let me teach you again how to discard.", "Undo the last change to the
tour.". parser.py's transformer takes them over."""

from __future__ import annotations

from dataclasses import replace

from lark import Token, Transformer, v_args

from teachable.language.frames import (
    ArgValue,
    Clause,
    CommandFrame,
    CorrectionFrame,
    EditFrame,
    FrameArg,
    GoalFrame,
    NounPhrase,
    RegoalFrame,
    ReteachFrame,
    StepsFrame,
    UndoChangeFrame,
)

Placement = tuple[str, ArgValue | None]


@v_args(inline=True)
class CorrectionForms(Transformer[Token, object]):
    """`text` is the original sentence (set by the parser's transformer)."""

    text: str

    def regoal(self, *items: object) -> RegoalFrame:
        goal, always = next(i for i in items if isinstance(i, tuple))
        return RegoalFrame(self.text.strip(), replace(goal, text=self.text.strip()), always)

    def regoal_for_good(self, goal: GoalFrame) -> RegoalFrame:
        return RegoalFrame(self.text.strip(), replace(goal, text=self.text.strip()), True)

    def new_goal(self, goal: GoalFrame) -> tuple[GoalFrame, bool]:
        return goal, False  # for this case

    def goal_for_good(self, goal: GoalFrame) -> tuple[GoalFrame, bool]:
        return goal, True  # "from now on, the goal is ..."

    def goal_always(self, *items: object) -> tuple[GoalFrame, bool]:
        """ "the goal is always that ...": for the task."""
        clauses = tuple(c for i in items if isinstance(i, tuple) for c in i)
        kept = tuple(c for c in clauses if isinstance(c, Clause))
        return GoalFrame(self.text.strip(), kept), True

    def correction(self, *items: object) -> CorrectionFrame:
        steps: tuple[CommandFrame, ...] = ()
        for item in items:
            if isinstance(item, CommandFrame):
                steps = (item,)
            elif isinstance(item, StepsFrame):
                steps = item.steps
            elif isinstance(item, CorrectionFrame):
                return item
        return CorrectionFrame(self.text.strip(), steps)

    def meant_object(self, det: Token, *words: Token) -> CorrectionFrame:
        """ "No, the soda.": a thing in place of one the last step named."""
        *modifiers, head = (w.lower() for w in words)  # "one": the kind the step named
        text = self.text[det.start_pos : words[-1].end_pos]
        phrase = NounPhrase(text, head, tuple(modifiers), det.lower())
        return CorrectionFrame(self.text.strip(), meant=FrameArg("", phrase))

    def meant_place(self, prep: Token, value: ArgValue) -> CorrectionFrame:
        """ "No, on the table.": a place in place of the one the last step named."""
        return CorrectionFrame(self.text.strip(), meant=FrameArg(prep.lower(), value))

    def said_meant(self, *args: FrameArg) -> CorrectionFrame:
        """ "I meant the soda.", "Not the mug, the soda."."""
        said = [a for a in args if isinstance(a, FrameArg)]
        old = said[0] if len(said) > 1 else None
        return CorrectionFrame(self.text.strip(), meant=said[-1], instead_of=old)

    def forget_step(self, ordinal: str, task: NounPhrase) -> EditFrame:
        return EditFrame(self.text.strip(), task, add=False, place=ordinal)

    def ordinal(self, word: Token) -> str:
        return word.lower()

    def edit(self, task: NounPhrase, *items: CommandFrame | Placement) -> EditFrame:
        step = next(i for i in items if isinstance(i, CommandFrame))
        place, anchor = next(i for i in items if isinstance(i, tuple))
        return EditFrame(self.text.strip(), task, True, step, place, anchor)

    def edit_drop(self, task: NounPhrase, *items: object) -> EditFrame:
        step = next(i for i in items if isinstance(i, CommandFrame))
        return EditFrame(self.text.strip(), task, False, step)

    def placement(self, *items: object) -> Placement:
        words = [i.lower() for i in items if isinstance(i, Token)]
        values = [i for i in items if not isinstance(i, Token)]
        anchor = values[0] if values and isinstance(values[0], ArgValue) else None
        return (words[0] if words else "", anchor)

    def reteach(self, *items: object) -> ReteachFrame:
        command = next(i for i in items if isinstance(i, CommandFrame))
        return ReteachFrame(self.text.strip(), command)

    def undo_change(self, *items: object) -> UndoChangeFrame:
        task = next(i for i in items if isinstance(i, NounPhrase))
        return UndoChangeFrame(self.text.strip(), task)
