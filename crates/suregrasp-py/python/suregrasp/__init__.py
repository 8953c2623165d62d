"""suregrasp: robot grasping motions guaranteed to succeed under bounded uncertainty.

The exact analysis of R. C. Brost, *Planning Robot Grasping Motions in the Presence of
Uncertainty* (CMU-RI-TR-85-12, 1985), from Python: a parallel-jaw gripper squeezes or pushes a
polygonal part lying on a table; suregrasp computes exactly every motion whose outcome is
certain and picks the move with the most room for error.

A motion is a point ``(delta, phi)`` in degrees: ``phi`` the finger plane's orientation,
clockwise from the part's longest edge ``e1``; ``delta`` the motion direction,
counter-clockwise from the plane, ``0 < delta < 180``. Features are named as in the paper
(``e1``, ``V3``, 1-based) and also by your input vertex indices.

>>> import suregrasp
>>> tri = suregrasp.Part([[0, 0], [10, 0], [3, 2.5]], cof=(2.6, 1.0), mu=0.25, name="triangle")
>>> plan = tri.analyse(mu=(0.15, 0.35), phi=5, ori=50, delta=5).plan()
>>> best = plan.recommended
>>> best.motion, str(best.label), best.margin_deg > 0    # push, then squeeze: V3 on finger 1
('push-grasp', '(V3,e1)', True)
>>> [str(c.label) for c in plan.candidates("squeeze-grasp")]   # Brost's Figure 3
['(e1,V3)', '(V3,e1)']
>>> svg = plan.diagram("squeeze-grasp").to_svg()   # the CLI's picture
>>> plan.to_dict()["schema"]                        # the CLI's JSON
'suregrasp/1'

One request is one part and one :class:`Spec` (friction interval, orientation and direction
bounds, untouchable edges, a :class:`CofRegion` for a COF known only to a region), as in the core; :func:`analyse` gives its :class:`Analysis`, whose
``diagram(kind)``, ``plan()`` and ``query(phi, delta, motion)`` release the interpreter while
they compute. Bad input raises :class:`InputError` naming the field, with the CLI's message.
"""

from ._errors import InputError, InternalError, PartWarning
from ._api import (
    GRASP_TYPES,
    HAS_SIM,
    MOTION_DIAGRAMS,
    KINDS,
    MOTIONS,
    Analysis,
    Boundary,
    Candidate,
    CofRegion,
    Diagram,
    Edge,
    Feature,
    Label,
    Outcome,
    Part,
    Plan,
    Query,
    Recommendation,
    Region,
    Spec,
    Tolerated,
    analyse,
    analyze,
    simulate,
    validate,
)
from ._plot import plot
from ._suregrasp import VERSION as __version__

__all__ = [
    "__version__",
    "KINDS",
    "MOTIONS",
    "GRASP_TYPES",
    "MOTION_DIAGRAMS",
    "HAS_SIM",
    "InputError",
    "InternalError",
    "PartWarning",
    "Part",
    "Edge",
    "CofRegion",
    "Spec",
    "Analysis",
    "analyse",
    "analyze",
    "Feature",
    "Label",
    "Region",
    "Boundary",
    "Diagram",
    "Tolerated",
    "Candidate",
    "Recommendation",
    "Plan",
    "Outcome",
    "Query",
    "plot",
    "simulate",
    "validate",
]
