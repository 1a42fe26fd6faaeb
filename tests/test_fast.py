"""The blocked, vectorised batch loop of mecvoo._fast, checked against independent references.

* With libm's scalar functions the batch loop does, body by body, the operations of the one-body
  loop in the same order: the results must be bitwise equal (rigid body with a jitted force
  function; the aircraft model, whose ISA atmosphere is a piecewise function with ``pow`` and
  ``exp`` in its branches, flown across two atmosphere layers in one block).
* With glibc's vector functions (libmvec) the results differ by round-off only: each function
  is checked against mpmath at 40 digits (glibc documents at most 4 ulp), and trajectories
  against the one-body loop to 1e-12 of each state's scale (metres, m/s, radians).
* A body's result does not depend on its place in the batch, the batch size or the threads.
* The generated code calls libmvec's AVX2 variants (the vectoriser took the loop).
"""

from __future__ import annotations

import re

import mpmath
import numpy as np
import pytest

from mecvoo import _fast
from mecvoo.aircraft import load_aircraft
from mecvoo.dynamics import rigid_body, simulate
from mecvoo.flight_model import flight_model

numba = pytest.importorskip("numba")
needs_libmvec = pytest.mark.skipif(not _fast.vector_math(), reason="no glibc libmvec here")

RIGID = np.array([1000.0, 1200.0, 1800.0, 2600.0, 10.0, 50.0, 5.0, 9.80665])


def spring(t, state, parameters):
    """A body pulled back to the origin and damped, with a yaw moment: every state moves
    (numpy functions only: one body in numba, a batch in numpy)."""
    return np.array([
        -200.0 * state[0] - 150.0 * state[3], -200.0 * state[1] - 150.0 * state[4],
        -200.0 * state[2] - 150.0 * state[5], -50.0 * state[9],
        -80.0 * state[7] - 60.0 * state[10], 30.0 * np.sin(t) - 40.0 * state[11],
    ])  # fmt: skip


spring_forces = numba.njit(spring)


def rigid_states(n: int, seed: int = 3) -> np.ndarray:
    rng = np.random.default_rng(seed)
    x = np.zeros((12, n))
    x[0:3] = rng.uniform(-5, 5, (3, n))
    x[3] = 50.0 + rng.uniform(-5, 5, n)
    x[4:6] = rng.uniform(-2, 2, (2, n))
    x[6:9] = rng.uniform(-0.5, 0.5, (3, n))
    x[9:12] = rng.uniform(-0.3, 0.3, (3, n))
    return x


def one_by_one(compiled, inputs, states, params, dt, steps):
    return np.stack(
        [
            _fast.rk4(compiled, inputs, states[:, k], params[:, k], 0.0, dt, steps, steps)[:, -1]
            for k in range(states.shape[1])
        ],
        axis=-1,
    )


@pytest.fixture(scope="module")
def aircraft():
    model = flight_model(load_aircraft("airbus_course"))
    n = 70  # a full block of 64 and a padded one
    rng = np.random.default_rng(5)
    x = np.zeros((12, n))
    # heights across the tropopause (11 km): one block holds both layers of the ISA
    x[2] = -np.where(np.arange(n) % 2, 10_990.0, 11_010.0) - rng.uniform(0, 5, n)
    x[3] = 200.0 + rng.uniform(-5, 5, n)
    x[5] = 10.0
    x[7] = 0.05
    x[9:12] = rng.uniform(-0.02, 0.02, (3, n))
    params = np.repeat(model.default_parameters[:, None], n, axis=1)
    params[0] *= rng.uniform(0.9, 1.1, n)  # mass
    return model, x, params


def test_scalar_batch_loop_equals_the_one_body_loop_bitwise():
    compiled = rigid_body("euler").compile()
    states = rigid_states(70)
    params = np.repeat(RIGID[:, None], 70, axis=1)
    kernel = _fast._with_data(spring_forces, 6)
    batch = _fast.rk4(compiled, spring_forces, states, params, 0.0, 0.01, 300, 300, vector=False)
    single = one_by_one(compiled, spring_forces, states, params, 0.01, 300)
    assert kernel is not None
    np.testing.assert_array_equal(batch[:, -1], single)


def test_scalar_batch_loop_equals_the_one_body_loop_for_the_aircraft(aircraft):
    model, states, params = aircraft
    compiled = model.compile()
    batch = _fast.rk4(compiled, None, states, params, 0.0, 0.02, 100, 100, vector=False)
    single = one_by_one(compiled, None, states, params, 0.02, 100)
    assert np.isfinite(single).all()
    np.testing.assert_array_equal(batch[:, -1], single)


