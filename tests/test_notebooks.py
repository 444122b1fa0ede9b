"""The course's notebook conventions, checked on the notebooks as committed.

nbval (``make nbval``) re-runs each notebook and compares its text outputs; these checks
are about what a student sees when opening one: executed top to bottom, no errors or
warnings, objectives first, exercises last with collapsible solutions, short cells.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

NOTEBOOKS = sorted((Path(__file__).parents[1] / "notebooks").glob("*.ipynb"))
LECTURES = [p for p in NOTEBOOKS if p.stem != "index"]
MAX_CODE_LINES = 20
WIDGET_MIME = "application/vnd.jupyter.widget-view+json"


def load(path: Path) -> dict:
    return json.loads(path.read_text(encoding="utf-8"))


def code_cells(nb: dict) -> list[dict]:
    return [c for c in nb["cells"] if c["cell_type"] == "code"]


def source(cell: dict) -> str:
    return "".join(cell["source"])


def test_there_is_a_home_page_and_lectures():
    assert any(p.stem == "index" for p in NOTEBOOKS)
    assert LECTURES


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_executed_in_order_without_errors_or_warnings(path):
    nb = load(path)
    assert nb["metadata"]["kernelspec"]["name"] == "python3"
    counts = [c["execution_count"] for c in code_cells(nb) if source(c).strip()]
    assert counts == list(range(1, len(counts) + 1)), f"{path.name}: not run top to bottom"
    for cell in code_cells(nb):
        for out in cell["outputs"]:
            assert out["output_type"] != "error", f"{path.name}: error output"
            assert out.get("name") != "stderr", (
                f"{path.name}: stderr output {''.join(out.get('text', ''))[:200]!r}"
            )


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_no_stored_widget_state(path):
    """Widget state in a notebook would freeze sliders in the book and bloat the file."""
    assert "widgets" not in load(path)["metadata"], (
        f"{path.name}: run `make execute NB={path.stem}` (it does not store widget state)"
    )


@pytest.mark.parametrize("path", LECTURES, ids=lambda p: p.stem)
def test_lecture_structure(path):
    cells = load(path)["cells"]
    first = source(cells[0])
    assert cells[0]["cell_type"] == "markdown" and re.match(r"# \d+\. ", first), (
        f"{path.name}: the first cell is the chapter title '# N. Title'"
    )
    assert "## Learning objectives" in first, f"{path.name}: objectives belong at the top"
    text = "\n".join(source(c) for c in cells if c["cell_type"] == "markdown")
    assert "## Exercises" in text and "**Exercise" in text, f"{path.name}: no exercises"
    assert text.index("## Exercises") > text.index("## Learning objectives")


@pytest.mark.parametrize("path", LECTURES, ids=lambda p: p.stem)
def test_solutions_are_collapsible(path):
    cells = load(path)["cells"]
    solutions = 0
    for cell in cells:
        text = source(cell)
        if cell["cell_type"] == "code" and text.startswith("# Solution"):
            solutions += 1
            assert "hide-cell" in cell["metadata"].get("tags", []), (
                f"{path.name}: {text.splitlines()[0]!r} needs the hide-cell tag (book)"
            )
            jl = cell["metadata"].get("jupyter", {})
            assert jl.get("source_hidden") and jl.get("outputs_hidden"), (
                f"{path.name}: {text.splitlines()[0]!r} must be collapsed in JupyterLab"
            )
        if cell["cell_type"] == "markdown" and "<details>" in text:
            solutions += 1
            assert "<summary>" in text and text.rstrip().endswith("</details>"), (
                f"{path.name}: a <details> block needs a <summary> and must close the cell"
            )
    assert solutions, f"{path.name}: exercises without solutions"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_numbered_multiline_equations_render_in_the_book(path):
    """Sphinx wraps a $$ block holding a line break in a split environment, where \\tag is
    an error (MathJax shows it in red); such equations need \\begin{equation}...\\end{equation}."""
    for cell in load(path)["cells"]:
        if cell["cell_type"] != "markdown":
            continue
        for block in re.findall(r"\$\$(.*?)\$\$", source(cell), re.DOTALL):
            assert not ("\\\\" in block and "\\tag" in block), (
                f"{path.name}: use \\begin{{equation}} for this numbered equation:\n{block[:120]}"
            )


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_cells_are_short_and_ignores_only_widgets(path):
    for cell in code_cells(load(path)):
        text = source(cell)
        lines = [ln for ln in text.splitlines() if ln.strip()]
        assert len(lines) <= MAX_CODE_LINES, (
            f"{path.name}: a cell of {len(lines)} lines belongs in sdofkit:\n{text[:200]}"
        )
        if "NBVAL_IGNORE_OUTPUT" in text:
            mimes = {m for o in cell["outputs"] for m in o.get("data", {})}
            assert WIDGET_MIME in mimes, (
                f"{path.name}: only widget cells may skip the output check:\n{text[:200]}"
            )
