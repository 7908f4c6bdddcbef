// The map view: the graph's local frame (metres, x east, y north) on a canvas, with pan and
// zoom. Holds no graph logic; draw.js paints, tools.js interprets the mouse.
"use strict";
class View {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext("2d");
    this.cx = 0; this.cy = 0;   // world point at the canvas centre
    this.scale = 10;            // pixels per metre
    this.width = 0; this.height = 0;
    this.onchange = () => {};
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.resize();
  }
  resize() {
    const ratio = window.devicePixelRatio || 1;
    this.width = this.canvas.clientWidth; this.height = this.canvas.clientHeight;
    this.canvas.width = Math.max(1, Math.round(this.width * ratio));
    this.canvas.height = Math.max(1, Math.round(this.height * ratio));
    this.ratio = ratio;
    this.onchange();
  }
  toScreen(x, y) { return [(x - this.cx) * this.scale + this.width / 2, this.height / 2 - (y - this.cy) * this.scale]; }
  toWorld(sx, sy) { return [(sx - this.width / 2) / this.scale + this.cx, (this.height / 2 - sy) / this.scale + this.cy]; }
  // Canvas transform from metres to pixels (y up), for drawing in world units.
  worldTransform() {
    const r = this.ratio, s = this.scale;
    this.ctx.setTransform(s * r, 0, 0, -s * r, (this.width / 2 - this.cx * s) * r, (this.height / 2 + this.cy * s) * r);
  }
  screenTransform() { this.ctx.setTransform(this.ratio, 0, 0, this.ratio, 0, 0); }
  panBy(dx, dy) { this.cx -= dx / this.scale; this.cy += dy / this.scale; this.onchange(); }
  zoomAt(sx, sy, factor) {
    const [wx, wy] = this.toWorld(sx, sy);
    this.scale = Math.min(2000, Math.max(0.01, this.scale * factor));
    const [nx, ny] = this.toWorld(sx, sy);
    this.cx += wx - nx; this.cy += wy - ny;
    this.onchange();
  }
  // Shows the box [x0, y0, x1, y1] (metres) with a margin.
  fit(box, margin = 0.08) {
    if (!box) return;
    const [x0, y0, x1, y1] = box;
    const w = Math.max(x1 - x0, 1), h = Math.max(y1 - y0, 1);
    this.cx = (x0 + x1) / 2; this.cy = (y0 + y1) / 2;
    this.scale = Math.min(this.width / w, this.height / h) * (1 - 2 * margin);
    this.onchange();
  }
  // Metres that `pixels` screen pixels cover at the current zoom.
  metres(pixels) { return pixels / this.scale; }
}

// Bounding box of points [[x, y]...], or null.
function boundsOf(points) {
  let box = null;
  for (const [x, y] of points) {
    if (!box) box = [x, y, x, y];
    else { box[0] = Math.min(box[0], x); box[1] = Math.min(box[1], y); box[2] = Math.max(box[2], x); box[3] = Math.max(box[3], y); }
  }
  return box;
}

// Distance from p to segment ab and the fraction t along it of the closest point.
function segmentDistance(p, a, b) {
  const dx = b[0] - a[0], dy = b[1] - a[1];
  const length2 = dx * dx + dy * dy;
  let t = length2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2 : 0;
  t = Math.max(0, Math.min(1, t));
  const x = a[0] + t * dx, y = a[1] + t * dy;
  return { distance: Math.hypot(p[0] - x, p[1] - y), t };
}
