"""Pairwise collision avoidance (2.17)-(2.18)."""

from uavdsl_plugins.collision.plugin import CollisionPlugin

__all__ = ["CollisionPlugin"]
