"""Benchmark mecvoo.earth against pyproj and pymap3d: geodetic <-> ECEF, look angles, ENU/NED.

Run from the repository root::

    python benchmarks/bench_earth.py            # N = 1e6 points, best of 5
    python benchmarks/bench_earth.py --quick    # N = 1e4, 1 repeat (smoke test)
    python benchmarks/bench_earth.py --n 200000 --repeats 3

All libraries run in the same process on the same points (WGS 84). Each gets its input in its
own native units, built before any timing starts: mecvoo takes radians and components-first
``(3, N)`` arrays; pyproj (a Transformer built once, EPSG:4979 <-> EPSG:4978) takes and returns
degrees; pymap3d is called with ``deg=False``, radians, which is its native unit (``deg=True``
only wraps numpy ``radians()``/``degrees()`` around the same radian code; that variant is timed
too, with its degrees converted outside the timing, and printed as a note). Unit conversion is
therefore never timed.

Before timing, every case is run once and checked: mecvoo against the coordinates the points were
generated from (or a round trip through its own inverse), and pyproj and pymap3d against mecvoo,
so the benchmark cannot silently time a wrong result. The script exits with status 1 if any check
fails. ECEF -> geodetic is compared with pyproj and pymap3d only near the ellipsoid (|h| <= 1 km):
both lose accuracy with height (PROJ's one-step Bowring inverse is off by 0.1 mm at 100 km), so
their differences from mecvoo over the whole batch, at GPS altitude and deep inside the Earth are
printed as information, with each library's round-trip residual.

With numba installed, mecvoo's batches run as compiled loops (mecvoo._fast_kernels); the same
calls with the compiled loops switched off (the numpy path, what runs without numba) are timed in
the same run and printed next to them. ``--threshold`` measures instead the batch size from which
the compiled loop is faster than the numpy path (``_fast_kernels.COMPILED_MIN_SIZE``).

The script makes no assertion about speed: the issue's speed targets are printed as MET / NOT MET.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import sys
import textwrap
import time
import timeit
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from _machine import cpu_model

import mecvoo
from mecvoo import _fast, _fast_kernels, earth

try:
    import pyproj
except ImportError:
    pyproj = None
try:
    import pymap3d
except ImportError:
    pymap3d = None

#: Tolerances of the agreement checks: lengths (ECEF, ENU, height, range) and angles.
TOL_M = 1e-6
TOL_GEODETIC_RAD = 1e-11  # latitude, longitude
TOL_AER_RAD = 1e-10  # azimuth, elevation
#: ECEF -> geodetic is compared with pyproj and pymap3d on points this close to the ellipsoid.
NEAR_SURFACE_M = 1000.0
#: Size of the untimed accuracy sets far from the surface (GPS altitude, deep inside the Earth).
FAR_POINTS = 100_000
#: The observer of the look-angle and ENU/NED cases: lat, lon [deg], h [m].
OBSERVER_DEG = (43.6045, 1.4442, 150.0)
LIBRARIES = ("pyproj", "pymap3d")  # the table columns, in this order
DEG_TRUE = "pymap3d deg=True"  # timed and checked, reported as a note
NUMPY_PATH = "mecvoo numpy path"  # the same call without the compiled loops
PYTHON_PATH = "mecvoo straight-line Python"  # a float call without its compiled scalar form
#: The calls of one kernel after which a float call is compiled (the library's own counts).
CALLS_TO_COMPILE = (_fast_kernels.FLOAT_CALLS_TO_LOAD, _fast_kernels.FLOAT_CALLS_TO_COMPILE)


def float_kernels(compiled: bool) -> None:
    """Python float calls from now on: through their compiled scalar forms from the first call
    (the state that a loop of calls reaches, see ``_fast_kernels.FLOAT_CALLS_TO_LOAD``), or
    through the straight-line Python (the state before, and without numba)."""
    calls = 1 if compiled else 2**62
    _fast_kernels.FLOAT_CALLS_TO_LOAD = _fast_kernels.FLOAT_CALLS_TO_START = calls
    _fast_kernels.FLOAT_CALLS_TO_COMPILE = calls
    _fast_kernels.forget_float_kernels()


def numpy_only(call: Callable[[], object]) -> Callable[[], object]:
    """``call`` with mecvoo's compiled loops switched off: the numpy path."""

    def without_compiled_loops():
        saved = _fast_kernels.COMPILED_MIN_SIZE
        _fast_kernels.COMPILED_MIN_SIZE = 2**62
        try:
            return call()
        finally:
            _fast_kernels.COMPILED_MIN_SIZE = saved

    return without_compiled_loops


# --- agreement checks ------------------------------------------------------------------------


@dataclass
class Check:
    quantity: str
    diff: float
    tol: float | None  # None: information only, not part of the agreement
    unit: str

    @property
    def ok(self) -> bool:
        return self.tol is None or self.diff <= self.tol

    def __str__(self) -> str:
        limit = "information" if self.tol is None else f"tol {self.tol:g}"
        flag = "" if self.ok else " MISMATCH"
        return f"{self.quantity} {self.diff:.1e} {self.unit} ({limit}){flag}"


