#!/usr/bin/env python3
"""Cart-pole single-start variants: which setting moves DIRTREL's friction margin?

Usage: scripts/cartpole_variants.py [--build build] [--out out/variants]

Each variant is data/problems/cartpole.yaml with the edits listed in VARIANTS (exact line
replacements, checked) and/or extra dirtrel_solve flags. For each, DIRTRAN and DIRTREL are
solved from the default start (DIRTREL warm-started from its own DIRTRAN solve) and both plans
are swept over the Coulomb friction mu = 0 .. 0.5 step 0.001 in one dirtrel_simulate run. The
success criterion is cartpole.yaml's `simulation` section (the pole's angle and rate), the same for
every variant.
"""
import argparse
import os
import sys

from dirtrel_runs import ROOT, pumping_swings, solve, sweep_boundaries

PROBLEM = os.path.join(ROOT, "data", "problems", "cartpole.yaml")
LQR_R = ("  R: [[0.1]]                   # code; paper: R: [[1]]",
         "  R: [[1]]")
WEIGHT = ("  weight: 1.0", "  weight: 10.0")
FREE_TIME = ("time: {fixed: 5.0}             # s (code: total time fixed at 5 s)",
             "time: {min: 3.0, max: 7.0}")
PAPER_COST = ("  running: {Q: {diag: [0.5, 0.5, 0.5, 0.5]}, R: [[0.05]], x_ref: [0, pi, 0, 0], "
              "time_weighted: true}",
              "  running: {Q: {diag: [1, 1, 1, 1]}, R: [[0.1]], x_ref: [0, 0, 0, 0], "
              "time_weighted: false}")

# (name, file edits, extra dirtrel_solve flags)
VARIANTS = [
    ("default", [], []),
    ("lqr.R = 1 (paper text)", [LQR_R], []),
    ("robust.weight = 10", [WEIGHT], []),
    ("lqr.R = 1, robust.weight = 10", [LQR_R, WEIGHT], []),
    ("--integrator=rk4", [], ["--integrator=rk4"]),
    ("--robust_rule=support", [], ["--robust_rule=support"]),
    ("free final time, T in [3, 7] s", [FREE_TIME], []),
    ("paper-text cost x'x + 0.1 u^2, lqr.R = 1", [PAPER_COST, LQR_R], []),
]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "variants"))
    args = ap.parse_args()
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    with open(PROBLEM) as f:
        base = f.read()

    print("| variant | DIRTRAN mu margin | DIRTREL mu margin | ratio | DIRTREL converged | "
          "DIRTREL max abs(u) | l_W DIRTRAN | l_W DIRTREL | pumping swings DIRTRAN / DIRTREL |")
    print("|---|---|---|---|---|---|---|---|---|")
    for k, (name, edits, flags) in enumerate(VARIANTS):
        text = base
        for old, new in edits:
            if text.count(old) != 1:
                sys.exit(f"{PROBLEM}: expected the line '{old}' once; update VARIANTS")
            text = text.replace(old, new)
        d = os.path.join(out, f"variant{k}")
        os.makedirs(d, exist_ok=True)
        problem = os.path.join(d, "cartpole.yaml")
        with open(problem, "w") as f:
            f.write(text)
        # DIRTRAN with DIRTREL's warm-start solver (docs/results.md measured it so).
        a = solve(args.build, problem, os.path.join(d, "dirtran"),
                  ["--method=dirtran", "--nlp_solver=augmented_lagrangian"] + flags)
        b = solve(args.build, problem, os.path.join(d, "dirtrel"), ["--method=dirtrel"] + flags)
        m = sweep_boundaries(args.build, problem,
                             [os.path.join(d, x, "solution.json") for x in ("dirtran", "dirtrel")],
                             ["dirtran", "dirtrel"], os.path.join(d, "sweep"),
                             extra=["--plot=false"])
        ratio = f"{m['dirtrel'] / m['dirtran']:.2f}" if m["dirtran"] and m["dirtrel"] else "-"
        fmt = lambda v: "none" if v is None else f"{v:.3f}"
        print(f"| {name} | {fmt(m['dirtran'])} | {fmt(m['dirtrel'])} | {ratio} | "
              f"{str(b['converged']).lower()} | {max(abs(u[0]) for u in b['u']):.2f} | "
              f"{a['cost']['robust_algorithm1']:.1f} | {b['cost']['robust_algorithm1']:.1f} | "
              f"{pumping_swings(a)} / {pumping_swings(b)} |",
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
