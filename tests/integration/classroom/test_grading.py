"""The assignments and their grading end to end (issue 21): otter-grader, no Docker.

``course.py assignments`` builds the chapters of ``coursetools/answers.toml`` into a
temporary DEST once (each lecture runs once, for its answers); ``course.py grade`` then
grades one class in one run: a student who hands in every solved copy, and, on chapter 4
(short), the untouched release, a release with one answer filled in, and bad submissions:
one with a wrong unit, a deleted check cell, a cell that raises and one that loops, and a
file that is no notebook. Each notebook graded is one more run of its lecture (chapter 4:
about 10 s on CI's machine), so the bad cases share one notebook, an exercise each.

The student's repository is then published with the releases (``course.py student-repo
--assignments``, 3 s): its lectures with exercises are the releases, nothing else differs,
no solution reaches it, a stale or incomplete build is refused, and in a clone of it a
student's self-check runs from ``notebooks/`` as in JupyterLab (a student alone). The
student's book offers the same releases as its downloads (its end-of-build step, called
without building a book).

Both commands run two notebooks at a time (``--jobs 2``, CI's two cores). Measured on the
2-core machine: 3 min for the file when it was nearly idle (the build of the eleven
chapters 73 s, the grading of the class 92 s, a student alone's self-check 7 s, the
student repository's release of chapter 1 6 s), 4 min 50 s while other sessions ran (4 min
20 s at a load of 3 with the student repository's tests, 4 s of it); the spec's checks take
a second.
"""

from __future__ import annotations

import ast
import copy
import csv
import json
import math
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import nbformat
import pytest

from coursetools.assignments import load_spec, prompt, split_chapter

ROOT = Path(__file__).resolve().parents[3]
SPEC = load_spec()
SHORT = "04_free_vibration"  # the chapter the bad submissions are made from
CELL_TIMEOUT = 20  # s: the looping cell is stopped after this (chapter 4's cells take < 2 s)
JOBS = 2  # notebooks run at a time: CI's two cores
# otter's and nbconvert's classes, built in this process by release_notebook, warn so
pytestmark = pytest.mark.filterwarnings(
    "ignore:Traits should be given as instances:DeprecationWarning")


def _course(*args: str) -> subprocess.CompletedProcess:
    done = subprocess.run([sys.executable, "course.py", *args], cwd=ROOT, text=True,
                          capture_output=True, timeout=1800)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return done


@pytest.fixture(scope="module")
def dest(tmp_path_factory) -> Path:
    dest = tmp_path_factory.mktemp("assignments")
    _course("assignments", str(dest), "--jobs", str(JOBS))
    return dest


def _answer_cell(nb: nbformat.NotebookNode, number: str) -> nbformat.NotebookNode:
    (cell,) = [c for c in nb.cells if c.cell_type == "code"
               and c.source.startswith(f"# Exercise {number}: your answer")]
    return cell


def _solved_answer(dest: Path, name: str, number: str) -> str:
    solved = nbformat.read(dest / "solved" / f"{name}.ipynb", as_version=4)
    release = nbformat.read(dest / "release" / f"{name}.ipynb", as_version=4)
    (cell,) = [c for c in solved.cells if c.get("id") == _answer_cell(release, number).id]
    return cell.source


@pytest.fixture(scope="module")
def graded(dest, tmp_path_factory) -> tuple[dict, Path]:
    """One class graded in one run: {(student, notebook, exercise): row}, and the output."""
    submitted = tmp_path_factory.mktemp("submitted")
    release = nbformat.read(dest / "release" / f"{SHORT}.ipynb", as_version=4)
    (submitted / "solved").mkdir()
    for name in SPEC:
        nbformat.write(nbformat.read(dest / "solved" / f"{name}.ipynb", as_version=4),
                       submitted / "solved" / f"{name}.ipynb")
    autos = [n for n, ex in SPEC[SHORT].items() if ex.auto]
    one, unit, deleted, raises, loops = autos[-1], autos[1], autos[0], autos[2], autos[3]
    students = {"untouched": release, "one": copy.deepcopy(release),
                "faulty": copy.deepcopy(release)}
    _answer_cell(students["one"], one).source = _solved_answer(dest, SHORT, one)
    faulty = students["faulty"]
    first = SPEC[SHORT][unit].answers[0].name  # given in mm instead of m
    _answer_cell(faulty, unit).source = (_solved_answer(dest, SHORT, unit)
                                         + f"\n{first} = {first} * 1000")
    _answer_cell(faulty, deleted).source = _solved_answer(dest, SHORT, deleted)
    question = SPEC[SHORT][deleted].question
    faulty.cells = [c for c in faulty.cells if f'grader.check("{question}")' not in c.source]
    _answer_cell(faulty, raises).source = "1 / 0"
    _answer_cell(faulty, loops).source = "while True:\n    pass"
    for student, nb in students.items():
        (submitted / student).mkdir()
        nbformat.write(nb, submitted / student / f"{SHORT}.ipynb")
    (submitted / "garbage").mkdir()
    (submitted / "garbage" / f"{SHORT}.ipynb").write_text("my answers are on paper")
    out = tmp_path_factory.mktemp("grades")
    _course("grade", str(submitted), "--assignments", str(dest), "--out",
            str(out / "scores.csv"), "--cell-timeout", str(CELL_TIMEOUT), "--jobs", str(JOBS))
    with (out / "scores.csv").open(encoding="utf-8") as f:
        rows = {(r["student"], r["notebook"], r["exercise"]): r for r in csv.DictReader(f)}
    cases = {"one": one, "unit": unit, "deleted": deleted, "raises": raises, "loops": loops}
    return rows, out, cases


