"""scripts/sweep: a 2 x 2 grid completes on the default local Dask cluster and its
values equal single runs of the same points done in the test process; an existing cluster
(--scheduler) whose processes do not have the kayak_tools package gives the same values."""
import csv
import os
import socket
import subprocess
import sys
import time

import numpy as np
import pytest
from PIL import Image

from conftest import ROOT

sys.path.insert(0, str(ROOT / "scripts"))
from kayak_tools import fmu_run, report, sweep  # noqa: E402

SCRIPT = ROOT / "scripts" / "sweep"
GRID = {"bungee.a1": [-200.0, -400.0], "brake.shaft.inertia": [0.01, 0.02]}
DURATION = 2.0


def _single(fmu, values, duration):
    names, data = fmu_run.run(fmu, duration, 1e-3, values)
    cols = fmu_run.columns(names, data)
    return sweep.point_metrics(report.summarize(cols, 92.0))


def _read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _run_script(args, tmp_path, env_extra=None):
    env = dict(os.environ, KAYAK_NO_BUILD="1", **(env_extra or {}))
    r = subprocess.run([str(SCRIPT)] + args + ["--output", str(tmp_path), "--no-progress"],
                       capture_output=True, text=True, encoding="utf-8", env=env, timeout=900)
    assert r.returncode == 0, r.stdout + r.stderr
    return r


def _check(rows, fmu, duration):
    for row in rows:
        values = {k: float(row[k]) for k in row if k in GRID}
        ref = _single(fmu, values, duration)
        for k in sweep.METRICS:
            assert float(row[k]) == pytest.approx(ref[k], rel=1e-12, abs=1e-12), (values, k)


def test_a_2x2_grid_equals_single_runs(fmu_path, tmp_path):
    grid = [f"{k}={','.join(repr(v) for v in vs)}" for k, vs in GRID.items()]
    t0 = time.perf_counter()
    _run_script(["--grid", *grid, "--duration", str(DURATION)], tmp_path)
    rows = _read(tmp_path / "sweep.csv")
    assert len(rows) == 4
    assert [(float(r["bungee.a1"]), float(r["brake.shaft.inertia"])) for r in rows] == [
        (a, i) for a in GRID["bungee.a1"] for i in GRID["brake.shaft.inertia"]]
    for k in sweep.METRICS:
        assert all(np.isfinite(float(r[k])) for r in rows)
    _check(rows, fmu_path, DURATION)
    png = tmp_path / "sweep.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 30_000
    with Image.open(png) as im:
        im.verify()
    # the stiffer flywheel coupling raises the catch force (the design question)
    peak = {(float(r["bungee.a1"]), float(r["brake.shaft.inertia"])): float(r["peak_rope_force"])
            for r in rows}
    assert peak[(-400.0, 0.02)] > peak[(-400.0, 0.01)]
    print(f"sweep 2x2 of {DURATION} s: {time.perf_counter() - t0:.1f} s")


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_an_existing_cluster_without_the_package(fmu_path, tmp_path):
    port = _free_port()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    # the scheduler's and the worker's scratch space in the test's folder, not in $TMPDIR
    env["DASK_TEMPORARY_DIRECTORY"] = str(tmp_path / "dask")
    dask = str(ROOT / ".venv" / "bin" / "dask")
    procs = []
    try:
        procs.append(subprocess.Popen([dask, "scheduler", "--port", str(port), "--no-dashboard"],
                                      cwd="/", env=env, stdout=subprocess.DEVNULL,
                                      stderr=subprocess.DEVNULL))
        procs.append(subprocess.Popen([dask, "worker", f"tcp://127.0.0.1:{port}", "--nworkers",
                                       "1", "--nthreads", "1", "--no-dashboard",
                                       "--local-directory", str(tmp_path / "dask-worker")],
                                      cwd="/",
                                      env=env, stdout=subprocess.DEVNULL,
                                      stderr=subprocess.DEVNULL))
        from dask.distributed import Client

        deadline = time.time() + 60
        while True:  # wait for the worker
            try:
                with Client(f"tcp://127.0.0.1:{port}", timeout=5) as c:
                    if c.scheduler_info()["workers"]:
                        break
            except OSError:
                pass
            assert time.time() < deadline, "the Dask cluster did not start"
            time.sleep(0.5)
        _run_script(["--grid", "bungee.a1=-200,-400", "--duration", "1.5",
                     "--scheduler", f"tcp://127.0.0.1:{port}"], tmp_path)
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
    rows = _read(tmp_path / "sweep.csv")
    assert [float(r["bungee.a1"]) for r in rows] == [-200.0, -400.0]
    for row in rows:
        ref = _single(fmu_path, {"bungee.a1": float(row["bungee.a1"])}, 1.5)
        for k in sweep.METRICS:
            assert float(row[k]) == pytest.approx(ref[k], rel=1e-12, abs=1e-12)


