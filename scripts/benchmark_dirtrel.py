#!/usr/bin/env python3
"""DIRTRAN against DIRTREL on the paper's pendulum and cart-pole for several N: wall time,
outer and inner iterations, time per inner iteration, and the DIRTREL/DIRTRAN ratio, as the
docs/benchmarks.md's lifted table. DIRTREL runs three times, with each inner solver (--inner_solver=auto, the
default; ceres; projected). An auto run that switched solvers lists its runs, e.g.
[ceres, projected]. Then the same N again by mesh refinement: DIRTREL at each N
warm-started (--initial_guess) from DIRTREL's solution at the previous N. Also runs
dirtrel_benchmark for the stride table, the per-iteration split and the floor table (the
flops and factorisation time of one linear solve, DIRTRAN and DIRTREL side by side).

Usage: scripts/benchmark_dirtrel.py [--build build] [--knots 51,101,201,401]
                                    [--skip_table] [--skip_refinement] [--skip_micro]
                                    [--skip_linear12] [--skip_floor]

Both methods run in the same invocation of this script, one after the other, on the same
machine state. DIRTREL's time is that of its own solve (solution.json's dirtrel_seconds); its
DIRTRAN warm start is the DIRTRAN column. A run that does not converge is marked.
"""
import argparse
import os
import subprocess
import sys
import tempfile

from dirtrel_runs import PROJECTED, ROOT, solve


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--knots", default="51,101,201,401")
    ap.add_argument("--problems", default="pendulum,cartpole")
    ap.add_argument("--skip_table", action="store_true", help="only the dirtrel_benchmark runs")
    ap.add_argument("--skip_refinement", action="store_true",
                    help="skip the mesh-refinement table")
    ap.add_argument("--skip_micro", action="store_true", help="skip the dirtrel_benchmark runs")
    ap.add_argument("--skip_linear12", action="store_true",
                    help="skip the nx = 12 solves with each inner solver")
    ap.add_argument("--skip_floor", action="store_true",
                    help="skip the linear-algebra floor table")
    args = ap.parse_args()
    if not args.skip_table:
        solve_table(args)
    if not args.skip_refinement:
        refinement_table(args)
    if not args.skip_micro:
        micro_benchmarks(args.build)
    if not args.skip_linear12:
        linear12_solves(args.build)
    if not args.skip_floor:
        floor_table(args)


def linear12_solves(build):
    """DIRTREL on the nx = 12 linear system at N = 61 with each inner solver: a whole solve's
    time per inner iteration (dirtrel_benchmark times Ceres' LM only)."""
    print("\n| inner solver | converged | outer | inner | DIRTREL s | ms/iter | l_W |")
    print("|---|---|---|---|---|---|---|")
    problem = os.path.join(ROOT, "data", "problems", "linear12.yaml")
    with tempfile.TemporaryDirectory() as tmp:
        for inner in ("auto", "ceres", "projected"):
            flags = PROJECTED if inner == "projected" else ["--inner_solver=" + inner]
            s = solve(build, problem, os.path.join(tmp, inner),
                      ["--method=dirtrel", "--knots=61"] + flags)
            t = s["dirtrel_seconds"]
            print(f"| {inner} | {str(s['converged']).lower()} | {s['outer_iterations']} | "
                  f"{s['inner_iterations']} | {t:.1f} | {1e3 * t / max(1, s['inner_iterations']):.1f} | "
                  f"{s['cost']['robust_algorithm1']:.4g} |", flush=True)


def refinement_table(args):
    """Mesh refinement: DIRTREL (default inner solver) at the first N as usual (DIRTRAN warm
    start), then at each further N from the previous N's DIRTREL solution, interpolated
    (--initial_guess; no DIRTRAN run). 'chain s' adds up the solves so far."""
    knots = [int(k) for k in args.knots.split(",")]
    print("\n| problem | N | warm start | converged | outer | inner | solve s | chain s | T (s) | "
          "l_W |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.problems.split(","):
            problem = os.path.join(ROOT, "data", "problems", name + ".yaml")
            previous, chain = None, 0.0
            for n in knots:
                out = os.path.join(tmp, f"{name}{n}")
                flags = ["--method=dirtrel", f"--knots={n}"]
                if previous:
                    flags.append("--initial_guess=" + os.path.join(previous[1], "solution.json"))
                s = solve(args.build, problem, out, flags)
                chain += s["solve_seconds"]
                start = f"DIRTREL N = {previous[0]}" if previous else "DIRTRAN"
                print(f"| {name} | {n} | {start} | {str(s['converged']).lower()} | "
                      f"{s['outer_iterations']} | {s['inner_iterations']} | "
                      f"{s['solve_seconds']:.3f} | {chain:.3f} | {s['h'] * (n - 1):.4f} | "
                      f"{s['cost']['robust_algorithm1']:.4g} |", flush=True)
                previous = (n, out)


def floor_table(args):
    """dirtrel_benchmark --mode=floor: per problem and N, the flops of forming J'J and of
    CHOLMOD's factorisation for DIRTRAN and DIRTREL on the same DIRTRAN solution, the measured
    factorisation time, and the floor (both flops at CHOLMOD's dense rate); then the nx = 12
    linear system at N = 61."""
    cases = ["data/problems/%s.yaml@%s" % (p, n)
             for p in args.problems.split(",") for n in args.knots.split(",")]
    cases.append("data/problems/linear12.yaml@61")
    tool = os.path.join(args.build, "bin", "dirtrel_benchmark")
    cmd = [tool, "--mode=floor", "--cases=" + ",".join(cases)]
    print(flush=True)
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT)
    if r.returncode != 0:
        sys.exit("failed: " + " ".join(cmd) + "\n" + r.stderr)
    print(r.stdout.rstrip(), flush=True)