def _rows(rows: dict, student: str, notebook: str = SHORT) -> list[dict]:
    return [r for (s, n, _), r in rows.items() if s == student and n == notebook]


# The spec against the notebooks: no run needed.

def test_every_answer_is_set_by_its_own_solution():
    """Each variable the spec names is bound by a solution cell of its own exercise."""
    for name, exercises in SPEC.items():
        chapter = split_chapter(nbformat.read(ROOT / "notebooks" / f"{name}.ipynb",
                                              as_version=4), exercises)
        for exercise, _, solutions in chapter.exercises:
            code = "\n".join("\n".join(ln for ln in c.source.splitlines()
                                       if not ln.startswith("%%"))
                             for c in solutions if c.cell_type == "code")
            bound = {n.id for n in ast.walk(ast.parse(code))
                     if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Store)}
            missing = {a.name for a in exercise.answers} - bound
            assert not missing, f"{name} {exercise.number}: no solution sets {missing}"


def test_the_prompt_names_each_variable_with_its_unit():
    exercise = next(ex for ex in SPEC[SHORT].values() if ex.auto)
    lines = prompt(exercise).splitlines()[1:]
    assert [ln.split(" = ")[0] for ln in lines] == [a.name for a in exercise.answers]
    assert all(ln.split(" = ")[1].startswith("...  # ") for ln in lines)


# What the build wrote.

def test_release_has_self_checks_and_no_solution(dest):
    for name, exercises in SPEC.items():
        nb = nbformat.read(dest / "release" / f"{name}.ipynb", as_version=4)
        text = "\n".join(c.source for c in nb.cells)
        assert "# Solution " not in text and "<summary>Solution" not in text, name
        tests = nb.metadata["otter"]["tests"]
        for ex in exercises.values():
            if ex.auto:
                assert f'grader.check("{ex.question}")' in text, (name, ex.number)
                assert "hidden=False" in tests[ex.question]
                assert "hidden=True" not in tests[ex.question], f"{name}: hidden tests leaked"
        info = json.loads((dest / "autograder" / f"{name}.json").read_text())
        graded = {e["exercise"]: (e["graded"], e["points"]) for e in info["exercises"]}
        assert set(graded) >= set(exercises)
        for ex in exercises.values():  # a part in words: a manual question, in the release
            if ex.words_points:
                assert graded[f"{ex.number} words"] == ("manual", ex.words_points)
                assert f"**Exercise {ex.number}, in words.**" in text, (name, ex.number)


def test_release_installs_otter_in_colab_before_its_self_checks(dest, monkeypatch):
    """In Colab (which has no otter-grader) the release's first code cell installs the
    locked otter-grader beside sdofkit, and only then does the next cell import otter."""
    import types

    import otter
    from packaging.requirements import Requirement

    for name in SPEC:
        nb = nbformat.read(dest / "release" / f"{name}.ipynb", as_version=4)
        code = [c for c in nb.cells if c.cell_type == "code"]
        assert "colab" in code[0].metadata.get("tags", []), name
        assert code[1].source.splitlines()[1] == "import otter", name
        assert sum("import otter" in c.source for c in code) == 1, name
        calls: list[list[str]] = []
        monkeypatch.setattr(subprocess, "run", lambda cmd, calls=calls, **kw: calls.append(cmd))
        monkeypatch.setitem(sys.modules, "google.colab", types.ModuleType("google.colab"))
        exec(code[0].source, {})
        [cmd] = calls
        wanted = {Requirement(r).name: Requirement(r) for r in cmd[5:]}
        assert cmd[:5] == [sys.executable, "-m", "pip", "install", "-q"], cmd
        assert set(wanted) == {"sdofkit", "otter-grader"}, cmd
        assert str(wanted["otter-grader"].specifier) == f"=={otter.__version__}"
        monkeypatch.undo()


