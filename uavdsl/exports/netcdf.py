"""netCDF of the trajectories, CF ``featureType: trajectory`` (CF-1.8, H.4 "single trajectory"
per UAV as the orthogonal multidimensional form ``(trajectory, obs)``), via xarray.

Every variable has CF units and, where one exists, a standard name, so Panoply, ncview,
xarray and GIS tools read positions and times without help. A mission without ``origin`` keeps
the local frame (``x``, ``y`` in km; no latitude/longitude) and says so in ``comment``.
"""

from __future__ import annotations

from datetime import UTC
from typing import Any

import numpy as np
import xarray as xr

from uavdsl.exports.plan import GeoPlan


def netcdf_dataset(plan: GeoPlan) -> xr.Dataset:
    """The CF trajectory dataset of the plan."""
    tracks = plan.tracks
    n_obs = max(len(t.t) for t in tracks)

    def column(values: list[list[float]]) -> Any:
        out = np.full((len(tracks), n_obs), np.nan)
        for i, v in enumerate(values):
            out[i, : len(v)] = v
        return out

    hours = column([t.t for t in tracks])
    base = plan.when(0.0).astimezone(UTC).replace(tzinfo=None)  # CF times are UTC
    data: dict[str, Any] = {
        "trajectory": (
            ("trajectory",),
            np.array([t.uav for t in tracks], dtype=object),
            {"cf_role": "trajectory_id", "long_name": "UAV id"},
        ),
        "uav_type": (("trajectory",), np.array([t.type for t in tracks], dtype=object), {}),
        "time": (
            ("trajectory", "obs"),
            hours,
            {
                "standard_name": "time",
                "units": f"hours since {base.isoformat(sep=' ')}",
                "calendar": "standard",
                "axis": "T",
            },
        ),
        "x": (
            ("trajectory", "obs"),
            column([t.x for t in tracks]),
            {"units": "km", "long_name": "local east coordinate"},
        ),
        "y": (
            ("trajectory", "obs"),
            column([t.y for t in tracks]),
            {"units": "km", "long_name": "local north coordinate"},
        ),
        "z": (
            ("trajectory", "obs"),
            column([t.z for t in tracks]),
            {"units": "km", "long_name": "altitude above the mission origin", "positive": "up"},
        ),
        "airspeed": (
            ("trajectory", "obs"),
            column([t.airspeed for t in tracks]),
            {"units": "km h-1", "long_name": "planned airspeed of the band flown"},
        ),
        "ground_speed": (
            ("trajectory", "obs"),
            column([t.ground_speed for t in tracks]),
            {"units": "km h-1", "long_name": "ground speed over the next fine step"},
        ),
        "fuel": (
            ("trajectory", "obs"),
            column([t.fuel for t in tracks]),
            {"units": "kg", "long_name": "remaining fuel"},
        ),
    }
    coords = ["time", "x", "y", "z"]
    if plan.frame is not None:
        data["lat"] = (
            ("trajectory", "obs"),
            column([t.lat for t in tracks]),
            {"standard_name": "latitude", "units": "degrees_north", "axis": "Y"},
        )
        data["lon"] = (
            ("trajectory", "obs"),
            column([t.lon for t in tracks]),
            {"standard_name": "longitude", "units": "degrees_east", "axis": "X"},
        )
        data["alt"] = (
            ("trajectory", "obs"),
            column([t.alt_m for t in tracks]),
            {
                "standard_name": "altitude",
                "units": "m",
                "positive": "up",
                "axis": "Z",
                "long_name": "altitude above mean sea level",
            },
        )
        coords = ["time", "lat", "lon", "alt"]
    for name in data:
        if name in ("x", "y", "z", "airspeed", "ground_speed", "fuel"):
            data[name][2]["coordinates"] = " ".join(coords)
    comment = (
        "positions in WGS84 and in the local frame about the mission origin"
        if plan.frame is not None
        else "the mission has no origin: positions are in its local frame only (km)"
    )
    attrs: dict[str, str | float] = {
        "Conventions": "CF-1.8",
        "featureType": "trajectory",
        "title": f"uavdsl plan {plan.name}",
        "source": f"uavdsl {plan.solution.uavdsl_version}",
        "comment": comment,
        "status": plan.solution.status,
    }
    if plan.frame is not None:
        attrs |= {
            "origin_lat": plan.frame.lat,
            "origin_lon": plan.frame.lon,
            "origin_alt_m": plan.frame.alt * 1000.0,
        }
    return xr.Dataset(data, attrs=attrs)


def netcdf_bytes(plan: GeoPlan) -> bytes:
    """The dataset as a netCDF-4 file (h5netcdf engine)."""
    out = netcdf_dataset(plan).to_netcdf(engine="h5netcdf")
    return bytes(out) if out is not None else b""