def maxabs(values: object) -> float:
    """Largest absolute value; NaN if any value is NaN (so that a NaN result is a mismatch)."""
    values = np.abs(np.asarray(values, dtype=float))
    return float(values.max()) if values.size else 0.0


def wrap(angle: np.ndarray) -> np.ndarray:
    """Angle difference reduced to [-pi, pi)."""
    return (angle + np.pi) % (2 * np.pi) - np.pi


def select(values: object, mask: np.ndarray | None) -> list[np.ndarray]:
    rows = [np.asarray(item, dtype=float) for item in values]
    return rows if mask is None else [row[mask] for row in rows]


def diff_position(a: object, b: object) -> list[Check]:
    """Max component difference of two (3, ...) positions (ECEF, ENU or NED) [m]."""
    diff = maxabs(np.asarray(a, dtype=float) - np.asarray(b, dtype=float))
    return [Check("position", diff, TOL_M, "m")]


def diff_geodetic(
    a: object, b: object, mask: np.ndarray | None = None, label: str = "", tol: bool = True
) -> list[Check]:
    """(lat, lon, h) against (lat, lon, h): lat and lon [rad], h [m].

    The longitude difference is multiplied by cos(lat): near the poles the longitude itself is
    ill-conditioned (an ECEF round-off of eps |r| moves it by eps / cos(lat)), while the east
    displacement it stands for is not.
    """
    (lat_a, lon_a, h_a), (lat_b, lon_b, h_b) = select(a, mask), select(b, mask)
    prefix = f"{label} " if label else ""
    return [
        Check(f"{prefix}lat", maxabs(lat_a - lat_b), TOL_GEODETIC_RAD if tol else None, "rad"),
        Check(
            f"{prefix}lon cos(lat)",
            maxabs(wrap(lon_a - lon_b) * np.cos(lat_a)),
            TOL_GEODETIC_RAD if tol else None,
            "rad",
        ),
        Check(f"{prefix}h", maxabs(h_a - h_b), TOL_M if tol else None, "m"),
    ]


def diff_aer(a: object, b: object) -> list[Check]:
    """(azimuth, elevation, range) against the same; azimuth weighted by cos(el) (zenith)."""
    (az_a, el_a, range_a), (az_b, el_b, range_b) = select(a, None), select(b, None)
    return [
        Check("az cos(el)", maxabs(wrap(az_a - az_b) * np.cos(el_a)), TOL_AER_RAD, "rad"),
        Check("el", maxabs(el_a - el_b), TOL_AER_RAD, "rad"),
        Check("range", maxabs(range_a - range_b), TOL_M, "m"),
    ]


def diff_same(a: object, b: object) -> list[Check]:
    """Compiled loop against numpy path: the largest difference of each output row relative to
    that row's largest magnitude (round-off: 1e-14)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    worst = max(maxabs(x - y) / max(maxabs(y), 1e-300) for x, y in zip(a, b, strict=True))
    return [Check("relative", worst, 1e-14, "")]


#: Compiled loop against numpy path for ECEF -> geodetic, in physical units: lat and lon within
#: 1e-14 rad (64 nm on the Earth's surface), h within this many ulp (eps = 2.2e-16 times) of
#: max(a, |r|) at each point (1.1e-8 m at the surface), as tests/test_fast_kernels.py checks.
#: h is |r| less the distance to the foot point, computed in units of a: its round-off is that
#: of |r| and a, not of h, so a height relative to the batch's largest height (1e5 m) is no
#: measure of it (the two paths differ by up to 2 ulp of |r|, 3e-9 m, as their cbrt and atan2
#: differ in the last bits; both are within 1e-8 m of the exact height).
SAME_LAT_LON_RAD = 1e-14
SAME_H_ULP = 8


def diff_same_geodetic(a: object, b: object, r: np.ndarray) -> list[Check]:
    """Compiled loop against numpy path for ECEF -> geodetic at the ECEF points ``r`` (3, N):
    |dlat|, |dlon| [rad] and |dh| in ulp of max(a, |r|)."""
    (lat_a, lon_a, h_a), (lat_b, lon_b, h_b) = select(a, None), select(b, None)
    ulp = np.finfo(float).eps * np.maximum(np.sqrt(np.sum(r * r, axis=0)), earth.WGS84.a)
    return [
        Check("lat", maxabs(lat_a - lat_b), SAME_LAT_LON_RAD, "rad"),
        Check("lon", maxabs(wrap(lon_a - lon_b)), SAME_LAT_LON_RAD, "rad"),
        Check("h", maxabs((h_a - h_b) / ulp), SAME_H_ULP, "ulp of max(a, |r|)"),
    ]


# --- inputs ----------------------------------------------------------------------------------


@dataclass
class Inputs:
    lat: np.ndarray  # rad
    lon: np.ndarray
    h: np.ndarray  # m
    lat_deg: np.ndarray
    lon_deg: np.ndarray
    r: np.ndarray  # (3, N) ECEF of (lat, lon, h)
    near_surface: np.ndarray  # mask |h| <= NEAR_SURFACE_M
    targets: np.ndarray  # (3, N) look-angle targets: half GPS-like, half near-surface
    gps: tuple[np.ndarray, ...]  # (lat, lon, h, r) of the GPS-altitude accuracy set
    deep: dict[str, np.ndarray]  # name -> (3, M) ECEF points of the deep accuracy sets


def geodetic_sample(
    rng: np.random.Generator, n: int, h_low: float, h_high: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Latitude uniform in [-90, 90] deg, longitude in [-180, 180] deg, height in [low, high]."""
    lat_deg = rng.uniform(-90.0, 90.0, n)
    lon_deg = rng.uniform(-180.0, 180.0, n)
    h = rng.uniform(h_low, h_high, n)
    return np.radians(lat_deg), np.radians(lon_deg), h, lat_deg, lon_deg


