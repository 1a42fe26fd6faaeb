"""Monte Carlo dispersion studies: thousands to millions of flights, on one machine or a cluster.

A :class:`MonteCarlo` study flies an aircraft (or a rigid body) from one starting point --
usually a :class:`~mecvoo.trim.TrimResult` -- many times, each flight with its own draw of
the dispersed quantities: any parameter of the model (mass, inertia, aerodynamic
derivatives, thrust law ...), any initial state, any control (held at its dispersed value)
and a constant horizontal wind. It keeps only reductions: the chosen outputs' final values
of every flight (so percentiles are exact), and the mean, standard deviation, minimum and
maximum over the flights of their time histories.

The flights run in chunks through the compiled batch loop of :mod:`mecvoo.dynamics` (numba,
vectorised; numpy without numba). Given a ``client`` of ``dask.distributed`` (or a scheduler
address) the chunks run on the cluster's workers and only their reductions travel back. The
draws of flight ``k`` depend only on the seed and ``k`` (one random stream per group of
:data:`STREAM` flights), every flight's result depends only on its own draws, and the chunks'
reductions are merged in chunk order, so a study gives the same numbers bit for bit on one
machine or on a cluster of any size; the final values and their statistics do not even
depend on the chunk size.

Wind: a constant wind ``(wind_n, wind_e)`` [m/s] in NED met at the start (a sharp-edged
gust that stays). On the flat, non-rotating Earth the motion relative to a uniform
horizontal air mass is the motion of the same aircraft in still air (Galilean invariance;
the atmosphere depends on the height only), so each flight is integrated relative to the
air, starting with the air-relative body velocity ``(u, v, w) - C_b_from_n (wind_n, wind_e,
0)``, and the ground position is the air-relative one plus ``wind * (t - t0)``. (A vertical
wind would change the height relative to the air mass and is not offered.)
"""

from __future__ import annotations

import uuid
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np

from mecvoo._backend import ANY, Integer, Real, accepts, finite_array
from mecvoo._codegen import lambdify
from mecvoo._fast import one_thread
from mecvoo.dynamics import (
    ENGINE,
    STEP,
    STEPS,
    CompiledModel,
    _parameter_array,
    _step_count,
    simulate,
)
from mecvoo.rotations import dcm_from_euler

__all__ = ["MonteCarlo", "MonteCarloResult", "Normal", "StudyError", "Uniform"]

#: Flights per random stream: the draws of flight k come from stream k // STREAM.
STREAM = 1024
#: Default flights per chunk (a multiple of STREAM and of the batch loop's block).
CHUNK = 1024
#: The kinds of run()'s flight counts and of the draws' random stream (numpy's
#: SeedSequence takes an integer).
FLIGHTS = Integer("a number of flights (1 or more)", low=1)
SEED = Integer("a random seed")
#: The kind of a study's duration (its time step and engine are simulate()'s kinds).
DURATION = Real("a positive duration in seconds", low=0.0, open_low=True, finite=True,
                array=False, example=10.0)  # fmt: skip
#: The wind components a study can disperse or set [m/s], NED.
WIND = ("wind_n", "wind_e")
#: The kinds of a draw's numbers (one value each, finite; a spread positive).
_DRAW_NUMBER = Real("a finite number (one value)", finite=True, array=False, example=0.0)
_DRAW_SPREAD = Real(
    "a positive finite number (one value)", low=0.0, open_low=True, finite=True, array=False,
    example=1.0,
)  # fmt: skip


class StudyError(RuntimeError):
    """A study could not finish: a chunk failed (its worker died too often, or it raised)."""


@dataclass(frozen=True)
class Normal:
    """A normal draw ``mean + std * N(0, 1)``: added to the nominal value, or with
    ``relative=True`` a relative change (the value is ``nominal * (1 + draw)``)."""

    std: float
    mean: float = 0.0
    relative: bool = False

    def __post_init__(self) -> None:
        _DRAW_SPREAD.number(self.std, "std")
        _DRAW_NUMBER.number(self.mean, "mean")

    def draw(self, rng: np.random.Generator, count: int) -> np.ndarray:
        return self.mean + self.std * rng.standard_normal(count)


