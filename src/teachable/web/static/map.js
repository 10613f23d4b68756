// The map: rooms at the world file's positions, the doors between them, the robot's path,
// and every object and person where the chosen view (the world's truth or the robot's
// beliefs) puts it. A thing in or on another is drawn inside it, so the soda in the garbage
// is an element with data-entity="soda" and data-inside="garbage" inside the garbage's.

import { clear, svg, textWidth } from "./dom.js";

// the fonts of the labels, as the style sheet sets them (measured before drawing)
let FONT = "13px sans-serif";
let BOLD = "600 13px sans-serif";
let ROOM_FONT = "600 14px sans-serif";
const LEAF_H = 24;
const LABEL_H = 20;
const PAD = 6;
const GAP = 6;
const ROOM_FLOW = 230; // the width items flow in before they wrap, inside a room
const MIN_ROOM_W = 130;
const MIN_ROOM_H = 64;
const ROOM_LABEL_H = 24;
const CORRIDOR = 40; // the least space between two rooms
const MARGIN = 12;

/** Draw the map of `state` (GET /api/state) as `view` ("truth" or "beliefs") sees it. */
export function drawMap(root, state, view) {
  const family = getComputedStyle(root).fontFamily || "sans-serif";
  FONT = `13px ${family}`;
  BOLD = `600 13px ${family}`;
  ROOM_FONT = `600 14px ${family}`;
  const scene = state[view];
  const entities = new Map(state.entities.map((e) => [e.id, e]));
  const openable = new Set([...scene.open, ...scene.closed]);
  const children = new Map();
  for (const p of scene.placements) {
    if (!children.has(p.parent)) children.set(p.parent, []);
    children.get(p.parent).push(p);
  }

  const thing = (id, placement) => {
    const entity = entities.get(id);
    const kind = id === "self" ? "robot" : entity ? entity.kind : "object";
    let label = id === "self" ? "robot" : entity ? entity.label : id;
    if (openable.has(id)) label += scene.closed.includes(id) ? " (closed)" : " (open)";
    const kids = (children.get(id) || []).map((p) => thing(p.entity, p));
    return { id, kind, label, entity, placement, children: kids };
  };

  const rooms = state.rooms.map((room) => {
    const items = (children.get(room.id) || [])
      .filter((p) => p.relation === "in")
      .map((p) => thing(p.entity, p));
    if (scene.robot_room === room.id) items.push(thing("self", null));
    return { room, items };
  });
  for (const r of rooms) measureRoom(r);
  const centers = layout(rooms);

  clear(root);
  const width = Math.max(...rooms.map((r) => centers.get(r.room.id).x + r.w / 2)) + MARGIN;
  const height = Math.max(...rooms.map((r) => centers.get(r.room.id).y + r.h / 2)) + MARGIN;
  root.setAttribute("viewBox", `0 0 ${Math.ceil(width)} ${Math.ceil(height)}`);
  root.setAttribute("width", Math.ceil(width)); // the natural size, shrunk to fit, never grown
  root.setAttribute("height", Math.ceil(height));
  root.setAttribute("data-view", view);
  root.appendChild(defs());

  const doors = svg("g", { class: "doors" });
  for (const [a, b] of state.connections) {
    const p = centers.get(a);
    const q = centers.get(b);
    if (!p || !q) continue;
    doors.appendChild(
      svg("line", { x1: p.x, y1: p.y, x2: q.x, y2: q.y, class: "door", "data-door": `${a} ${b}` }),
    );
  }
  root.appendChild(doors);

  const visits = new Map();
  for (const id of state.trail) visits.set(id, (visits.get(id) || 0) + 1);
  const layer = svg("g", { class: "rooms" });
  for (const r of rooms) {
    const c = centers.get(r.room.id);
    layer.appendChild(drawRoom(r, c, scene, visits.get(r.room.id) || 0));
  }
  root.appendChild(layer);
  const boxes = new Map(rooms.map((r) => [r.room.id, { ...centers.get(r.room.id), w: r.w, h: r.h }]));
  root.appendChild(drawTrail(state.trail, boxes));
}

// -- sizes ------------------------------------------------------------------------------------

