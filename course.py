"""Set up the course and run it with Python alone: the route for Windows and macOS without make.

    python course.py lab      create .venv from the lock (first time only), open the course
    python course.py test     run every test, as `make test` does (`test unit` for one part)
    python course.py book     build the static book into book/_build/html (needs npm)
    python course.py book-student   the same without solutions, into book/_build/student/html
    python course.py book-print     the student's book as one page and a PDF (Chromium)
    python course.py setup    only create or update .venv
    python course.py lock     refresh requirements-lock.txt after a change to pyproject.toml
    python course.py hub-link --hub https://hub.example.org --notebook 04_free_vibration
                              the nbgitpuller link that opens a lecture on a class's JupyterHub
    python course.py update   (in a student's copy) bring in the instructor's new commits,
                              keeping your own work
    python course.py student-repo DEST   the course without solutions, as a git repository
                              (--assignments ASG: with ASG's self-checks)
    python course.py dist     sdofkit's wheel and sdist, into dist/
    python course.py assignments DEST   the exercises as otter-grader assignments: DEST/release
                              (self-checks), DEST/solved, DEST/autograder (hidden tests)
    python course.py grade SUBMITTED --assignments DEST --out scores.csv
                              grade SUBMITTED/<student>/NN_name.ipynb for every student

On Windows write ``py course.py lab``, on macOS ``python3 course.py lab``. ``--dry-run``
prints the commands without running them; ``--venv DIR`` uses another environment folder,
``--active`` the one this Python runs in (conda's, made from environment.yml) as it is.
The Makefile calls this script for `make env`, `make lab`, `make lock` and the book's
JavaScript, so both routes install the same locked versions and start JupyterLab the same
way; `tests/test_environment.py` checks that the test and book commands here are the
Makefile's. Only the standard library is used: the script runs before anything is
installed.
"""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import os
import shlex
import shutil
import signal
import subprocess
import sys
import sysconfig
import time
import tomllib
from pathlib import Path
from urllib.parse import urlencode, urlsplit

ROOT = Path(__file__).resolve().parent
# The upstream course's repositories (with the solutions, and the students' copy without):
# hub-link warns while pyproject.toml still names the one a link pulls.
UPSTREAM_REPOSITORY = "https://github.com/sdofkit-course/sdofkit-course"
UPSTREAM_STUDENT_REPOSITORY = "https://github.com/sdofkit-course/sdofkit-course-student"
LOCK = "requirements-lock.txt"
EXTRAS = "lab,test,book"
HOME_PAGE = "notebooks/index.ipynb"
LAB_SETTINGS = ".jupyterlab"  # settings overrides for this server (the news prompt, updates)
STAMP = ".sdofkit-installed"
TESTED_PYTHONS = ((3, 11), (3, 13))  # the lowest and highest Python the course is tested on
UV = "uv==0.13.15"  # the tool that writes the lock (maintainers only)
LOCK_PLATFORMS = (  # uv's names of the systems the lock must have wheels for
    "x86_64-pc-windows-msvc", "aarch64-apple-darwin", "x86_64-apple-darwin",
    "x86_64-manylinux_2_28", "aarch64-manylinux_2_28",
)
# Some machines' pip configuration names local package folders that do not exist; pip
# warns about each for every package. Those lines only are dropped from pip's output.
PIP_NOISE = "WARNING: Location 'file:"

