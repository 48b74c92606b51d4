#!/usr/bin/env python3
"""The five paper-000 flight cases flown with the full hub kinematics of eq. 3 (the vehicle file's
default, `rotors.hub_acceleration: full`) and with the simplified gravity-only form
(`gravity_only`: omega-dot = 0, specific force -g), side by side as a Markdown table.

Usage: scripts/hub_acceleration_table.py [FDYN] > table.md   (FDYN default build/fdyn)
Runs `fdyn run` ten times (about 10 s wall in Release) on a temporary copy of data/.
"""
import json
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
CASES = ["tiltrotor_case1_conversion", "tiltrotor_case2_box", "tiltrotor_case3_turns",
         "tiltrotor_case4_spirals", "tiltrotor_case5_hover_climb"]


def run_all(fdyn, data, out):
    res = {}
    for c in CASES:
        d = out / c
        # the extended law's cases (the table predates the paper's law as the default)
        subprocess.run([fdyn, "run", str(data / "scenarios" / f"{c}_extended.yaml"), "--out", str(d), "--quiet"],
                       check=False)
        with open(d / "summary.json") as f:
            res[c] = json.load(f).get("metrics", {})
    return res


def main():
    fdyn = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "build" / "fdyn")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        full_data = ROOT / "data"
        simple_data = tmp / "data"
        shutil.copytree(full_data, simple_data)
        veh = simple_data / "vehicles" / "tiltrotor_paper000.yaml"
        text = veh.read_text()
        text, n = re.subn(r"hub_acceleration:\s*full", "hub_acceleration: gravity_only", text)
        if n != 1:
            sys.exit(f"{veh}: expected one 'hub_acceleration: full' line")
        veh.write_text(text)
        full = run_all(fdyn, full_data, tmp / "full")
        simple = run_all(fdyn, simple_data, tmp / "simple")
    print("| case | metric | unit | full eq. 3 | gravity only | limit |")
    print("|---|---|---|---|---|---|")
    for c in CASES:
        for name in sorted(full[c]):
            m, s = full[c][name], simple[c].get(name, {})
            lim = []
            if "limit_min" in m:
                lim.append(f"≥ {m['limit_min']:g}")
            if "limit_max" in m:
                lim.append(f"≤ {m['limit_max']:g}")
            lim_s = " ".join(lim)
            fv = m.get("value")
            sv = s.get("value")
            def fmt(v):
                if not isinstance(v, (int, float)):
                    return str(v)
                return "0" if abs(v) < 1e-9 else f"{v:.4g}"
            print(f"| {c.replace('tiltrotor_', '')} | {name} | {m.get('unit', '')} | {fmt(fv)} | {fmt(sv)} | {lim_s} |")


if __name__ == "__main__":
    main()