@needs_libmvec
def test_vector_batch_loop_agrees_with_the_one_body_loop_to_round_off(aircraft):
    model, states, params = aircraft
    compiled = model.compile()
    batch = _fast.rk4(compiled, None, states, params, 0.0, 0.02, 100, 100, vector=True)
    single = one_by_one(compiled, None, states, params, 0.02, 100)
    scale = np.abs(single).max(axis=1, keepdims=True)
    assert np.abs(batch[:, -1] - single).max(axis=1).max() > 0  # libmvec was used
    assert (np.abs(batch[:, -1] - single) <= 1e-12 * scale).all()


@needs_libmvec
def test_a_body_does_not_depend_on_its_place_in_the_batch_or_the_threads():
    compiled = rigid_body("euler").compile()
    states = rigid_states(200)
    params = np.repeat(RIGID[:, None], 200, axis=1)
    whole = _fast.rk4(compiled, spring_forces, states, params, 0.0, 0.01, 200, 200)[:, -1]
    part = _fast.rk4(compiled, spring_forces, states[:, 37:41], params[:, 37:41], 0.0, 0.01,
                     200, 200)[:, -1]  # fmt: skip
    np.testing.assert_array_equal(part, whole[:, 37:41])
    threads = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        serial = _fast.rk4(compiled, spring_forces, states, params, 0.0, 0.01, 200, 200)[:, -1]
    finally:
        numba.set_num_threads(threads)
    np.testing.assert_array_equal(serial, whole)


def block_assembly(compiled, name: str) -> str:
    """The assembly of one function of the block loop of a 12-state ``compiled`` model (no
    inputs function), generated and run on one block of the rigid body's states."""
    loop = _fast._block_loop(compiled, None, True, cache=False)  # from the disk: no assembly
    params = np.ones((len(compiled.model.parameters), 64))
    loop(rigid_states(64), params, np.zeros(1), 0.0, 0.01, 1, 1, np.empty((12, 2, 64)),
         _fast.BLOCK)  # fmt: skip
    function = loop.py_func.__globals__[name]
    return function.inspect_asm(function.signatures[0])


@needs_libmvec
def test_the_generated_loop_calls_the_avx2_vector_functions(aircraft):
    model, _, _ = aircraft
    assembly = block_assembly(model.compile(), "rhs_pass")
    letter, lanes = _fast._libmvec()
    assert {f"_ZGV{letter}N{lanes}vv_atan2", f"_ZGV{letter}N{lanes}v_asin"} <= set(
        re.findall(r"_ZGV\w+", assembly)
    )


@needs_libmvec
@pytest.mark.skipif(not _fast._fused_multiply_add(), reason="no FMA instructions here")
def test_the_euler_angles_sines_and_cosines_come_from_one_vector_reduction_each():
    """psi, theta and phi: one call of _fast_math.sincos each (FMA on 4 lanes), no libmvec."""
    compiled = rigid_body("euler").compile()
    source, _, _ = _fast._block_program(compiled, True)
    assert sorted(re.findall(r"= fm_sincos\(v_(\w+)\)", source)) == ["phi", "psi", "theta"]
    assembly = block_assembly(compiled, "rhs_pass")
    assert not re.findall(r"_ZGV\w+_(?:sin|cos)\b", assembly)
    assert re.search(r"vfmadd\w*pd\s+%ymm", assembly)


@needs_libmvec
@pytest.mark.skipif(not _fast._fused_multiply_add(), reason="no FMA instructions here")
def test_an_angle_that_the_forces_read_keeps_its_own_sine_and_cosine():
    """A force function reading theta (a pitch damper on theta - 0.05): theta's row must stay
    the state's value, so its sine and cosine stay libmvec's; psi and phi are still paired."""

    @numba.njit
    def pitch_hold(t, state, parameters):
        return np.array([0.0, 0.0, 0.0, 0.0, -500.0 * (state[7] - 0.05), 0.0])

    compiled = rigid_body("euler").compile()
    forces = _fast._force_program(pitch_hold, compiled)
    source, _, _ = _fast._block_program(compiled, True, (), forces)
    assert sorted(re.findall(r"= fm_sincos\(v_(\w+)\)", source)) == ["phi", "psi"]
    assert "vm_sin(v_theta)" in source and "vm_cos(v_theta)" in source


