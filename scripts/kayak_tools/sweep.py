"""Parameter study in the spirit of the paper's design question: how the bungee stiffness and
the flywheel inertia shape the trolley's surge and the rope forces. Each grid point is one FMU
run (fmpy, inside a Dask worker); the metrics are taken over the last whole cycles (report.py).

    python -m kayak_tools.sweep [--grid NAME=v1,v2,... NAME2=...] [--duration S] [--step S]
        [--set NAME=VALUE ...] [--output DIR] [--scheduler ADDRESS] [--workers N]
"""
from __future__ import annotations

import argparse
import csv
import itertools
import pathlib
import sys
import time

import numpy as np

from . import fmu_run, report

DEFAULT_GRID = {
    "bungee.a1": [-150.0, -300.0, -600.0],
    "brake.shaft.inertia": [0.0075, 0.015, 0.03],
}
METRICS = {  # key -> (label, unit)
    "trolley_peak_acceleration": ("peak trolley |acceleration|", "m/s²"),
    "trolley_surge_range": ("trolley surge range", "m"),
    "peak_rope_force": ("peak rope force", "N"),
    "mean_rope_power": ("mean rope power", "W"),
}


def point_metrics(summary) -> dict:
    mt = summary["metrics"]
    return {
        "trolley_peak_acceleration": mt["trolley_peak_acceleration"],
        "trolley_surge_range": mt["trolley_surge_range"],
        "peak_rope_force": max(mt["peak_rope_force_right"], mt["peak_rope_force_left"]),
        "mean_rope_power": mt["mean_rope_power"],
        "mean_brake_power": mt["mean_brake_power"],
        "mode_switches_per_cycle": mt["mode_switches_per_cycle"],
        "rope_slack_samples": mt["rope_slack_samples"],
    }


def run_point(fmu, values, duration, step=1e-3, window=5.0):
    """One grid point (runs in a worker): the FMU with `values` as start values, then the
    metrics of point_metrics, its status "ok" and the number of FMU warnings; a point the FMU
    refuses gives status "failed" and the FMU's message (the other points still run).
    Module-level so that Dask can pickle it by reference."""
    md = fmu_run.model_description(fmu)
    messages = []
    try:
        names, data = fmu_run.run(fmu, duration, step, values, messages=messages)
    except fmu_run.FMUError as e:
        return {"status": "failed", "message": str(e)}
    cols = fmu_run.columns(names, data)
    rate = values.get("task.strokeRate", fmu_run.default_parameter(md, "task.strokeRate"))
    warnings = fmu_run.dedup_warnings(messages)
    r = point_metrics(report.summarize(cols, rate, window, warnings))
    r["warnings"] = sum(w["count"] for w in warnings)
    r["status"] = "ok"
    r["message"] = "; ".join(w["message"] for w in warnings)
    return r


def parse_grid(md, specs) -> dict:
    grid = {}
    for spec in specs:
        if "=" not in spec:
            raise fmu_run.ParameterError(f"--grid expects NAME=v1,v2,..., got '{spec}'")
        name, vals = spec.split("=", 1)
        name = name.strip()
        var = fmu_run.check_parameter_name(md, name)
        try:
            grid[name] = [fmu_run._convert(var, v) for v in vals.split(",") if v.strip()]
        except ValueError as e:
            raise fmu_run.ParameterError(f"--grid {name}: {e}") from None
        if not grid[name]:
            raise fmu_run.ParameterError(f"--grid {name}: no values")
    return grid


def points(grid):
    names = list(grid)
    return [dict(zip(names, combo)) for combo in itertools.product(*grid.values())]


class _ByValue:
    """A function shipped by value (cloudpickle): unpickles as the function itself, so the
    scheduler and the workers of an existing cluster need not have this package installed
    (only fmpy and numpy)."""

    def __init__(self, func):
        import cloudpickle

        import kayak_tools

        for mod in [kayak_tools] + [m for n, m in sys.modules.items()
                                    if n.startswith("kayak_tools.")]:
            cloudpickle.register_pickle_by_value(mod)
        try:
            self.blob = cloudpickle.dumps(func)
        finally:
            for n in list(cloudpickle.list_registry_pickle_by_value()):
                if n == "kayak_tools" or n.startswith("kayak_tools."):
                    cloudpickle.unregister_pickle_by_value(sys.modules[n])
        self.func = func

    def __call__(self, *args, **kwargs):
        return self.func(*args, **kwargs)

    def __reduce__(self):
        import cloudpickle

        return (cloudpickle.loads, (self.blob,))


