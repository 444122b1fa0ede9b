"""Assignments built from the lecture notebooks with otter-grader: self-checks and hidden tests.

    .venv/bin/python -m coursetools.assignments build DEST [NN_name ...]

For each lecture ``notebooks/NN_name.ipynb`` with a table in ``coursetools/answers.toml``:

1. the notebook runs once (nbclient, in ``notebooks/``) and the value of every answer
   variable the spec names is read from what its solution cells computed: the answers
   are never written down anywhere else;
2. its cells become an otter-assign master notebook (otter 7's notebook format): the
   lecture as it is, then for each exercise a question (``# BEGIN QUESTION``) holding the
   statement, the solution (``# BEGIN SOLUTION``), and, for an autograded exercise, an
   answer cell that sets the named variables and one public and one hidden test per
   variable (``# BEGIN TESTS``); an exercise in words is a manual question whose solution
   is its rubric;
3. ``otter assign`` (its Python API) writes the student's and the autograder's versions.

What is written to DEST:

- ``release/NN_name.ipynb``: the student's notebook, self-checks ``grader.check("ex4_1")``
  after each answer cell, no solutions (the public tests travel in its metadata),
  with the digests of the lecture and of its answers.toml table it was built from:
  coursetools.releases;
- ``solved/NN_name.ipynb``: the same assignment answered with the course's solutions (the
  instructor's copy, with the rubrics);
- ``autograder/NN_name.zip``: otter's autograder (the tests, public and hidden), which
  ``coursetools.grading`` runs on each submission; ``autograder/NN_name.json``: the
  exercises, how each is graded and its points.

A public test says "right" or "not yet" with a hint for the usual slip (coursetools.selfchecks)
without printing the value; the hidden test grades with the answer's tolerance.
"""

from __future__ import annotations

import argparse
import copy
import json
import math
import os
import re
import shutil
import sys
import tempfile
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
SPEC = Path(__file__).with_name("answers.toml")
MAGIC = "%%solution"
CELL_TIMEOUT = 600  # s, for running a lecture to read its answers (chapter 11 is slowest)
sys.path.insert(0, str(ROOT / "book" / "_ext"))
from editions import is_solution  # noqa: E402  (the student's edition's rule: one implementation)

from coursetools.releases import stamp  # noqa: E402
from coursetools.selfchecks import MISTAKES, Answer, check_source  # noqa: E402

_STATEMENT = re.compile(r"\s*\*\*Exercise (\d+\.\d+)\.\*\*")
_TITLE = re.compile(r"Solution\s+(\d+\.\d+)")
@dataclass(frozen=True)
class Exercise:
    """One exercise of a chapter: its number, its answers (none: graded by hand), points."""

    number: str
    answers: tuple[Answer, ...] = ()
    manual_points: int = 1
    words_points: int = 0  # an autograded exercise's part in words, graded by hand

    @property
    def question(self) -> str:
        """otter's name of the question: ``ex4_1`` for Exercise 4.1."""
        return "ex" + self.number.replace(".", "_")

    @property
    def auto(self) -> bool:
        return bool(self.answers)

    @property
    def points(self) -> int:
        return len(self.answers) if self.auto else self.manual_points


@dataclass
class Chapter:
    """A lecture notebook split into the lecture and its exercises (statement, solutions)."""

    name: str
    lecture: list = field(default_factory=list)
    exercises: list[tuple[Exercise, dict, list]] = field(default_factory=list)


