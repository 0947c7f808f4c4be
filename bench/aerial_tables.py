#!/usr/bin/env python3
"""Tables of bench/run_aerial.sh: reads the outputs of aerial_block and
ceres_aerial in OUT (alidade_SIZE_K.txt, cholmod_SIZE_K.txt for aerial_block
--factorization cholmod, ceres_SIZE_K.txt, reliability_2000_K.txt;
`key: value` lines) and replaces the "Aerial blocks"
and "Reliability cost" sections of README (appended when missing; the other
sections are left as they are).

Usage: aerial_tables.py OUT README
"""
import datetime
import glob
import math
import os
import re
import statistics
import textwrap
import sys


def os_name():
    try:
        with open("/etc/os-release") as f:
            for line in f:
                if line.startswith("PRETTY_NAME="):
                    return line.split("=", 1)[1].strip().strip('"')
    except OSError:
        pass
    return "Linux"


def measured_at(paths):
    """When the newest of the runs ended (their files' modification time), UTC."""
    newest = max(os.path.getmtime(p) for p in paths)
    return datetime.datetime.fromtimestamp(newest, datetime.timezone.utc).strftime(
        "%a %b %d %H:%M UTC %Y")


def read_run(path):
    values = {}
    with open(path) as f:
        for line in f:
            key, sep, value = line.partition(": ")
            if sep:
                values[key.strip()] = value.strip()
    return values


def number(run, key):
    match = re.match(r"[-+0-9.eE]+", run.get(key, ""))
    return float(match.group(0)) if match else float("nan")


def runs_of(out, solver, size):
    paths = sorted(glob.glob(os.path.join(out, f"{solver}_{size}_*.txt")))
    return [read_run(p) for p in paths]


def median_run(runs, key="time"):
    """The median of `key` and the run nearest to it (its other figures are reported)."""
    times = [number(r, key) for r in runs]
    middle = statistics.median(times)
    nearest = min(runs, key=lambda r: abs(number(r, key) - middle))
    return middle, nearest


def loads(runs):
    return ", ".join(r.get("load before", "?").split(" ")[0] for r in runs)


def peak(run):
    return number(run, "peak memory after solve")


# Phases of alidade's solve (aerial_block): symbolic set-up once, then per
# iteration assembly, factorisation, solve with back-substitution, evaluation.
PHASES = ("setup time", "assembly time", "factorisation time", "step time", "evaluation time")


def flops_per_factorisation(run):
    match = re.search(r"([0-9.eE+-]+) flops per factorisation", run.get("ordering", ""))
    return float(match.group(1)) if match else float("nan")


def exponent(x0, x1, n0, n1):
    """p in x ~ n^p from two points of a series (nan where they do not give it)."""
    try:
        return math.log(x1 / x0) / math.log(n1 / n0)
    except (ValueError, ZeroDivisionError):
        return float("nan")


