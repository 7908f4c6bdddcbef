// The mouse and keyboard: what a click, a drag or a key does under the current tool. Every
// change of the graph is one API edit (editor.edit); dragging only previews until released.
"use strict";
const tools = {
  editor: null,
  tool: "select",
  press: null,       // the mouse button is down: {sx, sy, hit, moved}
  pending: null,     // corridor/merge tool: the first node picked

  install(editor) {
    this.editor = editor;
    const canvas = editor.view.canvas;
    canvas.addEventListener("mousedown", (e) => this.down(e));
    window.addEventListener("mousemove", (e) => this.move(e));
    window.addEventListener("mouseup", (e) => this.up(e));
    canvas.addEventListener("wheel", (e) => {
      e.preventDefault();
      const [sx, sy] = this.local(e);
      editor.view.zoomAt(sx, sy, Math.exp(-e.deltaY * 0.0015));
    }, { passive: false });
    window.addEventListener("keydown", (e) => this.key(e));
    document.querySelectorAll("#tools button").forEach((b) => b.addEventListener("click", () => this.use(b.dataset.tool)));
    this.use("select");
  },

  use(tool) {
    this.tool = tool;
    this.pending = null;
    this.editor.state.rubberBand = null;
    document.querySelectorAll("#tools button").forEach((b) => b.classList.toggle("active", b.dataset.tool === tool));
    this.editor.redraw();
  },

  local(e) {
    const r = this.editor.view.canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  },

  // The node within 8 px of the screen point, else the corridor within 6 px (with where on it).
  pick(sx, sy) {
    const { view, state } = this.editor;
    let best = null, bestDistance = 8;
    for (const n of state.graph.nodes) {
      const [x, y] = view.toScreen(n.x, n.y);
      const d = Math.hypot(x - sx, y - sy);
      if (d < bestDistance) { best = { kind: "node", id: n.id }; bestDistance = d; }
    }
    if (best) return best;
    const p = view.toWorld(sx, sy);
    bestDistance = view.metres(6);
    for (const c of state.graph.corridors) {
      const line = corridorLine(state, c);
      let along = 0;
      for (let i = 1; i < line.length; ++i) {
        const segment = Math.hypot(line[i][0] - line[i - 1][0], line[i][1] - line[i - 1][1]);
        const { distance, t } = segmentDistance(p, line[i - 1], line[i]);
        if (distance < bestDistance) { best = { kind: "corridor", id: c.id, along: along + t * segment }; bestDistance = distance; }
        along += segment;
      }
    }
    return best;
  },

  freeId(prefix, taken) {
    for (let k = 1; ; ++k) if (!taken(prefix + k)) return prefix + k;
  },

  down(e) {
    if (e.button !== 0) return;
    const [sx, sy] = this.local(e);
    this.press = { sx, sy, hit: this.pick(sx, sy), moved: false };
    if (this.press.hit && this.tool === "select") this.editor.select(this.press.hit);
  },

  move(e) {
    const { view, state } = this.editor;
    const [sx, sy] = this.local(e);
    const [wx, wy] = view.toWorld(sx, sy);
    document.getElementById("coords").textContent = `x ${wx.toFixed(2)} m, y ${wy.toFixed(2)} m`;
    const press = this.press;
    if (press) {
      if (Math.hypot(sx - press.sx, sy - press.sy) > 3) press.moved = true;
      const draggingNode = this.tool === "select" && press.hit && press.hit.kind === "node";
      if (press.moved && draggingNode) {
        const n = state.nodeById.get(press.hit.id);  // preview only; the edit is sent on release
        n.x = wx; n.y = wy;
        for (const c of state.graph.corridors) {
          if (!c.geometry || c.geometry.length < 2) continue;
          if (c.from === n.id) c.geometry[0] = [wx, wy];
          if (c.to === n.id) c.geometry[c.geometry.length - 1] = [wx, wy];
        }
        press.dragged = [wx, wy];
      } else if (press.moved) {  // anything else dragged pans the view
        view.panBy(sx - (press.lastX ?? press.sx), sy - (press.lastY ?? press.sy));
      }
      press.lastX = sx; press.lastY = sy;
    } else {
      const hover = this.pick(sx, sy);
      const changed = JSON.stringify(hover && { kind: hover.kind, id: hover.id }) !==
        JSON.stringify(state.hover && { kind: state.hover.kind, id: state.hover.id });
      state.hover = hover;
      if (changed) this.editor.redraw();
    }
    if (this.pending) state.rubberBand = { from: this.pending.at, to: [sx, sy] };
    if (this.pending || press) this.editor.redraw();
  },

  async up(e) {
    const press = this.press;
    this.press = null;
    if (!press || e.button !== 0) return;
    const editor = this.editor;
    if (press.dragged) {
      await editor.edit({ op: "move-node", id: press.hit.id, x: press.dragged[0], y: press.dragged[1] });
      return;
    }
    if (press.moved) return;  // a pan
    await this.click(press.hit, editor.view.toWorld(press.sx, press.sy));
  },

  async click(hit, [wx, wy]) {
    const editor = this.editor, state = editor.state;
    switch (this.tool) {
      case "select":
        if (!hit) editor.select(null);
        break;
      case "node":
        if (hit) { editor.select(hit); break; }
        {
          const id = this.freeId("n", (k) => state.nodeById.has(k));
          if (await editor.edit({ op: "add-node", id, x: wx, y: wy })) editor.select({ kind: "node", id });
        }
        break;
      case "corridor":
      case "merge":
        if (!hit || hit.kind !== "node") { this.use(this.tool); break; }
        if (!this.pending) {
          const n = state.nodeById.get(hit.id);
          this.pending = { id: hit.id, at: [n.x, n.y] };
          editor.select(hit);
          break;
        }
        if (hit.id === this.pending.id) break;
        {
          const first = this.pending.id;
          this.use(this.tool);
          if (this.tool === "merge") {
            if (await editor.edit({ op: "merge-nodes", keep: first, remove: hit.id })) editor.select({ kind: "node", id: first });
          } else {
            const edit = { op: "add-corridor", from: first, to: hit.id };
            const width = Number(document.getElementById("new-width").value);
            if (width > 0) edit.width = width;
            if (await editor.edit(edit)) editor.select(null);
          }
        }
        break;
      case "split":
        if (!hit || hit.kind !== "corridor") break;
        {
          const c = state.corridorById.get(hit.id);
          const line = corridorLine(state, c);
          let geometric = 0;
          for (let i = 1; i < line.length; ++i) geometric += Math.hypot(line[i][0] - line[i - 1][0], line[i][1] - line[i - 1][1]);
          const at = c.length ? hit.along * (c.length / geometric) : hit.along;  // in the corridor's own length
          const node = this.freeId("n", (k) => state.nodeById.has(k));
          if (await editor.edit({ op: "split", corridor: c.id, at, node })) editor.select({ kind: "node", id: node });
        }
        break;
    }
  },

  key(e) {
    if (e.target.tagName === "INPUT") return;
    const editor = this.editor, k = e.key.toLowerCase();
    if ((e.ctrlKey || e.metaKey) && k === "z") { e.preventDefault(); editor.undo(); return; }
    if ((e.ctrlKey || e.metaKey) && k === "y") { e.preventDefault(); editor.redo(); return; }
    if ((e.ctrlKey || e.metaKey) && k === "s") { e.preventDefault(); editor.save(); return; }
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const shortcuts = { s: "select", n: "node", c: "corridor", p: "split", m: "merge" };
    if (shortcuts[k]) this.use(shortcuts[k]);
    else if (k === "f") editor.fitAll();
    else if (k === "delete" || k === "backspace") editor.removeSelection();
    else if (k === "escape") { this.use(this.tool); editor.select(null); }
  },
};
