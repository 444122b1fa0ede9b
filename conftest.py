"""Settings for every pytest run: unit tests, doctests and notebooks alike."""

import matplotlib
import pytest
from hypothesis import settings

# Agg for this process only: an environment variable would also reach the kernels that
# nbval and the browser tests start, and those must draw inline like a student's.
matplotlib.use("Agg")

# Property tests are derandomized: the same examples every run, on every machine.
settings.register_profile("course", derandomize=True, deadline=None, max_examples=200)
settings.load_profile("course")


@pytest.fixture(autouse=True)
def _close_figures():
    """Close the figures a test or doctest opened, so none accumulate."""
    yield
    if "matplotlib.pyplot" in __import__("sys").modules:
        import matplotlib.pyplot as plt

        plt.close("all")


@pytest.fixture(autouse=True)
def _doctest_namespace(doctest_namespace):
    doctest_namespace["matplotlib"] = matplotlib
