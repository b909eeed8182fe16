"""FMU states through fmpy: rewind and replay, a serialised state continued bit-identically
in another Python process, reset and rerun, and two instances on two threads."""
import json
import subprocess
import sys
import threading

from fmuhelp import HERE, Slave, hexrows, run

H = 1e-3


def test_get_set_fmu_state_rewinds_and_replays_identically(md, unzipdir):
    s = Slave(md, unzipdir)
    s.init()
    run(s, 0.0, H, 50)
    state = s.fmu.getFMUstate()
    first = run(s, 50 * H, H, 100)
    s.fmu.setFMUstate(state)
    second = run(s, 50 * H, H, 100)
    assert hexrows(first) == hexrows(second)
    s.fmu.freeFMUstate(state)
    s.free()


def test_a_serialised_state_continues_bit_identically_in_another_process(md, unzipdir, tmp_path):
    s = Slave(md, unzipdir)
    s.fmu.setReal([s.vr["task.strokeRate"]], [96.0])
    s.init()
    run(s, 0.0, H, 40)
    state = s.fmu.getFMUstate()
    blob = s.fmu.serializeFMUstate(state)
    s.fmu.freeFMUstate(state)
    here = hexrows(run(s, 40 * H, H, 60))
    s.free()
    (tmp_path / "state.bin").write_bytes(bytes(blob))
    out = tmp_path / "rows.json"
    subprocess.run(
        [sys.executable, str(HERE / "restore_state.py"), unzipdir, str(tmp_path / "state.bin"),
         str(40 * H), str(H), "60", str(out)],
        check=True,
    )
    assert json.loads(out.read_text()) == here


def test_reset_and_rerun_is_identical(md, unzipdir):
    s = Slave(md, unzipdir)
    s.init()
    first = run(s, 0.0, H, 100)
    s.fmu.terminate()
    s.fmu.reset()
    s.init()
    second = run(s, 0.0, H, 100)
    assert hexrows(first) == hexrows(second)
    s.free()


def test_two_instances_on_two_threads_equal_sequential_runs(md, unzipdir):
    def job(rate, name):
        s = Slave(md, unzipdir, name)
        s.fmu.setReal([s.vr["task.strokeRate"]], [rate])
        s.init()
        rows = hexrows(run(s, 0.0, H, 300))
        s.free()
        return rows

    sequential = [job(80.0, "a"), job(104.0, "b")]
    results = {}
    threads = [
        threading.Thread(target=lambda r=r, i=i: results.__setitem__(i, job(r, f"t{i}")))
        for i, r in enumerate([80.0, 104.0])
    ]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results[0] == sequential[0]
    assert results[1] == sequential[1]
