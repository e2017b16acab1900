"""The example notebook runs: through nbclient and a kernel where those are installed,
else its code cells as one script."""

from __future__ import annotations

import json

import pytest

from conftest import ROOT

NOTEBOOK = ROOT / "examples" / "pilot_sizing.ipynb"


def test_the_pilot_sizing_notebook_runs():
    pytest.importorskip("matplotlib")
    try:
        import nbformat
        from nbclient import NotebookClient
    except ImportError:
        nb = json.loads(NOTEBOOK.read_text())
        code = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code")
        import matplotlib

        matplotlib.use("Agg")
        namespace: dict = {}
        exec(compile(code, str(NOTEBOOK), "exec"), namespace)
        answers = namespace["answers"]
    else:
        nb = nbformat.read(NOTEBOOK, as_version=4)
        NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(ROOT)}}).execute()
        printed = "".join(
            o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
        )
        assert "smallest pilot factor without sail" in printed, printed
        images = [o for c in nb.cells for o in c.get("outputs", []) if "image/png" in o.get("data", {})]
        assert images, "the map's figure was not drawn"
        answers = None
    if answers is not None:
        assert len(answers) == 7
