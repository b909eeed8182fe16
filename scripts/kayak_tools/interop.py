"""scripts/interop: every FMI importer found on the machine runs every FMU and the SSP at the
tool's own defaults, and one table says what each produced.

Rows (a tool that is not installed gets one line saying how to build it):
- fmpy: KayakErgometer.fmu as FMI 2.0 Co-Simulation (the reference run) and Model Exchange
  (CVode, then Euler), KayakErgometer3.fmu as FMI 3.0 Co-Simulation;
- libcosim (libcosimpy): KayakSplit.ssp (the two FMI 2.0 Co-Simulation sides);
- fmuCheck (the FMU Compliance Checker), OMSimulator and the Reference-FMUs' fmusim, where
  installed: on PATH, under ~/.cache/fmu-tools (fmuchk-install/, oms-install/bin/, fmusim/)
  or named by FMUCHECK, OMSIMULATOR, FMUSIM;
- fmu_host: the project's C host (tests/host/fmu_host.c --trace, FMI 2.0 Co-Simulation at the
  DefaultExperiment) with the linux64 library, natively: the row the next two compare with;
- Wine and qemu-aarch64: the FMU's Windows DLL and aarch64 Linux library run by the project's
  C host in the toolchain root of scripts/platforms, where the FMU carries
  them (scripts/build-fmu --platforms all) and the user is root (the root is entered with
  chroot).

"Defaults" means no tolerance, step or stop time is given: each tool reads the FMU's
DefaultExperiment (0-10 s, tolerance 1e-6, step 1 ms) or uses its own defaults. The result of
each run is the number of air-brake mode switches (brake.eventCount at its end), the largest
difference of the switch times from those of fmpy's Co-Simulation run (taken from the FMU's
logEvents lines in fmpy's runs, from the first output point with the new brake.eventCount in
the other tools', so there the difference includes up to one output interval), and the largest
difference of trolley.position from fmpy's Co-Simulation run, interpolated at the run's output
times (the SSP's is the ergometer side's). A run that fails shows the first error line.

    scripts/interop [--markdown] [--only fmpy,libcosim] [--out DIR]
"""
from __future__ import annotations

import argparse
import csv
import dataclasses
import datetime
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time
import zipfile

import numpy as np

from .fmu_run import ROOT

FMU_DIR = ROOT / "fmu"
CS2 = FMU_DIR / "KayakErgometer.fmu"
CS3 = FMU_DIR / "KayakErgometer3.fmu"
SSP = FMU_DIR / "KayakSplit.ssp"
CACHE = pathlib.Path(os.environ.get("XDG_CACHE_HOME", pathlib.Path.home() / ".cache")) / "fmu-tools"
HINTS = {
    "fmuCheck": "not installed: build github.com/modelica-tools/FMUComplianceChecker (cmake; "
                "it fetches fmi-library) and put fmuCheck.linux64 on PATH or in FMUCHECK",
    "OMSimulator": "not installed: install OpenModelica's OMSimulator 3.0 (or build "
                   "github.com/OpenModelica/OMSimulator with its 3rdParty submodule) and put "
                   "OMSimulator on PATH or in OMSIMULATOR",
    "Wine": "not available: needs root and the FMU's win64 binary (build it with "
            "scripts/build-fmu --platforms all, as root; Wine comes with scripts/platforms' "
            "toolchain root)",
    "qemu-aarch64": "not available: needs root and the FMU's aarch64-linux binary (build it with "
                    "scripts/build-fmu --platforms all, as root; qemu-user comes with "
                    "scripts/platforms' toolchain root)",
    "fmusim": "not installed: build fmusim from github.com/modelica/Reference-FMUs at commit "
              "31d7d40 (the last with fmusim; cmake, with sundials, libxml2 and zlib) and put "
              "it on PATH or in FMUSIM",
}


@dataclasses.dataclass
class Row:
    tool: str
    version: str
    fmu: str
    interface: str
    settings: str
    events: str = ""
    switch_difference: str = ""
    difference: str = ""
    seconds: str = ""
    result: str = ""


