#!/usr/bin/env python3
"""The reduced formulation against the lifted one, side by side in one run, as
docs/benchmarks.md's "Reduced against lifted" table: for each problem and N, DIRTRAN's solve
time (the warm start), and DIRTREL's own solve time (solution.json's dirtrel_seconds), outer
and inner iterations, l_W and convergence with --formulation=lifted (the default inner
solver, auto), --formulation=reduced (its default step, Gauss-Newton), --formulation=reduced
--inner_solver=quasi_newton and --inner_solver=interior_point (the lifted NLP solved by the
interior point), and each DIRTREL/DIRTRAN ratio. Before it,
the time per LM iteration at nx = 12 (N = 61) and nx = 14 (N = 80, data/problems/linear14.yaml,
the KUKA arm's size) for DIRTRAN and both formulations. Then dirtrel_benchmark --mode=sweep:
the reduced sweeps' times against N and nx.

Usage: scripts/benchmark_reduced.py [--build build] [--knots 51,101] [--problems pendulum,cartpole]
                                    [--skip_iteration] [--skip_table] [--skip_sweep]

The reduced formulation's linear algebra is dense in DIRTRAN's variables: its time per
iteration grows as N^3, so the default N stops at 101 (N = 201 takes minutes per case).
"""
import argparse
import os
import subprocess
import tempfile

from dirtrel_runs import ROOT, solve


# The DIRTREL runs of the table: name -> dirtrel_solve flags.
RUNS = [("lifted", ["--formulation=lifted"]),
        ("reduced", ["--formulation=reduced"]),
        ("quasi_newton", ["--formulation=reduced", "--inner_solver=quasi_newton"]),
        ("interior_point", ["--formulation=lifted", "--inner_solver=interior_point"])]


def row(problem, N, runs):
    lifted, reduced, qn, ip = (runs["lifted"], runs["reduced"], runs["quasi_newton"],
                               runs["interior_point"])
    dirtran = lifted["warm_start"]["seconds"]

    def cell(s):
        mark = "" if s["converged"] else " nc"
        return "%.3f%s (%d/%d)" % (s["dirtrel_seconds"], mark, s["outer_iterations"],
                                   s["inner_iterations"])

    return ("| %s | %d | %.3f | %s | %.1f | %s | %.1f | %s | %.1f | %s | %.1f | "
            "%.4g / %.4g / %.4g / %.4g |") % (
        problem, N, dirtran, cell(lifted), lifted["dirtrel_seconds"] / dirtran, cell(reduced),
        reduced["dirtrel_seconds"] / dirtran, cell(qn), qn["dirtrel_seconds"] / dirtran,
        cell(ip), ip["dirtrel_seconds"] / dirtran, lifted["cost"]["robust"],
        reduced["cost"]["robust"], qn["cost"]["robust"], ip["cost"]["robust"])


def iteration_rows(build, tmp, cases):
    """Time per LM iteration: DIRTRAN's (its whole solve over its inner iterations), and DIRTREL's
    first outer iteration (10 iterations from the DIRTRAN warm start, set-up included) with
    the projected inner solver in each formulation (the same Gauss-Newton step), and with the
    reduced formulation's quasi-Newton step (whose first iteration forms the Gauss-Newton
    matrix, once per inner solve)."""
    print("| problem | N | DIRTRAN ms/iteration | lifted ms/iteration | reduced ms/iteration | "
          "quasi-Newton ms/iteration | lifted/DIRTRAN | reduced/DIRTRAN | quasi-Newton/DIRTRAN |")
    print("|---|---|---|---|---|---|---|---|---|")
    flags = {"lifted": ["--formulation=lifted", "--inner_solver=projected"],
             "reduced": ["--formulation=reduced", "--inner_solver=projected"],
             "quasi_newton": ["--formulation=reduced", "--inner_solver=quasi_newton"]}
    for problem, N in cases:
        per = {}
        for f in ("lifted", "reduced", "quasi_newton"):
            s = solve(build, os.path.join(ROOT, "data", "problems", problem + ".yaml"),
                      os.path.join(tmp, "it_%s_%d_%s" % (problem, N, f)),
                      ["--method=dirtrel", "--knots=%d" % N, "--max_iterations=1",
                       "--max_inner_iterations=10"] + flags[f])
            per[f] = 1e3 * s["dirtrel_seconds"] / max(1, s["inner_iterations"])
            warm = s["warm_start"]
            per["dirtran"] = 1e3 * warm["seconds"] / max(1, warm["inner_iterations"])
        print("| %s | %d | %.2f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |" % (
            problem, N, per["dirtran"], per["lifted"], per["reduced"], per["quasi_newton"],
            per["lifted"] / per["dirtran"], per["reduced"] / per["dirtran"],
            per["quasi_newton"] / per["dirtran"]), flush=True)
    print()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--knots", default="51,101")
    ap.add_argument("--problems", default="pendulum,cartpole")
    ap.add_argument("--skip_sweep", action="store_true")
    ap.add_argument("--skip_table", action="store_true")
    ap.add_argument("--skip_iteration", action="store_true")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        if not args.skip_iteration:
            iteration_rows(args.build, tmp, [("linear12", 61), ("linear14", 80)])
        if args.skip_table:
            args.problems = ""
        else:
            print("| problem | N | DIRTRAN s | lifted s (outer/inner) | lifted/DIRTRAN | "
                  "reduced s (outer/inner) | reduced/DIRTRAN | quasi-Newton s (outer/inner) | "
                  "quasi-Newton/DIRTRAN | interior point s (outer/inner) | "
                  "interior point/DIRTRAN | l_W lifted / reduced / quasi-Newton / interior point |")
            print("|---|---|---|---|---|---|---|---|---|---|---|---|")
        for problem in filter(None, args.problems.split(",")):
            for N in [int(k) for k in args.knots.split(",")]:
                runs = {}
                for f, flags in RUNS:
                    runs[f] = solve(args.build, os.path.join(ROOT, "data", "problems", problem + ".yaml"),
                                    os.path.join(tmp, "%s_%d_%s" % (problem, N, f)),
                                    ["--method=dirtrel", "--knots=%d" % N] + flags)
                print(row(problem, N, runs), flush=True)
    print("\n(nc = not converged; times in seconds; the lifted runs use the default inner solver, "
          "auto.)\n", flush=True)
    if not args.skip_sweep:
        subprocess.run([os.path.join(args.build, "bin", "dirtrel_benchmark"), "--mode=sweep"],
                       check=True, cwd=ROOT)


if __name__ == "__main__":
    main()
