"""The split system (KayakPaddler + AirBrakeErgometer): runs it with libcosim from
fmu/KayakSplit.ssp, or with a fixed-step master of our own over fmpy, runs the monolith the
same way, and measures the coupling error (split minus monolith).

Both runners return a `Run`: the column names (`time`, then every output of the two sides, or
of the monolith, under their FMU names: the two sides' outputs together are the monolith's,
plus the coupling signals), the data (one row per communication point, Integer and Boolean
outputs as floats) and the mode switches logged by the ergometer (time, from, to), located
inside the steps (libcosim's runs give the communication point after each switch instead).
"""
from __future__ import annotations

import dataclasses
import pathlib
import re
import tempfile
import zipfile

import numpy as np

from .fmu_run import ROOT, FMUError

FMU_DIR = ROOT / "fmu"
DEFAULT_SSP = FMU_DIR / "KayakSplit.ssp"
MONOLITH_FMU = FMU_DIR / "KayakErgometer.fmu"
PADDLER_FMU = FMU_DIR / "KayakPaddler.fmu"
ERGOMETER_FMU = FMU_DIR / "AirBrakeErgometer.fmu"

# the bounds of the split run against the monolith (10 s at a 1 ms communication step)
BOUNDS = {
    "trolley_position": 1e-3,     # m, largest difference
    "peak_tension": 0.03,         # relative, each rope
    "mean_rope_power": 0.01,      # relative
    "switch_time": 2e-3,          # s, each mode switch
    "joint_torque": 0.05,         # largest difference over the joint's peak, every joint
}

EVENT = re.compile(r"t = ([-+0-9.eE]+) s: air-brake mode (\d) \(.*\) -> (\d) \(")


@dataclasses.dataclass
class Run:
    names: list
    data: np.ndarray
    switches: list  # (time, from, to)
    messages: list = dataclasses.field(default_factory=list)  # (instance, status, text)

    def col(self, name):
        return self.data[:, self.names.index(name)]

    def columns(self) -> dict:
        return {n: self.data[:, i] for i, n in enumerate(self.names)}


def connections(ssp=DEFAULT_SSP):
    """(start element, start connector, end element, end connector) of the package's SSD."""
    import xml.etree.ElementTree as ET
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
    return [(c.get("startElement"), c.get("startConnector"), c.get("endElement"),
             c.get("endConnector")) for c in root.iterfind(".//ssd:Connection", ns)]


class _Slave:
    """One FMU through fmpy: instantiated, its value references by name, its log lines."""

    def __init__(self, path, unzipdir, name, log, logging=("logEvents", "logStatusWarning")):
        from fmpy import extract, read_model_description
        from fmpy.simulation import instantiate_fmu
        self.name = name
        self.md = read_model_description(str(path))
        extract(str(path), unzipdir=unzipdir)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.outputs = [v.name for v in self.md.modelVariables if v.causality == "output"]

        def logger(env, instance, status, category, message):
            log.append((name, int(status), message.decode(errors="replace")))

        self.fmu = instantiate_fmu(unzipdir, self.md, fmi_type="CoSimulation",
                                   debug_logging=True, logger=logger)
        self.fmu.setDebugLogging(False, [])
        self.fmu.setDebugLogging(True, list(logging))

    def set(self, values: dict):
        for n, x in values.items():
            v = self.vars[n]
            if v.type == "Real":
                self.fmu.setReal([v.valueReference], [float(x)])
            elif v.type == "Integer":
                self.fmu.setInteger([v.valueReference], [int(x)])
            else:
                self.fmu.setBoolean([v.valueReference], [bool(x)])

    def get(self, names) -> list:
        out = []
        for n in names:
            v = self.vars[n]
            if v.type == "Real":
                out.append(self.fmu.getReal([v.valueReference])[0])
            elif v.type == "Integer":
                out.append(float(self.fmu.getInteger([v.valueReference])[0]))
            else:
                out.append(float(self.fmu.getBoolean([v.valueReference])[0]))
        return out

    def real_vrs(self, names):
        return [self.vars[n].valueReference for n in names]

    def close(self):
        try:
            self.fmu.terminate()
        except Exception:  # noqa: BLE001 - already failed: keep the first error
            pass
        self.fmu.freeInstance()


def _events(log, instance):
    out = []
    for name, _, text in log:
        m = EVENT.search(text)
        if name == instance and m:
            out.append((float(m.group(1)), int(m.group(2)), int(m.group(3))))
    return out


def _fail(log, exc):
    errors = [t for _, s, t in log if s >= 3]
    return FMUError(" ".join((errors[-1] if errors else str(exc)).split()))


def _typed(slave, names):
    """(real names, real vrs, other names) for fast reads."""
    reals = [n for n in names if slave.vars[n].type == "Real"]
    others = [n for n in names if slave.vars[n].type != "Real"]
    return reals, slave.real_vrs(reals), others


