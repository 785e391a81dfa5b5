#!/usr/bin/env python3
"""Cart-pole multi-start: does another local optimum give DIRTREL the paper's friction margin?

Usage: scripts/cartpole_multistart.py [--build build] [--out out/multistart]

The paper's DIRTREL cart-pole plan takes one more swing than its DIRTRAN plan (Fig. 5); ours,
started from the default linear guess, does not. This script solves both methods from several
initial guesses and lets each method keep the start with the lowest value of *its own*
objective (DIRTRAN: the nominal cost; DIRTREL: nominal + l_W), among the starts that converged.
The closed-loop margin never enters the choice. It then sweeps the Coulomb friction mu of every
plan in one dirtrel_simulate run (identical plant, criterion and grid) and prints a table;
OUT/kept/ has the two kept plans' comparison (compare.png, Fig. 5) and sweep (sweep.png).

Starts: the problem file's linear guess, and swing guesses
    theta(t) = pi t / T - a sin(2 pi k t / T) sin(pi t / T),   cart at rest at 0,
with thetadot its derivative and u = 0, for (a, k) in SWINGS. For each start DIRTRAN is solved
from the guess and DIRTREL is warm-started from that DIRTRAN solution (what --method=dirtrel
does by itself from the default guess).
"""
import argparse
import json
import math
import os
import sys

from dirtrel_runs import ROOT, pumping_swings, solve, sweep_boundaries

PROBLEM = os.path.join(ROOT, "data", "problems", "cartpole.yaml")
SWINGS = [(1.0, 1.0), (1.0, 2.0), (2.0, 1.0), (2.0, 1.5), (2.0, 2.0)]


