"""The yielding explorer of chapter 11 in a real browser: how fast a slider redraws.

Chapter 11's explorer looks its frames up in a grid of inelastic runs computed when it
first draws (``sdofkit.widgets.yielding_explorer``). What a student feels is the time from
a slider's new value to the new picture on screen: the front end tells the kernel, the
kernel draws, the PNG comes back and is decoded. This test opens a notebook made of
chapter 11's own first code cell (the imports) and its explorer cell, copied from the
lecture so that they cannot drift apart, runs it in JupyterLab, drags R_y and then Tn,
and prints each slider's latencies (kept in ``artifacts/slider-latency.json``;
``benchmarks/bench_widgets.py`` prints them beside the kernel-side times). The issue's
target is a median of 150 ms; the bound asserted is looser, for a loaded 2-core machine.
Running the whole chapter first would add about a minute and measure nothing more: nbval
runs it top to bottom.
"""

from __future__ import annotations

import nbformat

from .conftest import report_latency
from .labharness import NOTEBOOKS, jupyterlab

LECTURE = "11_yielding_systems.ipynb"
NOTEBOOK = "yielding_explorer_only.ipynb"
FIGURE = ".widget-vbox img"  # the figure the explorer redraws
RY, TN = "R_y = f_o/f_y [-]", "Tn [s]"  # the sliders' descriptions
LATENCY_BOUND_MS = 1000.0  # generous, for a loaded 2-core machine; the target is 150 ms


def explorer_notebook() -> nbformat.NotebookNode:
    """Chapter 11's imports cell and its explorer cell, as a notebook of their own."""
    lecture = nbformat.read(NOTEBOOKS / LECTURE, as_version=4)
    code = [c for c in lecture.cells if c.cell_type == "code"
            and "colab" not in c.metadata.get("tags", [])]
    imports = next(c for c in code if "import sdofkit as sk" in c.source)
    explorer = [c for c in code if c.source.strip().startswith("sk.widgets.yielding_explorer(")]
    assert len(explorer) == 1, "chapter 11 should show its explorer in one cell"
    nb = nbformat.v4.new_notebook(metadata=lecture.metadata)
    nb.cells = [nbformat.v4.new_code_cell(imports.source),
                nbformat.v4.new_code_cell(explorer[0].source)]
    return nb


def test_yielding_explorer_redraws_fast(browser, tmp_path, artifacts):
    root = tmp_path / "course"
    root.mkdir()
    nbformat.write(explorer_notebook(), root / NOTEBOOK)
    with jupyterlab(root) as lab:
        page, errors = lab.open_and_run(browser, NOTEBOOK)
        lab.wait_for_explorer(page, TN, (FIGURE,), artifacts / "lab-yielding-failed.png",
                              timeout=120_000)
        rows = {}
        for name, description in (("R_y", RY), ("Tn", TN)):
            latencies = lab.drag_latency(page, description, FIGURE, steps=16, fraction=0.5)
            rows[name] = report_latency(f"yielding_explorer (chapter 11), {name}", latencies)
        page.screenshot(path=str(artifacts / "lab-yielding-dragged.png"))
        for name, row in rows.items():
            assert row["steps"] >= 5, f"only {row['steps']} of 16 moves changed {name}"
            assert row["median_ms"] < LATENCY_BOUND_MS, (name, row)
        assert not lab.error_outputs(page), lab.error_outputs(page)
        assert not errors, errors
        page.close()