@dataclasses.dataclass
class Trace:
    time: np.ndarray
    position: np.ndarray
    events: int
    counts: np.ndarray | None = None  # brake.eventCount at each output point
    switch_times: list | None = None  # exact switch times [s] (from the FMU's log), if known

    def switches(self) -> list:
        """The switch times [s]: exact when known, else the first output time with each new
        brake.eventCount (one time per switch, several at once repeated)."""
        if self.switch_times is not None:
            return list(self.switch_times)
        if self.counts is None:
            return []
        out, prev = [], self.counts[0]
        for t, c in zip(self.time, self.counts):
            n = int(round(c - prev))
            out += [float(t)] * max(n, 0)
            prev = c
        return out


def find_tool(env: str, names: list[str], cache: list[str]) -> str | None:
    path = os.environ.get(env)
    if path:
        return path if os.access(path, os.X_OK) else None
    for n in names:
        p = shutil.which(n)
        if p:
            return p
    for c in cache:
        p = CACHE / c
        if os.access(p, os.X_OK):
            return str(p)
    return None


def read_csv(path: pathlib.Path, position: str, events: str) -> Trace:
    """A result CSV: the column whose name ends with `position` and the one ending with
    `events` (tools prefix the names with the instance or model name and may quote them)."""
    with open(path, newline="", encoding="utf-8", errors="replace") as f:
        rows = list(csv.reader(f))
    head = [h.strip().strip('"') for h in rows[0]]

    def col(suffix):
        for i, h in enumerate(head):
            if h == suffix or h.endswith("." + suffix):
                return i
        raise KeyError(f"{path.name}: no column {suffix} in {head[:6]}...")

    it, ip, ie = 0, col(position), col(events)
    data = np.array([[float(r[it]), float(r[ip]), float(r[ie])] for r in rows[1:] if r])
    return Trace(data[:, 0], data[:, 1], int(round(data[-1, 2])), data[:, 2])


def compare(trace: Trace, ref: Trace) -> float:
    keep = (trace.time >= ref.time[0]) & (trace.time <= ref.time[-1])
    q = np.interp(trace.time[keep], ref.time, ref.position)
    return float(np.max(np.abs(trace.position[keep] - q)))


def timed(f):
    t0 = time.perf_counter()
    out = f()
    return out, time.perf_counter() - t0


def fill(row: Row, trace: Trace | None, ref: Trace | None, seconds: float, error: str | None):
    row.seconds = f"{seconds:.1f}"
    if error is not None:
        row.result = "failed: " + error.strip().splitlines()[0][:120] if error.strip() else "failed"
        return row
    row.events = str(trace.events)
    if ref is not None and ref.counts is not None and trace.time[-1] < ref.time[-1] - 1e-9:
        # a run that stops early is compared with the reference's switches by its end
        by_then = int(round(ref.counts[np.searchsorted(ref.time, trace.time[-1] + 1e-9) - 1]))
        row.events += f" (stops at {trace.time[-1]:g} s; fmpy CS: {by_then} by then)"
    if ref is not None:
        mine, theirs = trace.switches(), ref.switches()
        theirs = [t for t in theirs if t <= trace.time[-1] + 1e-9]
        if len(mine) == len(theirs) and mine:
            row.switch_difference = f"{max(abs(a - b) for a, b in zip(mine, theirs)):.1e} s"
        elif mine or theirs:
            row.switch_difference = f"{len(mine)} vs {len(theirs)}"
        d = compare(trace, ref)
        row.difference = f"{d:.1e} m"
    row.result = "ok"
    return row


# ---- fmpy and libcosim (in this process)