@dataclass(frozen=True)
class Uniform:
    """A uniform draw in ``[low, high)``: added to the nominal value, or with
    ``relative=True`` a relative change (the value is ``nominal * (1 + draw)``)."""

    low: float
    high: float
    relative: bool = False

    def __post_init__(self) -> None:
        _DRAW_NUMBER.number(self.low, "low")
        _DRAW_NUMBER.number(self.high, "high")
        if not self.high > self.low:
            raise ValueError(f"Uniform: high must be above low = {self.low!r}, got {self.high!r}")

    def draw(self, rng: np.random.Generator, count: int) -> np.ndarray:
        return rng.uniform(self.low, self.high, count)


# --- the model with its inputs held constant ------------------------------------------------------


@dataclass(frozen=True, eq=False)
class _HeldInputs:
    """A model whose inputs are held at constant values: they become its last parameters, so
    the whole right-hand side runs in the compiled (vectorised) batch loop with no inputs
    function to call."""

    model: Any
    _compiled: dict = field(default_factory=dict, repr=False)

    @property
    def name(self) -> str:
        return f"{self.model.name}, inputs held"

    @property
    def states(self) -> tuple:
        return self.model.states

    @property
    def inputs(self) -> tuple:
        return ()

    @property
    def parameters(self) -> tuple:
        return (*self.model.parameters, *self.model.inputs)

    @property
    def state_names(self) -> tuple[str, ...]:
        return self.model.state_names

    @cached_property
    def parameter_names(self) -> tuple[str, ...]:
        return tuple(str(symbol) for symbol in self.parameters)

    def compile(self) -> CompiledModel:
        if "model" not in self._compiled:
            arguments = (*self.states, *self.parameters)
            expressions = tuple(self.model.rhs)
            scalar = lambdify(arguments, expressions, "math", cse=True)
            batched = lambdify(arguments, expressions, "numpy", cse=True)
            self._compiled["model"] = CompiledModel(self, scalar, batched)
        return self._compiled["model"]


def _held(model: Any) -> _HeldInputs:
    """One held-inputs view per model structure (its compiled loop is reused)."""
    cache = model._compiled  # shared by every model of the same structure
    if "montecarlo_held" not in cache:
        cache["montecarlo_held"] = _HeldInputs(model)
    return cache["montecarlo_held"]


def _recipe(model: Any) -> tuple:
    """How a worker rebuilds the model from its process's caches (models hold compiled
    functions, which do not travel)."""
    from mecvoo.dynamics import RigidBodyModel
    from mecvoo.flight_model import AircraftModel

    if isinstance(model, AircraftModel):
        return ("aircraft", model.aircraft, model.atmosphere, model.gravity)
    if isinstance(model, RigidBodyModel):
        earth = "wgs84" if "rotating" in model.name else "flat"
        return ("rigid_body", model.attitude, earth)
    raise TypeError(
        f"model must be a rigid_body() or flight_model(aircraft) model, got {type(model).__name__}"
    )


def _rebuild(recipe: tuple) -> Any:
    if recipe[0] == "aircraft":
        from mecvoo.flight_model import flight_model

        return flight_model(recipe[1], atmosphere=recipe[2], gravity=recipe[3])
    from mecvoo.dynamics import rigid_body

    return rigid_body(recipe[1], recipe[2])


# --- reductions -----------------------------------------------------------------------------------


