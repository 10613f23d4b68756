// A learned task's Task Concept Network drawn as in Figures 3 and 4 of the paper: the task,
// its argument slots as squares, the subgoals in order (a procedural subgoal links to the
// subtask it performs) and the subtasks, other concepts, as dashed boxes. Slot names in the
// labels take their slot's colour. A goal graph with conditions or loops has its edges
// labelled: "if closed(fridge)" and "2 times" (blue), "else" (orange, dashed), "again" (violet,
// back to a loop's head), and an "end" node. The graph comes ready-made from
// GET /api/tasks/{name}.

import { clear, svg, textWidth } from "./dom.js";

let FONT = "12px monospace"; // as the style sheet sets it, read when drawing
let NOTE_FONT = "11px sans-serif";
const M = 14; // margin
const BOX_H = 26;
const SLOT = 40; // the side of a slot's square
const ROW_GAP = 34;
const STACK_GAP = 14;
const COLUMN_GAP = 64;
const INDENT = 30;
const EDGE_GAP = 36; // between subgoals, when their edges carry labels
const LANE = 12; // between the lanes of the edges that jump

/** Draw `graph` (a TaskGraph) into the <svg> `root`. */
export function drawTCN(root, graph) {
  clear(root);
  const style = getComputedStyle(root);
  FONT = `12px ${style.getPropertyValue("--mono") || "monospace"}`;
  NOTE_FONT = `11px ${style.fontFamily || "sans-serif"}`;
  const colour = new Map(graph.slots.map((s, i) => [s.var, `slot-c${i % 6}`]));
  const nodes = svg("g", { class: "nodes" });
  const edges = svg("g", { class: "edges" });
  root.appendChild(defs());
  root.appendChild(edges);
  root.appendChild(nodes);
  const edge = (kind, d) => {
    edges.appendChild(svg("path", { d, class: `edge edge-${kind}`, "data-edge": kind, "marker-end": "url(#tcn-arrow)" }));
  };

  // the task
  const taskW = width(graph.task) + 24;
  const task = { x: M, y: M, w: taskW, h: BOX_H + 4 };
  const g = svg("g", { class: "node node-task", "data-node": "task" });
  g.appendChild(svg("rect", { x: task.x, y: task.y, width: task.w, height: task.h, rx: 15 }));
  g.appendChild(label(graph.task, task.x + 12, task.y + 19, colour));
  nodes.appendChild(g);

  // the slots, a row of squares under the task
  let x = M + INDENT;
  const slotY = task.y + task.h + ROW_GAP;
  let right = task.x + task.w;
  for (const s of graph.slots) {
    const noteW = width(s.note, NOTE_FONT);
    const col = Math.max(SLOT, noteW) + 16;
    const sx = x + (col - SLOT) / 2;
    const n = svg("g", {
      class: `node node-slot ${colour.get(s.var)}${s.explicit ? " explicit" : " implicit"}`,
      "data-node": "slot",
      "data-slot": s.var,
      "data-explicit": String(s.explicit),
    });
    n.appendChild(svg("title", {}, `${s.var}: ${s.explicit ? "explicit" : "implicit"}, ${s.note}`));
    n.appendChild(svg("rect", { x: sx, y: slotY, width: SLOT, height: SLOT }));
    n.appendChild(svg("text", { x: sx + SLOT / 2, y: slotY + SLOT / 2 + 4, "text-anchor": "middle", class: "slot-name" }, s.var));
    n.appendChild(svg("text", { x: sx + SLOT / 2, y: slotY + SLOT + 14, "text-anchor": "middle", class: "slot-note" }, s.note));
    nodes.appendChild(n);
    edge("slot", `M${task.x + task.w / 2},${task.y + task.h} L${sx + SLOT / 2},${slotY}`);
    x += col;
    right = Math.max(right, x);
  }

  // the subgoals, in order, down the left column, with the edges of the goal graph: the
  // next edge to the node below straight down, any other (a jump, "else", a loop's "again")
  // through a lane on the left; each labelled under the node it leaves
  const top = slotY + SLOT + 18 + ROW_GAP;
  const gap = graph.structured ? EDGE_GAP : STACK_GAP;
  const plan = planEdges(graph);
  const colX = M + INDENT + plan.lanes * LANE;
  const subgoalBoxes = [];
  const boxOf = new Map();
  const indexOf = new Map(graph.subgoals.map((sg) => [sg.id, sg.index]));
  let y = top;
  for (const sg of graph.subgoals) {
    let text = sg.procedural ? "perform" : sg.label;
    if (sg.serves !== null && indexOf.has(sg.serves)) text += ` (for ${indexOf.get(sg.serves)})`;
    const w = width(text) + 44;
    const box = { x: colX, y, w, h: BOX_H };
    subgoalBoxes.push(box);
    boxOf.set(sg.id, box);
    const n = svg("g", {
      class: `node node-subgoal kind-${sg.kind}${sg.procedural ? " procedural" : ""}`,
      "data-node": "subgoal",
      "data-index": sg.index,
      "data-id": sg.id,
      "data-kind": sg.kind,
      "data-procedural": String(sg.procedural),
      "data-label": sg.label,
      "data-condition": sg.condition,
    });
    n.appendChild(svg("title", {}, `subgoal ${sg.index}: ${sg.text}`));
    n.appendChild(svg("rect", { x: box.x, y: box.y, width: box.w, height: box.h, rx: sg.kind === "loop" ? 13 : 6 }));
    n.appendChild(svg("circle", { cx: box.x + 14, cy: box.y + box.h / 2, r: 9, class: "index" }));
    n.appendChild(svg("text", { x: box.x + 14, y: box.y + box.h / 2 + 4, "text-anchor": "middle", class: "index-text" }, sg.index));
    n.appendChild(label(text, box.x + 30, box.y + 17, colour));
    nodes.appendChild(n);
    y += BOX_H + gap;
  }
  let leftW = Math.max(140, ...subgoalBoxes.map((b) => b.w));
  if (subgoalBoxes.length && graph.structured) {
    const end = { x: colX, y, w: width("end") + 24, h: BOX_H - 6 };
    boxOf.set("end", end);
    const n = svg("g", { class: "node node-end", "data-node": "end" });
    n.appendChild(svg("title", {}, "the task is over"));
    n.appendChild(svg("rect", { x: end.x, y: end.y, width: end.w, height: end.h, rx: end.h / 2 }));
    n.appendChild(svg("text", { x: end.x + end.w / 2, y: end.y + end.h / 2 + 4, "text-anchor": "middle" }, "end"));
    nodes.appendChild(n);
    y += end.h + gap;
  }
  if (subgoalBoxes.length) {
    const first = subgoalBoxes[0];
    edge("goal", `M${M + 10},${task.y + task.h} L${M + 10},${first.y + first.h / 2} L${first.x},${first.y + first.h / 2}`);
    graph.subgoals.forEach((sg, i) => {
      const a = subgoalBoxes[i];
      let port = a.x + 14;
      for (const e of plan.edges[i]) {
        const b = boxOf.get(e.to);
        if (!b) continue; // "end" in a list of subgoals: the task is over after the last
        const bottom = a.y + a.h;
        let d;
        if (e.lane === null) {
          d = `M${port},${bottom} L${port},${b.y}`;
        } else {
          const laneX = colX - 10 - e.lane * LANE;
          const drop = bottom + gap - 9;
          const ty = b.y + b.h - 7;
          d = `M${port},${bottom} L${port},${drop} L${laneX},${drop} L${laneX},${ty} L${b.x},${ty}`;
        }
        const kind = e.kind + (e.back ? " edge-back" : "");
        edges.appendChild(svg("path", {
          d,
          class: `edge edge-${kind}`,
          "data-edge": e.kind,
          "data-from": sg.id,
          "data-to": e.to,
          "data-back": String(e.back),
          "data-label": e.label || null,
          "marker-end": `url(#${arrow(e)})`,
        }));
        if (e.label) {
          const t = svg("text", {
            x: port + 5,
            y: bottom + 13,
            class: `edge-label edge-label-${e.kind}${e.back ? " edge-label-back" : ""}`,
            "data-edge-label": e.kind,
            "data-from": sg.id,
            "data-to": e.to,
          }, e.label);
          edges.appendChild(t);
          port += 5 + width(e.label, NOTE_FONT) + 14;
        } else {
          port += 14;
        }
        leftW = Math.max(leftW, port - a.x);
      }
    });
  } else {
    nodes.appendChild(svg("text", { x: colX, y: top + 16, class: "empty-note" }, graph.goal ? `goal: ${graph.goal}` : "no subgoals yet"));
  }
  const title = graph.structured ? "goal: the goal graph" : "goal: the subgoals, in order";
  edges.appendChild(svg("text", { x: colX, y: top - 10, class: "column-title" }, title));
  if (graph.structured) leftW = Math.max(leftW, width(title, NOTE_FONT) + 8);

  // the subtasks, in the right column, each beside the first subgoal that performs it
  const subX = colX + leftW + COLUMN_GAP;
  const rows = new Map();
  graph.subgoals.forEach((sg, i) => {
    if (sg.subtask !== null && !rows.has(sg.subtask)) rows.set(sg.subtask, subgoalBoxes[i].y);
  });
  let free = top;
  for (const yy of rows.values()) free = Math.max(free, yy + BOX_H + STACK_GAP);
  const subBoxes = graph.subtasks.map((st, i) => {
    let yy = rows.get(i);
    if (yy === undefined) {
      yy = free;
      free += BOX_H + STACK_GAP;
    }
    return { x: subX, y: yy, w: width(st.label) + 20, h: BOX_H };
  });
  // keep the stacked subtasks apart where two were aligned to the same row
  [...subBoxes].sort((a, b) => a.y - b.y).forEach((b, i, all) => {
    if (i && b.y < all[i - 1].y + BOX_H + STACK_GAP) b.y = all[i - 1].y + BOX_H + STACK_GAP;
  });
  graph.subtasks.forEach((st, i) => {
    const box = subBoxes[i];
    const n = svg("g", {
      class: `node node-subtask${st.learned ? " learned" : ""}`,
      "data-node": "subtask",
      "data-label": st.label,
    });
    n.appendChild(svg("title", {}, `subtask ${st.label}${st.learned ? " (a learned task)" : " (a primitive)"}`));
    n.appendChild(svg("rect", { x: box.x, y: box.y, width: box.w, height: box.h, rx: 3 }));
    n.appendChild(label(st.label, box.x + 10, box.y + 17, colour));
    nodes.appendChild(n);
    right = Math.max(right, box.x + box.w);
  });
  if (subBoxes.length) {
    edges.appendChild(svg("text", { x: subX, y: top - 10, class: "column-title" }, "subtasks"));
    const bus = subX - 18;
    const ty = task.y + task.h / 2;
    const last = Math.max(...subBoxes.map((b) => b.y + b.h / 2));
    edges.appendChild(svg("path", { d: `M${task.x + task.w},${ty} L${bus},${ty} L${bus},${last}`, class: "edge edge-bus" }));
    for (const b of subBoxes) edge("subtask", `M${bus},${b.y + b.h / 2} L${b.x},${b.y + b.h / 2}`);
  }
  graph.subgoals.forEach((sg, i) => {
    if (sg.subtask === null) return;
    const a = subgoalBoxes[i];
    const b = subBoxes[sg.subtask];
    edge("perform", `M${a.x + a.w},${a.y + a.h / 2} L${b.x - 22},${b.y + b.h / 2} L${b.x},${b.y + b.h / 2}`);
  });

  const bottom = Math.max(slotY + SLOT + 20, y, free, ...subBoxes.map((b) => b.y + b.h)) + M;
  root.setAttribute("viewBox", `0 0 ${Math.ceil(right + M)} ${Math.ceil(bottom)}`);
  root.setAttribute("width", Math.ceil(right + M));
  root.setAttribute("height", Math.ceil(bottom));
}

