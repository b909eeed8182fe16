"""fmpy runs of the packaged FMU: the default 10 s run at 1 ms against the native command,
External tasks fed with the Fourier signals and their analytic derivatives against the
Fourier run, and variable communication step sizes."""
import csv
import math
import os
import shlex
import subprocess

import numpy as np
from fmpy import simulate_fmu
from fmpy.fmi2 import fmi2LastSuccessfulTime

from conftest import ROOT
from fmuhelp import TASKS, Slave, coefficients, fourier, output_names


def native_csv(tmp_path, duration, step):
    """Runs the native simulation (`kayak simulate`, built by cargo if needed) and returns
    its header and rows. KAYAK_NATIVE_CMD may name another command with the same interface."""
    out = tmp_path / "native.csv"
    cmd = os.environ.get("KAYAK_NATIVE_CMD")
    base = shlex.split(cmd) if cmd else ["cargo", "run", "--quiet", "--release", "--bin", "kayak", "--"]
    subprocess.run(
        base + ["simulate", "--duration", str(duration), "--step", str(step), "--output", str(out)],
        check=True,
        cwd=ROOT,
    )
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def test_default_run_matches_the_native_run(fmu_path, md, tmp_path):
    names = output_names(md)
    res = simulate_fmu(
        str(fmu_path), fmi_type="CoSimulation", stop_time=10.0, output_interval=1e-3, output=names
    )
    assert len(res) == 10001
    assert abs(res["time"][-1] - 10.0) < 1e-9
    for n in names:
        assert np.all(np.isfinite(res[n].astype(float))), n
    header, native = native_csv(tmp_path, 10.0, 1e-3)
    assert header == ["time"] + names
    assert native.shape == (len(res), 1 + len(names))
    np.testing.assert_allclose(native[:, 0], res["time"], rtol=0, atol=1e-9)
    for i, n in enumerate(names):
        np.testing.assert_allclose(
            native[:, 1 + i], res[n].astype(float), rtol=1e-9, atol=1e-9, err_msg=n
        )


def _fourier_positions(md, unzipdir, h, n):
    s = Slave(md, unzipdir, "fourier")
    s.init()
    coeffs, rate = coefficients(s)
    x = []
    for k in range(n):
        s.fmu.doStep(k * h, h)
        x.append(s.fmu.getReal([s.vr["trolley.position"]])[0])
    s.free()
    return np.array(x), coeffs, rate


def _external_positions(md, unzipdir, coeffs, rate, h, n, derivatives=True):
    ext = Slave(md, unzipdir, "external")
    vrs = [ext.vr[t] for t in TASKS]
    ext.fmu.setInteger([ext.vr["task.source"]], [1])

    def feed(t):
        x, d1, d2 = fourier(coeffs, rate, t)
        ext.fmu.setReal(vrs, x)
        if derivatives:
            ext.fmu.setRealInputDerivatives(vrs, [1] * 7, d1)
            ext.fmu.setRealInputDerivatives(vrs, [2] * 7, d2)

    ext.init(before_exit=lambda s: feed(0.0))
    x = []
    for k in range(n):
        feed(k * h)
        ext.fmu.doStep(k * h, h)
        x.append(ext.fmu.getReal([ext.vr["trolley.position"]])[0])
    ext.free()
    return np.array(x)


def test_external_tasks_with_derivatives_reproduce_the_fourier_run(md, unzipdir):
    """The seven task signals of the Fourier source, fed as External inputs with their
    analytic first and second derivatives (fmi2SetRealInputDerivatives) at every
    communication point, reproduce the Fourier run: trolley position within 1e-6 relative
    over 2 s at 1 ms. Halving the step does not make it worse, and without the derivatives
    (the FMU's differentiator) the agreement is clearly poorer."""
    T, h = 2.0, 1e-3
    n = int(round(T / h))
    ref, coeffs, rate = _fourier_positions(md, unzipdir, h, n)
    x1 = _external_positions(md, unzipdir, coeffs, rate, h, n)
    x2 = _external_positions(md, unzipdir, coeffs, rate, h / 2, 2 * n)[1::2]
    x_est = _external_positions(md, unzipdir, coeffs, rate, h, n, derivatives=False)
    scale = np.max(np.abs(ref))
    e1 = np.max(np.abs(x1 - ref))
    e2 = np.max(np.abs(x2 - ref))
    e_est = np.max(np.abs(x_est - ref))
    assert e1 <= 1e-6 * scale, (e1, scale)
    assert e2 <= 1.1 * e1 + 1e-12, (e1, e2)
    if e1 > 1e-12 * scale:  # non-trivial physics
        assert e1 < e_est / 3, (e1, e_est)


def test_variable_communication_step_sizes(md, unzipdir):
    steps = [1e-3, 2e-3, 5e-4, 1e-2, 3e-3, 2.5e-4, 5e-2] * 10
    var = Slave(md, unzipdir, "variable")
    var.init()
    t = 0.0
    times, xs = [], []
    for h in steps:
        var.fmu.doStep(t, h)
        t += h
        assert math.isclose(var.fmu.getRealStatus(fmi2LastSuccessfulTime), t, rel_tol=0, abs_tol=1e-12)
        times.append(t)
        xs.append(var.fmu.getReal([var.vr["trolley.position"]])[0])
    var.free()
    # The same instants reached with a constant 0.25 ms step agree to integration accuracy.
    const = Slave(md, unzipdir, "constant")
    const.init()
    h = 2.5e-4
    k, ref = 0, []
    for target in times:
        while (k + 1) * h <= target + 1e-12:
            const.fmu.doStep(k * h, h)
            k += 1
        assert abs(k * h - target) < 1e-9
        ref.append(const.fmu.getReal([const.vr["trolley.position"]])[0])
    const.free()
    np.testing.assert_allclose(xs, ref, rtol=1e-5, atol=1e-7)
