"""Benchmark mecvoo's rotation conversions against scipy.spatial.transform.Rotation.

Run from the repository root::

    python benchmarks/bench_rotations.py            # N = 1e6 rotations, best of 5
    python benchmarks/bench_rotations.py --quick    # N = 1e4, 1 repeat (smoke test)
    python benchmarks/bench_rotations.py --n 200000 --repeats 3

Both libraries run in the same process on the same rotations. Each library gets its input in
its own native layout, built before any timing starts: mecvoo is components first (angles
``(3, N)``, DCMs ``(3, 3, N)``, quaternions ``(4, N)`` scalar first), scipy is rotations first
(``(N, 3)``, ``(N, 3, 3)``, ``(N, 4)`` scalar last). Layout conversion is therefore never timed.

Before timing, every case is run once and the two results are compared (mecvoo's passive DCM is
the transpose of scipy's active matrix; quaternions agree up to sign; Euler angles modulo 2 pi),
so the benchmark cannot silently time a wrong result. The script exits with status 1 if any case
disagrees. It makes no assertion about speed.

With numba installed, mecvoo's batches run as compiled loops (mecvoo._fast_kernels); the same
calls with the compiled loops switched off (the numpy path, what runs without numba) are timed
in the same run, interleaved, and printed next to them, checked against the compiled results.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time
import timeit
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy
from _machine import cpu_model
from scipy.spatial.transform import Rotation

import mecvoo
from mecvoo import _fast, _fast_kernels

SEQ_MECVOO = "zyx"  # body-fixed (intrinsic) z-y'-x''
SEQ_SCIPY = "ZYX"  # upper case: intrinsic in scipy

#: Largest acceptable difference between the two libraries (results are O(1)).
TOLERANCE = 1e-9


@dataclass
class Row:
    case: str
    mecvoo_s: float
    scipy_s: float
    max_diff: float
    unit: str  # "ms" (whole batch) or "us" (per call)
    note: str = ""
    numpy_s: float | None = None  # the numpy path (compiled loops off), batches with numba
    numpy_diff: float = 0.0  # max |compiled - numpy path|


Diff = Callable[[np.ndarray, np.ndarray], "float | tuple[float, str]"]


def check(diff: Diff, mecvoo_result: object, scipy_result: object) -> tuple[float, str]:
    result = diff(mecvoo_result, scipy_result)
    return result if isinstance(result, tuple) else (result, "")


# --- agreement checks ------------------------------------------------------------------------


def diff_dcm(C: np.ndarray, M: np.ndarray) -> float:
    """Max |C - M^T| for mecvoo C of shape (3, 3, ...) and scipy M of shape (..., 3, 3)."""
    C = np.asarray(C)
    M = np.asarray(M)
    if M.ndim == 2:
        return float(np.abs(C - M.T).max())
    return float(np.abs(C - M.transpose(2, 1, 0)).max())


def diff_quat(q: np.ndarray, Q: np.ndarray) -> float:
    """Max difference up to sign: mecvoo q (4, ...) scalar first, scipy Q (..., 4) scalar last."""
    q = np.asarray(q)
    Q = np.asarray(Q)
    reordered = Q[..., [3, 0, 1, 2]]
    reordered = reordered.T if reordered.ndim == 2 else reordered
    sign = np.where(np.sum(q * reordered, axis=0) < 0, -1.0, 1.0)
    return float(np.abs(q - sign * reordered).max())


def diff_euler(a: np.ndarray, A: np.ndarray) -> tuple[float, str]:
    """Agreement of mecvoo angles a (3, ...) and scipy angles A (..., 3).

    Near gimbal lock the first and third angles are ill-conditioned (an error of about
    eps / cos(theta)), so two correct libraries can differ there by far more than round-off.
    The well-conditioned comparison is of the rotations themselves: each library rebuilds its
    own DCM from its own angles and the two are compared as in :func:`diff_dcm`. The raw angle
    difference (modulo 2 pi) is returned as a note.
    """
    a = np.asarray(a)
    A = np.asarray(A)
    rebuilt = diff_dcm(
        mecvoo.dcm_from_euler(a, SEQ_MECVOO), Rotation.from_euler(SEQ_SCIPY, A).as_matrix()
    )
    A = A.T if A.ndim == 2 else A
    angles = float(np.abs((a - A + np.pi) % (2 * np.pi) - np.pi).max())
    return rebuilt, f"raw max angle difference {angles:.1e} rad (not used for agree)"


# --- inputs ----------------------------------------------------------------------------------


def make_inputs(n: int, seed: int) -> dict[str, np.ndarray]:
    """Random attitudes in each library's native layout (contiguous arrays, float64).

    Angles are uniform in the principal ranges of "zyx" (psi, phi in [-pi, pi), theta in
    [-pi/2, pi/2)), so that DCM -> Euler must give back the same angles in both libraries.
    The DCMs and quaternions are scipy's for those angles, rearranged once into mecvoo's layout.
    """
    rng = np.random.default_rng(seed)
    angles = np.stack(
        [
            rng.uniform(-np.pi, np.pi, n),
            rng.uniform(-np.pi / 2, np.pi / 2, n),
            rng.uniform(-np.pi, np.pi, n),
        ]
    )
    reference = Rotation.from_euler(SEQ_SCIPY, angles.T)
    M = np.ascontiguousarray(reference.as_matrix())  # (N, 3, 3), active
    Q = np.ascontiguousarray(reference.as_quat())  # (N, 4), scalar last
    return {
        "angles_3N": np.ascontiguousarray(angles),
        "angles_N3": np.ascontiguousarray(angles.T),
        "C_33N": np.ascontiguousarray(M.transpose(2, 1, 0)),  # passive = transpose
        "M_N33": M,
        "q_4N": np.ascontiguousarray(Q[:, [3, 0, 1, 2]].T),
        "Q_N4": Q,
    }


# --- timing ----------------------------------------------------------------------------------


def best_of(func: Callable[[], object], repeats: int) -> float:
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        func()
        best = min(best, time.perf_counter() - start)
    return best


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


def bench_batch(
    name: str,
    mecvoo_call: Callable[[], object],
    scipy_call: Callable[[], object],
    diff: Diff,
    repeats: int,
) -> Row:
    # One untimed run of each: the agreement check, and a warm-up.
    mine = mecvoo_call()
    max_diff, note = check(diff, mine, scipy_call())
    calls = [mecvoo_call, scipy_call]
    numpy_diff = 0.0
    if _fast.available():
        calls.append(numpy_only(mecvoo_call))
        numpy_diff = float(np.abs(np.asarray(mine) - np.asarray(calls[2]())).max())
    best = [float("inf")] * len(calls)
    for _ in range(repeats):  # interleaved, so that drift in machine load hits all alike
        for i, call in enumerate(calls):
            best[i] = min(best[i], best_of(call, 1))
    numpy_s = best[2] if len(best) > 2 else None
    return Row(name, best[0], best[1], max_diff, "ms", note, numpy_s, numpy_diff)


def per_call(func: Callable[[], object], repeats: int, quick: bool) -> float:
    timer = timeit.Timer(func)
    loops = 200 if quick else max(timer.autorange()[0], 1000)
    return min(timer.repeat(repeat=repeats, number=loops)) / loops


def bench_single(
    name: str,
    mecvoo_call: Callable[[], object],
    scipy_call: Callable[[], object],
    diff: Diff,
    repeats: int,
    quick: bool,
) -> Row:
    max_diff, note = check(diff, mecvoo_call(), scipy_call())
    mecvoo_s = per_call(mecvoo_call, repeats, quick)
    scipy_s = per_call(scipy_call, repeats, quick)
    return Row(name, mecvoo_s, scipy_s, max_diff, "us", note)


# --- report ----------------------------------------------------------------------------------


def format_time(seconds: float, unit: str) -> str:
    scale = 1e3 if unit == "ms" else 1e6
    return f"{seconds * scale:10.3f} {unit}"


def print_table(title: str, rows: list[Row]) -> None:
    headers = ["case", "mecvoo", "scipy", "mecvoo/scipy", "max |diff|", "agree"]
    numpy_path = any(row.numpy_s is not None for row in rows)
    if numpy_path:
        headers += ["numpy path", "numpy/scipy", "|compiled - numpy|"]
    cells = []
    for row in rows:
        cell = [
            row.case,
            format_time(row.mecvoo_s, row.unit),
            format_time(row.scipy_s, row.unit),
            f"{row.mecvoo_s / row.scipy_s:.2f}",
            f"{row.max_diff:.1e}",
            "ok" if row.max_diff <= TOLERANCE else "MISMATCH",
        ]
        if numpy_path:
            if row.numpy_s is None:
                cell += ["-", "-", "-"]
            else:
                cell += [
                    format_time(row.numpy_s, row.unit),
                    f"{row.numpy_s / row.scipy_s:.2f}",
                    f"{row.numpy_diff:.1e}",
                ]
        cells.append(cell)
    widths = [max(len(h), *(len(c[i]) for c in cells)) for i, h in enumerate(headers)]

    def line(items) -> str:
        first = items[0].ljust(widths[0])
        rest = (item.rjust(width) for item, width in zip(items[1:], widths[1:], strict=True))
        return "  ".join([first, *rest])

    print(title)
    print(line(headers))
    print("  ".join("-" * width for width in widths))
    for cell in cells:
        print(line(cell))
    for row in rows:
        if row.note:
            print(f"  {row.case}: {row.note}")
    print()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=float, default=1e6, help="batch size (default 1e6)")
    parser.add_argument("--repeats", type=int, default=5, help="timing repeats (default 5)")
    parser.add_argument("--seed", type=int, default=20240601, help="rng seed")
    parser.add_argument(
        "--quick", action="store_true", help="smoke test: N = 1e4, 1 repeat, few single-call loops"
    )
    args = parser.parse_args(argv)
    n = 10_000 if args.quick else int(args.n)
    repeats = 1 if args.quick else args.repeats
    if n < 1 or repeats < 1:
        parser.error("--n and --repeats must be at least 1")

    print("mecvoo rotations vs scipy.spatial.transform.Rotation")
    print(
        f"python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}, "
        f"mecvoo {mecvoo.__version__}; {cpu_model()}, {platform.machine()}, {os.cpu_count()} CPUs"
    )
    if _fast.available():
        import numba

        print(
            f"numba {numba.__version__}: mecvoo's batches run compiled (the 'numpy path' columns "
            "time the same calls without it)"
        )
    else:
        print("numba is not installed: mecvoo runs its numpy path")
    print(f"N = {n:,} random rotations (seed {args.seed}), best of {repeats} (time.perf_counter)")
    coretype = os.environ.get("OPENBLAS_CORETYPE")
    print(
        f"Note: OPENBLAS_CORETYPE may be set on this machine (here: {coretype or 'not set'}); "
        "it does not affect these elementwise ufunc benchmarks."
    )
    print(
        "Inputs are built in each library's native layout before timing (mecvoo components "
        "first:\n  (3,N) angles, (3,3,N) DCMs, (4,N) scalar-first quaternions; scipy (N,3), "
        "(N,3,3), (N,4) scalar last),\n  so layout conversion is not timed. Each case is run "
        "once untimed to check that the libraries agree."
    )
    print()

    data = make_inputs(n, args.seed)
    a, A = data["angles_3N"], data["angles_N3"]
    C, M = data["C_33N"], data["M_N33"]
    q, Q = data["q_4N"], data["Q_N4"]

    batch = [
        bench_batch(
            "(a) Euler zyx -> DCM",
            lambda: mecvoo.dcm_from_euler(a, SEQ_MECVOO),
            lambda: Rotation.from_euler(SEQ_SCIPY, A).as_matrix(),
            diff_dcm,
            repeats,
        ),
        bench_batch(
            "(b) DCM -> Euler zyx",
            lambda: mecvoo.euler_from_dcm(C, SEQ_MECVOO),
            lambda: Rotation.from_matrix(M).as_euler(SEQ_SCIPY),
            diff_euler,
            repeats,
        ),
        bench_batch(
            "(c) DCM -> quaternion",
            lambda: mecvoo.quat_from_dcm(C),
            lambda: Rotation.from_matrix(M).as_quat(),
            diff_quat,
            repeats,
        ),
        bench_batch(
            "(d) quaternion -> DCM",
            lambda: mecvoo.dcm_from_quat(q),
            lambda: Rotation.from_quat(Q).as_matrix(),
            diff_dcm,
            repeats,
        ),
        bench_batch(
            "(e) Euler zyx -> quaternion",
            lambda: mecvoo.quat_from_euler(a, SEQ_MECVOO),
            lambda: Rotation.from_euler(SEQ_SCIPY, A).as_quat(),
            diff_quat,
            repeats,
        ),
    ]

    # One rotation. mecvoo: a tuple of Python floats, or a (3, 3) float64 array for a DCM;
    # scipy: float64 arrays of shape (3,), (3, 3), (4,).
    angles1 = (0.1, 0.2, 0.3)
    angles1_scipy = np.array(angles1)
    M1 = Rotation.from_euler(SEQ_SCIPY, angles1_scipy).as_matrix()
    C1 = np.ascontiguousarray(M1.T)
    Q1 = Rotation.from_euler(SEQ_SCIPY, angles1_scipy).as_quat()
    q1 = tuple(float(x) for x in Q1[[3, 0, 1, 2]])
    # float calls through their compiled scalar forms from the first call, the state that a
    # loop of calls reaches (see mecvoo._fast_kernels.FLOAT_CALLS_TO_LOAD)
    calls = _fast_kernels.FLOAT_CALLS_TO_LOAD, _fast_kernels.FLOAT_CALLS_TO_COMPILE
    for name in ("FLOAT_CALLS_TO_LOAD", "FLOAT_CALLS_TO_START", "FLOAT_CALLS_TO_COMPILE"):
        setattr(_fast_kernels, name, 1)
    _fast_kernels.forget_float_kernels()
    single = [
        bench_single(
            "dcm_from_euler(3 floats)",
            lambda: mecvoo.dcm_from_euler(angles1, SEQ_MECVOO),
            lambda: Rotation.from_euler(SEQ_SCIPY, angles1_scipy).as_matrix(),
            diff_dcm,
            repeats,
            args.quick,
        ),
        bench_single(
            "euler_from_dcm((3,3) array)",
            lambda: mecvoo.euler_from_dcm(C1, SEQ_MECVOO),
            lambda: Rotation.from_matrix(M1).as_euler(SEQ_SCIPY),
            diff_euler,
            repeats,
            args.quick,
        ),
        bench_single(
            "quat_from_dcm((3,3) array)",
            lambda: mecvoo.quat_from_dcm(C1),
            lambda: Rotation.from_matrix(M1).as_quat(),
            diff_quat,
            repeats,
            args.quick,
        ),
        bench_single(
            "dcm_from_quat(4 floats)",
            lambda: mecvoo.dcm_from_quat(q1),
            lambda: Rotation.from_quat(Q1).as_matrix(),
            diff_dcm,
            repeats,
            args.quick,
        ),
        bench_single(
            "quat_from_euler(3 floats)",
            lambda: mecvoo.quat_from_euler(angles1, SEQ_MECVOO),
            lambda: Rotation.from_euler(SEQ_SCIPY, angles1_scipy).as_quat(),
            diff_quat,
            repeats,
            args.quick,
        ),
    ]

    print_table(f"Batch of N = {n:,} rotations (time per call on the whole batch)", batch)
    print_table("Single rotation (microseconds per call, timeit)", single)
    if _fast.available():
        print(
            f"Single rotations run compiled (as after {calls[0]:,} to {calls[1]:,} calls of a "
            "kernel in a process)."
        )
    print("mecvoo/scipy < 1 means mecvoo is faster (lower is better).")
    print(
        "max |diff|: DCMs as mecvoo C vs scipy matrix transposed; quaternions up to sign "
        "(scalar first vs last);\n  Euler angles as the DCMs each library rebuilds from its own "
        "angles (raw angles are ill-conditioned near gimbal lock).\n"
        f"  agree = max |diff| <= {TOLERANCE:g}."
    )

    mismatches = [row.case for row in batch + single if not row.max_diff <= TOLERANCE]
    mismatches += [f"{row.case} (vs numpy path)" for row in batch if row.numpy_diff > 1e-14]
    if mismatches:
        print(f"MISMATCH (max |diff| > {TOLERANCE:g}) in: {', '.join(mismatches)}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
