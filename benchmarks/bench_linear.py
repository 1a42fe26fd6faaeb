"""Benchmark mecvoo.linear: labelling modes, transfer functions and responses, against
python-control and scipy in the same process.

Run from the repository root::

    python benchmarks/bench_linear.py            # best of 7
    python benchmarks/bench_linear.py --quick    # best of 2 (a smoke test)

The model is NASA CR-2144's Boeing 747 at flight condition 9 (40,000 ft, M 0.8), longitudinal
and lateral together (8 states, 3 inputs, body axes), from tests/data/cr2144_boeing747.json.
Rows (each the best of N repeats of a loop, ``time.perf_counter``):

1. **modes** on a freshly built model (what follows a new linearisation: the eigenvector probe
   is computed too) and on a model already labelled once; beside it the same eigen-analysis
   without labels: ``numpy.linalg.eig`` (the floor), ``scipy.linalg.eig`` and python-control's
   ``damp`` (eigenvalues, natural frequencies and damping ratios, no names).
2. **build**: ``LinearModel.from_dimensional_derivatives`` (derivatives -> A, B).
3. **transfer function** theta/de: mecvoo, ``control.ss2tf``, ``scipy.signal.ss2tf``.
4. **step response** on de, 1201 points over 60 s: mecvoo, ``control.step_response``,
   ``scipy.signal.lsim``.

Before timing, each peer's answer is checked against mecvoo's (eigenvalues 1e-9, transfer
function coefficients 1e-8, responses 1e-8 relative to their largest value); the script exits
with status 1 only if a check fails. The issue's target (labelling the modes of a lateral +
longitudinal model well under 1 ms, so that linearise + label fits in 1 ms) is printed as
MET / NOT MET and does not affect the exit status.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np
import scipy
import scipy.linalg
from _machine import cpu_model
from scipy import signal

import mecvoo
from mecvoo.linear import LinearModel, modes, step_response, transfer_function
from mecvoo.units import ft, g0

try:
    import control
except ImportError as error:  # optional peer
    control = None
    CONTROL_ERROR = str(error)

DATA = Path(__file__).resolve().parents[1] / "tests" / "data" / "cr2144_boeing747.json"
_LON_SI = {"Mu": 1 / ft, "Mw": 1 / ft, "Mwd": 1 / ft, "Zq": ft, "Xde": ft, "Zde": ft}


def inputs_747():
    data = json.loads(DATA.read_text())["fc9_cruise"]
    condition = data["flight_condition_TableIX3_p229"]
    longitudinal = {
        k: v * _LON_SI.get(k, 1.0) for k, v in data["longitudinal_TableIX4_p230"].items()
    }
    lateral = dict(data["lateral_primed_TableIX8_p234"])
    lateral["Yb"] *= ft
    return dict(V=condition["VTo_ftps"] * ft, alpha0=math.radians(condition["alpha0_deg"]), g=g0,
                longitudinal=longitudinal, lateral=lateral)  # fmt: skip


def best(function, repeats: int, number: int) -> float:
    """Best time of one call [s] over ``repeats`` loops of ``number`` calls."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(number):
            function()
        times.append((time.perf_counter() - start) / number)
    return min(times)


