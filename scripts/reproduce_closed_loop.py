#!/usr/bin/env python3
"""Reproduces the paper's closed-loop results (sections 6.1 and 6.2, Figs. 2, 3 and 5).

Usage: scripts/reproduce_closed_loop.py [--build build] [--out out/reproduce] [--reuse]

1. Solves the pendulum and the cart-pole with DIRTRAN and DIRTREL (dirtrel_solve).
2. Runs each plan with its TVLQR controller on the true nonlinear plant (dirtrel_simulate):
   - pendulum: the mass sweep m = 0.5 .. 2.0 step 0.01 (the plan was made for m = 1);
   - cart-pole: the Coulomb friction sweep mu = 0 .. 0.5 step 0.001 (planned with mu = 0);
   - pendulum DIRTREL: 25 runs with m uniform in [0.8, 1.2] against its funnel (Fig. 2).
3. Writes the plots and the table under out/reproduce/ and prints the table.

The success criterion is the problem files' `simulation` section, fixed before any sweep and
the same for both methods: at the final time the pendulum (pole) angle within 0.1 rad of the
goal (modulo 2 pi) and its rate within 1 rad/s, the cart not judged. Exit code 0 when everything ran (whatever the numbers), 1 when a
tool failed.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

from dirtrel_runs import ROOT, pumping_swings

PAPER = {
    ("pendulum", "boundary"): "~1.1 (DIRTRAN), ~1.3 (DIRTREL)",
    ("cartpole", "boundary"): "0.064 (DIRTRAN), 0.295 (DIRTREL)",
}


def rel(path):
    return os.path.relpath(path, ROOT)


def run(cmd, ok=(0,)):
    """Runs a tool, echoes its output, returns (exit code, output)."""
    print("$ " + " ".join(rel(c) if os.path.isabs(c) else c for c in cmd), flush=True)
    r = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(r.stdout, end="" if r.stdout.endswith("\n") else "\n", flush=True)
    if r.returncode not in ok:
        sys.exit(f"failed (exit {r.returncode}): " + " ".join(cmd))
    return r.returncode, r.stdout


def shell_line(tool, args):
    return " ".join([tool] + args)


def solve(bin_dir, out, problem, method, reuse):
    """Solves and returns (solution.json path, solution, command)."""
    sol_dir = os.path.join(out, "solve", f"{problem}_{method}")
    args = [f"--problem=data/problems/{problem}.yaml", f"--method={method}",
            f"--out={rel(sol_dir)}"]
    path = os.path.join(sol_dir, "solution.json")
    if not (reuse and os.path.exists(path)):
        code, _ = run([os.path.join(bin_dir, "dirtrel_solve")] + args, ok=(0, 3))
        if code == 3:
            print(f"warning: {problem} {method} did not converge; simulating its best iterate",
                  flush=True)
    with open(path) as f:
        return path, json.load(f), shell_line("dirtrel_solve", args)


def at_limit(solution, bound):
    return sum(1 for row in solution["u"] for v in row if abs(abs(v) - bound) <= 1e-3 * bound)


def contiguous_interval(values, success, nominal):
    """The run of successes around the value nearest `nominal`: (lo, hi), or None."""
    k = min(range(len(values)), key=lambda i: abs(values[i] - nominal))
    if not success[k]:
        return None
    lo = hi = k
    while lo > 0 and success[lo - 1]:
        lo -= 1
    while hi + 1 < len(values) and success[hi + 1]:
        hi += 1
    return values[lo], values[hi]


def fmt(v, digits=4):
    return "none" if v is None else f"{v:.{digits}g}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"),
                    help="build directory with bin/dirtrel_solve and bin/dirtrel_simulate")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "reproduce"))
    ap.add_argument("--reuse", action="store_true",
                    help="reuse existing solutions under OUT/solve instead of solving again")
    args = ap.parse_args()
    bin_dir = os.path.join(os.path.abspath(args.build), "bin")
    out = os.path.abspath(args.out)
    for tool in ("dirtrel_solve", "dirtrel_simulate"):
        if not os.access(os.path.join(bin_dir, tool), os.X_OK):
            sys.exit(f"{bin_dir}/{tool} not found: build first (scripts/build.sh), or --build")
    os.makedirs(out, exist_ok=True)
    simulate = os.path.join(bin_dir, "dirtrel_simulate")

    # 1. Plans.
    plans = {}
    for problem in ("pendulum", "cartpole"):
        for method in ("dirtran", "dirtrel"):
            plans[(problem, method)] = solve(bin_dir, out, problem, method, args.reuse)

    # 2. Sweeps (both methods in one run: identical plant, criterion and grid), with the
    # Fig. 3 / Fig. 5 comparison plots of the nominal closed loops.
    sweeps = {}
    sweep_spec = {"pendulum": "m:0.5:2.0:0.01", "cartpole": "mu:0:0.5:0.001"}
    nominal = {"pendulum": 1.0, "cartpole": 0.0}
    for problem, spec in sweep_spec.items():
        sim_dir = os.path.join(out, f"{problem}_sweep")
        sim_args = [f"--solution={rel(plans[(problem, 'dirtran')][0])},"
                    f"{rel(plans[(problem, 'dirtrel')][0])}",
                    "--labels=dirtran,dirtrel", f"--problem=data/problems/{problem}.yaml",
                    f"--sweep={spec}", "--compare", f"--out={rel(sim_dir)}"]
        run([simulate] + sim_args)
        with open(os.path.join(sim_dir, "sweep.json")) as f:
            sweeps[problem] = (json.load(f), shell_line("dirtrel_simulate", sim_args))
        for name, target in (("sweep.png", f"{problem}_sweep.png"),
                             ("compare.png", f"{problem}_compare.png")):
            if os.path.exists(os.path.join(sim_dir, name)):
                shutil.copyfile(os.path.join(sim_dir, name), os.path.join(out, target))

    # 3. Funnel against samples (Fig. 2).
    funnel_dir = os.path.join(out, "pendulum_funnel")
    funnel_args = [f"--solution={rel(plans[('pendulum', 'dirtrel')][0])}", "--labels=dirtrel",
                   "--problem=data/problems/pendulum.yaml", "--samples=25",
                   "--sample_parameter=m:0.8:1.2", "--seed=1", f"--out={rel(funnel_dir)}"]
    run([simulate] + funnel_args)
    with open(os.path.join(funnel_dir, "funnel.json")) as f:
        funnel = json.load(f)["results"][0]
    if os.path.exists(os.path.join(funnel_dir, "funnel.png")):
        shutil.copyfile(os.path.join(funnel_dir, "funnel.png"),
                        os.path.join(out, "pendulum_funnel.png"))

    # 4. The table.
    rows = []
    bounds = {"pendulum": 3.0, "cartpole": 10.0}
    for problem in ("pendulum", "cartpole"):
        cells = []
        for method in ("dirtran", "dirtrel"):
            _, s, _ = plans[(problem, method)]
            swings = (f", {pumping_swings(s)} pumping swing(s)" if problem == "cartpole" else "")
            cells.append(f"T = {s['h'] * (s['N'] - 1):.3f} s, {at_limit(s, bounds[problem])}/"
                         f"{s['N'] - 1} inputs at the limit{swings}"
                         + ("" if s["converged"] else f" (NOT converged: {s['status']})"))
        paper = ("DIRTRAN bang-bang at the limit; DIRTREL clear of it" if problem == "pendulum"
                 else "DIRTREL avoids saturating, takes one more swing")
        cmd = (plans[(problem, "dirtran")][2].replace("--method=dirtran", "--method=dirtran|dirtrel")
               .replace(f"{problem}_dirtran", f"{problem}_<method>"))
        rows.append((problem, "plan", paper, cells[0], cells[1], cmd))

    for problem, quantity in (("pendulum", "largest mass m with every run from 0.5 succeeding"),
                              ("cartpole", "largest friction mu with every run from 0 succeeding")):
        data, cmd = sweeps[problem]
        curves = {c["label"]: c for c in data["curves"]}
        cells = []
        for label in ("dirtran", "dirtrel"):
            c = curves[label]
            cells.append(f"{fmt(c['boundary'])} (first failure {fmt(c['first_failure'])}; "
                         f"{c['successes']}/{c['runs']} succeed)")
        rows.append((problem, quantity, PAPER[(problem, "boundary")], cells[0], cells[1], cmd))
        cells = []
        for label in ("dirtran", "dirtrel"):
            c = curves[label]
            interval = contiguous_interval(data["values"], c["success"], nominal[problem])
            cells.append("none (fails at the nominal)" if interval is None
                         else f"[{fmt(interval[0])}, {fmt(interval[1])}]")
        rows.append((problem, f"success interval around the planning value "
                              f"{data['parameter']} = {nominal[problem]:g}", "-",
                     cells[0], cells[1], "(same run)"))

    coverage = funnel.get("coverage")
    cov_text = "no funnel"
    if coverage:
        cov_text = (f"{coverage['fraction']:.3f} ({coverage['inside']}/{coverage['total']} knot "
                    f"states, E_i of rank {funnel['max_rank_E']}); within the bands "
                    f"+-sqrt(E_jj): {coverage['fraction_projection']:.3f}; within the extent "
                    f"along range(E_i): {coverage['fraction_range']:.3f}; "
                    f"{funnel['successes']}/25 runs succeed")
    rows.append(("pendulum", "funnel: fraction of the 25 samples' knot states (m ~ U[0.8, 1.2]) "
                 "inside their ellipsoid, dx' E^+ dx <= 1", "samples stay inside (Fig. 2)", "-",
                 cov_text, shell_line("dirtrel_simulate", funnel_args)))

    header = ("| example | quantity | paper | ours (DIRTRAN) | ours (DIRTREL) | command |\n"
              "|---|---|---|---|---|---|\n")
    table = header + "".join(
        "| " + " | ".join(cell.replace("|", "\\|") if i < 5 else "`" + cell.replace("|", "\\|") + "`"
                          for i, cell in enumerate(row)) + " |\n" for row in rows)
    criterion = sweeps["pendulum"][0]["criterion"]
    notes = (f"\nSuccess (fixed before the sweeps, the same for both methods): {criterion}; "
             f"cart-pole: {sweeps['cartpole'][0]['criterion']}. RK4, "
             f"{sweeps['pendulum'][0]['substeps']} substeps per interval, inputs clamped to the "
             "problem's bounds, TVLQR input held over each interval.\n"
             f"Plots: {rel(out)}/pendulum_compare.png (Fig. 3), cartpole_compare.png (Fig. 5), "
             "pendulum_funnel.png (Fig. 2), pendulum_sweep.png, cartpole_sweep.png.\n")
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(table + notes)
    print()
    print(table + notes, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