def _client(scheduler, workers, scratch):
    """A client of the scheduler, or of a local cluster whose workers keep their scratch
    space in `scratch` (a temporary folder the caller removes)."""
    import dask
    from dask.distributed import Client, LocalCluster

    if scheduler:
        client = Client(scheduler)
        return client, None
    with dask.config.set({"temporary-directory": scratch}):
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, local_directory=scratch)
    return Client(cluster), cluster


def sweep(fmu, grid, duration, step=1e-3, window=5.0, fixed=None, scheduler=None, workers=2,
          progress=True):
    """Runs every grid point on a Dask cluster; returns a list of rows (grid values + metrics)
    in grid order."""
    import shutil
    import tempfile

    from dask.distributed import as_completed

    pts = points(grid)
    scratch = tempfile.mkdtemp(prefix="kayak-dask-")
    try:
        client, cluster = _client(scheduler, workers, scratch)
    except BaseException:
        shutil.rmtree(scratch, ignore_errors=True)
        raise
    func = _ByValue(run_point) if scheduler else run_point
    try:
        futures = []
        for p in pts:
            values = dict(fixed or {})
            values.update(p)
            futures.append(client.submit(func, str(fmu), values, duration, step, window,
                                         pure=False))
        index = {f.key: i for i, f in enumerate(futures)}
        results = [None] * len(pts)
        it = as_completed(futures)
        if progress:
            from tqdm import tqdm

            it = tqdm(it, total=len(futures), desc="sweep", unit="run", file=sys.stderr)
        for fut in it:
            try:
                results[index[fut.key]] = fut.result()
            except Exception as e:  # noqa: BLE001 - a lost worker: record, keep the rest
                results[index[fut.key]] = {"status": "failed",
                                           "message": " ".join(str(e).split())}
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
        shutil.rmtree(scratch, ignore_errors=True)
    return [dict(p, **r) for p, r in zip(pts, results)]


RESULT_KEYS = list(METRICS) + ["mean_brake_power", "mode_switches_per_cycle",
                               "rope_slack_samples", "warnings", "status", "message"]


def write_csv(path, grid, rows):
    """One row per grid point: the grid values, the metrics (empty for a failed point), the
    status ("ok" or "failed") and the message (the FMU's error, or its warnings)."""
    keys = list(grid) + RESULT_KEYS
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: repr(float(r[k])) if isinstance(r.get(k), float) else r.get(k, "")
                        for k in keys})


def _label(md, name):
    if md is None:
        return name
    v = {x.name: x for x in md.modelVariables}.get(name)
    unit = getattr(v, "unit", None) or (v.declaredType.unit if v is not None and v.declaredType
                                        is not None else None)
    return f"{name} [{unit}]" if unit else name