def load_spec(path: Path = SPEC) -> dict[str, dict[str, Exercise]]:
    """``answers.toml`` as {chapter: {exercise number: Exercise}} (validated)."""
    spec = {}
    for chapter, table in tomllib.loads(path.read_text(encoding="utf-8")).items():
        exercises, names = {}, set()
        for number, entry in table.items():
            if isinstance(entry, dict) and "answers" not in entry:
                if set(entry) != {"manual"} or not isinstance(entry["manual"], int):
                    raise ValueError(f"{chapter} {number}: a manual exercise is {{manual = N}}")
                exercises[number] = Exercise(number, manual_points=entry["manual"])
                continue
            words = entry.get("manual", 0) if isinstance(entry, dict) else 0
            if isinstance(entry, dict) and (set(entry) - {"answers", "manual"}
                                            or not isinstance(words, int)):
                raise ValueError(f"{chapter} {number}: an exercise with a part in words is "
                                 "{answers = [...], manual = N}")
            answers = []
            for item in entry["answers"] if isinstance(entry, dict) else entry:
                unknown = set(item.get("mistakes", ())) - set(MISTAKES) - {"quadrant"}
                if unknown or item["name"] in names or not item["name"].isidentifier():
                    raise ValueError(f"{chapter} {number}: {item['name']!r} is used twice, is "
                                     f"no Python name or has unknown mistakes {unknown}")
                names.add(item["name"])
                answers.append(Answer(**{**item, "mistakes": tuple(item.get("mistakes", ()))}))
            exercises[number] = Exercise(number, tuple(answers), words_points=words)
        spec[chapter] = exercises
    return spec


def _split_heading(cells: list) -> list:
    """The cells, with a first statement that shares the Exercises heading's cell in one of
    its own (chapters 7, 10 and 11 open their exercises so)."""
    out = []
    for cell in cells:
        at = cell.source.find("**Exercise") if cell.cell_type == "markdown" else -1
        if "## Exercises" in cell.source and at > cell.source.index("## Exercises"):
            head = copy.deepcopy(cell)
            head.source = cell.source[:at].rstrip()
            statement = nbformat.v4.new_markdown_cell(cell.source[at:])
            out += [head, statement]
        else:
            out.append(cell)
    return out


def split_chapter(nb: nbformat.NotebookNode, spec: dict[str, Exercise]) -> Chapter:
    """The lecture's cells, then each exercise with its statement and its solution cells."""
    chapter = Chapter(nb.metadata.get("name", ""))
    current = None
    for cell in _split_heading(nb.cells):
        match = _STATEMENT.match(cell.source) if cell.cell_type == "markdown" else None
        if match:
            number = match.group(1)
            current = (spec.get(number, Exercise(number)), cell, [])
            chapter.exercises.append(current)
        elif current is not None and is_solution(cell):
            current[2].append(cell)
        elif current is None:
            chapter.lecture.append(cell)
        else:
            raise ValueError(f"after Exercise {current[0].number}: a cell that is neither a "
                             f"statement nor a solution: {cell.source[:80]!r}")
    missing = set(spec) - {ex.number for ex, _, _ in chapter.exercises}
    if missing:
        raise ValueError(f"answers.toml names exercises the notebook lacks: {sorted(missing)}")
    return chapter


def _code(cell: dict) -> str:
    """A solution cell's code without the ``%%solution`` magic."""
    lines = cell["source"].splitlines()
    return "\n".join(lines[1:] if lines and lines[0].strip() == MAGIC else lines)


def kernel_env() -> dict[str, str]:
    """The environment the notebooks run in, as ``make execute`` runs them."""
    env = {k: v for k, v in os.environ.items() if k not in ("MPLBACKEND", "SDOFKIT_STATIC")}
    return {**env, "IPYTHONDIR": str(ROOT / "book" / "ipython")}


def _source(path: Path, nb: dict | None) -> nbformat.NotebookNode:
    """The lecture: ``nb`` if given (e.g. a committed revision's), else the file ``path``."""
    if nb is None:
        return nbformat.read(path, as_version=4)
    return nbformat.reads(json.dumps(nb), as_version=4)  # sources as lists of lines, too


