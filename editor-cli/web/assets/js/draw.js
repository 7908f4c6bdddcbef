// Painting one frame: backdrop (occupancy map or image), corridors with their widths, the
// localizability heat map, nodes, the selection, tool feedback and the trace.
"use strict";
const HEAT_CLASSES = [  // as `routegraph localizability --svg`
  { corners: 1, colour: "#1a9850", label: "unique after 1 corner" },
  { corners: 2, colour: "#66bd63", label: "2 corners" },
  { corners: 3, colour: "#a6d96a", label: "3 corners" },
  { corners: 4, colour: "#fdae61", label: "4 corners" },
  { corners: 5, colour: "#f46d43", label: "5 or more" },
  { corners: 0, colour: "#d73027", label: "never unique" },
  { corners: -1, colour: "#999999", label: "entered only by a U-turn" },
];
function heatColour(corners) {
  if (corners < 0) return HEAT_CLASSES[6].colour;
  if (corners === 0) return HEAT_CLASSES[5].colour;
  return HEAT_CLASSES[Math.min(corners, 5) - 1].colour;
}

// The corridor's polyline from..to: its geometry, or the straight segment between its nodes.
function corridorLine(state, corridor) {
  if (corridor.geometry && corridor.geometry.length >= 2) return corridor.geometry;
  const a = state.nodeById.get(corridor.from), b = state.nodeById.get(corridor.to);
  return a && b ? [[a.x, a.y], [b.x, b.y]] : [];
}

// An occupancy map as an offscreen canvas, one pixel a cell (image row 0 = the map's top row).
function occupancyImage(description, bytes) {
  const { width, height } = description;
  const canvas = document.createElement("canvas");
  canvas.width = width; canvas.height = height;
  const ctx = canvas.getContext("2d");
  const image = ctx.createImageData(width, height);
  const shades = [[254, 254, 254], [60, 60, 60], [200, 200, 205]];  // free, occupied, unknown
  for (let row = 0; row < height; ++row) {
    for (let column = 0; column < width; ++column) {
      const shade = shades[bytes[row * width + column]] || shades[2];
      const at = ((height - 1 - row) * width + column) * 4;
      image.data[at] = shade[0]; image.data[at + 1] = shade[1]; image.data[at + 2] = shade[2]; image.data[at + 3] = 255;
    }
  }
  ctx.putImageData(image, 0, 0);
  return canvas;
}

function drawBackdrop(view, backdrop) {
  if (!backdrop || !backdrop.image) return;
  const ctx = view.ctx, d = backdrop.description;
  view.worldTransform();
  ctx.imageSmoothingEnabled = false;
  if (d.kind === "occupancy") {
    // map = origin + R(yaw) * grid metres; image pixel (c, r) spans grid (c, H - 1 - r) * resolution
    ctx.translate(d.origin[0], d.origin[1]);
    ctx.rotate(d.yaw);
    ctx.transform(d.resolution, 0, 0, -d.resolution, 0, d.height * d.resolution);
    ctx.drawImage(backdrop.image, 0, 0);
  } else if (d.kind === "image") {
    const [x0, y0, x1, y1] = d.extent, image = backdrop.image;
    ctx.transform((x1 - x0) / image.width, 0, 0, -(y1 - y0) / image.height, x0, y1);
    ctx.drawImage(image, 0, 0);
  }
}

