"""Plotting: every function takes computed data and an optional ``ax``, returns the axes.

Nothing here calls ``plt.show()`` or changes matplotlib's global state (rcParams, style,
backend). Axis labels read "quantity, symbol [unit]". Each concept has its own private
module; this package only gathers them.
"""

from ._time import LABELS, plot_poles, plot_response

__all__ = ["LABELS", "plot_poles", "plot_response"]

# response spectra and convergence plots (issue 5)
from ._spectrum import SPECTRUM_LABELS, plot_convergence, plot_spectrum  # noqa: E402, RUF100

__all__ += ["SPECTRUM_LABELS", "plot_convergence", "plot_spectrum"]

# DAF and phase-lag curves, half-power reading (issue 4)
from ._frequency import FREQUENCY_LABELS, plot_daf, plot_half_power, plot_phase_lag  # noqa: E402

__all__ += ["FREQUENCY_LABELS", "plot_daf", "plot_half_power", "plot_phase_lag"]

# phase portraits and characteristic roots (issue 3)
from ._stability import plot_phase, plot_roots  # noqa: E402, RUF100

__all__ += ["plot_phase", "plot_roots"]
