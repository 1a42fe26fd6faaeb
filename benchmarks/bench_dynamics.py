"""Benchmark mecvoo.dynamics: model build and compile time, RK4 steps per second, against JSBSim.

Run from the repository root::

    python benchmarks/bench_dynamics.py            # 60 s flights, a batch of 10 000 aircraft
    python benchmarks/bench_dynamics.py --quick    # short runs (smoke test)
    python benchmarks/bench_dynamics.py --bodies 2000 --batch-seconds 10 --repeats 3

The cases:

1. Build and compile time of the 12-state flat-Earth model (``rigid_body("euler")``): the sympy
   derivation and ``compile()`` (``lambdify`` with common-subexpression elimination) timed in a
   fresh subprocess, then numba's JIT compile of the force function and of the RK4 loop (the
   first ``simulate(..., engine="numba")`` call), and the second calls, which reuse both.
2. A light aircraft (Cessna-172-like): linear aerodynamic coefficients, constant density and
   constant thrust along body x, trimmed for level flight at 50 m/s. One Python function is
   the force model of both engines: called as it is by the numpy engine (numpy functions on
   arrays), and compiled by ``numba.njit`` for the numba engine; the two are checked to agree.
3. One aircraft, 60 s at 120 Hz (7200 RK4 steps): steps per second with ``engine="numba"`` and
   ``engine="numpy"``, and JSBSim's bundled B747 and c172x (trimmed, engines running) over the
   same 7200 steps of 1/120 s in the same process.
4. A batch of 10 000 aircraft (masses, inertias, initial speeds and small lateral disturbances
   drawn from a seeded rng), 60 s at 120 Hz, numba engine, only the final state kept: body-steps
   per second; and the numpy engine on the same batch over a shorter run.
5. Correctness: the engines agree on the single trajectory; every flight stays finite and
   bounded; batch body k equals the single run of body k; a torque-free, gravity-free tumbling
   body keeps its kinetic energy.

Each timing is best of N (``time.perf_counter``), and every timed run is checked. The script
exits with status 1 only if a check fails; the issue's speed targets are printed as MET / NOT
MET and do not affect the exit status.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import subprocess
import sys
import textwrap
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from _machine import cpu_model

import mecvoo
from mecvoo import rotations
from mecvoo._fast import one_thread
from mecvoo.dynamics import RigidBodyModel, rigid_body, simulate

try:
    import numba
except ImportError as error:  # numba is needed for the compiled engine, the point of this file
    numba = None
    NUMBA_ERROR = str(error)

# --- the aircraft (Cessna 172-like, SI units; coefficients per radian) -----------------------

MASS = 1043.0  # kg
IXX, IYY, IZZ, IXZ = 1285.0, 1825.0, 2667.0, 0.0  # kg m^2
AIRCRAFT = {"m": MASS, "Ixx": IXX, "Iyy": IYY, "Izz": IZZ, "Ixz": IXZ, "g": 9.80665}
RHO = 1.0  # kg/m^3, constant
S, SPAN, CHORD = 16.2, 10.9, 1.49  # wing area m^2, span b m, mean chord c m
CL_0, CL_ALPHA, CL_Q, CL_DE = 0.31, 5.143, 3.9, 0.43  # lift
CD_0, K_INDUCED = 0.031, 0.054  # drag polar CD = CD0 + k CL^2
CY_BETA = -0.31  # side force
CROLL_BETA, CROLL_P, CROLL_R = -0.089, -0.47, 0.096  # rolling moment Cl
CM_0, CM_ALPHA, CM_Q, CM_DE = -0.015, -0.89, -12.4, -1.28  # pitching moment
CN_BETA, CN_P, CN_R = 0.065, -0.03, -0.099  # yawing moment
TRIM_SPEED, ALTITUDE = 50.0, 1000.0  # m/s, m (z_n = -1000 m)

RATE_HZ = 120
DT = 1.0 / RATE_HZ
FLIGHT_S = 60.0

#: Tolerances of the checks.
TOL_FORCES = 1e-12  # njit vs numpy force function, relative to each component's largest value
TOL_ENGINES = 1e-9  # numba vs numpy trajectory, relative to each state's largest value
TOL_BATCH = 1e-12  # batch body k vs the single run of body k, same scale
#: quaternion vs Euler-angle attitude, the same flights: RK4 truncates the two state sets
#: differently (measured 2e-10 after 60 s); relative to each state's largest value
TOL_ATTITUDES = 1e-8
TOL_ENERGY = 1e-9  # torque-free, gravity-free kinetic energy drift, relative
#: A flight is "bounded" if it stays finite and within these limits over the whole run.
SPEED_RANGE = (25.0, 100.0)  # m/s
MAX_ANGLE = math.radians(60.0)  # |theta|, |phi|
MAX_ALTITUDE_CHANGE = 1000.0  # m

#: The issue's targets.
BUILD_LIMIT_S = 5.0
SINGLE_TARGET = 1_500_000  # steps/s, one aircraft, numba (issue 14)
BATCH_TARGET = 10_000_000  # body-steps/s, 10 000 aircraft, numba, 2 cores (issue 14)
BATCH_PER_SINGLE_TARGET = 5.0  # the batch's body-steps/s over one aircraft's steps/s
JSBSIM_ISSUE_B747 = 78_000  # steps/s quoted in the issue for JSBSim's B747 on this machine
#: JSBSim aircraft timed: (model, altitude ft, calibrated airspeed kt).
JSBSIM_AIRCRAFT = (("B747", 20_000.0, 250.0), ("c172x", 5_000.0, 97.0))


def make_forces(elevator: float, thrust: float, xp: Any = np, rates: int = 9) -> Callable:
    """The aircraft's force model ``forces(t, state, parameters) -> (X, Y, Z, L, M, N)``.

    Only numpy functions that numba also compiles are used, so the same function is the numpy
    engine's model (state (12,) or (12, N): returns (6,) or (6, N)) and, through
    ``numba.njit``, the numba engine's (one body). ``elevator`` [rad] and ``thrust`` [N] are
    constants of the closure (numba freezes them at compile time). With ``xp=SYMPY`` it
    returns the six sympy expressions of a symbolic state: the same model written into the
    equations of motion (case 4b). ``rates`` is the index of p in the state: 9 for the
    Euler-angle model, 10 for the quaternion model (case 4c).

    alpha = atan2(w, u), beta = asin(v / V); lift and drag act along -z and -x of the wind
    axes and are rotated to body axes (cos alpha = u / sqrt(u^2 + w^2) and the like, the same
    values without four more trigonometric calls); the side force CY acts along body y.
    """

    def forces(t, state, parameters):
        u, v, w = state[3], state[4], state[5]
        p, q, r = state[rates], state[rates + 1], state[rates + 2]
        speed_xz = xp.sqrt(u * u + w * w)
        speed = xp.sqrt(u * u + v * v + w * w)
        alpha = xp.arctan2(w, u)
        beta = xp.arcsin(v / speed)
        cos_a, sin_a = u / speed_xz, w / speed_xz
        cos_b, sin_b = speed_xz / speed, v / speed
        qbar_s = 0.5 * RHO * speed * speed * S
        p_hat = p * SPAN / (2.0 * speed)
        q_hat = q * CHORD / (2.0 * speed)
        r_hat = r * SPAN / (2.0 * speed)
        c_lift = CL_0 + CL_ALPHA * alpha + CL_Q * q_hat + CL_DE * elevator
        lift = qbar_s * c_lift
        drag = qbar_s * (CD_0 + K_INDUCED * c_lift * c_lift)
        x = -drag * cos_a * cos_b + lift * sin_a + thrust
        y = -drag * sin_b + qbar_s * CY_BETA * beta
        z = -drag * sin_a * cos_b - lift * cos_a
        roll = qbar_s * SPAN * (CROLL_BETA * beta + CROLL_P * p_hat + CROLL_R * r_hat)
        pitch = qbar_s * CHORD * (CM_0 + CM_ALPHA * alpha + CM_Q * q_hat + CM_DE * elevator)
        yaw = qbar_s * SPAN * (CN_BETA * beta + CN_P * p_hat + CN_R * r_hat)
        return xp.array([x, y, z, roll, pitch, yaw])

    return forces


class SympyFunctions:
    """The functions of ``make_forces`` on sympy expressions."""

    sqrt = staticmethod(lambda x: __import__("sympy").sqrt(x))
    arctan2 = staticmethod(lambda y, x: __import__("sympy").atan2(y, x))
    arcsin = staticmethod(lambda x: __import__("sympy").asin(x))
    array = staticmethod(lambda values: list(values))


SYMPY = SympyFunctions()


def symbolic_model(elevator: float, thrust: float) -> RigidBodyModel:
    """The rigid body with the aircraft's forces written into its equations (no inputs): the
    whole right-hand side runs in the vectorised batch loop."""
    body = rigid_body("euler")
    forces = make_forces(elevator, thrust, SYMPY)(0.0, body.states, body.parameters)
    rhs = body.rhs.xreplace(dict(zip(body.inputs, forces, strict=True)))
    name = "Cessna 172-like, forces in the equations"
    gravity, transport = body._gravity_body, body._transport
    return RigidBodyModel(name, body.states, (), body.parameters, rhs, "euler", gravity, transport)


def level_state(alpha: float, speed: float = TRIM_SPEED) -> np.ndarray:
    """Wings level, heading north at ALTITUDE, flight path angle 0 (theta = alpha)."""
    state = np.zeros(12)
    state[2] = -ALTITUDE
    state[3], state[5] = speed * math.cos(alpha), speed * math.sin(alpha)
    state[7] = alpha
    return state


def trim() -> tuple[float, float, float, float]:
    """(alpha, elevator, thrust, residual): u_dot = w_dot = q_dot = 0 in level flight at
    TRIM_SPEED, from mecvoo's compiled model and the numpy force function (scipy fsolve)."""
    from scipy.optimize import fsolve

    compiled = rigid_body("euler").compile()
    params = np.array([MASS, IXX, IYY, IZZ, 0.0, IXZ, 0.0, AIRCRAFT["g"]])

    def residual(z: np.ndarray) -> list[float]:
        alpha, elevator, thrust = z
        state = level_state(alpha)
        rates = compiled(state, make_forces(elevator, thrust)(0.0, state, params), params)
        return [rates[3], rates[5], rates[10]]

    solution = fsolve(residual, [0.05, 0.0, 1000.0], xtol=1e-13)
    alpha, elevator, thrust = (float(value) for value in solution)
    return alpha, elevator, thrust, float(np.abs(residual(solution)).max())


