"""A student's session in a real browser with the forced-vibration explorer of chapter 5.

Open the harmonic-loading lecture in JupyterLab (a copy of the notebooks in a temporary
folder), run every cell, type ζ = 0.01 and β = 1 into the explorer's slider readouts, and
read the DAF the explorer prints: at resonance D = 1/(2ζ) = 50, so the number shown must
be 50 within 1 %. The figure must have been redrawn and no error shown. Then β is dragged
from resonance to about 2.2 in two dozen steps (the response axes rescale on the way), and
the time from each new value to the new picture on screen is printed and kept in
``artifacts/slider-latency.json``. Screenshots go to ``artifacts/lab-forced-*.png``
(git-ignored).
"""

from __future__ import annotations

import re
import statistics

from .conftest import report_latency
from .labharness import copy_notebooks, jupyterlab

NOTEBOOK = "05_harmonic_loading.ipynb"
SUMMARY = "code.sdofkit-summary"  # the line of numbers under the explorer
FIGURE = ".widget-vbox img"  # the figure the explorer redraws
ZETA, BETA = "ζ [-]", "β = ω/ωn [-]"  # the sliders' descriptions
LATENCY_BOUND_MS = 1000.0  # generous, for a loaded 2-core machine; the target is 150 ms
SHOWS = """([selector, zeta, beta]) => {
    const text = document.querySelector(selector)?.textContent ?? "";
    return text.includes(`ζ = ${zeta}`) && text.includes(`β = ${beta}`);
}"""


def test_forced_explorer_shows_daf_50_at_resonance(browser, tmp_path, artifacts):
    root = copy_notebooks(tmp_path / "course")
    with jupyterlab(root) as lab:
        page, errors = lab.open_and_run(browser, NOTEBOOK)
        lab.wait_for_explorer(page, ZETA, (SUMMARY, FIGURE), artifacts / "lab-forced-failed.png",
                              scroll=400)  # the explorer's figure into the rendered window
        before = page.locator(FIGURE).first.get_attribute("src")
        lab.set_slider(page, ZETA, 0.01)
        lab.set_slider(page, BETA, 1)
        try:
            page.wait_for_function(SHOWS, arg=[SUMMARY, "0.010", "1.000"], timeout=30_000)
        finally:
            page.screenshot(path=str(artifacts / "lab-forced-resonance.png"))
        text = page.locator(SUMMARY).first.inner_text()
        shown = re.search(r"DAF = ([0-9.]+)", text)
        assert shown, f"no DAF in the explorer's summary: {text!r}"
        assert abs(float(shown.group(1)) / 50.0 - 1.0) <= 0.01, text
        assert lab.slider(page, ZETA).locator(".widget-readout").inner_text() == "0.010"
        assert lab.slider(page, BETA).locator(".widget-readout").inner_text() == "1.000"
        assert page.locator(FIGURE).first.get_attribute("src") != before, "figure not redrawn"
        assert not lab.error_outputs(page), lab.error_outputs(page)
        assert page.locator(".jp-OutputArea-output[data-mime-type*='error']").count() == 0
        assert not errors, errors
        latencies = lab.drag_latency(page, BETA, FIGURE, steps=24, fraction=0.4)
        page.screenshot(path=str(artifacts / "lab-forced-dragged.png"))
        row = report_latency("forced_vibration_explorer (chapter 5), β", latencies)
        assert row["steps"] >= 20, f"only {row['steps']} of 24 moves changed β"
        assert statistics.median(latencies) < LATENCY_BOUND_MS, row
        assert not lab.error_outputs(page), lab.error_outputs(page)
        assert not errors, errors
        page.close()
