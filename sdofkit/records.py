r"""Real ground-motion records shipped with sdofkit, and the ground motion they imply.

===========================  ===============================================================
name                         record
===========================  ===============================================================
``"ridgecrest_ccc_90"``      2019 Ridgecrest M7.1, China Lake (CI.CCC), 90° (east–west)
``"ridgecrest_ccc_360"``     the same station, 360° (north–south)
``"el_centro_1940_ns"``      1940 Imperial Valley, El Centro array #9, 180° (the N–S record)
===========================  ===============================================================

Every loader returns (t [s], ag [m/s²]). Where each record came from, how it was processed
(baseline correction) and its licence are written in ``sdofkit/data/README.md``.
"""

from __future__ import annotations

from importlib import resources

import numpy as np

from ._validation import as_1d_finite, as_time_array, same_length

__all__ = ["RECORDS", "ground_motion", "load_el_centro", "load_record"]

#: Name → (file in sdofkit/data, array in it, one-line description).
RECORDS: dict[str, tuple[str, str, str]] = {
    "ridgecrest_ccc_90": (
        "ridgecrest_ccc.npz", "ag_090",
        "2019 Ridgecrest M7.1 (ci38457511), station CI.CCC China Lake, 90° component",
    ),
    "ridgecrest_ccc_360": (
        "ridgecrest_ccc.npz", "ag_360",
        "2019 Ridgecrest M7.1 (ci38457511), station CI.CCC China Lake, 360° component",
    ),
    "el_centro_1940_ns": (
        "el_centro_1940.npz", "ag_180",
        "1940 Imperial Valley, El Centro array #9, 180° (N-S), PEER NGA processing",
    ),
}


def load_record(name: str) -> tuple[np.ndarray, np.ndarray]:
    """A ground-acceleration record shipped with sdofkit, in SI units.

    Parameters
    ----------
    name : str
        One of the keys of :data:`RECORDS`.

    Returns
    -------
    t : ndarray
        Time [s], uniformly spaced from 0.
    ag : ndarray
        Ground acceleration ü_g [m/s²], baseline-corrected.

    Raises
    ------
    ValueError
        If ``name`` is not a shipped record.

    Examples
    --------
    >>> import numpy as np
    >>> from sdofkit import load_record
    >>> t, ag = load_record("ridgecrest_ccc_90")
    >>> round(float(t[1] - t[0]), 6), round(float(np.max(np.abs(ag)) / 9.80665), 3)
    (0.01, 0.567)
    """
    if name not in RECORDS:
        raise ValueError(f"name must be one of {', '.join(map(repr, RECORDS))}, got {name!r}")
    filename, key, _ = RECORDS[name]
    with resources.files("sdofkit").joinpath("data", filename).open("rb") as handle:
        data = np.load(handle)
        dt, ag = float(data["dt"]), data[key].astype(float)
    return np.arange(ag.size) * dt, ag


def load_el_centro() -> tuple[np.ndarray, np.ndarray]:
    """The 1940 El Centro N–S record, the textbooks' example, as (t [s], ag [m/s²]).

    Returns
    -------
    t : ndarray
        Time [s], 0.01-s steps.
    ag : ndarray
        Ground acceleration ü_g [m/s²].

    Notes
    -----
    This is the PEER NGA version (RSN6, peak 0.281 g); textbook figures drawn from other
    digitisations (peak 0.319 g in Chopra's) differ from it. See ``sdofkit/data/README.md``.

    Examples
    --------
    >>> from sdofkit import load_el_centro
    >>> t, ag = load_el_centro()
    >>> t.size, round(float(abs(ag).max() / 9.80665), 4)
    (5372, 0.2808)
    """
    return load_record("el_centro_1940_ns")


def ground_motion(t: object, ag: object) -> tuple[np.ndarray, np.ndarray]:
    r"""Ground velocity and displacement from a ground acceleration, starting at rest.

    For an acceleration linear between samples the integrals are exact:

    .. math::

        \dot u_{g,i+1} = \dot u_{g,i} + \tfrac{\Delta t}{2}(\ddot u_{g,i} + \ddot u_{g,i+1}),
        \qquad u_{g,i+1} = u_{g,i} + \Delta t\,\dot u_{g,i}
        + \tfrac{\Delta t^2}{6}(2\ddot u_{g,i} + \ddot u_{g,i+1})

    Parameters
    ----------
    t : array_like
        Times [s]: 1-D, finite, strictly increasing (need not be uniform).
    ag : array_like
        Ground acceleration ü_g [m/s²] at those times.

    Returns
    -------
    vg : ndarray
        Ground velocity u̇_g [m/s], 0 at t[0].
    ug : ndarray
        Ground displacement u_g [m], 0 at t[0].

    Raises
    ------
    ValueError
        If ``t`` and ``ag`` are not finite 1-D arrays of the same length, t increasing.

    Examples
    --------
    A constant 2 m/s² from rest: u̇_g = 2t and u_g = t², exactly.

    >>> import numpy as np
    >>> from sdofkit import ground_motion
    >>> vg, ug = ground_motion([0.0, 0.5, 1.5], [2.0, 2.0, 2.0])
    >>> vg.tolist(), ug.tolist()
    ([0.0, 1.0, 3.0], [0.0, 0.25, 2.25])
    """
    t = as_time_array("t", t)
    ag = as_1d_finite("ag", ag)
    same_length("t", t, "ag", ag)
    dt = np.diff(t)
    vg = np.concatenate(([0.0], np.cumsum(0.5 * dt * (ag[:-1] + ag[1:]))))
    step = dt * vg[:-1] + dt * dt / 6.0 * (2.0 * ag[:-1] + ag[1:])
    return vg, np.concatenate(([0.0], np.cumsum(step)))
