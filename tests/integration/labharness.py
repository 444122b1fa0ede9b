"""A JupyterLab server on 127.0.0.1 and the few page actions the browser tests need.

Usage (see test_lab_browser.py)::

    with jupyterlab(tmp_path) as lab:            # a copy of the notebooks in tmp_path
        page = browser.new_page()
        lab.open_notebook(page, "04_free_vibration.ipynb")
        lab.run_all(page)
        lab.set_slider(page, "ζ [-]", 0.5)      # type into the slider's readout
        lab.drag_slider(page, "ζ [-]", 0.3)     # or drag its handle by a fraction
        assert not lab.error_outputs(page)

The server gets its own configuration, settings, workspace and runtime folders, and its
kernels the course's IPython profile (book/ipython), so that nothing a person has set up
changes what the test sees (and the tests change nothing of theirs); news and update
checks are off, since this machine has no internet.
"""

from __future__ import annotations

import contextlib
import json
import os
import secrets
import shutil
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .conftest import free_port, wait_until_up

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"
IPYTHON_PROFILE = NOTEBOOKS.parent / "book" / "ipython"
IDLE = ".jp-Notebook-ExecutionIndicator[data-status='idle']"


def copy_notebooks(target: Path) -> Path:
    """Copy the committed notebooks to ``target`` (autosave must not touch the originals)."""
    target.mkdir(parents=True, exist_ok=True)
    for nb in NOTEBOOKS.glob("*.ipynb"):
        shutil.copy(nb, target / nb.name)
    return target


def _quiet_settings(settings: Path) -> None:
    notes = settings / "@jupyterlab" / "apputils-extension"
    notes.mkdir(parents=True, exist_ok=True)
    (notes / "notification.jupyterlab-settings").write_text(
        json.dumps({"fetchNews": "false", "checkForUpdates": False})
    )


# Records, in the page, when a slider's readout changes and when the explorer's image has
# a new picture on screen (its load event, then the next animation frame).
_LATENCY_PROBE = """(readout, img) => {
    const probe = {changes: [], frames: []};
    probe.latency = () => {
        const change = probe.changes.at(-1), frame = probe.frames.find((f) => f > change);
        return frame === undefined ? NaN : frame - change;
    };
    new MutationObserver(() => probe.changes.push(performance.now()))
        .observe(readout, {childList: true, characterData: true, subtree: true});
    img.addEventListener("load", () => requestAnimationFrame(
        () => probe.frames.push(performance.now())));
    window.__sdofkitProbe = probe;
}"""


# Run All marks every cell it queues with the prompt [*] at once, before the kernel takes
# the first; this observer records it (watched rather than polled, so that a run shorter
# than a poll interval is still seen) and then stops watching. The kernel's busy status
# was watched before, but a kernel that has just started also turns busy by itself,
# answering the page's first requests: under load that was once taken for the run, and
# no cell ran.
_QUEUED_PROBE = """() => {
    window.__sdofkitQueued = false;
    const notebook = document.querySelector(".jp-Notebook");
    const queued = () => [...notebook.querySelectorAll(".jp-InputPrompt")]
        .some(p => p.textContent.includes("[*]"));
    const observer = new MutationObserver(() => {
        if (queued()) { window.__sdofkitQueued = true; observer.disconnect(); }
    });
    observer.observe(notebook, {childList: true, characterData: true, subtree: true});
}"""