@needs_libmvec
def test_an_angle_beyond_the_reduction_s_range_is_reduced_by_libm():
    """Bodies with psi = 1e17 and -3e20 rad (beyond 2^53 sincos's x 2/pi is not the integer
    nearest to it, and its reduction is wrong) and theta = NaN in a block: the first two agree
    with the one-body loop (libm) to round-off, the NaN stays in its body, and the other bodies
    are bitwise what they are without them."""
    compiled = rigid_body("euler").compile()
    states = rigid_states(64)
    params = np.repeat(RIGID[:, None], 64, axis=1)
    plain = _fast.rk4(compiled, spring_forces, states, params, 0.0, 0.01, 100, 100)[:, -1]
    states[6, 5], states[6, 40], states[7, 22] = 1e17, -3e20, np.nan
    batch = _fast.rk4(compiled, spring_forces, states, params, 0.0, 0.01, 100, 100)[:, -1]
    single = one_by_one(compiled, spring_forces, states[:, [5, 40]], params[:, [5, 40]], 0.01,
                        100)  # fmt: skip
    scale = np.abs(single).max(axis=1, keepdims=True)
    assert (np.abs(batch[:, [5, 40]] - single) <= 1e-12 * scale).all()
    assert np.isnan(batch[:, 22]).any()
    others = np.setdiff1d(np.arange(64), [5, 22, 40])
    np.testing.assert_array_equal(batch[:, others], plain[:, others])


ULP_CASES = {
    "sin": (lambda x: mpmath.sin(x), (-10.0, 10.0)),
    "cos": (lambda x: mpmath.cos(x), (-10.0, 10.0)),
    "tan": (lambda x: mpmath.tan(x), (-1.5, 1.5)),
    "asin": (lambda x: mpmath.asin(x), (-1.0, 1.0)),
    "exp": (lambda x: mpmath.exp(x), (-20.0, 20.0)),
    "log": (lambda x: mpmath.log(x), (1e-3, 1e3)),
    "atan2": (lambda y, x: mpmath.atan2(y, x), (-10.0, 10.0)),
    "pow": (lambda x, y: mpmath.power(x, y), (0.1, 3.0)),
}


@needs_libmvec
@pytest.mark.parametrize("name", list(ULP_CASES))
def test_the_vector_functions_are_within_4_ulp_of_mpmath(name):
    reference, (low, high) = ULP_CASES[name]
    arity = _fast._VECTOR_FUNCTIONS[name]
    function = _fast._vector_intrinsic(name)
    rng = np.random.default_rng(11)
    args = rng.uniform(low, high, (arity, 512))
    if arity == 1:

        @numba.njit(error_model="numpy")
        def evaluate(a, out):
            for j in range(a.shape[1]):
                out[j] = function(a[0, j])
    else:

        @numba.njit(error_model="numpy")
        def evaluate(a, out):
            for j in range(a.shape[1]):
                out[j] = function(a[0, j], a[1, j])

    out = np.empty(512)
    evaluate(args, out)
    with mpmath.workdps(40):
        exact = np.array([float(reference(*map(mpmath.mpf, args[:, j]))) for j in range(512)])
    ulps = np.abs(out - exact) / np.spacing(np.abs(exact))
    assert ulps.max() <= 4.0
    assert "_ZGV" in evaluate.inspect_asm(evaluate.signatures[0])


def test_simulate_runs_a_batch_through_the_block_loop_and_agrees_with_numpy():
    model = rigid_body("euler")
    states = rigid_states(5)
    params = {"m": 1000.0, "Ixx": 1200.0, "Iyy": 1800.0, "Izz": 2600.0, "Ixz": 50.0}
    fast = simulate(model, states, 1.0, params, spring_forces, dt=0.01, engine="numba")
    slow = simulate(model, states, 1.0, params, spring, dt=0.01, engine="numpy")
    scale = np.abs(slow.states).max(axis=(1, 2), keepdims=True)
    assert (np.abs(fast.states - slow.states) <= 1e-12 * scale).all()


CACHED_RUN = """
import sys
import numpy as np
from mecvoo import _fast
from mecvoo.dynamics import rigid_body
states = np.zeros((12, 70))
states[3], states[6:9], states[9:12] = 50.0, 0.1, 0.02
params = np.repeat(np.array([1000.0, 1200, 1800, 2600, 10, 50, 5, 9.80665])[:, None], 70, 1)
final = _fast.rk4(rigid_body("euler").compile(), None, states, params, 0.0, 0.01, 50, 50)
np.save(sys.argv[1], final)
"""


