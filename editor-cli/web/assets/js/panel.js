// The side panel: the selected element's properties (each change one API edit, as the CLI's
// rename and set) and the validator's issues (click one to zoom to its element).
"use strict";
const panel = {
  editor: null,

  escape(text) {
    return String(text).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);
  },

  field(label, name, value, type = "text") {
    const shown = value === null || value === undefined ? "" : value;
    if (type === "checkbox")
      return `<label>${label} <input type="checkbox" name="${name}" ${value ? "checked" : ""}></label>`;
    return `<label>${label} <input type="${type}" name="${name}" value="${this.escape(shown)}" step="any"></label>`;
  },

  showSelection(selection) {
    const body = document.getElementById("properties-body");
    const state = this.editor.state;
    if (!selection) { body.textContent = "Nothing selected."; return; }
    if (selection.kind === "node") {
      const n = state.nodeById.get(selection.id);
      if (!n) { body.textContent = "Nothing selected."; return; }
      body.innerHTML = "<b>node</b>" + this.field("id", "id", n.id) + this.field("name", "name", n.name) +
        this.field("level", "level", n.level) + this.field("x (m)", "x", n.x.toFixed(3), "number") +
        this.field("y (m)", "y", n.y.toFixed(3), "number");
    } else {
      const c = state.corridorById.get(selection.id);
      if (!c) { body.textContent = "Nothing selected."; return; }
      body.innerHTML = `<b>corridor</b> ${this.escape(c.from)} → ${this.escape(c.to)}` + this.field("id", "id", c.id) +
        this.field("name", "name", c.name) + this.field("width (m)", "width", c.width, "number") +
        this.field("length (m)", "length", c.length, "number") + this.field("one-way", "oneway", c.oneway, "checkbox");
    }
    body.querySelectorAll("input").forEach((input) =>
      input.addEventListener("change", () => this.changed(selection, input)));
  },

  // One field changed: rename, set (name, level, width, length, oneway) or move-node.
  async changed(selection, input) {
    const name = input.name, id = selection.id;
    if (name === "id") {
      if (await this.editor.edit({ op: "rename", old: id, new: input.value }))
        this.editor.select({ kind: selection.kind, id: input.value });
      return;
    }
    if (name === "x" || name === "y") {
      const n = this.editor.state.nodeById.get(id);
      const x = name === "x" ? Number(input.value) : n.x, y = name === "y" ? Number(input.value) : n.y;
      await this.editor.edit({ op: "move-node", id, x, y });
      return;
    }
    const value = input.type === "checkbox" ? String(input.checked) : input.value;
    await this.editor.edit({ op: "set", id, property: name, value });
  },

  // The element an issue names: a node, a corridor, or a junction "a>n>b" (its node n).
  elementOf(issue) {
    const state = this.editor.state, id = issue.element;
    if (!id) return null;
    if (state.nodeById.has(id)) return { kind: "node", id };
    if (state.corridorById.has(id)) return { kind: "corridor", id };
    const parts = id.split(">");
    if (parts.length === 3 && state.nodeById.has(parts[1])) return { kind: "node", id: parts[1] };
    const stripped = id.replace(/~$/, "");  // a directed corridor's reverse direction
    if (state.corridorById.has(stripped)) return { kind: "corridor", id: stripped };
    return null;
  },

  showIssues(validation) {
    const list = document.getElementById("issue-list");
    const issues = validation.issues;
    document.getElementById("issues-title").textContent =
      `Issues: ${validation.errors} errors, ${validation.warnings} warnings, ${validation.infos} infos`;
    const shown = issues.slice(0, 500);  // the rest stays in GET /api/validation
    list.innerHTML = shown.map((issue, i) =>
      `<li class="${issue.severity}" data-index="${i}"><b>${issue.severity}</b> <code>${this.escape(issue.check)}</code> ` +
      `${this.escape(issue.element || "graph")}: ${this.escape(issue.message)}</li>`).join("") +
      (issues.length > shown.length ? `<li>… ${issues.length - shown.length} more</li>` : "");
    list.querySelectorAll("li[data-index]").forEach((item) => item.addEventListener("click", () => {
      const element = this.elementOf(shown[Number(item.dataset.index)]);
      if (element) { this.editor.select(element); this.editor.zoomTo(element); }
    }));
  },

  showStatus(session) {
    const status = document.getElementById("status");
    status.innerHTML = `<span class="${session.errors ? "errors" : ""}">${session.errors} errors</span>, ` +
      `${session.warnings} warnings · validation ${session.validation_ms.toFixed(0)} ms` +
      (session.dirty ? ' · <span class="dirty">unsaved</span>' : " · saved");
    document.getElementById("undo").disabled = session.undo === 0;
    document.getElementById("redo").disabled = session.redo === 0;
    const recovery = document.getElementById("recovery");
    recovery.hidden = !session.recovery;
    if (session.recovery) document.getElementById("recovery-path").textContent = session.recovery;
  },

  showLegend(visible) {
    const legend = document.getElementById("legend");
    legend.hidden = !visible;
    legend.innerHTML = "<b>localizability</b><br>" +
      HEAT_CLASSES.map((k) => `<i style="background:${k.colour}"></i>${k.label}`).join("<br>");
  },
};
