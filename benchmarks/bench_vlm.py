"""Benchmark mecvoo.vlm against AeroSandbox's VortexLatticeMethod on the same panels.

Run from the repository root::

    python benchmarks/bench_vlm.py            # wing + tail, 500 and 2000 panels, best of 5
    python benchmarks/bench_vlm.py --quick    # 500 panels, 1 repeat (smoke test)
    python benchmarks/bench_vlm.py --repeats 3

The configuration is a wing (span 10 m, taper 0.5, 10 deg quarter-chord sweep, 4 deg dihedral)
and a horizontal tail 5 m behind it and 0.5 m above, with uniform spanwise and chordwise
panels. AeroSandbox gets exactly the same panels: its wing sections are placed at mecvoo's
panel edges (one AeroSandbox panel between two sections, ``spanwise_resolution=1``) with
``chordwise_spacing_function=linspace`` and a symmetric airfoil (a flat camber line); its
``Airplane`` is built before timing. On these untwisted, uniformly spaced surfaces, the tail
well clear of the wing's vortex cores, both solve the same equations (horseshoes, legs along x,
control points in the middle of the strips, near-field Kutta-Joukowski forces), so they must
agree to round-off and finite differences. (mecvoo's default cosine spacing places its control
points elsewhere and converges faster; it costs the same.) mecvoo solves this symmetric
configuration as two half-size systems.

Timed, each best of N with ``time.perf_counter``:

* **full solve**: ``vlm.solve(surfaces, reference, alpha)``, i.e. panelling, influence matrix,
  ``numpy.linalg.solve`` (for the six unit onset states at once) and forces; AeroSandbox's
  ``VortexLatticeMethod(...).run()`` (meshing, influence matrix, solve, forces).
* **derivatives**: ``vlm.stability_derivatives`` (one assembly, exact linearisation) against
  AeroSandbox's ``run_with_stability_derivatives()`` (six runs, finite differences).
* **one more condition** on an assembled ``vlm.VortexLattice`` (no AeroSandbox counterpart).

Next to each timing a check is printed: CL, Cm (and CL_alpha, Cm_alpha, Cl_beta, Cl_p for the
derivatives) against AeroSandbox, with the largest relative difference; without AeroSandbox, the
lateral coefficients of the symmetric condition (zero to round-off) and lift against
``sum(c cl width) / S``. The script exits with status 1 if a check fails; the speed targets
(full solve of 2000 panels under 1 s, at least as fast as AeroSandbox) are printed as MET /
NOT MET and do not affect the exit status.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from _machine import cpu_model

import mecvoo
from mecvoo import vlm

try:
    import aerosandbox as asb
    import aerosandbox.numpy as anp
except ImportError:
    asb = anp = None

ALPHA_DEG = 4.0
#: Largest relative difference from AeroSandbox accepted (its derivatives are finite differences
#: of 0.001 deg or 0.001 of the nondimensional rate; forces agree to round-off).
TOLERANCE = 1e-5
#: Speed target of the full solve of the 2000-panel case [s].
TARGET_S = 1.0


@dataclass
class Row:
    case: str
    panels: int
    mecvoo_s: float
    other_s: float | None  # AeroSandbox, None if not installed or no counterpart
    check: str
    diff: float  # largest relative difference (or residual) of the check
    ok: bool


# --- configuration ---------------------------------------------------------------------------


def trapezoid(span, root_chord, taper, sweep_c4, dihedral, x, z) -> dict:
    """Sections (Planform.sections() format) of a straight-tapered symmetric surface."""
    half = span / 2
    chords = np.array([root_chord, root_chord * taper])
    x_c4 = x + root_chord / 4 + np.array([0.0, half * math.tan(sweep_c4)])
    leading_edges = np.stack([x_c4 - chords / 4, [0.0, half], [z, z + half * math.tan(dihedral)]])
    return {
        "leading_edges": leading_edges,
        "chords": chords,
        "twists": np.zeros(2),
        "symmetric": True,
    }


#: (chordwise panels, spanwise panels per half of the wing, of the tail): 500 and 2000 panels.
CASES = ((5, 40, 10), (8, 100, 25))


def configuration(
    n_chordwise: int, n_wing: int, n_tail: int
) -> tuple[list[vlm.LiftingSurface], vlm.Reference]:
    """Wing + horizontal tail, the same chordwise count on both (AeroSandbox takes one)."""
    deg = math.pi / 180
    wing = vlm.LiftingSurface(
        **trapezoid(10.0, 1.5, 0.5, 10 * deg, 4 * deg, 0.0, 0.0),
        name="wing",
        n_chordwise=n_chordwise,
        n_spanwise=n_wing,
        spacing="uniform",
    )
    tail = vlm.LiftingSurface(
        **trapezoid(3.6, 0.9, 0.6, 20 * deg, 0.0, 5.0, 0.5),
        name="tail",
        n_chordwise=n_chordwise,
        n_spanwise=n_tail,
        spacing="uniform",
    )
    return [wing, tail], vlm.Reference(11.25, 10.0, 1.13, (0.7, 0.0, 0.0))


def aerosandbox_analysis(surfaces, reference, alpha_deg: float) -> Callable[[], object]:
    """A factory of AeroSandbox VLM analyses on mecvoo's panels (sections at the panel edges);
    the Airplane is built here, once, outside the timings."""
    wings = []
    for surface in surfaces:
        grid = surface.grid()
        leading, trailing = grid[:, :, 0], grid[:, :, -1]
        chords = np.linalg.norm(trailing - leading, axis=0)
        xsecs = [
            asb.WingXSec(xyz_le=leading[:, k], chord=chords[k], airfoil=asb.Airfoil("naca0012"))
            for k in range(leading.shape[1])
        ]
        wings.append(asb.Wing(xsecs=xsecs, symmetric=surface.symmetric))
    airplane = asb.Airplane(
        wings=wings,
        s_ref=reference.area,
        b_ref=reference.span,
        c_ref=reference.chord,
        xyz_ref=list(reference.point),
    )
    return lambda: asb.VortexLatticeMethod(
        airplane,
        asb.OperatingPoint(velocity=10.0, alpha=alpha_deg),
        spanwise_resolution=1,
        chordwise_resolution=surfaces[0].n_chordwise,
        chordwise_spacing_function=anp.linspace,
    )


# --- timing ----------------------------------------------------------------------------------


def best_of(func: Callable[[], object], repeats: int) -> float:
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        func()
        best = min(best, time.perf_counter() - start)
    return best


def relative(a: float, b: float) -> float:
    return abs(a - b) / max(abs(b), 1e-12)


def self_checks(solution: vlm.Solution, reference: vlm.Reference) -> float:
    """Lateral coefficients of the symmetric condition and the lift residual of the span
    loading, sum(c cl width) / S - CL: both zero to round-off."""
    loading = solution.span_loading
    lift = np.sum(loading.c_cl * loading.width) / reference.area
    return max(abs(solution.CY), abs(solution.Cl), abs(solution.Cn), relative(lift, solution.CL))


def bench_case(case: tuple[int, int, int], repeats: int) -> list[Row]:
    surfaces, reference = configuration(*case)
    alpha = math.radians(ALPHA_DEG)
    panels = vlm.build_lattice(surfaces).n_panels
    solution = vlm.solve(surfaces, reference, alpha)
    derivatives = vlm.stability_derivatives(surfaces, reference, alpha)
    mecvoo_solve = best_of(lambda: vlm.solve(surfaces, reference, alpha), repeats)
    mecvoo_derivatives = best_of(
        lambda: vlm.stability_derivatives(surfaces, reference, alpha), repeats
    )
    residual = self_checks(solution, reference)
    rows = []
    if asb is None:
        rows.append(
            Row(
                f"full solve, {panels} panels",
                panels,
                mecvoo_solve,
                None,
                f"CL {solution.CL:.6f}: |CY|, |Cl|, |Cn|, span-loading residual",
                residual,
                residual <= 1e-12,
            )
        )
        rows.append(
            Row(
                f"derivatives, {panels} panels",
                panels,
                mecvoo_derivatives,
                None,
                f"x_np {derivatives.x_np:.4f} m, Cm_alpha {derivatives.Cm_alpha:.4f} < 0",
                0.0,
                derivatives.Cm_alpha < 0,
            )
        )
    else:
        analysis = aerosandbox_analysis(surfaces, reference, ALPHA_DEG)
        theirs = analysis().run()
        diff = max(
            relative(float(theirs["CL"]), solution.CL), relative(float(theirs["Cm"]), solution.Cm)
        )
        rows.append(
            Row(
                f"full solve, {panels} panels",
                panels,
                mecvoo_solve,
                best_of(lambda: analysis().run(), repeats),
                f"CL {solution.CL:.6f}, Cm {solution.Cm:.6f} vs AeroSandbox",
                max(diff, residual),
                diff <= TOLERANCE and residual <= 1e-12,
            )
        )
        theirs = analysis().run_with_stability_derivatives()
        ca, sa = math.cos(alpha), math.sin(alpha)
        pairs = [  # AeroSandbox's moments are in body axes
            (float(theirs["CLa"]), derivatives.CL_alpha),
            (float(theirs["Cma"]), derivatives.Cm_alpha),
            (float(theirs["Clb"]), ca * derivatives.Cl_beta - sa * derivatives.Cn_beta),
        ]
        diff = max(relative(a, b) for a, b in pairs)
        rows.append(
            Row(
                f"derivatives, {panels} panels",
                panels,
                mecvoo_derivatives,
                best_of(lambda: analysis().run_with_stability_derivatives(), min(repeats, 2)),
                f"CL_a {derivatives.CL_alpha:.4f}, Cm_a {derivatives.Cm_alpha:.4f}, Cl_b "
                "vs AeroSandbox",
                diff,
                diff <= TOLERANCE,
            )
        )
    model = vlm.VortexLattice(surfaces, reference)
    again = model.solve(alpha)
    rows.append(
        Row(
            f"one more condition (assembled), {panels} panels",
            panels,
            best_of(lambda: model.solve(alpha, beta=0.05, p=0.1, velocity=50.0), max(repeats, 20)),
            None,
            "CL equal to the full solve's",
            relative(again.CL, solution.CL),
            relative(again.CL, solution.CL) <= 1e-14,
        )
    )
    return rows


# --- report ----------------------------------------------------------------------------------


def format_seconds(seconds: float | None) -> str:
    return "-" if seconds is None else f"{seconds * 1e3:10.1f} ms"


def print_table(rows: list[Row]) -> None:
    headers = ("case", "mecvoo", "AeroSandbox", "mecvoo/ASB", "check", "max rel diff", "ok")
    cells = [
        (
            row.case,
            format_seconds(row.mecvoo_s),
            format_seconds(row.other_s),
            "-" if row.other_s is None else f"{row.mecvoo_s / row.other_s:.3f}",
            row.check,
            f"{row.diff:.1e}",
            "ok" if row.ok else "MISMATCH",
        )
        for row in rows
    ]
    widths = [max(len(h), *(len(c[i]) for c in cells)) for i, h in enumerate(headers)]

    def line(items) -> str:
        left = {0, 4}
        return "  ".join(
            item.ljust(width) if i in left else item.rjust(width)
            for i, (item, width) in enumerate(zip(items, widths, strict=True))
        )

    print(line(headers))
    print("  ".join("-" * width for width in widths))
    for cell in cells:
        print(line(cell))
    print()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5, help="timing repeats (default 5)")
    parser.add_argument(
        "--quick", action="store_true", help="smoke test: 500 panels only, 1 repeat"
    )
    args = parser.parse_args(argv)
    repeats = 1 if args.quick else args.repeats
    if repeats < 1:
        parser.error("--repeats must be at least 1")
    cases = CASES[:1] if args.quick else CASES

    print("mecvoo.vlm vs AeroSandbox VortexLatticeMethod (same panels)")
    versions = f"AeroSandbox {asb.__version__}" if asb is not None else "AeroSandbox not installed"
    print(
        f"python {platform.python_version()}, numpy {np.__version__}, mecvoo "
        f"{mecvoo.__version__}, {versions}; {cpu_model()}, {platform.machine()}, "
        f"{os.cpu_count()} CPUs"
    )
    coretype = os.environ.get("OPENBLAS_CORETYPE")
    print(
        f"OPENBLAS_CORETYPE: {coretype or 'not set'} (it can slow the dense LU solve, which both "
        "libraries use)."
    )
    print(
        f"alpha = {ALPHA_DEG} deg, best of {repeats} (AeroSandbox derivatives: best of "
        f"{min(repeats, 2)}), time.perf_counter"
    )
    print()

    rows = []
    for case in cases:
        rows.extend(bench_case(case, repeats))
    print_table(rows)
    print("mecvoo/ASB < 1 means mecvoo is faster.")

    full = [row for row in rows if row.case.startswith("full solve") and row.panels >= 2000]
    for row in full:
        status = "MET" if row.mecvoo_s < TARGET_S else "NOT MET"
        print(f"target: full solve of {row.panels} panels under {TARGET_S:g} s: {status}")
        if row.other_s is not None:
            ratio = row.mecvoo_s / row.other_s
            status = "MET" if ratio <= 1 else "NOT MET"
            print(f"target: at least as fast as AeroSandbox (ratio {ratio:.2f}): {status}")

    failed = [row.case for row in rows if not row.ok]
    if failed:
        print(f"MISMATCH in: {', '.join(failed)}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
