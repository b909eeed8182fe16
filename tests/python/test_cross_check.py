"""The cross-check artefacts (scripts/cross-check): the layout of the FMI cross-check
repository for every FMU kind the project ships, validated by the rules fmpy implements
(fmpy.cross_check.validate_vendor_repo for FMI 2.0, the same rules for FMI 3.0), and fmpy's
import of each FMU inside the reference's band; the External-tasks variant reproduces the
native run driven by the same input file closely, not just within the band."""
import sys
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description

from conftest import ROOT

# fmpy's cross-check module imports scipy.ndimage.filters, deprecated in SciPy 1.x (its
# warning, not ours)
pytestmark = pytest.mark.filterwarnings("ignore:Please import:DeprecationWarning")

sys.path.insert(0, str(ROOT / "scripts"))
from kayak_tools import cross_check as xc  # noqa: E402


@pytest.fixture(scope="module")
def artefacts(fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("xc") / "cross-check"
    lines = []
    written = xc.generate(out, fmu_path, ROOT / "fmu" / "KayakErgometer3.fmu", log=lines.append)
    return out, written, lines


def test_every_kind_is_there_and_validates_with_no_problem(artefacts, md):
    out, written, lines = artefacts
    kinds = {(d.parents[4].name, d.parents[3].name) for d in written}
    expected = {("2.0", "cs")}
    if md.modelExchange is not None:
        expected.add(("2.0", "me"))
    if (ROOT / "fmu" / "KayakErgometer3.fmu").is_file():
        expected.add(("3.0", "cs"))
    assert kinds == expected
    # two models per Co-Simulation kind, one for Model Exchange (no External source there)
    assert len(written) == sum(1 if k == "me" else 2 for _, k in expected)
    for d in written:
        m = d.name
        for f in (f"{m}.fmu", f"{m}_ref.csv", f"{m}_ref.opt", "ReadMe.md"):
            assert (d / f).is_file(), d / f
        assert (d / f"{m}_in.csv").is_file() == m.endswith("External")
    n_fmus, n_results, problems = xc.validate(out)
    print("\n".join(lines))
    print(f"{len(problems)} problems; validated {n_fmus} FMUs and {n_results} results")
    assert problems == []
    assert n_fmus == len(written) and n_results == len(written)
    # every import passed the cross-check rule (the validator only checks results marked so)
    results = sorted(p.parent for p in (out / "results").rglob("*_out.csv"))
    assert len(results) == len(written)
    for r in results:
        assert (r / "passed").is_file(), (r, (r / f"{r.name}_cc.log").read_text())
        assert (r / f"{r.name}_cc.sh").is_file() and (r / "ReadMe.md").is_file()


def test_the_validation_catches_a_broken_artefact(artefacts, tmp_path):
    """The rules have teeth: a variable the FMU lacks, time going backwards, and a result
    outside the band are each reported."""
    out, written, _ = artefacts
    d = next(d for d in written if d.name == "KayakErgometer" and d.parents[3].name == "cs")
    bad = tmp_path / "bad"
    for p in d.iterdir():
        (bad / p.name).parent.mkdir(parents=True, exist_ok=True)
        (bad / p.name).write_bytes(p.read_bytes())
    # same layout depth, so that the version and type are read from the path
    layout = tmp_path / "repo" / "fmus" / d.parents[4].name / d.parents[3].name / \
        d.parents[2].name / d.parents[1].name / d.parent.name / d.name
    layout.parent.mkdir(parents=True)
    bad.rename(layout)
    ref = layout / "KayakErgometer_ref.csv"
    text = ref.read_text().splitlines()
    ref.write_text("\n".join([text[0] + ",no.such.variable"] + [r + ",0" for r in text[1:]]))
    assert any("no.such.variable" in p for p in xc.validate_fmu_dir(layout))
    text[2], text[3] = text[3], text[2]
    ref.write_text("\n".join(text))
    assert any("monotonically" in p for p in xc.validate_fmu_dir(layout))
    # a result 20 % off in the trolley position is outside the band
    text = (d / "KayakErgometer_ref.csv").read_text().splitlines()
    ref.write_text("\n".join(text))
    r = tmp_path / "result"
    r.mkdir()
    names = text[0].split(",")
    k = names.index("trolley.position")
    rows = [line.split(",") for line in text[1:]]
    for row in rows:
        row[k] = repr(1.2 * float(row[k]))
    (r / "KayakErgometer_out.csv").write_text("\n".join([text[0]] + [",".join(x) for x in rows]))
    problem = xc.validate_result_dir(r, layout)
    assert problem is not None and "trolley.position" in problem


def test_the_external_variant_differs_only_in_the_task_source(artefacts, fmu_path):
    out, written, _ = artefacts
    d = next(d for d in written if d.name == "KayakErgometerExternal" and d.parents[4].name == "2.0")
    a = read_model_description(str(fmu_path))
    b = read_model_description(str(d / "KayakErgometerExternal.fmu"))
    assert a.guid == b.guid
    sa = {v.name: v.start for v in a.modelVariables}
    sb = {v.name: v.start for v in b.modelVariables}
    assert {n for n in sa if sa[n] != sb[n]} == {"task.source"}
    assert sb["task.source"] == "1"
    with zipfile.ZipFile(d / "KayakErgometerExternal.fmu") as z:
        assert b'"source": "External"' in z.read("resources/parameters.json")
    assert (d / "KayakErgometerExternal_in.csv").stat().st_size < 1e6


def test_fmpy_imports_the_external_variant_as_the_native_run_does(artefacts):
    """fmpy applies KayakErgometerExternal_in.csv (linear interpolation at each communication
    point) as `kayak simulate --inputs` does: the same run, to rounding (measured 2e-13 m in
    the trolley position, 5e-9 N in the forces; bounds 100x)."""
    out, written, _ = artefacts
    for d in written:
        if d.name != "KayakErgometerExternal" or d.parents[3].name != "cs":
            continue
        parts = d.relative_to(out / "fmus").parts
        r = out / "results" / parts[0] / parts[1] / parts[2] / xc.IMPORTER
        r = next(r.glob(f"*/{xc.TOOL}/{xc.VERSION}/{d.name}"))
        ref = xc.read_csv(d / f"{d.name}_ref.csv")
        res = xc.read_csv(r / f"{d.name}_out.csv")
        np.testing.assert_allclose(res["time"], ref["time"], atol=1e-12)
        assert np.max(np.abs(res["trolley.position"] - ref["trolley.position"])) < 2e-11
        for n in ("force.ropeRight.tension", "force.seat.z", "joint.hipFlexionRight.torque"):
            assert np.max(np.abs(res[n] - ref[n])) < 5e-7, n
        np.testing.assert_array_equal(res["brake.mode"], ref["brake.mode"])
