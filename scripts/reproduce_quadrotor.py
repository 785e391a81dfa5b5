#!/usr/bin/env python3
"""Reproduces the paper's quadrotor gust study (section 6.3: Tables 1 and 2, Fig. 6).

Usage: scripts/reproduce_quadrotor.py [--build build] [--out out/quadrotor] [--reuse DIR]
           [--trials 100] [--threads 2] [--seed 1] [--collision_tolerance M]
           [--dirtrel_timeout SECONDS]
           [--solve_threads N] [--knots N] [--dirtrel_flag=--inner_solver=projected ...]
           [--docs DIR]

1. Solves the three plans with dirtrel_solve: DIRTRAN (data/problems/quadrotor_forest.yaml),
   DIRTREL-1 and DIRTREL-2 (quadrotor_forest_dirtrel1.yaml, _dirtrel2.yaml), both warm-started
   from the DIRTRAN plan (--initial_guess). Each solve's time, iterations and status are read
   from its solution.json.
2. Writes the inflated DIRTRAN problem, every tree's radius grown by the smallest clearance of
   the DIRTREL-2 plan's knots to any tree (computed here from its solution.json), and solves it
   as DIRTRAN was solved.
3. Flies all four plans with their TVLQR controllers through the true trees under the same
   gusts (dirtrel_simulate --gusts=0.1,...,0.5 --gust_z=0.05), TRIALS trials per amplitude.
4. Prints Table 1 (DIRTRAN, DIRTREL-1, DIRTREL-2) and Table 2 (inflated DIRTRAN beside
   DIRTREL-2) next to the paper's counts, writes them as markdown and CSV (OUT/ and, unless
   --docs '', DOCS/quadrotor_tables.md and .csv), and draws Fig. 6 with gnuplot
   (OUT/quadrotor_fig6.png and .svg, copied to DOCS/quadrotor_fig6.png): the trees, the four
   nominal paths, the DIRTREL plans' funnels projected on (x, y) and a few closed-loop runs.

A plan whose solve did not converge (the DIRTREL solves can take many minutes; --dirtrel_timeout
interrupts them, and dirtrel_solve then writes its best iterate) is flown all the same and is
marked "NOT converged" in every table and in the figure's key. With --reuse DIR a solve is
skipped when DIR/<plan>/solution.json exists (plans: dirtran, dirtrel1, dirtrel2, inflated).
Exit code 0 when everything ran (whatever the numbers), 1 when a tool failed.
"""
import argparse
import csv
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time

from dirtrel_runs import ROOT

AMPLITUDES = [0.1, 0.2, 0.3, 0.4, 0.5]
GUST_Z = 0.05
PROBLEM = "data/problems/quadrotor_forest.yaml"

# The paper's collisions per 100 trials at the amplitudes above (Tables 1 and 2).
PAPER = {
    "dirtran": [37, 65, 77, 82, 90],
    "dirtrel1": [0, 0, 3, 5, 9],
    "dirtrel2": [0, 0, 0, 0, 1],
    "inflated": [0, 1, 4, 21, 27],
}
NAMES = {
    "dirtran": "DIRTRAN",
    "dirtrel1": "DIRTREL-1",
    "dirtrel2": "DIRTREL-2",
    "inflated": "inflated DIRTRAN",
}
COLOURS = {"dirtran": "#d62728", "dirtrel1": "#2ca02c", "dirtrel2": "#1f77b4",
           "inflated": "#ff7f0e"}

# One tree in the problem file: "- {center: [cx, cy], radius: r, ...}".
TREE = re.compile(r"(-\s*\{\s*center:\s*\[\s*([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+)\s*\]\s*,"
                  r"\s*radius:\s*)([-+0-9.eE]+)")


def rel(path):
    """`path` relative to the repository when inside it (the tools run there), else absolute."""
    r = os.path.relpath(path, ROOT)
    return os.path.abspath(path) if r.startswith("..") else r


def shell_line(cmd):
    return " ".join(rel(c) if os.path.isabs(c) else c for c in cmd)


