"""Every exported FMI function of the packaged FMUs, called on a thread with a small stack
(`--kib`, 128 by default: musl's default thread stack), as tests/python/test_small_stack.py
runs it in a subprocess (so that a crash is a failed test, not a lost session).

The functions and their C signatures are fmpy's (FMU2Slave, FMU2Model, FMU3Slave,
FMU3Model declare every function of the two standards with its argument types), not this
project's. Each one that the binary exports is called

- with a NULL instance and every other argument zero or NULL;
- on a live instance in each state it can reach (instantiated, initialisation, stepping),
  with zero or NULL arguments and then with NULL arrays of three elements;

and the instantiation functions with a wrong GUID or token, NULL arguments, a bad fmuType
and a resource location that does not exist. Then whole sessions run on the same thread:
fmpy's simulate_fmu in Co-Simulation, in Model Exchange with CVode, and the FMI 3.0 FMU.
Prints one JSON object: every call with its status (or returned pointer), the log lines,
and the sessions' final trolley positions.
"""
import argparse
import ctypes
import json
import sys
import threading

from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model, FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.fmi2 import fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE
from fmpy.logging import addLoggerProxy
from fmpy.fmi3 import FMU3Model, FMU3Slave, fmi3IntermediateUpdateCallback, fmi3LogMessageCallback

INSTANTIATE = {"fmi2Instantiate", "fmi3InstantiateCoSimulation",
               "fmi3InstantiateModelExchange", "fmi3InstantiateScheduledExecution"}
FREE = {"fmi2FreeInstance", "fmi3FreeInstance"}
NO_INSTANCE = {"fmi2GetTypesPlatform", "fmi2GetVersion", "fmi3GetVersion"}


def zero(t, n):
    """An argument of ctypes type `t`: NULL for pointers, `n` for sizes and counts, 0 else."""
    if t is None:
        return None
    if isinstance(t, type) and issubclass(t, ctypes._CFuncPtr):
        return t()  # a NULL function pointer
    if isinstance(t, type) and issubclass(t, (ctypes._Pointer, ctypes.c_void_p,
                                              ctypes.c_char_p)):
        return None
    if t in (ctypes.c_double, ctypes.c_float):
        return 0.0
    if t is ctypes.c_bool:
        return False
    if t is ctypes.c_size_t:
        return n
    return 0


def functions(*wrappers):
    """name -> ctypes function with fmpy's argtypes, of every function the binary exports."""
    out = {}
    for w in wrappers:
        for name, f in w._functions.items():
            out.setdefault(name, f)
    return out


def result(f, value):
    if f.restype is None:
        return "void"
    if f.restype is ctypes.c_void_p:
        return "NULL" if not value else "instance"
    if f.restype is ctypes.c_char_p:
        return value.decode() if value else "NULL"
    return int(value)


def sweep(funcs, instance, n, calls, label):
    """Calls every function except the (de)instantiation ones on `instance`."""
    for name, f in sorted(funcs.items()):
        if name in INSTANTIATE or name in FREE or name in NO_INSTANCE:
            continue
        args = [zero(t, n) for t in f.argtypes]
        args[0] = instance
        calls.setdefault(name, []).append((label, result(f, f(*args))))


def fmi2(fmu, unzipdir, calls, log):
    md = read_model_description(fmu)
    cs = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                   modelIdentifier=md.coSimulation.modelIdentifier, instanceName="sweep")
    me = FMU2Model(guid=md.guid, unzipDirectory=unzipdir,
                   modelIdentifier=md.modelExchange.modelIdentifier, instanceName="sweep")
    funcs = functions(cs, me)

    def logger(env, instance, status, category, message):
        log.append(message.decode(errors="replace"))

    cb_logger = fmi2CallbackLoggerTYPE(logger)
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = cb_logger
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(0)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(0)
    addLoggerProxy(ctypes.byref(callbacks))  # formats the message's printf arguments
    inst = funcs["fmi2Instantiate"]
    res = ("file://" + unzipdir + "/resources").encode()
    guid = md.guid.encode()

    def instantiate(label, name=b"sweep", kind=1, g=guid, location=res, cbs=True):
        c = inst(name, kind, g, location, ctypes.byref(callbacks) if cbs else None, 0, 1)
        calls.setdefault("fmi2Instantiate", []).append((label, "instance" if c else "NULL"))
        return c

    for name in NO_INSTANCE & funcs.keys():
        calls[name] = [("no instance", result(funcs[name], funcs[name]()))]
    # a NULL instance everywhere
    for n in (0, 3):
        sweep(funcs, None, n, calls, f"NULL instance, n={n}")
    funcs["fmi2FreeInstance"](None)
    calls["fmi2FreeInstance"] = [("NULL instance", "void")]
    # refused instantiations
    instantiate("wrong GUID", g=b"{00000000-0000-0000-0000-000000000000}")
    instantiate("NULL GUID", g=None)
    instantiate("NULL name", name=None)
    instantiate("NULL callbacks", cbs=False)
    instantiate("fmuType 7", kind=7)
    for kind, label in ((1, "CS"), (0, "ME")):
        c = instantiate(f"{label}, resource location that does not exist",
                        kind=kind, location=b"file:///nonexistent/kayak/resources")
        funcs["fmi2FreeInstance"](c)
        # live instances, swept in each state they reach
        for stage in ("instantiated", "initialisation", "running"):
            for n in (0, 3):
                c = instantiate(f"{label} {stage}", kind=kind)
                if stage != "instantiated":
                    funcs["fmi2SetupExperiment"](c, 0, 0.0, 0.0, 0, 0.0)
                    funcs["fmi2EnterInitializationMode"](c)
                if stage == "running":
                    funcs["fmi2ExitInitializationMode"](c)
                sweep(funcs, c, n, calls, f"{label} {stage}, n={n}")
                funcs["fmi2FreeInstance"](c)
                calls["fmi2FreeInstance"].append((f"{label} {stage}", "void"))
    return funcs


