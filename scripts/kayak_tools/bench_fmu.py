"""Benchmark of the packaged FMU (reported, never asserted).

Every figure is a median over many repetitions, measured in one process together with the
reference: Pinocchio's RNEA (the `pin` wheel) on its sample humanoid, called from Python, so
that a speed is also given as a ratio to a reference measured on the same machine at the same
time (this machine is shared and noisy).

1. The FMU's shared library driven through ctypes with prebuilt argument arrays (no FMPy
   wrapper in the loop): per 1 ms communication step
   - `fmi2DoStep` followed by one `fmi2GetReal` of every Real output, plus the Integer and
     Boolean outputs, for the default scenario (Fourier tasks);
   - the same with External tasks (`task.source` = 1): the seven inputs, their exact first and
     second derivatives (`fmi2SetRealInputDerivatives`) set every step, from the default
     Fourier motion;
   - `fmi2GetReal` of the Real outputs alone, and `fmi2DoStep` alone;
   - the initialisation, fmi2Instantiate to the end of fmi2ExitInitializationMode (median of
     seven), where the whole-cycle resolution and the motion cache are built.
2. `fmpy.simulate_fmu` for 60 s of paddling (1 ms steps, every output recorded).

With `--baseline OTHER.fmu` (an earlier build, say) the same measurements run for both FMUs in
the same process, one after the other between two measurements of the reference, and a
before/after table closes the report.
"""
from __future__ import annotations

import argparse
import ctypes
import math
import pathlib
import shutil
import statistics
import tempfile
import time

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]


def pinocchio_rnea_us(repeats: int = 20000) -> tuple[float, int] | None:
    """Median time of one pin.rnea call on Pinocchio's sample humanoid [µs], and its nv."""
    try:
        import numpy as np
        import pinocchio as pin
    except ImportError:
        return None
    model = pin.buildSampleModelHumanoid()
    data = model.createData()
    q = pin.neutral(model)
    v = np.full(model.nv, 0.1)
    a = np.full(model.nv, 0.2)
    for _ in range(1000):
        pin.rnea(model, data, q, v, a)
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter_ns()
        pin.rnea(model, data, q, v, a)
        samples.append((time.perf_counter_ns() - t0) / 1e3)
    return statistics.median(samples), model.nv