# Grading.

def test_solved_copies_get_full_marks(graded):
    rows, _, _ = graded
    for name in SPEC:
        auto = [r for r in _rows(rows, "solved", name) if r["graded"] == "auto"]
        assert auto, name
        short = [(r["exercise"], r["points"], r["reason"]) for r in auto
                 if float(r["points"]) != float(r["max_points"])]
        assert not short, f"{name}: the course's own solutions fail their tests: {short}"


def test_untouched_release_gets_zero_and_manual_points_stay_empty(graded):
    rows, _, _ = graded
    untouched = _rows(rows, "untouched")
    assert {r["graded"] for r in untouched} == {"auto", "manual"}
    for r in untouched:
        if r["graded"] == "auto":
            assert float(r["points"]) == 0 and "not yet" in r["reason"], r
        else:
            assert r["points"] == "" and int(r["max_points"]) > 0, r


def test_one_answer_filled_in_gets_exactly_its_points(graded):
    rows, _, cases = graded
    for r in _rows(rows, "one"):
        if r["graded"] == "auto":
            expected = float(r["max_points"]) if r["exercise"] == cases["one"] else 0.0
            assert float(r["points"]) == expected, r


def test_wrong_unit_fails_and_shows_the_hint(graded):
    rows, out, cases = graded
    r = rows["faulty", SHORT, cases["unit"]]
    assert float(r["points"]) == float(r["max_points"]) - 1
    assert "factor 1000" in r["reason"] and "SI units" in r["reason"], r
    feedback = (out / "graded" / "faulty" / f"{SHORT}.ipynb").read_text(encoding="utf-8")
    assert "factor 1000" in feedback


def test_each_bad_submission_gets_zero_and_its_reason(graded):
    rows, _, cases = graded
    expected = {"deleted": "check cell", "raises": "raised ZeroDivisionError",
                "loops": f"ran longer than {CELL_TIMEOUT} s"}
    for case, reason in expected.items():
        r = rows["faulty", SHORT, cases[case]]
        assert float(r["points"]) == 0 and reason in r["reason"], (case, r)
    for r in _rows(rows, "garbage"):
        assert r["reason"].startswith("not a notebook"), r
        assert r["points"] == ("0" if r["graded"] == "auto" else ""), r


# The student's repository with the releases (course.py student-repo --assignments).

@pytest.fixture(scope="module")
def self_study(dest, tmp_path_factory) -> Path:
    """The student's repository published with the releases of ``dest``."""
    student = tmp_path_factory.mktemp("self-study") / "sdofkit-student"
    _course("student-repo", str(student), "--assignments", str(dest))
    return student


def test_the_student_repository_carries_the_releases(dest, self_study):
    """Each lecture with exercises is its release, stamped with the digests of its lecture
    and of its answers.toml table; every other file is the plain student's repository's;
    no solution reaches it."""
    from coursetools.releases import KEY, source_digest
    from coursetools.student_repo import student_files

    from . import test_student_repo as plain_checks

    tables = tomllib.loads(subprocess.run(
        ["git", "-C", str(ROOT), "show", "HEAD:coursetools/answers.toml"],
        capture_output=True, check=True, text=True).stdout)
    for name in SPEC:
        published = json.loads((self_study / "notebooks" / f"{name}.ipynb").read_text())
        release = json.loads((dest / "release" / f"{name}.ipynb").read_text())
        assert published == release, name
        lecture = json.loads(subprocess.run(
            ["git", "-C", str(ROOT), "show", f"HEAD:notebooks/{name}.ipynb"],
            capture_output=True, check=True).stdout)
        assert published["metadata"][KEY]["source-sha256"] == source_digest(lecture), name
        assert published["metadata"][KEY]["answers-sha256"] == source_digest(tables[name])
    lectures = {f"notebooks/{name}.ipynb" for name in SPEC}
    plain = student_files()
    assert set(plain) == set(plain_checks.git(self_study, "ls-files").split())
    for path, (content, _) in plain.items():
        if path not in lectures:
            assert (self_study / path).read_bytes() == content, path
    assert ".OTTER_LOG" in (self_study / ".gitignore").read_text().splitlines()
    plain_checks.test_no_solution_reaches_the_student(self_study)
    plain_checks.test_it_holds_what_make_lab_needs_and_no_tests_or_book(self_study)


