#!/usr/bin/env python3
"""The reduced formulation against the lifted one, side by side in one run, as
docs/benchmarks.md's "Reduced against lifted" table: for each problem and N, DIRTRAN's solve
time (the warm start), and DIRTREL's own solve time (solution.json's dirtrel_seconds), outer
and inner iterations, l_W and convergence with --formulation=lifted (the default inner
solver, auto) and --formulation=reduced, and each DIRTREL/DIRTRAN ratio. Then
dirtrel_benchmark --mode=sweep: the reduced sweeps' times against N and nx.

Usage: scripts/benchmark_reduced.py [--build build] [--knots 51,101] [--problems pendulum,cartpole]
                                    [--skip_sweep]

The reduced formulation's linear algebra is dense in DIRTRAN's variables: its time per
iteration grows as N^3, so the default N stops at 101 (N = 201 takes minutes per case).
"""
import argparse
import os
import subprocess
import tempfile

from dirtrel_runs import ROOT, solve


def row(problem, N, runs):
    lifted, reduced = runs["lifted"], runs["reduced"]
    dirtran = lifted["warm_start"]["seconds"]

    def cell(s):
        mark = "" if s["converged"] else " nc"
        return "%.3f%s (%d/%d)" % (s["dirtrel_seconds"], mark, s["outer_iterations"],
                                   s["inner_iterations"])

    return "| %s | %d | %.3f | %s | %.1f | %s | %.1f | %.4g / %.4g |" % (
        problem, N, dirtran, cell(lifted), lifted["dirtrel_seconds"] / dirtran, cell(reduced),
        reduced["dirtrel_seconds"] / dirtran, lifted["cost"]["robust"], reduced["cost"]["robust"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--knots", default="51,101")
    ap.add_argument("--problems", default="pendulum,cartpole")
    ap.add_argument("--skip_sweep", action="store_true")
    args = ap.parse_args()
    print("| problem | N | DIRTRAN s | lifted s (outer/inner) | lifted/DIRTRAN | "
          "reduced s (outer/inner) | reduced/DIRTRAN | l_W lifted / reduced |")
    print("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for problem in args.problems.split(","):
            for N in [int(k) for k in args.knots.split(",")]:
                runs = {}
                for f in ("lifted", "reduced"):
                    runs[f] = solve(args.build, os.path.join(ROOT, "data", "problems", problem + ".yaml"),
                                    os.path.join(tmp, "%s_%d_%s" % (problem, N, f)),
                                    ["--method=dirtrel", "--knots=%d" % N, "--formulation=" + f])
                print(row(problem, N, runs), flush=True)
    print("\n(nc = not converged; times in seconds; the lifted runs use the default inner solver, "
          "auto.)\n", flush=True)
    if not args.skip_sweep:
        subprocess.run([os.path.join(args.build, "bin", "dirtrel_benchmark"), "--mode=sweep"],
                       check=True, cwd=ROOT)


if __name__ == "__main__":
    main()
