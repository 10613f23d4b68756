// The reason of an action, on demand: a "Why?" button beside each action of the transcript
// shows (and hides again) the agent's own answer to "Why?" for that action, which the server
// sends with the event. The text goes in through textContent, as every text does (dom.js),
// and only when it is asked for.

import { html } from "./dom.js";

/** Give an action's line its "Why?" button, when the event carries a reason. */
export function addReason(line, event) {
  if (event.type !== "action" || !event.reason) return;
  const button = html("button", { type: "button", class: "why", "aria-expanded": "false" }, "Why?");
  let shown = null;
  button.addEventListener("click", () => {
    if (shown === null) {
      shown = html("span", { class: "reason", role: "note" }, event.reason);
      line.appendChild(shown);
    } else {
      shown.hidden = !shown.hidden;
    }
    button.setAttribute("aria-expanded", String(!shown.hidden));
  });
  line.appendChild(button);
}
