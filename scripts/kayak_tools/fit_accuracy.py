"""scripts/fit-accuracy: how well forces computed from fitted tasks match those of the known
motion the data were made from (docs/MODEL.md, "Tasks from measured data").

For each known motion (the sample's Fourier motion, and a phase-wise one: the same motion with
its phase warped so that the catch is sharper, which no short Fourier series holds) and each
stroke rate, synthetic data are made: 5 cycles at 100 Hz, noise 2 mm on the paddle position
and 0.01 rad on the angles, a gap of 0.3 s and 1 % missing cells. `scripts/fit-tasks`'s fit
(complexity chosen from the data) gives a Fourier set and a phase-wise table; the FMU runs
each, and the known motion itself (a Fourier set, or a dense task table of the warped motion),
for 8 s. Compared over the last 5 s (report.summarize's window): the peak rope tension (the
larger side), the mean rope power, every joint angle (the largest difference), and the fitted
stroke rate. Targets: 5 %, 3 %, 0.01 rad and 0.2 strokes/min.

    scripts/fit-accuracy [--rates 80,90,100] [--seed 1] [--json FILE]
    scripts/fit-accuracy --coverage N [--members M] [--rates R] [--motions M]
                                            (the coverage of the bootstrap's 90 % intervals)
"""
from __future__ import annotations

import argparse
import json
import pathlib
import sys
import tempfile

import numpy as np

from . import fit_tasks as ft
from . import fmu_run, report, sample_data, tasktable

NOISE = [0.002, 0.002, 0.002, 0.01, 0.01, 0.01, 0.01]  # m x 3, rad x 4
CYCLES = 5
RATE_HZ = 100.0
DURATION = 8.0  # s of FMU run; compared over the last 5 s
TARGETS = {"peak_tension": 0.05, "mean_power": 0.03, "joint_angle": 0.01, "stroke_rate": 0.2}
WARP = 0.06  # amplitude of the phase warp of the phase-wise motion (fraction of a cycle)


def warped_phase(u):
    """The phase-wise motion's warp: u + WARP sin(2 pi u) (strictly increasing for
    WARP < 1/(2 pi)); it compresses the half cycle around u = 0.5 and stretches the other."""
    return u + WARP * np.sin(2.0 * np.pi * u)


def known_values(kind, coef, u):
    """(n, 7) values of the known motion at phase u."""
    w = warped_phase(u) if kind == "phases" else u
    return np.column_stack([ft.fourier_eval(coef[j], w) for j in range(7)])


def make_data(kind, coef, rate, seed, cycles=CYCLES, noise_scale=1.0):
    rng = np.random.default_rng(seed)
    T = 120.0 / rate
    t = np.arange(int(round((cycles * T + 0.2) * RATE_HZ)) + 1) / RATE_HZ
    gap0 = 0.5 * t[-1]
    t = t[(t < gap0) | (t >= gap0 + 0.3)]
    x = known_values(kind, coef, np.mod(t / T, 1.0))
    x = x + rng.normal(0.0, 1.0, x.shape) * np.array(NOISE) * noise_scale
    x[rng.random(x.shape) < 0.01] = np.nan
    return t, x


def write_csv(path, t, x):
    with open(path, "w") as f:
        f.write(",".join(["time"] + tasktable.TASK_NAMES) + "\n")
        for i in range(len(t)):
            f.write(",".join("" if np.isnan(v) else repr(float(v)) for v in [t[i], *x[i]]) + "\n")
    return path


def table_sets(path, phases, values, rate):
    tasktable.write_table(path, phases, values)
    return {"task.source": 2, "task.file": str(path), "task.strokeRate": rate}


def known_sets(kind, coef, rate, work):
    if kind == "fourier":
        return ft.fourier_parameters({"fourier": {"coef": coef}, "T": 120.0 / rate})
    u = np.arange(400) / 400.0
    phases = np.append(u, 1.0)
    values = known_values(kind, coef, phases)
    return table_sets(work / f"known-{kind}-{rate}.csv", phases, values, rate)