def run_monolith(duration=10.0, step=1e-3, start_values=None, fmu=MONOLITH_FMU) -> Run:
    """The monolithic FMU at a fixed communication step, with its logged mode switches."""
    log: list = []
    with tempfile.TemporaryDirectory(prefix="kayak-mono-") as d:
        m = _Slave(fmu, d, "monolith", log)
        try:
            names = m.outputs
            reals, vrs, others = _typed(m, names)
            m.fmu.setupExperiment(startTime=0.0, stopTime=duration)
            m.fmu.enterInitializationMode()
            m.set(start_values or {})
            m.fmu.exitInitializationMode()
            rows = []
            n = int(round(duration / step))
            order = reals + others
            for k in range(n + 1):
                t = k * step
                rows.append([t] + list(m.fmu.getReal(vrs)) + m.get(others))
                if k < n:
                    m.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        except Exception as e:  # noqa: BLE001 - fmpy raises plain Exceptions
            raise _fail(log, e) from None
        finally:
            m.close()
    return Run(["time"] + order, np.array(rows), _events(log, "monolith"), log)


def run_master(duration=10.0, step=1e-3, paddler_values=None, ergometer_values=None,
               wiring=None, initial_transfer=True, paddler_fmu=PADDLER_FMU,
               ergometer_fmu=ERGOMETER_FMU) -> Run:
    """The two FMUs with a fixed-step master of our own, in the order the dependencies ask
    for at each communication point t_k: the paddler's tip and momentum outputs (which depend
    on no input) go to the ergometer, the ergometer's trolley motion and tip forces (computed
    at the end of its last step) go to the paddler, whose inverse dynamics then uses them at
    once; then both step to t_k + h. `wiring` replaces the SSP's connections (for the
    bad-wiring tests). The ergometer's inputs are set in initialization mode, so that its
    initial state uses the paddler's initial tip motion (`initial_transfer=False` skips that,
    as a master that does not propagate the initial values would)."""
    wiring = wiring if wiring is not None else connections()
    to_ergo = [(a, b) for s, a, e, b in wiring if s == "paddler" and e == "ergometer"]
    to_pad = [(a, b) for s, a, e, b in wiring if s == "ergometer" and e == "paddler"]
    log: list = []
    with tempfile.TemporaryDirectory(prefix="kayak-split-") as d:
        pad = _Slave(paddler_fmu, f"{d}/paddler", "paddler", log)
        ergo = None
        try:
            ergo = _Slave(ergometer_fmu, f"{d}/ergometer", "ergometer", log)
            names = ergo.outputs + pad.outputs
            e_reals, e_vrs, e_others = _typed(ergo, ergo.outputs)
            p_reals, p_vrs, p_others = _typed(pad, pad.outputs)
            te_out = pad.real_vrs([a for a, _ in to_ergo])
            te_in = ergo.real_vrs([b for _, b in to_ergo])
            tp_out = ergo.real_vrs([a for a, _ in to_pad])
            tp_in = pad.real_vrs([b for _, b in to_pad])
            for s, vals in ((pad, paddler_values), (ergo, ergometer_values)):
                s.fmu.setupExperiment(startTime=0.0, stopTime=duration)
                s.fmu.enterInitializationMode()
                s.set(vals or {})
            pad.fmu.exitInitializationMode()
            if initial_transfer:
                ergo.fmu.setReal(te_in, pad.fmu.getReal(te_out))
            ergo.fmu.exitInitializationMode()
            rows = []
            n = int(round(duration / step))
            for k in range(n + 1):
                t = k * step
                if k > 0:
                    ergo.fmu.setReal(te_in, pad.fmu.getReal(te_out))
                pad.fmu.setReal(tp_in, ergo.fmu.getReal(tp_out))
                rows.append([t] + list(ergo.fmu.getReal(e_vrs)) + ergo.get(e_others)
                            + list(pad.fmu.getReal(p_vrs)) + pad.get(p_others))
                if k < n:
                    pad.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
                    ergo.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        except Exception as e:  # noqa: BLE001 - fmpy raises plain Exceptions
            raise _fail(log, e) from None
        finally:
            pad.close()
            if ergo is not None:
                ergo.close()
    order = e_reals + e_others + p_reals + p_others
    return Run(["time"] + order, np.array(rows), _events(log, "ergometer"), log)


def engine_versions() -> dict:
    """Versions of libcosimpy and of the libcosim and libcosimc libraries it ships."""
    import ctypes
    import os

    import libcosimpy
    from libcosimpy.__about__ import __version__

    lib = ctypes.CDLL(os.path.join(os.path.dirname(libcosimpy.__file__), "libcosimc",
                                   "libcosimc.so"))

    class Version(ctypes.Structure):
        _fields_ = [("major", ctypes.c_int), ("minor", ctypes.c_int), ("patch", ctypes.c_int)]

    out = {"libcosimpy": __version__}
    for name in ("libcosim", "libcosimc"):
        f = getattr(lib, f"cosim_{name}_version")
        f.restype = Version
        v = f()
        out[name] = f"{v.major}.{v.minor}.{v.patch}"
    return out