@dataclass
class Lab:
    url: str
    token: str
    log: Path

    def open_notebook(self, page, name: str, timeout: float = 60_000) -> None:
        # reset: open this notebook alone, not the tabs an earlier page left in the workspace
        page.goto(f"{self.url}/lab/tree/{name}?reset&token={self.token}")
        page.wait_for_selector(".jp-Notebook", timeout=timeout)
        page.wait_for_selector(IDLE, timeout=timeout)

    def run_all(self, page, timeout: float = 180_000, attempts: int = 3) -> None:
        """Run every cell from the Run menu and wait until the kernel has finished them all.

        A click on "Run All Cells" does nothing while the notebook is not yet the current
        widget (the command is disabled then), which once left a CI run waiting for a slider
        that was never drawn; so a cell must be seen queued, its prompt [*], after the click
        (an observer on the notebook records it, however short the run), or the menu is
        used again, up to ``attempts`` times.
        """
        page.locator(".jp-Notebook").first.click()  # focus the notebook, not the file browser
        for attempt in range(1, attempts + 1):
            page.evaluate(_QUEUED_PROBE)
            page.locator(".lm-MenuBar-itemLabel", has_text="Run").first.click()
            page.locator(".lm-Menu-itemLabel", has_text="Run All Cells").first.click()
            try:
                page.wait_for_function("window.__sdofkitQueued === true", timeout=15_000)
                break
            except Exception:
                page.keyboard.press("Escape")  # close the menu if it is still open
                if attempt == attempts:
                    raise RuntimeError(
                        f"Run All Cells did not start the kernel in {attempts} attempts; "
                        f"server log:\n{self.log.read_text()[-3000:]}") from None
                page.locator(".jp-Notebook").first.click()
                page.wait_for_timeout(1000)
        page.wait_for_selector(IDLE, timeout=timeout)
        deadline = time.monotonic() + timeout / 1000
        # Idle may flicker between cells: wait until no prompt shows [*] any more.
        busy = page.locator(".jp-InputPrompt", has_text="[*]")
        while busy.count() and time.monotonic() < deadline:
            page.wait_for_timeout(500)
        page.wait_for_selector(IDLE, timeout=timeout)

    def open_and_run(self, browser, name: str) -> tuple[Any, list[str]]:
        """A new 1400 x 1000 page with notebook ``name`` open and all its cells run.

        Returns the page and the list its uncaught script errors are appended to.
        """
        page = browser.new_page(viewport={"width": 1400, "height": 1000})
        errors: list[str] = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        self.open_notebook(page, name)
        self.run_all(page)
        return page, errors

    def slider(self, page, description: str):
        label = page.locator(".widget-label", has_text=description)
        return page.locator(".widget-slider", has=label).first

    def set_slider(self, page, description: str, value: float) -> None:
        readout = self.slider(page, description).locator(".widget-readout")
        readout.click()
        page.keyboard.press("Control+A")
        page.keyboard.type(f"{value}")
        page.keyboard.press("Enter")
        page.wait_for_timeout(200)
        page.wait_for_selector(IDLE, timeout=30_000)

    def drag_slider(self, page, description: str, fraction: float) -> None:
        track = self.slider(page, description).locator(".noUi-target")
        handle = self.slider(page, description).locator(".noUi-handle")
        track.scroll_into_view_if_needed()
        t, h = track.bounding_box(), handle.bounding_box()
        x0, y0 = h["x"] + h["width"] / 2, h["y"] + h["height"] / 2
        page.mouse.move(x0, y0)
        page.mouse.down()
        page.mouse.move(x0 + fraction * t["width"], y0, steps=8)
        page.mouse.up()
        page.wait_for_timeout(300)
        page.wait_for_selector(IDLE, timeout=30_000)

    def drag_latency(self, page, description: str, figure: str, steps: int = 24,
                     fraction: float = 0.5, timeout: float = 10_000) -> list[float]:
        """Drag a slider in ``steps`` moves; the time [ms] from each value change to its figure.

        Timed inside the page (``performance.now()``), not by the driver: from the moment
        the slider's readout shows a new value to the first animation frame after the
        explorer's image (``figure``, a selector) has loaded a new picture. Each move waits
        for its picture before the next, so every step is one full round trip: the front
        end tells the kernel, the kernel draws, the PNG comes back and is decoded.
        """
        slider = self.slider(page, description)
        track, handle = slider.locator(".noUi-target"), slider.locator(".noUi-handle")
        readout = slider.locator(".widget-readout")
        track.scroll_into_view_if_needed()
        readout.evaluate(_LATENCY_PROBE, page.locator(figure).first.element_handle())
        t, h = track.bounding_box(), handle.bounding_box()
        x, y = h["x"] + h["width"] / 2, h["y"] + h["height"] / 2
        page.mouse.move(x, y)
        page.mouse.down()
        latencies = []
        for _ in range(steps):
            x += fraction * t["width"] / steps
            changes, frames = page.evaluate(
                "[window.__sdofkitProbe.changes.length, window.__sdofkitProbe.frames.length]")
            page.mouse.move(x, y)
            try:  # a move of less than one slider step changes nothing: no picture to wait for
                page.wait_for_function(f"window.__sdofkitProbe.changes.length > {changes}",
                                       timeout=1000)
            except Exception:
                continue
            page.wait_for_function(f"window.__sdofkitProbe.frames.length > {frames}",
                                   timeout=timeout)
            page.wait_for_timeout(50)  # let a late second picture land before the next move
            latencies.append(page.evaluate("window.__sdofkitProbe.latency()"))
        page.mouse.up()
        page.wait_for_selector(IDLE, timeout=30_000)
        return latencies

    def is_modified(self, page) -> bool:
        """Whether the current notebook's tab shows the unsaved-changes mark."""
        return page.locator(".lm-TabBar-tab.jp-mod-current.jp-mod-dirty").count() > 0

    def error_outputs(self, page) -> list[str]:
        """Texts of the error and stderr outputs shown in the notebook."""
        sel = ".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.stderr']"
        return page.locator(sel).all_inner_texts()

    def wait_for_explorer(self, page, slider: str, selectors: tuple[str, ...],
                          failed_shot: Path, timeout: float = 60_000,
                          scroll: float = 0) -> None:
        """Wait until an explorer's ``slider`` and its ``selectors`` (figure, summary) exist.

        On failure, a screenshot goes to ``failed_shot`` and the notebook's error outputs
        and the end of the server's log are printed before the error is raised again.
        ``scroll`` [px] scrolls on from the slider, to bring the figure into the window.
        """
        try:
            self.slider(page, slider).wait_for(state="attached", timeout=timeout)
            self.slider(page, slider).scroll_into_view_if_needed()
            if scroll:
                page.mouse.wheel(0, scroll)
            for selector in selectors:
                page.wait_for_selector(selector, state="attached", timeout=30_000)
        except Exception:
            page.screenshot(path=str(failed_shot))
            print("errors shown in the notebook:", self.error_outputs(page))
            print("server log (end):", self.log.read_text()[-3000:])
            raise


