"""Takes the README's screenshot: `routegraph edit` over a map in headless Chromium.

usage: /usr/bin/python3 screenshot.py ROUTEGRAPH GRAPH MAP.yaml OUT.png [--heat]
e.g.   ... build/editor-cli/routegraph out/gdc-2.rgx ../shared/data/maps/gdc-2.yaml docs/images/editor-gdc.png
Works on a copy of GRAPH; only 127.0.0.1 is contacted.
"""
import os
import shutil
import sys
import tempfile

from editor_harness import Editor, chromium, settle

routegraph, graph, map_yaml, out = sys.argv[1:5]
with tempfile.TemporaryDirectory() as folder:
    copy = os.path.join(folder, os.path.basename(graph))
    shutil.copy(graph, copy)
    with Editor(routegraph, copy, "--map", map_yaml) as e:
        driver = chromium(shutil.which("chromium"), shutil.which("chromedriver"), 1400, 860)
        try:
            driver.get(e.url)
            settle(driver)
            if "--heat" in sys.argv:
                driver.find_element("id", "show-heat").click()
                settle(driver)
            # select the first issue's element, as a user fixing the graph would
            driver.execute_script("const li = document.querySelector('#issue-list li[data-index]'); if (li) li.click();")
            settle(driver)
            driver.execute_script("editor.fitAll()")
            settle(driver)
            driver.save_screenshot(out)
        finally:
            driver.quit()
print("wrote", out)
