"""Hosts with small thread stacks (musl's default of 128 KiB): every exported function of the
FMI 2.0 (Co-Simulation and Model Exchange) and FMI 3.0 interfaces, refusals and error logs
included, and whole sessions, run on a 128 KiB thread. Each runs in a subprocess, so that a
stack overflow is a failed test with its signal, not a lost test session."""
import json
import os
import re
import subprocess
import sys

import pytest

from conftest import ROOT

HERE = ROOT / "tests" / "python"
# the FMI API harness: every refusal, NULL argument and misuse the fmpy tests check
HARNESS = ["test_fmu_errors.py", "test_fmu3_errors.py", "test_fmu_me.py", "test_fmu_state.py",
           "test_fmu3_state.py", "test_fmu3.py", "test_fmu_simulate.py"]


def sweep(fmu_path, unzipdir, fmu3_path, unzipdir3, *extra):
    p = subprocess.run([sys.executable, str(HERE / "small_stack_sweep.py"), str(fmu_path),
                        unzipdir, str(fmu3_path), unzipdir3, *extra],
                       capture_output=True, text=True, encoding="utf-8", timeout=600)
    assert p.returncode == 0, f"exit status {p.returncode} (a negative one is a signal)\n{p.stderr[-3000:]}"
    report = json.loads(p.stdout)
    assert report["failure"] == [], report["failure"]
    return report


@pytest.fixture(scope="module")
def small(fmu_path, unzipdir, fmu3_path, unzipdir3):
    return sweep(fmu_path, unzipdir, fmu3_path, unzipdir3, "--kib", "128")


def statuses(calls, prefix):
    return {name: [s for label, s in v if label.startswith(prefix)] for name, v in calls.items()}


def test_every_exported_function_runs_on_a_128_kib_thread(small):
    # fmpy declares the 44 functions of FMI 2.0 and the 75 of FMI 3.0: the binary exports all
    assert len(small["exported2"]) == 44
    assert len(small["exported3"]) == 75
    for version in ("fmi2", "fmi3"):
        exported = small[f"exported{version[-1]}"]
        assert sorted(small[version]) == exported
        # with a NULL instance, every function with a status refuses with Error
        for name, got in statuses(small[version], "NULL instance").items():
            if got and got[0] != "void":
                assert set(got) == {3}, (name, got)
    # on live instances every call returns a status of the standard (no crash, no garbage)
    for version in ("fmi2", "fmi3"):
        for name, v in small[version].items():
            for label, s in v:
                assert s in (0, 1, 2, 3, 4, "void", "NULL", "instance", "default", "2.0", "3.0"), (
                    name, label, s)


def test_refused_instantiations_log_their_reason_on_a_128_kib_thread(small):
    got2 = dict(small["fmi2"]["fmi2Instantiate"])
    for label in ("wrong GUID", "NULL GUID", "NULL name", "NULL callbacks", "fmuType 7"):
        assert got2[label] == "NULL", label
    # a resource location that does not exist: the built-in defaults, with a warning
    assert got2["CS, resource location that does not exist"] == "instance"
    assert got2["ME, resource location that does not exist"] == "instance"
    log2 = "\n".join(small["log2"])
    assert re.search(r"fmi2Instantiate: GUID \{0{8}-.*does not match the GUID of any model", log2)
    assert "fmuGUID is NULL" in log2 and "instanceName is NULL" in log2
    assert "fmuType 7 is not supported" in log2
    assert "using the built-in default parameters" in log2
    got3 = dict(small["fmi3"]["fmi3InstantiateCoSimulation"])
    for label in ("wrong token", "NULL token", "NULL name", "no logger", "eventModeUsed"):
        assert got3[label] == "NULL", label
    assert got3["resource path that does not exist"] == "instance"
    log3 = "\n".join(small["log3"])
    assert "instantiationToken {00000000-0000-0000-0000-000000000000} does not match" in log3
    assert "eventModeUsed = true refused" in log3


def test_whole_sessions_on_a_128_kib_thread_equal_those_on_the_main_thread(
        small, fmu_path, unzipdir, fmu3_path, unzipdir3):
    main = sweep(fmu_path, unzipdir, fmu3_path, unzipdir3, "--kib", "0", "--sessions-only")
    assert set(small["sessions"]) == {"FMI 2.0 CS", "FMI 2.0 ME CVode", "FMI 3.0 CS"}
    # bit for bit: the calls that need more stack run on the helper thread, the same code
    assert small["sessions"] == main["sessions"]


def test_the_fmi_api_harness_passes_on_128_kib_threads(fmu_path, tmp_path):
    """The fmpy tests of refusals, NULL arguments, Model Exchange, FMU states and FMI 3.0,
    each test body on a 128 KiB thread (tests/python/conftest.py, KAYAK_STACK_KIB)."""
    env = dict(os.environ, KAYAK_STACK_KIB="128")
    env.pop("KAYAK_ALLOWED_SKIPS", None)
    p = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                        f"--basetemp={tmp_path / 'pytest'}", *[str(HERE / h) for h in HARNESS]],
                       capture_output=True, text=True, encoding="utf-8", env=env, cwd=ROOT,
                       timeout=1200)
    tail = p.stdout[-3000:] + p.stderr[-2000:]
    assert p.returncode == 0, tail
    m = re.search(r"(\d+) passed", p.stdout)
    assert m and int(m.group(1)) >= 30 and "failed" not in p.stdout.splitlines()[-1], tail