def make_inputs(n: int, seed: int) -> Inputs:
    """Realistic points: the forward set has heights from -1 km to 100 km; its ECEF positions
    are the inverse set; the look-angle targets are half GPS-like (19 700 to 20 700 km up), half
    the forward set's near-surface points. The far sets are for accuracy only (never timed)."""
    rng = np.random.default_rng(seed)
    lat, lon, h, lat_deg, lon_deg = geodetic_sample(rng, n, -1e3, 1e5)
    r = np.ascontiguousarray(earth.geodetic_to_ecef(lat, lon, h))
    half = n // 2
    glat, glon, gh, _, _ = geodetic_sample(rng, n - half, 19.7e6, 20.7e6)
    targets = np.concatenate([earth.geodetic_to_ecef(glat, glon, gh), r[:, :half]], axis=1)

    m = min(n, FAR_POINTS)
    flat, flon, fh, _, _ = geodetic_sample(rng, m, 19.7e6, 20.7e6)
    gps = (flat, flon, fh, np.ascontiguousarray(earth.geodetic_to_ecef(flat, flon, fh)))
    directions = rng.normal(size=(3, m))
    directions /= np.sqrt((directions * directions).sum(axis=0))
    deep = {
        "deep (|r| = 1000 km)": np.ascontiguousarray(1e6 * directions),
        "centre (|r| = 20 km, evolute)": np.ascontiguousarray(2e4 * directions),
    }
    return Inputs(
        lat,
        lon,
        h,
        lat_deg,
        lon_deg,
        r,
        np.abs(h) <= NEAR_SURFACE_M,
        np.ascontiguousarray(targets),
        gps,
        deep,
    )


def degrees_out(out: tuple) -> tuple:
    """(angle [deg], angle [deg], length) -> radians: pyproj's and pymap3d deg=True output."""
    return np.radians(out[0]), np.radians(out[1]), out[2]


# --- timing ----------------------------------------------------------------------------------


@dataclass
class Candidate:
    """A library's call for one case, with an untimed conversion to mecvoo's units and a check
    against mecvoo's result."""

    label: str
    call: Callable[[], object]
    compare: Callable[[object, object], list[Check]]
    convert: Callable[[object], object] = lambda out: out


@dataclass
class Measure:
    label: str
    seconds: float
    checks: list[Check]

    @property
    def agree(self) -> bool | None:
        decided = [check for check in self.checks if check.tol is not None]
        return all(check.ok for check in decided) if decided else None


@dataclass
class Row:
    case: str
    unit: str  # "ms" (whole batch) or "us" (per call)
    mecvoo: Measure
    others: dict[str, Measure]
    missing: dict[str, str] = field(default_factory=dict)  # label -> why there is no timing

    def ratio(self, label: str) -> float | None:
        other = self.others.get(label)
        return None if other is None else self.mecvoo.seconds / other.seconds


def best_of(func: Callable[[], object], repeats: int) -> float:
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        func()
        best = min(best, time.perf_counter() - start)
    return best


def per_call(func: Callable[[], object], repeats: int, quick: bool) -> float:
    timer = timeit.Timer(func)
    loops = 200 if quick else max(timer.autorange()[0], 1000)
    return min(timer.repeat(repeat=repeats, number=loops)) / loops


def run_checks(
    mecvoo_call: Callable[[], object],
    self_check: Callable[[object], list[Check]],
    candidates: list[Candidate],
) -> tuple[list[Check], list[list[Check]]]:
    """One untimed run of each call: the agreement checks, and a warm-up."""
    with np.errstate(all="ignore"):
        mine = mecvoo_call()
        others = [c.compare(mine, c.convert(c.call())) for c in candidates]
    return self_check(mine), others