def fmi3(fmu, unzipdir, calls, log):
    md = read_model_description(fmu)
    ident = md.coSimulation.modelIdentifier
    cs = FMU3Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=ident,
                   instanceName="sweep")
    me = FMU3Model(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=ident,
                   instanceName="sweep")
    funcs = functions(cs, me)

    def logger(env, status, category, message):
        log.append(message.decode(errors="replace"))

    cb = fmi3LogMessageCallback(logger)
    res = (unzipdir + "/resources/").encode()
    token = md.guid.encode()
    inst = funcs["fmi3InstantiateCoSimulation"]

    def instantiate(label, name=b"sweep", t=token, location=res, event_mode=False, log_cb=True):
        c = inst(name, t, location, False, True, event_mode, False, None, 0, None,
                 cb if log_cb else fmi3LogMessageCallback(), fmi3IntermediateUpdateCallback())
        calls.setdefault("fmi3InstantiateCoSimulation", []).append(
            (label, "instance" if c else "NULL"))
        return c

    for name in NO_INSTANCE & funcs.keys():
        calls[name] = [("no instance", result(funcs[name], funcs[name]()))]
    for n in (0, 3):
        sweep(funcs, None, n, calls, f"NULL instance, n={n}")
    funcs["fmi3FreeInstance"](None)
    calls["fmi3FreeInstance"] = [("NULL instance", "void")]
    for name in ("fmi3InstantiateModelExchange", "fmi3InstantiateScheduledExecution"):
        f = funcs.get(name)
        if f is not None:
            args = [zero(t, 0) for t in f.argtypes]
            calls[name] = [("any arguments", result(f, f(*args)))]
    instantiate("wrong token", t=b"{00000000-0000-0000-0000-000000000000}")
    instantiate("NULL token", t=None)
    instantiate("NULL name", name=None)
    instantiate("no logger", t=b"{00000000-0000-0000-0000-000000000000}", log_cb=False)
    instantiate("eventModeUsed", event_mode=True)
    c = instantiate("resource path that does not exist", location=b"/nonexistent/kayak/")
    funcs["fmi3FreeInstance"](c)
    for stage in ("instantiated", "initialisation", "running"):
        for n in (0, 3):
            c = instantiate(f"CS {stage}")
            if stage != "instantiated":
                funcs["fmi3EnterInitializationMode"](c, False, 0.0, 0.0, False, 0.0)
            if stage == "running":
                funcs["fmi3ExitInitializationMode"](c)
            sweep(funcs, c, n, calls, f"CS {stage}, n={n}")
            funcs["fmi3FreeInstance"](c)
            calls["fmi3FreeInstance"].append((f"CS {stage}", "void"))
    return funcs


def sessions(fmu2, fmu3, out):
    for label, path, kw in (("FMI 2.0 CS", fmu2, {"fmi_type": "CoSimulation"}),
                            ("FMI 2.0 ME CVode", fmu2, {"fmi_type": "ModelExchange"}),
                            ("FMI 3.0 CS", fmu3, {})):
        r = simulate_fmu(path, stop_time=0.5, output=["trolley.position", "brake.eventCount"],
                         **kw)
        out[label] = [float(r["trolley.position"][-1]), int(r["brake.eventCount"][-1])]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("fmu2")
    ap.add_argument("unzipdir2")
    ap.add_argument("fmu3")
    ap.add_argument("unzipdir3")
    ap.add_argument("--kib", type=int, default=128)
    ap.add_argument("--sessions-only", action="store_true")
    a = ap.parse_args()
    report = {"fmi2": {}, "fmi3": {}, "log2": [], "log3": [], "sessions": {},
              "exported2": [], "exported3": []}
    failure = []

    def body():
        try:
            if not a.sessions_only:
                f2 = fmi2(a.fmu2, a.unzipdir2, report["fmi2"], report["log2"])
                f3 = fmi3(a.fmu3, a.unzipdir3, report["fmi3"], report["log3"])
                report["exported2"] = sorted(f2)
                report["exported3"] = sorted(f3)
            sessions(a.fmu2, a.fmu3, report["sessions"])
        except BaseException as e:  # noqa: BLE001 - reported to the test
            failure.append(repr(e))

    if a.kib:
        threading.stack_size(a.kib * 1024)
    t = threading.Thread(target=body)
    t.start()
    t.join()
    report["failure"] = failure
    json.dump(report, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
