"""The student's repository: the course without its solutions, as a git repository of its own.

``python3 course.py student-repo DEST`` (``make student-repo DEST=...``) runs this module in
the course's environment. It reads the instructor's repository at a commit (``HEAD`` by
default: what is committed, never another engineer's unsaved work) and writes to DEST

- the student's edition of every notebook in ``notebooks/`` (``student_notebook``: every
  cell tagged ``solution`` left out, by the rule of the student's book,
  ``book/_ext/editions.py``), with the reference pages the home page links to and the
  course's matplotlib style; with ``--assignments ASG`` (the DEST of ``course.py
  assignments``), each lecture with exercises in ``coursetools/answers.toml`` is instead its
  release, ``ASG/release/NN_name.ipynb``: self-checks that say "right" or "not yet" with a
  hint, and no solutions, for a student who studies alone. A release must have been built
  from the very notebook of the commit published (``coursetools.releases``, by digest);
  a stale one is refused. Either way no notebook runs here (the releases are read as built);
- ``sdofkit/``, the lock, ``pyproject.toml``, ``environment.yml``, ``binder/``,
  ``.jupyterlab/``, ``course.py`` and the licences, as they are: what ``make lab``,
  ``python3 course.py setup`` and ``update`` need, and what Binder and a hub's image are
  built from;
- a student's ``Makefile``, ``README.md`` and ``.gitignore`` (``coursetools/student/``).

No test, no book source, no instructor's tool. DEST becomes a git repository (``git init``
the first time); each run that changes something makes one commit, and a run that changes
nothing makes none, so the class's repository reads as a list of the instructor's updates.
A DEST with uncommitted changes is refused: nothing there is overwritten.
"""

from __future__ import annotations

import argparse
import importlib.util
import io
import json
import os
import subprocess
import sys
import tarfile
import tomllib
from pathlib import Path
from types import ModuleType

from coursetools.releases import release_notebooks

ROOT = Path(__file__).resolve().parents[1]
TEMPLATES = Path(__file__).resolve().parent / "student"
# Copied as committed. Paths are the instructor's repository's; folders are taken whole.
COPIED = (
    "sdofkit", "binder", ".jupyterlab", "requirements-lock.txt", "pyproject.toml",
    "environment.yml", "course.py", "LICENSE", "LICENSE-CONTENT", "notebooks/matplotlibrc",
    # the reference pages the home page links to, and what they read
    "notebooks/reference/glossary.md", "notebooks/reference/bibliography.md",
    "notebooks/reference/references.bib", "notebooks/reference/notation.csv",
)
NOTEBOOKS = "notebooks"  # its *.ipynb (not its subfolders) become the student's edition
SPEC = "coursetools/answers.toml"  # the chapters with exercises: those that have a release
# The student's own versions of these (coursetools/student/<name> -> DEST/<path>).
WRITTEN = {"README.md": "README.md", "Makefile": "Makefile", "gitignore": ".gitignore"}
# Commits made here name this author unless git is configured (CI's root is not).
AUTHOR = ("sdofkit course", "course@sdofkit-course.invalid")


