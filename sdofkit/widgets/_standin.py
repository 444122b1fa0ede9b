"""What a live explorer becomes in the static book: precomputed frames with a scrubber.

A slider embedded in a static page moves but recomputes nothing, which misleads a reader.
Instead, when ``static`` is requested (or the environment variable ``SDOFKIT_STATIC`` is
set, as the book's ``conf.py`` does before it executes the notebooks), an explorer returns
an HTML animation whose frames were computed over a range of one parameter; its JavaScript
player works with no kernel and no network.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from IPython.display import HTML
    from matplotlib.figure import Figure

__all__ = ["STATIC_ENV", "is_static", "standin_animation"]

_CDN_LINK = re.compile(r"<link[^>]+href=[\"']https?://[^>]*>\s*", re.IGNORECASE)

#: Set this environment variable to any value but "", "0" or "false" to get stand-ins.
STATIC_ENV = "SDOFKIT_STATIC"


def is_static(static: bool | None = None) -> bool:
    """Whether an explorer should return its static stand-in.

    Parameters
    ----------
    static : bool or None, optional
        ``True`` or ``False`` decides; ``None`` (the default) reads ``SDOFKIT_STATIC``.

    Returns
    -------
    bool
        ``True`` for the stand-in, ``False`` for the live widget.

    Examples
    --------
    >>> from sdofkit.widgets import is_static
    >>> is_static(True), is_static(False)
    (True, False)
    """
    if static is not None:
        return bool(static)
    return os.environ.get(STATIC_ENV, "").strip().lower() not in ("", "0", "false", "no")


def standin_animation(
    fig: Figure,
    draw: Callable[[float], None],
    values: Sequence[float],
    fps: float = 4.0,
    dpi: float = 80.0,
) -> HTML:
    """Render ``draw(value)`` for each value into an HTML animation with a scrubber.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure that ``draw`` updates in place.
    draw : callable
        ``draw(value)`` redraws the figure for one parameter value.
    values : sequence of float
        The parameter values, one frame each.
    fps : float, optional
        Frames per second when played. Default 4.
    dpi : float, optional
        Resolution of the embedded frames [dots per inch]. Default 80 (a few tens of kB
        per frame).

    Returns
    -------
    IPython.display.HTML
        Self-contained HTML (frames embedded as PNG): it needs no kernel and no network.

    Examples
    --------
    Two frames of a line that tilts:

    >>> import matplotlib.pyplot as plt
    >>> from sdofkit.widgets import standin_animation
    >>> fig, ax = plt.subplots()
    >>> (line,) = ax.plot([0, 1], [0, 0])
    >>> html = standin_animation(fig, lambda y: line.set_ydata([0, y]), [0.0, 1.0])
    >>> html.data.count("data:image/png;base64"), "https://" in html.data
    (2, False)
    """
    import matplotlib
    from IPython.display import HTML
    from matplotlib.animation import FuncAnimation

    values = list(values)
    anim = FuncAnimation(fig, lambda i: draw(values[i]), frames=len(values), blit=False)
    with matplotlib.rc_context({"savefig.dpi": dpi}):  # local to this call
        html = anim.to_jshtml(fps=fps, default_mode="once")
    # matplotlib's player links a Font Awesome stylesheet from a CDN, although its buttons
    # are drawn with inline SVG; drop the link so that the page asks nothing of the network.
    html = _CDN_LINK.sub("", html)
    return HTML(html)