def test_a_new_process_loads_the_batch_loop_from_the_disk_cache(tmp_path):
    import os
    import subprocess
    import sys

    env = {**os.environ, "MECVOO_CACHE_DIR": str(tmp_path / "cache")}
    for k in (1, 2):
        done = subprocess.run([sys.executable, "-c", CACHED_RUN, str(tmp_path / f"{k}.npy")],
                              env=env, capture_output=True, text=True, timeout=600)  # fmt: skip
        assert done.returncode == 0, done.stderr[-2000:]
    modules = list((tmp_path / "cache").glob("mecvoo_loop_*.py"))
    assert len(modules) == 1  # the same source in both processes
    assert list((tmp_path / "cache" / "__pycache__").glob(f"{modules[0].stem}.run-*.nbi"))
    np.testing.assert_array_equal(np.load(tmp_path / "1.npy"), np.load(tmp_path / "2.npy"))


def test_threads_that_load_a_cached_loop_at_once_all_get_it(tmp_path, monkeypatch):
    """A dask worker's threads start their first chunks together: none may see the loop's
    module half executed (it failed with "module ... has no attribute 'run'")."""
    import threading

    monkeypatch.setenv("MECVOO_CACHE_DIR", str(tmp_path))
    slow_module = "import time\ntime.sleep(0.3)  # a module that takes a while\n\n\n" \
                  "def run(x):\n    return x + 1.0\n"  # fmt: skip
    start, results = threading.Barrier(4), []

    def load():
        start.wait()
        try:
            results.append(_fast._cached_loop(slow_module, {}, {}, {"run": ""})(1.0))
        except Exception as error:  # every thread's failure is reported
            results.append(error)

    threads = [threading.Thread(target=load) for _ in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(60)
    assert results == [2.0] * 4


# --- force functions written into the loops; exponents fixed by the parameters --------------

GAIN = -2.0  # a negative number of the module: (-2.0) ** 2 is 4, not -4


def straight(t, state, parameters):
    """Straight-line code that the loops take into the program: the reference is the same
    function called by the loop (numba's compilation of it) and numpy's evaluation."""
    speed = np.sqrt(state[3] * state[3] + state[4] * state[4] + state[5] * state[5])
    angle = np.arctan2(state[5], state[3])
    spring_x, spring_z = GAIN**2 * 50.0 * state[0], -GAIN * 100.0 * state[2]
    return np.array([
        -spring_x - 3.0 * speed * state[3], -60.0 * state[1] - 3.0 * speed * state[4],
        -spring_z - 3.0 * speed * state[5] + parameters[0] * 9.80665, -50.0 * state[9],
        -80.0 * state[7] - 40.0 * angle - 60.0 * state[10], 30.0 * np.sin(t) - 40.0 * state[11],
    ])  # fmt: skip


straight_forces = numba.njit(straight)


def test_a_straight_line_force_function_is_written_into_the_program():
    compiled = rigid_body("euler").compile()
    statements, inputs = _fast._force_program(straight_forces, compiled)
    assert ("f_spring_x", "(-2.0) ** 2 * 50.0 * x_n") in statements
    assert ("f_angle", "atan2(w, u)") in statements
    assert inputs[5] == "30.0 * sin(t) - 40.0 * r"


def rate_damper(rates):
    """A force function whose state indices are numbers of its closure (the rates of the
    Euler-angle model are states 9 to 11, of the quaternion model 10 to 12)."""

    def damper(t, state, parameters):
        return np.array([0.0, 0.0, 0.0, -50.0 * state[rates], -60.0 * state[rates + 1],
                         -40.0 * state[2 * rates - rates + 2]])  # fmt: skip

    return damper


def test_state_indices_from_the_closure_are_written_into_the_program():
    euler, quaternion = rigid_body("euler").compile(), rigid_body("quaternion").compile()
    _, inputs = _fast._force_program(numba.njit(rate_damper(9)), euler)
    assert list(inputs[3:]) == ["-50.0 * p", "-60.0 * q", "-40.0 * r"]
    _, inputs = _fast._force_program(numba.njit(rate_damper(10)), quaternion)
    assert list(inputs[3:]) == ["-50.0 * p", "-60.0 * q", "-40.0 * r"]

    @numba.njit
    def divided(t, state, parameters):  # an index that is a division: called as it is
        return np.array([0.0, 0.0, 0.0, -50.0 * state[18 // 2], 0.0, 0.0])

    assert _fast._force_program(divided, euler) is None


def test_a_force_function_with_a_branch_is_called_as_it_is():
    @numba.njit
    def branching(t, state, parameters):
        if t < 0.5:
            return np.array([0.0, 0.0, 100.0, 0.0, 0.0, 0.0])
        return np.zeros(6)

    @numba.njit
    def reassigning(t, state, parameters):
        x = 2.0 * parameters[0]
        x = x * state[0]  # a name bound twice: not one program of single assignments
        return np.array([-x, 0.0, 0.0, 0.0, 0.0, 0.0])

    assert _fast._force_program(branching, rigid_body("euler").compile()) is None
    assert _fast._force_program(reassigning, rigid_body("euler").compile()) is None
    run = simulate(rigid_body("euler"), rigid_states(1)[:, 0], 1.0, RIGID, branching,
                   dt=0.01, engine="numba")  # fmt: skip
    slow = simulate(rigid_body("euler"), rigid_states(1)[:, 0], 1.0, RIGID, branching.py_func,
                    dt=0.01, engine="numpy")  # fmt: skip
    np.testing.assert_allclose(run.states, slow.states, rtol=0, atol=1e-12)


def test_the_written_forces_give_the_called_function_s_results_bitwise(monkeypatch):
    compiled = rigid_body("euler").compile()
    states = rigid_states(70)
    params = np.repeat(RIGID[:, None], 70, axis=1)
    written = (
        _fast.rk4(compiled, straight_forces, states[:, 3], params[:, 3], 0.0, 0.01, 300, 300),
        _fast.rk4(compiled, straight_forces, states, params, 0.0, 0.01, 300, 300, vector=False),
    )
    monkeypatch.setattr(_fast, "_force_program", lambda inputs, compiled: None)
    called = (
        _fast.rk4(compiled, straight_forces, states[:, 3], params[:, 3], 0.0, 0.01, 300, 300),
        _fast.rk4(compiled, straight_forces, states, params, 0.0, 0.01, 300, 300, vector=False),
    )
    for mine, reference in zip(written, called, strict=True):
        assert np.isfinite(reference).all()
        np.testing.assert_array_equal(mine, reference)
    # and numpy's evaluation of the same function, an independent compilation (metres, m/s)
    slow = simulate(rigid_body("euler"), states[:, :5], 3.0, params[:, :5], straight,
                    dt=0.01, engine="numpy", output_every=300)  # fmt: skip
    assert np.abs(slow.states[:, -1] - written[1][:, -1, :5]).max() < 1e-9


@pytest.mark.parametrize(("n_V", "n_rho"), [(0.0, 1.0), (1.0, 0.0), (0.7, 1.3)])
def test_exponent_parameters_of_zero_and_one_compile_without_pow_bitwise(aircraft, n_V, n_rho):
    model, states, params = aircraft
    compiled = model.compile()
    names = model.parameter_names
    params = params.copy()
    params[names.index("n_V")], params[names.index("n_rho")] = n_V, n_rho
    fixed = _fast._fixed_exponents(compiled, params)
    assert fixed == tuple((name, value) for name, value in (("n_V", n_V), ("n_rho", n_rho))
                          if value in (0.0, 1.0))  # fmt: skip
    source, _ = _fast._single_program(compiled, False, fixed)
    assert ("** v_n_V" in source) == (n_V not in (0.0, 1.0))
    assert ("** v_n_rho" in source) == (n_rho not in (0.0, 1.0))
    if not fixed:
        return
    general = _fast._loop(compiled, None, ())  # pow(x, n) for every exponent
    x0 = np.ascontiguousarray(states[:, :1])
    p = np.ascontiguousarray(params[:, :1])
    histories = []
    for exponents in ((), fixed):
        history = np.empty((12, 2, 1))
        loop = general if not exponents else _fast._loop(compiled, None, exponents)
        loop(x0, p, np.zeros(1), 0.0, 0.02, 200, 200, history)
        histories.append(history)
    assert np.isfinite(histories[0]).all()
    np.testing.assert_array_equal(histories[1], histories[0])
    mixed = params[:, :2].copy()
    mixed[names.index("n_V"), 1] = 0.5  # not every body: no fixed exponent
    assert dict(_fast._fixed_exponents(compiled, mixed)).get("n_V") is None
