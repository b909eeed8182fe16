"""Fixtures of the fmpy tests: the packaged FMU (built once per session with
scripts/build-fmu), its extracted directory and model description; the same for the FMI 3.0
FMU (fmu3_path, unzipdir3, md3), built by the same run."""
import os
import pathlib
import subprocess
import threading

import pytest
from fmpy import extract, read_model_description

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = ROOT / "fmu" / "KayakErgometer.fmu"
FMU3 = ROOT / "fmu" / "KayakErgometer3.fmu"


@pytest.fixture(scope="session")
def fmu_path():
    subprocess.run([str(ROOT / "scripts" / "build-fmu")], check=True, cwd=ROOT)
    assert FMU.is_file()
    return FMU


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("fmu")
    return extract(str(fmu_path), unzipdir=str(d))


@pytest.fixture(scope="session")
def md(fmu_path):
    return read_model_description(str(fmu_path))


@pytest.fixture(scope="session")
def fmu3_path(fmu_path):
    assert FMU3.is_file()
    return FMU3


@pytest.fixture(scope="session")
def unzipdir3(fmu3_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("fmu3")
    return extract(str(fmu3_path), unzipdir=str(d))


@pytest.fixture(scope="session")
def md3(fmu3_path):
    return read_model_description(str(fmu3_path), validate=True)


# Skips are listed with their reasons (scripts/test runs pytest with -rs). With
# KAYAK_ALLOWED_SKIPS set to a file of allowed reasons (one substring a line, '#' comments;
# .ci/run sets it), any other skip fails the session: CI never goes green by skipping.
_skips = []


def pytest_runtest_logreport(report):
    if report.skipped:
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        _skips.append((report.nodeid, reason))


def pytest_sessionfinish(session, exitstatus):
    allowed_file = os.environ.get("KAYAK_ALLOWED_SKIPS")
    if not allowed_file:
        return
    allowed = [line.strip() for line in pathlib.Path(allowed_file).read_text().splitlines()
               if line.strip() and not line.lstrip().startswith("#")]
    bad = [(n, r) for n, r in _skips if not any(a in r for a in allowed)]
    if bad:
        for n, r in bad:
            print(f"\nskip not allowed in CI: {n}: {r}")
        session.exitstatus = 1


# With KAYAK_STACK_KIB set, every test body runs on a new thread with that much stack (the
# fixtures stay on the main thread): tests/python/test_small_stack.py reruns the FMI API
# harness this way, as a host with small threads (musl's 128 KiB) calls the FMU.
@pytest.hookimpl(tryfirst=True)
def pytest_pyfunc_call(pyfuncitem):
    kib = os.environ.get("KAYAK_STACK_KIB")
    if not kib:
        return None
    args = {a: pyfuncitem.funcargs[a] for a in pyfuncitem._fixtureinfo.argnames}
    failure = []

    def body():
        try:
            pyfuncitem.obj(**args)
        except BaseException as e:  # noqa: BLE001 - re-raised on the main thread
            failure.append(e)

    previous = threading.stack_size(int(kib) * 1024)
    try:
        t = threading.Thread(target=body, name=f"stack-{kib}KiB")
        t.start()
    finally:
        threading.stack_size(previous)
    t.join()
    if failure:
        raise failure[0]
    return True
