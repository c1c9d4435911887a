"""Reusable linearisations: polygonal / polyhedral Euclidean norms and big-M helpers."""

from uavdsl.linear.bigm import box_max_dot, box_min_dot
from uavdsl.linear.norms import (
    NormPolytope,
    boundary_radius,
    directions_for,
    inscribed_factor,
    polygon_directions,
    polygon_for_loss,
    sphere_directions,
    sphere_for_loss,
)

__all__ = [
    "NormPolytope",
    "boundary_radius",
    "box_max_dot",
    "box_min_dot",
    "directions_for",
    "inscribed_factor",
    "polygon_directions",
    "polygon_for_loss",
    "sphere_directions",
    "sphere_for_loss",
]