def single_start(alpha: float) -> np.ndarray:
    """The single aircraft: trimmed, then disturbed (+2 m/s, 1 m/s sideslip, 0.05 rad/s roll),
    so that the phugoid, Dutch roll and roll modes all move and no state stays at zero."""
    state = level_state(alpha, TRIM_SPEED + 2.0)
    state[4], state[9] = 1.0, 0.05
    return state


def batch_inputs(alpha: float, n: int, seed: int) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """n aircraft: mass and inertias x U(0.85, 1.15), speed U(45, 55) m/s, sideslip velocity
    U(-1, 1) m/s, roll rate U(-0.05, 0.05) rad/s; same trimmed attitude, elevator and thrust."""
    rng = np.random.default_rng(seed)
    scale = rng.uniform(0.85, 1.15, n)
    speed = rng.uniform(45.0, 55.0, n)
    states = np.repeat(level_state(alpha)[:, None], n, axis=1)
    states[3], states[5] = speed * math.cos(alpha), speed * math.sin(alpha)
    states[4] = rng.uniform(-1.0, 1.0, n)
    states[9] = rng.uniform(-0.05, 0.05, n)
    params = {name: value * scale for name, value in AIRCRAFT.items() if name != "g"}
    params["g"] = np.full(n, AIRCRAFT["g"])
    return np.ascontiguousarray(states), params


def body_params(params: dict[str, np.ndarray], k: int) -> dict[str, float]:
    return {name: float(value[k]) for name, value in params.items()}


# --- checks ----------------------------------------------------------------------------------


@dataclass
class Check:
    name: str
    value: float
    tol: float | None  # None: information only
    detail: str = ""
    ok_override: bool | None = None  # for checks that are not "value <= tol"

    @property
    def ok(self) -> bool:
        if self.ok_override is not None:
            return self.ok_override
        return self.tol is None or self.value <= self.tol

    @property
    def status(self) -> str:
        if self.tol is None and self.ok_override is None:
            return "info"
        return "ok" if self.ok else "FAILED"


