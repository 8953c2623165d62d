"""Drawing a diagram on matplotlib axes (matplotlib is optional: imported when called)."""

from __future__ import annotations

from typing import Any, Dict, Optional

import numpy as np

__all__ = ["plot"]

# How each boundary kind is drawn: the paper's conventions as in the SVG pictures (double lines
# for convergent edge-flat lines, single bold for divergent, dashed partial ends, heavy dashed
# seek lines, thin outlines).
_STYLES: Dict[str, Dict[str, Any]] = {
    "convergent": dict(color="black", linewidth=2.4, linestyle="-"),
    "divergent": dict(color="black", linewidth=1.6, linestyle="-"),
    "partial": dict(color="black", linewidth=1.0, linestyle=(0, (4, 3))),
    "seek": dict(color="black", linewidth=2.0, linestyle=(0, (6, 3))),
    "avoidance": dict(color="#555555", linewidth=1.0, linestyle="-"),
    "outline": dict(color="#333333", linewidth=0.8, linestyle="-"),
}


def plot(diagram: Any, ax: Optional[Any] = None, *, labels: bool = True, legend: bool = False) -> Any:
    """Draw ``diagram`` (a :class:`~suregrasp.Diagram`) on the matplotlib axes ``ax`` (a new
    figure's when ``None``): each region filled (one colour per label; rolling and wedged
    regions hatched), its label at the centre of its largest polygon, the boundaries in the
    paper's styles, a plan's chosen move as a cross with its uncertainty rectangle; ``delta``
    across (0-180), ``phi`` up (0-360), equal scales. Returns the axes.

    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import suregrasp
    >>> tri = suregrasp.Part([[0, 0], [10, 0], [3, 2.5]], cof=(2.6, 1.0), mu=0.25, name="triangle")
    >>> ax = suregrasp.plot(tri.analyse().diagram("push-stability"))
    >>> [float(x) for x in ax.get_xlim() + ax.get_ylim()]
    [0.0, 180.0, 0.0, 360.0]
    >>> len(ax.patches), ax.get_title()
    (3, 'triangle: push-stability')
    """
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection
    from matplotlib.patches import PathPatch, Rectangle
    from matplotlib.path import Path

    if ax is None:
        _, ax = plt.subplots(figsize=(5.0, 8.0))
    cmap = plt.get_cmap("tab10")
    colours: Dict[str, Any] = {}
    for region in diagram.regions:
        name = str(region.label)
        kind = region.label.kind
        if name not in colours:
            colours[name] = "#bbbbbb" if kind in ("rolls", "wedged") else cmap(len(colours) % 10)
        verts, codes = [], []
        for ring in list(region.polygons) + list(region.holes):
            if len(ring) < 3:
                continue
            verts.extend(ring.tolist() + [ring[0].tolist()])
            codes.extend([Path.MOVETO] + [Path.LINETO] * (len(ring) - 1) + [Path.CLOSEPOLY])
        if not verts:
            continue
        ax.add_patch(
            PathPatch(
                Path(np.array(verts), codes),
                facecolor=colours[name],
                alpha=0.45,
                edgecolor="none",
                hatch="//" if kind in ("rolls", "wedged") else None,
                label=name,
            )
        )
        if labels and region.polygons:
            big = max(region.polygons, key=_area)
            cx, cy = _centroid(big)
            ax.text(cx, cy, name, ha="center", va="center", fontsize=8)
    for kind, style in _STYLES.items():
        segs = diagram.segments(kind)
        if len(segs):
            ax.add_collection(LineCollection(segs, **style))
    if diagram.chosen is not None:
        phi, delta = diagram.chosen
        ax.plot([delta], [phi], marker="x", color="crimson", markersize=8, mew=2)
        u = diagram.uncertainty
        if u is not None:
            ud, up = u["delta"], u["phi"] + u["ori"]
            ax.add_patch(
                Rectangle((delta - ud, phi - up), 2 * ud, 2 * up, fill=False, edgecolor="crimson")
            )
    ax.set_xlim(0.0, 180.0)
    ax.set_ylim(0.0, 360.0)
    ax.set_xticks(np.arange(0, 181, 30))
    ax.set_yticks(np.arange(0, 361, 30))
    ax.set_aspect("equal")
    ax.set_xlabel("δ (degrees)")
    ax.set_ylabel("φ (degrees)")
    ax.set_title(f"{diagram.part.name}: {diagram.kind}")
    if legend and colours:
        ax.legend(loc="upper right", fontsize=7)
    return ax


def _area(ring: np.ndarray) -> float:
    x, y = ring[:, 0], ring[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def _centroid(ring: np.ndarray) -> tuple:
    x, y = ring[:, 0], ring[:, 1]
    cross = x * np.roll(y, -1) - np.roll(x, -1) * y
    a = cross.sum() / 2.0
    if abs(a) < 1e-12:
        return float(x.mean()), float(y.mean())
    cx = ((x + np.roll(x, -1)) * cross).sum() / (6.0 * a)
    cy = ((y + np.roll(y, -1)) * cross).sum() / (6.0 * a)
    return float(cx), float(cy)
