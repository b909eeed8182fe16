"""FMI 3.0 FMU states through fmpy: rewind and replay bit-identically, a serialised state
continued bit-identically in another Python process, reset and rerun."""
import json
import subprocess
import sys

from fmuhelp import HERE, hexrows
from fmuhelp3 import Slave3, run3

H = 1e-3


def test_get_set_fmu_state_rewinds_and_replays_identically(md3, unzipdir3):
    s = Slave3(md3, unzipdir3)
    s.init()
    run3(s, 0.0, H, 50)
    state = s.fmu.getFMUState()
    first = run3(s, 50 * H, H, 100)
    s.fmu.setFMUState(state)
    second = run3(s, 50 * H, H, 100)
    assert hexrows(first) == hexrows(second)
    # the rewound part is not constant: the state matters
    assert hexrows(first[:1]) != hexrows(first[-1:])
    s.fmu.freeFMUState(state)
    s.free()


def test_a_serialised_state_continues_bit_identically_in_another_process(md3, unzipdir3, tmp_path):
    s = Slave3(md3, unzipdir3)
    s.fmu.setFloat64([s.vr["task.strokeRate"]], [96.0])
    s.init()
    run3(s, 0.0, H, 40)
    state = s.fmu.getFMUState()
    blob = s.fmu.serializeFMUState(state)
    # deserialised in this process too, it is the same state
    again = s.fmu.deserializeFMUState(blob)
    s.fmu.freeFMUState(state)
    here = hexrows(run3(s, 40 * H, H, 60))
    s.fmu.setFMUState(again)
    s.fmu.freeFMUState(again)
    assert hexrows(run3(s, 40 * H, H, 60)) == here
    s.free()
    (tmp_path / "state.bin").write_bytes(bytes(blob))
    out = tmp_path / "rows.json"
    subprocess.run(
        [sys.executable, str(HERE / "restore_state3.py"), unzipdir3, str(tmp_path / "state.bin"),
         str(40 * H), str(H), "60", str(out)],
        check=True,
    )
    assert json.loads(out.read_text()) == here


def test_reset_and_rerun_is_identical(md3, unzipdir3):
    s = Slave3(md3, unzipdir3)
    s.init()
    first = run3(s, 0.0, H, 100)
    s.fmu.terminate()
    s.fmu.reset()
    s.init()
    second = run3(s, 0.0, H, 100)
    assert hexrows(first) == hexrows(second)
    s.free()