class RawFmu:
    """The FMU's fmi2 functions through ctypes with fixed argument arrays."""

    def __init__(self, fmu: str, external: bool):
        self.md = read_model_description(fmu)
        self.dir = tempfile.mkdtemp()
        unzip = extract(fmu, unzipdir=self.dir)
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=unzip,
                               modelIdentifier=self.md.coSimulation.modelIdentifier,
                               instanceName="bench")
        s = self.slave
        t0 = time.perf_counter()
        s.instantiate()
        by_name = {v.name: v for v in self.md.modelVariables}
        if external:
            s.setInteger([by_name["task.source"].valueReference], [1])
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        # fmi2Instantiate to fmi2ExitInitializationMode (the whole-cycle resolution and the
        # motion cache of the default tasks included)
        self.init_seconds = time.perf_counter() - t0
        outs = [v for v in self.md.modelVariables if v.causality == "output"]
        self.reals = self._vrs([v for v in outs if v.type == "Real"])
        self.ints = self._vrs([v for v in outs if v.type == "Integer"])
        self.bools = self._vrs([v for v in outs if v.type == "Boolean"])
        self.n_real = len(self.reals)
        self.rbuf = (ctypes.c_double * len(self.reals))()
        self.ibuf = (ctypes.c_int * len(self.ints))()
        self.bbuf = (ctypes.c_int * len(self.bools))()
        names = ["task.paddle.x", "task.paddle.y", "task.paddle.z", "task.paddle.azimuth",
                 "task.paddle.elevation", "task.pelvis.rotation", "task.thorax.rotation"]
        self.inputs = self._vrs([by_name[n] for n in names])
        self.coefs = [[float(by_name[f"{n}.c{k}"].start) for k in range(1, 6)] for n in names]
        self.rate = float(by_name["task.strokeRate"].start)
        self.ord1 = (ctypes.c_int * 7)(*([1] * 7))
        self.ord2 = (ctypes.c_int * 7)(*([2] * 7))
        dll = s.dll
        self.c = s.component
        self.do_step = dll.fmi2DoStep
        self.do_step.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
        self.get_real = dll.fmi2GetReal
        self.get_integer = dll.fmi2GetInteger
        self.get_boolean = dll.fmi2GetBoolean
        self.set_real = dll.fmi2SetReal
        self.set_deriv = dll.fmi2SetRealInputDerivatives

    @staticmethod
    def _vrs(vars_):
        return (ctypes.c_uint * len(vars_))(*[v.valueReference for v in vars_])

    def tasks(self, t: float, order: int):
        """The default Fourier tasks (eq. 2) or their time derivatives at t."""
        w = 2 * math.pi * self.rate / 120.0
        b = w * t
        out = []
        for c in self.coefs:
            if order == 0:
                out.append(c[0] + c[1] * math.cos(b) + c[2] * math.sin(b)
                           + c[3] * math.cos(2 * b) + c[4] * math.sin(2 * b))
            elif order == 1:
                out.append(w * (-c[1] * math.sin(b) + c[2] * math.cos(b))
                           + 2 * w * (-c[3] * math.sin(2 * b) + c[4] * math.cos(2 * b)))
            else:
                out.append(-w * w * (c[1] * math.cos(b) + c[2] * math.sin(b))
                           - 4 * w * w * (c[3] * math.cos(2 * b) + c[4] * math.sin(2 * b)))
        return out

    def prepare_inputs(self, t: float):
        """The input values and derivatives at t, in ctypes arrays (outside the timing)."""
        self.pending = [(ctypes.c_double * 7)(*self.tasks(t, order)) for order in (0, 1, 2)]

    def set_inputs(self):
        v, d1, d2 = self.pending
        st = (self.set_real(self.c, self.inputs, 7, v)
              | self.set_deriv(self.c, self.inputs, 7, self.ord1, d1)
              | self.set_deriv(self.c, self.inputs, 7, self.ord2, d2))
        if st != 0:
            raise RuntimeError(f"setting the inputs failed with status {st}")

    def read_outputs(self):
        self.get_real(self.c, self.reals, len(self.reals), self.rbuf)
        self.get_integer(self.c, self.ints, len(self.ints), self.ibuf)
        self.get_boolean(self.c, self.bools, len(self.bools), self.bbuf)

    def close(self):
        self.slave.terminate()
        self.slave.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def measure(fmu: str, external: bool, steps: int, warmup: int = 200) -> dict:
    """Medians [µs] of a step with every output read, of the step alone and of the Real read
    alone (and, for External tasks, of setting the inputs with their derivatives)."""
    f = RawFmu(fmu, external)
    h = 1e-3
    full, step, read, inputs = [], [], [], []
    try:
        for k in range(warmup + steps):
            t = k * h
            if external:
                f.prepare_inputs(t)
            t0 = time.perf_counter_ns()
            if external:
                f.set_inputs()
            t1 = time.perf_counter_ns()
            st = f.do_step(f.c, t, h, 1)
            t2 = time.perf_counter_ns()
            f.read_outputs()
            t3 = time.perf_counter_ns()
            if st != 0:
                raise RuntimeError(f"fmi2DoStep failed with status {st} at t = {t}")
            f.get_real(f.c, f.reals, f.n_real, f.rbuf)
            t4 = time.perf_counter_ns()
            if k >= warmup:
                full.append((t3 - t0) / 1e3)
                inputs.append((t1 - t0) / 1e3)
                step.append((t2 - t1) / 1e3)
                read.append((t4 - t3) / 1e3)
    finally:
        f.close()
    return {"full": statistics.median(full), "step": statistics.median(step),
            "read": statistics.median(read), "inputs": statistics.median(inputs),
            "n_real": f.n_real}


