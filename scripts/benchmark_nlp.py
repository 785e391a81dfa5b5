#!/usr/bin/env python3
"""DIRTRAN's two NLP solvers side by side in one run, as docs/benchmarks.md's "DIRTRAN at
scale" table: the augmented-Lagrangian outer loop (--nlp_solver=augmented_lagrangian, the
default) and the interior-point method (--nlp_solver=interior_point), on the pendulum's
minimum-time swing-up and the cart-pole's swing-up at growing N, each from the problem file's
own initial guess. For each: T (pendulum) or the cost (cart-pole, fixed T), iterations
(outer/inner: augmented-Lagrangian iterations and LM iterations; interior-point iterations and
factorisations), solve time (solution.json's solve_seconds), the final scaled stationarity,
convergence, and the time ratio interior point / augmented Lagrangian.

Usage: scripts/benchmark_nlp.py [--build build] [--knots 51,101,201,401,801]
                                [--problems pendulum,cartpole]
"""
import argparse
import os
import tempfile

from dirtrel_runs import ROOT, solve

# The interior-point method counts its iterations against --max_inner_iterations; the
# default 500 is too few at N = 801.
SOLVERS = [("augmented_lagrangian", ["--nlp_solver=augmented_lagrangian"]),
           ("interior_point", ["--nlp_solver=interior_point", "--max_inner_iterations=3000"])]


def cell(problem, s):
    value = s["h"] * (s["N"] - 1) if problem == "pendulum" else s["cost"]["total"]
    mark = "" if s["converged"] else " (not converged: %s)" % s["status"]
    return "%.6f%s | %d/%d | %.3f | %.1e" % (value, mark, s["outer_iterations"],
                                             s["inner_iterations"], s["solve_seconds"],
                                             s["kkt"]["stationarity"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--knots", default="51,101,201,401,801")
    ap.add_argument("--problems", default="pendulum,cartpole")
    args = ap.parse_args()
    print("| problem | N | AL: T or cost | AL iterations | AL s | AL stationarity | "
          "IP: T or cost | IP iterations | IP s | IP stationarity | IP / AL time |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for problem in args.problems.split(","):
            for N in [int(k) for k in args.knots.split(",")]:
                runs = {}
                for name, flags in SOLVERS:
                    runs[name] = solve(args.build,
                                       os.path.join(ROOT, "data", "problems", problem + ".yaml"),
                                       os.path.join(tmp, "%s_%d_%s" % (problem, N, name)),
                                       ["--knots=%d" % N] + flags)
                al, ip = runs["augmented_lagrangian"], runs["interior_point"]
                print("| %s | %d | %s | %s | %.2f |" % (
                    problem, N, cell(problem, al), cell(problem, ip),
                    ip["solve_seconds"] / al["solve_seconds"]), flush=True)


if __name__ == "__main__":
    main()
