"""The event machinery through fmpy, independently of the Rust tests of the same rules
(tests/integration/model_exchange.rs, fmi2_me.rs, fmi3_api.rs):

- Model Exchange: each event indicator's sign convention (docs/MODEL.md sections 7 and 11)
  from the outputs, the restart away from zero after every event (an indicator that is not
  armed is reported one band, 10⁻⁶ of its scale, below its value), and the arming rule (an
  indicator arms once a value below the band is seen on the trajectory, never otherwise);
- FMI 3.0's time bookkeeping: `time` (value reference 0) and lastSuccessfulTime through
  steps, refusals, FMU states and reset.
"""
import ctypes

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Model

from fmuhelp import Slave
from fmuhelp3 import Slave3

BAND = 1e-6  # the arming band, as a fraction of the indicator's scale (docs/MODEL.md section 11)
NX, NZ = 4, 3


def speed_indicators(mode, r, l, w):
    """(g, b) of each speed indicator of `mode`, None for the clutch indicator and the
    stopped mode's constant one."""
    b = BAND * (1.0 + abs(r) + abs(l) + abs(w))
    return {0: [(r - w, b), (l - w, b), (-w, b)],
            1: [None, (-r, b), (l - r, b)],
            2: [None, (-l, b), (r - l, b)],
            3: [(r, b), (l, b), None]}[mode]


def test_model_exchange_indicators_keep_their_signs_restart_below_zero_and_arm_by_the_rule(
        md, unzipdir):
    s = Slave(md, unzipdir, model_exchange=True)
    fmu = s.fmu
    assert isinstance(fmu, FMU2Model)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    x = (ctypes.c_double * NX)()
    dx = (ctypes.c_double * NX)()
    z = (ctypes.c_double * NZ)()
    vrs = [s.vr[n] for n in ("brake.pulleyRight.speed", "brake.pulleyLeft.speed",
                             "brake.shaft.speed")]
    vmode = s.vr["brake.mode"]

    def indicators():
        fmu.getEventIndicators(z, NZ)
        return list(z)

    def at(t, xs):
        fmu.setTime(t)
        for k in range(NX):
            x[k] = xs[k]
        fmu.setContinuousStates(x, NX)

    def step(t, x0, h):
        """One explicit midpoint step from (t, x0) by h; leaves the FMU at t + h."""
        at(t, x0)
        fmu.getDerivatives(dx, NX)
        xm = [x0[k] + 0.5 * h * dx[k] for k in range(NX)]
        at(t + 0.5 * h, xm)
        fmu.getDerivatives(dx, NX)
        at(t + h, [x0[k] + h * dx[k] for k in range(NX)])

    armed = [None] * NZ
    counts = {"events": 0, "armings": 0, "points": 0}

    def observe(t, after_event):
        zs = indicators()
        mode = fmu.getInteger([vmode])[0]
        r, l, w = fmu.getReal(vrs)
        fmu.getContinuousStates(x, NX)
        if mode == 0:
            assert w == x[3], "free: the output shaft speed is the state"
        tol = 1e-9 * (1.0 + abs(r) + abs(l) + abs(w))
        for k, want in enumerate(speed_indicators(mode, r, l, w)):
            if want is None:
                if mode == 3:
                    assert zs[k] <= -1.0 + 1e-12
                else:
                    assert zs[k] < 0.0, f"t = {t}: the clutch indicator {zs}"
                armed[k] = None
                continue
            g, b = want
            if abs(zs[k] - g) <= tol:
                is_armed = True
            elif abs(zs[k] - (g - b)) <= tol:
                is_armed = False
            else:
                pytest.fail(f"t = {t}, mode {mode}: z{k} = {zs[k]} is neither g = {g} nor g - b")
            if after_event:
                assert zs[k] <= -0.5 * b, f"t = {t}: z{k} = {zs[k]} right after the event"
            elif g < -b - tol:
                assert is_armed, f"t = {t}: z{k} below the band (g = {g}) and not armed"
                counts["armings"] += armed[k] is False
            elif armed[k] is not None:
                assert not (armed[k] and not is_armed), f"t = {t}: z{k} disarmed"
                assert not (not armed[k] and is_armed), f"t = {t}: z{k} armed at g = {g}"
            armed[k] = is_armed

    observe(0.0, True)
    t, h, t_end = 0.0, 2e-4, 1.5
    z0 = indicators()
    while t < t_end - 1e-12:
        fmu.getContinuousStates(x, NX)
        x0 = list(x)
        step(t, x0, h)
        z1 = indicators()
        crossed = any((a < 0) != (b < 0) for a, b in zip(z0, z1))
        t1 = t + h
        if crossed:
            lo, hi = 0.0, h
            while hi - lo > 1e-10:
                mid = 0.5 * (lo + hi)
                step(t, x0, mid)
                if any((a < 0) != (b < 0) for a, b in zip(z0, indicators())):
                    hi = mid
                else:
                    lo = mid
            step(t, x0, hi)
            t1 = t + hi
        fmu.completedIntegratorStep()
        t = t1
        if crossed:
            fmu.enterEventMode()
            info = fmu.newDiscreteStates()
            counts["events"] += info[3]  # valuesOfContinuousStatesChanged
            fmu.enterContinuousTimeMode()
            observe(t, True)
            fmu.enterEventMode()
            assert not fmu.newDiscreteStates()[3], f"t = {t}: a second update switched again"
            fmu.enterContinuousTimeMode()
        else:
            observe(t, False)
        counts["points"] += 1
        z0 = indicators()
    print(counts)
    assert counts["events"] >= 4 and counts["armings"] >= 1, counts
    s.free()


def test_fmi3_time_is_kept_exactly_through_steps_refusals_states_and_reset(md3, unzipdir3):
    s = Slave3(md3, unzipdir3)
    fmu = s.fmu

    def now():
        return fmu.getFloat64([0])[0]

    s.init(start=2.5)
    assert now() == 2.5
    t = 2.5
    for h in (1e-3, 3.7e-3, 5e-4, 1e-2, 2e-3, 1e-3 / 3):
        _, _, early, last = fmu.doStep(t, h)
        assert not early and last == t + h  # exactly, as a float
        t += h
        assert now() == t

    def refused(frm, h, why):
        with pytest.raises(FMICallException):
            fmu.doStep(frm, h)
        assert now() == t, why
        assert why in s.messages()

    refused(t + 1e-3, 1e-3, "does not match the FMU time")
    refused(t, -1e-3, "must be finite and > 0")
    refused(t, 1e15, "is refused: one step covers at most")
    saved = fmu.getFMUState()
    t_saved = t
    assert fmu.doStep(t, 0.05)[3] == t_saved + 0.05
    fmu.setFMUState(saved)
    assert now() == t_saved
    refused(t_saved + 0.05, 1e-3, "does not match the FMU time")
    assert fmu.doStep(t_saved, 1e-3)[3] == t_saved + 1e-3
    fmu.freeFMUState(saved)
    fmu.reset()
    s.init(start=0.0, stop=1.0)
    assert now() == 0.0
    assert fmu.doStep(0.0, 0.25)[3] == 0.25
    assert now() == 0.25
    s.free()