def side_parameters(sets: dict) -> dict:
    """Parameter values of the monolith (`--set`) split by side: {"paddler": {...},
    "ergometer": {...}}, each name given to the FMU that has it."""
    from fmpy import read_model_description
    out = {}
    for side, fmu in (("paddler", PADDLER_FMU), ("ergometer", ERGOMETER_FMU)):
        names = {v.name for v in read_model_description(str(fmu)).modelVariables
                 if v.causality == "parameter"}
        out[side] = {k: v for k, v in sets.items() if k in names}
    missing = set(sets) - set(out["paddler"]) - set(out["ergometer"])
    if missing:
        raise FMUError(f"no side of the split system has the parameter(s) {sorted(missing)}")
    return out


def paddler_mass(paddler_values: dict) -> float:
    """athlete.totalMass of KayakPaddler with these parameters (what the ergometer's
    parameter of the same name must be)."""
    log: list = []
    with tempfile.TemporaryDirectory(prefix="kayak-mass-") as d:
        p = _Slave(PADDLER_FMU, d, "paddler", log, logging=())
        try:
            p.fmu.setupExperiment(startTime=0.0)
            p.fmu.enterInitializationMode()
            p.set(paddler_values)
            p.fmu.exitInitializationMode()
            return p.get(["athlete.totalMass"])[0]
        except Exception as e:  # noqa: BLE001 - fmpy raises plain Exceptions
            raise _fail(log, e) from None
        finally:
            p.close()