function measure(node) {
  const font = node.kind === "robot" ? BOLD : FONT;
  const labelW = textWidth(node.label, font) + 2 * PAD + (node.kind === "person" ? 10 : 0);
  if (!node.children.length) {
    node.w = labelW;
    node.h = LEAF_H;
    return;
  }
  node.children.forEach(measure);
  const rowW = node.children.reduce((s, c) => s + c.w, 0) + GAP * (node.children.length - 1);
  node.w = Math.max(labelW, rowW + 2 * PAD);
  node.h = LABEL_H + Math.max(...node.children.map((c) => c.h)) + PAD;
}

function measureRoom(r) {
  r.items.forEach(measure);
  r.rows = flow(r.items, ROOM_FLOW);
  const rowsW = Math.max(0, ...r.rows.map((row) => row.w));
  r.w = Math.max(MIN_ROOM_W, textWidth(r.room.label, ROOM_FONT) + 4 * PAD, rowsW + 2 * PAD);
  r.h = Math.max(MIN_ROOM_H, ROOM_LABEL_H + r.rows.reduce((s, row) => s + row.h + GAP, 0) + PAD);
}

function flow(items, limit) {
  const rows = [];
  let row = null;
  for (const item of items) {
    if (!row || (row.items.length && row.w + GAP + item.w > limit)) {
      row = { items: [], w: 0, h: 0 };
      rows.push(row);
    }
    row.w += (row.items.length ? GAP : 0) + item.w;
    row.h = Math.max(row.h, item.h);
    row.items.push(item);
  }
  return rows;
}

/** Room centers in pixels: the world's coordinates (y up) scaled just enough that no two
 * rooms overlap and a corridor is left between neighbours; rooms without a position go in a
 * row below. */
function layout(rooms) {
  const placed = rooms.filter((r) => r.room.x !== null && r.room.y !== null);
  let scale = 1;
  for (const a of placed) {
    for (const b of placed) {
      const dx = Math.abs(a.room.x - b.room.x);
      const dy = Math.abs(a.room.y - b.room.y);
      if (a === b || (dx === 0 && dy === 0)) continue;
      const needX = dx ? ((a.w + b.w) / 2 + CORRIDOR) / dx : Infinity;
      const needY = dy ? ((a.h + b.h) / 2 + CORRIDOR) / dy : Infinity;
      scale = Math.max(scale, Math.min(needX, needY));
    }
  }
  const left = Math.min(...placed.map((r) => r.room.x * scale - r.w / 2));
  const top = Math.min(...placed.map((r) => -r.room.y * scale - r.h / 2));
  const centers = new Map();
  let bottom = 0;
  for (const r of placed) {
    const c = { x: r.room.x * scale - left + MARGIN, y: -r.room.y * scale - top + MARGIN };
    centers.set(r.room.id, c);
    bottom = Math.max(bottom, c.y + r.h / 2);
  }
  let x = MARGIN;
  for (const r of rooms.filter((r) => !centers.has(r.room.id))) {
    centers.set(r.room.id, { x: x + r.w / 2, y: bottom + CORRIDOR + r.h / 2 });
    x += r.w + CORRIDOR;
  }
  return centers;
}

// -- drawing ----------------------------------------------------------------------------------

function defs() {
  const d = svg("defs");
  const marker = svg("marker", {
    id: "trail-arrow",
    viewBox: "0 0 10 10",
    refX: 9,
    refY: 5,
    markerWidth: 7,
    markerHeight: 7,
    orient: "auto-start-reverse",
  });
  marker.appendChild(svg("path", { d: "M0,0 L10,5 L0,10 z", class: "trail-head" }));
  d.appendChild(marker);
  return d;
}

function drawRoom(r, c, scene, visits) {
  const w = r.w;
  const h = r.h;
  const x = c.x - w / 2;
  const y = c.y - h / 2;
  const here = scene.robot_room === r.room.id;
  const g = svg("g", {
    class: `room${here ? " here" : ""}${visits ? " visited" : ""}`,
    "data-room-id": r.room.id,
    "data-visits": visits,
  });
  g.appendChild(svg("title", {}, r.room.label));
  g.appendChild(svg("rect", { x, y, width: w, height: h, rx: 10, class: "room-box" }));
  g.appendChild(svg("text", { x: x + 2 * PAD, y: y + 18, class: "room-label" }, r.room.label));
  let top = y + ROOM_LABEL_H;
  for (const row of r.rows) {
    let left = x + PAD;
    for (const item of row.items) {
      g.appendChild(drawThing(item, left, top, r.room.id, scene));
      left += item.w + GAP;
    }
    top += row.h + GAP;
  }
  return g;
}

