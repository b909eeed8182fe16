"""Fixtures of the fmpy tests: the packaged FMU (built once per session with
scripts/build-fmu), its extracted directory and model description."""
import pathlib
import subprocess

import pytest
from fmpy import extract, read_model_description

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU = ROOT / "fmu" / "KayakErgometer.fmu"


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