def scaling_section(out, sizes, alidade_runs):
    """Time per observation of each part of alidade's solve, and of both Ceres
    solvers, across the series, with the growth against the smallest block."""
    rows, series = [], []
    for size, a in zip(sizes, alidade_runs):
        observations = number(a, "observations")
        per_obs = lambda seconds: 1e6 * seconds / observations
        flops = flops_per_factorisation(a)
        factorisation = number(a, "factorisation time")
        rest = number(a, "time") - factorisation
        c_runs = runs_of(out, "ceres", size)
        i_runs = runs_of(out, "iterative", size)
        c_time = median_run(c_runs)[0] if c_runs else float("nan")
        i_time, i = median_run(i_runs) if i_runs else (float("nan"), {})
        i_cost = number(i, "final cost") if i_runs else float("nan")
        a_cost = number(a, "final cost")
        series.append((observations, flops / observations, per_obs(factorisation), per_obs(rest),
                       per_obs(number(a, "time")), per_obs(c_time), per_obs(i_time)))
        rows.append((a.get("photos", "?"), observations, flops, a.get("factorisations", "?"),
                     f"{i.get('iterations', '-')} / {i.get('linear solver iterations', '-')}",
                     (i_cost - a_cost) / a_cost))
    if not series:
        return ""
    base = series[0]
    table = []
    for (photos, observations, flops, count, i_iterations, i_rel), values in zip(rows, series):
        cells = [f"{v:.2f} ({v / b:.2f})" if b == b and v == v else "-"
                 for v, b in zip(values[1:], base[1:])]
        cells[0] = f"{values[1]:.0f} ({values[1] / base[1]:.2f})"
        table.append("| " + " | ".join([photos, f"{observations:.0f}", f"{flops:.2e}", count] +
                                       cells + [i_iterations, f"{i_rel:+.1e}" if i_rel == i_rel
                                                else "-"]) + " |")
    (n0, *first), (n1, *last) = series[0], series[-1]
    p = [exponent(x0, x1, n0, n1) + 1 for x0, x1 in zip(first, last)]
    slower = [i / a for (_, _, _, _, a, _, i) in series]
    slower_sparse = [i / c for (_, _, _, _, _, c, i) in series]
    powers = "" if len(series) < 2 else (
        "As powers of the observations from the smallest block to the largest (time ~ n^p): "
        f"factorisation flops p = {p[0]:.2f}, factorisation time {p[1]:.2f}, the rest of "
        f"alidade's solve {p[2]:.2f}, the whole solve {p[3]:.2f}; Ceres' sparse solve "
        f"{p[4]:.2f}, Ceres' iterative solve {p[5]:.2f}. ")
    iterative = "" if slower[0] != slower[0] else (
        " Conjugate gradients need no factor, and with GPS and IMU on every photo their count "
        "does not grow with the block (the CG column), but the block-Jacobi preconditioner "
        "sees one photo at a time while the per-strip drifts, the lever arm and the boresight "
        "couple whole strips and the whole block, and each step takes hundreds of them: Ceres' "
        f"iterative solver took {', '.join(f'{x:.0f}' for x in slower)} times alidade's time "
        f"({', '.join(f'{x:.1f}' for x in slower_sparse)} times its own sparse solver's) "
        "across the series.")
    analysis = textwrap.fill(
        powers + "The reduced camera system of a block flown in strips has the graph of a "
        "two-dimensional grid (each photo coupled to its neighbours along and across the "
        "strips), and any elimination order of a k x k grid costs at least of the order of "
        "k^3 = n^1.5 flops (Hoffman, Martin and Rose 1973; nested dissection attains it, "
        "George 1973): no direct solver factors such a system in time linear in the photos."
        + iterative, width=88)
    return f"""Scaling. Each part of the solve per observation component, in parentheses relative
to the smallest block (1.00 = time growing linearly with the observations): the
factorisation's flops (one numeric factorisation, from the ordering line; the solve
factors the reduced system `factorisations` times), the factorisation's time, the
rest of alidade's solve (set-up, assembly, solve and back-substitution, evaluation),
the whole solve, Ceres' SPARSE_SCHUR of the table above and Ceres' ITERATIVE_SCHUR
(`ceres_aerial --iterative`: conjugate gradients on the reduced camera system with the
block-Jacobi SCHUR_JACOBI preconditioner, Ceres' choice for problems too large to
factor; same stopping rule, one run each; its Levenberg-Marquardt and conjugate-gradient
iterations, and its final cost relative to alidade's, in the last two columns):

| photos | observations | flops per factorisation | factorisations | flops/obs | factorisation us/obs | rest us/obs | alidade us/obs | Ceres sparse us/obs | Ceres iterative us/obs | Ceres iterative iterations / CG | iterative cost vs alidade |
|---|---|---|---|---|---|---|---|---|---|---|---|
{chr(10).join(table)}

{analysis}
"""


