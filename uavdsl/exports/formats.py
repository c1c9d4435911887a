"""The export formats of ``uavdsl export-plan`` and ``solve --export``, and how files are named.

A per-UAV format (a ground-station mission) writes one file per UAV: exactly ``-o FILE`` for a
single UAV, ``FILE``'s stem plus ``-<uav id>`` for a fleet. Files are written atomically and
never over an existing file without ``force``.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from uavdsl.exports.plan import ExportError, GeoPlan, Track


@dataclass(frozen=True)
class Format:
    name: str
    suffix: str
    summary: str
    per_uav: bool
    writer: str
    """``module:function`` in :mod:`uavdsl.exports`, imported when used (optional libraries)."""
    extra: str | None = None
    """The pip extra that brings the libraries it needs."""

    def render(self, plan: GeoPlan, track: Track | None) -> str | bytes:
        module, func = self.writer.split(":")
        try:
            fn: Callable[..., str | bytes] = getattr(
                importlib.import_module(f"uavdsl.exports.{module}"), func
            )
            return fn(plan, track) if self.per_uav else fn(plan)
        except ImportError as exc:
            extra = f"pip install 'uavdsl[{self.extra}]'" if self.extra else "reinstall uavdsl"
            raise ExportError(f"--format {self.name} needs {exc.name}: {extra}") from None


FORMATS: dict[str, Format] = {
    f.name: f
    for f in (
        Format(
            "qgc",
            ".plan",
            "QGroundControl plan per UAV, airspaces as geofence",
            True,
            "mavlink:qgc_text",
        ),
        Format(
            "wpl", ".waypoints", "MAVLink QGC WPL 110 mission per UAV", True, "mavlink:wpl_text"
        ),
        Format(
            "geojson",
            ".geojson",
            "RFC 7946 tracks, waypoints and zones",
            False,
            "geojson:geojson_text",
        ),
        Format(
            "kml",
            ".kml",
            "Google Earth: time-tagged 3-D tracks, waypoints, zones",
            False,
            "kml:kml_text",
            "export",
        ),
        Format(
            "czml",
            ".czml",
            "Cesium: time-tagged 3-D tracks, waypoints, zones",
            False,
            "czml:czml_text",
            "export",
        ),
        Format(
            "netcdf",
            ".nc",
            "CF trajectory dataset (also without an origin)",
            False,
            "netcdf:netcdf_bytes",
            "export",
        ),
    )
}


def targets(plan: GeoPlan, fmt: Format, output: Path) -> list[tuple[Path, Track | None]]:
    """The files a format writes for a plan, and the UAV of each."""
    if not fmt.per_uav:
        return [(output, None)]
    if len(plan.tracks) == 1:
        return [(output, plan.tracks[0])]
    return [(output.with_name(f"{output.stem}-{t.uav}{output.suffix}"), t) for t in plan.tracks]


def default_output(folder: Path, plan: GeoPlan, fmt: Format) -> Path:
    return folder / f"{plan.name}{fmt.suffix}"


def write_export(plan: GeoPlan, fmt: Format, output: Path, force: bool) -> list[Path]:
    """Render every file first, then write them: a failure leaves no half set behind."""
    from uavdsl.results.files import cannot_write, check_new_file, write_bytes_atomic

    files = targets(plan, fmt, output)
    for path, _ in files:
        check_new_file(path, force)
    rendered = []
    for path, track in files:
        data = fmt.render(plan, track)
        rendered.append((path, data.encode("utf-8") if isinstance(data, str) else data))
    for path, data in rendered:
        try:
            write_bytes_atomic(path, data)
        except OSError as exc:
            raise cannot_write(path, exc) from None
    return [p for p, _ in rendered]


def format_notes(plan: GeoPlan, fmt: Format) -> list[str]:
    """What the user should know about this export (what the format cannot hold)."""
    out = list(plan.notes) if fmt.name in ("kml", "czml", "netcdf", "geojson") else []
    if fmt.name == "kml" and any(z.floor > 0 for z in plan.zones):
        out.append("kml: polygons extrude to the ground: zones with a floor are drawn from it")
    if fmt.name == "netcdf" and plan.frame is None:
        out.append("netcdf: the mission has no origin: positions stay in the local km frame")
    if fmt.name in ("qgc", "wpl"):
        from uavdsl.exports.mavlink import notes

        out += notes(plan, fmt.name)
        out += [
            f"{t.uav} never takes off: its mission is empty"
            for t in plan.tracks
            if not any(t.airborne)
        ]
    return out
