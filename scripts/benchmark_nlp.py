#!/usr/bin/env python3
"""DIRTRAN's NLP solvers side by side in one run, as docs/benchmarks.md's "DIRTRAN at scale"
table: the augmented-Lagrangian loop (--nlp_solver=augmented_lagrangian, DIRTREL's warm start),
the interior-point method (--nlp_solver=interior_point, the default for DIRTRAN runs) and, when dirtrel_benchmark was built with IPOPT (Debian's
coinor-libipopt-dev installed before configuring), IPOPT on the same residual blocks. Each
solves the pendulum's minimum-time swing-up and the cart-pole's swing-up at growing N, and the
quadrotor through the forest at N = 61 and 121, from the problem file's linear initial guess.

Usage: scripts/benchmark_nlp.py [--build build] [--knots 51,101,201,401,801]
                                [--problems pendulum,cartpole] [--quadrotor 61,121]
"""
import argparse
import os
import subprocess
import sys

from dirtrel_runs import ROOT


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--knots", default="51,101,201,401,801")
    ap.add_argument("--problems", default="pendulum,cartpole")
    ap.add_argument("--quadrotor", default="61,121")
    args = ap.parse_args()
    cases = ["data/problems/%s.yaml@%s" % (p, n) for p in args.problems.split(",") if p
             for n in args.knots.split(",")]
    cases += ["data/problems/quadrotor_forest.yaml@%s" % n for n in args.quadrotor.split(",") if n]
    cmd = [os.path.join(args.build, "bin", "dirtrel_benchmark"), "--mode=nlp",
           "--cases=" + ",".join(cases)]
    r = subprocess.run(cmd, cwd=ROOT)
    sys.exit(r.returncode)


if __name__ == "__main__":
    main()
