// The editor's calls to its server (docs/editor.md): JSON in and out, the run's token in the
// Authorization header. Failures resolve too: {status, body} lets the caller show the error.
"use strict";
const api = {
  token: window.ROUTEGRAPH_TOKEN,
  async call(method, path, body) {
    const init = { method, headers: { Authorization: "Bearer " + this.token } };
    if (body !== undefined) {
      init.headers["Content-Type"] = "application/json";
      init.body = JSON.stringify(body);
    }
    const response = await fetch(path, init);
    const type = response.headers.get("Content-Type") || "";
    const payload = type.startsWith("application/json") ? await response.json() : await response.arrayBuffer();
    return { status: response.status, ok: response.ok, body: payload };
  },
  get(path) { return this.call("GET", path); },
  post(path, body) { return this.call("POST", path, body === undefined ? {} : body); },
};