@dataclass
class _Partial:
    """The reductions of consecutive flights ``start .. stop``: final values, and count, mean
    and sum of squared deviations (Chan, Golub & LeVeque's pairwise form), min and max of
    the histories at each sample."""

    start: int
    stop: int
    final: dict
    mean: dict
    m2: dict
    low: dict
    high: dict

    @property
    def count(self) -> int:
        return self.stop - self.start

    def merge(self, other: _Partial) -> _Partial:
        """Self then ``other`` (the next flights): T. F. Chan, G. H. Golub and R. J. LeVeque,
        "Algorithms for computing the sample variance", The American Statistician 37 (1983),
        eq. 2.1: ``M2 = M2_a + M2_b + delta^2 n_a n_b / n``."""
        if other.start != self.stop:
            raise StudyError(f"flights {self.stop} .. {other.start - 1} are missing")
        n_a, n_b = self.count, other.count
        n = n_a + n_b
        mean, m2 = {}, {}
        for name in self.mean:
            delta = other.mean[name] - self.mean[name]
            mean[name] = self.mean[name] + delta * (n_b / n)
            m2[name] = self.m2[name] + other.m2[name] + delta * delta * (n_a * n_b / n)
        return _Partial(
            self.start,
            other.stop,
            {k: np.concatenate([self.final[k], other.final[k]]) for k in self.final},
            mean,
            m2,
            {k: np.minimum(self.low[k], other.low[k]) for k in self.low},
            {k: np.maximum(self.high[k], other.high[k]) for k in self.high},
        )


@dataclass(frozen=True)
class MonteCarloResult:
    """What a study keeps: per output, the final value of every flight and the statistics
    of its time history over the flights.

    Attributes
    ----------
    flights : number of flights
    t : sample times [s], shape (n_samples,)
    final : dict name -> array (flights,), each flight's final value (SI units)
    mean, std, min, max : dict name -> array (n_samples,), over the flights at each sample
        (``std`` is the population standard deviation, ``ddof = 0``)
    """

    flights: int
    t: np.ndarray
    final: dict
    mean: dict
    std: dict
    min: dict
    max: dict

    def percentile(self, name: str, q: Any) -> Any:
        """Percentile(s) ``q`` (0 to 100) of the final value of ``name`` (numpy's linear
        interpolation)."""
        if name not in self.final:
            raise KeyError(f"no output {name!r}; the outputs are {', '.join(self.final)}")
        return np.percentile(self.final[name], q)

    def summary(self) -> str:
        """A table of the final values: mean, standard deviation, 1st, 50th, 99th
        percentiles, minimum and maximum."""
        header = f"{'output':<10}{'mean':>14}{'std':>12}{'p1':>14}{'p50':>14}{'p99':>14}"
        lines = [f"{self.flights} flights, t = {self.t[-1]:g} s", header]
        for name, values in self.final.items():
            p1, p50, p99 = np.percentile(values, [1, 50, 99])
            lines.append(f"{name:<10}{values.mean():>14.6g}{values.std():>12.4g}"
                         f"{p1:>14.6g}{p50:>14.6g}{p99:>14.6g}")  # fmt: skip
        return "\n".join(lines)