def micro_benchmarks(build):
    """dirtrel_benchmark: the stride table, then ms per LM iteration (analytic against autodiff
    lifted Jacobians) on the nx = 12 linear system at N = 61 and on the cart-pole at N = 101,
    then the nx = 12 case again with SPARSE_SCHUR and with Eigen's sparse Cholesky."""
    tool = os.path.join(build, "bin", "dirtrel_benchmark")
    runs = [["--mode=stride"],
            ["--mode=iteration", "--problem=data/problems/linear12.yaml",
             "--knots=61"],
            ["--mode=iteration", "--problem=data/problems/cartpole.yaml"],
            ["--mode=iteration", "--problem=data/problems/linear12.yaml", "--knots=61",
             "--linear_solver=schur"],
            ["--mode=iteration", "--problem=data/problems/linear12.yaml", "--knots=61",
             "--linear_solver=eigen"]]
    for flags in runs:
        print(flush=True)
        r = subprocess.run([tool] + flags, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True, cwd=ROOT)
        if r.returncode != 0:
            sys.exit("failed: " + " ".join([tool] + flags) + "\n" + r.stderr)
        print(r.stdout.rstrip(), flush=True)


def solve_table(args):
    """DIRTRAN, then DIRTREL with each inner solver: auto (the default), ceres and projected."""
    knots = [int(k) for k in args.knots.split(",")]
    variants = [("auto", ["--inner_solver=auto"]), ("ceres", ["--inner_solver=ceres"]),
                ("projected", PROJECTED)]
    head = "| problem | N | DIRTRAN s | outer | inner | ms/iter |"
    for v, _ in variants:
        head += f" {v} s | outer | inner | ms/iter | {v}/DIRTRAN |"
    head += " l_W DIRTRAN |" + "".join(f" l_W {v} |" for v, _ in variants)
    print(head)
    print("|---" * (head.count("|") - 1) + "|")
    mark = lambda s: "" if s["converged"] else " (%s)" % (
        "infeasible" if s.get("status") == "infeasible" else "not converged")
    per_iter = lambda t, s: f"{1e3 * t / max(1, s['inner_iterations']):.2f}"
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.problems.split(","):
            problem = os.path.join(ROOT, "data", "problems", name + ".yaml")
            for n in knots:
                n_flag = "--knots=" + str(n)
                # DIRTRAN with DIRTREL's warm-start solver, so that the column is its warm start.
                a = solve(args.build, problem, os.path.join(tmp, "a"),
                          ["--method=dirtran", "--nlp_solver=augmented_lagrangian", n_flag])
                ta = a["solve_seconds"]
                row = (f"| {name} | {n} | {ta:.3f}{mark(a)} | {a['outer_iterations']} | "
                       f"{a['inner_iterations']} | {per_iter(ta, a)} |")
                costs = [a["cost"]["robust_algorithm1"]]
                for v, flags in variants:
                    b = solve(args.build, problem, os.path.join(tmp, v),
                              ["--method=dirtrel", n_flag] + flags)
                    tb = b["dirtrel_seconds"]
                    runs = "" if len(b["inner_solver_stages"]) == 1 else \
                        " [" + ", ".join(b["inner_solver_stages"]) + "]"
                    row += (f" {tb:.3f}{mark(b)}{runs} | {b['outer_iterations']} | "
                            f"{b['inner_iterations']} | {per_iter(tb, b)} | {tb / ta:.1f} |")
                    costs.append(b["cost"]["robust_algorithm1"])
                print(row + "".join(f" {c:.4g} |" for c in costs), flush=True)

if __name__ == "__main__":
    main()
