"""Starts `routegraph edit` and talks to it over 127.0.0.1, for the editor's tests.

Only the loopback address is ever contacted. Every server started here is stopped with
POST /api/quit (or killed after a timeout) when the `with` block ends.
"""
import json
import os
import re
import signal
import subprocess
import sys
import time
import urllib.error
import urllib.request

SERVING = re.compile(r"^serving (http://127\.0\.0\.1:(\d+))/\?token=([0-9a-f]{32})$")


class Editor:
    def __init__(self, routegraph, graph, *args):
        self.command = [routegraph, "edit", graph, "--no-browser", *args]
        self.process = None

    def __enter__(self):
        self.process = subprocess.Popen(self.command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.process.stdout.readline().rstrip("\n")
        match = SERVING.match(line)
        if not match:
            self.process.kill()
            raise AssertionError(f"expected 'serving http://127.0.0.1:PORT/?token=TOKEN', got {line!r}; "
                                 f"stderr: {self.process.stderr.read()!r}")
        self.base, self.port, self.token = match.group(1), int(match.group(2)), match.group(3)
        self.url = f"{self.base}/?token={self.token}"
        return self

    def request(self, method, path, body=None, token=True, raw=False):
        """(status, parsed JSON or bytes). token: True = header, "query" = ?token=, False = none."""
        url = self.base + path
        headers = {}
        if token == "query":
            url += ("&" if "?" in url else "?") + "token=" + self.token
        elif token is True:
            headers["Authorization"] = "Bearer " + self.token
        elif isinstance(token, str):
            headers["Authorization"] = "Bearer " + token
        data = None
        if body is not None:
            data = json.dumps(body).encode() if not isinstance(body, bytes) else body
            headers["Content-Type"] = "application/json"
        request = urllib.request.Request(url, data=data, method=method, headers=headers)
        try:
            with urllib.request.urlopen(request, timeout=30) as response:
                status, payload, kind = response.status, response.read(), response.headers.get("Content-Type", "")
        except urllib.error.HTTPError as error:
            status, payload, kind = error.code, error.read(), error.headers.get("Content-Type", "")
        if raw or not kind.startswith("application/json"):
            return status, payload
        return status, json.loads(payload)

    def get(self, path, **kw):
        return self.request("GET", path, **kw)

    def post(self, path, body=None, **kw):
        return self.request("POST", path, {} if body is None else body, **kw)

    def quit(self):
        status, body = self.post("/api/quit")
        assert status == 200, (status, body)
        return self.wait()

    def wait(self, timeout=20):
        code = self.process.wait(timeout=timeout)
        self.stderr = self.process.stderr.read()
        self.rest = self.process.stdout.read()
        return code

    def __exit__(self, *exc):
        if self.process.poll() is None:
            try:
                self.post("/api/quit")
                self.process.wait(timeout=10)
            except Exception:
                self.process.kill()
                self.process.wait()
        return False


def chromium(binary, driver_path, width=1280, height=800):
    """Headless Chromium through Selenium (Debian's chromium and chromium-driver), kept off the
    network: every host name but 127.0.0.1 fails to resolve."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    options = webdriver.ChromeOptions()
    options.binary_location = binary
    for argument in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                     f"--window-size={width},{height}", "--no-first-run", "--disable-extensions",
                     "--disable-background-networking", "--disable-sync", "--disable-component-update",
                     "--disable-default-apps", "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1"]:
        options.add_argument(argument)
    return webdriver.Chrome(service=Service(driver_path), options=options)


def settle(driver, timeout=30):
    """Waits until the editor page has started and no API call is under way."""
    end = time.time() + timeout
    while time.time() < end:
        if driver.execute_script("return !!(window.editor && editor.ready && editor.busy === 0)"):
            return
        time.sleep(0.05)
    raise AssertionError("the editor did not settle: " + str(driver.get_log("browser")))


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def run(tests):
    """Runs (name, function) pairs; prints a line each and 'N passed, N failed'; exits 1 on a failure."""
    passed = failed = 0
    for name, test in tests:
        try:
            test()
            passed += 1
            print(f"ok   {name}")
        except Exception as error:  # report and go on with the next test
            failed += 1
            print(f"FAIL {name}: {type(error).__name__}: {error}")
    print(f"{passed} passed, {failed} failed")
    sys.exit(1 if failed else 0)
