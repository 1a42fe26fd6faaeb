"""Monte Carlo studies (mecvoo.montecarlo), here and on a dask.distributed LocalCluster.

References: the statistics are compared with numpy's reductions over every history of every
flight, simulated at once by mecvoo.dynamics.simulate (1e-12 of each state's scale); the
draws with their distributions (mean and standard deviation within 5 standard errors);
the wind with Galilean invariance (an unpowered body in zero gravity moves the same whatever
the wind: 1e-9 m). The distributed runs must equal the local run bit for bit, also when a
worker is killed mid-study; a chunk that keeps killing its worker must fail the study with a
StudyError, never return fewer flights. The cluster has 2 worker processes of 1 thread.
"""

from __future__ import annotations

import os
import signal
import sys
import threading
import time

import numpy as np
import pytest

from mecvoo import _fast_kernels
from mecvoo.dynamics import rigid_body, simulate
from mecvoo.earth import geodetic_to_ecef
from mecvoo.montecarlo import STREAM, MonteCarlo, Normal, StudyError, Uniform, _held

distributed = pytest.importorskip("distributed")
da = pytest.importorskip("dask.array")

PARAMETERS = np.array([1000.0, 1200.0, 1800.0, 2600.0, 0.0, 50.0, 0.0, 9.80665])
STATE = np.array([0.0, 0.0, -1000.0, 50.0, 0.0, 2.0, 0.0, 0.04, 0.0, 0.0, 0.0, 0.0])
#: a body with a thrust, a lift-like Z and a nose-down moment held constant
INPUTS = np.array([500.0, 0.0, -9000.0, 0.0, -20.0, 0.0])
DISPERSIONS = {
    "m": Normal(0.03, relative=True),
    "Iyy": Uniform(-0.1, 0.1, relative=True),
    "u": Normal(1.0),
    "p": Uniform(-0.05, 0.05),
    "X": Normal(50.0),
    "wind_n": Normal(3.0),
}


def study(engine: str = "numba", t_final: float = 1.0, **changes) -> MonteCarlo:
    options = dict(dispersions=DISPERSIONS, dt=0.02, output_every=5, seed=42, engine=engine,
                   outputs=("x_n", "z_n", "u", "theta", "p"))  # fmt: skip
    options.update(changes)
    return MonteCarlo(rigid_body("euler"), STATE, t_final, PARAMETERS, INPUTS, **options)


@pytest.fixture(scope="module")
def client():
    import dask

    with dask.config.set({"distributed.scheduler.allowed-failures": 1}):
        cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                           dashboard_address=None)  # fmt: skip
        with distributed.Client(cluster) as connection:
            yield connection
        cluster.close()


def assert_same(a, b) -> None:
    assert a.flights == b.flights
    np.testing.assert_array_equal(a.t, b.t)
    for table in ("final", "mean", "std", "min", "max"):
        for name in getattr(a, table):
            np.testing.assert_array_equal(getattr(a, table)[name], getattr(b, table)[name])


def test_draws_are_the_same_in_any_chunking_and_follow_their_distributions():
    s = study(engine="numpy")
    whole = s.draws(0, 3 * STREAM + 5)
    parts = [s.draws(a, b) for a, b in ((0, 7), (7, STREAM + 3), (STREAM + 3, 3 * STREAM + 5))]
    for name in DISPERSIONS:
        np.testing.assert_array_equal(whole[name], np.concatenate([p[name] for p in parts]))
    n = whole["u"].size
    assert abs(whole["u"].mean()) < 5 * 1.0 / np.sqrt(n)
    assert abs(whole["u"].std() - 1.0) < 5 * 1.0 / np.sqrt(2 * n)
    assert whole["p"].min() >= -0.05 and whole["p"].max() < 0.05
    assert abs(whole["p"].std() - 0.1 / np.sqrt(12)) < 5 * 0.1 / np.sqrt(12) / np.sqrt(2 * n)
    other = study(engine="numpy", seed=43).draws(0, 10)
    assert not np.array_equal(other["u"], whole["u"][:10])


