"""The packaged FMU is valid (fmpy.validate_fmu), contains what docs/MODEL.md section 11 lists, and its
modelDescription.xml is the checked-in one."""
import zipfile

from fmpy.validation import validate_fmu

from conftest import ROOT


def test_validate_fmu_reports_no_problem(fmu_path):
    assert validate_fmu(str(fmu_path)) == []


def test_the_archive_contents(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = set(z.namelist())
        assert {
            "modelDescription.xml",
            "binaries/linux64/KayakErgometer.so",
            "resources/parameters.json",
            "documentation/index.html",
            "model.png",
        } <= names
        xml = z.read("modelDescription.xml").decode()
        assert xml == (ROOT / "modelDescription" / "modelDescription.xml").read_text()
        assert z.read("model.png")[:8] == b"\x89PNG\r\n\x1a\n"
        html = z.read("documentation/index.html").decode()
        assert "task.paddle.azimuth" in html and "joint.wristFlexionLeft.torque" in html


def test_capabilities_and_experiment(md):
    cs = md.coSimulation
    assert cs.modelIdentifier == "KayakErgometer"
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canInterpolateInputs
    assert cs.maxOutputDerivativeOrder == 1
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert cs.canNotUseMemoryManagementFunctions
    assert not cs.providesDirectionalDerivative
    assert not cs.needsExecutionTool
    assert not cs.canBeInstantiatedOnlyOncePerProcess
    e = md.defaultExperiment
    assert [float(x) for x in (e.startTime, e.stopTime, e.stepSize, e.tolerance)] == [0.0, 10.0, 0.001, 1e-6]
    assert {"logEvents", "logStatusWarning", "logStatusError", "logAll"} <= {c.name for c in md.logCategories}
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    assert inputs == [
        "task.paddle.x", "task.paddle.y", "task.paddle.z", "task.paddle.azimuth",
        "task.paddle.elevation", "task.pelvis.rotation", "task.thorax.rotation",
    ]


def test_the_fmu_carries_the_license(fmu_path):
    license = (ROOT / "LICENSE").read_text()
    assert license.startswith("MIT License") and "KayakErgometer developers" in license
    with zipfile.ZipFile(fmu_path) as z:
        assert z.read("documentation/licenses/LICENSE.txt").decode() == license


def test_the_schematic_paddle_touches_both_hands():
    import importlib.util

    spec = importlib.util.spec_from_file_location("make_model_png",
                                                  ROOT / "fmu" / "make_model_png.py")
    m = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(m)
    p = m.paddler()
    for grip in ("hand", "grip_far"):
        assert m.distance_to_shaft(p[grip], p) < 1e-9, grip
    # the near arm ends at its grip, and the far arm at the other one
    assert p["hand"] != p["grip_far"]