function strokePath(ctx, view, line) {
  ctx.beginPath();
  line.forEach(([x, y], i) => {
    const [sx, sy] = view.toScreen(x, y);
    if (i === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
  });
  ctx.stroke();
}

// The polyline moved `by` pixels to the right of its direction (the heat map's two directions).
function offsetLine(view, line, by) {
  const screen = line.map(([x, y]) => view.toScreen(x, y));
  return screen.map((p, i) => {
    const a = screen[Math.max(0, i - 1)], b = screen[Math.min(screen.length - 1, i + 1)];
    const dx = b[0] - a[0], dy = b[1] - a[1], n = Math.hypot(dx, dy) || 1;
    return [p[0] - (dy / n) * by, p[1] + (dx / n) * by];
  });
}

function drawCorridors(view, state) {
  const ctx = view.ctx;
  view.screenTransform();
  ctx.lineCap = "round"; ctx.lineJoin = "round";
  // widths first, as translucent bands in metres
  ctx.strokeStyle = "rgba(66, 153, 225, 0.28)";
  for (const c of state.graph.corridors) {
    if (!c.width) continue;
    ctx.lineWidth = Math.max(1, c.width * view.scale);
    strokePath(ctx, view, corridorLine(state, c));
  }
  for (const c of state.graph.corridors) {
    const issue = state.issueLevel.get(c.id);
    ctx.strokeStyle = issue === "error" ? "#e53e3e" : issue === "warning" ? "#dd6b20" : "#2c5282";
    ctx.lineWidth = c.oneway ? 2.5 : 1.6;
    ctx.setLineDash(c.oneway ? [7, 4] : []);
    strokePath(ctx, view, corridorLine(state, c));
  }
  ctx.setLineDash([]);
}

function drawHeat(view, state) {
  if (!state.heat || !state.showHeat) return;
  const ctx = view.ctx;
  view.screenTransform();
  ctx.lineWidth = 4;
  for (const h of state.heat.corridors) {
    const c = state.corridorById.get(h.id);
    if (!c) continue;
    let line = corridorLine(state, c);
    if (!h.forward) line = line.slice().reverse();
    const twoWay = !c.oneway;
    ctx.strokeStyle = heatColour(h.corners);
    ctx.beginPath();
    offsetLine(view, line, twoWay ? 3 : 0).forEach(([sx, sy], i) => (i === 0 ? ctx.moveTo(sx, sy) : ctx.lineTo(sx, sy)));
    ctx.stroke();
  }
}

function drawNodes(view, state) {
  const ctx = view.ctx;
  view.screenTransform();
  const radius = state.graph.nodes.length > 2000 && view.scale < 2 ? 2 : 4;
  for (const n of state.graph.nodes) {
    const [sx, sy] = view.toScreen(n.x, n.y);
    if (sx < -10 || sy < -10 || sx > view.width + 10 || sy > view.height + 10) continue;
    const issue = state.issueLevel.get(n.id);
    ctx.fillStyle = issue === "error" ? "#e53e3e" : issue === "warning" ? "#dd6b20" : "#1a365d";
    ctx.beginPath(); ctx.arc(sx, sy, radius, 0, 2 * Math.PI); ctx.fill();
  }
  if (state.showLabels) {
    ctx.fillStyle = "#1a202c"; ctx.font = "11px system-ui, sans-serif";
    for (const n of state.graph.nodes) {
      const [sx, sy] = view.toScreen(n.x, n.y);
      if (sx < 0 || sy < 0 || sx > view.width || sy > view.height) continue;
      ctx.fillText(n.name ? n.id + " " + n.name : n.id, sx + 6, sy - 5);
    }
  }
}

function drawSelection(view, state) {
  const ctx = view.ctx, marks = [];
  view.screenTransform();
  if (state.selection) marks.push([state.selection, "#d69e2e", 4]);
  if (state.hover && (!state.selection || state.hover.id !== state.selection.id)) marks.push([state.hover, "#63b3ed", 3]);
  for (const [mark, colour, width] of marks) {
    ctx.strokeStyle = colour; ctx.lineWidth = width;
    if (mark.kind === "node") {
      const n = state.nodeById.get(mark.id);
      if (!n) continue;
      const [sx, sy] = view.toScreen(n.x, n.y);
      ctx.beginPath(); ctx.arc(sx, sy, 8, 0, 2 * Math.PI); ctx.stroke();
    } else {
      const c = state.corridorById.get(mark.id);
      if (c) strokePath(ctx, view, corridorLine(state, c));
    }
  }
  const rubber = state.rubberBand;  // the corridor being drawn, or the merge being picked
  if (rubber) {
    const [ax, ay] = view.toScreen(rubber.from[0], rubber.from[1]);
    ctx.strokeStyle = "#d69e2e"; ctx.lineWidth = 2; ctx.setLineDash([5, 4]);
    ctx.beginPath(); ctx.moveTo(ax, ay); ctx.lineTo(rubber.to[0], rubber.to[1]); ctx.stroke();
    ctx.setLineDash([]);
  }
}

function drawTrace(view, state) {
  const trace = state.trace;
  if (!trace) return;
  const ctx = view.ctx, upTo = state.traceIndex;
  view.screenTransform();
  const series = [[trace.truth, "rgba(56, 161, 105, 0.9)"], [trace.estimate, "rgba(128, 90, 213, 0.9)"]];
  for (const [points, colour] of series) {
    if (!points) continue;
    ctx.strokeStyle = colour; ctx.lineWidth = 2;
    ctx.beginPath();
    let open = false;
    for (let i = 0; i <= upTo && i < points.length; ++i) {
      const p = points[i];
      if (!p) { open = false; continue; }
      const [sx, sy] = view.toScreen(p[0], p[1]);
      if (open) ctx.lineTo(sx, sy); else ctx.moveTo(sx, sy);
      open = true;
    }
    ctx.stroke();
    const now = points[Math.min(upTo, points.length - 1)];
    if (now) {
      const [sx, sy] = view.toScreen(now[0], now[1]);
      ctx.fillStyle = colour; ctx.beginPath(); ctx.arc(sx, sy, 6, 0, 2 * Math.PI); ctx.fill();
    }
  }
}

function render(view, state) {
  const ctx = view.ctx;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = "#e9e9e9";
  ctx.fillRect(0, 0, view.canvas.width, view.canvas.height);
  drawBackdrop(view, state.backdrop);
  drawCorridors(view, state);
  drawHeat(view, state);
  drawNodes(view, state);
  drawSelection(view, state);
  drawTrace(view, state);
}