def fmpy_rows(ref_holder: dict, everything=True) -> list[Row]:
    """fmpy's rows; the first (Co-Simulation at its defaults) is the reference, kept in
    `ref_holder`. `everything` False: the reference run only."""
    import fmpy
    from fmpy import simulate_fmu

    version = fmpy.__version__
    out = []

    def run(path, **kw):
        lines = []

        def logger(*args):  # FMI 2.0 and 3.0 loggers differ; the message is the last argument
            m = args[-1]
            lines.append(m.decode(errors="replace") if isinstance(m, bytes) else str(m))

        r = simulate_fmu(str(path), output=["trolley.position", "brake.eventCount"],
                         debug_logging=True, logger=logger, **kw)
        times = [float(m.split()[2]) for m in lines
                 if m.startswith("t = ") and "air-brake mode" in m]
        return Trace(r["time"], r["trolley.position"], int(r["brake.eventCount"][-1]),
                     np.asarray(r["brake.eventCount"], dtype=float), times)

    cases = [
        (CS2, "FMI 2.0 CS", "defaults (DefaultExperiment: 1 ms, 10 s)", {"fmi_type": "CoSimulation"}),
        (CS2, "FMI 2.0 ME", "CVode at its defaults (rtol from DefaultExperiment 1e-6)",
         {"fmi_type": "ModelExchange"}),
        (CS2, "FMI 2.0 ME", "Euler at its defaults (fmpy's step, 10 ms for 10 s)",
         {"fmi_type": "ModelExchange", "solver": "Euler"}),
        # not defaults: forward Euler's first-order convergence (its error is the solver's)
        (CS2, "FMI 2.0 ME", "Euler, step_size 1 ms (the DefaultExperiment's)",
         {"fmi_type": "ModelExchange", "solver": "Euler", "step_size": 1e-3}),
        (CS2, "FMI 2.0 ME", "Euler, step_size 0.1 ms",
         {"fmi_type": "ModelExchange", "solver": "Euler", "step_size": 1e-4,
          "output_interval": 1e-3}),
        (CS3, "FMI 3.0 CS", "defaults (DefaultExperiment: 1 ms, 10 s)", {}),
    ]
    for path, interface, settings, kw in (cases if everything else cases[:1]):
        row = Row("fmpy", version, path.name, interface, settings)
        if not path.is_file():
            out.append(fill(row, None, None, 0.0, f"{path} missing: run scripts/build-fmu"))
            continue
        try:
            trace, dt = timed(lambda: run(path, **kw))
            err = None
        except Exception as e:  # noqa: BLE001 - fmpy raises plain Exceptions
            trace, dt, err = None, 0.0, str(e)
        if "ref" not in ref_holder and err is None:
            ref_holder["ref"] = trace
            fill(row, trace, None, dt, None)
            row.difference = "(reference)"
            out.append(row)
            continue
        out.append(fill(row, trace, ref_holder.get("ref"), dt, err))
    return out


def libcosim_rows(ref: Trace | None) -> list[Row]:
    try:
        from . import split
    except ImportError as e:
        return [Row("libcosim", "-", SSP.name, "SSP 1.0", "-", result=f"not available: {e}")]
    try:
        versions = split.engine_versions()
    except Exception as e:  # noqa: BLE001
        return [Row("libcosim", "-", SSP.name, "SSP 1.0", "-",
                    result=f"not installed (pip install libcosimpy, Python >= 3.11): {e}")]
    row = Row("libcosim", f"{versions['libcosim']} (libcosimpy {versions['libcosimpy']})",
              SSP.name, "SSP 1.0, 2 x FMI 2.0 CS", "the package's defaults (1 ms, 10 s)")
    try:
        run, dt = timed(lambda: split.run_libcosim(SSP))
        trace = Trace(run.col("time"), run.col("trolley.position"),
                      int(run.col("brake.eventCount")[-1]), run.col("brake.eventCount"))
        return [fill(row, trace, ref, dt, None)]
    except Exception as e:  # noqa: BLE001
        return [fill(row, None, None, 0.0, str(e))]


# ---- external tools (subprocesses)