def run(sets, fmu):
    names, data = fmu_run.run(fmu, DURATION, 1e-3, sets)
    cols = fmu_run.columns(names, data)
    summary = report.summarize(cols, sets["task.strokeRate"], default_scenario=False)
    # the angles over the same last 5 s in every run (the runs share the time grid)
    m = cols["time"] >= DURATION - 5.0 - 1e-9
    angles = np.column_stack([cols[n][m] for n in names if n.startswith("joint.")
                              and n.endswith(".angle")])
    mt = summary["metrics"]
    return {"peak": max(mt["peak_rope_force_right"], mt["peak_rope_force_left"]),
            "power": mt["mean_rope_power"], "angles": angles}


def compare(fit, ref):
    return {"peak_tension": (fit["peak"] - ref["peak"]) / ref["peak"],
            "mean_power": (fit["power"] - ref["power"]) / ref["power"],
            "joint_angle": float(np.max(np.abs(fit["angles"] - ref["angles"])))}


def case(kind, rate, seed, fmu, work, cycles=CYCLES, noise_scale=1.0):
    coef = sample_data.coefficients()
    t, x = make_data(kind, coef, rate, seed, cycles, noise_scale)
    res = ft.fit(write_csv(work / f"data-{kind}-{rate}.csv", t, x))
    fitted_rate = 120.0 / res["T"]
    ref = run(known_sets(kind, coef, rate, work), fmu)
    sel = res["selection"]
    out = {"motion": kind, "rate": rate, "fitted_rate": fitted_rate, "cycles": cycles,
           "noise_scale": noise_scale, "written_form": ft.DEFAULT_FORM,
           "harmonics": sel["harmonics"], "knots_per_phase": sel["knots_per_phase"],
           "harmonics_kept": sum(len(v) for v in sel["used"]["harmonics_kept"].values()),
           "chosen_form": sel["form"], "fits": {}}
    fourier = ft.fourier_parameters(res)
    ph, vals = tasktable.table_rows(res["spline"])
    phases = table_sets(work / f"fit-{kind}-{rate}.csv", ph, vals, fitted_rate)
    for form, sets in (("fourier", fourier), ("phases", phases)):
        d = compare(run(sets, fmu), ref)
        d["stroke_rate"] = fitted_rate - rate
        d["ok"] = all(abs(d[k]) <= TARGETS[k] for k in TARGETS)
        out["fits"][form] = d
    return out


def _member_figures(args):
    """(peak tension, mean power) of one task set (a worker of the coverage study)."""
    sets, fmu = args
    r = run(sets, fmu)
    return r["peak"], r["power"]


def coverage(n_sets, members, rate, fmu, work, kind="fourier", jobs=2):
    """The coverage of the bootstrap's 90 % intervals: `n_sets` seeded data sets of the known
    motion, each fitted (complexity chosen) and bootstrapped with `members` sets run through
    the FMU; the share of data sets whose 5-95 % interval of the peak rope tension and of the
    mean rope power contains the known motion's value."""
    from concurrent.futures import ProcessPoolExecutor

    coef = sample_data.coefficients()
    known = run(known_sets(kind, coef, rate, work), fmu)
    kinds = ("expanded", "percentile")
    hits = {i: {"peak_tension": 0, "mean_power": 0} for i in kinds}
    widths = {i: {"peak_tension": [], "mean_power": []} for i in kinds}
    folds = []
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        for s in range(1, n_sets + 1):
            t, x = make_data(kind, coef, rate, 1000 + s)
            res = ft.fit(write_csv(work / f"cov-{s}.csv", t, x))
            boot = ft.bootstrap(res, members, seed=s)
            folds.append(ft.resampled_cycles(res))
            sets = [ft.fourier_parameters(b) for b in boot]
            figs = np.array(list(pool.map(_member_figures, [(q, fmu) for q in sets])))
            for k, col, ref in (("peak_tension", 0, known["peak"]),
                                ("mean_power", 1, known["power"])):
                lo, _, hi = ft.expanded_interval(figs[:, col], folds[-1])
                plo, phi = np.percentile(figs[:, col], [5, 95])
                for i, (a, b) in zip(kinds, ((lo, hi), (plo, phi))):
                    hits[i][k] += int(a <= ref <= b)
                    widths[i][k].append((b - a) / ref)
            print(f"coverage: data set {s}/{n_sets}: {hits}", file=sys.stderr)
    return {"data_sets": n_sets, "members": members, "rate": rate, "motion": kind,
            "cycles_resampled": sorted(set(folds)),
            "coverage": {i: {k: v / n_sets for k, v in hits[i].items()} for i in kinds},
            "median_relative_width": {i: {k: float(np.median(v)) for k, v in widths[i].items()}
                                      for i in kinds}}