# The parts of `make test`, in its order, each with the commands of its Makefile target.
# {py} is the environment's Python, {bin} its scripts folder.
PYTEST = "{py} -m pytest -p no:cacheprovider"
XDIST = "-n auto --dist loadfile"  # every core; a file's tests (a notebook's cells) on one
PARTS = {
    "lint": ["{bin}/ruff check sdofkit tests benchmarks notebooks book/conf.py book/_ext"
             " book/print_pdf.py course.py coursetools"],
    "unit": [f"{PYTEST} {XDIST} tests --ignore=tests/integration --doctest-modules sdofkit"],
    "nbval": [
        f"{PYTEST} {XDIST} --nbval notebooks --nbval-sanitize-with tests/nbval_sanitize.cfg",
    ],
    "book": ["{bin}/sphinx-build -W --keep-going -q -b html -c book notebooks book/_build/html"],
    "book-student": ["{bin}/sphinx-build -M clean notebooks book/_build/student/",
                     "{bin}/sphinx-build -W --keep-going -q -b html -t student -c book notebooks"
                     " book/_build/student/html"],
    "book-print": [
        "{bin}/sphinx-build -W --keep-going -q -b singlehtml -t student"
        " -d book/_build/student/html/.doctrees -c book notebooks book/_build/student/print",
        "{py} book/print_pdf.py book/_build/student/print",
    ],
    "book-test": [
        f"{PYTEST} tests/integration/test_book_offline.py tests/integration/test_book_browser.py"
        " tests/integration/test_books.py tests/integration/test_book_references.py"
        " tests/integration/test_book_launch.py tests/integration/test_book_links.py"
    ],
    "browser": [
        f"{PYTEST} tests/integration/test_lab_browser.py"
        " tests/integration/test_forced_explorer_browser.py tests/integration/test_lab_start.py"
        " tests/integration/test_yielding_explorer_browser.py"
    ],
    # The class route end to end: the student repository, sdofkit's wheel on its own,
    # updates that keep a student's work, a real JupyterHub, the assignments and their grading.
    "class": [f"{PYTEST} tests/integration/classroom"],
}
BOOK_OUT = Path("book/_build/html")
BOOK_OUTS = {"book": BOOK_OUT, "book-student": Path("book/_build/student/html"),
             "book-print": Path("book/_build/student/print")}

# MathJax, require.js and the widget manager, copied from book/node_modules beside the book
# so that a built page needs no CDN: (source in node_modules, destination in _vendor).
NPM_STAMP = Path("book/node_modules/.sdofkit-installed")
VENDOR = Path("book/_vendor")
VENDOR_STAMP = VENDOR / ".copied"
VENDOR_COPIES = (
    ("mathjax/es5/tex-chtml.js", "mathjax/tex-chtml.js"),  # TeX to HTML, fonts, extensions
    ("mathjax/es5/output/chtml/fonts/woff-v2", "mathjax/output/chtml/fonts/woff-v2"),
    ("mathjax/es5/input/tex/extensions", "mathjax/input/tex/extensions"),
    ("mathjax/es5/ui", "mathjax/ui"),
    ("mathjax/LICENSE", "mathjax/LICENSE"),
    ("requirejs/require.js", "require.js"),
    ("@jupyter-widgets/html-manager/dist/embed-amd.js", "embed-amd.js"),
)


class Runner:
    """Runs (or, with ``dry_run``, only prints) commands from the course's root folder.

    ``venv`` is the environment folder; ``None`` means the environment of the Python that
    runs this script (an activated conda environment), which is used as it is.
    """

    def __init__(self, venv: str | None, dry_run: bool = False):
        self.dry_run = dry_run
        if venv is None:
            self.venv = None
            self.bin = Path(sysconfig.get_path("scripts"))
            self.python = Path(sys.executable)
            return
        self.venv = Path(venv)
        self.bin = self.venv / ("Scripts" if os.name == "nt" else "bin")
        self.python = self.bin / ("python.exe" if os.name == "nt" else "python")

    def expand(self, command: str) -> list[str]:
        """A command of PARTS as an argument list for this environment."""
        paths = {"py": self.python.as_posix(), "bin": self.bin.as_posix()}  # may hold spaces
        words = [word.format(**paths) for word in shlex.split(command)]
        if os.name == "nt" and not words[0].endswith(".exe"):
            words[0] += ".exe"  # ruff.exe, sphinx-build.exe in the environment's Scripts
        return words

    def run(self, cmd: list[str], quiet_pip: bool = False) -> int:
        print("$ " + shlex.join(cmd), flush=True)
        if self.dry_run:
            return 0
        exe = cmd[0]  # a path in the environment, or a program on PATH (npm is npm.cmd)
        exe = os.path.normpath(exe) if "/" in exe else shutil.which(exe) or exe
        if not quiet_pip:
            return subprocess.call([exe, *cmd[1:]])
        proc = subprocess.Popen([exe, *cmd[1:]], text=True, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT)
        for line in proc.stdout:
            if not line.startswith(PIP_NOISE):
                print(line, end="", flush=True)
        return proc.wait()

    def check(self, cmd: list[str], **kwargs) -> None:
        if self.run(cmd, **kwargs) != 0:
            sys.exit(f"course.py: failed: {shlex.join(cmd)}")