def bench_batch(
    case: str,
    mecvoo_call: Callable[[], object],
    self_check: Callable[[object], list[Check]],
    candidates: list[Candidate],
    repeats: int,
    missing: dict[str, str],
    same: Callable[[object, object], list[Check]] = diff_same,
) -> Row:
    """Time ``mecvoo_call`` and the candidates; ``same`` compares it with its numpy path."""
    if _fast.available():  # the same call without the compiled loops, in the same run
        candidates = [*candidates, Candidate(NUMPY_PATH, numpy_only(mecvoo_call), same)]
    mine, others = run_checks(mecvoo_call, self_check, candidates)
    calls = [mecvoo_call, *(c.call for c in candidates)]
    best = [float("inf")] * len(calls)
    for _ in range(repeats):  # interleaved, so that drift in machine load hits all alike
        for i, call in enumerate(calls):
            best[i] = min(best[i], best_of(call, 1))
    return Row(
        case,
        "ms",
        Measure("mecvoo", best[0], mine),
        {
            c.label: Measure(c.label, s, chk)
            for c, s, chk in zip(candidates, best[1:], others, strict=True)
        },
        missing,
    )


def bench_single(
    case: str,
    mecvoo_call: Callable[[], object],
    self_check: Callable[[object], list[Check]],
    candidates: list[Candidate],
    repeats: int,
    quick: bool,
    missing: dict[str, str],
) -> Row:
    python = None
    if _fast.available():  # the straight-line Python, timed as information
        float_kernels(compiled=False)
        mecvoo_call()  # builds the straight-line Python
        python = Measure(PYTHON_PATH, per_call(mecvoo_call, repeats, quick), [])
        float_kernels(compiled=True)
    mine, others = run_checks(mecvoo_call, self_check, candidates)
    measures = {
        c.label: Measure(c.label, per_call(c.call, repeats, quick), chk)
        for c, chk in zip(candidates, others, strict=True)
    }
    if python is not None:
        measures[PYTHON_PATH] = python
    return Row(
        case,
        "us",
        Measure("mecvoo", per_call(mecvoo_call, repeats, quick), mine),
        measures,
        missing,
    )


# --- report ----------------------------------------------------------------------------------


def format_time(seconds: float, unit: str) -> str:
    scale = 1e3 if unit == "ms" else 1e6
    return f"{seconds * scale:10.3f} {unit}"


def agree_cell(measure: Measure | None) -> str:
    if measure is None or measure.agree is None:
        return "-"
    return "ok" if measure.agree else "MISMATCH"


def print_table(title: str, rows: list[Row], libraries: list[str]) -> None:
    headers = ["case", "mecvoo", "check"]
    for label in libraries:
        headers += [label, "agree"]
    headers += [f"mecvoo/{label}" for label in libraries]
    cells = []
    for row in rows:
        cell = [row.case, format_time(row.mecvoo.seconds, row.unit), agree_cell(row.mecvoo)]
        for label in libraries:
            other = row.others.get(label)
            time_cell = format_time(other.seconds, row.unit) if other else "n/a"
            cell += [time_cell, agree_cell(other)]
        for label in libraries:
            ratio = row.ratio(label)
            cell.append("n/a" if ratio is None else f"{ratio:.2f}")
        cells.append(cell)
    widths = [max(len(h), *(len(c[i]) for c in cells)) for i, h in enumerate(headers)]

    def line(items: list[str]) -> str:
        first = items[0].ljust(widths[0])
        rest = (item.rjust(width) for item, width in zip(items[1:], widths[1:], strict=True))
        return "  ".join([first, *rest])

    print(title)
    print(line(headers))
    print("  ".join("-" * width for width in widths))
    for cell in cells:
        print(line(cell))
    print("max |diff| of each check:")
    for row in rows:
        print(f"  {row.case}")
        say(f"mecvoo ({CHECK_DESCRIPTION[row.case]}): " + ", ".join(map(str, row.mecvoo.checks)))
        for label, other in row.others.items():
            extra = ""
            if label == NUMPY_PATH:
                extra = (
                    f" {format_time(other.seconds, row.unit).strip()} (compiled/numpy path "
                    f"{row.ratio(label):.2f}); vs the compiled result:"
                )
            elif label not in libraries:  # a variant reported here rather than in a column
                extra = (
                    f" {format_time(other.seconds, row.unit).strip()}, "
                    f"mecvoo/{label.split()[-1]} {row.ratio(label):.2f};"
                )
            say(f"{label}:{extra} " + ", ".join(map(str, other.checks)))
        for label, why in row.missing.items():
            say(f"{label}: {why}")
    print()


def say(text: str) -> None:
    """Print a detail line wrapped at 100 columns."""
    print(textwrap.fill(text, 100, initial_indent="    ", subsequent_indent="      "))


#: What each case's "check" column compares mecvoo with.
CHECK_DESCRIPTION: dict[str, str] = {}


def describe(case: str, text: str) -> str:
    CHECK_DESCRIPTION[case] = text
    return case


