"""Misuse of the packaged FMU gives the documented status and a log line, never a crash:
wrong call order, NULL pointers (ctypes on the raw shared library), unknown value
references, NaN inputs, a wrong GUID, refused parameters, a step past the stop time."""
import ctypes
import math
import os

import pytest
from fmpy.fmi2 import fmi2Error, fmi2OK
from fmpy.fmi1 import FMICallException

from fmuhelp import Slave

H = 1e-3


def status_of(call):
    with pytest.raises(FMICallException) as e:
        call()
    return e.value.status


def test_wrong_call_order(md, unzipdir):
    s = Slave(md, unzipdir)
    assert status_of(lambda: s.fmu.doStep(0.0, H)) == fmi2Error
    assert "fmi2DoStep: not allowed in state Instantiated" in s.messages()
    assert status_of(lambda: s.fmu.exitInitializationMode()) == fmi2Error
    s.init()
    assert status_of(lambda: s.fmu.setupExperiment(startTime=0.0)) == fmi2Error
    assert "fmi2SetupExperiment: not allowed in state StepComplete" in s.messages()
    s.fmu.doStep(0.0, H)
    s.fmu.terminate()
    assert status_of(lambda: s.fmu.doStep(H, H)) == fmi2Error
    assert "not allowed in state Terminated" in s.messages()
    s.free()


def test_unknown_value_references_and_nan_inputs(md, unzipdir):
    s = Slave(md, unzipdir)
    s.init()
    assert status_of(lambda: s.fmu.getReal([4242424])) == fmi2Error
    assert "unknown value reference 4242424" in s.messages()
    x = s.vr["task.paddle.x"]
    before = s.fmu.getReal([x])[0]
    assert status_of(lambda: s.fmu.setReal([x], [math.nan])) == fmi2Error
    assert "task.paddle.x = NaN refused" in s.messages()
    assert s.fmu.getReal([x])[0] == before
    assert status_of(lambda: s.fmu.setRealInputDerivatives([x], [1], [math.nan])) == fmi2Error
    assert status_of(lambda: s.fmu.setReal([s.vr["athlete.mass"]], [70.0])) == fmi2Error
    assert "athlete.mass is a fixed parameter" in s.messages()
    assert status_of(lambda: s.fmu.setReal([s.vr["task.strokeRate"]], [-5.0])) == fmi2Error
    assert "invalid parameter task.strokeRate" in s.messages()
    s.fmu.doStep(0.0, H)  # still working
    s.free()


def test_a_step_past_the_stop_time_is_refused(md, unzipdir):
    s = Slave(md, unzipdir)
    s.init(stop=0.002)
    s.fmu.doStep(0.0, H)
    assert status_of(lambda: s.fmu.doStep(H, 0.01)) == fmi2Error
    assert "passes the stop time" in s.messages()
    s.fmu.doStep(H, H)
    s.free()


def test_output_derivatives(md, unzipdir):
    s = Slave(md, unzipdir)
    s.init()
    s.fmu.doStep(0.0, H)
    v = s.vr
    d = s.fmu.getRealOutputDerivatives([v["trolley.position"], v["brake.shaft.angle"]], [1, 1])
    assert d == s.fmu.getReal([v["trolley.velocity"], v["brake.shaft.speed"]])
    assert status_of(lambda: s.fmu.getRealOutputDerivatives([v["force.bungee"]], [1])) == fmi2Error
    assert status_of(lambda: s.fmu.getRealOutputDerivatives([v["trolley.position"]], [2])) == fmi2Error
    s.free()


def test_a_wrong_guid_gives_no_instance_and_a_log_line(md, unzipdir):
    with pytest.raises(Exception, match="Failed to instantiate"):
        Slave(md, unzipdir, guid="{12345678-0000-0000-0000-000000000000}")


def test_null_pointers_on_the_raw_library(md, unzipdir):
    lib = ctypes.CDLL(os.path.join(unzipdir, "binaries", "linux64", "KayakErgometer.so"))
    vp, sz, dbl = ctypes.c_void_p, ctypes.c_size_t, ctypes.c_double
    lib.fmi2Instantiate.restype = vp
    lib.fmi2Instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p, vp, ctypes.c_int, ctypes.c_int]
    lib.fmi2GetReal.argtypes = [vp, vp, sz, vp]
    lib.fmi2SetReal.argtypes = [vp, vp, sz, vp]
    lib.fmi2DoStep.argtypes = [vp, dbl, dbl, ctypes.c_int]
    lib.fmi2FreeInstance.argtypes = [vp]
    lib.fmi2FreeInstance.restype = None
    lib.fmi2GetFMUstate.argtypes = [vp, vp]
    lib.fmi2SetFMUstate.argtypes = [vp, vp]
    lib.fmi2DeSerializeFMUstate.argtypes = [vp, vp, sz, vp]
    lib.fmi2GetRealStatus.argtypes = [vp, ctypes.c_int, vp]
    lib.fmi2SetDebugLogging.argtypes = [vp, ctypes.c_int, sz, vp]
    # NULL everything
    assert lib.fmi2Instantiate(None, 1, None, None, None, 0, 0) is None
    assert lib.fmi2Instantiate(b"x", 1, md.guid.encode(), None, None, 0, 0) is None
    lib.fmi2FreeInstance(None)
    assert lib.fmi2GetReal(None, None, 1, None) == fmi2Error
    assert lib.fmi2DoStep(None, 0.0, H, 0) == fmi2Error
    assert lib.fmi2GetFMUstate(None, None) == fmi2Error
    assert lib.fmi2SetDebugLogging(None, 1, 0, None) == fmi2Error
    # a live instance (through fmpy), then NULL arrays and output pointers
    s = Slave(md, unzipdir)
    s.init()
    c = s.fmu.component
    assert lib.fmi2GetReal(c, None, 1, None) == fmi2Error
    assert "the argument vr is NULL" in s.messages()
    assert lib.fmi2GetReal(c, None, 0, None) == fmi2OK
    assert lib.fmi2SetReal(c, None, 3, None) == fmi2Error
    assert lib.fmi2GetFMUstate(c, None) == fmi2Error
    assert lib.fmi2SetFMUstate(c, None) == fmi2Error
    assert lib.fmi2DeSerializeFMUstate(c, None, 8, None) == fmi2Error
    assert lib.fmi2GetRealStatus(c, 2, None) == fmi2Error
    assert lib.fmi2SetDebugLogging(c, 1, 2, None) == fmi2Error
    s.fmu.doStep(0.0, H)
    s.free()


