"""Output folders: solution.json, trajectory.csv, solver.log; never silently replaced."""

from __future__ import annotations

import csv
import io
import json
import os
import tempfile
from pathlib import Path

from uavdsl.results.solution import Solution

OUTPUT_FILES = ("solution.json", "trajectory.csv", "solver.log")


class OutputExistsError(Exception):
    """The output location already holds results and ``--force`` was not given."""


def default_output_dir(mission_name: str, base: Path | None = None) -> Path:
    """A new folder named after the mission: ``name``, or ``name-2``, ``name-3``, … if taken."""
    base = base or Path.cwd()
    candidate = base / mission_name
    n = 2
    while candidate.exists():
        candidate = base / f"{mission_name}-{n}"
        n += 1
    return candidate


def check_output_dir(path: Path, force: bool) -> None:
    """Refuse a ``path`` that is a file or already holds any of our outputs, unless ``force``."""
    if path.exists() and not path.is_dir():
        raise OutputExistsError(f"{path} exists and is not a folder")
    taken = [f for f in OUTPUT_FILES if (path / f).exists()]
    if taken and not force:
        raise OutputExistsError(
            f"{path} already holds {', '.join(taken)}; "
            "choose another folder with -o or pass --force"
        )


def prepare_output_dir(path: Path, force: bool) -> None:
    """:func:`check_output_dir`, then create the folder."""
    check_output_dir(path, force)
    path.mkdir(parents=True, exist_ok=True)


def write_text_atomic(path: Path, text: str) -> None:
    """Write via a temporary file and rename, so a crash never leaves half a file."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="") as fh:
            fh.write(text)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; results are ordinary files
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def solution_json(solution: Solution) -> str:
    return json.dumps(solution.model_dump(mode="json"), indent=1, allow_nan=False) + "\n"


def trajectory_csv(solution: Solution) -> str:
    """One row per UAV and fine step, with the coarse step's airborne flag and bands."""
    buf = io.StringIO()
    extra = sorted({name for u in solution.uavs for name in u.series})
    fields = [
        "uav",
        "t_h",
        "x_km",
        "y_km",
        "z_km",
        "vx_kmh",
        "vy_kmh",
        "speed_kmh",
        "climb_kmh",
        "descent_kmh",
        "ax_kmh2",
        "ay_kmh2",
        "fuel_kg",
        "airborne",
        "altitude_band",
        "throttle_band",
        *extra,
    ]
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(fields)
    per = solution.time_grid.fine_steps + 1
    for u in solution.uavs:
        for t in range(len(u.t)):
            k = t // per
            band = u.band[k]
            row = [
                u.id,
                u.t[t],
                u.x[t],
                u.y[t],
                u.z[t],
                u.vx[t],
                u.vy[t],
                u.speed[t],
                u.climb[t],
                u.descent[t],
                u.ax[t],
                u.ay[t],
                u.fuel[t],
                u.airborne[k],
                band.altitude if band else "",
                band.throttle if band else "",
            ]
            for name in extra:
                values = u.series.get(name, [])
                row.append(values[t] if t < len(values) and len(values) == len(u.t) else "")
            w.writerow(row)
    return buf.getvalue()


def write_outputs(path: Path, solution: Solution, log: str | None) -> list[Path]:
    """Write the output files into ``path`` (already prepared); ``log=None``: solver.log was
    written live during the solve."""
    out = []
    files = [
        ("solution.json", solution_json(solution)),
        ("trajectory.csv", trajectory_csv(solution)),
    ]
    if log is not None:
        files.append(("solver.log", log))
    for name, text in files:
        write_text_atomic(path / name, text)
        out.append(path / name)
    return out


def read_solution(path: Path) -> Solution:
    """Load ``solution.json`` (or the folder holding it)."""
    p = path / "solution.json" if path.is_dir() else path
    return Solution.model_validate_json(p.read_text(encoding="utf-8"))
