# ruff: noqa: E501  (the missions are data, one per line)
"""Writes the corpus of hostile missions (run: python make_corpus.py in this folder).

Every ``NAME.yaml`` must be refused by ``uavdsl validate`` with exit 2, a ``FILE:LINE:COL:``
message at the YAML path and with the text that ``expected.json`` gives for it, no traceback,
within seconds (tests/test_hostile_missions.py). Missions that cannot be written as plain
files here (a FIFO, 3000 UAVs) are made by the test itself.
"""

import json

BASE = """name: hostile
time: {steps: 8, dt: 6 min, fine_steps: 1}
area: {min: [0, 0, 0], max: [200, 200, 14]}
uavs:
  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}
waypoints:
  - {id: harbour, position: [60, 30, 0], window: [0.2, 0.6]}
"""
GEO = """name: hostile-geo
origin: {lat: 47.0, lon: 8.2, alt: 430 m}
time: {steps: 8, dt: 6 min, fine_steps: 0}
area: {south: 46.8, west: 7.9, north: 47.35, east: 8.7, ceiling: 14}
uavs:
  - {id: U1, type: heron-tp, start: {lat: 46.85, lon: 8.3}}
"""


def sub(old: str, new: str, base: str = BASE) -> str:
    assert old in base, old
    return base.replace(old, new, 1)