def test_debug_logging_off_still_reports_errors(md, unzipdir):
    s = Slave(md, unzipdir, logging=False)
    s.init()
    s.log.clear()
    assert status_of(lambda: s.fmu.getReal([4242424])) == fmi2Error
    assert [c for _, c, _ in s.log] == ["logStatusError"]
    s.free()


def test_model_exchange_misuse(md, unzipdir):
    """Model Exchange: calls in the wrong state, functions of the other interface, wrong
    sizes nx / nz, NULL arrays (ctypes on the raw library), unknown value references and
    non-finite values give fmi2Error with a log line; the instance keeps working."""
    from ctypes import c_double
    s = Slave(md, unzipdir, model_exchange=True)
    f = s.fmu
    x = (c_double * 4)()
    z = (c_double * 3)()
    assert status_of(lambda: f.getDerivatives(x, 4)) == fmi2Error
    assert "fmi2GetDerivatives: not allowed in state Instantiated" in s.messages()
    assert status_of(lambda: f.setTime(0.1)) == fmi2Error
    assert status_of(lambda: f.newDiscreteStates()) == fmi2Error
    f.getNominalsOfContinuousStates(x, 4)
    assert list(x) == [0.1, 1.0, 100.0, 10.0]
    f.setupExperiment(startTime=0.0)
    f.enterInitializationMode()
    f.exitInitializationMode()
    # Event Mode after initialisation
    assert status_of(lambda: f.setContinuousStates(x, 4)) == fmi2Error
    assert "fmi2SetContinuousStates: not allowed in state EventMode" in s.messages()
    assert status_of(lambda: f.completedIntegratorStep()) == fmi2Error
    f.newDiscreteStates()
    f.enterContinuousTimeMode()
    assert status_of(lambda: f.newDiscreteStates()) == fmi2Error
    assert "not allowed in state ContinuousTimeMode" in s.messages()
    lib = f.dll
    lib.fmi2DoStep.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
    assert lib.fmi2DoStep(f.component, 0.0, H, 1) == fmi2Error
    assert "a Co-Simulation function, but the instance was instantiated for Model Exchange" \
        in s.messages()
    # wrong sizes
    assert status_of(lambda: f.getDerivatives(x, 3)) == fmi2Error
    assert "nx = 3, but the model has 4" in s.messages()
    assert status_of(lambda: f.getEventIndicators(z, 2)) == fmi2Error
    assert "ni = 2, but the model has 3" in s.messages()
    assert status_of(lambda: f.setContinuousStates(x, 5)) == fmi2Error
    # NULL arrays and pointers
    vp, sz = ctypes.c_void_p, ctypes.c_size_t
    for name in ["fmi2GetDerivatives", "fmi2GetEventIndicators", "fmi2GetContinuousStates",
                 "fmi2SetContinuousStates", "fmi2GetNominalsOfContinuousStates"]:
        fn = getattr(lib, name)
        fn.argtypes = [vp, vp, sz]
        assert fn(f.component, None, 4 if name != "fmi2GetEventIndicators" else 3) == fmi2Error
        assert "is NULL" in s.log[-1][2], (name, s.log[-1])
    lib.fmi2CompletedIntegratorStep.argtypes = [vp, ctypes.c_int, vp, vp]
    assert lib.fmi2CompletedIntegratorStep(f.component, 1, None, None) == fmi2Error
    assert "enterEventMode is NULL" in s.messages()
    # unknown value reference, non-finite states and time
    assert status_of(lambda: f.getReal([4242424])) == fmi2Error
    assert "unknown value reference 4242424" in s.messages()
    f.getContinuousStates(x, 4)
    good = list(x)
    x[2] = math.inf
    assert status_of(lambda: f.setContinuousStates(x, 4)) == fmi2Error
    assert "x[2] = inf refused: not finite" in s.messages()
    assert status_of(lambda: f.setTime(math.nan)) == fmi2Error
    # still working, nothing changed
    f.getContinuousStates(x, 4)
    assert list(x) == good
    f.getDerivatives(x, 4)
    f.getEventIndicators(z, 3)
    f.completedIntegratorStep()
    f.terminate()
    s.free()


def test_co_simulation_refuses_model_exchange_calls(md, unzipdir):
    from ctypes import c_double
    s = Slave(md, unzipdir)
    s.init()
    lib = s.fmu.dll
    lib.fmi2GetDerivatives.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t]
    x = (c_double * 4)()
    assert lib.fmi2GetDerivatives(s.fmu.component, x, 4) == fmi2Error
    assert "a Model Exchange function, but the instance was instantiated for Co-Simulation" \
        in s.messages()
    s.fmu.doStep(0.0, H)
    s.free()
