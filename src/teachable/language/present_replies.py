"""The agent's answers about the present (explaining/present.py: what it holds, what is
here, what it is learning and what comes next) and about what became of a thing
(recounting.py): templates that messages.py takes in with its own."""

from __future__ import annotations

PRESENT = {
    "hand_empty": "Yes, my {hand} {are} empty: I am holding nothing.",
    "holding_nothing": "I am holding nothing.",
    "hand_full": "No: I am holding {things}.",
    "holding_none": "No, I am holding nothing.",
    "holding_yes": "Yes: I am holding {things}.",
    "holding_nothing_of": "{who} {verb} holding nothing, as far as I can see.",
    "holding_unseen": "I don't know what {who} is holding: I can't see {it} from here.",
    "holding_of": "{who} {verb} holding {things}.",
    "holding_other": "{who} {verb} not holding {kind}: {who} {verb} holding {things}.",
    "none_of": "I see no {kind} {where}.",
    "here_not_kind": "Where I stand is not {kind}.",
    "here_unknown": "I don't know where I am.",
    "here_self": "I am in {place}.",
    "here_not_place": "No: I am in {place}, not in {what}.",
    "here_yes": "Yes. {where}",
    "here_no": "Not that I can see. {where}",
    "learning": "I am learning to {tasks}.",
    "learning_none": "I am not learning a task right now. To teach me one, tell me to do it, "
    "as in '{task}'",
    "waiting_answer": "I am waiting for your answer to my question.",
    "next_waiting": "That is up to you: {doing}",
    "next_nothing": "Nothing: I am ready for a new task. Give me one, as in '{task}'",
    "happened": "What I did with {thing}, first to last: {done}. {where}",
    "happened_nothing": "I have done nothing with {thing} in this session. {where}",
    "did_earlier": "The thing I did before that was to {done}.",
    "did_first_was": "The first thing I did in this session was to {done}.",
    "did_first": "Nothing: the first thing I did in this session was to {done}.",
}