def markdown(rows):
    head = ("| motion | rate | chosen N (harmonics kept of 7 N), K, lower CV | fit | "
            "peak tension | mean rope power | "
            "largest joint-angle difference | stroke rate | targets |")
    lines = [head, "|" + "---|" * 9]
    for r in rows:
        for form, d in r["fits"].items():
            mark = " (written)" if form == r["written_form"] else ""
            lines.append(
                f"| {r['motion']} | {r['rate']:g} | {r['harmonics']} ({r['harmonics_kept']} of "
                f"{7 * r['harmonics']}), {r['knots_per_phase']}, "
                f"{r['chosen_form']} | {form}{mark} | {100 * d['peak_tension']:+.1f} % | "
                f"{100 * d['mean_power']:+.1f} % | {d['joint_angle']:.4f} rad | "
                f"{d['stroke_rate']:+.3f} /min | {'met' if d['ok'] else 'missed'} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="scripts/fit-accuracy", description=__doc__.split("\n\n")[0])
    ap.add_argument("--rates", default="80,90,100")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--motions", default="fourier,phases")
    ap.add_argument("--cycles", type=int, default=CYCLES, help=f"cycles of data ({CYCLES})")
    ap.add_argument("--noise-scale", type=float, default=1.0,
                    help="the noise levels times this (1: 2 mm and 0.01 rad)")
    ap.add_argument("--json", type=pathlib.Path, default=None)
    ap.add_argument("--fmu", default=str(fmu_run.DEFAULT_FMU))
    ap.add_argument("--coverage", type=int, default=0, metavar="N",
                    help="instead: the coverage of the bootstrap's 90 %% intervals over N "
                         "seeded data sets (the first motion, the first rate)")
    ap.add_argument("--members", type=int, default=29, help="bootstrap sets per data set (29)")
    a = ap.parse_args(argv)
    if a.coverage:
        with tempfile.TemporaryDirectory(prefix="kayak-fit-coverage-") as tmp:
            c = coverage(a.coverage, a.members, float(a.rates.split(",")[0]), a.fmu,
                         pathlib.Path(tmp), kind=a.motions.split(",")[0])
        print(json.dumps(c, indent=2))
        if a.json:
            a.json.write_text(json.dumps(c, indent=2))
        return 0
    rates = [float(v) for v in a.rates.split(",")]
    rows = []
    with tempfile.TemporaryDirectory(prefix="kayak-fit-accuracy-") as tmp:
        for kind in a.motions.split(","):
            for i, rate in enumerate(rates):
                rows.append(case(kind, rate, a.seed + i, a.fmu, pathlib.Path(tmp), a.cycles,
                                 a.noise_scale))
                print(markdown(rows[-1:]).splitlines()[-2], file=sys.stderr)
    print(markdown(rows))
    if a.json:
        a.json.write_text(json.dumps(rows, indent=2))
    return 0 if all(r["fits"][r["written_form"]]["ok"] for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
