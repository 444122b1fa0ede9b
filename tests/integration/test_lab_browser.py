"""A student's session in a real browser: open the free-vibration lecture in JupyterLab,
run every cell, drag the ζ slider, and see the figure change with no error shown.

Works on a copy of the notebooks in a temporary folder. Screenshots go to
``artifacts/lab-*.png`` (git-ignored).
"""

from __future__ import annotations

from .labharness import copy_notebooks, jupyterlab

FIGURE = ".widget-vbox img"  # the figure the explorer redraws, inside its box


def test_free_vibration_explorer_responds(browser, tmp_path, artifacts):
    root = copy_notebooks(tmp_path / "course")
    with jupyterlab(root) as lab:
        page = browser.new_page(viewport={"width": 1400, "height": 1000})
        errors = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        lab.open_notebook(page, "04_free_vibration.ipynb")
        lab.run_all(page)
        slider = lab.slider(page, "ζ [-]")
        slider.scroll_into_view_if_needed()
        page.mouse.wheel(0, 400)  # bring the explorer's figure into the rendered window
        try:
            page.wait_for_selector(FIGURE, state="attached", timeout=30_000)
        except Exception:
            page.screenshot(path=str(artifacts / "lab-free-vibration-failed.png"))
            raise
        before = page.locator(FIGURE).first.get_attribute("src")
        readout_before = slider.locator(".widget-readout").inner_text()
        page.screenshot(path=str(artifacts / "lab-free-vibration-before.png"))
        lab.drag_slider(page, "ζ [-]", 0.25)
        page.wait_for_timeout(1500)
        after = page.locator(FIGURE).first.get_attribute("src")
        readout_after = slider.locator(".widget-readout").inner_text()
        page.screenshot(path=str(artifacts / "lab-free-vibration-after.png"))
        assert readout_after != readout_before, "the ζ slider did not move"
        assert after != before, "the figure did not change when ζ moved"
        assert not lab.error_outputs(page), lab.error_outputs(page)
        assert page.locator(".jp-OutputArea-output[data-mime-type*='error']").count() == 0
        assert not errors, errors
        page.close()
