"""Fixtures for the tests that need a built book, a browser or a JupyterLab server.

Browser tests drive Debian's Chromium through Playwright (Playwright's own browser
download does not work offline). Without Chromium they are skipped on a laptop and fail
under CI (``CI=true``), where `.ci/run` installs it.
"""

from __future__ import annotations

import contextlib
import datetime
import functools
import http.server
import json
import os
import shutil
import socket
import statistics
import subprocess
import threading
import time
import urllib.request
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BOOK = ROOT / "book" / "_build" / "html"
ARTIFACTS = ROOT / "artifacts"  # git-ignored: screenshots for a person to look at
CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-dev-shm-usage",
]


def need(condition: bool, why: str) -> None:
    """Skip on a workstation, fail under CI, when a prerequisite is missing."""
    if condition:
        return
    if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
        pytest.fail(f"{why} (required under CI)")
    pytest.skip(why)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_until_up(url: str, proc: subprocess.Popen, log: Path, timeout: float,
                  what: str) -> None:
    """Poll ``url`` until it answers; raise with the server's ``log`` if ``proc`` exits first
    or ``timeout`` [s] passes."""
    deadline = time.monotonic() + timeout
    while True:
        try:
            with urllib.request.urlopen(url, timeout=2):
                return
        except OSError:
            if proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"{what} did not start:\n{log.read_text()}") from None
            time.sleep(0.3)


def report_latency(name: str, latencies: list[float]) -> dict:
    """Print a slider's latencies [ms] and keep them in artifacts/slider-latency.json.

    ``benchmarks/bench_widgets.py`` prints them beside the kernel-side times.
    """
    ordered = sorted(latencies)
    row = {
        "steps": len(ordered),
        "median_ms": round(statistics.median(ordered), 1),
        "p90_ms": round(ordered[min(len(ordered) - 1, round(0.9 * (len(ordered) - 1)))], 1),
        "max_ms": round(ordered[-1], 1),
        "measured": datetime.datetime.now().isoformat(timespec="minutes"),
    }
    print(f"\n{name}: slider value to new picture on screen over {row['steps']} steps: "
          f"median {row['median_ms']} ms, p90 {row['p90_ms']} ms, max {row['max_ms']} ms")
    ARTIFACTS.mkdir(exist_ok=True)
    path = ARTIFACTS / "slider-latency.json"
    table = json.loads(path.read_text()) if path.exists() else {}
    table[name] = row
    path.write_text(json.dumps(table, indent=1, ensure_ascii=False) + "\n")
    return row


@pytest.fixture(scope="session")
def artifacts() -> Path:
    ARTIFACTS.mkdir(exist_ok=True)
    return ARTIFACTS


@pytest.fixture(scope="session")
def book_dir() -> Path:
    need((BOOK / "index.html").exists(), f"no built book at {BOOK}: run `make book`")
    return BOOK


@pytest.fixture(scope="session")
def browser():
    """Debian's Chromium under Playwright (which gives it a fresh temporary profile)."""
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    need(exe is not None, "Chromium is not installed (apt-get install chromium)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=exe, args=CHROMIUM_FLAGS)
        yield b
        b.close()


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args) -> None:  # keep the test output clean
        pass


@contextlib.contextmanager
def serve(directory: Path) -> Iterator[str]:
    """Serve ``directory`` on 127.0.0.1 in a thread; yield the base URL."""
    handler = functools.partial(_QuietHandler, directory=str(directory))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", free_port()), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}"
    finally:
        server.shutdown()
        server.server_close()


@pytest.fixture(scope="session")
def book_url(book_dir) -> Iterator[str]:
    with serve(book_dir) as url:
        yield url
