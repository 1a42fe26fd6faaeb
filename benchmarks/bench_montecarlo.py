"""Benchmark mecvoo.montecarlo: the bundled aircraft's compiled batch loop, and a dispersion
study on a dask.distributed LocalCluster of 1 to N worker processes.

Run from the repository root::

    python benchmarks/bench_montecarlo.py              # 10 000 flights of 10 s
    python benchmarks/bench_montecarlo.py --quick      # 1 000 flights of 2 s

The cases:

1. The airbus_course model (ISA atmosphere, trimmed at 200 m/s, 3000 m, controls held):
   body-steps per second of the batch loop on all threads with glibc's vector functions,
   without them (scalar libm), and one aircraft's steps per second (the one-body loop).
2. The same study on 1 .. N workers (1 thread each), then on one worker of N threads (each
   chunk's compiled loop runs on its task's thread): wall time, flights per second, speed-up
   over one worker, and the per-chunk overhead (a study of one tiny chunk per worker). Every
   cluster's result is checked equal bit for bit to the local run.

The script exits with status 1 only if a check fails; the issue's targets are printed.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time

import numpy as np
from _machine import cpu_model

from mecvoo import _fast
from mecvoo.aircraft import load_aircraft
from mecvoo.montecarlo import MonteCarlo, Normal, Uniform, _held
from mecvoo.trim import trim

BATCH_TARGET = 10_000_000  # body-steps/s on 2 cores (issue 14)
DISPERSIONS = {
    "m": Normal(0.02, relative=True),
    "Cm_q": Normal(0.05, relative=True),
    "Cm_alpha": Uniform(-0.1, 0.1, relative=True),
    "CL_alpha": Normal(0.03, relative=True),
    "theta": Normal(0.005),
    "u": Normal(2.0),
    "delta_e": Normal(0.001),
    "wind_n": Normal(5.0),
    "wind_e": Normal(5.0),
}


def best_of(function, repeats: int) -> tuple[float, object]:
    best, result = float("inf"), None
    for _ in range(repeats):
        start = time.perf_counter()
        result = function()
        best = min(best, time.perf_counter() - start)
    return best, result


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--flights", type=int, default=10_000)
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 2)
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args(argv)
    flights = 1000 if args.quick else args.flights
    seconds = 2.0 if args.quick else args.seconds
    dt = 0.01
    steps = round(seconds / dt)
    print(f"CPU: {cpu_model()}, {os.cpu_count()} CPUs; python {platform.python_version()}")
    print(f"vector math: {'libmvec ' + str(_fast._libmvec()) if _fast.vector_math() else 'off'};"
          f" blocks of {_fast.BLOCK}")  # fmt: skip
    level = trim(load_aircraft("airbus_course"), V=200.0, h=3000.0)
    study = MonteCarlo.from_trim(level, seconds, dispersions=DISPERSIONS, dt=dt,
                                 output_every=steps, outputs=("x_n", "z_n", "u", "theta"),
                                 seed=1)  # fmt: skip
    failed = []

    # 1. the batch loop
    states, params, _ = study.flights(0, flights)
    compiled = _held(study.model).compile()
    start = time.perf_counter()
    _fast.rk4(compiled, None, states, params, 0.0, dt, 1, 1)
    _fast.rk4(compiled, None, states, params, 0.0, dt, 1, 1, vector=False)
    _fast.rk4(compiled, None, states[:, 0], params[:, 0], 0.0, dt, 1, 1)
    compile_s = time.perf_counter() - start
    vector_s, vector = best_of(
        lambda: _fast.rk4(compiled, None, states, params, 0.0, dt, steps, steps), 2
    )
    scalar_s, scalar = best_of(
        lambda: _fast.rk4(compiled, None, states, params, 0.0, dt, steps, steps, vector=False), 2
    )
    one_s, _ = best_of(
        lambda: _fast.rk4(compiled, None, states[:, 0], params[:, 0], 0.0, dt, steps, steps), 3
    )
    batch_rate, scalar_rate = flights * steps / vector_s, flights * steps / scalar_s
    one_rate = steps / one_s
    scale = np.abs(scalar[:, -1]).max(axis=1, keepdims=True)
    agree = float((np.abs(vector[:, -1] - scalar[:, -1]) / scale).max())
    if not agree <= 1e-10 or not np.isfinite(vector).all():
        failed.append("vector vs scalar math")
    print(f"\n1. airbus_course, {flights:,} aircraft, {seconds:g} s at {1 / dt:g} Hz "
          f"(compile {compile_s:.1f} s)")  # fmt: skip
    print(f"  batch, vector math   {batch_rate:>14,.0f} body-steps/s")
    print(
        f"  batch, scalar libm   {scalar_rate:>14,.0f} body-steps/s  "
        f"(vector / scalar {batch_rate / scalar_rate:.2f}x; final states agree to {agree:.1e})"
    )
    print(f"  one aircraft         {one_rate:>14,.0f} steps/s  "
          f"(batch / one: {batch_rate / one_rate:.2f}x)")  # fmt: skip
    met = "MET" if batch_rate >= BATCH_TARGET else "NOT MET"
    print(f"  target >= 10,000,000 body-steps/s on 2 cores: {met}")

    # 2. the study on a cluster
    from dask.distributed import Client, LocalCluster

    chunk = max(64, flights // (4 * args.workers) // 64 * 64)
    local_s, local = best_of(lambda: study.run(flights, chunk_size=chunk), 1)
    print(f"\n2. the study, {flights:,} flights in chunks of {chunk}: local {local_s:.2f} s")
    print(f"  {'workers':>15} {'time':>9} {'flights/s':>11} {'speed-up':>9} {'overhead':>10}")
    base = None
    layouts = [(workers, 1) for workers in range(1, args.workers + 1)]
    if args.workers > 1:  # one process whose threads fly the chunks (the loop frees the GIL)
        layouts.append((1, args.workers))
    for workers, threads in layouts:
        options = dict(n_workers=workers, threads_per_worker=threads, dashboard_address=None)
        with LocalCluster(**options) as cluster, Client(cluster) as client:
            study.run(workers * threads * 64, chunk_size=64, client=client)  # compile everywhere
            overhead_s, _ = best_of(
                lambda c=client, w=workers * threads: study.run(w, chunk_size=1, client=c), 3
            )
            wall, remote = best_of(lambda c=client: study.run(flights, chunk, c), 1)
        same = all(np.array_equal(remote.final[k], local.final[k]) for k in local.final)
        same &= all(np.array_equal(remote.mean[k], local.mean[k]) for k in local.mean)
        if not same:
            failed.append(f"{workers} workers: not bitwise equal to the local run")
        base = base or wall
        verdict = "bitwise = local" if same else "DIFFERENT"
        layout = f"{workers}" if threads == 1 else f"{workers} x {threads} threads"
        print(f"  {layout:>15} {wall:>8.2f}s {flights / wall:>11,.0f} {base / wall:>8.2f}x "
              f"{overhead_s * 1e3:>8.1f}ms  {verdict}")  # fmt: skip
    print("  overhead: a study of one 1-flight chunk per worker (submit, unpickle, run, gather)")
    if failed:
        print("FAILED: " + "; ".join(failed))
        return 1
    print("All checks passed.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
