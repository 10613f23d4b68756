"""The agent's replies to friendly words and its answers about the session (what it did,
where it has been, what it learned and remembers, what it knows of things): templates that
messages.py takes in with its own, kept here so that each file stays one a reader holds in
mind."""

from __future__ import annotations

from teachable.language.present_replies import PRESENT

REPLIES = {
    # friendly words (english.toml's [social]): a short reply, and nothing changes
    "social_thanks": "You're welcome.",
    "social_apology": "No problem.",
    "social_farewell": "Goodbye!",
    "social_wellbeing": "I am fine, thank you! Tell me what to do, as in '{command}'",
    "social_greeting": "Hello! Tell me what to do, as in '{command}', or ask me 'What can you do?'",
    "social_praise": "Thank you!",
    "social_acknowledgement": "Ok.",
    "social_pause": "Take your time.",
    "social_attention": "Sure. Tell me what to do, as in '{command}'",
    # what it did, where it has been, what it learned and remembers (recounting.py)
    "did_yes": "Yes, I did {phrase}.",
    "did_these": "What I have done so far, first to last: {done}.",
    "did_before": "Before those I did {count} more.",
    "did_last": "The last thing I did was to {done}.",
    "did_by": "{task} (by these steps: {steps})",
    "text_held": "{name} is '{value}': words I remember, not a thing in the world.",
    "been_nowhere": "I don't know where I have been.",
    "been_yes": "Yes, I have been in {place}.",
    "been_not": "As far as I remember, I have not been in {place}.",
    "been_here": "I have been in {place} all along.",
    "been": "I have been in {places}; now I am in {place}.",
    "learned_nothing": "You have not taught me any task yet. To teach me one, tell me to do "
    "it, as in '{task}'",
    "held": "I remember {value} as the {name}.",
    "remember_nothing": "I don't remember anything yet besides what I see and the tasks you "
    "taught me.",
    "finished_yes": "Yes: I have no task at hand, and I am ready for a new one.",
    "finished_no": "No. {doing}",
    "nothing_is": "Nothing is {state}, as far as I can see.",
    "counted": "I know of {count} {kinds}: {things}.",
    "counted_none": "I don't know of any {kinds}.",
    "known_is": "{thing} is {kind}{properties}.",
    "known_self": "I am a robot: you can teach me new tasks by telling me what to do.",
}
REPLIES.update(PRESENT)  # about the present and what became of things (present_replies.py)
