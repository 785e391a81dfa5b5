"""Shared by the result scripts: run dirtrel_solve and read its solution.json."""
import json
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


# DIRTREL with the projected inner solver, on one thread. Its path is sensitive to the last bits
# of its start. With two threads Ceres adds up the cost and gradient of the DIRTRAN warm start
# per thread, in an order that depends on scheduling; with one, the whole run is repeatable
# (the projected LM lays out its columns in residual order, parameter_order.h).
PROJECTED = ["--inner_solver=projected", "--threads=1"]


def solve(build, problem, out, flags=()):
    """Solves `problem` into `out` (no plot); returns the parsed solution.json. Exits on a tool
    failure; a run that does not converge (exit 3) or ends infeasible (exit 4) is returned,
    marked converged: false (its status says which)."""
    cmd = [os.path.join(build, "bin", "dirtrel_solve"), "--problem=" + problem,
           "--out=" + out, "--noplot"] + list(flags)
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode not in (0, 3, 4):
        sys.exit("failed: " + " ".join(cmd) + "\n" + r.stdout)
    with open(os.path.join(out, "solution.json")) as f:
        return json.load(f)


def sweep_boundaries(build, problem, solutions, labels, out, spec="mu:0:0.5:0.001",
                     extra=()):
    """Runs dirtrel_simulate --sweep over several plans in one run (identical plant, criterion
    and grid) into `out`; returns {label: largest value up to which every run succeeds}."""
    cmd = [os.path.join(build, "bin", "dirtrel_simulate"), "--solution=" + ",".join(solutions),
           "--labels=" + ",".join(labels), "--problem=" + problem, "--sweep=" + spec,
           "--out=" + out] + list(extra)
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        sys.exit("failed: " + " ".join(cmd) + "\n" + r.stdout)
    with open(os.path.join(out, "sweep.json")) as f:
        return {c["label"]: c["boundary"] for c in json.load(f)["curves"]}


def pumping_swings(solution, angle=1, rate=3):
    """Pumping swings of a pole (states `angle`, `rate` of solution.json's x): reversals of the
    rate (sign changes, ignoring |rate| < 0.05 rad/s) while the pole is below the horizontal
    (cos angle > 0); the small wobbles about the upright goal do not count."""
    count, previous = 0, None
    for r in solution["x"]:
        if abs(r[rate]) < 0.05:
            continue
        sign = math.copysign(1, r[rate])
        if previous is not None and sign != previous and math.cos(r[angle]) > 0:
            count += 1
        previous = sign
    return count
