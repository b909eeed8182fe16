"""Parameter study in the spirit of the paper's design question: how the bungee stiffness and
the flywheel inertia shape the trolley's surge and the rope forces. Each grid point is one FMU
run (fmpy, inside a Dask worker); the metrics are taken over the last whole cycles (report.py).
The workers need only the packages of scripts/requirements-worker.txt: the FMU reaches each
one once as bytes, the point function by value.

    python -m kayak_tools.sweep [--grid NAME=v1,v2,... NAME2=...] [--duration S] [--step S]
        [--set NAME=VALUE ...] [--output DIR] [--scheduler ADDRESS] [--workers N] [--resume]
"""
from __future__ import annotations

import argparse
import csv
import itertools
import json
import os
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


class ClusterError(RuntimeError):
    """The scheduler cannot be reached, or has no workers."""


WAIT_FOR_WORKERS = 120.0  # [s] for a scheduler whose workers are still starting (jobqueue)
RETRIES = 2  # reruns of a point whose function raised (not an FMU error: that is a row)
ALLOWED_FAILURES = 3  # reruns of a point whose worker died (the local cluster's setting)


#: IK conditioning below which the criterion folded (src/plausibility.rs FOLD_CONDITIONING)
FOLD_CONDITIONING = 1e-3
#: task residual above which a point gets a warning [m] (src/study.rs TASK_RESIDUAL_WARNING)
TASK_RESIDUAL_WARNING = 1e-6
#: contact-constraint violation above which a point gets a warning [N] (as the study)
CONTACT_VIOLATION_WARNING = 1e-6
#: the reasons of a "warning", in the order they are listed
REASONS = ("slack rope", "IK jump", "artefact", "fold", "missed plausibility target",
           "contact violation", "task residual", "FMU warning")


def point_status(summary) -> tuple[str, list[str], list[str]]:
    """(status, reasons, details) of a completed run from its summary: "ok", or "warning"
    with the reasons (labels of REASONS) and a detail for each (which target, how far): a
    rope that went slack, an IK branch jump, a joint-acceleration artefact
    (diagnostics.ikArtefacts) or a fold (conditioning below
    FOLD_CONDITIONING), a missed plausibility target, a violated contact constraint, a task
    the IK could not reach (residual above TASK_RESIDUAL_WARNING) or a warning of the FMU."""
    mt, ev = summary["metrics"], summary["events"]
    reasons, details = [], []

    def add(reason, detail):
        if reason not in reasons:
            reasons.append(reason)
        details.append(detail)

    if ev["rope_slack_any"]:
        add("slack rope", f"rope slack ({mt['rope_slack_samples']} samples in the window)")
    if ev["ik_jumps"] > 0:
        add("IK jump", f"{ev['ik_jumps']} IK branch jump(s)")
    if ev.get("ik_artefacts", 0) > 0:
        add("artefact", f"{ev['ik_artefacts']} joint-acceleration artefact(s) above 300 rad/s²")
    cond = mt.get("ik_conditioning_min", float("nan"))
    if cond == cond and cond < FOLD_CONDITIONING:
        add("fold", f"IK fold (conditioning {cond:.2e})")
    own = {"rope_slack_samples", "contact_violation_max"}  # reasons of their own
    for key, t in report.TARGETS.items():
        if t.kind == "plausibility" and key not in own and report.status(t, summary) == \
                "OUTSIDE":
            lo, hi = t.range_for(mt)
            add("missed plausibility target",
                f"{t.label.strip()} {mt[key]:.4g} {t.unit} (target {lo:g}..{hi:g})")
    if mt.get("contact_violation_max", 0.0) > CONTACT_VIOLATION_WARNING:
        add("contact violation",
            f"contact constraints violated by {mt['contact_violation_max']:.3g} N")
    if ev["task_residual_max"] > TASK_RESIDUAL_WARNING:
        add("task residual", f"task residual {ev['task_residual_max']:.3g} m")
    if ev.get("warnings", 0):
        add("FMU warning", f"{ev['warnings']} FMU warning(s)")
    reasons.sort(key=REASONS.index)
    return ("warning" if reasons else "ok"), reasons, details