def relative_difference(a: np.ndarray, b: np.ndarray) -> float:
    """max |a - b| per row (state or force component) over its largest |b|, max over rows;
    NaN if either contains NaN (so that a NaN result fails)."""
    a = np.asarray(a, dtype=float).reshape(a.shape[0], -1)
    b = np.asarray(b, dtype=float).reshape(b.shape[0], -1)
    scale = np.abs(b).max(axis=1)
    scale = np.where(scale > 0, scale, 1.0)
    diff = np.abs(a - b).max(axis=1) / scale
    return float(np.nan) if np.isnan(diff).any() else float(diff.max())


def flight_summary(states: np.ndarray) -> tuple[bool, str]:
    """Bounded-flight check of states (12, ...) (a history or final states of a batch)."""
    finite = bool(np.isfinite(states).all())
    speed = np.sqrt(states[3] ** 2 + states[4] ** 2 + states[5] ** 2)
    altitude = -states[2]
    climb = np.abs(altitude - ALTITUDE)
    angle = max(np.abs(states[7]).max(), np.abs(states[8]).max())
    bounded = (
        finite
        and SPEED_RANGE[0] <= speed.min()
        and speed.max() <= SPEED_RANGE[1]
        and angle <= MAX_ANGLE
        and climb.max() <= MAX_ALTITUDE_CHANGE
    )
    text = (
        f"V {speed.min():.2f}..{speed.max():.2f} m/s, h {altitude.min():.1f}..{altitude.max():.1f}"
        f" m, max |theta|,|phi| {math.degrees(angle):.1f} deg"
    )
    return bounded, text


def kinetic_energy(states: np.ndarray, params: dict[str, float]) -> tuple[np.ndarray, np.ndarray]:
    """Translational and rotational kinetic energy [J] along a history (12, T)."""
    inertia = np.array(
        [
            [params["Ixx"], -params["Ixy"], -params["Ixz"]],
            [-params["Ixy"], params["Iyy"], -params["Iyz"]],
            [-params["Ixz"], -params["Iyz"], params["Izz"]],
        ]
    )
    velocity, omega = states[3:6], states[9:12]
    translation = 0.5 * params["m"] * np.einsum("it,it->t", velocity, velocity)
    rotation = 0.5 * np.einsum("it,ij,jt->t", omega, inertia, omega)
    return translation, rotation


# --- timing ----------------------------------------------------------------------------------


def best_of(func: Callable[[], object], repeats: int) -> tuple[float, object]:
    """Best wall time of ``repeats`` calls, and the last call's result."""
    best, result = float("inf"), None
    for _ in range(repeats):
        start = time.perf_counter()
        result = func()
        best = min(best, time.perf_counter() - start)
    return best, result


def timed(func: Callable[[], object]) -> tuple[float, object]:
    return best_of(func, 1)


#: Run in a fresh interpreter: the cold cost of the model and of the numba JIT.
FRESH_PROCESS = r"""
import json, sys, time
start = time.perf_counter()
import mecvoo.dynamics as dynamics
import_mecvoo = time.perf_counter() - start
start = time.perf_counter()
import numba
import_numba = time.perf_counter() - start
import numpy as np
sys.path.insert(0, sys.argv[1])
import bench_dynamics as bench
setup = json.loads(sys.argv[2])
start = time.perf_counter()
dynamics.rigid_body.__wrapped__.cache_clear()  # under its @accepts
model = dynamics.rigid_body("euler")
derive = time.perf_counter() - start
start = time.perf_counter()
compiled = model.compile()
lambdify = time.perf_counter() - start
start = time.perf_counter()
again = dynamics.rigid_body("euler").compile()
second = time.perf_counter() - start
forces = numba.njit(bench.make_forces(setup["elevator"], setup["thrust"]))
state, params, dt = np.array(setup["state"]), setup["params"], setup["dt"]
start = time.perf_counter()
forces(0.0, state, np.zeros(8))
jit_forces = time.perf_counter() - start
start = time.perf_counter()
first = dynamics.simulate(model, state, dt, params, forces, dt=dt, engine="numba")
jit_loop = time.perf_counter() - start
start = time.perf_counter()
repeat = dynamics.simulate(model, state, dt, params, forces, dt=dt, engine="numba")
second_simulate = time.perf_counter() - start
print(json.dumps({
    "import_mecvoo": import_mecvoo, "import_numba": import_numba, "derive": derive,
    "lambdify": lambdify, "second_compile": second, "same_compiled": again is compiled,
    "n_states": len(model.states), "jit_forces": jit_forces, "jit_loop": jit_loop,
    "second_simulate": second_simulate,
    "same_result": bool(np.array_equal(first.states, repeat.states)),
}))
"""


def fresh_process_times(elevator: float, thrust: float, start: np.ndarray) -> dict | str:
    """Case 1 in a new interpreter; a dict of times, or why it failed."""
    setup = {
        "elevator": elevator,
        "thrust": thrust,
        "state": start.tolist(),
        "params": AIRCRAFT,
        "dt": DT,
    }
    command = [sys.executable, "-c", FRESH_PROCESS, str(Path(__file__).resolve().parent)]
    try:
        done = subprocess.run(
            [*command, json.dumps(setup)], capture_output=True, text=True, timeout=600
        )
    except subprocess.TimeoutExpired:
        return "the fresh process timed out after 600 s"
    if done.returncode != 0:
        return f"the fresh process failed (status {done.returncode}): {done.stderr.strip()[-800:]}"
    return json.loads(done.stdout.strip().splitlines()[-1])


# --- JSBSim ----------------------------------------------------------------------------------


class Silence:
    """Redirect the process's stdout and stderr (file descriptors 1 and 2, where JSBSim's C++
    code writes its banner and messages) to /dev/null."""

    def __enter__(self) -> None:
        sys.stdout.flush()
        sys.stderr.flush()
        self.saved = [os.dup(1), os.dup(2)]
        self.null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(self.null, 1)
        os.dup2(self.null, 2)

    def __exit__(self, *exc: object) -> None:
        sys.stdout.flush()
        sys.stderr.flush()
        os.dup2(self.saved[0], 1)
        os.dup2(self.saved[1], 2)
        for fd in (*self.saved, self.null):
            os.close(fd)


@dataclass
class JSBSimRun:
    aircraft: str
    seconds: float | None  # best time of 7200 run() calls; None if it could not run
    check: Check | None
    note: str


