"""The instructor's and the student's book, from the same notebooks.

A solution is marked one way in the notebooks: the cell tag ``solution``, on code and
markdown cells alike (``tests/normalise_notebooks.py`` puts it there). This extension reads
each notebook as Sphinx hands it to myst-nb (the ``source-read`` event) and

- instructor's edition (``make book``): folds every solution code cell with myst-nb's
  ``hide-cell`` toggle (prose solutions fold themselves, in a ``<details>`` block);
- student's edition (``make book-student``, ``sphinx-build -t student``): leaves every
  solution cell out, before the notebook is executed or rendered, so that no solution
  text, code or output reaches a page, the search index or an image. The notebooks the
  book offers for download (``_sources/*.ipynb``, copied by Sphinx from the sources after
  the pages are written) are rewritten without them at the end of the build; with
  ``SDOFKIT_ASSIGNMENTS=ASG`` (the DEST of ``course.py assignments``), each lecture with
  exercises is offered as its release instead, with its self-checks, for a student who
  studies alone (refused, as by ``course.py student-repo --assignments``, unless it was
  built from the notebook the book is built from: ``coursetools/releases.py``).

The student's book reuses the outputs of the instructor's build when it can: a notebook
whose remaining code cells are, cell by cell (same id, same source), those the instructor's
build executed (``<instructor build>/../jupyter_execute/NAME.ipynb``) takes their outputs and
is not executed again; any other notebook (no instructor's build, or a notebook edited
since) is executed without its solutions, as the instructor's book executes its notebooks.
``tests/test_notebooks.py`` checks that no other cell needs what a solution defines.
"""

from __future__ import annotations

import importlib.util
import json
import tomllib
from pathlib import Path
from typing import Any

import nbformat

SOLUTION_TAG = "solution"
FOLD_TAG = "hide-cell"
EDITIONS = ("instructor", "student")
ROOT = Path(__file__).resolve().parents[2]


def is_solution(cell: dict) -> bool:
    return SOLUTION_TAG in cell.get("metadata", {}).get("tags", [])


def without_solutions(nb: dict) -> dict:
    """The notebook with every solution cell left out (changed in place and returned)."""
    nb["cells"] = [cell for cell in nb["cells"] if not is_solution(cell)]
    return nb


def graft_outputs(nb: dict, executed: dict) -> bool:
    """Copy the outputs of ``executed`` into ``nb``'s code cells if they are the same cells.

    Returns whether it did: every code cell of ``nb`` must have the id and the source of a
    code cell of ``executed``; nothing is copied otherwise.
    """
    by_id = {c.get("id"): c for c in executed["cells"] if c["cell_type"] == "code"}
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    if not all(c.get("id") in by_id and by_id[c["id"]]["source"] == c["source"] for c in code):
        return False
    for cell in code:
        done = by_id[cell["id"]]
        cell["outputs"], cell["execution_count"] = done["outputs"], done["execution_count"]
    return True


def _on_source_read(app: Any, docname: str, source: list[str]) -> None:
    if Path(app.env.doc2path(docname)).suffix != ".ipynb":
        return
    nb = nbformat.reads(source[0], as_version=4)
    if app.config.sdofkit_edition == "instructor":
        for cell in nb.cells:
            tags = cell.metadata.get("tags", [])
            if cell.cell_type == "code" and SOLUTION_TAG in tags and FOLD_TAG not in tags:
                cell.metadata["tags"] = [*tags, FOLD_TAG]
    else:
        without_solutions(nb)
        executed = Path(app.config.sdofkit_instructor_executed) / f"{docname}.ipynb"
        if executed.exists() and graft_outputs(nb, nbformat.read(executed, as_version=4)):
            nb.metadata["mystnb"] = {**nb.metadata.get("mystnb", {}), "execution_mode": "off"}
    source[0] = nbformat.writes(nb)


def releases(srcdir: Path, assignments: Path) -> dict[str, dict]:
    """File name -> release notebook of each lecture with exercises, checked against the
    notebooks of ``srcdir`` (``coursetools.releases.release_notebooks``: a stale or
    missing release raises ``ValueError``)."""
    found = importlib.util.spec_from_file_location(
        "releases", ROOT / "coursetools" / "releases.py")
    module = importlib.util.module_from_spec(found)
    found.loader.exec_module(module)
    lectures = {p.name: json.loads(p.read_text(encoding="utf-8"))
                for p in Path(srcdir).glob("*.ipynb")}
    spec = tomllib.loads((ROOT / "coursetools" / "answers.toml").read_text(encoding="utf-8"))
    return module.release_notebooks(Path(assignments), lectures, spec)


def _on_build_finished(app: Any, exception: Exception | None) -> None:
    """Student's edition: the downloadable notebooks without their solutions, or, with
    ``sdofkit_assignments``, the releases of the lectures with exercises."""
    sources = Path(app.outdir) / "_sources"
    if exception is not None or app.config.sdofkit_edition != "student" or not sources.is_dir():
        return
    assignments = app.config.sdofkit_assignments
    offered = releases(app.srcdir, assignments) if assignments else {}
    for path in sorted(sources.rglob("*")):
        if path.suffix == ".ipynb" or path.name.endswith(".ipynb.txt"):
            release = offered.get(path.relative_to(sources).as_posix().removesuffix(".txt"))
            nb = release or without_solutions(json.loads(path.read_text(encoding="utf-8")))
            path.write_text(json.dumps(nb, indent=1, ensure_ascii=False) + "\n",
                            encoding="utf-8")


def _check_edition(app: Any, config: Any) -> None:
    if config.sdofkit_edition not in EDITIONS:
        raise ValueError(f"sdofkit_edition must be one of {EDITIONS}, "
                         f"got {config.sdofkit_edition!r}")
    if config.sdofkit_edition == "student" and config.sdofkit_assignments:
        releases(app.srcdir, config.sdofkit_assignments)  # a stale build fails at once


def setup(app: Any) -> dict:
    app.add_config_value("sdofkit_edition", "instructor", "env")
    app.add_config_value("sdofkit_instructor_executed", "", "env")
    app.add_config_value("sdofkit_assignments", "", "env")  # ASG: offer its releases
    app.connect("config-inited", _check_edition)
    app.connect("source-read", _on_source_read)
    app.connect("build-finished", _on_build_finished)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