def run_point(fmu, values, duration, step=1e-3, window=5.0):
    """One grid point (runs in a worker): the FMU (a file, or the folder of an unpacked one)
    with `values` as start values, then the metrics of point_metrics, its status ("ok", or
    "warning" with its reasons: point_status) and the number of FMU warnings; a point the FMU
    refuses gives status "failed" and the FMU's message (the other points still run)."""
    md = fmu_run.model_description(fmu)
    messages = []
    try:
        names, data = fmu_run.run(fmu, duration, step, values, messages=messages)
    except fmu_run.FMUError as e:
        return {"status": "failed", "message": str(e)}
    cols = fmu_run.columns(names, data)
    rate = values.get("task.strokeRate", fmu_run.default_parameter(md, "task.strokeRate"))
    warnings = fmu_run.dedup_warnings(messages)
    # the point's parameters (the model's start values, the point's over them): the contact
    # limits and the footrest-normal force use the run's contact parameters
    params = {n: fmu_run._convert(v, v.start) for n, v in fmu_run.parameters(md).items()
              if v.start is not None}
    params.update(values)
    summary = report.summarize(cols, rate, window, warnings, params=params)
    r = point_metrics(summary)
    r["warnings"] = sum(w["count"] for w in warnings)
    r["status"], reasons, details = point_status(summary)
    r["reasons"] = "; ".join(reasons)
    r["message"] = "; ".join(details + [w["message"] for w in warnings])
    return r


def unpacked_fmu(fmu_bytes, key):
    """The folder of the FMU `fmu_bytes` unpacked on this worker (worker side): one folder
    per FMU, `key` (GUID and content hash), in the Dask worker's local directory (removed
    with the worker), unpacked by the first point and reused by the later ones. Outside a
    worker: in the system's temporary folder."""
    import io
    import os
    import re
    import shutil
    import tempfile
    import zipfile

    try:
        from distributed import get_worker

        base = get_worker().local_directory
    except (ImportError, ValueError):
        base = tempfile.gettempdir()
    root = os.path.join(base, "kayak-fmu")
    d = os.path.join(root, re.sub(r"[^0-9A-Za-z._-]", "", key))
    if os.path.isfile(os.path.join(d, "modelDescription.xml")):
        return d
    os.makedirs(root, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix=".unpack-", dir=root)
    try:
        with zipfile.ZipFile(io.BytesIO(fmu_bytes)) as z:
            z.extractall(tmp)
        try:
            os.rename(tmp, d)  # atomic: a worker with several threads unpacks once
        except OSError:
            if not os.path.isfile(os.path.join(d, "modelDescription.xml")):
                raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return d


def remote_point(fmu_bytes, key, values, duration, step=1e-3, window=5.0):
    """run_point on a worker that has the FMU only as bytes (scattered once per worker)."""
    return run_point(unpacked_fmu(fmu_bytes, key), values, duration, step, window)


def parse_grid(md, specs) -> dict:
    """The grid axes of --grid NAME=v1,v2,...; a value given twice on an axis is kept once
    (an identical parameter set is not run twice)."""
    grid = {}
    for spec in specs:
        if "=" not in spec:
            raise fmu_run.ParameterError(f"--grid expects NAME=v1,v2,..., got '{spec}'")
        name, vals = spec.split("=", 1)
        name = name.strip()
        var = fmu_run.check_parameter_name(md, name)
        if name in grid:
            raise fmu_run.ParameterError(f"--grid {name}: given twice")
        try:
            conv = [fmu_run._convert(var, v) for v in vals.split(",") if v.strip()]
        except ValueError as e:
            raise fmu_run.ParameterError(f"--grid {name}: {e}") from None
        if not conv:
            raise fmu_run.ParameterError(f"--grid {name}: no values")
        grid[name] = list(dict.fromkeys(conv))
        if len(grid[name]) < len(conv):
            print(f"note: --grid {name}: {len(conv) - len(grid[name])} repeated value(s) "
                  "dropped", file=sys.stderr)
    return grid


