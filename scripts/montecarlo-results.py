#!/usr/bin/python3
"""Pass rates of the shipped Monte Carlo studies, as a Markdown table, from a real run.

    build/fdyn batch data/studies/montecarlo_*.yaml --out out      # or scripts/run-all.sh
    scripts/montecarlo-results.py out [--update-docs]

Reads OUT/<study>/summary.json (a study run with its own `--out OUT/<study>` works the same) for every data/studies/montecarlo_*.yaml and prints, per study,
the pass rate of each limited metric with its Wilson 95 % interval, and the rate of runs that met
every limit. With --update-docs the table replaces the block between the markers
<!-- montecarlo-results:begin --> and <!-- montecarlo-results:end --> in docs/montecarlo.md.
"""
import argparse
import glob
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from docblock import replace_block  # noqa: E402
BEGIN, END = "<!-- montecarlo-results:begin -->", "<!-- montecarlo-results:end -->"


def pct(x):
    return "%.1f %%" % (100 * x)


def lim(m):
    p = []
    if "limit_min" in m:
        p.append("≥ %g" % m["limit_min"])
    if "limit_max" in m:
        p.append("≤ %g" % m["limit_max"])
    unit = m.get("unit", "")
    return ", ".join(p) + (" " + unit if unit not in ("", "-", "1") else "")


def table(out):
    lines = []
    for f in sorted(glob.glob(os.path.join(ROOT, "data", "studies", "montecarlo_*.yaml"))):
        stem = os.path.splitext(os.path.basename(f))[0]
        p = os.path.join(out, stem, "summary.json")
        if not os.path.isfile(p):
            sys.exit("montecarlo-results: %s missing (run the study first)" % p)
        s = json.load(open(p))
        a = s["all_limits"]
        disp = ", ".join(d["name"] for d in s["dispersions"])
        lines.append("**%s** (`data/studies/%s.yaml`): %d runs, seed %d, dispersed: %s; %d failed to complete. "
                     "Every limit met in %d runs: **%s** (95 %%: %s–%s)." %
                     (s["title"], stem, s["runs"], s["seed"], disp, s["failed"], a["pass"], pct(a["rate"]),
                      pct(a["ci95"][0]), pct(a["ci95"][1])))
        lines.append("")
        lines.append("| metric | limit | within | pass rate | 95 % interval | p50 | p95 | p99 |")
        lines.append("|---|---|---|---|---|---|---|---|")
        for name, m in s["metrics"].items():
            if "limit" not in m:
                continue
            L = m["limit"]
            lines.append("| %s | %s | %d / %d | %s | %s–%s | %.4g | %.4g | %.4g |" %
                         (name, lim(m), L["pass"], L["of"], pct(L["rate"]), pct(L["ci95"][0]), pct(L["ci95"][1]),
                          m.get("p50", float("nan")), m.get("p95", float("nan")), m.get("p99", float("nan"))))
        lines.append("")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("--update-docs", action="store_true")
    a = ap.parse_args()
    t = table(a.out)
    if not a.update_docs:
        print(t)
        return
    doc = os.path.join(ROOT, "docs", "montecarlo.md")
    replace_block(doc, BEGIN, END, t)
    print("updated " + doc)


if __name__ == "__main__":
    main()