def test_statistics_equal_numpy_over_every_history():
    s = study(engine="numpy")
    result = s.run(300, chunk_size=128)
    states, params, wind = s.flights(0, 300)
    run = simulate(_held(s.model), states, 1.0, params, None, dt=0.02, engine="numpy",
                   output_every=5)  # fmt: skip
    names = s.model.state_names
    for name in s.outputs:
        history = run.states[names.index(name)]
        if name == "x_n":
            history = history + run.t[:, None] * wind[0]
        scale = np.abs(history).max()
        np.testing.assert_array_equal(result.final[name], history[-1])
        for table, reference in (("mean", history.mean(1)), ("std", history.std(1)),
                                 ("min", history.min(1)), ("max", history.max(1))):  # fmt: skip
            assert np.abs(getattr(result, table)[name] - reference).max() <= 1e-12 * scale
    heights = run.states[names.index("z_n"), -1]
    assert result.percentile("z_n", [5, 50]).tolist() == np.percentile(heights, [5, 50]).tolist()


def test_the_final_values_do_not_depend_on_the_chunk_size():
    s = study(engine="numpy")
    a, b = s.run(200, chunk_size=200), s.run(200, chunk_size=33)
    for name in s.outputs:
        np.testing.assert_array_equal(a.final[name], b.final[name])


def test_wind_leaves_an_unpowered_body_in_zero_gravity_alone():
    """Galilean invariance: with no force at all, the ground track cannot feel the wind."""
    free = PARAMETERS.copy()
    free[-1] = 0.0
    base = dict(dt=0.02, output_every=5, engine="numpy", outputs=("x_n", "y_n", "u"))
    still = MonteCarlo(rigid_body("euler"), STATE, 1.0, free, np.zeros(6), **base).run(3)
    windy = MonteCarlo(rigid_body("euler"), STATE, 1.0, free, np.zeros(6), wind=(7.0, -4.0),
                       dispersions={"wind_n": Normal(2.0)}, **base).run(3)  # fmt: skip
    for name in ("x_n", "y_n"):
        assert np.abs(windy.final[name] - still.final[name]).max() <= 1e-9
    assert np.abs(windy.final["u"] - still.final["u"]).max() > 1.0  # air-relative speed


def test_bad_studies_are_refused():
    with pytest.raises(ValueError, match="no state, parameter, input or wind named 'mass'"):
        study(dispersions={"mass": Normal(1.0)})
    with pytest.raises(TypeError, match=r"dispersions\['m'\] must be a Normal or a Uniform"):
        study(dispersions={"m": 3.0})
    with pytest.raises(ValueError, match="std must be a positive finite number"):
        Normal(-1.0)
    with pytest.raises(ValueError, match="high must be above low"):
        Uniform(1.0, 0.0)
    with pytest.raises(ValueError, match="outputs: no state named 'h'"):
        study(outputs=("h",))
    with pytest.raises(
        ValueError, match=r"flights must be a number of flights \(1 or more\), got 0$"
    ):
        study().run(0)
    with pytest.raises(TypeError, match=r"chunk_size must be .* \(an integer\), got 64\.0"):
        study().run(10, chunk_size=64.0)
    with pytest.raises(TypeError, match=r"seed must be a random seed \(an integer\), got True"):
        study(seed=True)
    with pytest.raises(TypeError, match=r"client must be a distributed\.Client"):
        study().run(10, client=3)