function drawThing(node, x, y, room, scene) {
  const p = node.placement;
  const e = node.entity;
  const classes = ["thing", node.kind];
  for (const prop of e ? e.properties : []) classes.push(`is-${prop}`);
  if (scene.closed.includes(node.id)) classes.push("closed");
  if (scene.open.includes(node.id)) classes.push("open");
  if (scene.near === node.id) classes.push("near");
  if (node.children.length) classes.push("holds");
  const g = svg("g", {
    class: classes.join(" "),
    "data-entity": node.id,
    "data-kind": node.kind,
    "data-room": room,
    "data-inside": p && p.relation === "in" ? p.parent : null,
    "data-on": p && p.relation === "on" ? p.parent : null,
    "data-held-by": p && (p.relation === "holding" || p.relation === "grabbed") ? p.parent : null,
    "data-open": scene.open.includes(node.id) ? "true" : scene.closed.includes(node.id) ? "false" : null,
  });
  const names = e && e.names.length ? e.names.join(", ") : node.label;
  const where = p ? ` — ${p.relation} ${p.parent === "self" ? "the robot's arm" : p.parent}` : "";
  g.appendChild(svg("title", {}, `${names}${where}`));
  const round = node.kind === "person" || node.kind === "robot" ? 11 : 4;
  g.appendChild(svg("rect", { x, y, width: node.w, height: node.h, rx: round, class: "thing-box" }));
  const indent = node.kind === "person" ? 10 : 0;
  if (node.kind === "person") {
    g.appendChild(svg("circle", { cx: x + PAD + 3, cy: y + LEAF_H / 2, r: 4, class: "person-head" }));
  }
  g.appendChild(svg("text", { x: x + PAD + indent, y: y + 16, class: "thing-label" }, node.label));
  let left = x + PAD;
  for (const child of node.children) {
    g.appendChild(drawThing(child, left, y + LABEL_H, room, scene));
    left += child.w + GAP;
  }
  return g;
}

/** The path as arrows between the rooms' edges, a parallel lane for each repeated passage. */
function drawTrail(trail, boxes) {
  const g = svg("g", { class: "trail", "data-trail": trail.join(" ") });
  const lanes = new Map();
  for (let i = 1; i < trail.length; i++) {
    const a = boxes.get(trail[i - 1]);
    const b = boxes.get(trail[i]);
    if (!a || !b || trail[i - 1] === trail[i]) continue;
    const pair = [trail[i - 1], trail[i]].sort();
    const key = pair.join(" ");
    const lane = lanes.get(key) || 0;
    lanes.set(key, lane + 1);
    // the lane's side is taken across the pair in one fixed order, whichever way it is walked
    const p = boxes.get(pair[0]);
    const q = boxes.get(pair[1]);
    const dx = q.x - p.x;
    const dy = q.y - p.y;
    const len = Math.hypot(dx, dy) || 1;
    const off = (lane % 2 ? 1 : -1) * (4 + 6 * Math.floor(lane / 2)); // alternate sides
    const nx = (-dy / len) * off;
    const ny = (dx / len) * off;
    const from = edge(a, b);
    const to = edge(b, a);
    g.appendChild(
      svg("line", {
        x1: from.x + nx, y1: from.y + ny, x2: to.x + nx, y2: to.y + ny,
        class: "trail-step", "marker-end": "url(#trail-arrow)", "data-step": i,
      }),
    );
  }
  return g;
}

/** Where the line from a room's center toward another's leaves the room's box. */
function edge(from, toward) {
  const dx = toward.x - from.x;
  const dy = toward.y - from.y;
  const t = Math.min(dx ? from.w / 2 / Math.abs(dx) : Infinity, dy ? from.h / 2 / Math.abs(dy) : Infinity);
  return { x: from.x + dx * t, y: from.y + dy * t };
}
