"""A JupyterHub on 127.0.0.1 for the class route's tests, and the student repository it serves.

Usage (see test_hub.py)::

    repo = student_repository(tmp_path / "sdofkit-student")   # a local git repository
    with jupyterhub(tmp_path / "hub") as hub:                  # hub, proxy, user servers
        hub.login(page, "alice")                               # DummyAuthenticator's form
        hub.home("alice")                                      # the user's home folder
        hub.usage("alice")                                     # memory, processor time
    instructor_update(repo)                                    # a new commit upstream

The hub is the one the lock installs (``.venv/bin/jupyterhub``), with the
configurable-http-proxy from npm (``tests/integration/hub/package-lock.json``, installed
by ``npm ci`` into its ``node_modules`` the first time, as the book's JavaScript is), the
DummyAuthenticator (any user name, any password) and the SimpleLocalProcessSpawner (every
user's server a process of the hub's own OS user, its home folder ``<tmp>/home/<user>``).
Each user's server is the lock's ``jupyterhub-singleuser`` with nbgitpuller. As root (CI),
the servers get ``--allow-root``. Leaving the context stops the hub, which stops the
proxy and the users' servers; anything of theirs still running after that (a kernel) is
terminated, and :func:`survivors` says whether anything is left.
"""

from __future__ import annotations

import contextlib
import json
import os
import secrets
import shutil
import subprocess
import sys
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import psutil

from ..conftest import ROOT, free_port, need, wait_until_up

VENV_BIN = Path(sys.executable).parent  # the lock's environment, which runs the tests
PROXY_PACKAGE = ROOT / "tests" / "integration" / "hub"  # package.json, package-lock.json
PROXY = PROXY_PACKAGE / "node_modules" / ".bin" / "configurable-http-proxy"
NPM_STAMP = PROXY_PACKAGE / "node_modules" / ".sdofkit-installed"
GIT_AUTHOR = ["-c", "user.name=Instructor", "-c", "user.email=instructor@example.org"]
CORRECTION = "Correction from the instructor, week 3"  # what instructor_update adds
ERRATA = "notebooks/errata.md"  # the file instructor_update adds


def proxy_command() -> Path:
    """configurable-http-proxy, from npm at the version of the package-lock (npm ci once)."""
    need(shutil.which("npm") is not None and shutil.which("node") is not None,
         "npm is not installed (apt-get install npm): the hub's proxy comes from npm")
    lock = PROXY_PACKAGE / "package-lock.json"
    if not NPM_STAMP.exists() or NPM_STAMP.stat().st_mtime < lock.stat().st_mtime:
        subprocess.run(["npm", "ci", "--prefix", str(PROXY_PACKAGE), "--no-audit", "--no-fund",
                        "--loglevel=error"], check=True)
        NPM_STAMP.touch()
    return PROXY


def _git(repo: Path, *args: str) -> str:
    done = subprocess.run(["git", "-C", str(repo), *GIT_AUTHOR, *args], check=True,
                          capture_output=True, text=True)
    return done.stdout.strip()


def student_repository(dest: Path) -> tuple[Path, str]:
    """The student repository at ``dest`` (``course.py student-repo DEST``); it and its branch.

    ``--active``: in the environment that runs the tests, as it is (no setup of ``.venv``).
    """
    made = subprocess.run([sys.executable, str(ROOT / "course.py"), "--active", "student-repo",
                           str(dest)], capture_output=True, text=True)
    if made.returncode:
        raise RuntimeError(f"course.py student-repo failed:\n{made.stdout}{made.stderr}")
    return dest, _git(dest, "rev-parse", "--abbrev-ref", "HEAD")