def solution_values(path: Path, names: list[str], nb: dict | None = None) -> dict[str, float]:
    """Run the lecture notebook and read ``names`` from its namespace once it has finished."""
    from nbclient import NotebookClient

    nb = _source(path, nb)
    probe = ("import json as _json, math as _math\n"
             f"print(_json.dumps({{_n: float(globals()[_n]) for _n in {names!r}}}))")
    nb.cells.append(nbformat.v4.new_code_cell(probe))
    saved = dict(os.environ)
    os.environ.clear()
    os.environ.update(kernel_env())
    try:
        NotebookClient(nb, timeout=CELL_TIMEOUT, kernel_name="python3",
                       resources={"metadata": {"path": str(path.parent)}}).execute()
    finally:
        os.environ.clear()
        os.environ.update(saved)
    # The probe's line, from all its stdout: under load the kernel may send one print in
    # several stream messages, and a warning may come after it on stderr.
    printed = "".join(o.get("text", "") for o in nb.cells[-1].outputs
                      if o.get("output_type") == "stream" and o.get("name") == "stdout")
    lines = printed.strip().splitlines()
    if not lines:
        raise RuntimeError(f"{path.name}: the lecture ran but its answers were not read: "
                           f"{nb.cells[-1].outputs}")
    values = json.loads(lines[-1])
    bad = {k: v for k, v in values.items() if not math.isfinite(v)}
    if bad:
        raise ValueError(f"{path.name}: answers that are not finite numbers: {bad}")
    return values


def _raw(text: str) -> nbformat.NotebookNode:
    return nbformat.v4.new_raw_cell(text)


def prompt(exercise: Exercise) -> str:
    """The student's answer lines: each variable set to ``...`` with its quantity and unit."""
    lines = [f"# Exercise {exercise.number}: your answer, in SI units"]
    for a in exercise.answers:
        unit = "" if a.unit == "1" else f" [{a.unit}]"
        lines.append(f"{a.name} = ...  # {a.what}{unit}")
    return "\n".join(lines)


def question_cells(exercise: Exercise, statement: dict, solutions: list,
                   values: dict[str, float]) -> list:
    """The master notebook's cells for one exercise (otter assign's v1 format)."""
    q = exercise.question
    config = f"# BEGIN QUESTION\nname: {q}\npoints: {exercise.points}\n"
    cells = [_raw(config + ("manual: true\n" if not exercise.auto else "")),
             nbformat.v4.new_markdown_cell(statement["source"]), _raw("# BEGIN SOLUTION")]
    prose = [copy.deepcopy(c) for c in solutions if c["cell_type"] == "markdown"]
    code = [_code(c) for c in solutions if c["cell_type"] == "code"]
    for cell in prose:
        cell.metadata = {}
    if not exercise.auto:
        cells += _rubric(prose, exercise.points) + [
            nbformat.v4.new_code_cell(f"# BEGIN SOLUTION\n{c}\n# END SOLUTION") for c in code]
        return [*cells, _raw("# END SOLUTION"), _raw("# END QUESTION")]
    answer = ("# BEGIN SOLUTION NO PROMPT\n" + "\n\n".join(code) + "\n# END SOLUTION\n"
              f'""" # BEGIN PROMPT\n{prompt(exercise)}\n""" # END PROMPT')
    cells += [nbformat.v4.new_code_cell(answer), *([] if exercise.words_points else prose),
              _raw("# END SOLUTION"), _raw("# BEGIN TESTS")]
    for a in exercise.answers:
        for hidden in (False, True):
            cells.append(nbformat.v4.new_code_cell(check_source(q, a, values[a.name], hidden)))
    cells += [_raw("# END TESTS"), _raw("# END QUESTION")]
    if exercise.words_points:  # the questions in words: a manual question of their own
        words = nbformat.v4.new_markdown_cell(
            f"**Exercise {exercise.number}, in words.** Answer here what the exercise asks "
            "you to explain, compare or decide.")
        cells += [_raw(f"# BEGIN QUESTION\nname: {q}_words\npoints: {exercise.words_points}\n"
                       "manual: true\n"), words, _raw("# BEGIN SOLUTION"),
                  *_rubric(prose, exercise.words_points), _raw("# END SOLUTION"),
                  _raw("# END QUESTION")]
    return cells


def _rubric(prose: list, points: int) -> list:
    """The model answer in prose, headed by the rubric (the instructor's copy only)."""
    rubric = (f"**Rubric ({points} point{'s' * (points > 1)}).** Full marks for the "
              "reasoning and the result of the model answer below; half for the right method "
              "with a slip; none for a result without reasoning.\n\n")
    if not prose:
        return [nbformat.v4.new_markdown_cell(rubric + "The model answer is the solution's "
                                              "code and its output above.")]
    prose[0].source = rubric + prose[0].source
    return prose