def trees_of(problem_text, where):
    """[(cx, cy, r)] of the problem file's obstacles; exits if there are none."""
    trees = [(float(m.group(2)), float(m.group(3)), float(m.group(4)))
             for m in TREE.finditer(problem_text)]
    if not trees:
        sys.exit(f"{where}: no obstacles of the form '- {{center: [cx, cy], radius: r, ...}}'")
    return trees


def knot_clearance(solution, trees):
    """The smallest |p_i - c_k| - r_k over the plan's knots i and the trees k (m)."""
    return min(math.hypot(x[0] - cx, x[1] - cy) - r for x in solution["x"] for cx, cy, r in trees)


class Solve:
    """One dirtrel_solve run (or a reused solution.json) and what its solution.json says."""

    def __init__(self, name, path, solution, command, wall, reused, timed_out):
        self.name, self.path, self.solution, self.command = name, path, solution, command
        self.wall, self.reused, self.timed_out = wall, reused, timed_out
        self.knot_clearance = None  # filled in by main

    @property
    def converged(self):
        return bool(self.solution.get("converged"))

    def status(self):
        s = self.solution.get("status", "?")
        return s + (" after the timeout" if self.timed_out else "")

    def label(self):
        """The plan's name in tables, marked when it did not converge."""
        return NAMES[self.name] + ("" if self.converged else f" (NOT converged: {self.status()})")


def run_solver(cmd, log_path, timeout):
    """Runs dirtrel_solve, echoing its lines into the log and (indented) to stdout. With a
    timeout, SIGINT at the deadline (the solver writes its best iterate and exits 3), SIGKILL
    five minutes later. Returns (exit code, wall seconds, timed out)."""
    print("$ " + shell_line(cmd), flush=True)
    start = time.monotonic()
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)
    fired = []
    timers = []
    if timeout:
        def interrupt():
            fired.append(True)
            print(f"  (timeout {timeout:g} s: interrupting, the solver writes its best iterate)",
                  flush=True)
            proc.send_signal(signal.SIGINT)
        timers = [threading.Timer(timeout, interrupt), threading.Timer(timeout + 300, proc.kill)]
        for t in timers:
            t.daemon = True
            t.start()
    with open(log_path, "w") as log:
        for line in proc.stdout:
            log.write(line)
            print("  " + line, end="", flush=True)
    code = proc.wait()
    for t in timers:
        t.cancel()
    return code, time.monotonic() - start, bool(fired)


def solve(name, problem, args, flags, timeout=None):
    """Solves `problem` into OUT/solve/<name>, or reuses REUSE/<name>/solution.json."""
    if args.reuse:
        path = os.path.join(os.path.abspath(args.reuse), name, "solution.json")
        if os.path.exists(path):
            print(f"{NAMES[name]}: reusing {rel(path)}", flush=True)
            with open(path) as f:
                return Solve(name, path, json.load(f), "(reused)", None, True, False)
    sol_dir = os.path.join(args.out, "solve", name)
    cmd = [os.path.join(args.bin, "dirtrel_solve"), "--problem=" + problem, "--out=" + sol_dir,
           "--noplot"] + list(flags)
    if args.solve_threads:
        cmd.append(f"--threads={args.solve_threads}")
    if args.knots:
        cmd.append(f"--knots={args.knots}")
    code, wall, timed_out = run_solver(cmd, os.path.join(args.out, "solve", name + ".log"),
                                       timeout)
    path = os.path.join(sol_dir, "solution.json")
    if code not in (0, 3, 4) or not os.path.exists(path):
        sys.exit(f"failed (exit {code}): {shell_line(cmd)}; see "
                 f"{rel(os.path.join(args.out, 'solve', name + '.log'))}")
    with open(path) as f:
        s = Solve(name, path, json.load(f), shell_line(cmd), wall, False, timed_out)
    if not s.converged:
        print(f"warning: {NAMES[name]} did not converge ({s.status()}); its best iterate is "
              "flown and marked in the tables", flush=True)
    return s


