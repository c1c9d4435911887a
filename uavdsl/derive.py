"""Everything the model derives per UAV before solving (``uavdsl derive``)."""

from __future__ import annotations

import math
from typing import Any

from uavdsl.assembly.builder import build_model
from uavdsl.contract.plugin import call
from uavdsl.mission.loaded import LoadedMission


def derived_parameters(mission: LoadedMission) -> dict[str, dict[str, dict[str, Any]]]:
    """``{uav: {plugin: {name: value}}}`` from the resolved fleet and a build of the model."""
    built = build_model(mission)
    grid = mission.grid
    poly = built.ctx.polygon
    out: dict[str, dict[str, dict[str, Any]]] = {}
    for uid, u in mission.uavs.items():
        reach = built.ctx.reach[uid]
        out[uid] = {
            "fleet": {
                "type": u.type_name,
                "max_acceleration_kmh2 (a_bar, eq. 28)": u.max_acceleration,
                "service_ceiling_km (h_bar)": u.max_altitude,
                "min_speed_kmh": u.min_speed,
                "speed_tolerance (1 - cos(pi/K))": 1 - poly.inner_factor,
                "takeoff_speed_in_one_fine_step_kmh (a_bar*dt_f)": u.max_acceleration
                * grid.dt_fine,
                "can_take_off (v_min <= a_bar*dt_f)": u.min_speed
                <= u.max_acceleration * grid.dt_fine,
                "takeoff_steps t_bar (ceil(v_min/(a_bar*dt)))": math.ceil(
                    u.min_speed / (u.max_acceleration * grid.dt)
                ),
                "reach_box_at_mid_horizon": [list(c) for c in reach[len(reach) // 2]],
            }
        }
        for plugin, per_uav in built.ctx.derived.items():
            if uid in per_uav:
                out[uid][plugin] = dict(per_uav[uid])
    for p in built.plugins:  # the plugins' own report hook, on top of what they recorded
        for uid, values in call(p, "derived", built.ctx, mission.config(p.name)).items():
            if uid in out:
                out[uid].setdefault(p.name, {}).update(values)
    return out