def lock_digest() -> str:
    """What the environment is built from: the lock and the package's own metadata."""
    digest = hashlib.sha256()
    for name in (LOCK, "pyproject.toml"):
        digest.update(Path(name).read_bytes())
    return digest.hexdigest()


#: Held while an environment's editable install of sdofkit runs (it writes sdofkit.egg-info
#: into this folder): CI sets up two Pythons' environments at once, and the second waits here.
SETUP_LOCK = ROOT / ".sdofkit-setup.lock"
SETUP_LOCK_STALE = 600.0  # s: a lock this old was left by a setup that was killed


@contextlib.contextmanager
def one_editable_install_at_a_time(lock: Path = SETUP_LOCK, poll: float = 0.5):
    """Hold ``lock`` (created exclusively, so on every system) while the body runs."""
    while True:
        try:
            fd = os.open(lock, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
            break
        except FileExistsError:
            try:
                if time.time() - lock.stat().st_mtime > SETUP_LOCK_STALE:
                    lock.unlink()  # a killed setup's; the next try takes it
                    continue
            except FileNotFoundError:
                continue
            time.sleep(poll)
    try:
        yield
    finally:
        os.close(fd)
        lock.unlink(missing_ok=True)


def setup(r: Runner) -> None:
    """Create the environment and install exactly the lock into it, unless it is current."""
    if r.venv is None:
        return  # the active environment is the user's: environment.yml made it from the lock
    stamp = r.venv / STAMP
    if stamp.exists() and stamp.read_text().strip() == lock_digest():
        stamp.touch()  # make compares times: the environment is up to date
        return
    if not r.python.exists():
        print(f"== creating {r.venv} with Python {sys.version.split()[0]}", flush=True)
        r.check([sys.executable, "-m", "venv", r.venv.as_posix()])
    start = time.monotonic()
    pip = [r.python.as_posix(), "-m", "pip", "install", "--quiet"]
    print(f"== installing the locked versions ({LOCK}) into {r.venv}: 1 to 3 minutes the "
          "first time (more on a slow network), in three stages", flush=True)
    os.environ["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"  # the lock decides pip's version
    packages = sum(1 for line in Path(LOCK).read_text().splitlines()
                   if "==" in line and not line.lstrip().startswith("#"))
    stages = (  # (what, command, whether it writes into this folder: one at a time)
        ("pip", [*pip, "--constraint", LOCK, "pip"], False),
        (f"the lock ({packages} packages)", [*pip, "--requirement", LOCK], False),
        # The package itself, editable so that the notebooks see the working copy. The lock
        # has installed its requirements and the build backend (setuptools) already.
        ("sdofkit", [*pip, "--no-deps", "--no-build-isolation", "--editable", "."], True),
    )
    for number, (what, cmd, here) in enumerate(stages, 1):
        stage_start = time.monotonic()
        print(f"== [{number}/{len(stages)}] installing {what} ...", flush=True)
        with one_editable_install_at_a_time() if here and not r.dry_run else \
                contextlib.nullcontext():
            r.check(cmd, quiet_pip=True)
        if not r.dry_run:
            print(f"== [{number}/{len(stages)}] {what}: done in "
                  f"{time.monotonic() - stage_start:.0f} s", flush=True)
    if not r.dry_run:
        stamp.write_text(lock_digest() + "\n")
        print(f"== {r.venv} is ready ({time.monotonic() - start:.0f} s)", flush=True)


# What the student's terminal shows besides the address and how to stop: only what is worth
# reading. Each option stops one message of the servers' own that says nothing to a student:
LAB_QUIET = (
    # jupyter-lsp looks for some twenty language servers at every start and lists those
    # missing ("Skipped non-installed server(s): ..."); the course uses none.
    "--LanguageServerManager.autodetect=False",
    # ipykernel warns at every kernel's start that it "is running over TCP without
    # encryption": the server gives each kernel CurveZMQ keys (ipykernel's kernel spec
    # declares it supports them; pyzmq's wheels and conda-forge's have CurveZMQ), so the
    # kernel's traffic on 127.0.0.1 is encrypted.
    "--KernelManager.transport_encryption=auto",
    # No websocket pings on a server the student's own browser talks to on 127.0.0.1. With
    # pings, jupyter_server hands Tornado (6.5 and later) its interval and time-out in
    # milliseconds, which Tornado reads as seconds: "The websocket_ping_timeout (90000)
    # cannot be longer than the websocket_ping_interval (30000)" at the first connection,
    # whatever non-zero values are set; and on a loaded machine a pong that came late
    # closed kernels' connections ("WebSocket ping timeout", issue 20). On 127.0.0.1 a
    # closed tab still closes its socket. tests/test_class.py checks each option against
    # the locked server.
    "--ServerApp.websocket_ping_interval=0",
    "--ServerApp.websocket_ping_timeout=0",
)


def lab_command(python: str, root: Path = ROOT) -> list[str]:
    """The JupyterLab server of `make lab`: it opens the course's home page, asks nothing.

    The settings in .jupyterlab/ switch off the news prompt; the server neither fetches
    news nor checks for a newer JupyterLab (the lock decides which one the course uses),
    and prints only what a student needs (LAB_QUIET).
    """
    cmd = [
        python, "-m", "jupyterlab",
        f"--ServerApp.root_dir={root}",
        f"--LabApp.default_url=/lab/tree/{HOME_PAGE}",
        f"--LabApp.app_settings_dir={ROOT / LAB_SETTINGS}",
        "--LabApp.news_url=None",
        "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
        *LAB_QUIET,
    ]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        cmd.append("--ServerApp.allow_root=True")
    return cmd


def trust_command(python: str, root: Path = ROOT) -> list[str]:
    """Sign the course's own notebooks as trusted, as ``jupyter trust`` does.

    A notebook from a fresh clone (or changed by ``git pull``) has no signature in the
    student's notary, so the server logged "Notebook ... is not trusted" at every opening,
    and JupyterLab showed its stored outputs sanitised. These are the course's notebooks in
    ``notebooks/`` (not its subfolders, nor any other folder); a student's own edits are
    signed by the server anyway when saved after running.
    """
    return [python, "-m", "jupyter", "trust",
            *sorted(p.relative_to(root).as_posix() for p in (root / "notebooks").glob("*.ipynb"))]


def lab(r: Runner, extra: list[str]) -> int:
    setup(r)
    trust = trust_command(str(r.python))
    print(f"== trusting the course's {len(trust) - 4} notebooks (jupyter trust)", flush=True)
    if r.dry_run:
        print("$ " + shlex.join(trust), flush=True)
    else:
        signed = subprocess.run(trust, capture_output=True, text=True)
        if signed.returncode:  # not fatal: the notebooks open untrusted, as before
            print(signed.stdout + signed.stderr, end="", flush=True)
    print(f"== opening {HOME_PAGE} in JupyterLab (press Ctrl-C twice here to stop it)")
    cmd = lab_command(str(r.python)) + extra
    print("$ " + shlex.join(cmd), flush=True)
    if r.dry_run:
        return 0
    server = subprocess.Popen(cmd)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))  # stopped from outside
    interrupted = False
    try:
        while True:
            try:
                status = server.wait()
                return 0 if interrupted else status  # stopped by the student: no error
            except KeyboardInterrupt:  # the server got the same Ctrl-C: it confirms, stops
                interrupted = True
    finally:
        if server.poll() is None:
            server.terminate()
            server.wait()


