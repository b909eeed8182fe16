"""Helpers of the fmpy tests: instances with a capturing logger, value-reference look-up,
the Fourier tasks with analytic derivatives, and runs that record every output."""
import math
from ctypes import byref
import pathlib

from fmpy.fmi2 import (
    FMU2Model,
    FMU2Slave,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
)
from fmpy.logging import addLoggerProxy

TASKS = [
    "task.paddle.x",
    "task.paddle.y",
    "task.paddle.z",
    "task.paddle.azimuth",
    "task.paddle.elevation",
    "task.pelvis.rotation",
    "task.thorax.rotation",
]


class Slave:
    """An FMU2Slave (or, with model_exchange=True, FMU2Model) instance whose log lines are
    kept in `self.log` as (status, category, message) tuples."""

    def __init__(self, md, unzipdir, name="test", guid=None, logging=True, model_exchange=False):
        self.md = md
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.var = {v.name: v for v in md.modelVariables}
        self.log = []

        def logger(env, instance, status, category, message):
            self.log.append((status, category.decode(), message.decode()))

        # keep references: ctypes callbacks must outlive the instance
        self._logger = fmi2CallbackLoggerTYPE(logger)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._logger
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(0)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(0)
        addLoggerProxy(byref(self.callbacks))
        cls, ident = ((FMU2Model, md.modelExchange.modelIdentifier) if model_exchange
                      else (FMU2Slave, md.coSimulation.modelIdentifier))
        self.fmu = cls(
            guid=guid or md.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=ident,
            instanceName=name,
        )
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging)

    def init(self, start=0.0, stop=None, tolerance=None, before_exit=None):
        self.fmu.setupExperiment(tolerance=tolerance, startTime=start, stopTime=stop)
        self.fmu.enterInitializationMode()
        if before_exit:
            before_exit(self)
        self.fmu.exitInitializationMode()

    def outputs(self):
        """Every output, in model-description order, as floats."""
        vals = []
        for v in self.md.modelVariables:
            if v.causality != "output":
                continue
            if v.type == "Real":
                vals.append(self.fmu.getReal([v.valueReference])[0])
            elif v.type == "Integer":
                vals.append(float(self.fmu.getInteger([v.valueReference])[0]))
            else:
                vals.append(float(self.fmu.getBoolean([v.valueReference])[0]))
        return vals

    def messages(self):
        return "\n".join(m for _, _, m in self.log)

    def free(self):
        self.fmu.freeInstance()


def output_names(md):
    return [v.name for v in md.modelVariables if v.causality == "output"]


def fourier(coefficients, rate, t):
    """Values, first and second derivatives of the seven Fourier tasks (the paper's eq. 2; docs/MODEL.md section 4)."""
    w = 2.0 * math.pi / (120.0 / rate)
    b = w * t
    x, d1, d2 = [], [], []
    for c1, c2, c3, c4, c5 in coefficients:
        cb, sb, c2b, s2b = math.cos(b), math.sin(b), math.cos(2 * b), math.sin(2 * b)
        x.append(c1 + c2 * cb + c3 * sb + c4 * c2b + c5 * s2b)
        d1.append(w * (-c2 * sb + c3 * cb) + 2 * w * (-c4 * s2b + c5 * c2b))
        d2.append(-w * w * (c2 * cb + c3 * sb) - 4 * w * w * (c4 * c2b + c5 * s2b))
    return x, d1, d2


def coefficients(slave):
    """The 7 x 5 Fourier coefficients and the stroke rate read from the FMU."""
    names = [[f"{t}.c{k}" for k in range(1, 6)] for t in TASKS]
    coeffs = [slave.fmu.getReal([slave.vr[n] for n in row]) for row in names]
    rate = slave.fmu.getReal([slave.vr["task.strokeRate"]])[0]
    return coeffs, rate


def run(slave, t0, h, n):
    """n steps of size h from t0, recording every output after each step."""
    rows = []
    for k in range(n):
        slave.fmu.doStep(currentCommunicationPoint=t0 + k * h, communicationStepSize=h)
        rows.append(slave.outputs())
    return rows


def hexrows(rows):
    return [[float(x).hex() for x in r] for r in rows]


HERE = pathlib.Path(__file__).resolve().parent