def far_accuracy(data: Inputs, transformers: dict[str, object]) -> list[tuple[str, ...]]:
    """ECEF -> geodetic far from the surface (untimed): max differences against mecvoo, and each
    library's round-trip residual |geodetic_to_ecef(its lat, lon, h) - r| (mecvoo's forward)."""
    lines = []
    sets: list[tuple[str, np.ndarray, tuple | None]] = [
        ("GPS (h 19 700-20 700 km)", data.gps[3], data.gps[:3])
    ]
    sets += [(name, r, None) for name, r in data.deep.items()]
    with np.errstate(all="ignore"):
        for name, r, truth in sets:
            mine = earth.ecef_to_geodetic(r)
            results = {"mecvoo": mine}
            if "inverse" in transformers:
                lat, lon, h = transformers["inverse"].transform(r[0], r[1], r[2])
                results["pyproj"] = (np.radians(lat), np.radians(lon), h)
            if pymap3d is not None:
                results["pymap3d"] = pymap3d.ecef2geodetic(r[0], r[1], r[2], deg=False)
            for label, result in results.items():
                lat, lon, h = (np.asarray(item, dtype=float) for item in result)
                residual = maxabs(
                    earth.geodetic_to_ecef(np.clip(lat, -np.pi / 2, np.pi / 2), lon, h) - r
                )
                if label == "mecvoo":
                    reference = truth
                    against = "truth" if truth is not None else "-"
                else:
                    reference, against = mine, "mecvoo"
                if reference is None:
                    dh = dlat = "-"
                else:
                    checks = diff_geodetic(result, reference, tol=False)
                    dlat, dh = f"{checks[0].diff:.1e}", f"{checks[2].diff:.1e}"
                nan = int(np.count_nonzero(~np.isfinite(lat) | ~np.isfinite(h)))
                lines.append(
                    (name, label, against, dh, dlat, f"{residual:.1e}", str(nan) if nan else "")
                )
                name = ""
    return lines


def print_far(lines: list[tuple[str, ...]], m: int) -> None:
    headers = ("points", "library", "vs", "max |dh| m", "max |dlat| rad", "round trip m", "NaN")
    widths = [max(len(h), *(len(c[i]) for c in lines)) for i, h in enumerate(headers)]

    def line(items: tuple[str, ...]) -> str:
        left = [item.ljust(width) for item, width in zip(items[:3], widths[:3], strict=True)]
        right = [item.rjust(width) for item, width in zip(items[3:], widths[3:], strict=True)]
        return "  ".join(left + right)

    print(f"ECEF -> geodetic far from the surface ({m:,} points a set; information, not checked)")
    print(line(headers))
    print("  ".join("-" * width for width in widths))
    for item in lines:
        print(line(item))
    print(
        "  vs: what dh and dlat are measured against (truth = the generating lat, lon, h).\n"
        "  round trip: max |geodetic_to_ecef(lat, lon, h) - r| of that library's result (mecvoo's\n"
        "  closed-form forward), a residual that is small for any correct foot point."
    )
    print()


def print_targets(rows: dict[str, Row], singles: list[Row], n: int) -> None:
    print("Targets from the issue (stated for N = 1e6; printed only, exit status is agreement)")
    if n != 1_000_000:
        print(f"  measured here at N = {n:,}: indicative only")
    for case, limits in TARGETS:
        row = rows[case]
        for label, limit in limits:
            ratio = row.ratio(label)
            if ratio is None:
                status = f"not evaluated ({row.missing.get(label, 'n/a')})"
                print(f"  {case:<24} mecvoo/{label:<8} <= {limit:.2f}: {status}")
                continue
            status = "MET" if ratio <= limit else "NOT MET"
            if not (row.mecvoo.agree is not False and row.others[label].agree is not False):
                status += " (but the results disagree)"
            engine = "compiled" if _fast.available() else "numpy path (no numba)"
            print(
                f"  {case:<24} mecvoo/{label:<8} {ratio:5.2f} <= {limit:.2f}  {status} ({engine})"
            )
            numpy_path = row.others.get(NUMPY_PATH)
            if numpy_path is not None:
                other = row.others[label].seconds
                print(
                    f"  {'':<24} without numba (numpy path): {numpy_path.seconds / other:5.2f}"
                    " (information)"
                )
    for row in singles:
        micros = row.mecvoo.seconds * 1e6
        limit = SINGLE_CALL_LIMIT_US.get(row.case)
        python = row.others.get(PYTHON_PATH)
        if limit is None:
            print(f"  single float call        {row.case:<30} {micros:5.2f} us (information)")
        else:
            status = "MET" if micros <= limit else "NOT MET"
            engine = "compiled" if python is not None else "straight-line Python (no numba)"
            print(
                f"  single float call        {row.case:<30} {micros:5.2f} us <= {limit:g} us  "
                f"{status} ({engine})"
            )
        if python is not None:
            print(
                f"  {'':<24} before compiling (straight-line Python): "
                f"{python.seconds * 1e6:5.2f} us (information)"
            )
    if any(PYTHON_PATH in row.others for row in singles):
        print(
            "  A float call is compiled once its kernel has been called "
            f"{CALLS_TO_COMPILE[0]:,} to {CALLS_TO_COMPILE[1]:,} times\n  in the process "
            "(_fast_kernels.FLOAT_CALLS_TO_*); timed here compiled from the first call."
        )
    print()


FORWARD = "(a) geodetic -> ECEF"
INVERSE = "(b) ECEF -> geodetic"
LOOK = "(c) look angles"
#: (case, [(library, largest acceptable mecvoo/library time ratio)]) for N = 1e6 (issue 14:
#: with the compiled loops of the ``fast`` extra).
TARGETS = [
    (FORWARD, [("pyproj", 0.3)]),
    (INVERSE, [("pyproj", 0.3)]),
    (LOOK, [("pymap3d", 0.3)]),
]
#: Single float calls with a target [us]; the others are printed as information.
SINGLE_CALL_LIMIT_US = {"ecef_to_geodetic(3 floats)": 3.0}


