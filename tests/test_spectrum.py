"""Tests of sdofkit.spectrum.response_spectrum and its plot.

Each oscillator: ü + 2ζωn·u̇ + ωn²·u = −ü_g(t) from rest; Sd = max|u|, PSv = ωn·Sd,
PSa = ωn²·Sd. The reference is the exact method on the record linearly resampled 40×
finer (the same piecewise-linear record), its peak read at the fine samples.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid

from sdofkit import SDOF, ResponseSpectrum, ground_response, load_record, response_spectrum
from sdofkit.plotting import plot_spectrum

T_REC, AG_REC = load_record("ridgecrest_ccc_90")
STRONG = slice(2500, 6500)  # 25–65 s, the strong motion
T_STRONG, AG_STRONG = T_REC[STRONG] - T_REC[STRONG][0], AG_REC[STRONG]


def reference_sd(t, ag, period, zeta, factor=40):
    fine = np.linspace(t[0], t[-1], (t.size - 1) * factor + 1)
    s = SDOF.from_wn_zeta(2 * np.pi / period, zeta)
    return np.abs(ground_response(s, fine, np.interp(fine, t, ag)).u).max()


class TestResponseSpectrum:
    periods = np.array([0.05, 0.08, 0.12, 0.2, 0.35, 0.6, 1.0, 2.0, 4.0, 10.0])
    zetas = np.array([0.02, 0.1])

    def test_within_one_percent_of_the_fine_reference(self):
        spec = response_spectrum(T_STRONG, AG_STRONG, self.periods, self.zetas)
        ref = np.array([[reference_sd(T_STRONG, AG_STRONG, T, z) for T in self.periods]
                        for z in self.zetas])
        assert np.max(np.abs(spec.Sd / ref - 1.0)) < 0.01

    def test_never_below_the_sampled_peaks(self):
        # Sampled peaks are low by up to 1 − cos(π·Δt/Tn); the spectrum must not be.
        spec = response_spectrum(T_STRONG, AG_STRONG, self.periods, self.zetas)
        for i, z in enumerate(self.zetas):
            for j, T in enumerate(self.periods):
                s = SDOF.from_wn_zeta(2 * np.pi / T, z)
                sampled = np.abs(ground_response(s, T_STRONG, AG_STRONG).u).max()
                assert spec.Sd[i, j] >= sampled * (1 - 1e-12)

    def test_pseudo_quantities_and_shape(self):
        spec = response_spectrum(T_STRONG, AG_STRONG, self.periods, self.zetas)
        wn = 2 * np.pi / self.periods
        assert spec.Sd.shape == spec.PSv.shape == spec.PSa.shape == (2, self.periods.size)
        np.testing.assert_allclose(spec.PSv, wn * spec.Sd, rtol=1e-15)
        np.testing.assert_allclose(spec.PSa, wn**2 * spec.Sd, rtol=1e-15)
        np.testing.assert_array_equal(spec.periods, self.periods)

    def test_more_damping_less_response(self):
        spec = response_spectrum(T_STRONG, AG_STRONG, self.periods, [0.0, 0.05, 0.2])
        assert np.all(np.diff(spec.Sd, axis=0) < 0)

    def test_long_period_gives_peak_ground_displacement(self):
        # A very flexible oscillator stays put: u = −u_g, Sd → max|u_g| (u_g integrated here).
        ug = cumulative_trapezoid(cumulative_trapezoid(AG_REC, T_REC, initial=0), T_REC, initial=0)
        spec = response_spectrum(T_REC, AG_REC, [1e4], [0.0, 0.05])
        np.testing.assert_allclose(spec.Sd[:, 0], np.abs(ug).max(), rtol=0.01)

    def test_short_period_gives_peak_ground_acceleration(self):
        spec = response_spectrum(T_REC, AG_REC, [0.001], [0.02, 0.05])
        np.testing.assert_allclose(spec.PSa[:, 0], np.abs(AG_REC).max(), rtol=0.01)


class TestResponseSpectrumInput:
    t = np.linspace(0.0, 1.0, 101)
    ag = np.sin(t)

    def test_periods_must_be_positive(self):
        with pytest.raises(ValueError, match="periods must all be > 0"):
            response_spectrum(self.t, self.ag, [0.5, 0.0], 0.05)

    def test_zetas_must_be_nonnegative(self):
        with pytest.raises(ValueError, match="zetas must all be >= 0"):
            response_spectrum(self.t, self.ag, [0.5], [0.05, -0.01])

    def test_mismatched(self):
        with pytest.raises(ValueError, match="t and ag must have the same length"):
            response_spectrum(self.t, self.ag[:-1], [0.5], 0.05)

    def test_nan(self):
        ag = self.ag.copy()
        ag[5] = np.nan
        with pytest.raises(ValueError, match="ag must be finite"):
            response_spectrum(self.t, ag, [0.5], 0.05)

    def test_not_increasing(self):
        with pytest.raises(ValueError, match="t must be strictly increasing"):
            response_spectrum(self.t[::-1], self.ag, [0.5], 0.05)

    def test_empty(self):
        with pytest.raises(ValueError, match="periods must hold at least 1 value"):
            response_spectrum(self.t, self.ag, [], 0.05)

    def test_non_uniform(self):
        with pytest.raises(ValueError, match="uniformly spaced"):
            response_spectrum(self.t**2, self.ag, [0.5], 0.05)


class TestPlotSpectrum:
    def test_one_line_per_zeta(self):
        spec = response_spectrum(T_STRONG, AG_STRONG, [0.1, 1.0], [0.02, 0.05, 0.1])
        assert isinstance(spec, ResponseSpectrum)
        ax = spec.plot("PSv")
        assert len(ax.get_lines()) == 3
        assert ax.get_xlabel() == "natural period, Tn [s]"
        assert ax.get_ylabel() == "pseudo-velocity, PSv [m/s]"

    def test_bad_quantity(self):
        spec = response_spectrum(T_STRONG, AG_STRONG, [0.1], [0.02])
        with pytest.raises(ValueError, match="quantity must be one of"):
            plot_spectrum(spec, "Sa")
