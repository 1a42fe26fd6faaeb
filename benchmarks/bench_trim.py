"""Trim, envelope, simulation and linearisation of an aircraft: mecvoo beside JSBSim.

Run: ``.venv/bin/python benchmarks/bench_trim.py [--repeats N] [--quick]``

Targets (issues 11 and 12): one full trim <= 1 ms after the model is compiled (JSBSim's trim
of its B747: 7-32 ms on this kind of machine); an envelope of 10 000 (V, h) trims >= 10 000
trims/s; a compiled aircraft simulation >= 1 000 000 RK4 steps/s for one aircraft;
linearising at a trim point and labelling the modes <= 1 ms together (JSBSim's linearisation
of its B747: 1.65 s). mecvoo's aircraft is the course's AIRBUS (``airbus_course``), JSBSim's
its bundled B747; both run in this process, and the CPU model is printed with the figures
(machines differ between sessions: read the ratios, keep a margin).
"""

from __future__ import annotations

import argparse
import math
import platform
import time

import numpy as np
from _machine import cpu_model

from mecvoo import rad
from mecvoo.aircraft import load_aircraft
from mecvoo.controls import Doublet, fly
from mecvoo.flight_model import flight_model
from mecvoo.linear import linearize
from mecvoo.trim import trim


def best(function, repeats: int, number: int = 1) -> float:
    """Best time of ``repeats`` runs of ``number`` calls, per call [s]."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(number):
            function()
        times.append((time.perf_counter() - start) / number)
    return min(times)


def jsbsim_figures(repeats: int) -> dict:
    try:
        import jsbsim
    except ImportError as error:
        return {"error": f"jsbsim not installed ({error}): pip install jsbsim"}
    figures = {"version": jsbsim.__version__}
    fdm = jsbsim.FGFDMExec(jsbsim.get_default_root_dir())
    fdm.set_debug_level(0)
    fdm.load_model("B747")
    fdm["ic/h-sl-ft"] = 10000.0
    fdm["ic/vc-kts"] = 250.0
    fdm["ic/gamma-deg"] = 0.0
    fdm.set_dt(1 / 120)
    fdm.run_ic()
    fdm["propulsion/set-running"] = -1

    def do_trim():
        fdm.run_ic()
        fdm.do_trim(1)

    figures["trim"] = best(do_trim, repeats)
    start = time.perf_counter()
    linearization = jsbsim.FGLinearization(fdm)
    figures["linearisation"] = time.perf_counter() - start
    figures["linearisation_states"] = len(linearization.x0)
    steps = 2000

    def run():
        for _ in range(steps):
            fdm.run()

    figures["steps_per_second"] = steps / best(run, repeats)
    return figures


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--quick", action="store_true", help="fewer points and steps")
    args = parser.parse_args(argv)
    repeats = args.repeats
    print(f"CPU: {cpu_model()}; Python {platform.python_version()}")
    aircraft = load_aircraft("airbus_course")

    start = time.perf_counter()
    model = flight_model(aircraft)
    model.compile()
    derive = time.perf_counter() - start
    start = time.perf_counter()
    level = trim(model, V=200.0, h=3000.0)
    first_trim = time.perf_counter() - start
    single = best(lambda: trim(model, V=200.0, h=3000.0), repeats, 20)
    turn = best(lambda: trim(model, V=200.0, h=3000.0, turn_rate=rad(2.0)), repeats, 20)

    n = 30 if args.quick else 100
    V = np.linspace(130.0, 250.0, n)[:, None]
    h = np.linspace(0.0, 10000.0, n)[None, :]
    trim(model, V=V, h=h)  # compile the batch path
    envelope = best(lambda: trim(model, V=V, h=h), max(2, repeats // 2))
    envelope_rate = n * n / envelope

    start = time.perf_counter()
    linearize(level).modes()
    first_linear = time.perf_counter() - start
    # 20 trim points of their own (no cache of an earlier reference condition helps)
    points = [trim(model, V=V, h=3000.0) for V in np.linspace(180.0, 220.0, 20)]

    def linearise_all() -> None:
        for point in points:
            linearize(point).modes()

    linear = best(linearise_all, repeats) / len(points)

    steps = 2000 if args.quick else 20000
    fly(level, 1.0, dt=0.01, delta_e=Doublet(0.2, 0.2, rad(1.0)), engine="numba")  # compile
    simulation = best(
        lambda: fly(
            level,
            steps * 0.005,
            dt=0.005,
            delta_e=Doublet(1.0, 1.0, rad(1.0)),
            engine="numba",
            output_every=100,
        ),
        max(2, repeats // 2),
    )
    step_rate = steps / simulation

    peers = jsbsim_figures(repeats)
    rows = [
        ("derive + compile the model", derive, None, None),
        ("first trim (compiles the trim problem)", first_trim, None, None),
        ("one level trim", single, 1e-3, peers.get("trim")),
        ("one steady-turn trim", turn, 1e-3, peers.get("trim")),
        ("first linearisation (compiles the Jacobian)", first_linear, None, None),
        ("linearise + label (20 trim points, per point)", linear, 1e-3, peers.get("linearisation")),
    ]
    print(f"\nmecvoo {aircraft.name}; JSBSim {peers.get('version', '-')} B747")
    print(f"{'':46}{'mecvoo':>12}{'target':>10}{'JSBSim':>12}{'ratio':>9}")
    for label, value, target, peer in rows:
        target_text = f"<= {target * 1e3:g} ms" if target else ""
        peer_text = f"{peer * 1e3:.2f} ms" if peer else ""
        ratio = f"{value / peer:.3f}" if peer else ""
        mark = ("  MET" if value <= target else "  MISSED") if target else ""
        print(f"{label:46}{value * 1e3:10.3f} ms{target_text:>10}{peer_text:>12}{ratio:>9}{mark}")
    print(f"{'envelope of ' + str(n * n) + ' trims':46}{envelope_rate:10.0f} /s  >= 10000/s"
          f"{'  MET' if envelope_rate >= 1e4 else '  MISSED'}")  # fmt: skip
    jsb_rate = peers.get("steps_per_second")
    jsb_text = (
        f"   JSBSim {jsb_rate:.0f} steps/s, ratio {step_rate / jsb_rate:.1f}" if jsb_rate else ""
    )
    print(f"{'simulation, one aircraft (numba RK4)':46}{step_rate:10.0f} steps/s  >= 1e6"
          f"{'  MET' if step_rate >= 1e6 else '  MISSED'}{jsb_text}")  # fmt: skip
    if "error" in peers:
        print(peers["error"])
    print(f"\nchecks: trim residual {np.max(np.abs(level.residual)):.1e}, "
          f"alpha {math.degrees(level.alpha):.4f} deg, thrust {level.thrust:.1f} N")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