def run_cli(args, cwd, timeout=600):
    t0 = time.perf_counter()
    p = subprocess.run(args, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    return p, time.perf_counter() - t0


def first_error(p) -> str:
    lines = [ln for ln in (p.stdout + "\n" + p.stderr).splitlines()
             if any(w in ln.lower() for w in ("error", "fatal", "abort", "failed"))]
    return lines[0] if lines else f"exit status {p.returncode}"


def tool_version(args) -> str:
    try:
        p = subprocess.run(args, capture_output=True, text=True, timeout=30)
        text = (p.stdout + p.stderr).strip().splitlines()
        return text[0][:60] if text else "?"
    except Exception:  # noqa: BLE001
        return "?"


def tool_row(row: Row, args: list, res: pathlib.Path, work: pathlib.Path, ref: Trace | None,
             failed=lambda p: p.returncode != 0) -> Row:
    """Runs one command line that writes the result CSV `res` and fills `row` from it (or
    with the first error line when the run failed or the file is missing or unreadable)."""
    p, dt = run_cli(args, work)
    if failed(p) or not res.is_file():
        return fill(row, None, None, dt, first_error(p))
    try:
        return fill(row, read_csv(res, "trolley.position", "brake.eventCount"), ref, dt, None)
    except Exception as e:  # noqa: BLE001
        return fill(row, None, None, dt, f"{e}; {first_error(p)}")


def fmucheck_rows(ref: Trace | None, work: pathlib.Path) -> list[Row]:
    exe = find_tool("FMUCHECK", ["fmuCheck.linux64", "fmuCheck"], ["fmuchk-install/fmuCheck.linux64"])
    if exe is None:
        return [Row("fmuCheck", "-", "-", "-", "-", result=HINTS["fmuCheck"])]
    # its banner gives the build date only ("FMI compliance checker Test [FMILibrary: Test]
    # build date: ..."); FMUCHECK_VERSION may name the source commit
    banner = tool_version([exe])
    version = os.environ.get("FMUCHECK_VERSION") or (
        "built " + banner.split("build date:")[-1].strip() if "build date:" in banner else "?")
    out = []
    # fmuCheck reads FMI 1.0 and 2.0 only (FMIL 2): no FMI 3.0 row
    for path, kind, interface in ((CS2, "cs", "FMI 2.0 CS"), (CS2, "me", "FMI 2.0 ME")):
        row = Row("fmuCheck", version, path.name, interface, "defaults (-k %s)" % kind)
        res = work / f"fmucheck-{path.stem}-{kind}.csv"
        # its exit status is 0 even with errors: read the file and the log
        out.append(tool_row(row, [exe, "-k", kind, "-o", str(res), str(path)], res, work, ref,
                            failed=lambda p: "FATAL" in p.stdout + p.stderr))
    return out


def omsimulator_rows(ref: Trace | None, work: pathlib.Path) -> list[Row]:
    exe = find_tool("OMSIMULATOR", ["OMSimulator"], ["oms-install/bin/OMSimulator"])
    if exe is None:
        return [Row("OMSimulator", "-", "-", "-", "-", result=HINTS["OMSimulator"])]
    version = tool_version([exe, "--version"])
    out = []
    # for an .ssp its command line sets the stop time to its own --stopTime (default 1 s)
    # whatever the package's DefaultExperiment says: the second SSP row gives the 10 s
    for path, interface, flags in ((CS2, "FMI 2.0 CS", []), (CS2, "FMI 2.0 ME", ["--mode=me"]),
                                   (SSP, "SSP 1.0", []), (SSP, "SSP 1.0", ["--stopTime=10"])):
        settings = "defaults" + (f" ({' '.join(flags)})" if flags else "")
        if path == SSP and not flags:
            settings += " (its --stopTime 1 s replaces the package's 10 s)"
        row = Row("OMSimulator", version, path.name, interface, settings)
        res = work / f"oms-{path.stem}-{interface[-2:].lower()}-{len(out)}.csv"
        out.append(tool_row(row, [exe, *flags, f"--resultFile={res}", str(path)], res, work,
                            ref))
    return out


def fmusim_rows(ref: Trace | None, work: pathlib.Path) -> list[Row]:
    exe = find_tool("FMUSIM", ["fmusim"], ["fmusim/fmusim"])
    if exe is None:
        return [Row("fmusim", "-", "-", "-", "-", result=HINTS["fmusim"])]
    version = "Reference-FMUs " + (tool_version([exe, "--version"]) or "?")
    out = []
    # its CVode takes rtol 1e-4 whatever the DefaultExperiment says: the last row gives it the
    # DefaultExperiment's 1e-6
    for path, itype, solver, interface, extra in (
            (CS2, "cs", None, "FMI 2.0 CS", []),
            (CS2, "me", "cvode", "FMI 2.0 ME", []),
            (CS2, "me", "euler", "FMI 2.0 ME", []),
            (CS3, "cs", None, "FMI 3.0 CS", []),
            (CS2, "me", "cvode", "FMI 2.0 ME", ["--tolerance", "1e-6"])):
        args = ["--interface-type", itype] + (["--solver", solver] if solver else []) + extra
        flags = " ".join((["--solver", solver] if solver else []) + extra)
        settings = ("defaults" if not extra else "not defaults") + (f" ({flags})" if flags else "")
        row = Row("fmusim", version, path.name, interface, settings)
        res = work / f"fmusim-{path.stem}-{itype}-{solver or 'cs'}-{len(out)}.csv"
        out.append(tool_row(row, [exe, *args, "--output-file", str(res), str(path)], res, work,
                            ref))
    return out


def platform_rows(ref: Trace | None, work: pathlib.Path, tools: list[str]) -> list[Row]:
    """The Windows DLL under Wine and the aarch64 library under qemu-aarch64, each run by the
    C host tests/host/fmu_host.c (compiled for it) in scripts/platforms' toolchain root."""
    platforms = ROOT / "scripts" / "platforms"
    with zipfile.ZipFile(CS2) as z:
        names = set(z.namelist())
        md = z.read("modelDescription.xml").decode()
    guid = md.split('guid="', 1)[1].split('"', 1)[0]

    def vr(name):
        return md.split(f'name="{name}" valueReference="', 1)[1].split('"', 1)[0]
    pos, count = vr("trolley.position"), vr("brake.eventCount")
    # the DefaultExperiment's stop time, step and tolerance, as an importer at its defaults
    experiment = md.split("<DefaultExperiment", 1)[1].split("/>", 1)[0]

    def attr(name):
        return experiment.split(f'{name}="', 1)[1].split('"', 1)[0]
    stop, step, tol = attr("stopTime"), attr("stepSize"), attr("tolerance")
    wanted = [(t, f) for t, f in (("fmu_host", "linux64/KayakErgometer.so"),
                                  ("Wine", "win64/KayakErgometer.dll"),
                                  ("qemu-aarch64", "aarch64-linux/KayakErgometer.so")) if t in tools]
    ready = os.geteuid() == 0 and subprocess.run(
        [str(platforms), "versions"], capture_output=True).returncode == 0
    out = []
    for tool, binary in wanted:
        if tool != "fmu_host" and (not ready or f"binaries/{binary}" not in names):
            out.append(Row(tool, "-", "-", "-", "-", result=HINTS[tool]))
            continue
        d = work / f"platform-{tool}"
        shutil.rmtree(d, ignore_errors=True)
        d.mkdir(parents=True)
        with zipfile.ZipFile(CS2) as z:
            z.extractall(d / "fmu")
        shutil.copy(ROOT / "tests" / "host" / "fmu_host.c", d / "fmu_host.c")
        res = d / "trace.csv"
        resources = d / "fmu" / "resources"

        def in_root(*args):
            return [str(platforms), "exec", "--bind", str(d), "--", *args]
        if tool == "Wine":
            build = in_root("x86_64-w64-mingw32-gcc", "-O1", "-o", str(d / "host.exe"),
                            str(d / "fmu_host.c"))
            win = lambda p: "Z:" + str(p).replace("/", "\\")  # noqa: E731 - Wine's drive Z: is /
            run = in_root("wine", str(d / "host.exe"), "--trace", win(d / "fmu" / "binaries" / binary),
                          "file:///Z:" + resources.as_posix(), guid, stop, step, tol, win(res),
                          pos, count)
            version = subprocess.run(in_root("wine", "--version"), capture_output=True,
                                     text=True).stdout.strip()
        elif tool == "fmu_host":  # the same host, natively: the rows to compare the others with
            build = ["cc", "-O1", "-o", str(d / "host"), str(d / "fmu_host.c"), "-ldl", "-lpthread"]
            run = [str(d / "host"), "--trace", str(d / "fmu" / "binaries" / binary),
                   resources.as_uri(), guid, stop, step, tol, str(res), pos, count]
            version = "tests/host/fmu_host.c, " + tool_version(["cc", "--version"])
        else:
            zig = ROOT / ".tools" / "zig-bin" / "zig"
            build = [str(zig), "cc", "-target", "aarch64-linux-gnu.2.36", "-O1", "-o",
                     str(d / "host"), str(d / "fmu_host.c")]
            run = in_root("qemu-aarch64", str(d / "host"), "--trace", str(d / "fmu" / "binaries" / binary),
                          resources.as_uri(), guid, stop, step, tol, str(res), pos, count)
            version = subprocess.run(in_root("qemu-aarch64", "--version"), capture_output=True,
                                     text=True).stdout.split("\n")[0].replace("qemu-aarch64 version ", "")
        row = Row(tool, version or "?", f"{CS2.name} ({binary.split('/')[0]})", "FMI 2.0 CS",
                  f"fmu_host --trace at the DefaultExperiment ({float(step) * 1e3:g} ms, "
                  f"{float(stop):g} s, tolerance {float(tol):g})")
        b = subprocess.run(build, capture_output=True, text=True)
        if b.returncode != 0:
            out.append(fill(row, None, None, 0.0, "the host does not compile: " + first_error(b)))
            continue
        out.append(tool_row(row, run, res, work, ref))
    return out


TOOLS = ["fmpy", "libcosim", "fmuCheck", "OMSimulator", "fmusim", "fmu_host", "Wine",
         "qemu-aarch64"]
HEADER = ["tool", "version", "FMU", "interface", "settings", "switches",
          "largest switch-time difference to fmpy CS",
          "largest difference of trolley.position to fmpy CS", "wall s", "result"]


def table(rows: list[Row]) -> str:
    lines = ["| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    for r in rows:
        cells = [r.tool, r.version, r.fmu, r.interface, r.settings, r.events,
                 r.switch_difference, r.difference, r.seconds, r.result]
        lines.append("| " + " | ".join(c.replace("|", "/") for c in cells) + " |")
    return "\n".join(lines)


def run(only: list[str] | None = None, out_dir: pathlib.Path | None = None) -> list[Row]:
    only = only or TOOLS
    rows: list[Row] = []
    holder: dict = {}
    with tempfile.TemporaryDirectory(prefix="kayak-interop-") as tmp:
        work = pathlib.Path(out_dir or tmp)
        work.mkdir(parents=True, exist_ok=True)
        # fmpy's Co-Simulation run (the first fmpy row) is the reference of every difference
        fmpy = fmpy_rows(holder, everything="fmpy" in only)
        if "fmpy" in only:
            rows += fmpy
        ref = holder.get("ref")
        if "libcosim" in only:
            rows += libcosim_rows(ref)
        if "fmuCheck" in only:
            rows += fmucheck_rows(ref, work)
        if "OMSimulator" in only:
            rows += omsimulator_rows(ref, work)
        if "fmusim" in only:
            rows += fmusim_rows(ref, work)
        if {"fmu_host", "Wine", "qemu-aarch64"} & set(only):
            rows += platform_rows(ref, work, only)
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="scripts/interop", description=__doc__.split("\n\n")[0])
    ap.add_argument("--only", help="comma-separated tools (%s)" % ", ".join(TOOLS))
    ap.add_argument("--out", type=pathlib.Path, help="keep the tools' result files here")
    args = ap.parse_args(argv)
    only = [t.strip() for t in args.only.split(",")] if args.only else None
    for t in only or []:
        if t not in TOOLS:
            ap.error(f"--only: unknown tool {t!r} ({', '.join(TOOLS)})")
    rows = run(only, args.out)
    print(f"Interoperability, {datetime.date.today().isoformat()} "
          f"(Python {sys.version.split()[0]}, {os.uname().sysname} {os.uname().machine}):\n")
    print(table(rows))
    failed = [r for r in rows if r.result.startswith("failed")]
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
