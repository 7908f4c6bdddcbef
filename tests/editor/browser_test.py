"""The editor in a real browser: headless Chromium through Selenium drags a node over the map,
draws a corridor, undoes it and saves; the saved file is checked with `routegraph info --json`.
Exits 77 (CTest: skipped) with a message where Chromium, chromedriver or python3-selenium is
missing. Only 127.0.0.1 is contacted.

usage: browser_test.py ROUTEGRAPH FIXTURE_DIR WORK_DIR
"""
import json
import os
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

from editor_harness import Editor, check, chromium, run, settle

SKIP = 77
ROUTEGRAPH, FIXTURE, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
CHROMIUM, DRIVER = shutil.which("chromium"), shutil.which("chromedriver")
try:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
except ImportError:
    webdriver = None
if webdriver is None or not CHROMIUM or not DRIVER:
    missing = [name for name, there in [("python3-selenium", webdriver), ("chromium", CHROMIUM),
                                        ("chromium-driver", DRIVER)] if not there]
    print(f"SKIPPED: the browser test needs Debian's {', '.join(missing)} (scripts/install-deps.sh installs them)")
    sys.exit(SKIP)


def screen_of(driver, x, y):
    """Offset from the canvas centre (Selenium's origin for element offsets) of the world point."""
    sx, sy, w, h = driver.execute_script(
        "const [sx, sy] = editor.view.toScreen(arguments[0], arguments[1]);"
        "return [sx, sy, editor.view.width, editor.view.height];", x, y)
    return int(round(sx - w / 2)), int(round(sy - h / 2))


def click_at(driver, canvas, x, y):
    dx, dy = screen_of(driver, x, y)
    ActionChains(driver).move_to_element_with_offset(canvas, dx, dy).click().perform()
    settle(driver)


def graph_of(e):
    return e.get("/api/graph")[1]


def test_drag_draw_undo_save():
    folder = os.path.join(WORK, "browser")
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    path = os.path.join(folder, "ring.rgx")
    shutil.copy(os.path.join(FIXTURE, "ring.rgx"), path)
    with Editor(ROUTEGRAPH, path, "--map", os.path.join(FIXTURE, "ring.yaml")) as e:
        driver = chromium(CHROMIUM, DRIVER)
        try:
            driver.get(e.url)
            settle(driver)
            canvas = driver.find_element(By.ID, "canvas")
            check(driver.execute_script("return editor.state.backdrop.description.kind") == "occupancy", "the map is shown")
            check(driver.find_elements(By.CSS_SELECTOR, "#issue-list li") is not None, "the issue list is there")

            # drag node se from (9, 1.5) to about (9, 2.3): by pixels, back in metres from the page's own scale
            dx, dy = screen_of(driver, 9, 1.5)
            scale = driver.execute_script("return editor.view.scale")
            pixels = int(round(0.8 * scale))
            ActionChains(driver).move_to_element_with_offset(canvas, dx, dy).click_and_hold() \
                .move_by_offset(0, -pixels // 2).move_by_offset(0, -(pixels - pixels // 2)).release().perform()
            settle(driver)
            se = next(n for n in graph_of(e)["nodes"] if n["id"] == "se")
            check(abs(se["x"] - 9) < 0.05 and abs(se["y"] - 2.3) < 0.05, f"se was dragged to (9, 2.3): {se}")

            # draw a corridor from sw to ne
            driver.find_element(By.ID, "tool-corridor").click()
            click_at(driver, canvas, 1, 1.5)
            click_at(driver, canvas, 9, 5.5)
            added = [c for c in graph_of(e)["corridors"] if {c["from"], c["to"]} == {"sw", "ne"}]
            check(len(added) == 1 and added[0]["width"] == 1.5, f"one corridor sw-ne of the toolbar's width: {added}")
            issues_with = driver.find_element(By.ID, "issues-title").text

            # undo it
            driver.find_element(By.ID, "undo").click()
            settle(driver)
            check(len(graph_of(e)["corridors"]) == 4, "undo removed the corridor")
            check(driver.find_element(By.ID, "issues-title").text.startswith("Issues:"), issues_with)

            # save
            driver.find_element(By.ID, "save").click()
            settle(driver)
            session = e.get("/api/session")[1]
            check(not session["dirty"], f"saved: {session}")
            driver.save_screenshot(os.path.join(WORK, "browser-test.png"))
        finally:
            driver.quit()
    info = json.loads(subprocess.run([ROUTEGRAPH, "info", path, "--json"], capture_output=True, text=True, check=True).stdout)
    check(info["nodes"] == 4 and info["physical_corridors"] == 4, f"the saved file: {info}")
    saved = {n.get("id"): n for n in ET.parse(path).getroot().iter("node")}
    check(abs(float(saved["se"].get("y")) - 2.3) < 0.05, f"the saved se: {saved['se'].attrib}")


run([("drag, draw, undo, save", test_drag_draw_undo_save)])