def row(name: str, mine: float, peers: dict[str, float | None], target: float | None = None):
    text = f"{name:<34} mecvoo {mine * 1e6:9.1f} us"
    for peer, value in peers.items():
        if value is None:
            text += f" | {peer:<22} {'-':>9}"
        else:
            text += f" | {peer:<22} {value * 1e6:9.1f} us ({mine / value:5.2f}x)"
    if target is not None:
        text += f"  target < {target * 1e6:.0f} us: {'MET' if mine < target else 'NOT MET'}"
    print(text)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="best of 2: a smoke test")
    parser.add_argument("--repeats", type=int, default=7)
    arguments = parser.parse_args()
    repeats = 2 if arguments.quick else arguments.repeats
    versions = f"numpy {np.__version__}, scipy {scipy.__version__}"
    versions += f", python-control {control.__version__}" if control else ", no python-control"
    print(f"mecvoo {mecvoo.__version__}, {versions}; Python {platform.python_version()}")
    print(f"CPU: {cpu_model()} ({platform.machine()}, {os.cpu_count()} CPUs)")
    print("Boeing 747, CR-2144 flight condition 9: 8 states (u w q theta v p r phi), 3 inputs\n")

    data = inputs_747()
    model = LinearModel.from_dimensional_derivatives(**data)
    failures = []

    # --- checks --------------------------------------------------------------------------
    found = modes(model)
    mine_eigenvalues = np.sort_complex(
        [e for mode in found.values() for e in mode.eigenvalues for e in {e, e.conjugate()}]
    )
    if not np.allclose(mine_eigenvalues, np.sort_complex(np.linalg.eigvals(model.A)), rtol=1e-9):
        failures.append("modes: eigenvalues differ from numpy's")
    tf = transfer_function(model, "theta", "de")
    num_s, den_s = signal.ss2tf(model.A, model.B, model.C, model.D, input=0)
    row_theta = model.states.index("theta")
    reference_num = num_s[row_theta][np.flatnonzero(np.abs(num_s[row_theta]) > 1e-12)[0] :]
    if not (np.allclose(tf.numerator, reference_num, rtol=1e-8)
            and np.allclose(tf.denominator, den_s, rtol=1e-8)):  # fmt: skip
        failures.append("transfer function: differs from scipy.signal.ss2tf")
    t = np.linspace(0.0, 60.0, 1201)
    step = step_response(model, "de", t)
    u = np.zeros((len(t), 3))
    u[:, 0] = 1.0
    _, _, x_scipy = signal.lsim(model.to_scipy(), u, t)
    if not np.allclose(step.states, x_scipy.T, atol=1e-8 * np.abs(x_scipy).max()):
        failures.append("step response: differs from scipy.signal.lsim")
    if control is not None:
        system = model.to_control()
        _, _, poles = control.damp(system, doprint=False)
        if not np.allclose(np.sort_complex(poles), mine_eigenvalues, rtol=1e-9):
            failures.append("python-control damp: poles differ")
        _, y = control.step_response(system, T=t, input=0)
        y = y[:, 0, :] if y.ndim == 3 else y
        if not np.allclose(step.outputs, y, atol=1e-8 * np.abs(y).max()):
            failures.append("python-control step response differs")

    # --- timings ---------------------------------------------------------------------------
    number = 200
    # new objects (the probe is per model); each is labelled once
    pool = iter([LinearModel.from_dimensional_derivatives(**data) for _ in range(number * repeats)])
    fresh = best(lambda: modes(next(pool)), repeats, number)
    cached = best(lambda: modes(model), repeats, number)
    numpy_eig = best(lambda: np.linalg.eig(model.A), repeats, number)
    scipy_eig = best(lambda: scipy.linalg.eig(model.A), repeats, number)
    damp = None
    if control is not None:
        system = model.to_control()
        damp = best(lambda: control.damp(system, doprint=False), repeats, number)
    peers = {"numpy.linalg.eig": numpy_eig, "scipy.linalg.eig": scipy_eig, "control.damp": damp}
    row("modes (new model: probe + label)", fresh, peers, target=1e-3)
    row("modes (model labelled before)", cached, peers)
    build = best(lambda: LinearModel.from_dimensional_derivatives(**data), repeats, 50)
    row("from_dimensional_derivatives", build, {})
    mine_tf = best(lambda: transfer_function(model, "theta", "de"), repeats, number)
    control_tf = None
    if control is not None:
        siso = model.to_control()[row_theta, 0]
        control_tf = best(lambda: control.ss2tf(siso), repeats, 50)
    scipy_tf = best(lambda: signal.ss2tf(model.A, model.B, model.C, model.D, input=0), repeats, 50)
    row("transfer function theta/de", mine_tf, {"control.ss2tf (SISO)": control_tf,
                                                "scipy.signal.ss2tf (all)": scipy_tf})  # fmt: skip
    mine_step = best(lambda: step_response(model, "de", t), repeats, 20)
    control_step = None
    if control is not None:
        control_step = best(lambda: control.step_response(system, T=t, input=0), repeats, 20)
    scipy_step = best(lambda: signal.lsim(model.to_scipy(), u, t), repeats, 20)
    row("step response (1201 points)", mine_step, {"control.step_response": control_step,
                                                   "scipy.signal.lsim": scipy_step})  # fmt: skip
    print("\nratio (x) = mecvoo time / peer time; the peers compute eigenvalues, wn and zeta "
          "without naming the modes.")  # fmt: skip
    if control is None:
        print(f"python-control not installed ({CONTROL_ERROR}): its columns show '-'")
    for failure in failures:
        print(f"CHECK FAILED: {failure}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
