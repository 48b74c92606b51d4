#!/usr/bin/env python3
"""Step policy of the tiltrotor flight cases: their metrics at candidate RK4 steps against a fine step.

Runs each case (default: the five shipped cases and their turbulence variants) at the reference
step and at each candidate step (the same scenario otherwise, overriding `integrator.step`), and
prints, per step, the largest change of a metric as a fraction of the magnitude of its stated limit
(the scenario's own `limit`, or, for a turbulence variant, the still-air case's), the metric it
occurs in, the largest change of a metric without a limit, and the derivative evaluations per
simulated second. Uses the Python module (build/python).

Prints Markdown (docs/tiltrotor.md shows it: bench/update_docs.py).
Usage: bench/step_policy.py [--steps 0.01 0.005] [--reference 0.002] [--threads 2] [--out FILE]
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
    ap.add_argument("--steps", type=float, nargs="+", default=[0.01, 0.005], help="candidate RK4 steps [s]")
    ap.add_argument("--reference", type=float, default=0.002, help="reference RK4 step [s]")
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--cases", nargs="+", default=None, help="scenario stems (default: five cases and turbulence)")
    ap.add_argument("--out", default=None, help="also write the report to this file (atomically)")
    a = ap.parse_args()
    stems = a.cases or [c + v for c in CASES for v in ("", "_turbulence")]
    path = lambda s: os.path.join(repo, "data", "scenarios", s + ".yaml")
    steps = [a.reference] + a.steps
    jobs = [(path(s), {"integrator.step": h, "integrator.method": "rk4"}) for h in steps for s in stems]
    results = fdyn.run_many(jobs, threads=a.threads)
    res = {(h, s): results[i * len(stems) + j] for i, h in enumerate(steps) for j, s in enumerate(stems)}
    # Limits: the case's own, or those of the still-air case for a variant without limits.
    limits = {}
    for s in stems:
        base = s.replace("_turbulence", "")
        src = res.get((a.reference, base), res[(a.reference, s)]).metrics
        own = res[(a.reference, s)].metrics
        limits[s] = {k: (limit_of(own[k]) or (limit_of(src[k]) if k in src else None)) for k in own}

    lines = []
    out = lines.append
    out(f"Every metric of {len(stems)} flight cases ({', '.join(f'`{x}`' for x in stems)}) at each RK4 step against RK4 {1000 * a.reference:g} ms:")
    out("")
    out("| step | steps/rev at 80 rad/s | evaluations per simulated s | largest change / limit | in | largest change, metric without limit |")
    out("|---|---|---|---|---|---|")
    detail = []
    for h in a.steps:
        worst, worst_at, free, free_at, evals, sim = 0.0, "-", 0.0, "-", 0, 0.0
        for s in stems:
            r, ref = res[(h, s)], res[(a.reference, s)]
            evals += r.summary["derivative_evaluations"]
            sim += r.summary["simulated_time_s"]
            for k, m in ref.metrics.items():
                d = abs(r.metrics[k]["value"] - m["value"])
                lim = limits[s].get(k)
                if lim:
                    if d / lim > worst:
                        worst, worst_at = d / lim, f"{s}: {k} ({m['value']:.4g} -> {r.metrics[k]['value']:.4g} {m.get('unit', '')})"
                    if d / lim > 0.002:
                        detail.append(f"- {1000 * h:g} ms, {s}: {k} {m['value']:.6g} -> {r.metrics[k]['value']:.6g} {m.get('unit', '')}"
                                      f" ({100 * d / lim:.2f} % of the limit {lim:g})")
                elif d > free:
                    free, free_at = d, f"{s}: {k} {d:.3g} {m.get('unit', '')}"
        out(f"| {1000 * h:g} ms | {2 * 3.141592653589793 / (80 * h):.1f} | {evals / sim:.0f} | {100 * worst:.2f} % | {worst_at} | {free_at} |")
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