def inflated_problem(base_text, margin, path):
    """Writes the DIRTRAN problem with every radius grown by `margin` to `path`."""
    def grow(m):
        return m.group(1) + repr(round(float(m.group(4)) + margin, 12))
    text = TREE.sub(grow, base_text)
    header = (f"# Written by scripts/reproduce_quadrotor.py: {PROBLEM} with every tree's radius\n"
              f"# grown by {margin:.9g} m, the smallest clearance of the DIRTREL-2 plan's knots.\n")
    with open(path, "w") as f:
        f.write(header + text)


def simulate(args, solves):
    """dirtrel_simulate --gusts over the four plans; returns gusts.json."""
    mc_dir = os.path.join(args.out, "montecarlo")
    cmd = [os.path.join(args.bin, "dirtrel_simulate"),
           "--solution=" + ",".join(rel(s.path) for s in solves),
           "--labels=" + ",".join(s.name for s in solves), "--problem=" + PROBLEM,
           "--gusts=" + ",".join(f"{a:g}" for a in AMPLITUDES), f"--gust_z={GUST_Z:g}",
           f"--trials={args.trials}", f"--threads={args.threads}", f"--seed={args.seed}",
           f"--gust_paths={args.fig_samples}", "--out=" + rel(mc_dir), "--noplot"]
    if args.collision_tolerance is not None:
        cmd.append(f"--collision_tolerance={args.collision_tolerance:g}")
    print("$ " + shell_line(cmd), flush=True)
    r = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(r.stdout, end="", flush=True)
    if r.returncode != 0:
        sys.exit(f"failed (exit {r.returncode}): {shell_line(cmd)}")
    with open(os.path.join(mc_dir, "gusts.json")) as f:
        return json.load(f), shell_line(cmd), mc_dir


def cell_of(mc, name, amplitude):
    for c in mc["cells"]:
        if c["label"] == name and abs(c["amplitude"] - amplitude) < 1e-12:
            return c
    sys.exit(f"gusts.json has no cell for {name} at {amplitude} N")


def count_text(cell):
    text = str(cell["collisions"])
    return text + (f" ({cell['diverged']} diverged)" if cell["diverged"] else "")


def tables(mc, solves, trials, margin):
    """(markdown, csv rows) of Tables 1 and 2 and the solve summary."""
    by_name = {s.name: s for s in solves}
    md = []
    rows = []
    for title, names in (("Table 1", ["dirtran", "dirtrel1", "dirtrel2"]),
                         ("Table 2", ["inflated", "dirtrel2"])):
        caption = (f"; the inflated DIRTRAN problem's radii grown by {margin:.6g} m"
                   if "inflated" in names else "")
        md.append(f"**{title}**: collisions in {trials} trials (ours) and per 100 trials "
                  f"(paper){caption}\n")
        header = ["peak gust (N)"]
        for n in names:
            header += [by_name[n].label() + ", ours", "paper"]
        md.append("| " + " | ".join(header) + " |")
        md.append("|" + "---|" * len(header))
        for k, a in enumerate(AMPLITUDES):
            line = [f"{a:g}"]
            for n in names:
                c = cell_of(mc, n, a)
                line += [count_text(c), str(PAPER[n][k])]
                rows.append([title, f"{a:g}", n, int(by_name[n].converged), c["collisions"],
                             c["trials"], c["diverged"], PAPER[n][k],
                             f"{c['min_clearance']:.6g}", f"{c['median_clearance']:.6g}"])
            md.append("| " + " | ".join(line) + " |")
        md.append("")
    md.append("**Plans** (dirtrel_solve; the solver's own time from solution.json)\n")
    md.append("| plan | converged | status | outer / inner iterations | solve time (s) | "
              "wall time (s) | cost | max violation | smallest knot clearance (m) |")
    md.append("|---|---|---|---|---|---|---|---|---|")
    for s in solves:
        sol = s.solution
        cost = sol.get("cost", {}).get("total")
        md.append("| " + " | ".join([
            NAMES[s.name], "yes" if s.converged else "**no**", s.status(),
            f"{sol.get('outer_iterations', '?')} / {sol.get('inner_iterations', '?')}",
            f"{sol.get('solve_seconds', float('nan')):.1f}",
            "reused" if s.reused else f"{s.wall:.1f}",
            "?" if cost is None else f"{cost:.6g}", f"{sol.get('max_violation', float('nan')):.2g}",
            f"{s.knot_clearance:.4g}"]) + " |")
    md.append("")
    return "\n".join(md), rows