def points(grid):
    names = list(grid)
    return [dict(zip(names, combo)) for combo in itertools.product(*grid.values())]


def _text(v) -> str:
    """A value as the CSV has it (floats by repr: read back exactly)."""
    return repr(float(v)) if isinstance(v, float) else str(v)


def point_key(point) -> tuple:
    return tuple((k, _text(v)) for k, v in point.items())


class _ByValue:
    """A function shipped by value (cloudpickle): unpickles as the function itself, so the
    scheduler and the workers need not have this package installed (only the packages of
    scripts/requirements-worker.txt)."""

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
        try:
            client = Client(scheduler, timeout=30)
        except (OSError, TimeoutError) as e:
            raise ClusterError(f"cannot reach the Dask scheduler {scheduler}: "
                               + " ".join(str(e).split())) from None
        return client, None
    with dask.config.set({"temporary-directory": scratch,
                          "distributed.scheduler.allowed-failures": ALLOWED_FAILURES}):
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, local_directory=scratch)
    return Client(cluster), cluster


class _Progress:
    """Points done, with a warning and failed, and the time left: a tqdm bar on a terminal,
    else a line at most every `every` seconds (and at the end). A background thread keeps it
    alive while no point arrives (the first points, a slow one): the bar's clock moves, or a
    line says what it waits for, so no wait is silent."""

    def __init__(self, total, enabled=True, every=2.0):
        import threading

        self.total, self.done, self.failed, self.warned = total, 0, 0, 0
        self.enabled, self.every = enabled and total > 0, every
        self.t0 = self.last = time.perf_counter()
        self.bar = None
        self.lock = threading.Lock()
        self.stop = threading.Event()
        self.thread = None
        if self.enabled and sys.stderr.isatty():
            from tqdm import tqdm

            self.bar = tqdm(total=total, desc="sweep", unit="point", file=sys.stderr)
        if self.enabled:
            self.thread = threading.Thread(target=self._beat, daemon=True)
            self.thread.start()

    def _line(self, now):
        el = now - self.t0
        if self.done:
            left = f"about {(self.total - self.done) * el / self.done:.0f} s left"
        else:
            left = "time left known after the first point"
        return (f"sweep: {self.done}/{self.total} done, {self.warned} warning, "
                f"{self.failed} failed, {el:.0f} s elapsed, {left}")

    def _beat(self):
        while not self.stop.wait(self.every / 2):
            with self.lock:
                now = time.perf_counter()
                if self.bar is not None:
                    self.bar.refresh()
                elif now - self.last >= self.every:
                    self.last = now
                    print(self._line(now), file=sys.stderr, flush=True)

    def __call__(self, status):
        with self.lock:
            self.done += 1
            self.failed += status == "failed"
            self.warned += status == "warning"
            if not self.enabled:
                return
            if self.bar is not None:
                self.bar.set_postfix(warning=self.warned, failed=self.failed, refresh=False)
                self.bar.update(1)
                return
            now = time.perf_counter()
            if now - self.last >= self.every or self.done == self.total:
                self.last = now
                print(self._line(now), file=sys.stderr, flush=True)

    def close(self):
        self.stop.set()
        if self.thread is not None:
            self.thread.join()
        if self.bar is not None:
            self.bar.close()


