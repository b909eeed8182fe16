"""The project's synthetic sample of measured task signals (not a measurement): a known
Fourier motion (the FMU's default tasks with a few higher harmonics, at a stroke rate other
than the default) sampled at 100 Hz for 40 s, with Gaussian noise, two gaps of missing rows
and scattered missing cells.

    python -m kayak_tools.sample_data [--output DIR]

Writes DIR/tasks.csv (the input of scripts/fit-tasks) and DIR/truth.json (the motion, the
noise levels and the gaps it was made with). Deterministic (fixed random seed).
"""
from __future__ import annotations

import argparse
import json
import pathlib
import sys

import numpy as np

from .tasktable import TASK_NAMES

ROOT = pathlib.Path(__file__).resolve().parents[2]
DEFAULT_DIR = ROOT / "data" / "synthetic-paddling"

# the FMU's default coefficients c1..c5 (src/params.rs DEFAULT_COEFFICIENTS)
DEFAULT_C = [
    [0.35, 0.0, 0.0, 0.06, 0.0],
    [0.0, 0.0, 0.08, 0.0, 0.0],
    [0.42, 0.0, 0.0, 0.04, 0.0],
    [0.0, 0.60, 0.0, 0.0, 0.0],
    [0.0, -0.20, -0.55, 0.0, 0.0],
    [0.0, 0.17, 0.0, 0.0, 0.0],
    [0.0, 0.35, 0.0, 0.0, 0.0],
]
HARMONICS = 4
# added terms (task index, coefficient number c_n, value): odd harmonics in the signals that
# change sign from the right to the left stroke, even ones in the symmetric Px, Pz
EXTRA = [(0, 8, 0.012), (2, 9, -0.008), (3, 7, 0.05), (4, 6, 0.04), (4, 7, -0.03), (6, 6, 0.03)]
STROKE_RATE = 86.0  # strokes/min
RATE_HZ = 100.0
DURATION = 40.0
NOISE = [0.003, 0.003, 0.003, 0.01, 0.01, 0.01, 0.01]  # m, m, m, rad x 4
GAPS = [(12.0, 12.6), (25.0, 25.35)]  # s: rows removed
MISSING_CELLS = 0.01  # fraction of cells left empty
SEED = 12


def coefficients(harmonics=HARMONICS):
    """(7, 2N+1) coefficients of the sample's motion."""
    c = np.zeros((7, 2 * harmonics + 1))
    c[:, :5] = DEFAULT_C
    for j, n, v in EXTRA:
        c[j, n - 1] = v
    return c


def series(c, t, period):
    b = 2.0 * np.pi * t / period
    x = np.full_like(t, c[0])
    for k in range(1, (len(c) - 1) // 2 + 1):
        x += c[2 * k - 1] * np.cos(k * b) + c[2 * k] * np.sin(k * b)
    return x


def make(coef, stroke_rate, duration, rate_hz, noise, gaps, missing, seed):
    """(t, x (n, 7) with NaN for missing cells): the motion plus noise, gaps removed."""
    rng = np.random.default_rng(seed)
    t = np.arange(int(round(duration * rate_hz)) + 1) / rate_hz
    keep = np.ones(len(t), bool)
    for a, b in gaps:
        keep &= ~((t >= a) & (t < b))
    t = t[keep]
    period = 120.0 / stroke_rate
    x = np.column_stack([series(coef[j], t, period) + rng.normal(0.0, noise[j], len(t))
                         for j in range(7)])
    if missing > 0:
        x[rng.random(x.shape) < missing] = np.nan
    return t, x


def write_csv(path, t, x, comment):
    with open(path, "w") as f:
        for line in comment.splitlines():
            f.write(f"# {line}\n")
        f.write(",".join(["time"] + TASK_NAMES) + "\n")
        for i in range(len(t)):
            cells = ["" if np.isnan(v) else f"{v:.6f}" for v in x[i]]
            f.write(f"{t[i]:.3f}," + ",".join(cells) + "\n")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="scripts/make-sample-data",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("--output", default=str(DEFAULT_DIR), help="folder (data/synthetic-paddling)")
    a = ap.parse_args(argv)
    out = pathlib.Path(a.output)
    out.mkdir(parents=True, exist_ok=True)
    c = coefficients()
    t, x = make(c, STROKE_RATE, DURATION, RATE_HZ, NOISE, GAPS, MISSING_CELLS, SEED)
    write_csv(out / "tasks.csv", t, x, (
        "SYNTHETIC sample of measured task signals, NOT a measurement: made by\n"
        "scripts/make-sample-data (scripts/kayak_tools/sample_data.py) from a known Fourier\n"
        f"motion ({HARMONICS} harmonics, {STROKE_RATE} strokes/min) plus Gaussian noise, with\n"
        "two gaps and scattered missing cells; the motion is in truth.json.\n"
        "Units: s, m (paddle middle in the trolley frame), rad."))
    truth = {
        "note": "synthetic: known motion + noise, made by scripts/make-sample-data",
        "stroke_rate": STROKE_RATE, "period": 120.0 / STROKE_RATE, "harmonics": HARMONICS,
        "coefficients": {n: [float(v) for v in c[j]] for j, n in enumerate(TASK_NAMES)},
        "noise_sd": dict(zip(TASK_NAMES, NOISE)),
        "sample_rate_hz": RATE_HZ, "duration": DURATION, "gaps": GAPS,
        "missing_cells": MISSING_CELLS, "seed": SEED,
    }
    (out / "truth.json").write_text(json.dumps(truth, indent=2) + "\n")
    print(f"wrote {out / 'tasks.csv'} ({len(t)} rows) and {out / 'truth.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