def numba_status() -> str:
    if not _fast.available():
        return "numba: not installed: mecvoo runs its numpy path (the compiled rows are absent)"
    import numba

    return (
        f"numba {numba.__version__}: batches of {_fast_kernels.COMPILED_MIN_SIZE} points or "
        f"more run compiled, on {_fast_kernels._threads()} threads from "
        f"{2 * _fast_kernels.POINTS_PER_THREAD:,} points"
    )


def measure_threshold(seed: int) -> int:
    """Time the compiled loop and the numpy path on small batches (interleaved, best of 9)."""
    if not _fast.available():
        print("numba is not installed: there is no compiled path to compare")
        return 0
    from mecvoo import rotations

    print(f"Compiled loop vs numpy path by batch size; {cpu_model()}, {os.cpu_count()} CPUs")
    print(f"(mecvoo._fast_kernels.COMPILED_MIN_SIZE is {_fast_kernels.COMPILED_MIN_SIZE})")
    rng = np.random.default_rng(seed)
    sizes = (4, 16, 64, 256, 1024, 4096, 16384)
    cases = {
        "geodetic_to_ecef": lambda n: (
            earth.geodetic_to_ecef,
            *geodetic_sample(rng, n, 0, 1e4)[:3],
        ),
        "ecef_to_geodetic": lambda n: (earth.ecef_to_geodetic, rng.normal(size=(3, n)) * 7e6),
        "look_angles": lambda n: (earth.look_angles, rng.normal(size=(3, n)) * 2e7, 0.7, 0.02, 1.0),
        "dcm_from_euler": lambda n: (rotations.dcm_from_euler, rng.uniform(-3, 3, (3, n))),
        "euler_from_quat": lambda n: (rotations.euler_from_quat, rng.normal(size=(4, n))),
    }
    print("case".ljust(18) + "".join(f"{n:>10}" for n in sizes) + "   (compiled/numpy time)")
    for name, make in cases.items():
        ratios = []
        for n in sizes:
            function, *arguments = make(n)
            saved = _fast_kernels.COMPILED_MIN_SIZE
            _fast_kernels.COMPILED_MIN_SIZE = 1
            try:
                compiled = lambda f=function, a=arguments: f(*a)  # noqa: E731
                numpy_path = numpy_only(compiled)
                compiled()
                best = [float("inf"), float("inf")]
                loops = max(1, 20000 // n)
                for _ in range(9):
                    for k, call in enumerate((compiled, numpy_path)):
                        start = time.perf_counter()
                        for _ in range(loops):
                            call()
                        best[k] = min(best[k], (time.perf_counter() - start) / loops)
            finally:
                _fast_kernels.COMPILED_MIN_SIZE = saved
            ratios.append(best[0] / best[1])
        print(name.ljust(18) + "".join(f"{ratio:10.2f}" for ratio in ratios))
    return 0


# --- cases -----------------------------------------------------------------------------------


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=float, default=1e6, help="batch size (default 1e6)")
    parser.add_argument("--repeats", type=int, default=5, help="timing repeats (default 5)")
    parser.add_argument("--seed", type=int, default=20240601, help="rng seed")
    parser.add_argument(
        "--quick", action="store_true", help="smoke test: N = 1e4, 1 repeat, few single-call loops"
    )
    parser.add_argument(
        "--threshold",
        action="store_true",
        help="measure the batch size from which the compiled loops beat the numpy path",
    )
    args = parser.parse_args(argv)
    if args.threshold:
        return measure_threshold(args.seed)
    n = 10_000 if args.quick else int(args.n)
    repeats = 1 if args.quick else args.repeats
    if n < 2 or repeats < 1:
        parser.error("--n must be at least 2 and --repeats at least 1")

    versions = [f"python {platform.python_version()}", f"numpy {np.__version__}"]
    missing: dict[str, str] = {}
    if pyproj is not None:
        versions.append(f"pyproj {pyproj.__version__} (PROJ {pyproj.proj_version_str})")
    else:
        missing["pyproj"] = "pyproj not installed: skipped"
    if pymap3d is not None:
        versions.append(f"pymap3d {pymap3d.__version__}")
    else:
        missing["pymap3d"] = missing[DEG_TRUE] = "pymap3d not installed: skipped"
    libraries = [label for label in LIBRARIES if label not in missing]

    print("mecvoo.earth vs pyproj and pymap3d (WGS 84)")
    print(
        f"{', '.join(versions)}, mecvoo {mecvoo.__version__}; "
        f"{cpu_model()}, {platform.machine()}, {os.cpu_count()} CPUs"
    )
    for label in LIBRARIES:
        if label in missing:
            print(f"Note: {missing[label]} (its columns are left out).")
    print(f"N = {n:,} points (seed {args.seed}), best of {repeats} (time.perf_counter)")
    print(numba_status())
    coretype = os.environ.get("OPENBLAS_CORETYPE")
    print(
        f"Note: OPENBLAS_CORETYPE may be set on this machine (here: {coretype or 'not set'}); "
        "it does not affect these elementwise ufunc benchmarks."
    )
    print(
        "Units: mecvoo radians, (3, N) arrays; pyproj degrees (Transformer built once, EPSG:4979"
        " <-> EPSG:4978);\n  pymap3d deg=False (radians, its native unit). Conversions are done "
        "before timing.\n  Points: lat uniform in [-90, 90] deg, lon in [-180, 180] deg, h in "
        "[-1, 100] km; look-angle and\n  ENU/NED targets: half at 19 700-20 700 km (GPS-like), "
        "half those near-surface points."
    )
    print()

    data = make_inputs(n, args.seed)
    lat, lon, h, r = data.lat, data.lon, data.h, data.r
    x, y, z = r
    lat0_deg, lon0_deg, h0 = OBSERVER_DEG
    lat0, lon0 = math.radians(lat0_deg), math.radians(lon0_deg)
    tx, ty, tz = data.targets
    transformers: dict[str, object] = {}
    if pyproj is not None:
        transformers["forward"] = pyproj.Transformer.from_crs("EPSG:4979", "EPSG:4978")
        transformers["inverse"] = pyproj.Transformer.from_crs("EPSG:4978", "EPSG:4979")

    def inverse_compare(mine: object, other: object) -> list[Check]:
        near = diff_geodetic(other, mine, data.near_surface, f"|h|<={NEAR_SURFACE_M:g}m")
        return near + diff_geodetic(other, mine, label="all N", tol=False)

    def batch_candidates(
        pyproj_call: Callable[[], object] | None,
        pyproj_convert: Callable[[object], object] | None,
        pymap3d_call: Callable[[], object] | None,
        deg_call: Callable[[], object] | None,
        deg_convert: Callable[[object], object] | None,
        compare: Callable[[object, object], list[Check]],
    ) -> list[Candidate]:
        found = []
        if pyproj is not None and pyproj_call is not None:
            found.append(Candidate("pyproj", pyproj_call, compare, pyproj_convert or (lambda o: o)))
        if pymap3d is not None:
            found.append(Candidate("pymap3d", pymap3d_call, compare))
            found.append(Candidate(DEG_TRUE, deg_call, compare, deg_convert or (lambda o: o)))
        return found

    no_pyproj = {**missing, "pyproj": "n/a (pyproj has no look-angle / ENU / NED call)"}
    g = pymap3d  # short alias; the lambdas below only run when pymap3d is installed
    fw, inv = transformers.get("forward"), transformers.get("inverse")
    batch = [
        bench_batch(
            describe(FORWARD, "ecef_to_geodetic of the result vs the generating lat, lon, h"),
            lambda: earth.geodetic_to_ecef(lat, lon, h),
            lambda out: diff_geodetic(earth.ecef_to_geodetic(out), (lat, lon, h), label="trip"),
            batch_candidates(
                lambda: fw.transform(data.lat_deg, data.lon_deg, h),
                None,
                lambda: g.geodetic2ecef(lat, lon, h, deg=False),
                lambda: g.geodetic2ecef(data.lat_deg, data.lon_deg, h),
                None,
                diff_position,
            ),
            repeats,
            missing,
        ),
        bench_batch(
            describe(INVERSE, "vs the generating lat, lon, h"),
            lambda: earth.ecef_to_geodetic(r),
            lambda out: diff_geodetic(out, (lat, lon, h)),
            batch_candidates(
                lambda: inv.transform(x, y, z),
                degrees_out,
                lambda: g.ecef2geodetic(x, y, z, deg=False),
                lambda: g.ecef2geodetic(x, y, z),
                degrees_out,
                inverse_compare,
            ),
            repeats,
            missing,
            lambda mine, numpy_path: diff_same_geodetic(mine, numpy_path, r),
        ),
        bench_batch(
            describe(LOOK, "aer_to_ecef of the result vs the targets"),
            lambda: earth.look_angles(data.targets, lat0, lon0, h0),
            lambda out: diff_position(earth.aer_to_ecef(*out, lat0, lon0, h0), data.targets),
            batch_candidates(
                None,
                None,
                lambda: g.ecef2aer(tx, ty, tz, lat0, lon0, h0, deg=False),
                lambda: g.ecef2aer(tx, ty, tz, lat0_deg, lon0_deg, h0),
                degrees_out,
                diff_aer,
            ),
            repeats,
            no_pyproj,
        ),
        bench_batch(
            describe("(d) ECEF -> ENU", "enu_to_ecef of the result vs the targets"),
            lambda: earth.ecef_to_enu(data.targets, lat0, lon0, h0),
            lambda out: diff_position(earth.enu_to_ecef(out, lat0, lon0, h0), data.targets),
            batch_candidates(
                None,
                None,
                lambda: g.ecef2enu(tx, ty, tz, lat0, lon0, h0, deg=False),
                lambda: g.ecef2enu(tx, ty, tz, lat0_deg, lon0_deg, h0),
                None,
                diff_position,
            ),
            repeats,
            no_pyproj,
        ),
        bench_batch(
            describe("(d) ECEF -> NED", "ned_to_ecef of the result vs the targets"),
            lambda: earth.ecef_to_ned(data.targets, lat0, lon0, h0),
            lambda out: diff_position(earth.ned_to_ecef(out, lat0, lon0, h0), data.targets),
            batch_candidates(
                None,
                None,
                lambda: g.ecef2ned(tx, ty, tz, lat0, lon0, h0, deg=False),
                lambda: g.ecef2ned(tx, ty, tz, lat0_deg, lon0_deg, h0),
                None,
                diff_position,
            ),
            repeats,
            no_pyproj,
        ),
    ]

    # One point, as Python floats (mecvoo's math fast path); a tuple of 3 floats for ECEF.
    lat1_deg, lon1_deg, h1 = 48.8566, 2.3522, 300.0
    lat1, lon1 = math.radians(lat1_deg), math.radians(lon1_deg)
    p1 = tuple(float(c) for c in earth.geodetic_to_ecef(lat1, lon1, h1))
    t1 = tuple(float(c) for c in earth.geodetic_to_ecef(0.3, 0.2, 20.2e6))  # a GPS-like target

    def single_candidates(
        pyproj_call: Callable[[], object] | None,
        pyproj_convert: Callable[[object], object] | None,
        pymap3d_call: Callable[[], object],
        compare: Callable[[object, object], list[Check]],
    ) -> list[Candidate]:
        found = []
        if pyproj is not None and pyproj_call is not None:
            found.append(Candidate("pyproj", pyproj_call, compare, pyproj_convert or (lambda o: o)))
        if pymap3d is not None:
            found.append(Candidate("pymap3d", pymap3d_call, compare))
        return found

    single_missing = {k: v for k, v in missing.items() if k != DEG_TRUE}
    single = [
        bench_single(
            describe("geodetic_to_ecef(3 floats)", CHECK_DESCRIPTION[FORWARD]),
            lambda: earth.geodetic_to_ecef(lat1, lon1, h1),
            lambda out: diff_geodetic(earth.ecef_to_geodetic(out), (lat1, lon1, h1), label="trip"),
            single_candidates(
                lambda: fw.transform(lat1_deg, lon1_deg, h1),
                None,
                lambda: g.geodetic2ecef(lat1, lon1, h1, deg=False),
                diff_position,
            ),
            repeats,
            args.quick,
            single_missing,
        ),
        bench_single(
            describe("ecef_to_geodetic(3 floats)", CHECK_DESCRIPTION[INVERSE]),
            lambda: earth.ecef_to_geodetic(p1),
            lambda out: diff_geodetic(out, (lat1, lon1, h1)),
            single_candidates(
                lambda: inv.transform(*p1),
                degrees_out,
                lambda: g.ecef2geodetic(*p1, deg=False),
                diff_geodetic,
            ),
            repeats,
            args.quick,
            single_missing,
        ),
        bench_single(
            describe("look_angles(3 + 3 floats)", CHECK_DESCRIPTION[LOOK]),
            lambda: earth.look_angles(t1, lat0, lon0, h0),
            lambda out: diff_position(earth.aer_to_ecef(*out, lat0, lon0, h0), t1),
            single_candidates(
                None, None, lambda: g.ecef2aer(*t1, lat0, lon0, h0, deg=False), diff_aer
            ),
            repeats,
            args.quick,
            {**single_missing, "pyproj": "n/a (pyproj has no look-angle call)"},
        ),
    ]

    far = far_accuracy(data, transformers)

    print_table(f"Batch of N = {n:,} points (time per call on the whole batch)", batch, libraries)
    print_table("(e) Single point (microseconds per call, timeit)", single, libraries)
    print(
        "mecvoo/<library> < 1 means mecvoo is faster (lower is better). check: mecvoo against "
        "the generating\n  coordinates or a round trip through its own inverse; agree: that "
        "library against mecvoo.\n"
        f"  Tolerances: {TOL_M:g} m (positions, h, range), {TOL_GEODETIC_RAD:g} rad (lat, "
        f"lon cos(lat)), {TOL_AER_RAD:g} rad (az cos(el), el).\n"
        "  lon and az are weighted by cos(lat) and cos(el): they are ill-conditioned at the poles "
        "and the zenith.\n"
        f"  (b) is compared with pyproj and pymap3d on the points with |h| <= {NEAR_SURFACE_M:g} m "
        "only; over all N (h up to\n  100 km) the differences are printed as information: "
        "PROJ's inverse (Bowring's one-step formula)\n  loses accuracy with height."
    )
    print()
    print_far(far, min(n, FAR_POINTS))
    print_targets({row.case: row for row in batch}, single, n)

    failed = [
        f"{row.case} ({measure.label})"
        for row in batch + single
        for measure in (row.mecvoo, *row.others.values())
        if measure.agree is False
    ]
    if failed:
        print(f"MISMATCH in: {', '.join(failed)}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
