// Building DOM and SVG nodes from data. Every text goes in with textContent or as an
// attribute value, never as markup: what the instructor types and what the agent says is
// shown, never run.

const SVG_NS = "http://www.w3.org/2000/svg";

/** An HTML element with attributes (null/undefined/false are left out) and a text. */
export function html(tag, attrs = {}, text = null) {
  const node = document.createElement(tag);
  setAttrs(node, attrs);
  if (text !== null) node.textContent = String(text);
  return node;
}

/** An SVG element with attributes and, for <text> and <title>, a text. */
export function svg(tag, attrs = {}, text = null) {
  const node = document.createElementNS(SVG_NS, tag);
  setAttrs(node, attrs);
  if (text !== null) node.textContent = String(text);
  return node;
}

function setAttrs(node, attrs) {
  for (const [key, value] of Object.entries(attrs)) {
    if (value === null || value === undefined || value === false) continue;
    node.setAttribute(key, value === true ? "" : String(value));
  }
}

/** Remove every child of a node. */
export function clear(node) {
  while (node.firstChild) node.removeChild(node.firstChild);
}

const canvas = document.createElement("canvas").getContext("2d");

/** The width in pixels of a text in a CSS font, to lay out SVG before it is drawn. */
export function textWidth(text, font) {
  canvas.font = font;
  return canvas.measureText(String(text)).width;
}
