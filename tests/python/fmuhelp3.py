"""Helpers of the FMI 3.0 fmpy tests: an FMU3Slave instance with a capturing log-message
callback, every output read by type, and runs that record every output."""
from fmpy.fmi3 import FMU3Slave

TYPES = ("Float64", "Int32", "Boolean")


class Slave3:
    """An FMU3Slave instance whose log lines are kept in `self.log` as
    (status, category, message) tuples."""

    def __init__(self, md, unzipdir, name="test3", token=None, logging=True, event_mode=False,
                 early_return=False):
        self.md = md
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.var = {v.name: v for v in md.modelVariables}
        self.log = []
        self.outs = {t: [v.valueReference for v in md.modelVariables
                         if v.causality == "output" and v.type == t] for t in TYPES}
        self.order = [(v.type, v.valueReference) for v in md.modelVariables if v.causality == "output"]

        def log_message(env, status, category, message):
            self.log.append((status, category.decode(), message.decode()))

        self.fmu = FMU3Slave(
            guid=token or md.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate(loggingOn=logging, eventModeUsed=event_mode,
                             earlyReturnAllowed=early_return, logMessage=log_message)

    def init(self, start=0.0, stop=None, tolerance=None, before_exit=None):
        self.fmu.enterInitializationMode(tolerance=tolerance, startTime=start, stopTime=stop)
        if before_exit:
            before_exit(self)
        self.fmu.exitInitializationMode()

    def outputs(self):
        """Every output, in model-description order, as floats (one call per type)."""
        got = {
            "Float64": self.fmu.getFloat64(self.outs["Float64"]),
            "Int32": self.fmu.getInt32(self.outs["Int32"]),
            "Boolean": self.fmu.getBoolean(self.outs["Boolean"]),
        }
        pos = {t: {vr: i for i, vr in enumerate(self.outs[t])} for t in TYPES}
        return [float(got[t][pos[t][vr]]) for t, vr in self.order]

    def messages(self):
        return "\n".join(m for _, _, m in self.log)

    def free(self):
        self.fmu.freeInstance()


def run3(slave, t0, h, n):
    """n steps of size h from t0, recording every output after each step."""
    rows = []
    for k in range(n):
        slave.fmu.doStep(currentCommunicationPoint=t0 + k * h, communicationStepSize=h)
        rows.append(slave.outputs())
    return rows