@pytest.mark.parametrize(
    ("changes", "error", "message"),
    [
        ({"t_final": float("nan")}, ValueError,
         r"^t_final must be a positive duration in seconds, got nan$"),
        ({"t_final": -1.0}, ValueError, r"t_final must be a positive duration .*, got -1\.0$"),
        ({"t_final": "1"}, TypeError, r"t_final must be .* \(one number\), got str '1'"),
        ({"t_final": np.array([1.0, 2.0])}, TypeError, r"t_final must be .*: one number"),
        ({"dt": 0.0}, ValueError, r"^dt must be a positive time step in seconds, got 0\.0$"),
        ({"dt": 0.3}, ValueError, r"whole number of steps, got \(1\.0 - 0\.0\) / 0\.3"),
        ({"output_every": 0}, ValueError, r"^output_every must be a number of steps, got 0$"),
        ({"output_every": 2.5}, TypeError, r"output_every must be .* \(an integer\), got 2\.5"),
        ({"output_every": 3}, ValueError, r"whole divisor of the 50 steps, got 3$"),
        ({"engine": "fast"}, ValueError, r"engine must be one of 'auto', 'numpy', 'numba'"),
        ({"wind": (1.0, "a")}, TypeError, r"wind must be \(wind_n, wind_e\) in m/s \(real"),
        ({"wind": (1.0, float("nan"))}, ValueError, r"wind must .*: finite, got nan at index 1"),
        ({"wind": (1.0, 2.0, 0.0)}, ValueError, r"wind must have shape \(2,\) .*shape \(3,\)$"),
        ({"state": STATE[:11]}, ValueError,
         r"state must have shape \(12,\) \(one value per state \(x_n, .*, r\)\), .* \(11,\)"),
        ({"state": np.tile(STATE[:, None], 3)}, ValueError, r"got an array of shape \(12, 3\)"),
        ({"state": [*STATE[:7], np.inf, *STATE[8:]]}, ValueError,
         r"state must be .*: finite, got inf at index 7"),
        ({"parameters": PARAMETERS[:7]}, ValueError, r"shape \(8, \.\.\.\) .* shape \(7,\)"),
        ({"parameters": {"m": 1000.0, "Ixx": 1200.0, "Iyy": 1800.0, "Izz": 2600.0, "g": None}},
         TypeError, r"parameters\['g'\] must be a number or an array of numbers, got None"),
        ({"inputs": [*INPUTS[:5], float("nan")]}, ValueError,
         r"inputs must be one value per input \(X, Y, Z, L, M, N\): finite, got nan at index 5"),
    ],
)  # fmt: skip
def test_a_study_s_settings_are_checked_when_it_is_made(changes, error, message):
    arguments = dict(state=STATE, t_final=1.0, parameters=PARAMETERS, inputs=INPUTS, dt=0.02,
                     output_every=5, engine="numpy")  # fmt: skip
    arguments.update(changes)
    with pytest.raises(error, match=message):
        MonteCarlo(rigid_body("euler"), **arguments)


def test_a_study_keeps_its_settings_as_the_numbers_it_flies_with():
    import sympy as sp

    by_name = dict(zip(rigid_body("euler").parameter_names, PARAMETERS, strict=True))
    s = MonteCarlo(rigid_body("euler"), STATE.tolist(), 1, by_name, INPUTS, dt=sp.Rational(1, 50),
                   output_every=np.int64(5), outputs="theta",
                   engine="NumPy", wind=[0, 0])  # fmt: skip
    settings = (s.t_final, s.dt, s.output_every, s.engine, s.outputs)
    assert settings == (1.0, 0.02, 5, "numpy", ("theta",))
    assert type(s.t_final) is float and type(s.dt) is float and type(s.output_every) is int
    np.testing.assert_array_equal(s.parameters, PARAMETERS)  # a dict by name, as simulate's
    state = STATE.copy()
    kept = MonteCarlo(rigid_body("euler"), state, 1.0, PARAMETERS, INPUTS, dt=0.02)
    state[3] = 0.0  # the caller's array changes afterwards: the study does not
    assert kept.state[3] == STATE[3]
    same = MonteCarlo(rigid_body("euler"), STATE, 1.0, PARAMETERS, INPUTS, dt=0.02,
                      output_every=5, outputs=("theta",), engine="numpy")  # fmt: skip
    assert_same(s.run(20), same.run(20))


def test_a_study_on_the_cluster_equals_the_local_study_bit_for_bit(client):
    s = study(engine="numba")
    local = s.run(400, chunk_size=128)
    remote = s.run(400, chunk_size=128, client=client)
    assert_same(local, remote)
    workers = client.run(lambda: os.getpid())
    assert len(workers) == 2 and os.getpid() not in workers.values()