def run_libcosim(ssp=DEFAULT_SSP, duration=10.0, step=None, quiet=True, values=None) -> Run:
    """The system package with libcosim (libcosimpy): its fixed-step algorithm, the
    connections and parameter sets of the SSD, `step` [s] (None: the package's default
    experiment, 1 ms). `values` = {"paddler": {name: value}, "ergometer": {...}} overrides
    parameters as initial values. One row per communication point from the first step to
    `duration`; the mode switches are the communication points where brake.eventCount
    increased."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    if quiet:
        log_output_level(CosimLogLevel.ERROR)
    step_ns = None if step is None else int(round(step * 1e9))
    ex = CosimExecution.from_ssp_file(ssp_path=str(ssp), step_size=step_ns)
    obs = None
    try:
        for side, vals in (values or {}).items():
            idx = ex.slave_index_from_instance_name(side)
            refs = {v.name.decode(): v for v in ex.slave_variables(idx)}
            for name, x in vals.items():
                v = refs[name]
                t = CosimVariableType(v.type)
                if t == CosimVariableType.REAL:
                    ok = ex.real_initial_value(idx, v.reference, float(x))
                elif t == CosimVariableType.INTEGER:
                    ok = ex.integer_initial_value(idx, v.reference, int(x))
                else:
                    ok = ex.boolean_initial_value(idx, v.reference, bool(x))
                if not ok:
                    raise FMUError(f"libcosim refused the initial value {side}.{name} = {x}")
        obs = CosimObserver.create_last_value()
        ex.add_observer(obs)
        h = (step if step is not None else 1e-3)
        readers = []
        names = ["time"]
        for side in ("ergometer", "paddler"):
            idx = ex.slave_index_from_instance_name(side)
            groups = {CosimVariableType.REAL: [], CosimVariableType.INTEGER: [],
                      CosimVariableType.BOOLEAN: []}
            gnames = {k: [] for k in groups}
            for v in ex.slave_variables(idx):
                if v.causality != 2:  # output (cosim_variable_causality: 2 = output)
                    continue
                t = CosimVariableType(v.type)
                if t in groups:
                    groups[t].append(v.reference)
                    gnames[t].append(v.name.decode())
            for t in groups:
                names += gnames[t]
                readers.append((idx, t, groups[t]))

        def row(t):
            out = [t]
            for idx, typ, refs in readers:
                if not refs:
                    continue
                if typ == CosimVariableType.REAL:
                    out += list(obs.last_real_values(idx, refs))
                elif typ == CosimVariableType.INTEGER:
                    out += [float(x) for x in obs.last_integer_values(idx, refs)]
                else:
                    out += [float(x) for x in obs.last_boolean_values(idx, refs)]
            return out

        n = int(round(duration / h))
        rows = []
        for k in range(1, n + 1):
            if not ex.step():
                raise FMUError(f"libcosim failed at step {k} (t = {k * h} s): {ex.status()}")
            rows.append(row(k * h))
        data = np.array(rows)
        cols = {nm: data[:, i] for i, nm in enumerate(names)}
        ev = cols["brake.eventCount"]
        mode = cols["brake.mode"]
        switches = []
        prev_count, prev_mode = 0.0, None
        for i in range(len(ev)):
            if ev[i] > prev_count:
                for _ in range(int(ev[i] - prev_count)):
                    switches.append((data[i, 0], int(prev_mode if prev_mode is not None else -1),
                                     int(mode[i])))
            prev_count, prev_mode = ev[i], mode[i]
        return Run(names, data, switches)
    finally:
        # release the execution now, also on failure: it removes its temporary folder
        ex = obs = None


def torque_names(names):
    return [n for n in names if n.startswith("joint.") and n.endswith(".torque")]


def compare(split: Run, mono: Run, window=None, jacobi=False) -> dict:
    """The coupling error of `split` against `mono` at their common communication points
    (times matched to 1e-9 s): the quantities of the bounds (BOUNDS) and a few more.
    `window` = (t0, t1) restricts it to that interval; `jacobi`: `split` comes from a master
    that steps the two sides in parallel (libcosim)."""
    ts, tm = split.col("time"), mono.col("time")
    key_m = {round(t, 9): i for i, t in enumerate(tm)}
    pairs = [(i, key_m[round(t, 9)]) for i, t in enumerate(ts) if round(t, 9) in key_m]
    if window is not None:
        pairs = [(i, j) for i, j in pairs if window[0] <= ts[i] <= window[1]]
    si = np.array([p[0] for p in pairs])
    mi = np.array([p[1] for p in pairs])

    def both(name):
        return split.col(name)[si], mono.col(name)[mi]

    out = {"samples": len(pairs)}
    a, b = both("trolley.position")
    out["trolley_position"] = float(np.max(np.abs(a - b)))
    out["peak_tension"] = 0.0
    for side in ("Right", "Left"):
        a, b = both(f"force.rope{side}.tension")
        rel = abs(a.max() - b.max()) / abs(b.max())
        out[f"peak_tension_{side.lower()}"] = float(rel)
        out["peak_tension"] = max(out["peak_tension"], float(rel))
    pr = [both(f"power.rope{s}") for s in ("Right", "Left")]
    ps, pm = np.mean(pr[0][0] + pr[1][0]), np.mean(pr[0][1] + pr[1][1])
    out["mean_rope_power_split"], out["mean_rope_power_monolith"] = float(ps), float(pm)
    out["mean_rope_power"] = float(abs(ps - pm) / abs(pm))
    t0, t1 = ts[si[0]], ts[si[-1]]
    sw_s = [s for s in split.switches if t0 <= s[0] <= t1 + 1e-12]
    sw_m = [s for s in mono.switches if t0 <= s[0] <= t1 + 1e-12]
    out["switches_split"], out["switches_monolith"] = len(sw_s), len(sw_m)
    if len(sw_s) == len(sw_m) and sw_m:
        out["switch_time"] = float(max(abs(x[0] - y[0]) for x, y in zip(sw_s, sw_m)))
        out["switch_modes_equal"] = all(x[1:] == y[1:] for x, y in zip(sw_s, sw_m))
    else:
        out["switch_time"] = float("inf")
        out["switch_modes_equal"] = False
    # Where the two runs are in different freewheel modes (a switch time between them,
    # within the switch-time error) the rope forces differ by the jump of a catch or a release
    # (rigid rope), and so do the torques: the torque error is taken where the modes agree.
    # A master that steps the sides in parallel (libcosim's Jacobi algorithm) hands each jump
    # to the paddler one step late: with `jacobi` the point after each of the split's
    # switches is left out too.
    ms, mm = both("brake.mode")
    keep = ms == mm
    if jacobi:
        keep[1:] &= ms[1:] == ms[:-1]
    out["torque_points_left_out"] = int((~keep).sum())
    for key, mask in (("joint_torque", keep), ("joint_torque_everywhere", np.ones(len(si), bool))):
        worst, worst_name = 0.0, None
        for n in torque_names(mono.names):
            a, b = both(n)
            rel = float(np.max(np.abs(a - b)[mask]) / max(np.max(np.abs(b)), 1e-9))
            if rel > worst:
                worst, worst_name = rel, n
        out[key], out[key + "_worst"] = worst, worst_name
    return out


def within_bounds(err: dict) -> list:
    """The bounds that `err` (from compare) misses, as text (empty: all met)."""
    bad = []
    for k, bound in BOUNDS.items():
        if not err[k] <= bound:
            bad.append(f"{k} = {err[k]:.3g} > {bound:g}")
    if err["switches_split"] != err["switches_monolith"]:
        bad.append(f"mode switches {err['switches_split']} != {err['switches_monolith']}")
    return bad