def sweep(fmu, grid, duration, step=1e-3, window=5.0, fixed=None, scheduler=None, workers=2,
          progress=True, done=None, on_row=None, stats=None):
    """Runs every grid point on a Dask cluster; returns a list of rows (grid values + metrics)
    in grid order. The FMU reaches each worker once, as bytes (scattered with broadcast), and
    the point function by value: the workers need neither this package nor the FMU's path.
    `done`: rows already computed, by point_key (--resume): not run again. `on_row(row)` is
    called with every new row as it arrives. `stats` (a dict) receives the number of points
    run and the number of workers."""
    import hashlib
    import shutil
    import tempfile

    from dask.distributed import as_completed

    pts = points(grid)
    done = dict(done or {})
    todo = {}  # key -> merged start values, identical parameter sets once
    for p in pts:
        k = point_key(p)
        if k not in done and k not in todo:
            values = dict(fixed or {})
            values.update(p)
            todo[k] = values
    results = dict(done)
    if stats is not None:
        stats.update(run=len(todo), workers=0)
    if todo:
        blob = pathlib.Path(fmu).read_bytes()
        guid = fmu_run.model_description(fmu).guid
        key = f"{guid}-{hashlib.sha256(blob).hexdigest()[:16]}"
        # the local cluster's scratch space (an existing cluster has its own)
        scratch = None if scheduler else tempfile.mkdtemp(prefix="kayak-dask-")
        if progress:
            what = (f"connecting to {scheduler}" if scheduler
                    else f"starting a local Dask cluster of {workers} worker(s)")
            print(f"sweep: {what}", file=sys.stderr, flush=True)
        try:
            client, cluster = _client(scheduler, workers, scratch)
        except BaseException:
            if scratch:
                shutil.rmtree(scratch, ignore_errors=True)
            raise
        bar = None
        try:
            if progress:
                print(f"sweep: waiting for a worker of {scheduler or 'the local cluster'}",
                      file=sys.stderr, flush=True)
            try:
                client.wait_for_workers(1, timeout=WAIT_FOR_WORKERS)
            except TimeoutError:
                raise ClusterError(f"no worker joined the scheduler {scheduler} within "
                                   f"{WAIT_FOR_WORKERS:g} s") from None
            if stats is not None:
                stats["workers"] = len(client.scheduler_info()["workers"])
            if progress:
                print(f"sweep: sending the FMU ({len(blob) / 1e6:.1f} MB) to the workers and "
                      f"submitting {len(todo)} point(s)", file=sys.stderr, flush=True)
            fmu_future = client.scatter(blob, broadcast=True, hash=False)
            func = _ByValue(remote_point)
            futures, futs = {}, []
            for k, values in todo.items():
                f = client.submit(func, fmu_future, key, values, duration, step, window,
                                  pure=False, retries=RETRIES)
                futures[f.key] = k
                futs.append(f)
            bar = _Progress(len(futures), enabled=progress)
            for fut in as_completed(list(futs)):
                try:
                    r = fut.result()
                except Exception as e:  # noqa: BLE001 - a point that kept killing workers
                    r = {"status": "failed",
                         "message": f"{type(e).__name__}: " + " ".join(str(e).split())}
                k = futures[fut.key]
                results[k] = r
                bar(r.get("status"))
                if on_row is not None:
                    on_row(dict(dict(k), **r))
        finally:
            if bar is not None:
                bar.close()
            client.close()
            if cluster is not None:
                cluster.close()
            if scratch:
                shutil.rmtree(scratch, ignore_errors=True)
    return [dict(p, **results[point_key(p)]) for p in pts]


RESULT_KEYS = list(METRICS) + ["mean_brake_power", "mode_switches_per_cycle",
                               "rope_slack_samples", "warnings", "status", "reasons", "message"]


def _csv_row(keys, r):
    return {k: repr(float(r[k])) if isinstance(r.get(k), float) else r.get(k, "")
            for k in keys}


def write_csv(path, grid, rows):
    """One row per grid point: the grid values, the metrics (empty for a failed point), the
    status ("ok", "warning" or "failed"), the reasons of a warning and the message (the FMU's
    error, or what each reason found and the FMU's warnings). Written to a temporary file
    first, then renamed: the file is always whole."""
    keys = list(grid) + RESULT_KEYS
    path = pathlib.Path(path)
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow(_csv_row(keys, r))
    os.replace(tmp, path)


