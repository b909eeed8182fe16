"""Misuse of the packaged FMI 3.0 FMU gives fmi3Error and a log line, never a crash: calls in
the wrong state, NULL arrays and out-pointers and wrong nValues (ctypes on the raw shared
library), unknown value references, wrong types, a wrong instantiation token (also the FMI 2.0
GUID), eventModeUsed, functions of capabilities the FMU does not declare."""
import ctypes
import math
import os

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import fmi3Error, fmi3OK, fmi3LogMessageCallback

from fmuhelp3 import Slave3

H = 1e-3


def status_of(call):
    with pytest.raises(FMICallException) as e:
        call()
    return e.value.status


def test_calls_in_the_wrong_state(md3, unzipdir3):
    s = Slave3(md3, unzipdir3)
    assert status_of(lambda: s.fmu.doStep(0.0, H)) == fmi3Error
    assert "fmi3DoStep: not allowed in state Instantiated" in s.messages()
    assert status_of(lambda: s.fmu.exitInitializationMode()) == fmi3Error
    assert status_of(lambda: s.fmu.getFloat64([s.vr["trolley.position"]])) == fmi3Error
    assert "fmi3GetFloat64: not allowed in state Instantiated" in s.messages()
    s.init()
    assert status_of(lambda: s.fmu.enterInitializationMode()) == fmi3Error
    assert "fmi3EnterInitializationMode: not allowed in state StepMode" in s.messages()
    assert status_of(lambda: s.fmu.enterStepMode()) == fmi3Error
    assert status_of(lambda: s.fmu.enterEventMode()) == fmi3Error
    assert "fmi3EnterEventMode: not supported by this FMU" in s.messages()
    s.fmu.doStep(0.0, H)
    s.fmu.terminate()
    assert status_of(lambda: s.fmu.doStep(H, H)) == fmi3Error
    assert "fmi3DoStep: not allowed in state Terminated" in s.messages()
    assert "fmi2" not in s.messages()
    s.free()


def test_unknown_references_wrong_types_and_nan(md3, unzipdir3):
    s = Slave3(md3, unzipdir3)
    s.init()
    x = s.vr["trolley.position"]
    assert status_of(lambda: s.fmu.getFloat64([4242424])) == fmi3Error
    assert "fmi3GetFloat64: unknown value reference 4242424 for type Float64" in s.messages()
    assert status_of(lambda: s.fmu.getInt32([x])) == fmi3Error
    assert "(trolley.position) is of type Float64, not Int32" in s.messages()
    assert status_of(lambda: s.fmu.getBoolean([x])) == fmi3Error
    assert status_of(lambda: s.fmu.getFloat32([x])) == fmi3Error
    assert "(trolley.position) is of type Float64, not Float32" in s.messages()
    assert status_of(lambda: s.fmu.getUInt16([s.vr["brake.eventCount"]])) == fmi3Error
    assert "(brake.eventCount) is of type Int32, not UInt16" in s.messages()
    assert status_of(lambda: s.fmu.setFloat64([0], [1.0])) == fmi3Error
    assert "time (value reference 0) is the independent variable" in s.messages()
    t = s.vr["task.paddle.x"]
    before = s.fmu.getFloat64([t])[0]
    assert status_of(lambda: s.fmu.setFloat64([t], [math.nan])) == fmi3Error
    assert "task.paddle.x = NaN refused" in s.messages()
    assert s.fmu.getFloat64([t])[0] == before
    assert status_of(lambda: s.fmu.setFloat64([s.vr["athlete.mass"]], [70.0])) == fmi3Error
    assert "athlete.mass is a fixed parameter" in s.messages()
    assert status_of(lambda: s.fmu.setFloat64([s.vr["task.strokeRate"]], [-5.0])) == fmi3Error
    assert "invalid parameter task.strokeRate" in s.messages()
    # time reads as the FMU's time
    s.fmu.doStep(0.0, H)
    assert s.fmu.getFloat64([0]) == [H]
    assert "fmi2" not in s.messages()
    s.free()


def test_a_wrong_token_the_fmi2_guid_and_event_mode_give_no_instance(md, md3, unzipdir3):
    with pytest.raises(Exception, match="Failed to instantiate"):
        Slave3(md3, unzipdir3, token="{12345678-0000-0000-0000-000000000000}")
    with pytest.raises(Exception, match="Failed to instantiate"):
        Slave3(md3, unzipdir3, token=md.guid)
    with pytest.raises(Exception, match="Failed to instantiate"):
        Slave3(md3, unzipdir3, event_mode=True)


def _lib(unzipdir3):
    lib = ctypes.CDLL(os.path.join(unzipdir3, "binaries", "x86_64-linux", "KayakErgometer.so"))
    vp, sz, dbl, b = ctypes.c_void_p, ctypes.c_size_t, ctypes.c_double, ctypes.c_bool
    lib.fmi3InstantiateCoSimulation.restype = vp
    lib.fmi3InstantiateCoSimulation.argtypes = [
        ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p, b, b, b, b, vp, sz, vp,
        fmi3LogMessageCallback, vp]
    lib.fmi3InstantiateModelExchange.restype = vp
    lib.fmi3InstantiateModelExchange.argtypes = [
        ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p, b, b, vp, fmi3LogMessageCallback]
    for f in ("fmi3GetFloat64", "fmi3SetFloat64", "fmi3GetInt32", "fmi3GetBoolean",
              "fmi3GetString", "fmi3SetString"):
        getattr(lib, f).argtypes = [vp, vp, sz, vp, sz]
    lib.fmi3DoStep.argtypes = [vp, dbl, dbl, b, vp, vp, vp, vp]
    lib.fmi3FreeInstance.argtypes = [vp]
    lib.fmi3FreeInstance.restype = None
    lib.fmi3GetFMUState.argtypes = [vp, vp]
    lib.fmi3SetFMUState.argtypes = [vp, vp]
    lib.fmi3DeserializeFMUState.argtypes = [vp, vp, sz, vp]
    lib.fmi3SerializedFMUStateSize.argtypes = [vp, vp, vp]
    lib.fmi3SetDebugLogging.argtypes = [vp, b, sz, vp]
    lib.fmi3EnterInitializationMode.argtypes = [vp, b, dbl, dbl, b, dbl]
    lib.fmi3GetVersion.restype = ctypes.c_char_p
    return lib


