"""sdofkit: the single-degree-of-freedom toolkit behind the dynamics-of-structures course.

One module per concept (see the course home page for the plan of the whole course):

============  ==========================================================================
module        concept
============  ==========================================================================
``system``    :class:`SDOF`, the system m·ü + c·u̇ + k·u = p(t) and its derived quantities
``free``      free vibration in closed form, amplitude and phase, energy
``results``   :class:`Response`, the result of every time simulation
``plotting``  plot helpers: data in, axes out
``widgets``   live explorers for JupyterLab and their stand-ins for the static book
============  ==========================================================================

Names follow the lecture's symbols (``wn`` for ωn in rad/s, ``fn`` in Hz, ``zeta`` for ζ,
``beta`` for β = ω/ωn); argument order is system, time (or frequency), excitation, initial
conditions, options. Bad input raises ``ValueError`` naming the argument.
"""

from . import plotting, widgets
from .free import amplitude_phase, free_response, mechanical_energy
from .results import Response
from .system import SDOF

__version__ = "0.1.0"

__all__ = [
    "SDOF",
    "Response",
    "amplitude_phase",
    "free_response",
    "mechanical_energy",
    "plotting",
    "widgets",
]
# Each later chapter's module adds its public names below, in a block of its own.

# harmonic loading, measuring damping and loads (issue 4): sdofkit.harmonic, .damping, .loads
from . import damping, loads
from .harmonic import (
    SteadyState,
    daf,
    harmonic_response,
    phase_angle,
    quasi_static_limit,
    steady_state,
)

__all__ += [
    "SteadyState",
    "daf",
    "damping",
    "harmonic_response",
    "loads",
    "phase_angle",
    "quasi_static_limit",
    "steady_state",
]

# arbitrary loads, support motion and response spectra (issue 5): sdofkit.response,
# .integrators, .spectrum, .records
from . import integrators  # noqa: E402, RUF100
from .records import ground_motion, load_el_centro, load_record  # noqa: E402, RUF100
from .response import duhamel, ground_response, impulse_response, response, step_response  # noqa: E402, RUF100
from .spectrum import ResponseSpectrum, response_spectrum  # noqa: E402, RUF100

__all__ += [
    "ResponseSpectrum",
    "duhamel",
    "ground_motion",
    "ground_response",
    "impulse_response",
    "integrators",
    "load_el_centro",
    "load_record",
    "response",
    "response_spectrum",
    "step_response",
]

# equations of motion, linearisation and stability (issue 3): sdofkit.eom
from . import eom  # noqa: E402, RUF100

__all__ += ["eom"]
