#!/usr/bin/env python3
"""Step policy of the tiltrotor flight cases: their metrics at candidate integrators against a fine step.

Runs each case (default: the five shipped cases and their turbulence variants) with the reference
integrator (RK4 at a fine step) and with each candidate METHOD:STEP (the fixed-step methods rk4 and
rk5; the same scenario otherwise, overriding `integrator.method` and `integrator.step`), and
prints, per candidate, the largest change of a metric as a fraction of the magnitude of its stated limit
(the scenario's own `limit`, or, for a turbulence variant, the still-air case's), the metric it
occurs in, the largest change of a metric without a limit, and the derivative evaluations per
simulated second. Uses the Python module (build/python).

Prints Markdown (docs/tiltrotor.md shows it: bench/update_docs.py).
Usage: bench/step_policy.py [--candidates rk4:0.01 rk4:0.005 rk5:0.01] [--reference 0.002] [--threads 2] [--out FILE]
"""
import argparse
import os
import sys
import tempfile

repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(repo, os.environ.get("BUILD_DIR", "build"), "python"))
import fdyn  # noqa: E402

CASES = ["tiltrotor_case1_conversion", "tiltrotor_case2_box", "tiltrotor_case3_turns",
         "tiltrotor_case4_spirals", "tiltrotor_case5_hover_climb"]


def limit_of(m):
    """Magnitude of a metric's stated limit (the larger of max and min), or None."""
    vals = [abs(m[k]) for k in ("limit_max", "limit_min") if k in m]
    return max(vals) if vals else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--candidates", nargs="+", default=["rk4:0.01", "rk4:0.005", "rk5:0.01"],
                    help="candidate integrators METHOD:STEP (step in s)")
    ap.add_argument("--reference", type=float, default=0.002, help="reference RK4 step [s]")
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--cases", nargs="+", default=None, help="scenario stems (default: five cases and turbulence)")
    ap.add_argument("--out", default=None, help="also write the report to this file (atomically)")
    a = ap.parse_args()
    stems = a.cases or [c + v for c in CASES for v in ("", "_turbulence")]
    path = lambda s: os.path.join(repo, "data", "scenarios", s + ".yaml")
    def parse(c):
        method, _, step = c.partition(":")
        if method not in ("rk4", "rk5") or not step:
            ap.error(f"candidate '{c}': expected METHOD:STEP with METHOD rk4 or rk5")
        return method, float(step)
    ref = ("rk4", a.reference)
    cands = [parse(c) for c in a.candidates]
    configs = [ref] + cands
    jobs = [(path(s), {"integrator.step": h, "integrator.method": m}) for m, h in configs for s in stems]
    results = fdyn.run_many(jobs, threads=a.threads)
    res = {(c, s): results[i * len(stems) + j] for i, c in enumerate(configs) for j, s in enumerate(stems)}
    name = lambda c: f"{c[0].upper()} {1000 * c[1]:g} ms"
    # Limits: the case's own, or those of the still-air case for a variant without limits.
    limits = {}
    for s in stems:
        base = s.replace("_turbulence", "")
        src = res.get((ref, base), res[(ref, s)]).metrics
        own = res[(ref, s)].metrics
        limits[s] = {k: (limit_of(own[k]) or (limit_of(src[k]) if k in src else None)) for k in own}

    lines = []
    out = lines.append
    out(f"Every metric of {len(stems)} flight cases ({', '.join(f'`{x}`' for x in stems)}) with each integrator against {name(ref)}:")
    out("")
    out("| integrator | steps/rev at 80 rad/s | evaluations per simulated s | largest change / limit | in | largest change, metric without limit |")
    out("|---|---|---|---|---|---|")
    detail = []
    for c in cands:
        h = c[1]
        worst, worst_at, free, free_at, evals, sim = 0.0, "-", 0.0, "-", 0, 0.0
        for s in stems:
            r, rr = res[(c, s)], res[(ref, s)]
            evals += r.summary["derivative_evaluations"]
            sim += r.summary["simulated_time_s"]
            for k, m in rr.metrics.items():
                d = abs(r.metrics[k]["value"] - m["value"])
                lim = limits[s].get(k)
                if lim:
                    if d / lim > worst:
                        worst, worst_at = d / lim, f"{s}: {k} ({m['value']:.4g} -> {r.metrics[k]['value']:.4g} {m.get('unit', '')})"
                    if d / lim > 0.002:
                        detail.append(f"- {name(c)}, {s}: {k} {m['value']:.6g} -> {r.metrics[k]['value']:.6g} {m.get('unit', '')}"
                                      f" ({100 * d / lim:.2f} % of the limit {lim:g})")
                elif d > free:
                    free, free_at = d, f"{s}: {k} {d:.3g} {m.get('unit', '')}"
        out(f"| {name(c)} | {2 * 3.141592653589793 / (80 * h):.1f} | {evals / sim:.0f} | {100 * worst:.2f} % | {worst_at} | {free_at} |")
    out("")
    out("Changes above 0.2 % of a limit:")
    out("")
    lines.extend(detail or ["(none)"])
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if a.out:
        d = os.path.dirname(os.path.abspath(a.out))
        fd, tmp = tempfile.mkstemp(dir=d, prefix=".step_policy.")
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.replace(tmp, a.out)


if __name__ == "__main__":
    main()
