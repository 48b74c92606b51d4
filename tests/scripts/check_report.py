#!/usr/bin/python3
"""Renders a report in headless Chromium and checks it (CTest: tests/scripts/report.cmake).

  check_report.py FDYN CHROMIUM FIXTURE_DIR WORK_DIR [--min-plots N] [--runs N]

Copies FIXTURE_DIR to WORK_DIR, runs `FDYN report WORK_DIR --exports`, checks that report.html is
self-contained (no external scripts, styles or images), then loads report.html#selftest in
headless Chromium (fresh profile, no network services) with --dump-dom. The page's self-test
writes its result into <pre id="fdyn-selftest">: every canvas (uPlot plots, s-plane and other
x-y plots, the WebGL 3D view) must show its data colours, and no error may have reached the
console (errors, unhandled rejections, console.error). Fails otherwise.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("fdyn")
    ap.add_argument("chromium")
    ap.add_argument("fixture")
    ap.add_argument("work")
    ap.add_argument("--min-plots", type=int, default=1)
    ap.add_argument("--runs", type=int, default=1)
    ap.add_argument("--sections", default="", help="comma-separated section ids that must exist")
    ap.add_argument("--webgl", type=int, default=1, help="WebGL 3D views expected (0 for a Monte Carlo study page)")
    ap.add_argument("--first", default="", help="id of the section the page must open on")
    ap.add_argument("--collapsed", default="", help="id of a section that must hold a closed <details>")
    a = ap.parse_args()

    shutil.rmtree(a.work, ignore_errors=True)
    shutil.copytree(a.fixture, a.work)
    r = subprocess.run([a.fdyn, "report", a.work, "--exports"], capture_output=True, text=True, timeout=60)
    if r.returncode != 0:
        fail("fdyn report exited %d: %s" % (r.returncode, r.stderr))
    page = os.path.join(a.work, "report.html")
    html = open(page, encoding="utf-8").read()
    # self-contained: no external resources referenced by elements
    ext = re.findall(r'<(?:script|link|img|iframe)[^>]+(?:src|href)\s*=\s*["\'](?:https?:)?//', html, re.I)
    if ext:
        fail("report references external resources: %s" % ext[:3])
    if "__FDYN_REPORT_DATA__" in html:
        fail("data marker not replaced")

    profile = tempfile.mkdtemp(prefix="fdyn-chromium-")
    try:
        cmd = [a.chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
               "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-default-apps",
               "--disable-extensions", "--user-data-dir=" + profile,
               # WebGL on the CPU (SwiftShader), as no GPU is used
               "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
               "--window-size=1400,1000", "--virtual-time-budget=10000",
               "--enable-logging=stderr", "--v=0",
               "--dump-dom", "file://" + os.path.abspath(page) + "#selftest"]
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    m = re.search(r'<pre id="fdyn-selftest">([^<]*)</pre>', r.stdout)
    if not m:
        fail("no self-test result in the DOM (the page did not finish); chromium exit %d, stderr tail:\n%s"
             % (r.returncode, r.stderr[-2000:]))
    res = json.loads(m.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    # console errors as Chromium logged them (uncaught exceptions appear there too)
    console_errors = [l for l in r.stderr.splitlines() if "CONSOLE" in l and ("Uncaught" in l or ":ERROR:" in l)]
    print("self-test: %d canvases (%d plots, %d WebGL), runs %d, sections %s"
          % (res["canvases"], res["plots"], res["webgl"], res["runs"], ",".join(res["sections"])))
    problems = []
    if res["errors"]:
        problems.append("console errors: %s" % res["errors"])
    if console_errors:
        problems.append("Chromium console: %s" % console_errors[:5])
    if res["failed"]:
        problems.append("canvases not rendered: %s" % res["failed"])
    if res["webgl"] != a.webgl:
        problems.append("expected %d WebGL 3D view(s), found %d" % (a.webgl, res["webgl"]))
    if a.first and (not res["sections"] or res["sections"][0] != a.first):
        problems.append("the page opens on section %s, expected %s" % (res["sections"][:1], a.first))
    if a.collapsed:
        m2 = re.search(r'<section class="group" id="%s"><details>' % re.escape(a.collapsed), r.stdout)
        if not m2:
            problems.append("section %s is not a collapsed <details>" % a.collapsed)
    if res["plots"] < a.min_plots:
        problems.append("expected at least %d plots, found %d" % (a.min_plots, res["plots"]))
    if res["runs"] != a.runs:
        problems.append("expected %d runs, found %d" % (a.runs, res["runs"]))
    for s in filter(None, a.sections.split(",")):
        if s not in res["sections"]:
            problems.append("missing section %s" % s)
    if not res.get("ok") and not problems:
        problems.append("self-test not ok: %s" % res)
    if problems:
        fail("; ".join(problems))
    print("OK")


if __name__ == "__main__":
    main()