def stale(target: Path, *sources: Path) -> bool:
    return not target.exists() or any(s.stat().st_mtime > target.stat().st_mtime
                                      for s in sources)


def book_assets(r: Runner) -> None:
    """npm ci (versions from book/package-lock.json), then copy what the book serves."""
    if stale(NPM_STAMP, Path("book/package.json"), Path("book/package-lock.json")):
        r.check(["npm", "ci", "--prefix", "book", "--no-audit", "--no-fund", "--loglevel=error"])
        if not r.dry_run:
            NPM_STAMP.touch()
    if r.dry_run or stale(VENDOR_STAMP, NPM_STAMP):
        print(f"== copying MathJax, require.js and the widget manager into {VENDOR}")
        if r.dry_run:
            return
        shutil.rmtree(VENDOR, ignore_errors=True)
        for source, destination in VENDOR_COPIES:
            src, dst = Path("book/node_modules", source), VENDOR / destination
            dst.parent.mkdir(parents=True, exist_ok=True)
            (shutil.copytree if src.is_dir() else shutil.copyfile)(src, dst)
        VENDOR_STAMP.touch()


def run_part(r: Runner, part: str) -> int:
    if part in BOOK_OUTS:
        book_assets(r)
    status = 0
    for command in PARTS[part]:
        status = status or r.run(r.expand(command))
    if part in BOOK_OUTS and status == 0 and not r.dry_run:
        out = BOOK_OUTS[part]
        size = sum(f.stat().st_size for f in out.rglob("*") if f.is_file())
        print(f"{part}: {out.as_posix()}/index.html ({size / 1e6:.0f} MB)")
    return status


