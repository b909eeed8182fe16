"""The layout's promises that no compiler checks: the imports between the top-level modules of
src/ form a DAG (scripts/import-graph), and the crate's top-level docs give that graph as the
code has it."""
import subprocess

from conftest import ROOT


def graph():
    p = subprocess.run(["python3", str(ROOT / "scripts" / "import-graph")], capture_output=True,
                       text=True)
    return p


def test_the_imports_between_top_level_modules_form_a_dag():
    p = graph()
    assert p.returncode == 0, p.stdout + p.stderr
    assert p.stdout.strip().splitlines()[-1] == "acyclic"


def test_the_crate_docs_give_the_graph_as_the_code_has_it():
    edges = [ln for ln in graph().stdout.splitlines() if "->" in ln]
    docs = [ln[4:] for ln in (ROOT / "src" / "lib.rs").read_text(encoding="utf-8").splitlines()
            if ln.startswith("//! ") and "->" in ln]
    assert docs == edges, "src/lib.rs's graph drifted: copy scripts/import-graph's output"