def test_a_bad_grid_name_is_refused(fmu_path, tmp_path):
    env = dict(os.environ, KAYAK_NO_BUILD="1")
    r = subprocess.run([str(SCRIPT), "--grid", "bungee.stiffness=1,2", "--output", str(tmp_path)],
                       capture_output=True, text=True, encoding="utf-8", env=env, timeout=300)
    assert r.returncode == 2 and "unknown parameter 'bungee.stiffness'" in r.stderr


def test_a_bad_point_is_recorded_and_the_others_still_run(fmu_path, tmp_path):
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    env = dict(os.environ, KAYAK_NO_BUILD="1", TMPDIR=str(scratch))
    out = tmp_path / "out"
    r = subprocess.run([str(SCRIPT), "--grid", "athlete.mass=-5,70", "--duration", "1.5",
                        "--output", str(out), "--no-progress"],
                       capture_output=True, text=True, encoding="utf-8", env=env, timeout=900)
    assert r.returncode == 1, r.stdout + r.stderr
    assert "Traceback" not in r.stderr
    assert "1 of 2 point(s) failed" in r.stderr
    rows = _read(out / "sweep.csv")
    assert [float(x["athlete.mass"]) for x in rows] == [-5.0, 70.0]
    bad, good = rows
    assert bad["status"] == "failed" and "athlete.mass" in bad["message"]
    assert "must be > 0" in bad["message"]
    assert all(bad[k] == "" for k in sweep.METRICS)
    assert good["status"] == "ok"
    ref = _single(fmu_path, {"athlete.mass": 70.0}, 1.5)
    for k in sweep.METRICS:
        assert float(good[k]) == pytest.approx(ref[k], rel=1e-12, abs=1e-12)
    assert (out / "sweep.png").stat().st_size > 10_000
    # Dask's scratch space went into a temporary folder that is gone
    assert list(scratch.iterdir()) == []


def test_a_point_with_a_slack_rope_is_a_warning_with_its_reason(fmu_path, tmp_path):
    # return cords too weak to wind the ropes back (cord.k1 = 0.05 N.m, cord.k2 = 0): at
    # 110 strokes/min the ropes go slack (the FMU warns); at 92 strokes/min the run is clean
    r = _run_script(["--grid", "task.strokeRate=110,92", "--set", "cord.k1=0.05",
                     "--set", "cord.k2=0", "--duration", "2"], tmp_path)
    rows = _read(tmp_path / "sweep.csv")
    soft, stiff = rows
    assert soft["status"] == "warning" and "slack rope" in soft["reasons"].split("; ")
    assert "rope slack" in soft["message"]
    assert stiff["status"] == "ok" and stiff["reasons"] == ""
    assert "sweep: 2 points (1 ok, 1 warning, 0 failed;" in r.stdout
    assert "warning: " in r.stdout and "slack rope" in r.stdout
    line = [ln for ln in r.stdout.splitlines() if "warnings by reason" in ln]
    assert len(line) == 1 and "(a point may have several): slack rope 1" in line[0], line


def test_each_reason_of_a_warning_is_found(fmu_path):
    import copy

    names, data = fmu_run.run(fmu_path, 1.5, 1e-3, {})
    md = fmu_run.model_description(fmu_path)
    params = {n: fmu_run._convert(v, v.start) for n, v in fmu_run.parameters(md).items()
              if v.start is not None}
    base = report.summarize(fmu_run.columns(names, data), 92.0, params=params)
    assert sweep.point_status(base) == ("ok", [], [])

    def changed(**kw):
        s = copy.deepcopy(base)
        for path, value in kw.items():
            part, key = path.split("__")
            s[part][key] = value
        return sweep.point_status(s)

    cases = {
        "slack rope": dict(events__rope_slack_any=True),
        "IK jump": dict(events__ik_jumps=2),
        "artefact": dict(events__ik_artefacts=1),
        "fold": dict(metrics__ik_conditioning_min=1e-5),
        "missed plausibility target": dict(metrics__torque_max=450.0),
        "contact violation": dict(metrics__contact_violation_max=3.0),
        "task residual": dict(events__task_residual_max=2e-3),
        "FMU warning": dict(events__warnings=4),
    }
    for reason, kw in cases.items():
        status, reasons, details = changed(**kw)
        assert (status, reasons) == ("warning", [reason]), (reason, reasons, details)
        assert len(details) == 1 and details[0]
    # several at once, in the fixed order
    status, reasons, _ = changed(events__warnings=1, events__rope_slack_any=True)
    assert reasons == ["slack rope", "FMU warning"]