def measure_init(fmu: str, external: bool, repeats: int = 7) -> float:
    """Median time from fmi2Instantiate to the end of fmi2ExitInitializationMode [s]."""
    samples = []
    for _ in range(repeats):
        f = RawFmu(fmu, external)
        samples.append(f.init_seconds)
        f.close()
    return statistics.median(samples)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", default=str(ROOT / "fmu" / "KayakErgometer.fmu"))
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--duration", type=float, default=60.0, help="simulate_fmu run [s]")
    ap.add_argument("--baseline", help="another FMU (an earlier build) measured in the same run")
    a = ap.parse_args()

    ref = pinocchio_rnea_us()
    if ref is None:
        print("Pinocchio (the pin wheel) is not installed: no reference ratio")
        rnea = None
    else:
        rnea, nv = ref
        print(f"reference: Pinocchio RNEA, sample humanoid (nv = {nv}), from Python: "
              f"median {rnea:.2f} µs")

    def ratio(us):
        return f", {us / rnea:.1f}x RNEA" if rnea else ""

    fmus = [("now", a.fmu)]
    if a.baseline:
        fmus.insert(0, ("before", a.baseline))
    results = {}
    for tag, fmu in fmus:
        if len(fmus) > 1:
            print(f"--- {tag}: {fmu}")
        for label, external in (("default (Fourier tasks)", False),
                                ("External tasks, values and exact derivatives", True)):
            m = measure(fmu, external, a.steps)
            m["init"] = measure_init(fmu, external)
            results[(tag, external)] = m
            print(f"{label}: 1 ms step with every output read median {m['full']:.1f} µs "
                  f"({1000.0 / m['full']:.0f}x real time{ratio(m['full'])})")
            print(f"  fmi2DoStep alone {m['step']:.1f} µs{ratio(m['step'])}; "
                  f"fmi2GetReal of the {m['n_real']} Real outputs {m['read']:.2f} µs "
                  f"({1000.0 * m['read'] / m['n_real']:.0f} ns a value)"
                  + (f"; setting the 7 inputs and 14 derivatives {m['inputs']:.1f} µs"
                     if external else ""))
            print(f"  initialisation (fmi2Instantiate to fmi2ExitInitializationMode) median "
                  f"{m['init']:.3f} s{ratio(1e6 * m['init'])}")
    if rnea:  # the reference again, to show the drift of a noisy machine
        rnea2, _ = pinocchio_rnea_us()
        print(f"reference again after the FMU runs: median {rnea2:.2f} µs")
    if a.baseline:
        def cell(us):
            return f"{us:.1f} µs ({1000.0 / us:.0f}x real time{ratio(us)})"
        print("\n| per 1 ms step (medians) | before | now |\n|---|---|---|")
        for label, external, key in (("default, step + every output", False, "full"),
                                     ("External, inputs + step + every output", True, "full"),
                                     ("fmi2DoStep alone, default", False, "step"),
                                     ("fmi2GetReal of the Real outputs, default", False,
                                      "read")):
            b, n = results[("before", external)][key], results[("now", external)][key]
            print(f"| {label} | {cell(b)} | {cell(n)} |")
        for label, external in (("initialisation, default", False),
                                ("initialisation, External", True)):
            b, n = results[("before", external)]["init"], results[("now", external)]["init"]
            print(f"| {label} | {b:.3f} s{ratio(1e6 * b)} | {n:.3f} s{ratio(1e6 * n)} |")

    t0 = time.perf_counter()
    simulate_fmu(a.fmu, stop_time=a.duration, step_size=1e-3, output_interval=1e-3,
                 fmi_type="CoSimulation", output=None)
    wall = time.perf_counter() - t0
    print(f"fmpy.simulate_fmu, {a.duration:g} s of paddling at 1 ms, all outputs: "
          f"{wall:.2f} s wall ({a.duration / wall:.0f}x real time)")


if __name__ == "__main__":
    main()