def test_a_stale_or_incomplete_release_is_refused(dest, tmp_path):
    """A lecture committed after the assignments were built, a tolerance of its answers
    changed since, or a chapter without its release: student-repo refuses, and says to
    rebuild the assignments."""
    from coursetools.student_repo import student_files

    instructor = tmp_path / "instructor"
    subprocess.run(["git", "clone", "--quiet", "--shared", str(ROOT), str(instructor)],
                   check=True)

    def commit_and_refuse(message: str) -> None:
        subprocess.run(["git", "-C", str(instructor), "-c", "user.name=test", "-c",
                        "user.email=test@example.invalid", "commit", "--quiet", "-am",
                        message], check=True)
        with pytest.raises(ValueError, match=rf"releases of {SHORT} .*\(stale\): rebuild "
                                             "the assignments"):
            student_files(instructor, "HEAD", dest)

    path = instructor / "notebooks" / f"{SHORT}.ipynb"
    nb = nbformat.read(path, as_version=4)
    nb.cells.append(nbformat.v4.new_markdown_cell("A remark added after the build."))
    nbformat.write(nb, path)
    commit_and_refuse("a lecture changes")
    # The lecture as built, but a tolerance of its answers changed: stale too.
    subprocess.run(["git", "-C", str(instructor), "reset", "--quiet", "--hard", "HEAD~1"],
                   check=True)
    student_files(instructor, "HEAD", dest)  # as built: accepted
    spec = instructor / "coursetools" / "answers.toml"
    text = spec.read_text(encoding="utf-8")
    first = SPEC[SHORT][next(n for n, ex in SPEC[SHORT].items() if ex.auto)].answers[0].name
    line = next(x for x in text.splitlines() if f'name = "{first}"' in x)
    spec.write_text(text.replace(line, line.replace(" }", ", rtol = 0.5 }")), encoding="utf-8")
    commit_and_refuse("a tolerance changes")
    partial = tmp_path / "partial"
    shutil.copytree(dest / "release", partial / "release")
    (partial / "release" / f"{SHORT}.ipynb").unlink()
    with pytest.raises(ValueError, match=f"no release of {SHORT}: rebuild the assignments"):
        student_files(ROOT, "HEAD", partial)


def test_a_student_alone_gets_the_hint_and_not_the_answer(dest, self_study, tmp_path,
                                                          monkeypatch):
    """The release as a student runs it, without an instructor, in a clone of the student's
    repository, from its ``notebooks/``: the self-check of an answer in mm says "not yet"
    with the hint, and prints neither the value nor its slip; otter's log stays untracked."""
    from nbclient import NotebookClient

    clone = tmp_path / "mine"
    subprocess.run(["git", "clone", "--quiet", str(self_study), str(clone)], check=True)
    for name in ("MPLBACKEND", "SDOFKIT_STATIC"):  # as a student's kernel starts
        monkeypatch.delenv(name, raising=False)
    unit = [n for n, ex in SPEC[SHORT].items() if ex.auto][1]
    exercise = SPEC[SHORT][unit]
    first = exercise.answers[0].name
    path = clone / "notebooks" / f"{SHORT}.ipynb"  # otter.Notebook reads its tests from it
    nb = nbformat.read(path, as_version=4)
    _answer_cell(nb, unit).source = (_solved_answer(dest, SHORT, unit)
                                     + f"\n{first} = {first} * 1000\nprint({first})")
    check = next(i for i, c in enumerate(nb.cells)
                 if f'grader.check("{exercise.question}")' in c.source)
    nb.cells = nb.cells[:check + 1]  # the rest of the chapter is not needed
    nbformat.write(nb, path)  # as the student's JupyterLab saves it
    NotebookClient(nb, timeout=120, kernel_name="python3",
                   resources={"metadata": {"path": str(path.parent)}}).execute()
    printed = "".join(o.get("text", "") for o in nb.cells[check - 1].outputs).strip()
    shown = json.dumps([o.get("data", o.get("text", "")) for o in nb.cells[check].outputs])
    assert "not yet" in shown and "factor 1000" in shown, shown[:2000]
    wrong = float(printed.splitlines()[-1])  # the value printed after the answer cell
    for value in (wrong, wrong / 1000):
        assert f"{value:.3g}" not in shown and f"{value:.4f}" not in shown, shown[:2000]
    assert (path.parent / ".OTTER_LOG").is_file()
    status = subprocess.run(["git", "-C", str(clone), "status", "--porcelain"],
                            capture_output=True, text=True, check=True).stdout.split("\n")
    assert [line for line in status if line] == [f" M notebooks/{SHORT}.ipynb"], status


