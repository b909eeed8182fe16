"""Shared helpers: the FMU's model description, parameter overrides (`--set NAME=VALUE`) and a
run of the FMU through fmpy that records every output at every communication point."""
from __future__ import annotations

import difflib
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
DEFAULT_FMU = ROOT / "fmu" / "KayakErgometer.fmu"

# joint names in q1..q22 order (src/params.rs JOINT_NAMES)
JOINT_NAMES = [
    "pelvisRotation",
    "hipFlexionRight", "hipAbductionRight", "kneeFlexionRight",
    "hipFlexionLeft", "hipAbductionLeft", "kneeFlexionLeft",
    "thoraxFlexion", "thoraxLateralBending", "thoraxRotation",
    "shoulderFlexionRight", "shoulderAbductionRight", "shoulderRotationRight",
    "elbowFlexionRight", "forearmPronationRight", "wristFlexionRight",
    "shoulderFlexionLeft", "shoulderAbductionLeft", "shoulderRotationLeft",
    "elbowFlexionLeft", "forearmPronationLeft", "wristFlexionLeft",
]


class ParameterError(ValueError):
    """A `--set` that names no parameter of the FMU or has an unusable value."""


_MD_CACHE: dict = {}


def _md(path: str):
    # a plain dict, not functools.lru_cache: the sweep ships this module by value
    # (cloudpickle), which cannot serialise an lru_cache wrapper
    import os

    from fmpy import read_model_description

    key = (path, os.path.getmtime(path))
    if key not in _MD_CACHE:
        _MD_CACHE[key] = read_model_description(path)
    return _MD_CACHE[key]


def model_description(fmu=DEFAULT_FMU):
    return _md(str(fmu))


def output_names(md) -> list[str]:
    """Every output variable, in model-description order."""
    return [v.name for v in md.modelVariables if v.causality == "output"]


def parameters(md) -> dict:
    """name -> ScalarVariable of every parameter (causality parameter)."""
    return {v.name: v for v in md.modelVariables if v.causality == "parameter"}


def default_parameter(md, name: str) -> float:
    v = parameters(md)[name]
    return float(_convert(v, v.start))


def _convert(var, text):
    if var.type == "Real":
        return float(text)
    if var.type == "Integer" or var.type == "Enumeration":
        f = float(text)
        if f != int(f):
            raise ValueError(f"{text!r} is not an integer")
        return int(f)
    if var.type == "Boolean":
        t = str(text).strip().lower()
        if t in ("1", "true", "yes", "on"):
            return True
        if t in ("0", "false", "no", "off"):
            return False
        raise ValueError(f"{text!r} is not a Boolean (true/false/1/0)")
    return str(text)


def check_parameter_name(md, name: str):
    params = parameters(md)
    if name in params:
        return params[name]
    others = {v.name: v for v in md.modelVariables}
    close = difflib.get_close_matches(name, list(params), n=6, cutoff=0.5)
    if not close:
        low = name.lower()
        close = [p for p in params if low in p.lower()][:6]
    hint = f" Close matches: {', '.join(close)}." if close else ""
    if name in others:
        raise ParameterError(
            f"'{name}' is an {others[name].causality} of the FMU, not a parameter.{hint}"
        )
    raise ParameterError(f"unknown parameter '{name}'.{hint}")


def parse_sets(md, specs) -> dict:
    """['NAME=VALUE', ...] -> {NAME: typed value}; refuses unknown names with close matches."""
    values = {}
    for spec in specs or []:
        if "=" not in spec:
            raise ParameterError(f"--set expects NAME=VALUE, got '{spec}'")
        name, text = (s.strip() for s in spec.split("=", 1))
        var = check_parameter_name(md, name)
        try:
            values[name] = _convert(var, text)
        except ValueError as e:
            raise ParameterError(f"--set {name}: {e}") from None
    return values


class _Progress:
    """A progress bar over simulated time, updated every `every` simulated seconds."""

    def __init__(self, stop_time, every=0.1, enabled=True):
        self.stop, self.every, self.next = stop_time, every, every
        self.bar = None
        self.text = False
        if enabled:
            try:
                from tqdm import tqdm

                self.bar = tqdm(total=round(stop_time, 6), unit="s sim", file=sys.stderr,
                                bar_format="{l_bar}{bar}| {n:.1f}/{total:.1f} s simulated "
                                           "[{elapsed}<{remaining}]")
            except ImportError:  # plain text fallback
                self.text = True
        self.last = 0.0

    def __call__(self, time, recorder):
        if (self.bar is not None or self.text) and (time + 1e-9 >= self.next
                                                    or time + 1e-9 >= self.stop):
            if self.text:
                print(f"  t = {time:6.2f} / {self.stop:.2f} s", file=sys.stderr, flush=True)
            else:
                self.bar.update(round(time - self.last, 6))
            self.last = time
            while self.next <= time + 1e-9:
                self.next += self.every
        return True

    def close(self):
        if self.bar is not None:
            self.bar.close()


def run(fmu=DEFAULT_FMU, duration=10.0, step=1e-3, start_values=None, progress=False,
        messages=None):
    """Runs the FMU (Co-Simulation, communication step `step`) from 0 to `duration` and
    returns (names, data): names = ['time', every output in model-description order], data a
    float array (n_points x len(names)); Integer and Boolean outputs as floats.
    `messages`, if a list, receives (status, category, message) of every FMU log line."""
    from fmpy import simulate_fmu

    md = model_description(fmu)
    outs = output_names(md)
    bar = _Progress(duration, every=0.1, enabled=progress)

    def logger(env, instance, status, category, message):
        if messages is not None:
            messages.append((int(status), category.decode(errors="replace"),
                             message.decode(errors="replace")))

    try:
        res = simulate_fmu(
            str(fmu),
            fmi_type="CoSimulation",
            start_values=dict(start_values or {}),
            stop_time=duration,
            step_size=step,
            output_interval=step,
            output=outs,
            step_finished=bar,
            logger=logger,
            debug_logging=False,
        )
    finally:
        bar.close()
    names = ["time"] + outs
    data = np.column_stack([res[n].astype(float) for n in names])
    return names, data


def write_csv(path, names, data):
    """CSV with a header of variable names; %.17g round-trips every double exactly."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savetxt(path, data, fmt="%.17g", delimiter=",", header=",".join(names), comments="")


def read_csv(path):
    """(names, data) of a CSV written by write_csv (or by `kayak simulate`)."""
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return names, data


def columns(names, data) -> dict:
    return {n: data[:, i] for i, n in enumerate(names)}