def test(r: Runner, parts: list[str]) -> int:
    """Every part runs even when an earlier one fails; each reports its wall time."""
    setup(r)
    failed = []
    for part in parts or list(PARTS):
        start = time.monotonic()
        status = run_part(r, part)
        failed += [part] if status else []
        print(f"== {part}: {'FAILED' if status else 'passed'} in "
              f"{time.monotonic() - start:.0f} s", flush=True)
    print(f"course.py test: failed: {' '.join(failed)}" if failed else
          "course.py test: every part passed")
    return 1 if failed else 0


def lock(r: Runner, upgrade: bool) -> None:
    """Resolve pyproject.toml's ranges into exact versions, one set for every Python and system.

    ``fewest`` keeps one version of each package for every supported Python (the oldest
    decides), so every student gets the environment that CI tested. Then uv checks that
    every locked package has a wheel for each system students use, at the lowest and the
    highest tested Python, so that nothing is compiled on a student's machine.
    """
    if not r.python.exists():
        r.check([sys.executable, "-m", "venv", r.venv.as_posix()])
    py = r.python.as_posix()  # uv goes into the course's environment (not into the lock)
    r.check([py, "-m", "pip", "install", "--quiet", UV], quiet_pip=True)
    r.check([py, "-m", "uv", "pip", "compile", "pyproject.toml", "--universal",
             "--fork-strategy", "fewest", *(f"--extra={e}" for e in EXTRAS.split(",")),
             "--group=setup", "--custom-compile-command=python course.py lock",
             *(["--upgrade"] if upgrade else []), f"--output-file={LOCK}"])
    for platform in LOCK_PLATFORMS:
        for version in TESTED_PYTHONS:
            r.check([py, "-m", "uv", "pip", "compile", LOCK, "--quiet", "--no-deps",
                     "--only-binary=:all:", f"--python-platform={platform}",
                     "--python-version={}.{}".format(*version), "--output-file",
                     os.devnull])


def course_config(root: Path = ROOT) -> dict:
    """pyproject.toml's ``[tool.sdofkit-course]``: where the course is published and run."""
    pyproject = tomllib.loads((root / "pyproject.toml").read_text(encoding="utf-8"))
    return pyproject["tool"]["sdofkit-course"]