def test_release_notebook_for_the_student_repository():
    """coursetools.student_repo's hook: one lecture's release, from a notebook's content."""
    from coursetools.assignments import release_notebook

    name = min(SPEC, key=lambda n: n)  # chapter 1: the quickest to run
    path = ROOT / "notebooks" / f"{name}.ipynb"
    nb = release_notebook(path, json.loads(path.read_text(encoding="utf-8")))
    text = "\n".join(c.source for c in nb.cells)
    assert "# Solution " not in text and "<summary>Solution" not in text
    for ex in SPEC[name].values():
        if ex.auto:
            assert f'grader.check("{ex.question}")' in text
            assert "hidden=False" in nb.metadata["otter"]["tests"][ex.question]


@pytest.mark.parametrize("slip", ["2pi", "1000", "100", "kmh", "degrees", "sign", "percent",
                                  "g", "quadrant"])
def test_each_slip_is_named_and_the_value_is_not(slip):
    """A self-check run on the answer after one slip: "not yet", the slip's hint, no number."""
    from coursetools.selfchecks import MISTAKES, QUADRANT, Answer, check_source

    answer = Answer("x", "the quantity", "m", mistakes=(slip,))
    expected = 1.2345
    env = {"__name__": "check"}
    exec(check_source("ex1_1", answer, expected, hidden=False).split('"""', 2)[2], env)
    check = env["test_ex1_1_x"]
    check({"x": expected * 1.001})  # within the tolerance: no exception
    wrong = {"quadrant": expected + math.pi, "sign": -expected}.get(
        slip, expected * (MISTAKES[slip][0] if slip in MISTAKES else 1))
    with pytest.raises(AssertionError) as failed:
        check({"x": wrong})
    hint = QUADRANT if slip == "quadrant" else MISTAKES[slip][1].format(unit="m")
    assert str(failed.value) == f"not yet: x is {hint}"
    for value in (expected, wrong):
        assert f"{value:.3g}" not in str(failed.value), failed.value
        assert f"{abs(value):.2f}" not in str(failed.value), failed.value
    with pytest.raises(AssertionError, match="not yet: x is not the quantity"):
        check({"x": expected * 1.5})


def test_the_students_book_offers_the_releases(dest, tmp_path):
    """The student's book with ``SDOFKIT_ASSIGNMENTS`` (``make book-student ASG=...``)
    offers the releases as its downloadable lectures, and the student's edition elsewhere
    (book/_ext/editions.py, at the end of the build: called here as Sphinx calls it, on a
    ``_sources/`` folder, without building a book); a stale build fails it."""
    from types import SimpleNamespace

    import editions  # book/_ext, on the path coursetools.assignments sets

    html = tmp_path / "html"
    (html / "_sources").mkdir(parents=True)
    for name in (f"{SHORT}.ipynb", "index.ipynb"):
        shutil.copy(ROOT / "notebooks" / name, html / "_sources" / name)
    config = SimpleNamespace(sdofkit_edition="student", sdofkit_assignments=str(dest))
    app = SimpleNamespace(outdir=str(html), srcdir=str(ROOT / "notebooks"), config=config)
    editions._on_build_finished(app, None)
    offered = json.loads((html / "_sources" / f"{SHORT}.ipynb").read_text())
    assert offered == json.loads((dest / "release" / f"{SHORT}.ipynb").read_text())
    home = json.loads((html / "_sources" / "index.ipynb").read_text())
    assert home == editions.without_solutions(
        json.loads((ROOT / "notebooks" / "index.ipynb").read_text()))
    edited = tmp_path / "notebooks"  # the book's sources, a lecture edited since the build
    edited.mkdir()
    for path in (ROOT / "notebooks").glob("*.ipynb"):
        shutil.copy(path, edited)
    nb = nbformat.read(edited / f"{SHORT}.ipynb", as_version=4)
    nb.cells.append(nbformat.v4.new_markdown_cell("A remark added after the build."))
    nbformat.write(nb, edited / f"{SHORT}.ipynb")
    with pytest.raises(ValueError, match=r"\(stale\): rebuild the assignments"):
        editions._on_build_finished(SimpleNamespace(outdir=str(html), srcdir=str(edited),
                                                    config=config), None)
    with pytest.raises(ValueError, match=r"\(stale\)"):  # and at once, before any page
        editions._check_edition(SimpleNamespace(srcdir=str(edited)), config)
    editions._check_edition(app, config)  # the build's own notebooks: no error
