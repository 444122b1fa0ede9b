"""The lock, pyproject.toml, environment.yml and the two routes to the course stay in step.

pyproject.toml keeps ranges (for anyone who installs sdofkit into an environment of their
own); requirements-lock.txt, written by ``python course.py lock`` (uv pip compile), fixes
one version of everything `make lab`, `make test` and `make book` install; the Makefile,
course.py and environment.yml all install from it. course.py is the route without make:
it must run the same commands as the Makefile. binder/ (repo2docker: Binder, a class's hub
image) installs the same lock on one of the tested Pythons, then sdofkit and the lab
settings as course.py does (tests/test_class.py checks the Dockerfile repo2docker makes).
"""

from __future__ import annotations

import importlib.metadata
import importlib.util
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import threading
import time
import tomllib
from pathlib import Path

import pytest
import yaml
from packaging.markers import Marker
from packaging.requirements import Requirement
from packaging.specifiers import SpecifierSet
from packaging.utils import canonicalize_name
from packaging.version import Version

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
LOCK_LINE = re.compile(r"^(?P<name>[\w.-]+)==(?P<version>[^\s;]+)(\s*;\s*(?P<marker>.+))?$")


def _course():
    spec = importlib.util.spec_from_file_location("course", ROOT / "course.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


course = _course()


def read_lock(path: Path = ROOT / course.LOCK) -> dict[str, list[tuple[str, str | None]]]:
    """Package name -> [(version, marker)], with every line of the lock accounted for."""
    lines = path.read_text().splitlines()
    assert lines[1].strip() == "#    python course.py lock", "the lock's header names its command"
    pins: dict[str, list[tuple[str, str | None]]] = {}
    for line in lines:
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        match = LOCK_LINE.match(line)
        assert match, f"not an exact pin: {line!r}"
        pins.setdefault(canonicalize_name(match["name"]), []).append(
            (match["version"], match["marker"]))
    return pins


LOCKED = read_lock()


def pyproject_requirements() -> list[Requirement]:
    """What pyproject.toml asks for: the package, its extras, the setup group, the backend."""
    project = PYPROJECT["project"]
    texts = list(project["dependencies"])
    for extra in course.EXTRAS.split(","):
        texts += project["optional-dependencies"][extra]
    texts += PYPROJECT["dependency-groups"]["setup"]
    texts += PYPROJECT["build-system"]["requires"]
    return [Requirement(t) for t in texts]


@pytest.mark.parametrize("req", pyproject_requirements(), ids=str)
def test_every_requirement_is_locked_within_its_range(req):
    name = canonicalize_name(req.name)
    assert name in LOCKED, f"{req} is in pyproject.toml but not in the lock: run `make lock`"
    for version, _ in LOCKED[name]:
        assert req.specifier.contains(version, prereleases=True), (
            f"the lock has {name}=={version}, outside pyproject.toml's {req}")


def test_one_version_of_each_package_for_every_python_and_system():
    """The lock is one environment: a student on 3.13 gets what CI tested on 3.11."""
    forks = {name: pins for name, pins in LOCKED.items() if len(pins) > 1}
    assert not forks, forks


TESTED = [(3, minor) for minor in range(course.TESTED_PYTHONS[0][1],
                                         course.TESTED_PYTHONS[-1][1] + 1)]


def test_requires_python_starts_at_the_lowest_tested_python():
    requires = SpecifierSet(PYPROJECT["project"]["requires-python"])
    assert all(requires.contains("{}.{}".format(*v)) for v in TESTED)
    below = f"{TESTED[0][0]}.{TESTED[0][1] - 1}"
    assert not requires.contains(below), f"requires-python admits {below}, which is not tested"


def test_environment_yml_installs_the_lock():
    env = yaml.safe_load((ROOT / "environment.yml").read_text())
    conda = [d for d in env["dependencies"] if isinstance(d, str)]
    pip = next(d["pip"] for d in env["dependencies"] if isinstance(d, dict))
    assert pip == [f"-r {course.LOCK}", "-e ."], pip
    python = next(d for d in conda if d.startswith("python="))
    assert tuple(map(int, python.split("=")[1].split("."))) in TESTED, python
    for dep in conda:  # anything conda installs itself carries the lock's version
        name, _, version = dep.partition("=")
        if name in ("python", "pip"):
            continue
        assert [version] == [v for v, _ in LOCKED.get(canonicalize_name(name), [])], dep


def test_this_environment_holds_the_locked_versions():
    """Where course.py built the running environment, it holds exactly the lock."""
    if not (Path(sys.prefix) / course.STAMP).exists():
        pytest.skip("this environment was not made by course.py")
    wrong = {}
    for name, pins in LOCKED.items():
        for version, marker in pins:
            if marker is None or Marker(marker).evaluate():
                installed = importlib.metadata.version(name)
                if Version(installed) != Version(version):
                    wrong[name] = (installed, version)
    assert not wrong, f"installed vs locked: {wrong}"


def test_the_npm_side_is_locked_too():
    """book/package.json pins exact versions, and book/package-lock.json has them."""
    package = json.loads((ROOT / "book" / "package.json").read_text())
    lock = json.loads((ROOT / "book" / "package-lock.json").read_text())
    for name, version in package["dependencies"].items():
        assert re.fullmatch(r"\d+\.\d+\.\d+", version), f"{name} is not pinned: {version}"
        assert lock["packages"][f"node_modules/{name}"]["version"] == version, name


# -- the route without make ---------------------------------------------------------------

def _own_make() -> dict[str, str]:
    """The environment without an outer make's flags and variables: `.ci/run` runs these
    tests through `make unit PYTHON=... VENV=.venv-3.13 XDIST=`, and make exports every
    variable set on its command line; any of the Makefile's own may be one."""
    makefile = (ROOT / "Makefile").read_text()
    own = set(re.findall(r"^([A-Z_][A-Z0-9_]*)\s*[?:+]?=", makefile, re.M))
    outer = {"MAKEFLAGS", "MFLAGS", "MAKELEVEL", "MAKEOVERRIDES"} | own
    assert {"VENV", "PYTHON", "XDIST"} <= own
    return {k: v for k, v in os.environ.items() if k not in outer}


def _make_commands(target: str) -> list[list[str]]:
    """What `make TARGET` runs with the environment's programs (the stamp taken as current)."""
    out = subprocess.run(["make", "-n", "-o", f".venv/{course.STAMP}", target], cwd=ROOT,
                         capture_output=True, text=True, check=True, env=_own_make()).stdout
    lines = out.replace("\\\n", " ").splitlines()
    return [shlex.split(line) for line in lines if line.startswith(".venv/")]


needs_make = pytest.mark.skipif(shutil.which("make") is None, reason="make is not installed")


@needs_make
@pytest.mark.parametrize("part", list(course.PARTS))
def test_course_script_runs_the_makefile_commands(part):
    runner = course.Runner(".venv")
    assert [runner.expand(c) for c in course.PARTS[part]] == _make_commands(part)


def test_course_script_runs_the_parts_in_the_makefile_order():
    assert list(course.PARTS) == _make_list("TEST_PARTS")


def _make_list(name: str) -> list[str]:
    return re.search(rf"^{name} := (.+)$", (ROOT / "Makefile").read_text(), re.M)[1].split()


def test_make_test_runs_every_part_once_first_the_serial_ones_then_the_lanes():
    parts, first = _make_list("TEST_PARTS"), _make_list("TEST_FIRST")
    lanes = [lane.split(",") for lane in _make_list("TEST_LANES")]
    assert first == parts[:len(first)]
    assert sorted(first + [p for lane in lanes for p in lane]) == sorted(parts)
    for lane in lanes:
        assert lane == sorted(lane, key=parts.index), lane
    (books,) = [lane for lane in lanes if "book-test" in lane]  # it reads what they built
    assert {"book", "book-student", "book-print"} <= set(books[:books.index("book-test")])


@needs_make
def test_make_test_runs_on_after_a_failing_part_and_fails_at_the_end(tmp_path):
    """Cheap targets for the parts: ``help`` passes, ``grade`` without arguments fails."""
    done = subprocess.run(
        ["make", "-o", f".venv/{course.STAMP}", "test", "TEST_FIRST=help",
         "TEST_LANES=help,grade,help help", f"ARTIFACTS={tmp_path}"],
        cwd=ROOT, capture_output=True, text=True, env=_own_make())
    assert done.returncode != 0
    lines = done.stdout.splitlines()
    assert sum(re.fullmatch(r"== make help: passed in \d+ s", line) is not None
               for line in lines) == 4, done.stdout
    assert any(re.fullmatch(r"== make grade: FAILED in \d+ s", line) for line in lines)
    assert "[grade] make grade SUBMITTED=folder DEST=folder [OUT=scores.csv]" in lines
    assert all(line.startswith(("[help] ", "[grade] ", "== make ", "make test: "))
               for line in lines), done.stdout
    assert lines[-1].strip() == "make test: failed: grade"
    assert (tmp_path / "make-test-failed").read_text().split() == ["grade"]


@needs_make
def test_makefile_sets_up_and_starts_the_lab_through_course_script():
    for target, command in (("env", "setup"), ("lab", "lab"), ("book-assets", "book-assets")):
        out = subprocess.run(["make", "-n", "-B", target], cwd=ROOT, capture_output=True,
                             text=True, check=True, env=_own_make()).stdout
        assert f"course.py --venv .venv {command}" in out, (target, out)


def test_course_script_needs_only_the_standard_library():
    """``python -S`` (no site-packages) dry-runs every part and prints make's commands."""
    out = subprocess.run([sys.executable, "-S", "course.py", "--dry-run", "test"], cwd=ROOT,
                         capture_output=True, text=True, check=True).stdout
    printed = [shlex.split(line[2:]) for line in out.splitlines()
               if line.startswith("$ .venv/") and " -m pip " not in line]
    runner = course.Runner(".venv")
    assert printed == [runner.expand(c) for cs in course.PARTS.values() for c in cs]


def test_lab_command_opens_the_home_page_with_the_course_settings():
    command = course.lab_command("python", ROOT)
    assert f"--LabApp.default_url=/lab/tree/{course.HOME_PAGE}" in command
    assert (ROOT / course.HOME_PAGE).exists()
    settings = Path(next(a for a in command if "app_settings_dir" in a).split("=", 1)[1])
    assert (settings / "overrides.json5").exists()


# -- Binder (repo2docker reads binder/ and, since it exists, nothing at the root) ----------

BINDER = ROOT / "binder"


def requirement_lines(path: Path) -> list[str]:
    return [ln.split("#", 1)[0].strip() for ln in path.read_text().splitlines()
            if ln.split("#", 1)[0].strip()]


def test_binder_installs_the_lock_and_nothing_else():
    lines = requirement_lines(BINDER / "requirements.txt")
    assert [ln.split()[0] for ln in lines] == ["-r"], lines  # one line: the lock
    # pip reads a -r path relative to the file that names it
    assert (BINDER / lines[0].split()[1]).resolve() == (ROOT / course.LOCK).resolve()


def test_binder_runs_a_tested_python_that_pyproject_admits():
    runtime = (BINDER / "runtime.txt").read_text().strip()
    assert re.fullmatch(r"python-3\.\d+", runtime), runtime
    version = tuple(int(v) for v in runtime.removeprefix("python-").split("."))
    assert version in course.TESTED_PYTHONS, (runtime, course.TESTED_PYTHONS)
    assert SpecifierSet(PYPROJECT["project"]["requires-python"]).contains(
        "{}.{}".format(*version)), runtime
    env = yaml.safe_load((ROOT / "environment.yml").read_text())
    conda_python = next(d for d in env["dependencies"] if str(d).startswith("python="))
    assert conda_python == "python={}.{}".format(*version), "one Python for Binder and conda"


def test_binder_has_no_file_that_would_override_the_lock():
    """An environment.yml in binder/ would make repo2docker ignore requirements.txt; a
    Dockerfile would make it ignore everything else."""
    found = {p.name for p in BINDER.iterdir()}
    assert found == {"requirements.txt", "runtime.txt", "postBuild", "jupyter_lab_config.json"}


def test_binder_postbuild_installs_sdofkit_as_course_script_does():
    script = (BINDER / "postBuild").read_text()
    assert script.startswith("#!/bin/bash\n") and "\nset -euo pipefail\n" in script
    assert os.access(BINDER / "postBuild", os.X_OK) or os.name == "nt"
    installs = [ln for ln in script.splitlines() if re.search(r"pip install", ln)]
    assert installs == ["python -m pip install --no-deps --no-build-isolation --no-cache-dir ."]


def test_binder_jupyterlab_has_the_settings_of_make_lab():
    """The news prompt off (.jupyterlab/overrides.json5) and course.py's LabApp options."""
    script = (BINDER / "postBuild").read_text()
    overrides = f"{course.LAB_SETTINGS}/overrides.json5"
    assert re.search(rf"^cp {re.escape(overrides)} \"\$prefix/share/jupyter/lab/settings/"
                     r"overrides\.d/[\w-]+\.json5\"$", script, re.M), "overrides not copied"
    assert re.search(r'^cp binder/jupyter_lab_config.json "\$prefix/etc/jupyter/'
                     r'jupyter_lab_config.json"$', script, re.M), "LabApp options not copied"
    config = json.loads((BINDER / "jupyter_lab_config.json").read_text())["LabApp"]
    flags = dict(a.removeprefix("--LabApp.").split("=", 1)
                 for a in course.lab_command("python") if a.startswith("--LabApp."))
    for key in ("app_settings_dir", "default_url"):  # where, not how: Binder has its own
        flags.pop(key)
    assert {k: "None" if v is None else v for k, v in config.items()} == flags


def _repo2docker_base(python: str) -> dict[str, str]:
    """Name -> version of the conda packages in repo2docker's own environment for Binder's
    Python (the lock file shipped inside the repo2docker package)."""
    spec = importlib.util.find_spec("repo2docker")
    if spec is None:
        pytest.skip("jupyter-repo2docker is not installed")
    conda = Path(spec.origin).parent / "buildpacks" / "conda"
    urls = (conda / f"environment.py-{python}-linux-64.lock").read_text().splitlines()
    base = {}
    for url in urls:
        found = re.search(r"/([^/]+)-([^-/]+)-[^-/]+\.(?:conda|tar\.bz2)#", url)
        if found:
            base[canonicalize_name(found.group(1))] = found.group(2)
    assert base, f"no package read from {conda.name}"
    return base


def test_binder_replaces_the_jupyter_front_ends_of_its_image():
    """repo2docker's image already holds JupyterLab and Jupyter Notebook (jupyterlab 4.4 and
    notebook 7.4 in its 2026.4 release). Installing the lock upgrades JupyterLab; a Notebook
    left at the image's release would then ask for another JupyterLab (notebook pins its
    minor version). So every front end of the image is in the lock, and the locked
    Notebook accepts the locked JupyterLab."""
    python = (BINDER / "runtime.txt").read_text().strip().removeprefix("python-")
    base = _repo2docker_base(python)
    front_ends = {"jupyterlab", "notebook"} & set(base)
    assert front_ends == {"jupyterlab", "notebook"}, sorted(base)[:20]
    for name in front_ends:
        assert name in LOCKED, f"{name} {base[name]} in the Binder image is not in the lock"
    (lab_version, _), = LOCKED["jupyterlab"]
    wants = [Requirement(r) for r in importlib.metadata.requires("notebook") or []]
    lab = next(r for r in wants if canonicalize_name(r.name) == "jupyterlab")
    assert lab.specifier.contains(lab_version), f"notebook wants {lab}, the lock has {lab_version}"


# -- long commands say what they are doing ---------------------------------------------------

def test_setup_prints_a_line_per_stage():
    out = subprocess.run([sys.executable, "-S", "course.py", "--dry-run", "--venv",
                          "/nonexistent/venv", "setup"], cwd=ROOT, capture_output=True,
                         text=True, check=True).stdout
    packages = len([ln for ln in (ROOT / course.LOCK).read_text().splitlines()
                    if LOCK_LINE.match(ln)])
    stages = re.findall(r"^== \[(\d)/3\] installing (.+) \.\.\.$", out, re.M)
    assert stages == [("1", "pip"), ("2", f"the lock ({packages} packages)"),
                      ("3", "sdofkit")], out


def test_the_book_prints_each_notebook_it_executes(capsys):
    """book/_ext/progress.py, which book/conf.py loads: n of N, then the seconds, on stdout
    (sphinx-build -q hides Sphinx's log, and -W would fail the build on a warning)."""
    assert '"progress"' in (ROOT / "book" / "conf.py").read_text()
    spec = importlib.util.spec_from_file_location("progress", ROOT / "book/_ext/progress.py")
    progress = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(progress)
    suffixes = {"index": ".ipynb", "04_free_vibration": ".ipynb", "reference/glossary": ".md",
                "05_harmonic_loading": ".ipynb"}

    class App:
        config = type("Config", (), {"sdofkit_edition": "student", "nb_execution_mode": "force"})
        builder = type("Builder", (), {"name": "html"})
        env = type("Env", (), {"docname": "", "doc2path": lambda self, d: f"x/{d}{suffixes[d]}"})()

    app = App()
    progress._on_before_read(app, app.env, list(suffixes))
    reused = json.dumps({"metadata": {"mystnb": {"execution_mode": "off"}}, "cells": []})
    for docname, source in (("04_free_vibration", "{}"), ("05_harmonic_loading", reused),
                            ("reference/glossary", "# Glossary")):
        progress._on_source_read(app, docname, [source])
        app.env.docname = docname
        progress._on_doctree_read(app, None)
    out = capsys.readouterr().out.splitlines()
    assert out == [
        "book: reading 3 notebooks (student's edition, html builder)",
        "book: [1/3] 04_free_vibration: executing ...",
        "book: [1/3] 04_free_vibration: done in 0 s",
        "book: [2/3] 05_harmonic_loading: reusing the instructor's outputs ...",
        "book: [2/3] 05_harmonic_loading: done in 0 s",
    ], out


def test_a_second_setup_waits_for_the_first_editable_install(tmp_path):
    lock, order = tmp_path / "setup.lock", []

    def second() -> None:
        with course.one_editable_install_at_a_time(lock, poll=0.01):
            order.append("second in")

    with course.one_editable_install_at_a_time(lock):
        thread = threading.Thread(target=second)
        thread.start()
        time.sleep(0.3)
        order.append("first out")
    thread.join(10)
    assert order == ["first out", "second in"]
    assert not lock.exists()


def test_a_killed_setups_lock_is_taken_over(tmp_path):
    lock = tmp_path / "setup.lock"
    lock.write_text("")
    old = time.time() - course.SETUP_LOCK_STALE - 60
    os.utime(lock, (old, old))
    with course.one_editable_install_at_a_time(lock, poll=0.01):
        assert lock.exists() and lock.stat().st_mtime > old
    assert not lock.exists()
