#!/usr/bin/env python3
"""Solves the paper's pendulum and cart-pole with DIRTRAN and with DIRTREL (both robust
constraint rules with the default inner solver, and the paper rule with the projected one) and
prints docs/results.md's first table.

Usage: scripts/core_results.py [--build build] [--repeats 3]

Each case is solved `repeats` times; the table gives the median wall time of the solve
(solution.json's solve_seconds: DIRTREL's includes its DIRTRAN warm start) and everything
else of the last run (identical across runs: the solver is deterministic). l_W is recomputed
by Algorithm 1 on the nominal trajectory, with the same weights for both methods.
"""
import argparse
import os
import statistics
import tempfile

from dirtrel_runs import PROJECTED, ROOT, solve


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    cases = []
    for name, problem in (("pendulum", "data/problems/pendulum.yaml"),
                          ("cart-pole", "data/problems/cartpole.yaml")):
        cases += [(name, problem, ["--method=dirtran"]),
                  (name, problem, ["--method=dirtrel", "--robust_rule=paper"]),
                  (name, problem, ["--method=dirtrel", "--robust_rule=support"]),
                  (name, problem, ["--method=dirtrel", "--robust_rule=paper"] + PROJECTED)]
    print("| problem | method | rule | inner solver | integrator | N | converged | T (s) | "
          "outer | inner | "
          "max defect | max abs(u) | max abs(u_i), i >= 2 | l_W (Algorithm 1) | "
          "solve time (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name, problem, extra in cases:
            times = []
            for k in range(args.repeats):
                s = solve(args.build, os.path.join(ROOT, problem),
                          os.path.join(tmp, name + str(k)), extra)
                times.append(s["solve_seconds"])
            umax = max(abs(v) for row in s["u"] for v in row)
            umax2 = max(abs(v) for row in s["u"][1:] for v in row)
            rule = s["robust_rule"] if s["method"] == "dirtrel" else "-"
            inner = s["inner_solver"] or "-"
            print(f"| {name} | {s['method']} | {rule} | {inner} | {s['integrator']} | {s['N']} | "
                  f"{str(s['converged']).lower()} | {s['h'] * (s['N'] - 1):.4f} | "
                  f"{s['outer_iterations']} | {s['inner_iterations']} | "
                  f"{s['max_defect']:.1e} | {umax:.3f} | {umax2:.3f} | "
                  f"{s['cost']['robust_algorithm1']:.4g} | {statistics.median(times):.3f} |",
                  flush=True)


if __name__ == "__main__":
    main()
