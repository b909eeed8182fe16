"""The cost of one communication step is bounded (README, "Bounded steps"):

- a step longer than 250 000 kinematic nodes (500 s at the default solver.kinematicsStep) is
  refused before any work, with Error and a log line; the instance stays at its time and goes
  on (a master that passes nanoseconds as seconds gets an answer, not a hang);
- a step whose integrator steps pass 10⁶ ends early at a kinematic node: FMI 2.0 returns
  fmi2Discard with fmi2LastSuccessfulTime there; FMI 3.0 returns earlyReturn with
  lastSuccessfulTime when the importer allowed early returns, fmi3Discard otherwise.
"""
import threading

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Discard, fmi2DoStepStatus, fmi2Error, fmi2LastSuccessfulTime

from fmuhelp import Slave
from fmuhelp3 import Slave3

# a generous limit that only catches a hang (a refused step returns in microseconds; an
# ended-early one after its 10⁶ integrator steps, a few seconds)
HANG = 300.0
# the integrator's internal step at most 1 µs: 2 000 steps per 2 ms node, so the bound of 10⁶
# integrator steps is reached after 500 nodes, at t = 1 s
TINY_MAX_STEP = 1e-6
EARLY_END = 1.0


def returns(call):
    """Runs `call` on a daemon thread; its result, or the exception it raised. Fails if it
    has not returned after HANG seconds."""
    out = {}

    def body():
        try:
            out["value"] = call()
        except Exception as e:  # noqa: BLE001
            out["error"] = e

    t = threading.Thread(target=body, daemon=True)
    t.start()
    t.join(HANG)
    assert not t.is_alive(), f"the call did not return within {HANG} s"
    if "error" in out:
        raise out["error"]
    return out.get("value")


def status_of(call):
    with pytest.raises(FMICallException) as e:
        returns(call)
    return e.value.status


@pytest.mark.parametrize("h, written", [(1e15, "1000000000000000"), (1e9, "1000000000"),
                                        (500.002, "500.002")])
def test_fmi2_a_step_beyond_the_bound_is_refused_and_the_instance_goes_on(md, unzipdir, h,
                                                                          written):
    s = Slave(md, unzipdir)
    s.init()
    x = s.vr["trolley.position"]
    before = s.fmu.getReal([x])[0]
    assert status_of(lambda: s.fmu.doStep(0.0, h)) == fmi2Error
    text = s.messages()
    assert f"fmi2DoStep: communicationStepSize {written} s is refused" in text, text
    assert "at most 500 s" in text and "250000 kinematic nodes" in text
    assert s.fmu.getReal([x])[0] == before
    assert s.fmu.getRealStatus(fmi2LastSuccessfulTime) == 0.0
    s.fmu.doStep(0.0, 1e-3)  # still working, from where it was
    assert s.fmu.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(1e-3, abs=1e-15)
    s.fmu.terminate()
    s.free()


def test_fmi3_a_step_beyond_the_bound_is_refused_and_the_instance_goes_on(md3, unzipdir3):
    s = Slave3(md3, unzipdir3)
    s.init()
    assert status_of(lambda: s.fmu.doStep(0.0, 1e15)) == fmi2Error  # fmi3Error is 3 too
    assert "fmi3DoStep: communicationStepSize 1000000000000000 s is refused" in s.messages()
    _, _, early, last = s.fmu.doStep(0.0, 1e-3)
    assert not early and last == pytest.approx(1e-3, abs=1e-15)
    s.fmu.terminate()
    s.free()


def tiny_internal_steps(slave, set_real):
    set_real([slave.vr["solver.maxStep"]], [TINY_MAX_STEP])


def test_fmi2_a_step_past_the_work_bound_ends_early_with_discard(md, unzipdir):
    s = Slave(md, unzipdir)
    tiny_internal_steps(s, s.fmu.setReal)
    s.init()
    assert status_of(lambda: s.fmu.doStep(0.0, 4.0)) == fmi2Discard
    last = s.fmu.getRealStatus(fmi2LastSuccessfulTime)
    assert last == pytest.approx(EARLY_END, rel=0.05) and last < 4.0
    assert s.fmu.getStatus(fmi2DoStepStatus) == fmi2Discard
    assert "before 4 s: its integrator steps reached the bound of 1000000" in s.messages()
    assert "Discard: the last successful time is" in s.messages()
    # doStep is not allowed after Discard
    assert status_of(lambda: s.fmu.doStep(last, 1e-3)) == fmi2Error
    assert "not allowed in state StepFailed" in s.messages()
    # the outputs are those at the last successful time: the same as a run stopped there
    # (a second instance last: fmpy's logger proxy sends later lines to the newest one)
    x = s.vr["trolley.position"]
    ref = Slave(md, unzipdir)
    tiny_internal_steps(ref, ref.fmu.setReal)
    ref.init()
    ref.fmu.doStep(0.0, last)
    assert s.fmu.getReal([x])[0] == ref.fmu.getReal([x])[0]
    ref.free()
    s.fmu.terminate()
    s.free()


@pytest.mark.parametrize("allowed", [True, False])
def test_fmi3_a_step_past_the_work_bound_returns_early_or_discards(md3, unzipdir3, allowed):
    s = Slave3(md3, unzipdir3, early_return=allowed)
    tiny_internal_steps(s, s.fmu.setFloat64)
    s.init()
    if allowed:
        _, _, early, last = returns(lambda: s.fmu.doStep(0.0, 4.0))
        assert early and last == pytest.approx(EARLY_END, rel=0.05)
        assert "(early return: go on from there)" in s.messages()
        # the importer goes on from lastSuccessfulTime
        _, _, early, t = s.fmu.doStep(last, 2e-3)
        assert not early and t == pytest.approx(last + 2e-3, abs=1e-12)
    else:
        assert status_of(lambda: s.fmu.doStep(0.0, 4.0)) == fmi2Discard
        assert "Discard: the last successful time is" in s.messages()
    s.fmu.terminate()
    s.free()
