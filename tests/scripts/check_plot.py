#!/usr/bin/python3
"""`fdyn plot` on the report fixtures (CTest: tests/scripts/report.cmake).

  check_plot.py FDYN FIXTURES_DIR WORK_DIR

Runs `fdyn plot` on the tiltrotor run fixture (PNG + SVG), the high-alpha study fixture
(PNG) and a fresh `fdyn trim-map` folder (corridor + power figures) and checks that the paper-style figures exist: non-trivial PNG files, SVGs whose text
(kept as text) carries the axis labels with units; and that a missing folder is bad input.
"""
import os
import shutil
import subprocess
import sys


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


fdyn, fixtures, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
cases = {
    "tiltrotor": ("png,svg", ["tiltrotor_time_history", "tiltrotor_trajectory_3d", "tiltrotor_controls",
                              "tiltrotor_rotors", "corridor", "splane"]),
    "high_alpha": ("png", ["run_alpha_6p5_states", "run_trim_states", "runs_compare", "eigen_real_alpha_6p5",
                           "hurwitz_alpha_6p5", "splane"]),
}
for case, (fmts, figures) in cases.items():
    src = os.path.join(fixtures, case)
    dst = os.path.join(work, case)
    shutil.copytree(src, dst)
    r = subprocess.run([fdyn, "plot", dst, "--formats", fmts], capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        fail("fdyn plot %s exited %d: %s" % (case, r.returncode, r.stderr))
    for name in figures:
        for fmt in fmts.split(","):
            p = os.path.join(dst, "figures", "%s.%s" % (name, fmt))
            if not os.path.isfile(p):
                fail("missing figure %s" % p)
            data = open(p, "rb").read()
            if fmt == "png" and (not data.startswith(b"\x89PNG") or len(data) < 10000):
                fail("%s is not a plausible PNG (%d bytes)" % (p, len(data)))
            if fmt == "svg" and b"<svg" not in data:
                fail("%s is not an SVG" % p)
svg = open(os.path.join(work, "tiltrotor", "figures", "tiltrotor_time_history.svg"), encoding="utf-8").read()
for label in ("V (km/h)", "H (m)", "δ (deg)", "ϑ (deg)", "t (s)", "conversion start/end", "220 km/h"):
    if label not in svg:
        fail("time-history figure lacks the label %r" % label)
# A `fdyn trim-map` folder (default grid V 0..100 m/s x delta 0..90 deg): every cell must be
# trimmed or carry a named limit (no "solver_failure"), and `fdyn plot` must draw the corridor and
# the power curves (PNG + SVG, non-empty).
tm = os.path.join(work, "trim_map")
vehicle = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data", "vehicles",
                       "tiltrotor_paper000.yaml")
r = subprocess.run([fdyn, "trim-map", vehicle, "-q", "--out", tm], capture_output=True, text=True, timeout=300)
if r.returncode != 0:
    fail("fdyn trim-map exited %d: %s" % (r.returncode, r.stderr))
import csv  # noqa: E402
statuses = [row["status"] for row in csv.DictReader(open(os.path.join(tm, "trim_map.csv"), newline=""))]
if len(statuses) != 77 or "solver_failure" in statuses:
    fail("trim map: expected 77 cells, none a solver failure: %s" % statuses)
r = subprocess.run([fdyn, "plot", tm, "--formats", "png,svg"], capture_output=True, text=True, timeout=300)
if r.returncode != 0:
    fail("fdyn plot (trim map) exited %d: %s" % (r.returncode, r.stderr))
for name in ("trim_corridor", "trim_power"):
    for fmt in ("png", "svg"):
        p = os.path.join(tm, "figures", "%s.%s" % (name, fmt))
        if not os.path.isfile(p) or os.path.getsize(p) < 5000:
            fail("missing or empty trim-map figure %s" % p)
svg = open(os.path.join(tm, "figures", "trim_corridor.svg"), encoding="utf-8").read()
for label in ("V (m/s)", "δ nacelle (deg)", "corridor boundary", "control limit", "no trim: wing stall"):
    if label not in svg:
        fail("corridor figure lacks %r" % label)
if "installed power" not in open(os.path.join(tm, "figures", "trim_power.svg"), encoding="utf-8").read():
    fail("power figure lacks the installed-power line")
r = subprocess.run([fdyn, "plot", os.path.join(work, "missing")], capture_output=True, text=True, timeout=60)
if r.returncode != 2:
    fail("a missing folder must be bad input (exit 2), got %d" % r.returncode)
print("OK")