/** Each subgoal's edges in the order they leave it (the one straight down first), and a
 * lane on the left for each edge that does not go to the node below: nearer edges nearer. */
function planEdges(graph) {
  const at = new Map(graph.subgoals.map((sg, i) => [sg.id, i]));
  const count = graph.subgoals.length;
  const jumps = [];
  const edges = graph.subgoals.map((sg, i) => {
    const out = [sg.next, sg.otherwise].filter((e) => e !== null).map((e) => ({ ...e, lane: null }));
    const target = (e) => (e.to === "end" ? count : at.get(e.to));
    const straight = out.findIndex((e) => target(e) === i + 1);
    if (straight > 0) out.unshift(...out.splice(straight, 1));
    out.forEach((e, k) => {
      if (k === 0 && straight !== -1) return;
      if (!graph.structured) return;
      const to = target(e);
      jumps.push({ e, span: Math.abs((to ?? count) - i) });
    });
    return out;
  });
  jumps.sort((a, b) => a.span - b.span);
  jumps.forEach((j, k) => { j.e.lane = k; });
  return { edges, lanes: jumps.length };
}

/** The arrow head of an edge's kind. */
function arrow(e) {
  if (e.back) return "tcn-arrow-back";
  return e.kind === "next" ? "tcn-arrow" : `tcn-arrow-${e.kind}`;
}

function width(text, font = FONT) {
  return textWidth(text, font);
}

/** A label whose slot names (arg1, arg2, ...) take their slot's colour. */
function label(text, x, y, colour) {
  const t = svg("text", { x, y, class: "label" });
  for (const part of String(text).split(/\b(arg\d+)\b/)) {
    if (!part) continue;
    t.appendChild(svg("tspan", { class: colour.get(part) || null }, part));
  }
  return t;
}

function defs() {
  const d = svg("defs");
  for (const [id, kind] of [["tcn-arrow", ""], ["tcn-arrow-condition", " condition"], ["tcn-arrow-else", " else"], ["tcn-arrow-back", " back"]]) {
    const m = svg("marker", {
      id, viewBox: "0 0 10 10", refX: 9, refY: 5, markerWidth: 6, markerHeight: 6, orient: "auto-start-reverse",
    });
    m.appendChild(svg("path", { d: "M0,0 L10,5 L0,10 z", class: `arrow-head${kind}` }));
    d.appendChild(m);
  }
  return d;
}