@contextlib.contextmanager
def jupyterlab(root_dir: Path, start_timeout: float = 60.0,
               command: list[str] | None = None) -> Iterator[Lab]:
    """Start JupyterLab serving ``root_dir`` on a free loopback port; stop it afterwards.

    ``command`` starts the server another way (``course.lab_command``, as `make lab` does);
    the harness adds only the port, the token and its own folders, and leaves the user
    settings empty, as a new student's are.
    """
    root_dir = Path(root_dir)
    state = root_dir / ".lab-state"
    for sub in ("config", "runtime", "settings", "workspaces"):
        (state / sub).mkdir(parents=True, exist_ok=True)
    profile = state / "ipython" / "profile_default"  # the course's kernel profile, a copy
    profile.mkdir(parents=True, exist_ok=True)
    shutil.copy(IPYTHON_PROFILE / "profile_default" / "ipython_kernel_config.py", profile)
    if command is None:
        _quiet_settings(state / "settings")
        command = [sys.executable, "-m", "jupyterlab", "--ServerApp.allow_root=True",
                   f"--ServerApp.root_dir={root_dir}", "--LabApp.news_url=None"]
    port, token = free_port(), secrets.token_hex(16)
    env = dict(os.environ, JUPYTER_CONFIG_DIR=str(state / "config"),
               JUPYTER_RUNTIME_DIR=str(state / "runtime"), JUPYTER_PLATFORM_DIRS="1",
               IPYTHONDIR=str(state / "ipython"))
    for name in ("MPLBACKEND", "SDOFKIT_STATIC"):  # the kernel must behave as a student's
        env.pop(name, None)
    log = state / "server.log"
    cmd = [
        *command, "--no-browser", "--ip=127.0.0.1", f"--port={port}",
        f"--IdentityProvider.token={token}", f"--LabApp.user_settings_dir={state / 'settings'}",
        f"--LabApp.workspaces_dir={state / 'workspaces'}",
    ]
    with open(log, "w") as out:
        proc = subprocess.Popen(cmd, env=env, stdout=out, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    try:
        wait_until_up(f"{url}/api/status?token={token}", proc, log, start_timeout,
                      "JupyterLab")
        yield Lab(url, token, log)
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
