// The page: the chat over one websocket to the server's single agent, the map, and the
// learned tasks. Every open page sees the same transcript: on (re)connecting the server sends
// the transcript so far and the state, then each event and state as they are published.

import { clear, html } from "./dom.js";
import { drawMap } from "./map.js";
import { drawTCN } from "./tcn.js";
import { addReason } from "./why.js";

const $ = (id) => document.getElementById(id);

/** The task named in the address (`#task=NAME`), or null; a malformed one is ignored. */
function taskInAddress() {
  const found = location.hash.match(/^#task=(.+)$/);
  if (!found) return null;
  try {
    return decodeURIComponent(found[1]) || null;
  } catch {
    return null; // e.g. #task=%E0%A4%A: "URI malformed"
  }
}

const page = {
  socket: null,
  state: null,
  tasks: [],
  view: "truth",
  selected: taskInAddress(),
  busy: false, // sent an utterance, and no state has come since
  retry: 500,
};

// -- the chat ---------------------------------------------------------------------------------

const WHO = { instructor: "You", question: "Robot asks", message: "Robot", action: "Robot does", error: "Problem", world: "World" };

function addEvent(event, index) {
  const log = $("transcript");
  const line = html("div", {
    class: `event event-${event.type}`,
    "data-type": event.type,
    "data-index": index,
    "data-action": event.type === "action" ? event.name : null,
  });
  line.appendChild(html("span", { class: "who" }, WHO[event.type] || event.type));
  line.appendChild(html("span", { class: "text" }, event.text));
  addReason(line, event);
  const stick = log.scrollHeight - log.scrollTop - log.clientHeight < 40;
  log.appendChild(line);
  if (stick) log.scrollTop = log.scrollHeight;
}

function showTranscript(events) {
  clear($("transcript"));
  events.forEach((e, i) => addEvent(e, i));
  $("transcript").scrollTop = $("transcript").scrollHeight;
}

function notice(text) {
  const line = html("div", { class: "event event-notice", "data-type": "notice" });
  line.appendChild(html("span", { class: "who" }, "Page"));
  line.appendChild(html("span", { class: "text" }, text));
  $("transcript").appendChild(line);
  $("transcript").scrollTop = $("transcript").scrollHeight;
}

function send(text) {
  if (!page.socket || page.socket.readyState !== WebSocket.OPEN) {
    notice("Not connected to the robot; your message was not sent. Reconnecting…");
    return false;
  }
  page.socket.send(JSON.stringify({ text }));
  busy(true);
  return true;
}

function busy(on) {
  page.busy = on;
  $("send").setAttribute("aria-busy", String(on));
  document.body.classList.toggle("busy", on);
}

$("say").addEventListener("submit", (ev) => {
  ev.preventDefault();
  const input = $("instruction");
  const text = input.value;
  if (!text.trim()) return;
  if (send(text)) input.value = "";
  input.focus();
});

function showExamples(examples) {
  const box = $("examples");
  if (box.dataset.shown === examples.join("\n")) return;
  box.dataset.shown = examples.join("\n");
  clear(box);
  box.appendChild(html("span", {}, "Try:"));
  for (const text of examples) {
    const button = html("button", { type: "button", class: "example" }, text);
    button.addEventListener("click", () => {
      $("instruction").value = text;
      $("instruction").focus();
    });
    box.appendChild(button);
  }
  $("instruction").placeholder = examples[0] || "";
}

// -- the map ----------------------------------------------------------------------------------

for (const radio of document.querySelectorAll('input[name="view"]')) {
  radio.addEventListener("change", () => {
    page.view = radio.value;
    showState();
  });
}

function showState() {
  const s = page.state;
  if (!s) return;
  $("world").textContent = s.description ? `${s.world} world: ${s.description}` : `${s.world} world`;
  showExamples(s.examples);
  drawMap($("map"), s, page.view);
  const scene = s[page.view];
  const label = (id) => {
    if (id === null) return "nothing";
    const e = s.entities.find((x) => x.id === id);
    return e ? e.label : id;
  };
  const dl = $("robot");
  clear(dl);
  const rows = [
    ["Room", label(scene.robot_room)],
    ["Holding", label(scene.grabbed)],
    ["Near", scene.near === null ? "nothing in particular" : label(scene.near)],
    ["Pose", `x ${s.pose.x.toFixed(1)}, y ${s.pose.y.toFixed(1)}, heading ${s.pose.heading.toFixed(0)}°`],
    ["Path", s.trail.map(label).join(" → ")],
    ["Clock", s.clock],
  ];
  const standing = { keep: "Keeping", world: "Waiting for", interrupted: "Set aside", trigger: "Watching for" };
  for (const item of s.standing) rows.push([standing[item.kind], item.text]);
  for (const [k, v] of rows) {
    dl.appendChild(html("dt", {}, k));
    dl.appendChild(html("dd", { "data-field": k.toLowerCase() }, v));
  }
  $("unplaced").textContent = scene.unplaced.length
    ? `${page.view === "beliefs" ? "The robot does not know where these are" : "In no room"}: ${scene.unplaced.map(label).join(", ")}.`
    : "";
}

// -- the learned tasks ------------------------------------------------------------------------

function showTasks(tasks) {
  const before = new Set(page.tasks.map((t) => t.name));
  page.tasks = tasks;
  const fresh = tasks.find((t) => !before.has(t.name));
  if (fresh && before.size > 0) remember(fresh.name); // just learned: show it
  if (page.selected === null && tasks.length) page.selected = tasks[0].name;
  const list = $("task-list");
  clear(list);
  const names = [...new Set(tasks.map((t) => t.name))];
  for (const name of names) {
    const mine = tasks.filter((t) => t.name === name);
    const item = html("li");
    const button = html("button", {
      type: "button",
      class: "task-button",
      "data-task": name,
      "aria-pressed": String(name === page.selected),
    });
    button.appendChild(html("span", { class: "task-head" }, mine.map((t) => t.head).join(" · ")));
    button.appendChild(html("span", { class: `task-kind kind-${mine[0].kind}` }, mine[0].kind));
    button.addEventListener("click", () => select(name));
    item.appendChild(button);
    list.appendChild(item);
  }
  $("no-tasks").hidden = tasks.length > 0;
  if (page.selected !== null && names.includes(page.selected)) showTask(page.selected);
  else $("task").hidden = true;
}

/** Make `name` the selected task, in the address too, so that a reload shows it again. */
function remember(name) {
  page.selected = name;
  history.replaceState(null, "", `#task=${encodeURIComponent(name)}`);
}

function select(name) {
  remember(name);
  for (const b of document.querySelectorAll(".task-button")) {
    b.setAttribute("aria-pressed", String(b.dataset.task === name));
  }
  showTask(name);
}

const RULE_KINDS = {
  goal: "goal",
  preconditions: "when",
  policy: "policy",
  proposal: "propose",
  none: "",
};

let asked = 0;
async function showTask(name) {
  const mine = ++asked;
  const response = await fetch(`/api/tasks/${encodeURIComponent(name)}`);
  if (mine !== asked) return; // a later choice has been made meanwhile
  if (!response.ok) {
    $("task").hidden = true;
    return;
  }
  const details = await response.json();
  const task = details.tasks[0];
  const article = $("task");
  article.hidden = false;
  article.dataset.task = name;
  $("task-title").textContent = details.tasks.map((t) => t.summary.head).join(" · ");
  const kind = { goal: "a goal-based task", procedural: "a procedural task", blended: "a blended task" };
  $("task-kind").textContent = `${kind[task.summary.kind]} · ${task.summary.subgoals} subgoal(s)`;
  drawTCN($("tcn"), task.graph);
  const rules = $("rules");
  clear(rules);
  const r = task.rules;
  const add = (kind, text) => {
    const item = html("li", { class: `rule rule-${kind}`, "data-rule": kind });
    item.appendChild(html("span", { class: "rule-kind" }, RULE_KINDS[kind]));
    item.appendChild(html("span", { class: "rule-text" }, text));
    rules.appendChild(item);
  };
  if (r.goal) add("goal", r.goal);
  if (r.preconditions) add("preconditions", r.preconditions);
  r.policy.forEach((t) => add("policy", t));
  r.proposals.forEach((t) => add("proposal", t));
  if (!rules.children.length) add("none", "No rules learned.");
  $("task-text").textContent = details.tasks.map((t) => t.text).join("\n\n");
}

// -- the connection ---------------------------------------------------------------------------

function status(state, text) {
  $("connection").dataset.state = state;
  $("connection").textContent = text;
}

function connect() {
  const url = `${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/ws`;
  const socket = new WebSocket(url);
  page.socket = socket;
  socket.addEventListener("open", () => {
    status("open", "connected");
    page.retry = 500;
  });
  socket.addEventListener("message", (ev) => {
    let m;
    try {
      m = JSON.parse(ev.data);
    } catch {
      return;
    }
    if (m.type === "transcript") showTranscript(m.events);
    else if (m.type === "event") addEvent(m.event, m.index);
    else if (m.type === "error") {
      busy(false);
      notice(m.error);
    } else if (m.type === "state") {
      busy(false);
      page.state = m.state;
      showState();
      showTasks(m.tasks);
    }
  });
  socket.addEventListener("close", () => {
    if (page.socket !== socket) return;
    status("closed", "disconnected — reconnecting…");
    busy(false);
    setTimeout(connect, page.retry);
    page.retry = Math.min(page.retry * 2, 8000);
  });
}

connect();