def factorisation_section(out, sizes):
    """alidade with its tree-parallel factorisation against CHOLMOD's numeric
    factorisation on the same symbolic analysis (aerial_block --factorization)."""
    rows = []
    for size in sizes:
        tree_runs, cholmod_runs = runs_of(out, "alidade", size), runs_of(out, "cholmod", size)
        if not tree_runs or not cholmod_runs:
            continue
        median = lambda runs, key: statistics.median(number(r, key) for r in runs)
        per_factorisation = lambda runs: statistics.median(
            number(r, "factorisation time") / number(r, "factorisations") for r in runs)
        t_solve, c_solve = median(tree_runs, "time"), median(cholmod_runs, "time")
        t_factor, c_factor = per_factorisation(tree_runs), per_factorisation(cholmod_runs)
        t_cost, c_cost = number(tree_runs[0], "final cost"), number(cholmod_runs[0], "final cost")
        rows.append("| " + " | ".join([
            tree_runs[0].get("photos", "?"), f"{flops_per_factorisation(tree_runs[0]):.2e}",
            f"{t_factor:.3f}", f"{c_factor:.3f}", f"{c_factor / t_factor:.2f}",
            f"{t_solve:.2f}", f"{c_solve:.2f}", f"{c_solve / t_solve:.2f}",
            f"{tree_runs[0].get('iterations', '?')} / {cholmod_runs[0].get('iterations', '?')}",
            f"{(c_cost - t_cost) / t_cost:+.1e}", f"{len(tree_runs)} / {len(cholmod_runs)}",
            loads(tree_runs + cholmod_runs)]) + " |")
    if not rows:
        return ""
    return f"""Numeric factorisations: `aerial_block SPEC --threads 2` (the tree-parallel
factorisation, lsq/detail/cholmod/supernodal_numeric.cpp) against `aerial_block SPEC
--threads 2 --factorization cholmod` (CHOLMOD's cholmod_factorize and cholmod_solve, on
2 BLAS threads), both on the same symbolic analysis, taking turns in every round.
Seconds per numeric factorisation (the solve's factorisation time over its
factorisations) and of the whole solve, medians over the runs; the final costs of the
first runs compared:

| photos | flops per factorisation | tree s per factorisation | CHOLMOD s per factorisation | CHOLMOD / tree | tree solve s | CHOLMOD solve s | CHOLMOD / tree | iterations tree / CHOLMOD | final cost (CHOLMOD - tree) / tree | runs tree / CHOLMOD | load (1 min) per run |
|---|---|---|---|---|---|---|---|---|---|---|---|
{chr(10).join(rows)}

The threads of the tree-parallel factorisation meet at barriers (four for every
supernode above the tree cut that they share, and the solves' own); on a host with more
runnable jobs than cores a thread waiting there for a descheduled partner loses the time
until the partner runs again, which CHOLMOD's factorisation, parallel only inside its BLAS
calls, does not: read the ratios with the load column.

"""