# --- the study ------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class MonteCarlo:
    """A dispersion study: one starting point, dispersed quantities, the outputs to keep.

    Parameters
    ----------
    model : RigidBodyModel or AircraftModel
    state : array (n_states,)
        The nominal initial state.
    t_final : float
        Duration [s] of every flight (from t0 = 0).
    parameters : array (n_parameters,) or dict, optional
        Nominal parameters, in the model's order or by name as for
        :func:`~mecvoo.dynamics.simulate` (default: the model's ``default_parameters``).
    inputs : array (n_inputs,), optional
        The model's inputs (controls of an aircraft, force and moment of a rigid body), held
        constant through each flight at their nominal or dispersed values (default zero).
    dispersions : mapping name -> Normal or Uniform
        By the name of a parameter, a state, an input, or ``wind_n``/``wind_e`` [m/s]. The
        order of the mapping is part of the study (the draws are taken in that order).
    wind : (wind_n, wind_e) [m/s]
        The nominal constant wind in NED (see the module docstring).
    outputs : names of states to keep, or one name (default: all)
    dt : RK4 step [s]
    output_every : keep every k-th step of the histories' statistics
    seed : int
        Seed of the draws (numpy's ``SeedSequence``).
    engine : "auto", "numba" or "numpy", as :func:`mecvoo.dynamics.simulate`

    Raises
    ------
    TypeError, ValueError
        When the study is made, for any setting of the wrong kind, shape or range (a
        duration that is not positive, steps that do not divide it, a name that the model
        does not have), naming the setting and the value.
    """

    model: Any
    state: Any
    t_final: float
    parameters: Any = None
    inputs: Any = None
    dispersions: Mapping = field(default_factory=dict)
    wind: Sequence = (0.0, 0.0)
    outputs: Sequence | None = None
    dt: float = 0.01
    output_every: int = 1
    seed: int = 0
    engine: str = "auto"

    def __post_init__(self) -> None:
        model = self.model
        set_ = object.__setattr__
        set_(self, "_recipe", _recipe(model))
        names = model.state_names
        state = finite_array(self.state, "state", f"one value per state ({', '.join(names)})",
                             (len(names),))  # fmt: skip
        parameters = _parameter_array(self.parameters, model.parameter_names,
                                      getattr(model, "default_parameters", None))  # fmt: skip
        parameters = finite_array(parameters, "parameters", "one value per parameter "
                                  f"({', '.join(model.parameter_names)})",
                                  (len(model.parameters),))  # fmt: skip
        input_names = tuple(str(s) for s in model.inputs)
        inputs = np.zeros(len(input_names)) if self.inputs is None else self.inputs
        inputs = finite_array(inputs, "inputs", f"one value per input ({', '.join(input_names)})",
                              (len(input_names),))  # fmt: skip
        wind = finite_array(self.wind, "wind", "(wind_n, wind_e) in m/s", (2,))
        known = (*names, *model.parameter_names, *input_names, *WIND)
        for name, distribution in self.dispersions.items():
            if name not in known:
                raise ValueError(f"dispersions: no state, parameter, input or wind named "
                                 f"{name!r}; the names are {', '.join(known)}")  # fmt: skip
            if not isinstance(distribution, (Normal, Uniform)):
                raise TypeError(f"dispersions[{name!r}] must be a Normal or a Uniform, got "
                                f"{distribution!r}")  # fmt: skip
        outputs = self.outputs
        outputs = tuple(names if outputs is None else (outputs,) if isinstance(outputs, str)
                        else outputs)  # fmt: skip
        for name in outputs:
            if name not in names:
                raise ValueError(f"outputs: no state named {name!r}; the states are "
                                 f"{', '.join(names)}")  # fmt: skip
        if "theta" not in names:
            if wind.any() or any(name in WIND for name in self.dispersions):
                raise ValueError("a wind needs a flat-Earth model with Euler angles")
        t_final = DURATION.number(self.t_final, "t_final")
        dt = STEP.number(self.dt, "dt")
        steps = _step_count(0.0, t_final, dt)
        output_every, _ = STEPS.normalise(self.output_every, "output_every")
        if steps % output_every:
            raise ValueError(f"output_every must be a positive whole divisor of the {steps} "
                             f"steps, got {output_every}")  # fmt: skip
        normalised = {
            "state": state.copy(),  # copies: the caller's arrays may change afterwards
            "parameters": parameters.copy(),
            "inputs": inputs.copy(),
            "wind": wind.copy(),
            "outputs": outputs,
            "dispersions": dict(self.dispersions),
            "t_final": t_final,
            "dt": dt,
            "output_every": output_every,
            "engine": ENGINE.normalise(self.engine, "engine")[0],
            "seed": SEED.normalise(self.seed, "seed")[0],
        }
        for field_name, value in normalised.items():
            set_(self, field_name, value)

    @classmethod
    def from_trim(cls, trim: Any, t_final: float, **options: Any) -> MonteCarlo:
        """A study starting from a :class:`~mecvoo.trim.TrimResult` (its model, state,
        parameters and controls)."""
        return cls(trim.model, trim.state, t_final, parameters=trim.parameters,
                   inputs=trim.controls, **options)  # fmt: skip

    def __getstate__(self) -> dict:  # the model travels as its recipe
        state = dict(self.__dict__)
        state["model"] = None
        return state

    def __setstate__(self, state: dict) -> None:
        state["model"] = _rebuild(state["_recipe"])
        self.__dict__.update(state)

    @property
    def times(self) -> np.ndarray:
        steps = round(self.t_final / self.dt)
        return self.dt * self.output_every * np.arange(steps // self.output_every + 1)

    def draws(self, start: int, stop: int) -> dict[str, np.ndarray]:
        """The dispersed draws of flights ``start .. stop - 1``, by name: the same for a
        flight whatever chunk it is in (stream ``k // STREAM``, seeded by ``(seed, k //
        STREAM)``)."""
        first, last = start // STREAM, (stop - 1) // STREAM
        pieces: dict[str, list] = {name: [] for name in self.dispersions}
        for stream in range(first, last + 1):
            rng = np.random.default_rng(np.random.SeedSequence([int(self.seed), stream]))
            for name, distribution in self.dispersions.items():
                pieces[name].append(distribution.draw(rng, STREAM))
        offset = start - first * STREAM
        return {
            name: np.concatenate(values)[offset : offset + stop - start]
            for name, values in pieces.items()
        }

    def flights(self, start: int, stop: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Initial states (n_states, n), held-input parameters (n_parameters + n_inputs, n)
        and winds (2, n) of flights ``start .. stop - 1``."""
        count = stop - start
        states = np.repeat(self.state[:, None], count, axis=1)
        params = np.repeat(np.concatenate([self.parameters, self.inputs])[:, None], count, 1)
        wind = np.repeat(self.wind[:, None], count, axis=1)
        rows = {name: (states, i) for i, name in enumerate(self.model.state_names)}
        all_parameters = (*self.model.parameter_names, *(str(s) for s in self.model.inputs))
        rows |= {name: (params, i) for i, name in enumerate(all_parameters)}
        rows |= {name: (wind, i) for i, name in enumerate(WIND)}
        for name, values in self.draws(start, stop).items():
            array, row = rows[name]
            if self.dispersions[name].relative:
                array[row] = array[row] * (1.0 + values)
            else:
                array[row] = array[row] + values
        if "theta" in self.model.state_names:  # relative to the air mass (module docstring)
            names = self.model.state_names
            psi, theta, phi = (states[names.index(a)] for a in ("psi", "theta", "phi"))
            air = dcm_from_euler(np.stack([psi, theta, phi]), "zyx")  # (3, 3, n)
            ned = np.stack([wind[0], wind[1], np.zeros(count)])
            body_wind = np.einsum("ijn,jn->in", air, ned)
            for i, velocity in enumerate(("u", "v", "w")):
                states[names.index(velocity)] -= body_wind[i]
        return states, params, wind

    def chunk(self, start: int, stop: int) -> _Partial:
        """Fly flights ``start .. stop - 1`` and reduce them (what a worker runs)."""
        states, params, wind = self.flights(start, stop)
        run = simulate(_held(self.model), states, self.t_final, params, None, dt=self.dt,
                       engine=self.engine, output_every=self.output_every)  # fmt: skip
        names = self.model.state_names
        final, mean, m2, low, high = {}, {}, {}, {}, {}
        for name in self.outputs:
            history = run.states[names.index(name)]  # (n_samples, n)
            for axis, ground in (("x_n", 0), ("y_n", 1)):
                if name == axis:
                    history = history + run.t[:, None] * wind[ground][None, :]
            final[name] = history[-1].copy()
            mean[name] = history.mean(axis=1)
            m2[name] = ((history - mean[name][:, None]) ** 2).sum(axis=1)
            low[name], high[name] = history.min(axis=1), history.max(axis=1)
        return _Partial(start, stop, final, mean, m2, low, high)

    @accepts(
        self=ANY,
        flights=FLIGHTS,
        chunk_size=FLIGHTS,
        client=ANY,
        symbolic="is numeric (flights are flown): give whole numbers",
    )
    def run(self, flights: int, chunk_size: int = CHUNK, client: Any = None) -> MonteCarloResult:
        """Fly ``flights`` flights in chunks of ``chunk_size``, here or on a dask cluster.

        Parameters
        ----------
        flights : int
            Number of flights (flight k has the draws of index k).
        chunk_size : int
            Flights per chunk (per task on a cluster).
        client : distributed.Client, str or None
            A ``dask.distributed`` client, or the address of a scheduler
            (``"tcp://host:8786"``); None runs the chunks here, one after the other.

        Returns
        -------
        MonteCarloResult

        Raises
        ------
        StudyError
            When a chunk fails: its exception, or its worker died more often than the
            scheduler allows (``distributed.scheduler.allowed-failures``); the study never
            returns fewer flights than asked for.
        """
        bounds = [(a, min(a + chunk_size, flights)) for a in range(0, flights, chunk_size)]
        if client is None:
            partials = [self.chunk(a, b) for a, b in bounds]
        else:
            partials = _distributed(self, bounds, client)
        total = partials[0]
        for partial in partials[1:]:
            total = total.merge(partial)
        if total.count != flights:  # pragma: no cover - merge() already refuses gaps
            raise StudyError(f"the study has {total.count} of {flights} flights")
        std = {name: np.sqrt(total.m2[name] / flights) for name in self.outputs}
        return MonteCarloResult(flights, self.times, total.final, total.mean, std,
                                total.low, total.high)  # fmt: skip


def _distributed(study: MonteCarlo, bounds: list, client: Any) -> list[_Partial]:
    """Run the chunks on a dask cluster; gather their reductions in chunk order."""
    try:
        import distributed
    except ImportError as error:  # pragma: no cover - exercised where distributed is absent
        raise ImportError("client= needs dask.distributed: pip install 'mecvoo[distributed]'") \
            from error  # fmt: skip
    own = isinstance(client, str)
    if own:
        client = distributed.Client(client)
    elif not isinstance(client, distributed.Client):
        raise TypeError(f"client must be a distributed.Client or a scheduler address, got "
                        f"{client!r}")  # fmt: skip
    try:
        # the study travels with each task (a few kB): a worker that dies loses nothing
        token = uuid.uuid4().hex  # a new key per run: never an earlier run's result
        futures = [
            client.submit(_chunk, study, a, b, key=f"mecvoo-montecarlo-{token}-{a}", pure=False)
            for a, b in bounds
        ]
        partials: list[_Partial | None] = [None] * len(bounds)
        for future, partial in distributed.as_completed(futures, with_results=True,
                                                        raise_errors=False):  # fmt: skip
            k = futures.index(future)
            if future.status != "finished":
                a, b = bounds[k]
                error = future.exception()
                for other in futures:
                    other.cancel()
                raise StudyError(
                    f"chunk {k} (flights {a} .. {b - 1}) failed: {type(error).__name__}: {error}"
                ) from error
            partials[k] = partial
        return partials
    finally:
        if own:
            client.close()


def _chunk(study: MonteCarlo, start: int, stop: int) -> _Partial:
    """A chunk as a task on a cluster's worker: the compiled loop on the task's own thread,
    since the workers' processes and threads are the parallelism (a thread team per task
    would put cores x cores threads on each machine); the result is the same bit for bit."""
    with one_thread():
        return study.chunk(start, stop)