cases = {
    # --- YAML syntax and YAML 1.1 traps
    "sexagesimal-dt": sub("dt: 6 min", "dt: 1:30"),
    "octal-steps": sub("steps: 8", "steps: 010"),
    "binary-steps": sub("steps: 8", "steps: 0b1000"),
    "tab-indent": BASE + "objective:\n\t{M_air: 1}\n",
    "duplicate-key": sub("name: hostile\n", "name: hostile\nname: again\n"),
    "two-documents": BASE + "---\nname: second\n",
    "root-list": "- name: hostile\n",
    "python-tag": sub("name: hostile", "name: !!python/object/apply:os.system ['true']"),
    "alias-bomb": "a: &a [x, x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\nc: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]\nd: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c]\ne: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d]\nf: [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e]\n"
    + BASE,
    "recursive-alias": sub("waypoints:\n", "extra: &loop [*loop]\nwaypoints:\n"),
    "deep-nesting": sub("name: hostile", "name: " + "[" * 60 + "]" * 60),
    "lone-surrogate": sub("name: hostile\n", 'name: hostile\ndescription: "bad \\udc80 text"\n'),
    "nul-byte": sub("name: hostile", "name: host\0ile"),
    # --- numbers
    "nan-dt": sub("dt: 6 min", "dt: .nan"),
    "inf-position": sub("[60, 30, 0]", "[.inf, 30, 0]"),
    "huge-dt": sub("dt: 6 min", "dt: 1e308"),
    "overflow-unit": sub("dt: 6 min", "dt: 1e400 h"),
    "negative-dt": sub("dt: 6 min", "dt: -6 min"),
    "zero-steps": sub("steps: 8", "steps: 0"),
    "huge-steps": sub("steps: 8", "steps: 1000000000"),
    "huge-fine-steps": sub("fine_steps: 1", "fine_steps: 100000"),
    "wrong-unit": sub("dt: 6 min", "dt: 6 kg"),
    "no-unit-text": sub("dt: 6 min", "dt: six minutes"),
    "bool-for-number": sub("steps: 8", "steps: true"),
    "string-number": sub("steps: 8", 'steps: "8"'),
    "big-int": sub("steps: 8", "steps: 123456789012345678901234567890"),
    # --- structure
    "unknown-key": sub("name: hostile\n", "name: hostile\nplanet: mars\n"),
    "missing-uavs": BASE.replace(
        "uavs:\n  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}\n", ""
    ),
    "empty-uavs": sub("uavs:\n  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}\n", "uavs: []\n"),
    "duplicate-uav-ids": sub(
        "  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}\n",
        "  - {id: UAV-1, type: heron-tp, start: [20, 20, 0]}\n  - {id: UAV-1, type: heron-tp, start: [30, 20, 0]}\n",
    ),
    "unknown-type": sub("type: heron-tp", "type: heron-tpp"),
    "huge-type-name": sub("type: heron-tp", "type: " + "x" * 200000),
    "bad-id": sub("id: UAV-1", "id: 'UAV 1; drop'"),
    "short-position": sub("start: [20, 20, 0]", "start: [20, 20]"),
    "start-outside-area": sub("start: [20, 20, 0]", "start: [900, 20, 0]"),
    "area-inverted": sub(
        "area: {min: [0, 0, 0], max: [200, 200, 14]}", "area: {min: [200, 200, 14], max: [0, 0, 0]}"
    ),
    "window-reversed": sub("window: [0.2, 0.6]", "window: [0.6, 0.2]"),
    "negative-score": sub("window: [0.2, 0.6]}", "window: [0.2, 0.6], score: -3}"),
    "duplicate-waypoint-ids": sub(
        "  - {id: harbour, position: [60, 30, 0], window: [0.2, 0.6]}\n",
        "  - {id: harbour, position: [60, 30, 0], window: [0.2, 0.6]}\n  - {id: harbour, position: [70, 30, 0], window: [0.2, 0.6]}\n",
    ),
    # --- plugins
    "earth-radius-1km": BASE + "operating_range: {mode: altitude, earth_radius: 1 km}\n",
    "antenna-above-earth": BASE + "operating_range: {mode: altitude, antenna_height: 7000 km}\n",
    "range-negative": BASE + "operating_range: {range: -5 km}\n",
    "collision-self-pair": BASE + "collision: {pairs: [[UAV-1, UAV-1]]}\n",
    "collision-unknown-uav": BASE + "collision: {pairs: [[UAV-1, ghost]]}\n",
    "collision-zero-safety": BASE + "collision: {safety: [0, 1, 1]}\n",
    "wind-nan": BASE
    + "wind:\n  zones:\n    - {id: jet, box: {min: [0, 0, 7], max: [200, 200, 20]}, wind: {speed: .nan, from_deg: 270}}\n",
    "wind-huge": BASE
    + "wind:\n  zones:\n    - {id: jet, box: {min: [0, 0, 7], max: [200, 200, 20]}, wind: {speed: 1e300, from_deg: 270}}\n",
    "zone-bow-tie": BASE
    + "airspaces:\n  zones:\n    - {id: bow, prism: {footprint: [[50, 50], [100, 100], [100, 50], [50, 100]], floor: 0, ceiling: 14}}\n",
    "zone-flat": BASE
    + "airspaces:\n  zones:\n    - {id: flat, prism: {footprint: [[0, 0], [5, 0], [5, 5]], floor: 3, ceiling: 3}}\n",
    "zone-nan-corner": BASE
    + "airspaces:\n  zones:\n    - {id: z, prism: {footprint: [[0, 0], [5, .nan], [5, 5]], floor: 0, ceiling: 3}}\n",
    "zone-duplicate-ids": BASE
    + "airspaces:\n  zones:\n    - {id: z, box: {min: [50, 50, 0], max: [60, 60, 5]}}\n    - {id: z, box: {min: [70, 50, 0], max: [80, 60, 5]}}\n",
    # --- solver settings
    "negative-time-limit": BASE + "solver: {time_limit: -5}\n",
    "gap-above-one": BASE + "solver: {gap: 5}\n",
    "bad-highs-option": BASE + "solver: {options: {no_such_option: 1}}\n",
    "threads-huge": BASE + "solver: {threads: 1000000}\n",
    # --- geography
    "origin-lat-91": sub("origin: {lat: 47.0,", "origin: {lat: 91.0,", GEO),
    "origin-nan": sub("origin: {lat: 47.0,", "origin: {lat: .nan,", GEO),
    "geo-start-lon-200": sub("start: {lat: 46.85, lon: 8.3}", "start: {lat: 46.85, lon: 200}", GEO),
    "geo-no-origin": GEO.replace("origin: {lat: 47.0, lon: 8.2, alt: 430 m}\n", ""),
    "import-missing-file": GEO + "airspaces:\n  import:\n    - {file: no-such-file.geojson}\n",
    "import-dev-zero": GEO + "airspaces:\n  import:\n    - {file: /dev/zero}\n",
    "import-directory": GEO + "airspaces:\n  import:\n    - {file: .}\n",
}
EXPECTED = {
    "alias-bomb": ("f", "expands to more than"),
    "antenna-above-earth": ("operating_range.antenna_height", "is not below the earth radius"),
    "area-inverted": ("area", "area.min must be below area.max"),
    "bad-highs-option": ("solver.options.no_such_option", "unknown HiGHS option"),
    "bad-id": ("uavs[0].id", "use only letters, digits"),
    "big-int": ("time.steps", "must be <= 2000"),
    "binary-steps": ("time.steps", "binary number in YAML 1.1"),
    "bool-for-number": ("time.steps", "got a boolean"),
    "collision-self-pair": ("collision.pairs[0]", "a pair needs two different UAVs"),
    "collision-unknown-uav": ("collision.pairs[0][1]", "unknown UAV 'ghost'"),
    "collision-zero-safety": ("collision.safety[0]", "must be > 0"),
    "deep-nesting": ("<root>", "nested more than 50 levels deep"),
    "duplicate-key": ("name", "duplicate key 'name'"),
    "duplicate-uav-ids": ("uavs[1].id", "is already used by uavs[0]"),
    "duplicate-waypoint-ids": ("waypoints[1].id", "is already used by waypoints[0]"),
    "earth-radius-1km": ("operating_range.earth_radius", "is not above the fit's ceiling"),
    "empty-uavs": ("uavs", "needs at least 1 entry"),
    "gap-above-one": ("solver.gap", "must be < 1"),
    "geo-no-origin": ("area", "needs the mission's top-level `origin"),
    "geo-start-lon-200": ("uavs[0].start", "180"),
    "huge-dt": ("time.dt", "must be at most"),
    "huge-fine-steps": ("time.fine_steps", "must be <= 50"),
    "huge-steps": ("time.steps", "must be <= 2000"),
    "huge-type-name": ("uavs[0].type", "(200000 characters)"),
    "import-dev-zero": ("airspaces.import[0]", "/dev/zero"),
    "import-directory": ("airspaces.import[0]", "is a directory"),
    "import-missing-file": ("airspaces.import[0]", "no such file"),
    "inf-position": ("waypoints[0].position[0]", "must be a finite number"),
    "lone-surrogate": ("description", "surrogate"),
    "missing-uavs": ("uavs", "required key 'uavs' is missing"),
    "nan-dt": ("time.dt", "must be a finite number"),
    "negative-dt": ("time.dt", "must be > 0"),
    "negative-score": ("waypoints[0].score", "must be > 0"),
    "negative-time-limit": ("solver.time_limit", "must be > 0"),
    "no-unit-text": ("time.dt", "cannot read 'six minutes'"),
    "nul-byte": ("<root>", "NUL byte"),
    "octal-steps": ("time.steps", "leading zero"),
    "origin-lat-91": ("origin.lat", "must be <= 89"),
    "origin-nan": ("origin.lat", "must be a finite number"),
    "overflow-unit": ("time.dt", "must be a finite number"),
    "python-tag": ("name", "unsupported YAML tag"),
    "range-negative": ("operating_range.range", "must be > 0"),
    "recursive-alias": ("extra[0]", "recursive alias"),
    "root-list": ("<root>", "a mission is a YAML mapping"),
    "sexagesimal-dt": ("time.dt", "sexagesimal"),
    "short-position": ("uavs[0].start", "expected 3 values"),
    "start-outside-area": ("uavs[0].start", "lies outside the area"),
    "string-number": ("time.steps", "expected a whole number"),
    "tab-indent": ("<root>", "indent with spaces, not tabs"),
    "threads-huge": ("solver.threads", "must be at most"),
    "two-documents": ("<root>", "several YAML documents"),
    "unknown-key": ("planet", "unknown key 'planet'"),
    "unknown-type": ("uavs[0].type", "did you mean 'heron-tp'?"),
    "wind-huge": ("wind.zones[0].wind.speed", "must be at most"),
    "wind-nan": ("wind.zones[0].wind.speed", "must be a finite number"),
    "window-reversed": ("waypoints[0].window", "window opens after it closes"),
    "wrong-unit": ("time.dt", "is a mass, expected a time"),
    "zero-steps": ("time.steps", "must be >= 1"),
    "zone-bow-tie": ("airspaces.zones[0].prism", "must be a convex polygon"),
    "zone-duplicate-ids": ("airspaces.zones[1].id", "is used twice"),
    "zone-flat": ("airspaces.zones[0].prism", "floor must lie below ceiling"),
    "zone-nan-corner": ("airspaces.zones[0].prism.footprint[1][1]", "must be a finite number"),
}

assert set(EXPECTED) == set(cases)
for name, text in cases.items():
    with open(f"{name}.yaml", "w", encoding="utf-8", errors="surrogatepass") as f:
        f.write(text)
with open("expected.json", "w", encoding="utf-8") as f:
    json.dump({k: {"path": p, "message": m} for k, (p, m) in sorted(EXPECTED.items())}, f, indent=1)
    f.write("\n")
print(f"{len(cases)} hostile missions")