def heatmaps(grid, rows, path, title="", md=None):
    """One heat map per metric over the first two grid parameters (a 1-D grid: one row)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(grid)
    if len(names) > 2:
        print("note: heat maps drawn only for 1- or 2-parameter grids", file=sys.stderr)
        return False
    ny_name = names[0]
    nx_name = names[1] if len(names) == 2 else None
    ys = grid[ny_name]
    xs = grid[nx_name] if nx_name else [None]
    fig, axs = plt.subplots(2, 2, figsize=(12, 9))
    for ax, (key, (label, unit)) in zip(axs.ravel(), METRICS.items()):
        z = np.full((len(ys), len(xs)), np.nan)
        for r in rows:
            i = ys.index(r[ny_name])
            j = xs.index(r[nx_name]) if nx_name else 0
            z[i, j] = r[key] if r.get("status", "ok") == "ok" else np.nan
        im = ax.imshow(z, origin="lower", aspect="auto", cmap="viridis")
        ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs] if nx_name else [""])
        ax.set_yticks(range(len(ys)), [f"{y:g}" for y in ys])
        ax.set_ylabel(_label(md, ny_name))
        ax.set_xlabel(_label(md, nx_name) if nx_name else "")
        lo, hi = (np.nanmin(z), np.nanmax(z)) if np.isfinite(z).any() else (0.0, 1.0)
        for i in range(len(ys)):
            for j in range(len(xs)):
                v = z[i, j]
                if not np.isfinite(v):
                    ax.text(j, i, "failed", ha="center", va="center", fontsize=10)
                    continue
                dark = hi > lo and (v - lo) / (hi - lo) < 0.5
                txt = f"{v:.3f}" if abs(v) < 10 else f"{v:.0f}"
                ax.text(j, i, txt, ha="center", va="center",
                        color="white" if dark else "black", fontsize=10)
        fig.colorbar(im, ax=ax, label=f"{label} [{unit}]")
        ax.set_title(f"{label} [{unit}]")
    fig.suptitle(title or "Parameter study", fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return True


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="scripts/sweep", description=__doc__.split("\n\n")[0])
    p.add_argument("--grid", nargs="+", default=[], metavar="NAME=v1,v2,...",
                   help="grid axes (default bungee.a1=-150,-300,-600 "
                        "brake.shaft.inertia=0.0075,0.015,0.03)")
    p.add_argument("--duration", type=float, default=10.0, help="simulated time per run [s]")
    p.add_argument("--step", type=float, default=1e-3, help="communication step [s]")
    p.add_argument("--window", type=float, default=5.0, help="analysis window [s]")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="fixed parameter for every run (repeatable)")
    p.add_argument("--output", default="out/sweep", help="output folder (out/sweep)")
    p.add_argument("--scheduler", default=None, help="address of an existing Dask scheduler")
    p.add_argument("--workers", type=int, default=2, help="local cluster workers (2)")
    p.add_argument("--fmu", default=str(fmu_run.DEFAULT_FMU), help=argparse.SUPPRESS)
    p.add_argument("--no-progress", action="store_true")
    a = p.parse_args(argv)
    fmu = pathlib.Path(a.fmu).resolve()
    md = fmu_run.model_description(fmu)
    try:
        grid = parse_grid(md, a.grid) if a.grid else dict(DEFAULT_GRID)
        fixed = fmu_run.parse_sets(md, a.set)
    except fmu_run.ParameterError as e:
        print(f"scripts/sweep: {e}", file=sys.stderr)
        return 2
    out = pathlib.Path(a.output)
    out.mkdir(parents=True, exist_ok=True)
    n = int(np.prod([len(v) for v in grid.values()]))
    where = a.scheduler or f"a local Dask cluster ({a.workers} workers)"
    print(f"sweep: {n} runs of {a.duration:g} s on {where}: "
          + " x ".join(f"{k} {v}" for k, v in grid.items()), file=sys.stderr)
    t0 = time.perf_counter()
    rows = sweep(fmu, grid, a.duration, a.step, a.window, fixed, a.scheduler, a.workers,
                 progress=not a.no_progress)
    wall = time.perf_counter() - t0
    write_csv(out / "sweep.csv", grid, rows)
    heatmaps(grid, rows, out / "sweep.png",
             f"Parameter study: {a.duration:g} s runs, metrics over the last whole cycles",
             md=md)
    keys = list(grid) + list(METRICS)
    print("  ".join(f"{k:>26s}" for k in keys) + "  warnings")
    failed = 0
    for r in rows:
        if r.get("status") == "failed":
            failed += 1
            print("  ".join(f"{r[k]:>26.6g}" for k in grid) + f"  failed: {r['message']}")
        else:
            print("  ".join(f"{r[k]:>26.6g}" for k in keys) + f"  {r['warnings']:8d}")
    print(f"wrote {out / 'sweep.csv'}, {out / 'sweep.png'} ({wall:.1f} s wall time)")
    if failed:
        print(f"scripts/sweep: {failed} of {len(rows)} point(s) failed (see the status and "
              "message columns)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