def aerial_section(out):
    sizes = sorted({int(m.group(1)) for p in glob.glob(os.path.join(out, "alidade_*_*.txt"))
                    if (m := re.search(r"alidade_(\d+)_\d+\.txt$", p))})
    rows, growth, phases, phase_runs = [], [], [], []
    first_loads, last_loads = [], []
    for size in sizes:
        a_runs, c_runs = runs_of(out, "alidade", size), runs_of(out, "ceres", size)
        a_time, a = median_run(a_runs)
        first_loads.append(a_runs[0].get("load before", "?").split(" ")[0])
        last_loads.append((c_runs or a_runs)[-1].get("load after", "?").split(" ")[0])
        observations = number(a, "observations")
        if c_runs:
            c_time, c = median_run(c_runs)
            ratio = f"{a_time / c_time:.2f}"
            c_cost = number(c, "final cost")
            rel = (number(a, "final cost") - c_cost) / c_cost
            c_cells = (f"{c_time:.2f}", ratio, f"{c_cost:.10e}", f"{rel:+.1e}",
                       c.get("iterations", "?"), f"{peak(c):.0f}")
        else:
            c_time, c_cells = float("nan"), ("-",) * 6
        termination = a.get("termination", "?").split(" ")[0]
        a_cost = f"{number(a, 'final cost'):.10e}"
        if termination != "converged":
            a_cost += f" ({termination})"
        rows.append("| " + " | ".join([
            a.get("photos", "?"), a.get("tie points", "?"), f"{observations:.0f}",
            a.get("unknowns", "?"), f"{a_time:.2f}", c_cells[0], c_cells[1], a_cost, c_cells[2],
            c_cells[3], f"{a.get('iterations', '?')} / {c_cells[4]}",
            f"{peak(a):.0f} / {c_cells[5]}", f"{len(a_runs)} / {len(c_runs)}",
            loads(a_runs + c_runs)]) + " |")
        growth.append((a.get("photos", "?"), observations, a_time, c_time, peak(a),
                       peak(c) if c_runs else float("nan")))
        phase_runs.append(a)
        phases.append("| " + " | ".join(
            [a.get("photos", "?"), f"{a_time:.2f}"] +
            [f"{number(a, key):.2f} ({1e6 * number(a, key) / observations:.2f})"
             for key in PHASES] +
            [a.get("page faults in set-up / iterations", "?"), a.get("ordering", "?")]) + " |")
    base = growth[0] if growth else None
    now = measured_at(glob.glob(os.path.join(out, "alidade_*_*.txt")) +
                      glob.glob(os.path.join(out, "ceres_*_*.txt")))
    growth_rows = []
    for photos, obs, a_time, c_time, a_mem, c_mem in growth:
        a_us = 1e6 * a_time / obs
        a_bytes = a_mem * 2**20 / obs
        growth_rows.append("| " + " | ".join([
            photos, f"{obs:.0f}", f"{a_us:.2f}", f"{1e6 * c_time / obs:.2f}",
            f"{a_bytes:.0f}", f"{c_mem * 2**20 / obs:.0f}",
            f"{a_us / (1e6 * base[2] / base[1]):.2f}",
            f"{a_bytes / (base[4] * 2**20 / base[1]):.2f}"]) + " |")
    return f"""## Aerial blocks

`bench/run_aerial.sh`: `aerial_block SPEC --threads 2` (alidade: lsq::Adjustment with
the solver options of `alidade adjust`) against `ceres_aerial SPEC --threads 2`
(Ceres 2.1.0, SPARSE_SCHUR, Levenberg-Marquardt, tie points eliminated), both on the same
problem: the block simulated in memory from `bench/aerial.spec` plus one flight line
(1:5000, 153 mm camera, strips x photos + 2 cross strips; 18 x 25, 36 x 52, 72 x 108), the
spec's estimates applied and the lsq problem built as `alidade adjust` builds it
(bench/aerial_problem.hpp). GPS and IMU on every photo, a GPS shift and an IMU heading-rate
drift per strip, lever arm and boresight free, control on a 5 km grid, tie points on a 55 m
ground grid. Ceres evaluates alidade's own observation models (analytic Jacobians),
whitened as lsq whitens them, so both minimise the same v^T P v. Stopping rules: alidade's
(lsq/solver.hpp: correction below 1e-4 of its sigma and relative change of v^T P v below
1e-8, at most 20 iterations); Ceres at most 20 iterations, function tolerance 1e-8,
gradient tolerance at its default, parameter tolerance off (its default of 1e-8
relative to the norm of all parameters, UTM coordinates included, stops Ceres with
decimetre corrections to come). Times are of the solve alone
(simulation and problem building excluded), medians over the runs, made in rounds of one
run of every size (the solvers taking turns), so that all sizes meet the same machine
conditions; cost (v^T P v / 2), iterations and peak memory (getrusage ru_maxrss of the whole
process, simulation included) are those of the median run. Observations count residual
components (two per image point). Both executables call base::keep_freed_memory
(base/memory_policy.hpp) first, as `alidade` does: freed memory stays with the process
for reuse instead of being mapped fresh.

Machine: {os.cpu_count()} cores, {os_name()}, shared with other jobs; {now}.
Load average (1 min) before each run is in the last column;
before the first and after the last run of each size: {'; '.join(f'{b} / {e}' for b, e in
zip(first_loads, last_loads))}.

| photos | tie points | observations | unknowns | alidade s | Ceres s | ratio | alidade cost | Ceres cost | (a - c) / c | iterations a / c | peak MiB a / c | runs a / c | load (1 min) per run |
|---|---|---|---|---|---|---|---|---|---|---|---|---|---|
{chr(10).join(rows)}

Growth across the series (time and peak memory per observation component; the last two
columns relative to the smallest block, 1.00 = linear growth):

| photos | observations | alidade us/obs | Ceres us/obs | alidade bytes/obs | Ceres bytes/obs | alidade time/obs vs smallest | alidade memory/obs vs smallest |
|---|---|---|---|---|---|---|---|
{chr(10).join(growth_rows)}

Where alidade's time goes (median run of each size; seconds summed over the
iterations, in parentheses microseconds per observation component; the set-up is the
pattern of the reduced system and its symbolic analysis, once per adjustment; the
ordering is the one lsq/detail/cholmod/block_ordering.cpp kept, by fewer factorisation flops; page
faults are the minor faults of the process, 4 KiB or 2 MiB each):

| photos | solve s | set-up | assembly | factorisation | solve and back-substitution | evaluation | page faults set-up / iterations | ordering |
|---|---|---|---|---|---|---|---|---|
{chr(10).join(phases)}

{factorisation_section(out, sizes)}{scaling_section(out, sizes, phase_runs)}
"""