def bench_jsbsim(steps: int, repeats: int) -> tuple[str, list[JSBSimRun]]:
    """JSBSim's bundled aircraft, trimmed with engines running, timed over ``steps`` run()
    calls of DT each (consecutive chunks of the same flight; best of ``repeats``)."""
    try:
        import jsbsim
    except Exception as error:  # not installed, or a broken build
        return f"no jsbsim (cannot import it: {error}; its rows are skipped)", []
    root = jsbsim.get_default_root_dir()
    bundled = sorted(os.listdir(os.path.join(root, "aircraft")))
    runs = []
    for aircraft, altitude_ft, speed_kt in JSBSIM_AIRCRAFT:
        if aircraft not in bundled:
            runs.append(JSBSimRun(aircraft, None, None, "not bundled with this jsbsim"))
            continue
        trimmed = "trimmed"
        try:
            with Silence():
                fdm = jsbsim.FGFDMExec(root)
                fdm.set_debug_level(0)
                if not fdm.load_model(aircraft):
                    raise RuntimeError(f"load_model({aircraft!r}) returned False")
                fdm["ic/h-sl-ft"] = altitude_ft
                fdm["ic/vc-kts"] = speed_kt
                fdm["ic/gamma-deg"] = 0.0
                fdm["ic/psi-true-deg"] = 0.0
                fdm.set_dt(DT)
                fdm.run_ic()
                fdm["propulsion/set-running"] = -1  # all engines
                fdm["fcs/mixture-cmd-norm"] = 1.0
                try:
                    fdm.do_trim(1)  # full trim
                except Exception as error:
                    trimmed = f"trim failed ({type(error).__name__}), untrimmed"
                fdm.run()  # one untimed step: warm-up
        except Exception as error:
            runs.append(JSBSimRun(aircraft, None, None, f"cannot load or start: {error}"))
            continue
        best = float("inf")
        for _ in range(repeats):
            t_start = fdm.get_sim_time()
            start = time.perf_counter()
            for _ in range(steps):
                fdm.run()
            best = min(best, time.perf_counter() - start)
            advanced = fdm.get_sim_time() - t_start
        height = fdm["position/h-sl-ft"] * 0.3048
        speed = fdm["velocities/vc-kts"] * 0.514444
        ok = abs(advanced - steps * DT) < 1e-6 and math.isfinite(height) and height > 0
        check = Check(
            f"JSBSim {aircraft} ran {steps * DT:g} s per timing",
            abs(advanced - steps * DT),
            None,
            f"simulated {advanced:.6f} s, h {height:.0f} m, Vc {speed:.1f} m/s",
            ok_override=ok,
        )
        note = (
            f"{altitude_ft:,.0f} ft, {speed_kt:g} kt, {trimmed}, engines running; "
            f"dt {fdm.get_delta_t():.6f} s"
        )
        runs.append(JSBSimRun(aircraft, best, check, note))
    version = f"jsbsim {jsbsim.__version__} (bundled aircraft: {len(bundled)}, e.g. B747, c172x)"
    return version, runs


# --- report ----------------------------------------------------------------------------------


def format_seconds(seconds: float) -> str:
    if seconds < 1e-3:
        return f"{seconds * 1e6:8.1f} us"
    if seconds < 1.0:
        return f"{seconds * 1e3:8.1f} ms"
    return f"{seconds:8.2f} s "


def print_table(title: str, headers: list[str], rows: list[list[str]], left: int = 1) -> None:
    """An aligned table: the first ``left`` columns left-aligned, the others right-aligned."""
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(headers)]

    def line(items: list[str]) -> str:
        cells = [
            item.ljust(width) if i < left else item.rjust(width)
            for i, (item, width) in enumerate(zip(items, widths, strict=True))
        ]
        return "  ".join(cells).rstrip()

    print(title)
    print(line(headers))
    print("  ".join("-" * width for width in widths))
    for row in rows:
        print(line(row))


def say(text: str) -> None:
    """Print a note wrapped at 100 columns."""
    print(textwrap.fill(text, 100, initial_indent="  ", subsequent_indent="    "))


def target_line(label: str, value: str, limit: str, met: bool) -> str:
    return f"  {label:<50} {value:>14} {limit:<16} {'MET' if met else 'NOT MET'}"


# --- main ------------------------------------------------------------------------------------