def hub_link(hub: str, notebook: str | None = None, config: dict | None = None) -> str:
    """The nbgitpuller link that gives a JupyterHub user the course and opens one notebook.

    Clicked, it clones the repository (``config["repository"]``, branch ``config["branch"]``)
    into the user's home folder the first time and merges the course's changes into it every
    later time, keeping the user's own edits (nbgitpuller's automatic merging), then opens
    the notebook in JupyterLab. The hub needs nbgitpuller installed. The link is nbgitpuller's
    documented form, as its link generator and the book's JupyterHub button write it::

        {hub}/hub/user-redirect/git-pull?repo={repository}
            &urlpath=lab/tree/{repository's folder}/notebooks/{notebook}.ipynb&branch={branch}

    Parameters
    ----------
    hub : str
        The hub's address, ``https://...``.
    notebook : str, optional
        A notebook in ``notebooks/``, with or without ``.ipynb`` (default: the course's home
        page, ``index``).
    config : dict, optional
        ``repository`` and ``branch`` (default: pyproject.toml's ``[tool.sdofkit-course]``).

    Examples
    --------
    >>> hub_link("https://hub.example.org/", "04_free_vibration",
    ...          {"repository": "https://github.com/me/course", "branch": "main"})
    'https://hub.example.org/hub/user-redirect/git-pull?repo=https%3A//github.com/me/course\
&urlpath=lab/tree/course/notebooks/04_free_vibration.ipynb&branch=main'
    """
    config = course_config() if config is None else config
    if urlsplit(hub).scheme not in ("http", "https") or not urlsplit(hub).netloc:
        raise ValueError(f"hub must be a web address (https://...), got {hub!r}")
    name = (notebook or Path(HOME_PAGE).stem).removesuffix(".ipynb")
    if not (ROOT / "notebooks" / f"{name}.ipynb").exists():
        lectures = sorted(p.stem for p in (ROOT / "notebooks").glob("*.ipynb"))
        raise ValueError(f"notebook must be one of {lectures}, got {notebook!r}")
    repository = config["repository"].rstrip("/")
    # nbgitpuller clones into the repository's last path component as it is, ".git" and
    # all (its handler's default targetpath); a name ending in .git gets the folder without
    # it, said as targetpath, so that the link opens the clone nbgitpuller makes.
    last = repository.rsplit("/", 1)[-1]
    folder = last.removesuffix(".git")
    fields = {"repo": repository, "urlpath": f"lab/tree/{folder}/notebooks/{name}.ipynb",
              "branch": config["branch"]}
    if folder != last:
        fields["targetpath"] = folder
    query = urlencode(fields, safe="/")
    return f"{hub.rstrip('/')}/hub/user-redirect/git-pull?{query}"


def update(r: Runner) -> int:
    """Bring the instructor's new commits into this clone without losing the student's work.

    nbgitpuller's own merge (its ``gitpuller`` command, installed by the lock), the rules a
    JupyterHub applies at every click of a course link: it commits the student's changes
    (JupyterLab's autosave rewrites the notebooks, which is why a plain ``git pull``
    refuses), then merges the instructor's branch with ``-Xours``: where both changed the
    same lines, the student's version is kept; a file the student deleted comes back. It
    pulls from this clone's ``origin``, into its current branch.
    """
    if (ROOT / "coursetools").is_dir():  # nbgitpuller would commit the work in progress
        sys.exit("course.py: update is for a student's copy of the course (course.py "
                 "student-repo); in the instructor's repository use git pull")
    gitpuller = r.bin / ("gitpuller.exe" if os.name == "nt" else "gitpuller")
    if not r.dry_run and not gitpuller.exists():
        sys.exit(f"course.py: no nbgitpuller in {r.venv or sys.prefix}: run "
                 "`python3 course.py setup` (or `make env`) first")
    try:
        origin, branch = (subprocess.run(["git", *cmd], cwd=ROOT, capture_output=True,
                                         text=True, check=True).stdout.strip()
                          for cmd in (["remote", "get-url", "origin"],
                                      ["symbolic-ref", "--short", "HEAD"]))
    except (OSError, subprocess.CalledProcessError):
        sys.exit("course.py: update needs git and a clone of the course (with its origin)")
    before = lock_digest()
    print(f"== bringing in the changes of {origin} ({branch}), keeping yours", flush=True)
    status = r.run([gitpuller.as_posix(), origin, branch, ROOT.as_posix()])
    if status == 0 and lock_digest() != before:
        print("== the lock changed: the next `make lab` (python3 course.py lab) updates "
              f"{r.venv or 'the environment'} first", flush=True)
    return status


