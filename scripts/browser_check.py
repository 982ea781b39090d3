#!/usr/bin/env python3
"""The pages of `cdpr view` and report.html opened in a real browser (headless Chromium).

For the paper's report (`cdpr study paper --quick`) and for the CoGiRo preset
(`cdpr study cogiro --quick`), each study's view.html is opened with #selftest. It must have:
- no console error;
- one line per cable and one marker per pulley of the robot;
- a picked node that shows every field of the CSV row it stands for;
- a screenshot that is not blank.
Each report.html must load with its figures inlined and its contents. Everything is written
into a temporary folder of its own, the browser's profile included.

Usage: browser_check.py CDPR_BINARY   (exit 77, a skip for CTest, when Chromium is missing)
"""
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


def browser(work, *args):
    profile = os.path.join(work, "profile")
    command = [CHROMIUM, "--headless=new", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
               "--no-first-run", "--disable-extensions", "--disable-dev-shm-usage", f"--user-data-dir={profile}", *args]
    env = dict(os.environ, HOME=work)
    return subprocess.run(command, check=True, capture_output=True, text=True, timeout=120, env=env).stdout


def selftest(work, page):
    dom = browser(work, "--virtual-time-budget=8000", "--dump-dom", f"file://{page}#selftest")
    found = re.search(r'<pre id="selftest">(\{.*?\})</pre>', dom, re.S)
    if not found:
        raise AssertionError(f"{page}: the page reported nothing (its script did not finish)")
    return json.loads(html.unescape(found.group(1)))


def distinct_colours(png):
    import matplotlib.image  # Debian's python3-matplotlib, installed by the bootstrap
    import numpy as np
    pixels = (matplotlib.image.imread(png)[:, :, :3] * 255).astype(np.uint8).reshape(-1, 3)
    return len(np.unique(pixels, axis=0))


def check_view(work, page, cables, pulleys, failures):
    report = selftest(work, page)
    name = os.path.relpath(page, work)
    if report["errors"]:
        failures.append(f"{name}: console errors {report['errors']}")
    if report["cables"] != cables or report["pulleys"] != pulleys:
        failures.append(f"{name}: {report['cables']} cable lines and {report['pulleys']} pulley markers; "
                        f"the robot has {cables} and {pulleys}")
    if not report["nodes"] or not report["picked"]:
        failures.append(f"{name}: no node to pick")
    else:
        missing = [value for value in report["row"] if value not in report["picked"]]
        if missing:
            failures.append(f"{name}: the picked node does not show its CSV row's {missing}")
    shot = os.path.join(work, os.path.basename(os.path.dirname(page)) + ".png")
    browser(work, "--window-size=1000,750", "--virtual-time-budget=8000", f"--screenshot={shot}", f"file://{page}")
    colours = distinct_colours(shot)
    if colours < 50:
        failures.append(f"{name}: the screenshot is blank ({colours} colours)")
    print(f"{name}: {report['cables']} cables, {report['pulleys']} pulleys, {report['nodes']} nodes, "
          f"picked node 1 shows its row, screenshot of {colours} colours, {len(report['errors'])} console errors")


def check_report(work, page, failures):
    dom = browser(work, "--virtual-time-budget=3000", "--dump-dom", f"file://{page}")
    name = os.path.relpath(page, work)
    figures = dom.count('src="data:image/png;base64,')
    if "<nav>" not in dom or figures == 0 or '<iframe class="view"' not in dom:
        failures.append(f"{name}: contents {'<nav>' in dom}, {figures} inlined figures, 3-D view {'<iframe' in dom}")
    print(f"{name}: loads, {figures} figures inlined, contents and the 3-D view embedded")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    if not CHROMIUM:
        print("browser check skipped: no chromium (apt-get install chromium; scripts/bootstrap.sh installs it)")
        sys.exit(77)
    cdpr = os.path.abspath(sys.argv[1])
    work = tempfile.mkdtemp(prefix="cdpr-browser-")
    failures = []
    try:
        for study, cables in (("paper", 4), ("cogiro", 8)):
            out = os.path.join(work, study)
            subprocess.run([cdpr, "study", study, "--quick", "--out", out], check=True, capture_output=True, timeout=600)
            check_view(work, os.path.join(out, "view.html"), cables, cables, failures)
            check_report(work, os.path.join(out, "report.html"), failures)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    for failure in failures:
        print("FAILED:", failure)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
