"""The agent's messages, made from templates; the questions use the paper's wording.

Articles and plurals come from `inflect`, imported when first needed (see `english`)."""

from __future__ import annotations

from collections.abc import Sequence
from functools import cache
from typing import TYPE_CHECKING

from teachable.language.replies import REPLIES
from teachable.memory.knowledge import Kept

if TYPE_CHECKING:
    import inflect

TEMPLATES = {
    # goals that last, triggers and the clock (watching.py, lasting.py)
    "waiting": "I wait until {time}.",
    "waiting_for": "Nothing I do changes whether {condition}: I will wait, and go on when "
    "something changes. Say 'You are done.' to end it.",
    "waiting_unseen": "Nothing I do changes whether {condition}, and I can't see that from "
    "here: I will wait, and go and look each time something happens ('! ...'). Say 'You are "
    "done.' to end it.",
    "keeping": "Now {goal}. I will keep it so: each time it is not, I will make it so again. "
    "Say 'You are done.' when I can stop.",
    "fired": 'As you told me: "{rule}"',
    "watching": "Ok, from now on: \"{rule}\" Say 'Stop watching for ...' to end it.",
    "trigger_steps": "Say one command after the condition, as in 'Whenever you see the soda, "
    "pick it up.'",
    "trigger_new": "I don't know how to {verb} yet: teach me that task first, then tell me "
    "when to do it.",
    "not_watching": "I am not watching for {what}.",
    "unwatched": "Ok, I no longer watch for {what}.",
    "unwatched_all": "Ok, I no longer watch for anything.",
    "clock_is": "My clock says {time}.",
    "clock_moved": "The clock moves on{passed}: it is {time} now.",
    "not_doing": "I am not doing {what} now, so there is nothing to interrupt.",
    "interrupted": "Ok, I set aside '{task}' for now; say 'Continue.' to go on with it.",
    "nothing_parked": "I have not set aside {what} that I could continue.",
    "resumed": "I go on: {task}.",
    "keep_that": "keep it so that {goal}",
    "keep_replaced": "I no longer keep it so that {old}: it can't be so as well.",
    "restoring": "It is no longer so that {goal}: I make it so again.",
    "watch_ended": "I no longer {task}.",
    "doing_steps": "do what you told me",
    "aside_keep": "I am keeping watch: {task}.",
    "aside_world": "I am waiting for something to change, to go on: {task}.",
    "aside_interrupted": "I have set aside, until you say 'Continue.': {task}.",
    "aside_trigger": 'I watch for: "{rule}"',
    "no_duration": "'{what}' is no length of time: say seconds, minutes or hours, as in "
    "'for ten minutes'.",
    "ask_goal": "What is the goal or first subtask?",
    "ask_next": "What do I do next?",
    "ask_more": "What is the next goal or subtask of {task}?",
    "memorize_whose": "Say whose {name} it is, as in 'Permanently remember the fridge as the "
    "storage location of the milk.'",
    "recall_whose": "Say whose {name} to recall, as in 'Recall the preferred drink of David.'",
    "remembered": "I will remember {value} as the {name}.",
    "memorized": "I will always remember {value} as the {name} of {owner}.",
    "recalled": "The {name} of {owner} is {value}.",
    "not_recalled": "I don't know the {name} of {owner}.",
    "ask_about": "{person}, what is the {name}?",
    "described": "{thing}: {kinds}{where}.",
    "unknown_value": "I don't know the {name}, so I can't do that step.",
    "forget_unknown": "I don't know how to {task}, so there is nothing to forget.",
    "forget_sure": "Are you sure? I will forget how to {task}, and the {rules} rules I learned "
    "for it.",
    "forget_kept": "Ok, I still know how to {task}.",
    "forget_busy": "I am doing that task now: say 'Stop.' first, then ask me to forget it.",
    "forgotten": "I have forgotten how to {task}.",
    "forget_failed": "I could not forget how to {task}: my memory file cannot be written.",
    "unknown_goal": "I don't know the {name}, so I can't reach the goal.",
    "no_answer": "That is no answer to '{question}' Say a thing, the words, yes or no, or "
    "'I don't know.'",
    "find_help": "I can't find {what}, can you help?",
    "help_answer": "Tell me where {what} is, as in '{example}', or say 'I don't know.'",
    "otherwise_alone": "'Otherwise' needs a step with 'If' just before it, as in 'If the "
    "fridge is closed then open the fridge.'",
    "no_loop": "There is no loop to end: say 'Repeat the following tasks three times.' first, "
    "then its steps, then 'Repeat.'",
    "loop_in_lesson": "I am still learning to {phrase}: first tell me its goal or a step of it.",
    "ready": "I am ready for a new task.",
    "stopped": "I have stopped trying to {phrase}. I am ready for a new task.",
    "stopped_for": "I have stopped trying to {old}, to {new} now.",
    "stopped_lesson": "I have stopped trying to {phrase}, so I have learned nothing of it. If "
    "you meant that the lesson is over, say 'You are done.' now, and I will learn what you "
    "taught me.",
    "action": "I {phrase}.",
    "cannot": "I can't {phrase}: {reason}.",
    "unknown_word": "I don't know the word '{word}'.",
    "unknown_word_near": "I don't know the word '{word}'. Did you mean '{near}'? Say it so.",
    "unseen": "I don't see {what}.",
    "not_held": "I don't know the {what}, so I have nothing to remember as the {name}.",
    "which": "Which one do you mean: {options}?",
    "still_which": "I still don't know which one you mean: {options}?",
    "not_understood": (
        "I don't understand '{text}'. Give me a command such as '{command}', "
        "a goal such as '{goal}', or 'You are done.'"
    ),
    "not_understood_at": (
        "I don't understand '{text}' from the word '{word}' on. Give me a command such as "
        "'{command}', a goal such as '{goal}', or 'You are done.'"
    ),
    "empty": "Please tell me something: a command such as '{command}'",
    "too_long": (
        "That is {length} characters long; I understand one sentence of at most {limit} "
        "characters at a time."
    ),
    "no_task": "I am not doing a task right now. Give me a command such as '{task}'",
    "more_goal": "I take that as one more goal of {task}: {goal}.",
    "more_goal_or_not": "Is that one more goal of {task}? Say 'yes' and I will learn it with "
    "the others, or 'no' and I will only make it so now.",
    "more_goal_left": "I have left aside the goal that {goal}, since you did not say "
    "whether it is one more goal of {task}: I have not learned it, nor made it so. Say it "
    "again if you want it.",
    "more_goal_not": "But I can't make that so together with the other goals of {task}, so "
    "it keeps the goals it had.",
    "goal_holds": "That is so already: {goal}.",
    "no_such": "I don't know of any {what}, so I can't {phrase}.",
    "circles": "I have done {count} steps without reaching the goal.",
    "loop": "I am back where I was before, and the goal still does not hold.",
    "quote": "Put the words to {verb} in quotes, as in: {verb} '{words}'.",
    "pronoun": "I don't know what '{word}' is: nothing was named before it. Please name it.",
    "unclear_it": "'it' may be {things}: please name it in the condition ('if {last} is ...').",
    "too_few": "I know how to {verb}, but you did not say what to {verb}.",
    "memory_busy": (
        "I know now how to {phrase}, but another process holds the memory file locked, so I "
        "could not write it down yet. I will write it as soon as I can."
    ),
    "memory_saved": "I have now written what I learned to the memory file.",
    "memory_read_only": (
        "I know now how to {phrase} until I stop: the memory is read-only, so I will not keep it."
    ),
    "memory_failed": (
        "I know now how to {phrase} until I stop, but I could not write it to the memory "
        "file: {error}."
    ),
    "cannot_answer": (
        "I can't answer that yet. I can answer questions such as 'What can you do?', "
        "'What are you doing?', 'Where is ...?', 'What is in ...?', 'How do you ...?' and "
        "'Why did you ...?'"
    ),
    "no_idea": "I don't know what {what} is.",
    "can_do": "I can do these from the start: {examples}.",
    "learned": "You have taught me these: {examples}.",
    "teach_me": "To teach me a new task, tell me to do it, as in '{task}'",
    "doing_nothing": "Nothing right now: I am ready for a new task.",
    "doing": "I am trying to {task}.",
    "doing_within": "To do that, I am trying to {tasks}.",
    "waiting_goal": "I am waiting for you to tell me its goal or first subtask.",
    "waiting_next": "I am waiting for you to tell me what to do next.",
    "waiting_help": "I am looking for {what}, and waiting for you to tell me where it is.",
    "not_seen": "I don't know where {what} is: I have not seen {it}.",
    "seeing": "I see {things}.",
    "seeing_nothing": "I see nothing but {place}.",
    "speaker_where": "I don't know where you are: you are not someone I can see.",
    "closed_inside": "I can't see inside {place}: it is closed.",
    "cannot_see": "I don't know what is there: I can't see {place} from here.",
    "nothing": "I see nothing {where}.",
    "nobody": "I see nobody {where}.",
    "primitive": "I know how to {verb} from the start: it is one of my own skills.",
    "unknown_task": (
        "I don't know how to {verb} yet. Teach me: tell me to {verb} something, and then "
        "tell me its goal or its steps."
    ),
    "as_goal": "So I take it as the goal.",
    "not_as_well": "I can't {said} as well: I would have to undo what I just did.",
    "rest_not_done": "So I have not done the rest of what you said: {steps}.",
    "rest_after_lesson": "I'll learn this on the first one; then say the rest again: {steps}.",
    "not_a_verb": (
        "I don't understand '{text}': '{verb}' is not a verb, so it cannot name a task to "
        "learn. Tell me what to do, as in 'Pick up the soda.'"
    ),
    "not_negative": (
        "I can't take a command not to do something: I only take what to do. Tell me what "
        "should never be so, as in 'Never leave the fridge open.', or what to do instead."
    ),
    "too_wide": (
        "I can't do that to every thing there is: say where the things are, as in 'everything "
        "on the table', or what they are, as in 'every grabbable thing'."
    ),
    "state_in_steps": (
        "A state to reach or keep is a goal, not a step: say it on its own, as in 'Leave the "
        "fridge open.', and the steps before it first."
    ),
    "do_you_mean": "I don't know how to {word}. Do you mean {task}?",
    "synonym_kept": "Now '{word}' means {task} to me.",
    "synonym_for_now": "Now '{word}' means {task} to me, until I stop: the memory is read-only.",
    "synonym_unknown": (
        "I don't know how to {task} yet, so '{word}' can't mean it. Teach me to {task} first."
    ),
    "synonym_taken": "'{word}' already names something I know how to do.",
    "nothing_to_repeat": "I have not done anything yet that I could do the same with.",
    "again_teaching": "I am still learning it: tell me what to do next, or say 'You are done.'",
    "told": "Ok.",
    "told_for_now": "Ok, until I stop: the memory is read-only.",
    "told_unsaved": "Ok, but I could not write it to the memory file: I know it until I stop.",
    "no_such_thing": "I don't know of any {what}.",
    "two_things": "'{one}' and '{other}' are two different things to me.",
    "unowned": "I don't know which {what} is {owner}'s.",
    "cannot_be": "That can't be: {reason}.",
    "no_it_is": "No, {clause}.",
    "no_i_see": "No, I see {what}.",
    "no_i_see_that": "No, I see that {clause}.",
    "no_i_dont_see": "No, I don't see that {clause}.",
    "changed": "Now {clauses}.",
    "unchanged": "Nothing changed: {reason}.",
    "change_which": "Nothing changed: '{phrase}' may be {options}; say which.",
    "change_empty": (
        "Nothing changed: after '!' say what is now true of the world, as in "
        "'! The soda is in the pantry.'"
    ),
    "change_not_fact": (
        "Nothing changed: after '!' say what is now true of the world, as in "
        "'! The soda is in the pantry.', not '{text}'"
    ),
    "change_lasting": (
        "Nothing changed: a '!' line says where things are and what state they are in. To "
        "tell me that {clause}, say it without '!'."
    ),
    # explanations (explaining.py): why a subtask was done
    "why_nothing": "I have not done anything yet.",
    "why_told": "You told me to.",
    "why_seeing": "To see whether {what}.",
    "why_procedure": "Because you told me to when you taught me to {task}.",
    "why_procedure_if": (
        "Because {condition}, and when you taught me to {task}, you told me to {step} then."
    ),
    "why_procedure_else": (
        "Because {condition}, and when you taught me to {task}, you told me to {step} otherwise."
    ),
    "not_so": "it was not so that {clauses}",
    "why_step": "To {step}: {basis}, and {need}.",
    "why_goal": "Because {basis}.",
    "why_toward": "Because {basis}, and it was a step on the way there.",
    "why_enables": "To make it possible to {step}, as you told me to.",
    "why_enables_told": "To {step}, as you told me to: {need}.",
    "why_enables_taught": "To {step}, as you told me to when you taught me to {task}: {need}.",
    "why_rule": "The rule I learned for {task} says to do that when {conditions}.",
    "why_rule_always": "The rule I learned for {task} says to do that.",
    "why_plan": "My plan, found with my models, was to {steps}.",
    "why_within": "I was {doing} to {task}.",
    "goal_basis": "the goal of {task} is that {goal}",
    "goal_basis_since": "the goal of {task}, since {condition}, is that {goal}",
    "goal_basis_one": "one goal of {task} is that {goal}",
    "did_not": "As far as I remember, I did not {phrase}.",
    # why a subtask was not done (why_not.py)
    "why_not_did": "But I did {phrase}.",
    "why_not_already": "Because {state}.",
    "why_not_already_now": "{state}.",
    "why_not_cannot": "Because I can't: {need} to {step}, and {fact}.",
    "why_not_condition": (
        "Because you taught me to {phrase} only if {condition}, and it was not so."
    ),
    "why_not_stopped": "Because I did not get to that step of {task}.",
    "why_not_procedure": "Because you did not tell me to when you taught me to {task}.",
    "why_not_untold": "Because you have not told me to.",
    "why_not_needed": "Because I did not need to: {basis}, and {doing} does nothing for that.",
    "why_not_other": "Because I did not need to: {basis}, and I got there by {steps}.",
    "why_not_asked": "You have not asked me to {phrase}.",
    # what the agent would do (rehearsal.py)
    "would": "To {phrase}, I would {steps}.",
    "would_by_policy": ", by the rules I learned for {task}",
    "would_by_search": ", by a plan I would find with my models",
    "would_by_procedure": ", as you taught me",
    "would_by_told": "",
    "would_nothing": "I would do nothing: the goal of {task} holds already.",
    "would_untaught": (
        "You have not taught me what to do to {phrase} in this case: I would ask you."
    ),
    "would_ask": "I would not know how to {phrase} from here: I would ask you what to do.",
    "would_then_stuck": "Then I would not know what to do next, so I would ask you.",
    "would_then_untaught": "Then I would meet a case you have not taught me, so I would ask you.",
    "would_then_asking": "What I would do next depends on the answer.",
    "would_then_failed": "But my models say I could not do that last step, so I would ask you.",
    # descriptions of learned tasks (describing.py)
    "describe_goal": "To {head}, I make sure that {goal}",
    "describe_keep": "To {head}, I keep it so that {goal}, and make it so again each time it "
    "is not",
    "describe_first": "; first I {steps}",
    "describe_untaught": "I know of {head}, but I was not taught how to do it.",
    "describe_steps": "To {head}, I {steps}.",
    "describe_graph": "To {head}: {parts}.",
    "describe_found": "I find {things} myself: you do not name it when you tell me to {head}.",
    "describe_found_all": (
        "I find {things} myself: you do not name them when you tell me to {head}."
    ),
    "describe_pre": "I can start only when {conditions}.",
    "describe_pre_unknown": (
        "I don't know all it needs before I start: my models can't explain every step of it."
    ),
    "describe_rules": "I learned when to take each step: {rules}.",
    "describe_rules_for": "I learned when to take each step.",
    "describe_rules_of": "{node}: {rules}.",
    "describe_for": "for the goal that {goal}",
    "describe_to": "to {step}",
    "describe_rule": "I {step} when {conditions}",
    "describe_rule_always": "I {step}",
    "describe_procedure": "It has no goal: these are the steps you taught me, in order.",
    "describe_loop": "{loop}, {body}",
    "describe_if": "{condition}, ",
    "describe_when": "if {condition}",
    "describe_unless": "unless {condition}",
    "describe_once": "once {condition}",
    "describe_otherwise": "; otherwise {then}",
    "describe_nothing": "I do nothing",
    "describe_only": "the only goal is that {goal}",
    "describe_make": "I make sure that {goal}",
    "describe_times": "{times} times",
    "describe_every": "for everything that is {condition}",
    "describe_each": "for each thing such that {condition}",
    "describe_until": "until {condition}",
    "describe_while": "while {condition}",
    # -- corrections and edits (correcting.py, editing.py) ----------------------------------
    "undone": 'Ok, I have taken back "{said}".',
    "undone_world": 'Ok, I have taken back "{said}" and put things back as they were.',
    "undo_cannot": 'I have taken back "{said}", but I can\'t put things back as they were: '
    "nothing I can do makes it so again that {what}.",
    "not_put_back": "My last step did not move {what}, so I don't know where to put it back. "
    "Say where it goes, as in 'Put it on the table.', or 'No.' to take back my last step.",
    "meant_no_step": "I can only put something in the place of what a step named, and there "
    "is no step to take back. Say the step as you mean it, as in 'Pick up the soda.'",
    "meant_not_named": "My last step did not name {what}, so I don't know what to change. "
    "Say the step again as you mean it, as in 'No, pick up the soda.'",
    "go_see": "I don't know yet whether {what}: I go and see.",
    "not_seen_so": "I have looked, and I have not seen whether {what}, so I go on as if it "
    "were not so.",
    "undo_nothing": "There is nothing to take back: I have done no step since you began "
    "teaching me. Say a step, or 'Stop.' to give up the task.",
    "undo_nothing_yet": "There is nothing to take back: I have done no step that I can undo. "
    "Tell me what to do.",
    "which_meant": "Which one did you mean instead of {old}: {options}?",
    "undo_over": "That was part of a task I have finished and learned ({task}), so there is "
    "no step to take back. To change it, say for example 'Forget the last step of {name}.' or "
    "'Let me teach you again how to {verb}.'",
    "edit_confirm": "Now {now}. Is that right?",
    "edit_now": "{task} is: {steps}",
    "edit_goal_step": "make sure that {goal}",
    "edit_no_steps": "nothing at all",
    "edit_kept": "Ok, {task} stays as it was.",
    "edit_done": "Ok, that is how I will do {task} from now on.",
    "edit_done_unsaved": "Ok, that is how I will do {task} while I run; my memory file could "
    "not keep it.",
    "edit_unknown": "I don't know a task I could call {task}. Say 'What can you do?' to hear "
    "the tasks I know.",
    "edit_busy": "I am doing that task now: say 'Stop.' first, then change it.",
    "edit_structured": "{task} has branches or loops, so I can't change its steps one by "
    "one. Say 'Let me teach you again how to ...' to teach it anew.",
    "edit_which": "{question} Say the step with a name I can't mistake.",
    "edit_unknown_step": "I don't know how to {verb}, so it can't be a step yet: teach it to "
    "me first.",
    "edit_no_step": "I can't find that step. As I know it, {now}.",
    "undo_no_change": "I have made no change to {task} that I could undo.",
    "undo_gone": "I no longer know how to {task}",
    "change_edit": "an edit of {task}",
    "change_reteach": "teaching me {task} anew",
    "change_goal": "a new goal for {task}",
    "clock_says": "the clock says {time}",
    "time_passed": "{time} have passed",
    "regoal_case": "Ok: this time, to {task}, the goal is that {goal}. I will learn it for "
    "this case.",
    "regoal_unrelated": "That goal does not say what becomes of {what}, so it can't be the "
    "goal of the task from now on. Say it of {what}, or say 'Stop, the goal is ...' for "
    "this time only.",
    "regoal_always": "Ok: to {task}, the goal is now that {goal}, and so from now on.",
    "change_forget": "forgetting how to {task}",
    "change_undone": 'Ok, I have undone "{said}", a change {who} made. Now {now}.',
    "change_undone_unsaved": 'I have undone "{said}", a change {who} made, while I run; '
    "my memory file could not keep it. Now {now}.",
    "reteach_unknown": "I don't know how to {task} yet, so just teach me: give me the task, "
    "with what it is done to.",
    "reteach_ready": "Ok, teach me how to {task} as if I had never learned it: give me the "
    "task, with what it is done to. What I know now stays until you are done; 'Stop.' keeps it.",
    "reteach_now": "Ok, teach me how to {task} as if I had never learned it; what I know now "
    "stays until you are done, and 'Stop.' keeps it.",
    "bad_text": "Your message holds a character that is not valid text (shown as \ufffd), so I "
    "ignored it. Please type it again.",
}