def dist(r: Runner, outdir: Path) -> int:
    """sdofkit's wheel and sdist (``build``, in the environment, without isolation: offline)."""
    setup(r)
    status = r.run([r.python.as_posix(), "-m", "build", "--no-isolation", "--outdir",
                    outdir.as_posix(), "."])
    if status == 0 and not r.dry_run:
        for path in sorted(outdir.glob("sdofkit-*")):
            print(f"dist: {path.as_posix()} ({path.stat().st_size / 1e3:.0f} kB)")
    return status


# What each command needs that the student's copy of the course (course.py student-repo)
# leaves out: there, such a command says so instead of failing on a missing file.
INSTRUCTOR_ONLY = {"test": "tests", "book": "book", "book-student": "book",
                   "book-print": "book", "book-assets": "book", "student-repo": "coursetools",
                   "assignments": "coursetools", "grade": "coursetools"}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--venv", default=".venv", help="environment folder (default .venv)")
    parser.add_argument("--active", action="store_true", help="use the environment of the "
                        "Python running this script (e.g. conda's) as it is, not .venv")
    parser.add_argument("--dry-run", action="store_true", help="print the commands only")
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("setup", help="create or update the environment from the lock")
    sub.add_parser("lab", help="open the course in JupyterLab (extra options go to it)")
    sub.add_parser("test", help="run every test").add_argument(
        "parts", nargs="*", metavar="PART", help="only these: " + ", ".join(PARTS))
    sub.add_parser("book", help="build the static book")
    sub.add_parser("book-student", help="build the student's book (no solutions)")
    sub.add_parser("book-print", help="the student's book as one HTML page and a PDF")
    sub.add_parser("book-assets", help="copy the book's JavaScript from npm")
    sub.add_parser("lock", help="refresh the lock").add_argument(
        "--upgrade", action="store_true", help="move every package to its newest version")
    link = sub.add_parser("hub-link", help="print the nbgitpuller link to a notebook on a "
                          "JupyterHub (repository and branch from pyproject.toml)")
    link.add_argument("--hub", default=course_config()["jupyterhub"],
                      help="the hub's address (default: pyproject.toml's jupyterhub)")
    link.add_argument("--notebook", help="e.g. 04_free_vibration (default: the home page)")
    link.add_argument("--student", action="store_true", help="the solution-free copy "
                      "(pyproject.toml's student-repository) instead of the repository")
    sub.add_parser("update", help="bring in the instructor's changes, keeping your own work "
                   "(nbgitpuller)")
    student = sub.add_parser("student-repo", help="write the course without solutions to "
                             "DEST as a git repository (one commit per change)")
    student.add_argument("dest", type=lambda p: Path(p).resolve(), metavar="DEST")
    student.add_argument("--rev", default="HEAD", help="the commit to publish (HEAD)")
    student.add_argument("-m", "--message", help="the commit's message")
    student.add_argument("--assignments", type=lambda p: Path(p).resolve(), metavar="ASG",
                         help="the DEST of course.py assignments: its releases, with "
                         "self-checks, become the lectures (built from the same commit)")
    sub.add_parser("dist", help="build sdofkit's wheel and sdist").add_argument(
        "--outdir", type=lambda p: Path(p).resolve(), default=ROOT / "dist",
        help="where (default dist/)")
    assign = sub.add_parser("assignments", help="write the exercises as otter-grader "
                            "assignments to DEST (release, solved, autograder)")
    assign.add_argument("dest", type=lambda p: Path(p).resolve(), metavar="DEST")
    assign.add_argument("chapters", nargs="*", help="e.g. 04_free_vibration (default: all)")
    assign.add_argument("--jobs", type=int, default=1, help="chapters at a time (1)")
    grade = sub.add_parser("grade", help="grade SUBMITTED/<student>/NN_name.ipynb into a CSV")
    grade.add_argument("submitted", type=lambda p: Path(p).resolve(), metavar="SUBMITTED")
    grade.add_argument("--assignments", type=lambda p: Path(p).resolve(), required=True,
                       help="the DEST of course.py assignments")
    grade.add_argument("--out", type=lambda p: Path(p).resolve(), default="scores.csv",
                       help="the CSV (default scores.csv)")
    grade.add_argument("--graded", type=lambda p: Path(p).resolve(), help="the graded "
                       "notebooks (default graded/ beside the CSV)")
    grade.add_argument("--cell-timeout", type=int, help="seconds a cell may run (300)")
    grade.add_argument("--jobs", type=int, default=1, help="notebooks at a time (1)")
    args, extra = parser.parse_known_args(argv)
    if extra and args.command != "lab":
        parser.error(f"unrecognized arguments: {' '.join(extra)}")
    if args.command == "test" and set(args.parts) - set(PARTS):
        parser.error(f"no such part: {' '.join(set(args.parts) - set(PARTS))}")
    if sys.version_info < TESTED_PYTHONS[0]:
        sys.exit("course.py: the course needs Python {}.{} or newer; this is {}".format(
            *TESTED_PYTHONS[0], sys.version.split()[0]))
    if sys.version_info[:2] > TESTED_PYTHONS[-1]:
        print("course.py: Python {} is newer than the course is tested with ({}.{}); it "
              "should work".format(sys.version.split()[0], *TESTED_PYTHONS[-1]))
    if args.command == "hub-link":
        try:
            config = course_config()
            if args.student:
                if not config["student-repository"]:
                    raise ValueError("--student needs pyproject.toml's student-repository")
                config = {"repository": config["student-repository"],
                          "branch": config["student-branch"]}
            print(hub_link(args.hub, args.notebook, config))
            print(f"hub-link: the link pulls {config['repository']} (branch "
                  f"{config['branch']})", file=sys.stderr)
            key = "student-repository" if args.student else "repository"
            if config["repository"].rstrip("/") in (UPSTREAM_REPOSITORY,
                                                    UPSTREAM_STUDENT_REPOSITORY):
                print(f"hub-link: warning: pyproject.toml's {key} is still the upstream "
                      f"course's, {config['repository']}: a fork sets its own in "
                      "[tool.sdofkit-course]", file=sys.stderr)
        except ValueError as error:
            parser.error(str(error))
        return 0
    missing = INSTRUCTOR_ONLY.get(args.command)
    if missing and not (ROOT / missing).is_dir():
        sys.exit(f"course.py: {args.command} needs {missing}/, which this copy of the course "
                 "does not have (the student's copy: setup, lab and update)")
    os.chdir(ROOT)
    r = Runner(None if args.active else args.venv, args.dry_run)
    if args.command == "setup":
        setup(r)
    elif args.command == "lab":
        return lab(r, extra)
    elif args.command == "test":
        return test(r, args.parts)
    elif args.command in BOOK_OUTS:
        setup(r)
        return run_part(r, args.command)
    elif args.command == "book-assets":
        book_assets(r)
    elif args.command == "lock":
        lock(r, args.upgrade)
    elif args.command == "update":
        return update(r)
    elif args.command == "dist":
        return dist(r, args.outdir)
    elif args.command == "student-repo":
        setup(r)  # the student's notebooks are written with nbformat, in the environment
        return r.run([r.python.as_posix(), "-m", "coursetools.student_repo",
                      args.dest.as_posix(), "--rev", args.rev,
                      *(["--message", args.message] if args.message else []),
                      *(["--assignments", args.assignments.as_posix()] if args.assignments
                        else [])])
    elif args.command == "assignments":  # otter and nbclient live in the environment
        setup(r)
        return r.run([r.python.as_posix(), "-m", "coursetools.assignments", "build",
                      args.dest.as_posix(), *args.chapters, "--jobs", str(args.jobs)])
    elif args.command == "grade":
        setup(r)
        return r.run([r.python.as_posix(), "-m", "coursetools.grading",
                      args.submitted.as_posix(), "--assignments", args.assignments.as_posix(),
                      "--out", args.out.as_posix(), "--jobs", str(args.jobs),
                      *(["--graded", args.graded.as_posix()] if args.graded else []),
                      *(["--cell-timeout", str(args.cell_timeout)] if args.cell_timeout
                        else [])])
    return 0


if __name__ == "__main__":
    sys.exit(main())