def ellipse(cx, cy, e, points=40):
    """The boundary of {c + d : d' E^-1 d <= 1} for the 2 x 2 block E = [[a, b], [b, c]]:
    c + L [cos t, sin t] with L L' = E (Cholesky)."""
    a, b, c = e[0][0], e[0][1], e[1][1]
    l11 = math.sqrt(max(a, 0.0))
    l21 = b / l11 if l11 > 0 else 0.0
    l22 = math.sqrt(max(c - l21 * l21, 0.0))
    out = []
    for k in range(points + 1):
        t = 2 * math.pi * k / points
        out.append((cx + l11 * math.cos(t), cy + l21 * math.cos(t) + l22 * math.sin(t)))
    return out


def figure(args, solves, trees, mc_dir, amplitude):
    """Fig. 6: OUT/quadrotor_fig6.png and .svg. Returns the PNG's path, or None."""
    if shutil.which("gnuplot") is None:
        print("warning: gnuplot not found: no Fig. 6", flush=True)
        return None
    fig_dir = os.path.join(args.out, "fig6")
    os.makedirs(fig_dir, exist_ok=True)
    with open(os.path.join(fig_dir, "trees.dat"), "w") as f:
        for cx, cy, r in trees:
            f.write(f"{cy} {cx} {r}\n")   # plotted with y across, x up
    runs = {}
    run_plots = []
    paths_csv = os.path.join(mc_dir, "gust_paths.csv")
    if os.path.exists(paths_csv):
        with open(paths_csv) as f:
            for row in csv.DictReader(f):
                if abs(float(row["amplitude"]) - amplitude) < 1e-12:
                    runs.setdefault((row["label"], row["trial"]), []).append(
                        (row["y"], row["x"]))
    for s in solves:
        path = os.path.join(fig_dir, f"runs_{s.name}.dat")
        with open(path, "w") as f:
            for (label, _), pts in sorted(runs.items()):
                if label != s.name:
                    continue
                f.write("".join(f"{y} {x}\n" for y, x in pts) + "\n")
        if any(label == s.name for label, _ in runs):
            run_plots.append(f"'{rel(path)}' using 1:2 with lines lw 0.8 "
                             f"lc rgb '#70{COLOURS[s.name][1:]}' notitle")
    funnel_plots, plots = [], []
    for s in solves:
        colour = COLOURS[s.name]
        key = s.label()
        E = s.solution.get("E") or []
        if s.name.startswith("dirtrel") and len(E) == len(s.solution["x"]):
            path = os.path.join(fig_dir, f"funnel_{s.name}.dat")
            with open(path, "w") as f:
                for x, e in zip(s.solution["x"], E):
                    for px, py in ellipse(x[0], x[1], [[e[0][0], e[0][1]], [e[1][0], e[1][1]]]):
                        f.write(f"{py} {px}\n")
                    f.write("\n")
            funnel_plots.append(f"'{rel(path)}' using 1:2 with filledcurves closed fs "
                                f"transparent solid 0.15 noborder lc rgb '{colour}' "
                                f"title '{NAMES[s.name]} funnel (x, y) projection'")
        path = os.path.join(fig_dir, f"nominal_{s.name}.dat")
        with open(path, "w") as f:
            for x in s.solution["x"]:
                f.write(f"{x[1]} {x[0]}\n")
        dash = " dt 2" if s.name == "inflated" else ""
        plots.append(f"'{rel(path)}' using 1:2 with lines lw 2.5{dash} lc rgb '{colour}' "
                     f"title '{key}'")
    plots = ([f"'{rel(os.path.join(fig_dir, 'trees.dat'))}' using 1:2:3 with circles "
              "fs solid 0.35 lc rgb '#6b4f2a' title 'trees'"] + run_plots + funnel_plots
             + plots[::-1])  # DIRTRAN's nominal last, on top
    title = (f"quadrotor forest: nominal paths (thick), DIRTREL funnels projected on (x, y), "
             f"{args.fig_samples} closed-loop runs per plan at {amplitude:g} N gusts (thin)")
    script = ["set size ratio -1", "set grid", "set xlabel 'y (m)'", "set ylabel 'x (m)'",
              "set key outside bottom center horizontal", f"set title '{title}' noenhanced",
              "set xrange [-2:11.5]", "set yrange [-3.2:3.6]",
              "plot " + ", \\\n     ".join(plots)]
    png = os.path.join(args.out, "quadrotor_fig6.png")
    svg = os.path.join(args.out, "quadrotor_fig6.svg")
    text = "\n".join(script)
    for terminal, target in (("pngcairo size 1600,800 noenhanced font 'Sans,11'", png),
                             ("svg size 1600,800 noenhanced font 'Sans,11'", svg)):
        job = f"set terminal {terminal}\nset output '{rel(target)}'\n{text}\nunset output\n"
        with open(os.path.join(fig_dir, "fig6.gp"), "w") as f:
            f.write(job)
        r = subprocess.run(["gnuplot", os.path.join(fig_dir, "fig6.gp")], cwd=ROOT,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if r.returncode != 0:
            print(f"warning: gnuplot failed for {rel(target)}:\n{r.stdout}", flush=True)
            return None
    return png


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"),
                    help="build directory with bin/dirtrel_solve and bin/dirtrel_simulate")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "quadrotor"))
    ap.add_argument("--reuse", metavar="DIR",
                    help="use DIR/<plan>/solution.json where it exists instead of solving "
                         "(plans: dirtran, dirtrel1, dirtrel2, inflated)")
    ap.add_argument("--trials", type=int, default=100, help="gust trials per amplitude")
    ap.add_argument("--threads", type=int, default=2, help="threads of the Monte Carlo")
    ap.add_argument("--seed", type=int, default=1, help="the gusts' seed")
    ap.add_argument("--collision_tolerance", type=float, metavar="M",
                    help="dirtrel_simulate --collision_tolerance: how deep (m) a path may enter "
                         "a tree without counting (default: the problem's solver.tolerance)")
    ap.add_argument("--dirtrel_timeout", type=float, metavar="SECONDS",
                    help="interrupt each DIRTREL solve after this long (its best iterate is "
                         "flown, marked NOT converged)")
    ap.add_argument("--dirtrel_flag", action="append", default=[],
                    help="an extra dirtrel_solve flag for the DIRTREL solves (repeatable), e.g. "
                         "--dirtrel_flag=--inner_solver=projected")
    ap.add_argument("--solve_threads", type=int, help="dirtrel_solve --threads")
    ap.add_argument("--knots", type=int,
                    help="dirtrel_solve --knots for every solve (default: the files' N = 61; "
                         "the paper's code ended at 121)")
    ap.add_argument("--fig_samples", type=int, default=5,
                    help="closed-loop runs per plan drawn in Fig. 6")
    ap.add_argument("--fig_amplitude", type=float, default=0.4,
                    help="the gust amplitude of the runs drawn in Fig. 6 (N)")
    ap.add_argument("--docs", default=os.path.join(ROOT, "docs"),
                    help="where the tables and Fig. 6 are copied ('' for nowhere)")
    args = ap.parse_args()
    start = time.monotonic()
    args.bin = os.path.join(os.path.abspath(args.build), "bin")
    args.out = os.path.abspath(args.out)
    for tool in ("dirtrel_solve", "dirtrel_simulate"):
        if not os.access(os.path.join(args.bin, tool), os.X_OK):
            sys.exit(f"{args.bin}/{tool} not found: build first (scripts/build.sh), or --build")
    if args.trials < 1 or args.threads < 1:
        sys.exit("--trials and --threads must be at least 1")
    if not any(abs(args.fig_amplitude - a) < 1e-12 for a in AMPLITUDES):
        sys.exit(f"--fig_amplitude={args.fig_amplitude:g}: give one of "
                 + ", ".join(f"{a:g}" for a in AMPLITUDES))
    args.fig_samples = max(0, min(args.fig_samples, args.trials))
    os.makedirs(os.path.join(args.out, "solve"), exist_ok=True)
    with open(os.path.join(ROOT, PROBLEM)) as f:
        base_text = f.read()
    trees = trees_of(base_text, PROBLEM)

    # 1. The three plans.
    t0 = time.monotonic()
    dirtran = solve("dirtran", PROBLEM, args, [])
    warm = ["--initial_guess=" + rel(dirtran.path)] + args.dirtrel_flag
    dirtrel = [solve(name, f"data/problems/quadrotor_forest_{name}.yaml", args, warm,
                     args.dirtrel_timeout) for name in ("dirtrel1", "dirtrel2")]

    # 2. The inflated DIRTRAN problem and its plan.
    margin = knot_clearance(dirtrel[1].solution, trees)
    print(f"\nsmallest clearance of the DIRTREL-2 plan's knots to any tree: {margin:.6g} m "
          "(the paper's code: 0.04689 m)", flush=True)
    if margin <= 0:
        print("warning: the DIRTREL-2 plan touches or enters a tree at a knot: the inflated "
              "problem is the DIRTRAN problem with radii grown by 0 (Table 2 says so)",
              flush=True)
        margin = 0.0
    inflated_path = os.path.join(args.out, "quadrotor_forest_inflated.yaml")
    inflated_problem(base_text, margin, inflated_path)
    inflated = solve("inflated", rel(inflated_path), args, [])
    solves = [dirtran] + dirtrel + [inflated]
    for s in solves:
        s.knot_clearance = knot_clearance(s.solution, trees)
    solve_time = time.monotonic() - t0

    # 3. The Monte Carlo.
    t0 = time.monotonic()
    mc, mc_command, mc_dir = simulate(args, solves)
    mc_time = time.monotonic() - t0

    # 4. Tables and Fig. 6.
    md, rows = tables(mc, solves, args.trials, margin)
    notes = (f"\nGusts: peak |w_x| = |w_y| = the amplitude, |w_z| = {GUST_Z:g} N, "
             f"band-limited noise over {mc['duration']:g} s, trial k of seed {args.seed} flown "
             f"by every plan; {mc['substeps']} RK4 substeps per interval, thrusts clamped to "
             f"[0, 10] N. Collision: {mc['collision_rule']} (tolerance {mc['tolerance']:g} m). "
             f"The inflated problem grows every radius by {margin:.6g} m. Paper counts are per "
             "100 trials.\n\nMonte Carlo: `" + mc_command + "`\n")
    fig = figure(args, solves, trees, mc_dir, args.fig_amplitude)
    total = time.monotonic() - start
    timing = (f"\nTime: {total:.0f} s in all ({solve_time:.0f} s solving, {mc_time:.0f} s of "
              "Monte Carlo).\n")
    document = ("# Quadrotor gust study: Tables 1 and 2\n\nWritten by "
                "`scripts/reproduce_quadrotor.py`.\n\n" + md + notes + timing)
    with open(os.path.join(args.out, "quadrotor_tables.md"), "w") as f:
        f.write(document)
    with open(os.path.join(args.out, "quadrotor_tables.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["table", "amplitude", "plan", "converged", "collisions", "trials",
                    "diverged", "paper_collisions_per_100", "min_clearance", "median_clearance"])
        w.writerows(rows)
    written = [rel(os.path.join(args.out, "quadrotor_tables.md")),
               rel(os.path.join(args.out, "quadrotor_tables.csv"))]
    if fig:
        written += [rel(fig), rel(fig[:-4] + ".svg")]
    if args.docs:
        os.makedirs(args.docs, exist_ok=True)
        for name in ("quadrotor_tables.md", "quadrotor_tables.csv") + (
                ("quadrotor_fig6.png",) if fig else ()):
            shutil.copyfile(os.path.join(args.out, name), os.path.join(args.docs, name))
            written.append(rel(os.path.join(args.docs, name)))
    print("\n" + md + notes, end="")
    print("wrote " + ", ".join(written))
    print(timing.strip(), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