TEMPLATES.update(REPLIES)


def say(key: str, **values: object) -> str:
    return TEMPLATES[key].format(**values)


@cache
def english() -> inflect.engine:
    """The one inflect engine (articles, plurals). It is imported here, on first use, so
    that starting the agent does not pay for the import unless a message needs it."""
    import inflect

    return inflect.engine()


def indefinite(words: Sequence[str]) -> str:
    """The words with their indefinite article, by how they sound: "a unicorn", "a user",
    "an apple", "an hour"."""
    return english().a(" ".join(words))


def alternatives(options: Sequence[str], joiner: str = "or") -> str:
    """ "a, b or c" (or with another joining word: "a, b and c")."""
    if len(options) <= 1:
        return "".join(options)
    return ", ".join(options[:-1]) + f" {joiner} " + options[-1]


def kept(kept: Kept, phrase: str, read_only: bool, error: str | None) -> tuple[str, str] | None:
    """What to tell the instructor (kind and text) when a lesson is not (yet) in the memory
    file; None when it is."""
    if kept is Kept.WAITING:
        return "message", say("memory_busy", phrase=phrase)
    if kept is Kept.UNSAVED and read_only:
        return "message", say("memory_read_only", phrase=phrase)
    if kept is Kept.UNSAVED:
        return "error", say("memory_failed", phrase=phrase, error=error or "the write failed")
    return None