def threading_layer() -> str:
    """numba's threading layer, or a note when no parallel loop has run yet."""
    try:
        return numba.threading_layer()
    except ValueError:
        return "not started yet (serial runs only)"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bodies", type=int, default=10_000, help="batch size (default 10 000)")
    parser.add_argument(
        "--batch-seconds", type=float, default=None, help="batch flight time, s (default 60)"
    )
    parser.add_argument("--repeats", type=int, default=5, help="timing repeats (default 5)")
    parser.add_argument(
        "--batch-repeats", type=int, default=2, help="timing repeats of the numba batch (2)"
    )
    parser.add_argument("--seed", type=int, default=20240601, help="rng seed")
    parser.add_argument(
        "--quick", action="store_true", help="smoke test: short runs (batch 1 s), 1 repeat"
    )
    args = parser.parse_args(argv)
    repeats = 1 if args.quick else args.repeats
    batch_repeats = 1 if args.quick else args.batch_repeats
    batch_s = args.batch_seconds if args.batch_seconds is not None else (1.0 if args.quick else 60)
    numpy_single_s = 5.0 if args.quick else FLIGHT_S
    numpy_batch_s = 0.1 if args.quick else 1.0
    n = args.bodies
    if n < 1 or repeats < 1 or batch_repeats < 1 or batch_s <= 0:
        parser.error("--bodies, --repeats, --batch-repeats and --batch-seconds must be positive")
    batch_steps = round(batch_s * RATE_HZ)
    numpy_batch_steps = max(1, round(min(numpy_batch_s, batch_s) * RATE_HZ))
    steps = round(FLIGHT_S * RATE_HZ)
    numpy_steps = round(numpy_single_s * RATE_HZ)

    print("mecvoo.dynamics: 6-DOF rigid body, RK4 at 120 Hz, numba and numpy engines vs JSBSim")
    if numba is None:
        print(f"numba cannot be imported ({NUMBA_ERROR}): the numba engine cannot be benchmarked")
        return 1
    jsbsim_version, jsbsim_runs = bench_jsbsim(steps, repeats)
    import scipy
    import sympy

    print(
        f"python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__},"
        f" sympy {sympy.__version__}, numba {numba.__version__},\n  {jsbsim_version}, "
        f"mecvoo {mecvoo.__version__}; {platform.machine()}, {os.cpu_count()} CPUs"
    )
    from mecvoo import _fast

    print(
        f"CPU: {cpu_model()}; batch loop: blocks of {_fast.BLOCK} bodies, vector math "
        + (f"glibc libmvec {_fast._libmvec()}" if _fast.vector_math() else "off (scalar libm)")
    )
    print(
        f"best of {repeats} (time.perf_counter; the numba batch best of {batch_repeats}); "
        f"dt = 1/{RATE_HZ} s; seed {args.seed}"
    )
    print()

    checks: list[Check] = []
    alpha, elevator, thrust, trim_residual = trim()
    model = rigid_body("euler")
    start = single_start(alpha)
    forces_numpy = make_forces(elevator, thrust)
    forces_numba = numba.njit(make_forces(elevator, thrust))

    # 1. build and compile: a fresh process, then this process's JIT
    fresh = fresh_process_times(elevator, thrust, start)
    jit_forces, _ = timed(lambda: forces_numba(0.0, start, np.zeros(8)))
    jit_loop, _ = timed(
        lambda: simulate(model, start, DT, AIRCRAFT, forces_numba, dt=DT, engine="numba")
    )
    rows = []
    if isinstance(fresh, dict):
        build = fresh["derive"] + fresh["lambdify"]
        full = build + fresh["jit_forces"] + fresh["jit_loop"]
        rows = [
            ["import mecvoo (numpy, scipy, sympy)", format_seconds(fresh["import_mecvoo"]), ""],
            ["import numba", format_seconds(fresh["import_numba"]), ""],
            [
                f'derive: cache_clear(); rigid_body("euler") ({fresh["n_states"]} states)',
                format_seconds(fresh["derive"]),
                "",
            ],
            ["compile(): lambdify scalar + numpy, cse", format_seconds(fresh["lambdify"]), ""],
            ["  derive + compile()", format_seconds(build), ""],
            [
                'second rigid_body("euler").compile()',
                format_seconds(fresh["second_compile"]),
                "same object" if fresh["same_compiled"] else "NEW OBJECT",
            ],
            ["numba JIT: forces, first call", format_seconds(fresh["jit_forces"]), ""],
            [
                "numba JIT: RK4 loop, first simulate (1 step)",
                format_seconds(fresh["jit_loop"]),
                "",
            ],
            [
                "second simulate (1 step), same model and forces",
                format_seconds(fresh["second_simulate"]),
                "same result" if fresh["same_result"] else "DIFFERENT",
            ],
            ["  derive + compile() + numba JIT", format_seconds(full), ""],
        ]
        checks.append(
            Check(
                "second compile() and simulate reuse the compiled model",
                0.0,
                None,
                "rigid_body cache + compile() cache; RK4 loop cached per (model, forces)",
                ok_override=bool(fresh["same_compiled"] and fresh["same_result"]),
            )
        )
    else:
        checks.append(Check("fresh-process build and compile", 0.0, None, fresh, False))
    rows.append(["this process: numba JIT of forces (first call)", format_seconds(jit_forces), ""])
    rows.append(["this process: numba JIT of the RK4 loop", format_seconds(jit_loop), ""])
    print_table(
        "1. Build and compile the 12-state model (a fresh process)",
        ["stage", "time", "check"],
        rows,
    )
    print(
        f"  numba threading layer {threading_layer()}, {numba.get_num_threads()} threads"
        f" (OMP_WAIT_POLICY {os.environ.get('OMP_WAIT_POLICY', 'not set')});\n  the JIT is not "
        "cached on disk (the loop is generated source): every new process pays it again."
    )
    print()

    # 2. the force model: njit vs numpy on random states around the trim
    rng = np.random.default_rng(args.seed + 1)
    samples = np.repeat(level_state(alpha)[:, None], 1000, axis=1)
    samples[3] += rng.uniform(-20.0, 30.0, 1000)
    samples[4:6] += rng.uniform(-5.0, 5.0, (2, 1000))
    samples[6:9] += rng.uniform(-0.5, 0.5, (3, 1000))
    samples[9:12] = rng.uniform(-0.5, 0.5, (3, 1000))
    params8 = np.array([MASS, IXX, IYY, IZZ, 0.0, IXZ, 0.0, AIRCRAFT["g"]])
    jitted = np.stack([forces_numba(0.0, samples[:, k].copy(), params8) for k in range(1000)], 1)
    vectorized = forces_numpy(0.0, samples, params8[:, None])
    forces_check = Check(
        "forces: numba.njit vs numpy (1000 random states)",
        relative_difference(jitted, vectorized),
        TOL_FORCES,
        "max |diff| / max |value| per component",
    )
    checks.append(forces_check)
    checks.append(
        Check(
            "trim residual |u_dot|, |w_dot|, |q_dot|",
            trim_residual,
            None,
            f"alpha {math.degrees(alpha):.3f} deg, elevator {math.degrees(elevator):.3f} deg, "
            f"thrust {thrust:.1f} N at {TRIM_SPEED:g} m/s",
        )
    )
    print("2. Force model: a Cessna 172-like aircraft, one Python function for both engines")
    say(
        f"m {MASS:g} kg, S {S:g} m^2, b {SPAN:g} m, c {CHORD:g} m, Ixx {IXX:g}, Iyy {IYY:g}, "
        f"Izz {IZZ:g}, Ixz {IXZ:g} kg m^2; rho {RHO:g} kg/m^3 (constant)."
    )
    say(
        f"CL = {CL_0:g} + {CL_ALPHA:g} alpha + {CL_Q:g} q^ + {CL_DE:g} de, "
        f"CD = {CD_0:g} + {K_INDUCED:g} CL^2, CY = {CY_BETA:g} beta, "
        f"Cl = {CROLL_BETA:g} beta {CROLL_P:+g} p^ {CROLL_R:+g} r^, "
        f"Cm = {CM_0:g} {CM_ALPHA:+g} alpha {CM_Q:+g} q^ {CM_DE:+g} de, "
        f"Cn = {CN_BETA:g} beta {CN_P:+g} p^ {CN_R:+g} r^ (p^ = p b / 2V, q^ = q c / 2V, "
        "r^ = r b / 2V); lift and drag rotated from wind to body axes; constant thrust along x."
    )
    say(
        f"Trim for level flight at {TRIM_SPEED:g} m/s, h {ALTITUDE:g} m (scipy fsolve on mecvoo's "
        f"compiled model): alpha {math.degrees(alpha):.3f} deg, elevator "
        f"{math.degrees(elevator):.3f} deg, thrust {thrust:.1f} N; residual {trim_residual:.1e} "
        "(m/s^2, rad/s^2). Elevator and thrust then stay fixed."
    )
    say(
        "numba.njit(forces) vs forces on numpy arrays, 1000 random states: "
        f"{forces_check.value:.1e} relative ({forces_check.status})."
    )
    written = _fast._force_program(forces_numba, model.compile()) is not None
    say(
        "The numba loops "
        + ("take the force function's straight-line code into their program (a batch"
           " vectorises it with the equations)." if written
           else "call the force function body by body (not straight-line code).")
    )  # fmt: skip
    say("One aircraft: that trim, +2 m/s, v = 1 m/s (sideslip), p = 0.05 rad/s.")
    print()

    # 3. one aircraft, 60 s
    numba_s, single = best_of(
        lambda: simulate(model, start, FLIGHT_S, AIRCRAFT, forces_numba, dt=DT, engine="numba"),
        repeats,
    )
    numpy_s, single_numpy = best_of(
        lambda: simulate(
            model, start, numpy_single_s, AIRCRAFT, forces_numpy, dt=DT, engine="numpy"
        ),
        repeats,
    )
    overhead_s, _ = best_of(
        lambda: simulate(model, start, DT, AIRCRAFT, forces_numba, dt=DT, engine="numba"),
        max(repeats, 5),
    )
    with one_thread():  # the same compiled loop, its prange on one thread
        one_thread_s, single_1 = best_of(
            lambda: simulate(model, start, FLIGHT_S, AIRCRAFT, forces_numba, dt=DT, engine="numba"),
            repeats,
        )
        overhead_1_s, _ = best_of(
            lambda: simulate(model, start, DT, AIRCRAFT, forces_numba, dt=DT, engine="numba"),
            max(repeats, 5),
        )
    same_1 = bool(np.array_equal(single_1.states, single.states))
    engines_check = Check(
        f"numba vs numpy engine, one aircraft, {numpy_single_s:g} s",
        relative_difference(single.states[:, : numpy_steps + 1], single_numpy.states),
        TOL_ENGINES,
        "max |diff| / max |state| per state, whole trajectory",
    )
    checks.append(engines_check)
    bounded, text = flight_summary(single.states)
    final = single.states[:, -1]
    final_speed = float(np.sqrt(final[3] ** 2 + final[4] ** 2 + final[5] ** 2))
    single_check = Check(
        "one aircraft: finite and bounded for 60 s",
        0.0,
        None,
        f"final h {-final[2]:.1f} m, V {final_speed:.2f} m/s, {final[0] / 1e3:.2f} km "
        f"north; {text}",
        ok_override=bounded,
    )
    checks.append(single_check)
    checks.append(
        Check(
            "one aircraft: 1 thread == default threads",
            0.0,
            None,
            "" if same_1 else "the trajectories differ",
            ok_override=same_1,
        )
    )
    numba_rate, numpy_rate = steps / numba_s, numpy_steps / numpy_s
    rows = [
        [
            "mecvoo numba",
            f"{steps:,}",
            format_seconds(numba_s),
            f"{numba_rate:,.0f}",
            single_check.status,
        ],
        [
            "mecvoo numba, 1 step (call cost)",
            "1",
            format_seconds(overhead_s),
            f"{1 / overhead_s:,.0f}",
            "",
        ],
        [
            "mecvoo numba, 1 thread",
            f"{steps:,}",
            format_seconds(one_thread_s),
            f"{steps / one_thread_s:,.0f}",
            "same" if same_1 else "FAILED",
        ],
        [
            "mecvoo numba, 1 thread, 1 step",
            "1",
            format_seconds(overhead_1_s),
            f"{1 / overhead_1_s:,.0f}",
            "",
        ],
        [
            "mecvoo numpy",
            f"{numpy_steps:,}",
            format_seconds(numpy_s),
            f"{numpy_rate:,.0f}",
            engines_check.status,
        ],
    ]
    jsbsim_rates = {}
    for run in jsbsim_runs:
        if run.seconds is None:
            rows.append([f"JSBSim {run.aircraft}", "-", "n/a", "n/a", "-"])
            continue
        jsbsim_rates[run.aircraft] = steps / run.seconds
        checks.append(run.check)
        rows.append(
            [
                f"JSBSim {run.aircraft}",
                f"{steps:,}",
                format_seconds(run.seconds),
                f"{steps / run.seconds:,.0f}",
                run.check.status,
            ]
        )
    print_table(
        f"3. One aircraft at {RATE_HZ} Hz (RK4 steps; JSBSim: run() calls of 1/{RATE_HZ} s)",
        ["engine", "steps", "time", "steps/s", "check"],
        rows,
    )
    print(f"  numba / numpy engine: {numba_rate / numpy_rate:,.0f}x the steps per second")
    threads = numba.get_num_threads()
    say(
        f"1 step: the fixed cost of a simulate call (no compile), {overhead_s * 1e3:.2f} ms with "
        f"{threads} threads ({overhead_s / numba_s:.0%} of the 60 s run), {overhead_1_s * 1e3:.2f}"
        " ms after numba.set_num_threads(1). mecvoo runs a single body in a serial loop (no"
        f" thread team to start; threading layer {threading_layer()}); a batch runs in parallel."
        " 1 thread: the same loop, bitwise the same result."
    )
    for aircraft, rate in jsbsim_rates.items():
        print(f"  mecvoo numba / JSBSim {aircraft}: {numba_rate / rate:.1f}x the steps per second")
    for run in jsbsim_runs:
        print(f"  JSBSim {run.aircraft}: {run.note}")
    if jsbsim_rates:
        print(
            "  JSBSim's step does far more (tabulated aerodynamics, engine and propeller, FCS,"
            " atmosphere,\n  ground reactions, property tree): a reference point, not like for "
            "like."
        )
    print()

    # 4. a batch of aircraft
    batch_states, batch_params = batch_inputs(alpha, n, args.seed)

    def run_batch(engine: str, n_steps: int) -> object:
        forces = forces_numba if engine == "numba" else forces_numpy
        return simulate(
            model,
            batch_states,
            n_steps * DT,
            batch_params,
            forces,
            dt=DT,
            engine=engine,
            output_every=n_steps,
        )

    batch_jit_s, _ = timed(lambda: run_batch("numba", 1))  # the JIT of the batch loop
    batch_numba_s, batch = best_of(lambda: run_batch("numba", batch_steps), batch_repeats)
    batch_numpy_s, batch_numpy = best_of(lambda: run_batch("numpy", numpy_batch_steps), repeats)
    short = run_batch("numba", numpy_batch_steps) if numpy_batch_steps != batch_steps else batch
    batch_engines = Check(
        f"batch: numpy vs numba engine at {numpy_batch_steps * DT:g} s",
        relative_difference(batch_numpy.states[:, -1], short.states[:, -1]),
        TOL_ENGINES,
        "final states, max |diff| / max |state| per state",
    )
    bounded, text = flight_summary(batch.states[:, -1])
    batch_bounded = Check(
        f"batch: all {n:,} finite and bounded at {batch_steps * DT:g} s",
        0.0,
        None,
        f"final states: {text}",
        ok_override=bounded,
    )
    checks += [batch_engines, batch_bounded]
    picks = sorted({0, n // 2, n - 1, int(np.argmax(batch_params["m"]))})
    worst, identical = 0.0, True
    for k in picks:
        alone = simulate(
            model,
            batch_states[:, k],
            batch_steps * DT,
            body_params(batch_params, k),
            forces_numba,
            dt=DT,
            engine="numba",
            output_every=batch_steps,
        )
        final_k = batch.states[:, -1, k]
        identical &= bool(np.array_equal(alone.states[:, -1], final_k))
        worst = max(worst, relative_difference(alone.states[:, -1:], final_k[:, None]))
    batch_single = Check(
        f"batch body k == single run of body k (k = {', '.join(map(str, picks))})",
        worst,
        TOL_BATCH,
        "bitwise identical" if identical else "not bitwise identical",
    )
    checks.append(batch_single)
    batch_rate = n * batch_steps / batch_numba_s
    numpy_batch_rate = n * numpy_batch_steps / batch_numpy_s
    rows = [
        [
            "mecvoo numba",
            f"{n:,}",
            f"{batch_steps:,}",
            f"{n * batch_steps:,}",
            format_seconds(batch_numba_s),
            f"{batch_rate:,.0f}",
            "ok" if batch_bounded.ok and batch_single.ok else "FAILED",
        ],
        [
            "mecvoo numpy",
            f"{n:,}",
            f"{numpy_batch_steps:,}",
            f"{n * numpy_batch_steps:,}",
            format_seconds(batch_numpy_s),
            f"{numpy_batch_rate:,.0f}",
            batch_engines.status,
        ],
    ]
    print_table(
        f"4. A batch of {n:,} aircraft ({batch_steps * DT:g} s numba, {numpy_batch_steps * DT:g}"
        " s numpy; final state only)",
        ["engine", "bodies", "steps", "body-steps", "time", "body-steps/s", "check"],
        rows,
    )
    print(
        f"  JIT of the batch loop {batch_jit_s:.1f} s (not timed); "
        f"numba / numpy engine: {batch_rate / numpy_batch_rate:.1f}x; numba batch / one "
        f"aircraft: {batch_rate / numba_rate:.2f}x the steps per second "
        f"({numba.get_num_threads()} threads)"
    )
    if batch_steps != steps:
        print(f"  the batch flies {batch_steps * DT:g} s, not 60 s (--quick or --batch-seconds)")
    print()

    # 4b. the same aircraft with its forces in the equations: all of it vectorised
    symbolic = symbolic_model(elevator, thrust)
    sym_params = {**batch_params, "Ixy": np.zeros(n), "Iyz": np.zeros(n)}
    compile_sym_s, _ = timed(
        lambda: simulate(symbolic, batch_states, DT, sym_params, None, dt=DT, engine="numba")
    )
    symbolic_s, symbolic_run = best_of(
        lambda: simulate(
            symbolic,
            batch_states,
            batch_steps * DT,
            sym_params,
            None,
            dt=DT,
            engine="numba",
            output_every=batch_steps,
        ),
        batch_repeats,
    )
    symbolic_rate = n * batch_steps / symbolic_s
    symbolic_check = Check(
        "batch: forces in the equations vs jitted force function",
        relative_difference(symbolic_run.states[:, -1], batch.states[:, -1]),
        TOL_ENGINES,
        "final states, max |diff| / max |state| per state",
    )
    checks.append(symbolic_check)
    with one_thread():  # the gain of the vector units alone: batch and single on one core
        symbolic_1_s, _ = best_of(
            lambda: simulate(symbolic, batch_states, batch_steps * DT, sym_params, None, dt=DT,
                             engine="numba", output_every=batch_steps),
            batch_repeats,
        )  # fmt: skip
    per_core = n * batch_steps / symbolic_1_s * one_thread_s / steps
    print(f"4b. The same {n:,} aircraft, forces written into the equations (sympy, compiled once;")
    ratio = symbolic_rate / numba_rate
    print(f"  compile {compile_sym_s:.1f} s): {symbolic_rate:,.0f} body-steps/s, "
          f"{ratio:.2f}x one aircraft's rate ({symbolic_check.status})")  # fmt: skip
    print(f"  on one thread: {n * batch_steps / symbolic_1_s:,.0f} body-steps/s, {per_core:.2f}x "
          f"one aircraft on one thread (the vector units' gain per core); "
          f"{numba.get_num_threads()} threads / 1: {symbolic_1_s / symbolic_s:.2f}x")  # fmt: skip
    print()

    # 4c. the same aircraft with quaternion attitude: no trigonometry in the equations
    quaternion = rigid_body("quaternion")
    forces_q = numba.njit(make_forces(elevator, thrust, rates=10))

    def as_quaternion(states: np.ndarray) -> np.ndarray:
        """States (12, ...) with attitude (psi, theta, phi) as (13, ...) with q0..q3."""
        q = rotations.quat_from_euler(states[6:9], "zyx")
        return np.concatenate([states[:6], np.asarray(q), states[9:]])

    start_q, batch_q = as_quaternion(start), as_quaternion(batch_states)
    simulate(quaternion, start_q, DT, AIRCRAFT, forces_q, dt=DT, engine="numba")  # the JIT
    with one_thread():
        single_q_s, _ = best_of(
            lambda: simulate(
                quaternion, start_q, FLIGHT_S, AIRCRAFT, forces_q, dt=DT, engine="numba"
            ),
            repeats,
        )
    simulate(quaternion, batch_q, DT, batch_params, forces_q, dt=DT, engine="numba")  # the JIT
    batch_q_s, batch_q_run = best_of(
        lambda: simulate(
            quaternion,
            batch_q,
            batch_steps * DT,
            batch_params,
            forces_q,
            dt=DT,
            engine="numba",
            output_every=batch_steps,
        ),
        batch_repeats,
    )
    quaternion_rate = n * batch_steps / batch_q_s
    single_q_rate = steps / single_q_s
    final_q = batch_q_run.states[:, -1]
    euler_of_q = np.asarray(rotations.euler_from_quat(final_q[6:10], "zyx"))
    same_flight = np.concatenate([final_q[:6], euler_of_q, final_q[10:]])
    quaternion_check = Check(
        "batch: quaternion vs Euler-angle attitude, same flights",
        relative_difference(same_flight, batch.states[:, -1]),
        TOL_ATTITUDES,
        "final states (attitude as Euler angles), max |diff| / max |state| per state: RK4 "
        "truncation of two sets of states",
    )
    checks.append(quaternion_check)
    print(f"4c. The same {n:,} aircraft, quaternion attitude (13 states; the equations of")
    ratio_q = quaternion_rate / single_q_rate
    print(
        f"  motion have no trigonometric call): {quaternion_rate:,.0f} body-steps/s; one "
        f"aircraft {single_q_rate:,.0f} steps/s\n  on one thread: {ratio_q:.2f}x"
        f" ({quaternion_check.status})"
    )
    print()

    # 5. torque-free, gravity-free tumbling: kinetic energy is conserved
    free = {**AIRCRAFT, "Ixy": -40.0, "Ixz": 120.0, "Iyz": 25.0, "g": 0.0}
    spin = np.array([0.0, 0.0, -ALTITUDE, 50.0, 3.0, 2.0, 0.1, 0.05, 0.02, 0.1, 0.05, 1.0])
    energy_s, tumble = timed(
        lambda: simulate(model, spin, FLIGHT_S, free, None, dt=DT, engine="numba")
    )
    translation, rotation = kinetic_energy(tumble.states, free)
    total = translation + rotation
    drift = float(np.abs(total / total[0] - 1.0).max())
    checks.append(
        Check(
            "energy, torque- and gravity-free, 60 s (numba)",
            drift,
            TOL_ENERGY,
            f"max |E/E0 - 1|; rotational alone {np.abs(rotation / rotation[0] - 1).max():.1e},"
            f" |V| {np.abs(np.sqrt(translation / translation[0]) - 1).max():.1e}; full inertia "
            f"tensor, spin 1 rad/s; first call {energy_s:.2f} s (JIT of the inputs=None loop)",
        )
    )

    print_table(
        "5. Checks",
        ["check", "value", "tolerance", "result"],
        [
            [
                c.name,
                f"{c.value:.1e}" if c.ok_override is None else "-",
                "-" if c.tol is None else f"{c.tol:g}",
                c.status,
            ]
            for c in checks
        ],
    )
    for c in checks:
        if c.detail:
            say(f"{c.name}: {c.detail}")
    print()

    print("Targets from the issue (printed only; the exit status is the checks)")
    if isinstance(fresh, dict):
        print(
            target_line(
                "derive + compile() the 12-state model", f"{build:.2f} s", "< 5 s", build < 5
            )
        )
        print(
            target_line(
                "  ... and the numba JIT (forces, RK4 loop)", f"{full:.2f} s", "< 5 s", full < 5
            )
        )
    print(
        target_line(
            "one aircraft, numba",
            f"{numba_rate:,.0f}",
            ">= 1,500,000/s",
            numba_rate >= SINGLE_TARGET,
        )
    )
    print(
        target_line(
            f"{n:,} aircraft, numba (body-steps/s)",
            f"{batch_rate:,.0f}",
            ">= 10,000,000/s",
            batch_rate >= BATCH_TARGET,
        )
    )
    print(
        target_line(
            f"{n:,} aircraft, forces in the equations",
            f"{symbolic_rate:,.0f}",
            ">= 10,000,000/s",
            symbolic_rate >= BATCH_TARGET,
        )
    )
    print(
        target_line(
            "  ... / one aircraft's steps/s on one thread",
            f"{symbolic_rate * one_thread_s / steps:.2f}x",
            ">= 5x",
            symbolic_rate * one_thread_s / steps >= BATCH_PER_SINGLE_TARGET,
        )
    )
    print(
        f"  {'  ... per core (batch and one aircraft on one thread)':<50} "
        f"{f'{per_core:.2f}x':>14} (no target: the issue's 5x on 2 cores is 2.5x per core)"
    )
    print(
        target_line(
            f"{n:,} aircraft, quaternion attitude",
            f"{quaternion_rate:,.0f}",
            ">= 10,000,000/s",
            quaternion_rate >= BATCH_TARGET,
        )
    )
    print(
        target_line(
            "  ... / one aircraft's (quaternion) on one thread",
            f"{quaternion_rate / single_q_rate:.2f}x",
            ">= 5x",
            quaternion_rate / single_q_rate >= BATCH_PER_SINGLE_TARGET,
        )
    )
    if n != 10_000 or batch_steps != steps:
        print(
            f"  (the batch target is stated for 10 000 aircraft over 60 s; here {n:,}, "
            f"{batch_steps * DT:g} s)"
        )
    if "B747" in jsbsim_rates:
        print(
            f"  JSBSim B747 here: {jsbsim_rates['B747']:,.0f} steps/s (the issue quotes about "
            f"{JSBSIM_ISSUE_B747:,}); mecvoo numba / JSBSim B747 "
            f"{numba_rate / jsbsim_rates['B747']:.1f}x"
        )
    print()

    failed = [c.name for c in checks if not c.ok]
    if failed:
        print(f"FAILED checks: {'; '.join(failed)}")
        return 1
    print("All checks passed.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