def reliability_section(out):
    paths = sorted(glob.glob(os.path.join(out, "reliability_2000_*.txt")))
    if not paths:
        return None
    runs = [read_run(p) for p in paths]
    solve, r = median_run(runs, "time")
    quality = statistics.median(number(x, "quality time") for x in runs)
    covariance = statistics.median(number(x, "covariance time") for x in runs)
    reliability = statistics.median(number(x, "reliability time") for x in runs)
    ratios = [number(x, "quality time") / number(x, "time") for x in runs]
    now = measured_at(paths)
    return f"""## Reliability cost

`aerial_block SPEC --threads 2 --reliability` on the 2000-photo block of "Aerial blocks"
(run by `bench/run_aerial.sh`): after the adjustment, the quality assessment of
models/pipeline/adjust_block.cpp, timed apart: the cofactors (lsq::Adjustment::covariance: the
reduced system factored at the estimates, Takahashi selected inverse, point blocks
Q_pp and Q_pc) and the reliability of every observation (lsq::compute_reliability:
redundancy numbers, w- and tau-tests, MDB, external reliability, block tests) with the
group statistics. Target: quality time <= solve time. Medians of {len(runs)} runs; {now};
load average (1 min) before each run: {loads(runs)}.

| photos | observations | solve s | iterations | covariance s | reliability s | quality s | quality / solve (per run) | sum r_i / redundancy |
|---|---|---|---|---|---|---|---|---|
| {r.get('photos', '?')} | {r.get('observations', '?')} | {solve:.2f} | {r.get('iterations', '?')} | {covariance:.2f} | {reliability:.2f} | {quality:.2f} | {', '.join(f'{x:.2f}' for x in ratios)} | {r.get('sum of redundancy numbers', '?').split(' ')[0]} / {r.get('redundancy', '?')} |

Eigen's OpenMP split of the mid-sized products made the supernodal recurrences 3 times
slower on 2 threads, so each supernode's products run on one thread and the threads
share the supernodes of each level of the elimination tree. The largest remaining share
of the quality time is memory touched for the first time, about 300 MB (Q_pr, the
reliability arrays, Z).
"""


def replace_section(text, title, body):
    pattern = re.compile(r"^## " + re.escape(title) + r"\n.*?(?=^## |\Z)", re.M | re.S)
    if pattern.search(text):
        return pattern.sub(lambda _: body + "\n", text, count=1)
    return text.rstrip("\n") + "\n\n" + body


def main():
    out, readme = sys.argv[1], sys.argv[2]
    aerial = aerial_section(out)
    reliability = reliability_section(out)
    with open(readme) as f:
        text = f.read()
    text = replace_section(text, "Aerial blocks", aerial)
    if reliability:
        text = replace_section(text, "Reliability cost", reliability)
    with open(readme, "w") as f:
        f.write(text.rstrip("\n") + "\n")
    print(aerial)
    if reliability:
        print(reliability)


if __name__ == "__main__":
    main()
