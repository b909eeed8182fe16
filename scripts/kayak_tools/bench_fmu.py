"""Benchmark of the packaged FMU (reported, never asserted).

1. A harness that loads the FMU's shared library and drives fmi2DoStep directly (FMPy's
   ctypes wrapper FMU2Slave, no master logic): the median wall time of one 1 ms step of the
   default scenario with every output read (fmi2GetReal/Integer/Boolean over all output value
   references), over many repetitions.
2. fmpy.simulate_fmu for 60 s of paddling (1 ms steps, every output recorded).
"""
from __future__ import annotations

import argparse
import pathlib
import shutil
import statistics
import tempfile
import time

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]


def step_median(fmu: str, steps: int, warmup: int) -> tuple[float, float]:
    md = read_model_description(fmu)
    outs = [v for v in md.modelVariables if v.causality == "output"]
    reals = [v.valueReference for v in outs if v.type == "Real"]
    ints = [v.valueReference for v in outs if v.type == "Integer"]
    bools = [v.valueReference for v in outs if v.type == "Boolean"]
    d = tempfile.mkdtemp()
    try:
        unzip = extract(fmu, unzipdir=d)
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        h = 1e-3
        t = 0.0
        samples = []
        step_only = []
        for k in range(warmup + steps):
            t0 = time.perf_counter_ns()
            s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t1 = time.perf_counter_ns()
            s.getReal(reals)
            s.getInteger(ints)
            s.getBoolean(bools)
            t2 = time.perf_counter_ns()
            t = (k + 1) * h
            if k >= warmup:
                samples.append((t2 - t0) / 1e3)
                step_only.append((t1 - t0) / 1e3)
        s.terminate()
        s.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)
    return (statistics.median(samples), statistics.median(step_only),
            len(reals) + len(ints) + len(bools))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--fmu", default=str(ROOT / "fmu" / "KayakErgometer.fmu"))
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--duration", type=float, default=60.0, help="simulate_fmu run [s]")
    a = ap.parse_args()
    med, only, n = step_median(a.fmu, a.steps, warmup=200)
    print(f"fmi2DoStep (1 ms) + reading all {n} outputs: median {med:.1f} µs "
          f"({1000.0 / med:.0f}x real time), {a.steps} steps; "
          f"fmi2DoStep alone (called from Python): median {only:.1f} µs")
    t0 = time.perf_counter()
    simulate_fmu(a.fmu, stop_time=a.duration, step_size=1e-3, output_interval=1e-3,
                 fmi_type="CoSimulation", output=None)
    wall = time.perf_counter() - t0
    print(f"fmpy.simulate_fmu, {a.duration:g} s of paddling at 1 ms, all outputs: "
          f"{wall:.2f} s wall ({a.duration / wall:.0f}x real time)")


if __name__ == "__main__":
    main()