def swing_guess(path, N, T, a, k):
    """Writes a solution.json-format initial guess (status "initial guess") for the swing."""
    h = T / (N - 1)

    def theta(t):
        return math.pi * t / T - a * math.sin(2 * math.pi * k * t / T) * math.sin(math.pi * t / T)

    def rate(t):
        w, v = 2 * math.pi * k / T, math.pi / T
        return (math.pi / T - a * (w * math.cos(w * t) * math.sin(v * t)
                                   + v * math.sin(w * t) * math.cos(v * t)))

    zeros = lambda r, c: [[0.0] * c for _ in range(r)]
    guess = {
        "format": "dirtrel.solution/1", "robot": "cartpole", "method": "dirtran",
        "integrator": "midpoint", "N": N, "nx": 4, "nu": 1, "nw": 1, "h": h,
        "t": [i * h for i in range(N)],
        "x": [[0.0, theta(i * h), 0.0, rate(i * h)] for i in range(N)],
        "u": [[0.0] for _ in range(N - 1)],
        "K": [zeros(1, 4) for _ in range(N - 1)], "P": [zeros(4, 4) for _ in range(N)],
        "cost": {"total": None, "nominal": None, "robust": None,
                 "robust_algorithm1": None},
        "max_defect": None, "max_violation": None, "converged": False,
        "status": "initial guess", "outer_iterations": 0, "inner_iterations": 0,
        "solve_seconds": 0.0,
        "parameters": {}, "state_names": ["x", "theta", "xdot", "thetadot"],
        "input_names": ["force"], "disturbance_names": ["cart_force"], "D": [], "E1": [],
        "Q": [], "R": [], "QN": [], "Ql": [], "Rl": [], "QNl": [], "robust_rule": "",
        "history": []}
    with open(path, "w") as f:
        json.dump(guess, f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "multistart"))
    args = ap.parse_args()
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    with open(PROBLEM) as f:
        text = f.read()
    N = int(next(l.split(":")[1].split("#")[0] for l in text.splitlines()
                 if l.startswith("knots:")))

    starts = [("linear", None)] + [(f"swing a={a:g} k={k:g}", (a, k)) for a, k in SWINGS]
    runs = []
    for i, (name, swing) in enumerate(starts):
        d = os.path.join(out, f"start{i}")
        flags = []
        if swing is not None:
            os.makedirs(d, exist_ok=True)
            guess = os.path.join(d, "guess.json")
            swing_guess(guess, N, 5.0, *swing)
            flags = ["--initial_guess=" + guess]
        # DIRTRAN with DIRTREL's warm-start solver (docs/results.md measured it so).
        a = solve(args.build, PROBLEM, os.path.join(d, "dirtran"),
                  ["--method=dirtran", "--nlp_solver=augmented_lagrangian"] + flags)
        b = solve(args.build, PROBLEM, os.path.join(d, "dirtrel"),
                  ["--method=dirtrel", "--initial_guess=" + os.path.join(d, "dirtran",
                                                                         "solution.json")])
        runs.append({"name": name, "dir": d, "dirtran": a, "dirtrel": b})
        print(f"{name}: DIRTRAN {a['status']} nominal {a['cost']['nominal']:.3f}; DIRTREL "
              f"{b['status']} total {b['cost']['total']:.3f}", flush=True)

    def pick(method, key):
        ok = [k for k, r in enumerate(runs) if r[method]["converged"]]
        return min(ok, key=lambda k: runs[k][method]["cost"][key]) if ok else None

    chosen = {"dirtran": pick("dirtran", "nominal"), "dirtrel": pick("dirtrel", "total")}

    # One sweep over every plan.
    solutions, labels = [], []
    for k, r in enumerate(runs):
        for method in ("dirtran", "dirtrel"):
            solutions.append(os.path.join(r["dir"], method, "solution.json"))
            labels.append(f"{method}{k}")
    boundary = sweep_boundaries(args.build, PROBLEM, solutions, labels,
                                os.path.join(out, "sweep"))

    # The two kept plans side by side (Fig. 5) and their sweep plot.
    if chosen["dirtran"] is not None and chosen["dirtrel"] is not None:
        kept = [os.path.join(runs[chosen[m]]["dir"], m, "solution.json")
                for m in ("dirtran", "dirtrel")]
        sweep_boundaries(args.build, PROBLEM, kept, ["dirtran", "dirtrel"],
                         os.path.join(out, "kept"), extra=["--compare"])

    fmt = lambda v: "none" if v is None else f"{v:.3f}"
    print()
    print("| start | DIRTRAN nominal cost | pumping swings | mu margin | DIRTREL total "
          "(nominal + l_W) | pumping swings | max abs(u) | mu margin |")
    print("|---|---|---|---|---|---|---|---|")
    for k, r in enumerate(runs):
        a, b = r["dirtran"], r["dirtrel"]
        mark = lambda m, s: ("" if s["converged"] else " (not converged)") + \
            (" **kept**" if chosen[m] == k else "")
        print(f"| {r['name']} | {a['cost']['nominal']:.3f}{mark('dirtran', a)} | {pumping_swings(a)} | "
              f"{fmt(boundary[f'dirtran{k}'])} | {b['cost']['total']:.3f} "
              f"({b['cost']['nominal']:.2f} + {b['cost']['robust']:.2f}){mark('dirtrel', b)} | "
              f"{pumping_swings(b)} | {max(abs(u[0]) for u in b['u']):.2f} | "
              f"{fmt(boundary[f'dirtrel{k}'])} |")
    if chosen["dirtran"] is not None and chosen["dirtrel"] is not None:
        ta, tb = boundary[f"dirtran{chosen['dirtran']}"], boundary[f"dirtrel{chosen['dirtrel']}"]
        ratio = f"{tb / ta:.2f}" if ta else "inf"
        print(f"\nKept by objective: DIRTRAN {runs[chosen['dirtran']]['name']} (mu margin "
              f"{fmt(ta)}), DIRTREL {runs[chosen['dirtrel']]['name']} (mu margin {fmt(tb)}); "
              f"ratio {ratio}. Paper: 0.064 and 0.295.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
