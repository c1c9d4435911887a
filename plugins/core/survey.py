"""Survey visits: the checks of a waypoint's ``visit_altitude`` and ``dwell`` at load time."""

from __future__ import annotations

from uavdsl.plugin import LoadedMission, Problem, error, visit_band, warning


def check_survey(mission: LoadedMission) -> list[Problem]:
    """A band that cannot be read (AMSL without an origin), is empty, or that no UAV can fly
    within its sensor radius of the waypoint; a dwell longer than the waypoint's window."""
    out: list[Problem] = []
    spec, grid = mission.spec, mission.grid
    for i, w in enumerate(spec.waypoints):
        where = ("waypoints", i, "visit_altitude")
        try:
            band = visit_band(spec, w)
        except ValueError as exc:
            out.append(error(where, str(exc)))
            continue
        if band is not None:
            low, high = band
            if low >= high:
                out.append(
                    error(
                        where,
                        f"the band [{low * 1000:.0f}, {high * 1000:.0f}] m above the origin is "
                        "empty: its low altitude must lie below its high one",
                    )
                )
                continue
            if mission.uavs and not any(
                max(low, u.min_altitude) <= min(high, u.max_altitude)
                and low - w.position[2] <= mission.sensor_radius(i, u)
                and w.position[2] - high <= mission.sensor_radius(i, u)
                for u in mission.uavs.values()
            ):
                out.append(
                    warning(
                        where,
                        f"no UAV can fly the band [{low * 1000:.0f}, {high * 1000:.0f}] m above "
                        f"the origin within its sensor radius of {w.id} (z = "
                        f"{w.position[2] * 1000:.0f} m): the waypoint can never be visited",
                    )
                )
        if w.dwell is not None:
            opens = (w.window or (0.0, grid.horizon))[0]
            if w.dwell > grid.horizon - opens + 1e-9:
                out.append(
                    warning(
                        ("waypoints", i, "dwell"),
                        f"a dwell of {w.dwell * 60:.3g} min does not fit between the window's "
                        f"opening at {opens:g} h and the end of the horizon at {grid.horizon:g} h: "
                        "the waypoint can never be visited",
                    )
                )
    return out
