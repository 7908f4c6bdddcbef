// The editor: state, the refresh after each edit, and the toolbar. window.editor is also the
// handle the browser test uses (tests/editor/browser_test.py).
"use strict";
const editor = {
  view: new View(document.getElementById("canvas")),
  state: {
    graph: { nodes: [], corridors: [] }, nodeById: new Map(), corridorById: new Map(), issueLevel: new Map(),
    selection: null, hover: null, rubberBand: null, backdrop: null,
    heat: null, showHeat: false, showLabels: false, trace: null, traceIndex: 0,
  },
  frame: 0,
  busy: 0,   // API calls under way (the browser test waits for 0)

  redraw() {
    if (this.frame) return;
    this.frame = requestAnimationFrame(() => { this.frame = 0; render(this.view, this.state); });
  },

  message(text, ok = false) {
    const box = document.getElementById("message");
    box.textContent = text; box.className = ok ? "ok" : ""; box.hidden = false;
    clearTimeout(this.messageTimer);
    this.messageTimer = setTimeout(() => (box.hidden = true), ok ? 2000 : 6000);
  },

  // Reads the graph, the validation and the session state again (after every change).
  async refresh() {
    this.busy++;
    try {
      const [graph, validation, session] = await Promise.all([api.get("/api/graph"), api.get("/api/validation"), api.get("/api/session")]);
      const state = this.state;
      state.graph = graph.body;
      state.nodeById = new Map(state.graph.nodes.map((n) => [n.id, n]));
      state.corridorById = new Map(state.graph.corridors.map((c) => [c.id, c]));
      const rank = { error: 3, warning: 2, info: 1 };
      state.issueLevel = new Map();
      for (const issue of validation.body.issues) {
        if (issue.severity === "info") continue;
        // A group issue (ambiguity.indistinguishable) marks every member.
        for (const id of issue.members || [issue.element]) {
          const element = panel.elementOf({ element: id });
          if (!element) continue;
          const before = state.issueLevel.get(element.id);
          if (!before || rank[issue.severity] > rank[before]) state.issueLevel.set(element.id, issue.severity);
        }
      }
      panel.showIssues(validation.body);
      panel.showStatus(session.body);
      document.getElementById("title").textContent = "RouteGraph · " + session.body.graph;
      if (state.showHeat) state.heat = (await api.get("/api/localizability")).body;
      if (state.heat && state.heat.error) { this.message("localizability: " + state.heat.error); state.heat = null; }
      panel.showSelection(state.selection);
      this.redraw();
    } finally {
      this.busy--;
    }
  },

  // One API edit; true if the server took it. A refusal (422) is shown and changes nothing.
  async edit(edit) {
    this.busy++;
    try {
      const result = await api.post("/api/edit", edit);
      if (!result.ok) { this.message(result.body.error || "edit refused"); await this.refresh(); return false; }
      await this.refresh();
      return true;
    } finally {
      this.busy--;
    }
  },

  async step(path) {
    this.busy++;
    try {
      const result = await api.post(path);
      if (!result.ok) this.message(result.body.error);
      await this.refresh();
    } finally {
      this.busy--;
    }
  },
  undo() { return this.step("/api/undo"); },
  redo() { return this.step("/api/redo"); },

  async save() {
    this.busy++;
    try {
      let result = await api.post("/api/save", {});
      if (result.status === 409 && confirm(result.body.error + "\n\nSave anyway?")) result = await api.post("/api/save", { force: true });
      if (result.ok) this.message("saved " + result.body.saved, true);
      else if (result.status !== 409) this.message(result.body.error);
      await this.refresh();
    } finally {
      this.busy--;
    }
  },

  async removeSelection() {
    const selection = this.state.selection;
    if (!selection) return;
    if (await this.edit({ op: "remove", id: selection.id })) this.select(null);
  },

  select(selection) {
    this.state.selection = selection;
    panel.showSelection(selection);
    this.redraw();
  },

  elementBox(element) {
    const state = this.state;
    if (element.kind === "node") {
      const n = state.nodeById.get(element.id);
      return n ? [n.x - 5, n.y - 5, n.x + 5, n.y + 5] : null;
    }
    const c = state.corridorById.get(element.id);
    return c ? boundsOf(corridorLine(state, c)) : null;
  },
  zoomTo(element) { this.view.fit(this.elementBox(element), 0.25); },

  fitAll() {
    const points = this.state.graph.nodes.map((n) => [n.x, n.y]);
    const d = this.state.backdrop && this.state.backdrop.description;
    if (d && d.kind === "image") points.push([d.extent[0], d.extent[1]], [d.extent[2], d.extent[3]]);
    if (d && d.kind === "occupancy" && points.length === 0) {  // an empty graph: show the whole map
      const w = d.width * d.resolution, h = d.height * d.resolution, c = Math.cos(d.yaw), s = Math.sin(d.yaw);
      for (const [gx, gy] of [[0, 0], [w, 0], [0, h], [w, h]]) points.push([d.origin[0] + c * gx - s * gy, d.origin[1] + s * gx + c * gy]);
    }
    this.view.fit(boundsOf(points));
  },

  async loadBackdrop() {
    const description = (await api.get("/api/map")).body;
    if (description.kind === "none") return;
    const data = (await api.get("/api/map/data")).body;
    if (description.kind === "occupancy") {
      this.state.backdrop = { description, image: occupancyImage(description, new Uint8Array(data)) };
    } else {
      const image = new Image();
      image.src = URL.createObjectURL(new Blob([data], { type: description.type }));
      await image.decode();
      this.state.backdrop = { description, image };
    }
  },

  async start() {
    panel.editor = this;
    tools.install(this);
    this.view.onchange = () => this.redraw();
    document.getElementById("undo").addEventListener("click", () => this.undo());
    document.getElementById("redo").addEventListener("click", () => this.redo());
    document.getElementById("save").addEventListener("click", () => this.save());
    document.getElementById("delete").addEventListener("click", () => this.removeSelection());
    document.getElementById("fit").addEventListener("click", () => this.fitAll());
    document.getElementById("show-labels").addEventListener("change", (e) => { this.state.showLabels = e.target.checked; this.redraw(); });
    document.getElementById("show-heat").addEventListener("change", async (e) => {
      this.state.showHeat = e.target.checked;
      panel.showLegend(e.target.checked);
      await this.refresh();
    });
    document.getElementById("recovery-restore").onclick = async () => { await api.post("/api/recovery", { action: "restore" }); await this.refresh(); };
    document.getElementById("recovery-discard").onclick = async () => { await api.post("/api/recovery", { action: "discard" }); await this.refresh(); };
    this.busy++;
    try {
      await this.loadBackdrop();
      await this.refresh();
      const session = (await api.get("/api/session")).body;
      if (session.trace) traceBar.install(this, (await api.get("/api/trace")).body);
      this.fitAll();
      this.ready = true;
    } finally {
      this.busy--;
    }
  },
};
window.editor = editor;
editor.start().catch((error) => editor.message("could not start: " + error));
