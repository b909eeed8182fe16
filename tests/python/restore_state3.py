"""Helper of test_fmu3_state.py, run in a separate process: restores a serialised FMU state
into a fresh FMI 3.0 instance, continues n steps and writes every output (as float.hex) to
JSON.

usage: restore_state3.py UNZIPDIR STATE_FILE T0 H N OUT_JSON
"""
import json
import pathlib
import sys

from fmpy import read_model_description

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from fmuhelp import hexrows  # noqa: E402
from fmuhelp3 import Slave3, run3  # noqa: E402


def main():
    unzipdir, state_file, t0, h, n, out = sys.argv[1:]
    md = read_model_description(unzipdir)
    s = Slave3(md, unzipdir, "restored")
    state = s.fmu.deserializeFMUState(pathlib.Path(state_file).read_bytes())
    s.fmu.setFMUState(state)
    s.fmu.freeFMUState(state)
    rows = hexrows(run3(s, float(t0), float(h), int(n)))
    s.free()
    pathlib.Path(out).write_text(json.dumps(rows))


if __name__ == "__main__":
    main()