_COLAB_INSTALL = '"install", "-q", package]'


def _colab_with_otter(cell: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """The lecture's Colab cell (tests/normalise_notebooks.py), installing the locked
    otter-grader beside sdofkit: the release's self-checks import it, and Colab lacks it."""
    import otter

    if _COLAB_INSTALL not in cell.source:
        raise ValueError(f"the Colab cell no longer installs sdofkit as expected:\n{cell.source}")
    cell = copy.deepcopy(cell)
    cell.source = cell.source.replace(
        _COLAB_INSTALL, f'"install", "-q", package, "otter-grader=={otter.__version__}"]'
    ).replace("install sdofkit from", "install otter-grader, and sdofkit from", 1)
    return cell


def master_notebook(path: Path, spec: dict[str, Exercise], values: dict[str, float],
                    nb: dict | None = None) -> nbformat.NotebookNode:
    """The lecture as an otter-assign master notebook."""
    nb = _source(path, nb)
    chapter = split_chapter(nb, spec)
    config = ("# ASSIGNMENT CONFIG\n"
              f"name: {path.stem}\ninit_cell: false\ncheck_all_cell: false\n"
              "export_cell: false\nrun_tests: false\nsolutions_pdf: false\n"
              "generate: true\ntests:\n  files: false\n  ok_format: false\n")
    lecture = [c for c in chapter.lecture if not is_solution(c)]
    for cell in lecture:
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
    init = nbformat.v4.new_code_cell(
        f'# The self-checks of this assignment\nimport otter\n\ngrader = otter.Notebook('
        f'"{path.name}")')
    # After the Colab cell, which in Colab installs otter-grader too (Colab has no otter).
    colab = [k for k, c in enumerate(lecture) if "colab" in c.metadata.get("tags", [])]
    if colab:
        lecture[colab[0]] = _colab_with_otter(lecture[colab[0]])
    at = colab[0] + 1 if colab else 1
    cells = [_raw(config), *lecture[:at], init, *lecture[at:]]
    for exercise, statement, solutions in chapter.exercises:
        cells += question_cells(exercise, statement, solutions, values)
    nb.cells = cells
    return nb


def _without_prompt_blocks(nb: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """The solved copy without what is the student's: the ``...`` lines of the answer cells
    (a no-op string there), otter's markers and its empty response cells."""
    block = re.compile(r'\n?""" # BEGIN PROMPT\n.*?""" # END PROMPT', re.DOTALL)
    markers = ("# BEGIN SOLUTION NO PROMPT", "# BEGIN SOLUTION", "# END SOLUTION")
    for cell in nb.cells:
        if cell.cell_type == "code":
            lines = block.sub("", cell.source).splitlines()
            cell.source = "\n".join(ln for ln in lines if ln.strip() not in markers)
    # otter's empty response cell of a question in words: the model answer follows it
    nb.cells = [c for c in nb.cells if not (c.cell_type == "markdown" and c.source.strip()
                                            == "_Type your answer here, replacing this text._")]
    return nb


def build_chapter(dest: Path, name: str, spec_path: Path = SPEC, nb: dict | None = None) -> str:
    """Write one chapter's release, solved copy and autograder under ``dest`` (from ``nb``
    if given, else from ``notebooks/NN_name.ipynb``)."""
    import otter.assign

    path = NOTEBOOKS / f"{name}.ipynb"
    exercises = load_spec(spec_path)[name]
    names = [a.name for ex in exercises.values() for a in ex.answers]
    print(f"== {name}: running the notebook for its {len(names)} answers", flush=True)
    values = solution_values(path, names, nb)
    with tempfile.TemporaryDirectory() as tmp:
        master = Path(tmp) / "master" / path.name
        master.parent.mkdir()
        for data in path.parent.glob("*"):  # files a lecture reads beside it
            if data.is_file() and data.suffix != ".ipynb":
                shutil.copy(data, master.parent)
        nbformat.write(master_notebook(path, exercises, values, nb), master)
        out = Path(tmp) / "out"
        otter.assign.main(str(master), str(out), no_pdfs=True, no_run_tests=True)
        release = json.loads((out / "student" / path.name).read_text(encoding="utf-8"))
        lecture = nb if nb is not None else json.loads(path.read_text(encoding="utf-8"))
        table = tomllib.loads(spec_path.read_text(encoding="utf-8"))[name]
        stamp(release, lecture, path.name, table)  # what it was built from, by digest
        (dest / "release" / path.name).write_text(json.dumps(release, indent=1), "utf-8")
        solved = nbformat.read(out / "autograder" / path.name, as_version=4)
        nbformat.write(_without_prompt_blocks(solved), dest / "solved" / path.name)
        (zipped,) = (out / "autograder").glob("*.zip")
        shutil.copy(zipped, dest / "autograder" / f"{name}.zip")
    chapter = split_chapter(_source(path, nb), exercises)
    summary = []
    for ex, _, _ in chapter.exercises:
        summary.append({"exercise": ex.number, "question": ex.question,
                        "graded": "auto" if ex.auto else "manual", "points": ex.points,
                        "answers": [a.name for a in ex.answers]})
        if ex.words_points:
            summary.append({"exercise": f"{ex.number} words", "question": f"{ex.question}_words",
                            "graded": "manual", "points": ex.words_points, "answers": []})
    (dest / "autograder" / f"{name}.json").write_text(
        json.dumps({"notebook": name, "exercises": summary}, indent=1) + "\n",
        encoding="utf-8")
    return name


def build(dest: Path, chapters: list[str] | None = None, spec_path: Path = SPEC,
          jobs: int = 1) -> list[str]:
    """Write release/, solved/ and autograder/ under ``dest`` for the chapters (default: all
    in the spec), ``jobs`` chapters at a time; returns the chapters built."""
    from concurrent.futures import ProcessPoolExecutor

    chapters = chapters or sorted(load_spec(spec_path))
    for sub in ("release", "solved", "autograder"):
        (dest / sub).mkdir(parents=True, exist_ok=True)
    if jobs <= 1:
        return [build_chapter(dest, name, spec_path) for name in chapters]
    with ProcessPoolExecutor(jobs) as pool:
        return list(pool.map(build_chapter, [dest] * len(chapters), chapters,
                             [spec_path] * len(chapters)))


def release_notebook(path: Path, nb: dict | None = None) -> nbformat.NotebookNode:
    """The student's version of one lecture, with its self-checks (runs the lecture once).

    For the student repository: a self-learner's copy of ``notebooks/NN_name.ipynb`` (or of
    ``nb``, its content at another revision, run beside that file) that checks its answers
    without an instructor; the public tests are in its metadata, and it needs
    ``otter-grader``, which the lock installs. A chapter without an entry in
    ``answers.toml`` comes back without its solutions and without self-checks.
    """
    path = Path(path)
    if path.stem not in load_spec():
        from editions import without_solutions

        return without_solutions(_source(path, nb))
    with tempfile.TemporaryDirectory() as tmp:
        for sub in ("release", "solved", "autograder"):
            (Path(tmp) / sub).mkdir()
        build_chapter(Path(tmp), path.stem, nb=nb)
        return nbformat.read(Path(tmp) / "release" / path.name, as_version=4)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    make = sub.add_parser("build", help="write release/, solved/ and autograder/ to DEST")
    make.add_argument("dest", type=Path)
    make.add_argument("chapters", nargs="*", help="e.g. 04_free_vibration (default: all)")
    make.add_argument("--jobs", type=int, default=1, help="chapters at a time (default 1)")
    args = parser.parse_args(argv)
    unknown = set(args.chapters) - set(load_spec())
    if unknown:
        parser.error(f"no answer spec for {sorted(unknown)}; chapters: {sorted(load_spec())}")
    built = build(args.dest.resolve(), args.chapters, jobs=args.jobs)
    print(f"assignments: {len(built)} chapters in {args.dest}/release, solved and autograder")
    return 0


if __name__ == "__main__":
    sys.exit(main())