class RowLog:
    """sweep.csv while the sweep runs: every row appended (and flushed) as it arrives, so an
    interrupted sweep keeps what it had."""

    def __init__(self, path, grid, rows=()):
        self.keys = list(grid) + RESULT_KEYS
        write_csv(path, grid, rows)
        self.f = open(path, "a", newline="")
        self.w = csv.DictWriter(self.f, fieldnames=self.keys)

    def __call__(self, row):
        self.w.writerow(_csv_row(self.keys, row))
        self.f.flush()

    def close(self):
        self.f.close()


def read_done(path, grid):
    """The rows of a previous sweep.csv with status "ok" or "warning" (the runs that
    completed), by point_key, their values as the file has them (--resume); failed points
    are run again. A file with other columns is refused."""
    keys = list(grid) + RESULT_KEYS
    with open(path, newline="") as f:
        rd = csv.DictReader(f)
        if rd.fieldnames != keys:
            raise fmu_run.ParameterError(
                f"--resume: {path} has the columns {rd.fieldnames}, this grid needs {keys}")
        out = {}
        for row in rd:
            if None in row.values() or None in row:
                continue  # a line cut short by a killed client: run that point again
            if row["status"] in ("ok", "warning"):  # rewritten unchanged
                out[tuple((k, row[k]) for k in grid)] = {k: row[k] for k in RESULT_KEYS}
    return out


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
        warn = np.zeros((len(ys), len(xs)), dtype=bool)
        for r in rows:
            i = ys.index(r[ny_name])
            j = xs.index(r[nx_name]) if nx_name else 0
            z[i, j] = r[key] if r.get("status", "ok") != "failed" else np.nan
            warn[i, j] = r.get("status") == "warning"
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
                txt = (f"{v:.3f}" if abs(v) < 10 else f"{v:.0f}") + ("*" if warn[i, j] else "")
                ax.text(j, i, txt, ha="center", va="center",
                        color="white" if dark else "black", fontsize=10)
        fig.colorbar(im, ax=ax, label=f"{label} [{unit}]")
        ax.set_title(f"{label} [{unit}]")
    if any(r.get("status") == "warning" for r in rows):
        title = (title or "Parameter study") + "\n* warning: see the reasons in sweep.csv"
    fig.suptitle(title or "Parameter study", fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return True


def _settings(fmu, grid, duration, step, window, fixed):
    """What a resumed sweep must share with the one it continues (sweep.json)."""
    import hashlib

    return {"fmu_sha256": hashlib.sha256(pathlib.Path(fmu).read_bytes()).hexdigest(),
            "grid": list(grid), "duration": duration, "step": step, "window": window,
            "set": {k: _text(v) for k, v in sorted((fixed or {}).items())}}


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
    p.add_argument("--scheduler", default=None,
                   help="address of an existing Dask scheduler (tcp://HOST:8786); its workers "
                        "need only scripts/requirements-worker.txt")
    p.add_argument("--workers", type=int, default=2, help="local cluster workers (2)")
    p.add_argument("--resume", action="store_true",
                   help="keep the points already in OUTPUT/sweep.csv (status ok), run the rest")
    p.add_argument("--fmu", default=str(fmu_run.DEFAULT_FMU), help=argparse.SUPPRESS)
    p.add_argument("--no-progress", action="store_true")
    a = p.parse_args(argv)
    fmu = pathlib.Path(a.fmu).resolve()
    if not fmu.is_file():
        print(f"scripts/sweep: no FMU at {fmu}", file=sys.stderr)
        return 2
    if a.workers < 1:
        print("scripts/sweep: --workers must be >= 1", file=sys.stderr)
        return 2
    md = fmu_run.model_description(fmu)
    out = pathlib.Path(a.output)
    csv_path, settings_path = out / "sweep.csv", out / "sweep.json"
    try:
        grid = parse_grid(md, a.grid) if a.grid else dict(DEFAULT_GRID)
        fixed = fmu_run.parse_sets(md, a.set)
        settings = _settings(fmu, grid, a.duration, a.step, a.window, fixed)
        done = {}
        if a.resume:
            if not csv_path.is_file() or not settings_path.is_file():
                raise fmu_run.ParameterError(f"--resume: no sweep.csv and sweep.json in {out}")
            old = json.loads(settings_path.read_text())
            diff = [k for k in settings if old.get(k) != settings[k]]
            if diff:
                raise fmu_run.ParameterError(
                    f"--resume: {out} holds a sweep with other {', '.join(diff)} "
                    f"({settings_path})")
            done = read_done(csv_path, grid)
    except fmu_run.ParameterError as e:
        print(f"scripts/sweep: {e}", file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    pts = points(grid)
    done = {k: v for k, v in done.items() if k in {point_key(q) for q in pts}}
    where = a.scheduler or f"a local Dask cluster ({a.workers} workers)"
    print(f"sweep: {len(pts)} runs of {a.duration:g} s on {where}: "
          + " x ".join(f"{k} {v}" for k, v in grid.items()), file=sys.stderr)
    if a.resume:
        print(f"sweep: resume: {len(done)} of {len(pts)} points in {csv_path}, running "
              f"{len(pts) - len(done)}", file=sys.stderr)
    settings_path.write_text(json.dumps(settings, indent=1) + "\n")
    t0 = time.perf_counter()
    log = RowLog(csv_path, grid, [dict(dict(k), **r) for k, r in done.items()])
    stats = {}
    try:
        rows = sweep(fmu, grid, a.duration, a.step, a.window, fixed, a.scheduler, a.workers,
                     progress=not a.no_progress, done=done, on_row=log, stats=stats)
    except ClusterError as e:
        print(f"scripts/sweep: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"scripts/sweep: interrupted; {csv_path} keeps the points done "
              "(--resume runs the rest)", file=sys.stderr)
        return 130
    finally:
        log.close()
    wall = time.perf_counter() - t0
    write_csv(csv_path, grid, rows)
    heatmaps(grid, [dict(r, **{k: float(r[k]) for k in METRICS if r.get("status") != "failed"})
                    for r in rows], out / "sweep.png",
             f"Parameter study: {a.duration:g} s runs, metrics over the last whole cycles",
             md=md)
    keys = list(grid) + list(METRICS)
    print("  ".join(f"{k:>26s}" for k in keys) + "  status")
    count = {"ok": 0, "warning": 0, "failed": 0}
    for r in rows:
        st = r.get("status")
        count[st] = count.get(st, 0) + 1
        if st == "failed":
            print("  ".join(f"{r[k]:>26.6g}" for k in grid) + f"  failed: {r['message']}")
        else:
            print("  ".join(f"{float(r[k]):>26.6g}" for k in keys) + f"  {st}"
                  + (f": {r['reasons']}" if r.get("reasons") else ""))
    failed = count["failed"]
    reasons = {}
    for r in rows:
        for why in filter(None, (r.get("reasons") or "").split("; ")):
            reasons[why] = reasons.get(why, 0) + 1
    n_run = stats.get("run", 0)
    print(f"wrote {csv_path}, {out / 'sweep.png'}")
    if reasons:
        print("sweep: warnings by reason (a point may have several): "
              + ", ".join(f"{k} {v}" for k, v in reasons.items()))
    print(f"sweep: {len(rows)} points ({count['ok']} ok, {count['warning']} warning, {failed} "
          f"failed; {n_run} run, {len(rows) - n_run} resumed) in {wall:.1f} s wall time, "
          f"{n_run / wall if wall > 0 else 0.0:.2f} points/s on {stats.get('workers', 0)} "
          "worker(s)")
    if failed:
        print(f"scripts/sweep: {failed} of {len(rows)} point(s) failed (see the status and "
              "message columns)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