def _editions() -> ModuleType:
    """book/_ext/editions.py, the one rule of what a solution is (not a package: loaded)."""
    spec = importlib.util.spec_from_file_location(
        "editions", ROOT / "book" / "_ext" / "editions.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


editions = _editions()


def student_notebook(nb: dict) -> dict:
    """The student's edition of a lecture notebook: every solution cell left out.

    The rule is the student's book's (``editions.without_solutions``: a cell tagged
    ``solution``, code or markdown). This is the one place the repository's notebooks are
    transformed, so that a release with self-checks can replace it.

    Parameters
    ----------
    nb : dict
        The instructor's notebook (nbformat 4); changed in place.

    Returns
    -------
    dict
        ``nb`` without its solutions.
    """
    return editions.without_solutions(nb)


def _git(repo: Path, *args: str, **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run(["git", "-C", str(repo), *args], check=True, **kwargs)


def _text(repo: Path, *args: str) -> str:
    return _git(repo, *args, capture_output=True, text=True).stdout.strip()


def committed_files(source: Path, rev: str, paths: list[str]) -> dict[str, tuple[bytes, int]]:
    """Path -> (content, mode) of each file under ``paths`` in ``source`` at ``rev``."""
    archive = _git(source, "archive", "--format=tar", rev, "--", *paths,
                   capture_output=True).stdout
    files = {}
    with tarfile.open(fileobj=io.BytesIO(archive)) as tar:
        for member in tar.getmembers():
            if member.isfile():
                files[member.name] = (tar.extractfile(member).read(), member.mode)
    return files


def _course_config(pyproject: bytes) -> dict:
    return tomllib.loads(pyproject.decode("utf-8"))["tool"]["sdofkit-course"]


def student_readme(config: dict) -> str:
    """The student's README, with the repository to clone from ``[tool.sdofkit-course]``."""
    text = (TEMPLATES / "README.md").read_text(encoding="utf-8")
    repository = config["student-repository"] or "ADDRESS-YOUR-INSTRUCTOR-GIVES"
    return text.replace("{{repository}}", repository).replace(
        "{{folder}}", repository.rstrip("/").rsplit("/", 1)[-1].removesuffix(".git"))


def _releases(committed: dict[str, tuple[bytes, int]],
              assignments: Path | None) -> dict[str, dict]:
    """File name -> release notebook for each chapter of the committed ``answers.toml``
    (none without ``assignments``), checked against the committed lectures."""
    if assignments is None:
        return {}
    lectures = {path.rsplit("/", 1)[1]: json.loads(content)
                for path, (content, _) in committed.items()
                if path.startswith(NOTEBOOKS + "/") and path.count("/") == 1
                and path.endswith(".ipynb")}
    spec = tomllib.loads(committed[SPEC][0].decode("utf-8"))
    return release_notebooks(assignments, lectures, spec)


def student_files(source: Path = ROOT, rev: str = "HEAD",
                  assignments: Path | None = None) -> dict[str, tuple[bytes, int]]:
    """Every file of the student's repository: path -> (content, mode).

    Parameters
    ----------
    source : Path, optional
        The instructor's repository (default: this one).
    rev : str, optional
        The instructor's commit to publish (default ``HEAD``).
    assignments : Path, optional
        The DEST of ``course.py assignments``: its releases replace the student's edition
        of their lectures (``coursetools.releases.release_notebooks``, which refuses a
        stale one with a ``ValueError``). Default: the student's edition everywhere.

    Returns
    -------
    dict
        Path in the student's repository -> (content, mode).
    """
    committed = committed_files(source, rev, [*COPIED, NOTEBOOKS,
                                              *([SPEC] if assignments else [])])
    releases = _releases(committed, assignments)
    files = {}
    for path, (content, mode) in committed.items():
        folder, name = path.rsplit("/", 1) if "/" in path else ("", path)
        if folder == NOTEBOOKS and name.endswith(".ipynb"):
            nb = releases.get(name) or student_notebook(json.loads(content))
            # nbformat's own layout, so that a notebook's diff shows the cells that changed
            text = json.dumps(nb, sort_keys=True, indent=1, ensure_ascii=False)
            text += "\n" if content.endswith(b"\n") else ""
            files[path] = (text.encode("utf-8"), mode)
        elif any(path == p or path.startswith(p + "/") for p in COPIED):
            files[path] = (content, mode)
    config = _course_config(files["pyproject.toml"][0])
    for name, path in WRITTEN.items():
        text = (student_readme(config) if name == "README.md" else
                (TEMPLATES / name).read_text(encoding="utf-8"))
        files[path] = (text.encode("utf-8"), 0o644)
    return files


def _write_tree(dest: Path, files: dict[str, tuple[bytes, int]]) -> None:
    """Make DEST's tracked files exactly ``files``: others deleted, changed ones rewritten."""
    for path in _text(dest, "ls-files", "-z").split("\0"):
        if path and path not in files:
            (dest / path).unlink(missing_ok=True)
    for path, (content, mode) in files.items():
        target = dest / path
        target.parent.mkdir(parents=True, exist_ok=True)
        if not target.exists() or target.read_bytes() != content:
            target.write_bytes(content)
        target.chmod(0o755 if mode & 0o111 else 0o644)


def _identity(source: Path) -> list[str]:
    """``-c user.name=... -c user.email=...``: the instructor's, or AUTHOR if git has none."""
    args = []
    for key, fallback in zip(("user.name", "user.email"), AUTHOR, strict=True):
        found = subprocess.run(["git", "-C", str(source), "config", key],
                               capture_output=True, text=True).stdout.strip()
        args += ["-c", f"{key}={found or fallback}"]
    return args


def default_message(source: Path, rev: str, first: bool) -> str:
    """The commit's message: the instructor's commit it was made from, and its subject."""
    sha, subject = _text(source, "log", "-1", "--format=%h%x00%s", rev).split("\0", 1)
    if first:
        return f"The course for students, from the instructor's {sha}\n\n{subject}\n"
    return f"Course update from the instructor's {sha}: {subject}\n"


def student_repo(dest: Path, source: Path = ROOT, rev: str = "HEAD",
                 message: str | None = None, assignments: Path | None = None) -> str | None:
    """Write the student's repository into ``dest`` and commit it.

    Parameters
    ----------
    dest : Path
        An empty or missing folder (made a git repository), or an earlier student's
        repository (a clone of the published one, say) without uncommitted changes.
    source : Path, optional
        The instructor's repository (default: this one).
    rev : str, optional
        The instructor's commit to publish (default ``HEAD``).
    message : str, optional
        The commit's message (default: ``default_message``).
    assignments : Path, optional
        The DEST of ``course.py assignments``, whose releases (self-checks, no solutions)
        become the lectures with exercises (see ``student_files``).

    Returns
    -------
    str or None
        The new commit's hash, or None when nothing changed (no commit is made).
    """
    dest = Path(dest).resolve()
    files = student_files(source, rev, assignments)
    first = not (dest / ".git").exists()
    if first:
        if dest.exists() and any(dest.iterdir()):
            raise ValueError(f"dest must be empty or a student's repository, got {dest} "
                             "(not a git repository, not empty)")
        branch = _course_config(files["pyproject.toml"][0])["student-branch"]
        dest.mkdir(parents=True, exist_ok=True)
        _git(dest, "init", "--quiet", "--initial-branch", branch)
    elif _text(dest, "status", "--porcelain"):
        raise ValueError(f"dest has uncommitted changes, which this would overwrite: {dest} "
                         "(commit or discard them first)")
    _write_tree(dest, files)
    _git(dest, "add", "--all")
    if subprocess.run(["git", "-C", str(dest), "diff", "--cached", "--quiet"]).returncode == 0:
        return None
    _git(dest, *_identity(source), "commit", "--quiet", "--file", "-",
         input=message or default_message(source, rev, first), text=True)
    return _text(dest, "rev-parse", "HEAD")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("dest", type=Path, help="the student's repository (made if missing)")
    parser.add_argument("--rev", default="HEAD", help="the instructor's commit (HEAD)")
    parser.add_argument("-m", "--message", help="the commit's message (default: the "
                        "instructor's commit and its subject)")
    parser.add_argument("--assignments", type=Path, metavar="ASG", help="the DEST of "
                        "course.py assignments: its releases, with self-checks, become the "
                        "lectures (built from the same commit, or refused)")
    args = parser.parse_args(argv)
    try:
        commit = student_repo(args.dest, ROOT, args.rev, args.message, args.assignments)
    except (ValueError, subprocess.CalledProcessError) as error:
        parser.error(str(error))
    dest = args.dest.resolve()
    if commit is None:
        print(f"student-repo: {dest} is up to date: no commit")
    else:
        count = _text(dest, "rev-list", "--count", "HEAD")
        print(f"student-repo: {dest}: commit {commit[:12]} ({count} in its history)")
        print(_text(dest, "show", "--shortstat", "--format=%s", "HEAD"))
    if not _course_config((dest / "pyproject.toml").read_bytes())["student-repository"]:
        print("student-repo: pyproject.toml's student-repository is empty: set it to where "
              "you publish this (e.g. git -C DEST push), so that the student's book, "
              "hub-link --student, the README and the Colab cell point there",
              file=sys.stderr)
    return 0


if __name__ == "__main__":
    os.environ.setdefault("GIT_TERMINAL_PROMPT", "0")
    sys.exit(main())
