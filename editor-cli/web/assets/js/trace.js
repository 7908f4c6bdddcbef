// --trace: a time slider over the localization trace; the estimate (and the truth, when the
// trace has it) drawn up to the chosen time, with the current positions as dots.
"use strict";
const traceBar = {
  editor: null,
  timer: null,

  install(editor, trace) {
    this.editor = editor;
    editor.state.trace = trace;
    const slider = document.getElementById("trace-slider");
    document.getElementById("trace-bar").hidden = false;
    slider.max = Math.max(0, trace.t.length - 1);
    slider.value = slider.max;
    slider.addEventListener("input", () => this.show(Number(slider.value)));
    document.getElementById("trace-play").addEventListener("click", () => this.toggle());
    this.show(Number(slider.max));
  },

  show(index) {
    const { state } = this.editor, trace = state.trace;
    state.traceIndex = index;
    const t = trace.t[index] ?? 0, t0 = trace.t[0] ?? 0;
    const localized = trace.estimate[index] ? "localized" : "not localized";
    document.getElementById("trace-time").textContent =
      `t = ${(t - t0).toFixed(1)} s (${index + 1}/${trace.t.length}), ${localized}` + (trace.truth ? "; truth in green" : "");
    this.editor.redraw();
  },

  toggle() {
    const slider = document.getElementById("trace-slider"), button = document.getElementById("trace-play");
    if (this.timer) { clearInterval(this.timer); this.timer = null; button.textContent = "Play"; return; }
    if (Number(slider.value) >= Number(slider.max)) slider.value = 0;
    button.textContent = "Pause";
    const step = Math.max(1, Math.round(Number(slider.max) / 300));  // about 15 s for the whole trace
    this.timer = setInterval(() => {
      const next = Math.min(Number(slider.max), Number(slider.value) + step);
      slider.value = next;
      this.show(next);
      if (next >= Number(slider.max)) this.toggle();
    }, 50);
  },
};