def test_a_study_survives_a_worker_killed_mid_study(client):
    s = study(engine="numpy", t_final=4.0)
    local = s.run(1200, chunk_size=50)
    box = {}
    thread = threading.Thread(target=lambda: box.update(result=s.run(1200, 50, client)))
    thread.start()
    deadline = time.monotonic() + 120
    while not any(client.processing().values()) and time.monotonic() < deadline:
        time.sleep(0.05)
    victim = next(address for address, tasks in client.processing().items() if tasks)
    os.kill(client.run(os.getpid, workers=[victim])[victim], signal.SIGKILL)
    thread.join(300)
    assert "result" in box
    assert_same(local, box["result"])


class DeadlyStudy(MonteCarlo):
    """A study whose first chunk kills the worker process that runs it, every time."""

    def chunk(self, start, stop):
        if start == 0:
            os._exit(1)
        return super().chunk(start, stop)


def test_a_chunk_that_keeps_killing_its_worker_fails_the_study_clearly(client):
    import cloudpickle

    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    deadly = DeadlyStudy(rigid_body("euler"), STATE, 1.0, PARAMETERS, INPUTS, dt=0.02,
                         engine="numpy")  # fmt: skip
    # the first chunk to fail is the deadly one, or one queued on a worker it killed
    with pytest.raises(StudyError, match=r"chunk \d \(flights \d+ \.\. \d+\) failed: KilledWorker"):
        deadly.run(200, chunk_size=50, client=client)


class ThreadCountingStudy(MonteCarlo):
    """A study whose chunks fail unless numba runs them on the task's thread alone."""

    def chunk(self, start, stop):
        import numba

        if numba.get_num_threads() != 1:
            raise RuntimeError(f"a chunk ran on {numba.get_num_threads()} numba threads")
        return super().chunk(start, stop)


def test_a_worker_runs_each_chunk_on_its_own_thread(client):
    """One process per core and a thread team per task would put cores x cores threads on a
    machine: on the cluster each chunk's compiled loop runs on its task's thread."""
    import cloudpickle
    import numba

    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    client.wait_for_workers(2, timeout=120)  # a worker killed by a test before may be restarting
    before = client.run(numba.get_num_threads)
    counting = ThreadCountingStudy(rigid_body("euler"), STATE, 1.0, PARAMETERS, INPUTS, dt=0.02,
                                   output_every=5, engine="numba", outputs=("u",))  # fmt: skip
    remote = counting.run(300, chunk_size=64, client=client)
    local = MonteCarlo(rigid_body("euler"), STATE, 1.0, PARAMETERS, INPUTS, dt=0.02,
                       output_every=5, engine="numba", outputs=("u",)).run(300, 64)  # fmt: skip
    assert_same(local, remote)  # and bit for bit the local run on all the threads
    after = {
        worker: client.submit(numba.get_num_threads, pure=False, workers=[worker]).result()
        for worker in before
    }  # on the task threads, which ran the chunks: restored
    assert after == before


def test_the_threads_of_one_worker_fly_chunks_together_bit_for_bit():
    """dask's default layout, one process with a thread per core: the threads load the
    compiled loop at once (it once failed: "module ... has no attribute 'run'") and each runs
    its chunks on its own thread."""
    s = study(engine="numba")
    local = s.run(512, chunk_size=64)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=True,
                                  dashboard_address=":0") as cluster:  # fmt: skip
        with distributed.Client(cluster) as client:
            remote = s.run(512, chunk_size=64, client=client)
    assert_same(local, remote)


def test_geodesy_on_dask_arrays_runs_on_the_cluster(client, monkeypatch):
    # dask takes the numpy path: compare with it (the compiled loops of the fast extra agree
    # with it to round-off, tests/test_fast_kernels.py)
    monkeypatch.setattr(_fast_kernels, "COMPILED_MIN_SIZE", 2**62)
    rng = np.random.default_rng(8)
    lat = rng.uniform(-np.pi / 2, np.pi / 2, 20_000)
    lon = rng.uniform(-np.pi, np.pi, 20_000)
    h = rng.uniform(-100.0, 30_000.0, 20_000)
    lazy = geodetic_to_ecef(*(da.from_array(a, chunks=5000) for a in (lat, lon, h)))
    assert isinstance(lazy, da.Array)
    remote = client.compute(lazy).result()
    np.testing.assert_array_equal(remote, geodetic_to_ecef(lat, lon, h))