def test_null_pointers_and_wrong_counts_on_the_raw_library(md3, unzipdir3):
    lib = _lib(unzipdir3)
    assert lib.fmi3GetVersion() == b"3.0"
    log = []
    cb = fmi3LogMessageCallback(lambda env, st, cat, msg: log.append(msg.decode()))
    token = md3.guid.encode()
    # NULL everything: no instance, no crash
    assert lib.fmi3InstantiateCoSimulation(None, None, None, 0, 0, 0, 0, None, 0, None,
                                           fmi3LogMessageCallback(), None) is None
    assert lib.fmi3InstantiateCoSimulation(b"x", None, None, 0, 0, 0, 0, None, 0, None, cb, None) is None
    assert "instantiationToken is NULL" in "\n".join(log)
    assert lib.fmi3InstantiateModelExchange(b"x", token, None, 0, 0, None, cb) is None
    assert "provides Co-Simulation only" in log[-1]
    lib.fmi3FreeInstance(None)
    assert lib.fmi3GetFloat64(None, None, 1, None, 1) == fmi3Error
    assert lib.fmi3DoStep(None, 0.0, H, 1, None, None, None, None) == fmi3Error
    assert lib.fmi3GetFMUState(None, None) == fmi3Error
    assert lib.fmi3SetDebugLogging(None, 1, 0, None) == fmi3Error
    # a live instance made here: NULL arrays, out-pointers and wrong nValues
    res = (os.path.join(unzipdir3, "resources") + os.sep).encode()
    c = lib.fmi3InstantiateCoSimulation(b"raw", token, res, 0, 1, 0, 0, None, 0, None, cb, None)
    assert c
    assert lib.fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0) == fmi3OK
    x = (ctypes.c_uint * 1)(md3.modelVariables[1].valueReference)
    out = (ctypes.c_double * 2)()
    log.clear()
    assert lib.fmi3GetFloat64(c, None, 1, out, 1) == fmi3Error
    assert "fmi3GetFloat64: the argument valueReferences is NULL" in log[-1]
    assert lib.fmi3GetFloat64(c, x, 1, None, 1) == fmi3Error
    assert "the argument values is NULL" in log[-1]
    assert lib.fmi3GetFloat64(c, x, 1, out, 2) == fmi3Error
    assert "nValues = 2 does not match nValueReferences = 1" in log[-1]
    assert lib.fmi3GetFloat64(c, None, 0, None, 0) == fmi3OK
    assert lib.fmi3SetFloat64(c, x, 1, None, 1) == fmi3Error
    assert lib.fmi3GetInt32(c, None, 3, None, 3) == fmi3Error
    assert lib.fmi3GetBoolean(c, x, 1, None, 1) == fmi3Error
    assert lib.fmi3SetString(c, x, 1, None, 1) == fmi3Error
    assert lib.fmi3GetFMUState(c, None) == fmi3Error
    assert lib.fmi3SetFMUState(c, None) == fmi3Error
    assert lib.fmi3SerializedFMUStateSize(c, None, None) == fmi3Error
    assert lib.fmi3DeserializeFMUState(c, None, 8, None) == fmi3Error
    assert lib.fmi3SetDebugLogging(c, 1, 2, None) == fmi3Error
    lib.fmi3ExitInitializationMode.argtypes = [ctypes.c_void_p]
    assert lib.fmi3ExitInitializationMode(c) == fmi3OK
    flag, last = ctypes.c_bool(True), ctypes.c_double()
    assert lib.fmi3DoStep(c, 0.0, H, 1, None, ctypes.byref(flag), ctypes.byref(flag), ctypes.byref(last)) == fmi3Error
    assert "the argument eventHandlingNeeded is NULL" in log[-1]
    e, t, r = ctypes.c_bool(True), ctypes.c_bool(True), ctypes.c_bool(True)
    assert lib.fmi3DoStep(c, 0.0, H, 1, ctypes.byref(e), ctypes.byref(t), ctypes.byref(r), ctypes.byref(last)) == fmi3OK
    assert (e.value, t.value, r.value, last.value) == (False, False, False, H)
    assert all("fmi2" not in m for m in log)
    lib.fmi3FreeInstance(c)


def test_debug_logging_off_still_reports_errors(md3, unzipdir3):
    s = Slave3(md3, unzipdir3, logging=False)
    s.init()
    s.log.clear()
    s.fmu.doStep(0.0, H)
    assert s.log == []
    assert status_of(lambda: s.fmu.getFloat64([4242424])) == fmi3Error
    assert [c for _, c, _ in s.log] == ["logStatusError"]
    s.free()