def instructor_update(repo: Path, notebook: str = "notebooks/05_harmonic_loading.ipynb") -> None:
    """A new commit in the student repository: a cell added to ``notebook``, a new file."""
    path = repo / notebook
    nb = json.loads(path.read_text(encoding="utf-8"))
    nb["cells"].append({"cell_type": "markdown", "id": "instructor-correction",
                        "metadata": {}, "source": [f"**{CORRECTION}.**"]})
    path.write_text(json.dumps(nb, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    (repo / ERRATA).write_text(f"# Errata\n\n{CORRECTION}.\n", encoding="utf-8")
    _git(repo, "add", notebook, ERRATA)
    _git(repo, "commit", "-q", "-m", CORRECTION)


HUB_CONFIG = """\
c = get_config()  # noqa: F821 (JupyterHub's configuration file)
c.JupyterHub.bind_url = {bind_url!r}
c.JupyterHub.hub_ip = "127.0.0.1"
c.JupyterHub.hub_port = {hub_port}
c.JupyterHub.db_url = {db_url!r}
c.JupyterHub.cookie_secret_file = {cookie!r}
c.JupyterHub.authenticator_class = "dummy"
c.JupyterHub.spawner_class = "simple"
c.ConfigurableHTTPProxy.command = [{proxy!r}]
c.ConfigurableHTTPProxy.api_url = {api_url!r}
c.ConfigurableHTTPProxy.pid_file = {proxy_pid!r}
c.SimpleLocalProcessSpawner.home_dir_template = {homes!r} + "/{{username}}"
c.Spawner.cmd = [{singleuser!r}]
c.Spawner.args = {args!r}
c.Spawner.default_url = "/lab"
c.Spawner.environment = {{"PATH": {path!r}, "LANG": "C.UTF-8"}}
c.Spawner.start_timeout = 120
c.Spawner.http_timeout = 90
"""


def log_in(page, user: str, password: str) -> None:
    """Fill in JupyterHub's own login form (its templates' ids) and send it."""
    page.wait_for_selector("#username_input", timeout=30_000)
    page.fill("#username_input", user)
    page.fill("#password_input", password)
    page.click("#login_submit")


@dataclass
class RemoteHub:
    """A class's hub at ``url`` (not started here), with test accounts that log in by password.

    From ``SDOFKIT_HUB_URL`` and ``SDOFKIT_HUB_USERS`` (``name:password name:password``),
    see :func:`remote_hub`.
    """

    url: str
    accounts: dict[str, str]  # user name: password

    def login(self, page, user: str) -> None:
        log_in(page, user, self.accounts[user])


def remote_hub() -> RemoteHub | None:
    """The hub that ``SDOFKIT_HUB_URL`` names, if set, with two accounts; else ``None``."""
    url = os.environ.get("SDOFKIT_HUB_URL", "").rstrip("/")
    if not url:
        return None
    accounts = dict(pair.split(":", 1) for pair in os.environ.get(
        "SDOFKIT_HUB_USERS", "").split())
    if len(accounts) != 2:
        raise ValueError("SDOFKIT_HUB_USERS must name two test accounts of the hub, "
                         f"'name:password name:password'; got {len(accounts)}")
    return RemoteHub(url, accounts)


@dataclass
class Hub:
    """A running hub: its address, folders and process."""

    url: str
    root: Path
    log: Path
    process: subprocess.Popen
    seen: set[int] = field(default_factory=set)  # pids of everything it started

    def home(self, user: str) -> Path:
        return self.root / "home" / user

    def login(self, page, user: str) -> None:
        log_in(page, user, "any")  # DummyAuthenticator takes any password

    def processes(self) -> list[psutil.Process]:
        """The hub's descendants now (proxy, users' servers, kernels); remembered for stop."""
        try:
            found = psutil.Process(self.process.pid).children(recursive=True)
        except psutil.NoSuchProcess:
            return []
        self.seen.update(p.pid for p in found)
        return found

    def server(self, user: str) -> psutil.Process:
        """The user's single-user server (the process whose JUPYTERHUB_USER is ``user``)."""
        for proc in self.processes():
            with contextlib.suppress(psutil.Error):
                if ("jupyterhub-singleuser" in " ".join(proc.cmdline())
                        and proc.environ().get("JUPYTERHUB_USER") == user):
                    return proc
        raise LookupError(f"no single-user server of {user} runs")

    def usage(self, user: str) -> dict:
        """Memory [MiB] and processor time [s] so far of the user's server and its kernels.

        Memory as RSS, and as USS (the pages no other process shares): RSS counts the shared
        libraries once per process, so it overstates what one more student costs on a
        machine that already runs others; USS understates it. Processor time is user plus
        system time since each process started.
        """
        server = self.server(user)
        kernels = server.children(recursive=True)
        rss, cpu, uss = {"server": 0, "kernels": 0}, {"server": 0.0, "kernels": 0.0}, 0
        for part, proc in [("server", server), *(("kernels", k) for k in kernels)]:
            with contextlib.suppress(psutil.Error):
                info, times = proc.memory_full_info(), proc.cpu_times()
                rss[part] += info.rss
                uss += info.uss
                cpu[part] += times.user + times.system
        mib = 2**20
        return {"kernels": len(kernels), "server_rss_mib": round(rss["server"] / mib),
                "kernels_rss_mib": round(rss["kernels"] / mib),
                "rss_mib": round(sum(rss.values()) / mib), "uss_mib": round(uss / mib),
                "server_cpu_s": round(cpu["server"], 1),
                "kernels_cpu_s": round(cpu["kernels"], 1)}


def survivors(pids: set[int]) -> list[psutil.Process]:
    """Those of ``pids`` that still run (zombies, which hold no memory, do not count)."""
    alive = []
    for pid in pids:
        with contextlib.suppress(psutil.NoSuchProcess):
            proc = psutil.Process(pid)
            if proc.status() != psutil.STATUS_ZOMBIE:
                alive.append(proc)
    return alive


def _stop(hub: Hub) -> None:
    hub.processes()  # remember whatever runs now, kernels included
    hub.process.terminate()  # the hub stops the users' servers and the proxy itself
    try:
        hub.process.wait(timeout=30)
    except subprocess.TimeoutExpired:
        hub.process.kill()
        hub.process.wait()
    left = survivors(hub.seen)
    for proc in left:
        with contextlib.suppress(psutil.Error):
            proc.terminate()
    _, left = psutil.wait_procs(left, timeout=10)
    for proc in left:
        with contextlib.suppress(psutil.Error):
            proc.kill()
    psutil.wait_procs(left, timeout=5)


@contextlib.contextmanager
def jupyterhub(root: Path, start_timeout: float = 60.0) -> Iterator[Hub]:
    """Start JupyterHub on a free loopback port with its files in ``root``; stop it after."""
    proxy = proxy_command()
    root.mkdir(parents=True, exist_ok=True)
    (root / "home").mkdir(exist_ok=True)
    port = free_port()
    config = root / "jupyterhub_config.py"
    config.write_text(HUB_CONFIG.format(
        bind_url=f"http://127.0.0.1:{port}", hub_port=free_port(),
        db_url=f"sqlite:///{root / 'jupyterhub.sqlite'}", cookie=str(root / "cookie_secret"),
        proxy=str(proxy), api_url=f"http://127.0.0.1:{free_port()}",
        proxy_pid=str(root / "proxy.pid"), homes=str(root / "home"),
        singleuser=str(VENV_BIN / "jupyterhub-singleuser"),
        args=["--allow-root"] if os.geteuid() == 0 else [],
        path=os.pathsep.join([str(VENV_BIN), os.environ.get("PATH", os.defpath)]),
    ))
    env = dict(os.environ, PATH=os.pathsep.join([str(VENV_BIN), os.environ.get("PATH", "")]),
               CONFIGPROXY_AUTH_TOKEN=secrets.token_hex(16))
    log = root / "hub.log"
    with open(log, "w") as out:
        proc = subprocess.Popen([str(VENV_BIN / "jupyterhub"), "-f", str(config)], cwd=root,
                                env=env, stdout=out, stderr=subprocess.STDOUT,
                                start_new_session=True)
    hub = Hub(f"http://127.0.0.1:{port}", root, log, proc)
    try:
        wait_until_up(f"{hub.url}/hub/api/", proc, log, start_timeout, "JupyterHub")
        yield hub
    finally:
        _stop(hub)
