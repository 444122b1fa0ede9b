"""Tests of the chapter-3 plot helpers: plot_phase and plot_roots (data in, axes out)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

import sdofkit as sk
from sdofkit.plotting import plot_phase, plot_roots


class TestPlotPhase:
    def test_draws_velocity_against_displacement(self):
        # Undamped, ωn = 1: the orbit of u0 = 1 is the unit circle u² + v² = 1.
        t = np.linspace(0.0, 2 * np.pi, 50)
        r = sk.free_response(sk.SDOF(1.0, 1.0), t, u0=1.0)
        ax = plot_phase([r], color="k")
        line = ax.lines[0]
        np.testing.assert_allclose(line.get_xdata() ** 2 + line.get_ydata() ** 2, 1.0)
        assert line.get_color() == "k"
        assert ax.get_ylabel() == "velocity, u̇ [m/s]"

    def test_labels_and_given_axes(self):
        _, ax = plt.subplots()
        r = sk.free_response(sk.SDOF(1.0, 4.0), np.linspace(0, 1, 5), u0=0.1)
        out = plot_phase([r, r], ax=ax, xlabel="angle, θ [rad]", ylabel="rate, θ̇ [rad/s]")
        assert out is ax
        assert ax.get_xlabel() == "angle, θ [rad]" and ax.get_ylabel() == "rate, θ̇ [rad/s]"


class TestPlotRoots:
    def test_marks_each_root(self):
        ax = plot_roots([-1 + 2j, -1 - 2j], label="stable")
        offsets = ax.collections[0].get_offsets()
        np.testing.assert_allclose(offsets, [[-1, 2], [-1, -2]])
        assert ax.get_xlabel() == "real part, Re(s) [1/s]"

    def test_keeps_the_imaginary_axis_in_view(self):
        ax = plot_roots([-3.0, -2.0])
        lo, hi = ax.get_xlim()
        assert lo < -3.0 and hi > 0.0

    def test_accepts_sympy_numbers(self):
        import sympy

        ax = plot_roots([sympy.I * sympy.sqrt(2), -sympy.I * sympy.sqrt(2)])
        np.testing.assert_allclose(ax.collections[0].get_offsets()[:, 1], [2**0.5, -(2**0.5)])

    def test_shade_fills_a_wider_view(self):
        ax = plot_roots([-1.0])
        ax.set_xlim(-2.0, 5.0)
        (shade,) = ax.patches
        right_edge = shade.get_path().get_extents(shade.get_transform()).x1
        assert right_edge >= ax.transData.transform((5.0, 0.0))[0]
