"""scripts/interop: the fmpy and libcosim rows of the interoperability table, as CI runs them
(the other importers are not installed there: their rows must say how to get them)."""
import importlib.util
import subprocess
import sys

import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "scripts"))
from kayak_tools import interop  # noqa: E402

needs_libcosim = pytest.mark.skipif(
    sys.version_info < (3, 11) and importlib.util.find_spec("libcosimpy") is None,
    reason="libcosimpy needs Python 3.11 or newer")


@pytest.fixture(scope="module")
def rows(fmu_path):
    return interop.run(["fmpy", "libcosim"])


def row(rows, tool, interface, settings=""):
    found = [r for r in rows if r.tool == tool and r.interface.startswith(interface)
             and settings in r.settings]
    assert len(found) == 1, [(r.tool, r.interface, r.settings) for r in rows]
    return found[0]


def metres(r):
    return float(r.difference.split()[0])


def seconds(r):
    return float(r.switch_difference.split()[0])


def test_fmpy_runs_every_fmu_at_its_defaults(rows):
    ref = row(rows, "fmpy", "FMI 2.0 CS")
    assert ref.result == "ok" and ref.difference == "(reference)"
    # the default 10 s run switches 31 times (docs/MODEL.md, section 10)
    assert int(ref.events) == 31
    for r in rows:
        if r.tool == "fmpy":
            assert r.result == "ok", r
            assert r.events == ref.events, r
    # FMI 3.0 is the same library: bit-identical outputs
    assert metres(row(rows, "fmpy", "FMI 3.0 CS")) == 0.0
    assert seconds(row(rows, "fmpy", "FMI 3.0 CS")) == 0.0
    # CVode at fmpy's defaults (rtol 1e-6 from the DefaultExperiment): measured 6.3e-5 m and
    # 1.5e-6 s (its switch times from the FMU's logEvents lines, as the reference's)
    cvode = row(rows, "fmpy", "FMI 2.0 ME", "CVode")
    assert metres(cvode) < 1e-4 and seconds(cvode) < 1e-4
    # forward Euler at fmpy's default step (10 ms for 10 s): first order, measured 1.6 cm;
    # at 0.1 ms, 1.7 mm: the error is the solver's and falls with its step
    coarse = row(rows, "fmpy", "FMI 2.0 ME", "Euler at its defaults")
    fine = row(rows, "fmpy", "FMI 2.0 ME", "step_size 0.1 ms")
    assert metres(coarse) < 0.05
    assert metres(fine) < 0.2 * metres(coarse) and metres(fine) < 5e-3


@needs_libcosim
def test_libcosim_runs_the_ssp_at_its_defaults(rows):
    r = row(rows, "libcosim", "SSP 1.0")
    assert r.result == "ok", r
    assert int(r.events) == 31
    # the split pair against the monolith: the coupling error of a 1 ms step, within 1 mm
    assert metres(r) < 1e-3


def test_the_script_prints_the_table_and_says_how_to_get_missing_tools(fmu_path, tmp_path):
    env = {"PATH": "/usr/bin:/bin", "HOME": str(tmp_path), "KAYAK_NO_BUILD": "1",
           "XDG_CACHE_HOME": str(tmp_path / "cache")}
    p = subprocess.run([str(ROOT / "scripts" / "interop"), "--only", "fmuCheck,OMSimulator,fmusim"],
                       capture_output=True, text=True, env=env, timeout=600)
    assert p.returncode == 0, p.stderr
    out = p.stdout
    assert "| tool | version | FMU |" in out
    for tool in ("fmuCheck", "OMSimulator", "fmusim"):
        line = next(ln for ln in out.splitlines() if ln.startswith(f"| {tool} "))
        assert "not installed" in line and "PATH" in line, line


EXTERNAL = {"fmuCheck": ("FMUCHECK", ["fmuCheck.linux64", "fmuCheck"],
                         ["fmuchk-install/fmuCheck.linux64"]),
            "OMSimulator": ("OMSIMULATOR", ["OMSimulator"], ["oms-install/bin/OMSimulator"]),
            "fmusim": ("FMUSIM", ["fmusim"], ["fmusim/fmusim"])}


@pytest.mark.parametrize("tool", sorted(EXTERNAL))
def test_an_installed_importer_runs_every_fmu_and_the_ssp_at_its_defaults(tool, fmu_path):
    """Where fmuCheck, OMSimulator or fmusim is installed (a developer's machine; CI has
    none), every row of it runs: the full 10 s with the 31 switches of fmpy's run (or, when the
    tool stops early, the switches fmpy made by then), within 1 mm of fmpy's Co-Simulation
    (the Euler rows: within the first-order error of the tool's own step, 2 cm)."""
    if interop.find_tool(*EXTERNAL[tool]) is None:
        pytest.skip(f"{tool} is not installed on this machine")
    rows = interop.run(["fmpy", tool])
    mine = [r for r in rows if r.tool == tool]
    assert mine
    for r in mine:
        assert r.result == "ok", r
        if "stops at" in r.events:
            n, rest = r.events.split(" ", 1)
            assert f"fmpy CS: {n} by then" in rest, r
        else:
            assert int(r.events) == 31, r
        euler = "euler" in r.settings.lower() or (tool == "fmuCheck" and r.interface.endswith("ME"))
        assert metres(r) < (2e-2 if euler else 1e-3), r


def test_the_windows_and_aarch64_rows_agree_with_the_native_host(fmu_path, tmp_path):
    """The Wine and qemu-aarch64 rows (the C host with the FMU's win64 and aarch64-linux
    binaries, scripts/platforms' toolchain root) run the 10 s with the 31 switches, and their
    trolley.position is that of the same host with the linux64 library: the aarch64 CSV
    bit for bit, the Windows one within tests/python/test_platforms.py's libm tolerance."""
    import zipfile
    with zipfile.ZipFile(fmu_path) as z:
        if "binaries/win64/KayakErgometer.dll" not in z.namelist():
            pytest.skip("the FMU carries linux64 alone (scripts/build-fmu --platforms all, as root)")
    rows = interop.run(["fmpy", "fmu_host", "Wine", "qemu-aarch64"], tmp_path)
    mine = {r.tool: r for r in rows if r.tool in ("fmu_host", "Wine", "qemu-aarch64")}
    assert set(mine) == {"fmu_host", "Wine", "qemu-aarch64"}, rows
    for r in mine.values():
        assert r.result == "ok", r
        assert int(r.events) == 31, r
    native = (tmp_path / "platform-fmu_host" / "trace.csv").read_text()
    assert (tmp_path / "platform-qemu-aarch64" / "trace.csv").read_text() == native
    a = interop.read_csv(tmp_path / "platform-fmu_host" / "trace.csv", "trolley.position", "brake.eventCount")
    w = interop.read_csv(tmp_path / "platform-Wine" / "trace.csv", "trolley.position", "brake.eventCount")
    assert list(a.counts) == list(w.counts)
    scale = float(a.position.max() - a.position.min())
    assert float(abs(w.position - a.position).max()) <= 1e-6 * scale
