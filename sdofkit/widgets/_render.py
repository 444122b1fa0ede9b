"""Fast PNG rendering for live explorers: what each slider update costs."""

from __future__ import annotations

import io
import math
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__: list[str] = []


class _FastPNG:
    """Render a figure to PNG for a live slider: the static parts once, then blit the rest.

    ``animated`` artists (the lines and markers a slider moves) are left out of the full
    draw, whose pixels are kept; each update restores them and draws only the animated
    artists on top. Whenever an axis limit changes the full draw is redone. Written by hand
    because matplotlib's own blitting needs an interactive canvas and the inline backend
    re-renders the whole figure (twice, for ``bbox_inches="tight"``) on every update.
    """

    def __init__(self, fig: Figure, animated: list[Any]) -> None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        self.fig, self.animated = fig, animated
        self.canvas = FigureCanvasAgg(fig)
        for artist in animated:
            artist.set_animated(True)
        self._key: tuple[float, ...] | None = None
        self._background: Any = None

    def png(self) -> bytes:
        import PIL.Image

        key = tuple(x for ax in self.fig.axes for x in (*ax.get_xlim(), *ax.get_ylim()))
        if key != self._key:
            self.canvas.draw()  # everything but the animated artists
            self._background = self.canvas.copy_from_bbox(self.fig.bbox)
            self._key = key
        else:
            self.canvas.restore_region(self._background)
        for artist in self.animated:
            self.fig.draw_artist(artist)
        width, height = self.canvas.get_width_height()
        image = PIL.Image.frombuffer("RGBA", (width, height), self.canvas.buffer_rgba(), "raw",
                                     "RGBA", 0, 1).convert("RGB")
        buffer = io.BytesIO()
        image.save(buffer, format="png", compress_level=3)
        return buffer.getvalue()


def _axis_limit(peak: float, current: float) -> float:
    """A y-limit for a curve reaching ``peak`` (> 0): ``current`` while it still fits well.

    New limits are 1, 2 or 5 × 10^k, and the limit shrinks only once the curve uses less
    than a quarter of it: while a slider is dragged the axes, and so the figure's static
    background, are redrawn only now and then (see :class:`_FastPNG`).
    """
    if 0.25 * current <= peak <= current:
        return current
    exponent = math.floor(math.log10(peak))
    for step in (1.0, 2.0, 5.0, 10.0):
        if step * 10.0**exponent >= peak:
            return step * 10.0**exponent
    return 10.0 ** (exponent + 1)  # pragma: no cover - the loop always returns
