"""Reusable linearisations: polygonal / polyhedral Euclidean norms and big-M helpers."""

from uavdsl.linear.bigm import box_max_dot, box_min_dot
from uavdsl.linear.norms import (
    NormPolytope,
    inscribed_factor,
    polygon_directions,
    sphere_directions,
)

__all__ = [
    "NormPolytope",
    "box_max_dot",
    "box_min_dot",
    "inscribed_factor",
    "polygon_directions",
    "sphere_directions",
]
