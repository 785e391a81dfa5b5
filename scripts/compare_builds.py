#!/usr/bin/env python3
"""The same DIRTREL solves with two builds of dirtrel_solve, side by side in one run: wall
time (solution.json's dirtrel_seconds), outer / inner iterations, time per inner iteration and
l_W, and the new/base time ratio. For measuring a change against the commit before it:

    git worktree add /tmp/base <commit>
    cmake -S /tmp/base -B /tmp/base/build -DCMAKE_BUILD_TYPE=Release -DDIRTREL_BUILD_TESTS=OFF
    cmake --build /tmp/base/build -j2
    scripts/compare_builds.py --base /tmp/base/build

Usage: scripts/compare_builds.py --base BUILD [--build build]
                                 [--cases pendulum:51,cartpole:51,...] [--flags "..."]

Each case runs with the base build, then with this one, before the next case starts. The
default flags are the projected inner solver on one thread (dirtrel_runs.PROJECTED).
"""

import argparse
import os
import shlex
import tempfile

from dirtrel_runs import PROJECTED, ROOT, solve

DEFAULT_CASES = "pendulum:51,pendulum:101,cartpole:51,cartpole:101,linear12:61"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--base", required=True, help="the build directory to compare against")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--cases", default=DEFAULT_CASES, help="problem:N, comma-separated")
    ap.add_argument("--flags", default=" ".join(PROJECTED), help="extra dirtrel_solve flags")
    args = ap.parse_args()
    flags = shlex.split(args.flags)
    print("| problem | N | base s | outer | inner | ms/iter | l_W | new s | outer | inner | "
          "ms/iter | l_W | new/base time |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for case in args.cases.split(","):
            name, knots = case.split(":")
            problem = os.path.join(ROOT, "data", "problems", name + ".yaml")
            row = [name, knots]
            seconds = []
            for label, build in (("base", args.base), ("new", args.build)):
                s = solve(build, problem, os.path.join(tmp, label + name + knots),
                          ["--method=dirtrel", "--knots=" + knots] + flags)
                t = s["dirtrel_seconds"]
                seconds.append(t)
                mark = "" if s["converged"] else " (not converged)"
                row += [f"{t:.3f}{mark}", str(s["outer_iterations"]), str(s["inner_iterations"]),
                        f"{1000 * t / max(1, s['inner_iterations']):.2f}",
                        f"{s['cost']['robust_algorithm1']:.4g}"]
            row.append(f"{seconds[1] / seconds[0]:.2f}")
            print("| " + " | ".join(row) + " |", flush=True)


if __name__ == "__main__":
    main()
