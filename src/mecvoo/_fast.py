"""The optional numba engine (``pip install "mecvoo[fast]"``): the whole RK4 loop compiled.

One body runs in a serial loop with the model's generated right-hand side (plain ``math`` code
from sympy's ``lambdify``) written into it once per RK4 stage, its values of the parameters
alone computed once before the time loop. A batch runs in blocks of ``BLOCK`` bodies, the
blocks in parallel (``numba.prange``): each block keeps its states, parameters, inputs, RK4
stages and the right-hand side's intermediate values as structure-of-arrays rows of one
workspace, and evaluates every statement of the right-hand side for the whole block in an inner
loop over the bodies that LLVM vectorises (4 bodies per AVX2 instruction). The transcendental
functions of those loops (``sin cos tan asin acos atan atan2 exp log pow`` ...) are glibc's
vector math library (libmvec), called through LLVM's vector-function ABI where it is available
(Linux on x86-64 with AVX2 or SSE4); elsewhere they are the scalar ``math`` functions and only
the arithmetic is vectorised. On a processor with FMA, the sine and cosine of a state that only
they read (the Euler angles psi, theta, phi of the rigid body) come together from one reduction,
:func:`mecvoo._fast_math.sincos`, written into the loop (for the benchmark's aircraft 5 % more
body-steps per second than two libmvec calls each); a block with such an angle beyond 2^20 rad,
infinite or NaN is evaluated again with that angle replaced by ``atan2(sin x, cos x)`` of
libm. Everything here has a pure numpy twin in :mod:`mecvoo.dynamics`, which is used when
numba is absent.

A jitted force function ``inputs(t, state, parameters)`` of straight-line code (assignments of
arithmetic, numbers and ``numpy``/``math`` functions of the time, ``state[i]`` and
``parameters[i]``, then ``return np.array([...])``) is translated into statements of the same
program (:func:`_force_program`), so a batch evaluates it vectorised with the equations and
one body allocates no array of inputs per stage; any other function is called as it is, body
by body. Parameters that are exponents (``(rho/rho_e)**n_rho``) and are 0 or 1 for every body
of a run are written as ``1`` and ``x`` (the jet's thrust law has no ``pow`` left).

Results: with the scalar functions the block loop performs, for every body, the same
operations in the same order as the one-body loop, so the two agree bit for bit (and the
translations above change no result: the same operations, ``pow(x, 0) = 1`` and
``pow(x, 1) = x`` exactly); libmvec's functions are accurate to 4 ulp (glibc manual, "Errors
in Math Functions") and sincos to 0.74 ulp (measured against mpmath), so with them a batch
agrees with single runs to round-off. Either way a body's result depends only on its own
initial state and parameters, not on its place in the batch, the batch size or the number of
threads (the last block is padded with copies of its last body, so that every body
is computed in the vector lanes).

A batched loop without an inputs function (``inputs=None``, as in :mod:`mecvoo.montecarlo`)
is written as a module to ``MECVOO_CACHE_DIR`` (default ``~/.cache/mecvoo``), named by the
hash of its source, and compiled with numba's ``cache=True``: a new process (a dask worker)
loads its machine code in about a second instead of compiling it again.
"""

from __future__ import annotations

import ast
import ctypes
import ctypes.util
import hashlib
import importlib.util
import inspect
import math
import os
import platform
import sys
import textwrap
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from functools import cache, lru_cache
from pathlib import Path
from typing import Any

import numpy as np

try:
    import numba
except ImportError:  # pragma: no cover - exercised where numba is not installed
    numba = None

__all__ = ["BLOCK", "available", "one_thread", "rk4", "use_numba", "vector_math"]

#: Bodies per block of the batched loop: a multiple of the vector width (8 doubles = two
#: AVX2 registers per operation), small enough for the workspace to stay in the L1/L2 cache.
BLOCK = 64

#: The math functions with a vector variant in glibc's libmvec (name: number of arguments).
_VECTOR_FUNCTIONS = {
    "sin": 1, "cos": 1, "tan": 1, "asin": 1, "acos": 1, "atan": 1, "sinh": 1, "cosh": 1,
    "tanh": 1, "asinh": 1, "acosh": 1, "atanh": 1, "exp": 1, "expm1": 1, "log": 1,
    "log10": 1, "log1p": 1, "log2": 1, "atan2": 2, "hypot": 2, "pow": 2,
}  # fmt: skip


def available() -> bool:
    """Whether numba can be imported."""
    return numba is not None


@contextmanager
def one_thread() -> Iterator[None]:
    """numba's parallel loops on the calling thread alone, inside the block (numba's thread
    count is a setting of each thread); nothing to set without numba."""
    if numba is None:
        yield
        return
    threads = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        yield
    finally:
        numba.set_num_threads(threads)


def is_jitted(function: Any) -> bool:
    """Whether ``function`` is a numba-compiled (``njit``) function, or carries one as its
    ``kernel`` (the control schedules of :func:`mecvoo.controls.control_inputs`)."""
    if numba is None:
        return False
    function = getattr(function, "kernel", function)
    return isinstance(function, numba.core.registry.CPUDispatcher)


def use_numba(engine: str, inputs: Any) -> bool:
    """Decide the engine for :func:`mecvoo.dynamics.simulate`."""
    if engine == "numpy":
        return False
    if engine == "numba":
        if numba is None:
            raise ImportError("engine='numba' needs numba: pip install 'mecvoo[fast]'")
        if inputs is not None and not is_jitted(inputs):
            raise TypeError(
                "with engine='numba', inputs must be None or a numba.njit function "
                "inputs(t, state, parameters) -> the array of the model's inputs"
            )
        return True
    if engine == "auto":
        return numba is not None and (inputs is None or is_jitted(inputs))
    raise ValueError(f"engine must be 'auto', 'numpy' or 'numba', got {engine!r}")


# --- one body ----------------------------------------------------------------------------------


@lru_cache(maxsize=32)
def _loop(compiled, inputs, exponents: tuple = (), forces=None):  # inputs(t, x, p, data)
    """Generate and compile the RK4 loop of one body for one model and one force function.

    The right-hand side is written into the loop as straight-line code, once per RK4 stage
    (no call, no tuple of results, the stages in buffers allocated once), and its values that
    depend on the parameters alone (``1/m``, the inverse inertia, ``cos(alpha_F)`` ...) are
    computed once before the time loop. Every value is computed by the same operations in the
    same order as in the batched loop, so that the two agree bit for bit.
    """
    source, names = _single_program(compiled, inputs is not None, exponents, forces)
    if inputs is None:  # on disk, as the batch loop: a new process loads the machine code
        cached = _cached_loop(source, names, {}, {"run": ""})
        if cached is not None:
            return cached
    namespace = {"np": np, "inputs": inputs, **names}
    exec(compile(source, f"<mecvoo rk4 loop for {compiled.model.name}>", "exec"), namespace)
    return numba.njit(error_model="numpy")(namespace["run"])


def _single_program(compiled, with_inputs: bool, exponents: tuple = (),
                    forces=None) -> tuple[str, dict]:  # fmt: skip
    """The source of the one-body loop ``run(x0, params, data, t0, dt, steps, every,
    history)`` and the names it refers to (see :func:`_loop`)."""
    program = _program(compiled, False, exponents, forces)
    n = compiled.n_states
    n_inputs = len(compiled.model.inputs)
    code = program.code
    parameters = program.arguments[n + n_inputs :]
    used = set().union(*(program.used(value) for _, value in program.statements),
                       *(program.used(value) for value in program.outputs))  # fmt: skip
    lines = ["def run(x0, params, data, t0, dt, steps, every, history):",
             "    s = x0[:, 0].copy()", "    p = params[:, 0].copy()"]  # fmt: skip
    lines += [f"    v_{name} = p[{i}]" for i, name in enumerate(parameters) if name in used]
    lines += [f"    v_{name} = {code(value)}" for name, value in program.setup]
    lines += [f"    stage = np.empty({n})", f"    stages = np.empty((4, {n}))"]
    lines += ["    history[:, 0, 0] = s", "    for k in range(steps):", "        t = t0 + k * dt"]
    lines += [f"        for i in range({n}):", "            stage[i] = s[i]"]
    # one copy of the right-hand side for the four stages (four copies compile twice as long)
    lines += ["        for j in range(4):",
              "            time = t if j == 0 else t + dt if j == 3 else t + 0.5 * dt"]  # fmt: skip
    body = []
    if with_inputs:
        body.append("value = inputs(time, stage, p, data)")
    if "t" in used:
        body.append("v_t = time")
    for i, name in enumerate(program.arguments[n : n + n_inputs]):
        if name in used and name not in program.computed:
            body.append(f"v_{name} = value[{i}]" if with_inputs else f"v_{name} = 0.0")
    body += [f"v_{name} = stage[{i}]" for i, name in enumerate(program.arguments[:n])
             if name in used]  # fmt: skip
    body += [f"v_{name} = {code(value)}" for name, value in program.varying]
    body += [f"stages[j, {i}] = {code(value)}" for i, value in enumerate(program.outputs)]
    lines += ["            " + line for line in body]
    lines += ["            if j < 3:",
              "                step = dt if j == 2 else 0.5 * dt",
              f"                for i in range({n}):",
              "                    stage[i] = s[i] + step * stages[j, i]"]  # fmt: skip
    lines += [f"        for i in range({n}):",
              "            s[i] = s[i] + (dt / 6.0) * (stages[0, i] + 2.0 * (stages[1, i]"
              " + stages[2, i]) + stages[3, i])"]  # fmt: skip
    lines += ["        if (k + 1) % every == 0:", "            history[:, (k + 1) // every, 0] = s"]
    return "\n".join(lines) + "\n", program.names


def _with_data(inputs, count: int):
    """The loop calls ``inputs(t, state, parameters, data)``: schedules compiled once per
    structure read their numbers from ``data`` (so a new trim point compiles nothing); a
    user's ``inputs(t, state, parameters)`` is wrapped."""
    kernel = getattr(inputs, "kernel", None)
    if kernel is not None:
        return kernel
    return _wrapped(inputs, count)


@lru_cache(maxsize=32)
def _wrapped(inputs, count: int):
    if inputs is None:

        @numba.njit
        def no_inputs(t, state, parameters, data):
            return np.zeros(count)

        return no_inputs

    @numba.njit
    def user_inputs(t, state, parameters, data):
        return inputs(t, state, parameters)

    return user_inputs


# --- vector math: glibc's libmvec through LLVM's vector-function ABI ----------------------------


@lru_cache(maxsize=1)
def _libmvec() -> tuple[str, int] | None:
    """``(isa letter, lanes)`` of the libmvec variants this process can call -- ``("d", 4)``
    for AVX2, ``("b", 2)`` for SSE4 -- or None (no glibc libmvec, or another processor)."""
    if numba is None or platform.machine().lower() not in ("x86_64", "amd64"):
        return None
    import llvmlite.binding as llvm

    features = llvm.get_host_cpu_features()
    isa = ("d", 4) if features.get("avx2") else ("b", 2) if features.get("sse4.1") else None
    try:
        library = ctypes.CDLL("libmvec.so.1")
        libm = ctypes.CDLL(ctypes.util.find_library("m") or "libm.so.6")
    except OSError:
        return None
    if isa is None:
        return None
    letter, lanes = isa
    for name, arity in _VECTOR_FUNCTIONS.items():
        vector = f"_ZGV{letter}N{lanes}{'v' * arity}_{name}"
        if not hasattr(library, vector) or not hasattr(libm, name):
            return None  # an older glibc (atan2, asin ... came in 2.35): all or nothing
        llvm.add_symbol(vector, ctypes.cast(getattr(library, vector), ctypes.c_void_p).value)
        llvm.add_symbol(f"mecvoo_vm_{name}", ctypes.cast(getattr(libm, name),
                                                         ctypes.c_void_p).value)  # fmt: skip
    return isa


def vector_math() -> bool:
    """Whether the batched loop calls libmvec's vector functions (see the module docstring)."""
    return _libmvec() is not None


@cache
def _vector_intrinsic(name: str):
    """A numba intrinsic calling libm's scalar ``name`` under a private symbol that carries
    the ``vector-function-abi-variant`` attribute naming libmvec's variant, so LLVM's loop
    vectoriser calls the variant on vector lanes (and libm's function on the others)."""
    from llvmlite import ir
    from numba import types
    from numba.core import cgutils
    from numba.extending import intrinsic

    letter, lanes = _libmvec()
    arity = _VECTOR_FUNCTIONS[name]
    scalar_name, vector_name = f"mecvoo_vm_{name}", f"_ZGV{letter}N{lanes}{'v' * arity}_{name}"
    variant_name = f"_ZGV_LLVM_N{lanes}{'v' * arity}_{scalar_name}({vector_name})"
    mapping = f'"vector-function-abi-variant"="{variant_name}"'

    class Attributes(ir.values.FunctionAttributes):
        def _to_list(self, ret_type):
            return [*super()._to_list(ret_type), mapping]

    def codegen(context, builder, signature, args):
        module, double = builder.module, ir.DoubleType()
        vector = ir.VectorType(double, lanes)
        variant = cgutils.get_or_insert_function(
            module, ir.FunctionType(vector, [vector] * arity), vector_name
        )
        keep = f"mecvoo_keep_{vector_name}"  # the vectoriser needs the variant declared
        if keep not in module.globals:
            alive = ir.GlobalVariable(module, variant.type, keep)
            alive.linkage = "weak"
            alive.initializer = variant
        function = module.globals.get(scalar_name)
        if function is None:
            function = ir.Function(module, ir.FunctionType(double, [double] * arity), scalar_name)
            function.attributes = Attributes(("nounwind", "readnone"))
        return builder.call(function, args)

    if arity == 1:

        def typer(typingctx, x):
            return types.float64(types.float64), codegen
    else:

        def typer(typingctx, x, y):
            return types.float64(types.float64, types.float64), codegen

    typer.__name__ = f"vector_{name}"
    return intrinsic(typer)


# --- the batched loop: the right-hand side over a block ------------------------------------------


class _Rename(ast.NodeTransformer):
    """Prefix every variable of the lambdified function (``w``, ``p``, ``k`` ... are state and
    parameter names) and, with vector math, route calls and ``**`` through the intrinsics.

    ``exponents`` maps parameters to the value 0.0 or 1.0 every body of the run has: a power
    ``x ** n`` by such a parameter is written ``1.0`` or ``x`` (the C library's ``pow(x, 0)``
    is 1 and ``pow(x, 1)`` is ``x`` exactly, NaN included: the same results, without the call).
    """

    def __init__(self, functions: set[str], vector: bool, exponents: dict | None = None) -> None:
        self.functions, self.vector = functions, vector
        self.exponents = exponents or {}

    def visit_Name(self, node: ast.Name) -> ast.AST:
        if node.id in self.functions:
            name = f"vm_{node.id}" if self.vector and node.id in _VECTOR_FUNCTIONS else node.id
            return ast.copy_location(ast.Name(name, node.ctx), node)
        return ast.copy_location(ast.Name(f"v_{node.id}", node.ctx), node)

    def visit_BinOp(self, node: ast.BinOp) -> ast.AST:
        if isinstance(node.op, ast.Pow) and isinstance(node.right, ast.Name):
            value = self.exponents.get(node.right.id)
            if value == 0.0:
                return ast.copy_location(ast.Constant(1.0), node)
            if value == 1.0:
                return self.visit(node.left)
        self.generic_visit(node)
        if self.vector and isinstance(node.op, ast.Pow) and not _integer(node.right):
            call = ast.Call(ast.Name("vm_pow", ast.Load()), [node.left, node.right], [])
            return ast.copy_location(call, node)
        return node


def _integer(node: ast.AST) -> bool:
    """An integer literal exponent (numba multiplies it out; never ``pow``)."""
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        node = node.operand
    return isinstance(node, ast.Constant) and isinstance(node.value, int)


def _calls(node: ast.AST) -> bool:
    """Whether an expression calls a function (or ``pow``): such a branch is not speculated."""
    return any(
        isinstance(n, ast.Call) or (isinstance(n, ast.BinOp) and isinstance(n.op, ast.Pow)
                                    and not _integer(n.right))
        for n in ast.walk(node)
    )  # fmt: skip


def _branches(node: ast.AST) -> list[tuple[ast.AST | None, ast.AST]] | None:
    """A top-level chain ``a if c1 else b if c2 else d`` as [(c1, a), (c2, b), (None, d)],
    when some branch calls a function (otherwise it vectorises as a select), else None."""
    if not isinstance(node, ast.IfExp):
        return None
    chain = []
    while isinstance(node, ast.IfExp):
        chain.append((node.test, node.body))
        node = node.orelse
    chain.append((None, node))
    return chain if any(_calls(value) for _, value in chain) else None


def _boolean(node: ast.AST) -> bool:
    return isinstance(node, (ast.Compare, ast.BoolOp)) or (
        isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.Not)
    )


def _sincos_pairs(program: _Program, states: set[str]) -> dict[str, tuple[str, str]]:
    """``{x: (a, b)}`` for the varying statements ``a = sin(x)`` and ``b = cos(x)`` of a state
    ``x`` that no other statement reads (the rigid body's Euler angles), which the batched loop
    computes together (:func:`mecvoo._fast_math.sincos`)."""
    found: dict[str, dict[str, str]] = {}
    for name, value in program.varying:
        if (
            isinstance(value, ast.Call) and isinstance(value.func, ast.Name)
            and value.func.id in ("sin", "cos") and len(value.args) == 1
            and isinstance(value.args[0], ast.Name) and value.args[0].id in states
        ):  # fmt: skip
            found.setdefault(value.args[0].id, {}).setdefault(value.func.id, name)
    pairs = {x: (f["sin"], f["cos"]) for x, f in found.items() if len(f) == 2}
    fused = {name for pair in pairs.values() for name in pair}
    others = [value for name, value in program.statements if name not in fused]
    read = set().union(*(program.used(value) for value in [*others, *program.outputs]))
    return {x: pair for x, pair in pairs.items() if x not in read}


@lru_cache(maxsize=1)
def _fused_multiply_add() -> bool:
    """Whether this processor has FMA instructions (:func:`mecvoo._fast_math.sincos` is then
    faster than two libmvec calls; without them LLVM's ``fma`` is a call)."""
    import llvmlite.binding as llvm

    return bool(llvm.get_host_cpu_features().get("fma"))


class _Program:
    """The lambdified right-hand side of a model as statements: ``arguments`` (names of the
    states, inputs and parameters), ``statements`` ``[(name, expression)]`` -- split into
    ``setup`` (values of the parameters alone) and ``varying`` -- and the ``outputs``
    expressions; ``code(node)`` prints an expression with the variables renamed ``v_...``
    (and, with vector math, the calls routed through the libmvec intrinsics), ``names`` the
    functions the code calls."""

    def __init__(self, compiled, vector: bool, exponents: tuple = (), forces=None) -> None:
        function = compiled.scalar
        tree = ast.parse(inspect.getsource(function)).body[0]
        self.arguments = [a.arg for a in tree.args.args]
        #: the inputs computed by statements (a force function written into the program)
        self.computed: set[str] = set()
        if forces is not None:  # its statements, then the inputs, then the equations
            statements, values = forces
            inputs = self.arguments[compiled.n_states : compiled.n_states + len(values)]
            tree.body[:0] = [
                ast.parse(f"{name} = {value}").body[0]
                for name, value in (*statements, *zip(inputs, values, strict=True))
            ]
            self.computed = set(inputs)
        self.called = {n.func.id for n in ast.walk(tree) if isinstance(n, ast.Call)}
        self.rename = _Rename(self.called, vector, dict(exponents))
        parameters = self.arguments[compiled.n_states + len(compiled.model.inputs) :]
        #: the parameters that are exponents of a power (``(V/V_e)**n_V``), by position
        self.exponents = {
            node.right.id: parameters.index(node.right.id)
            for node in ast.walk(tree)
            if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow)
            and isinstance(node.right, ast.Name) and node.right.id in parameters
        }  # fmt: skip
        *assignments, result = tree.body
        if not isinstance(result, ast.Return) or not all(
            isinstance(a, ast.Assign) and len(a.targets) == 1
            and isinstance(a.targets[0], ast.Name)
            for a in assignments
        ):  # fmt: skip
            raise TypeError(f"unexpected lambdified right-hand side of {compiled.model.name}")
        value = result.value
        self.outputs = value.elts if isinstance(value, ast.Tuple) else [value]
        self.statements = [(a.targets[0].id, a.value) for a in assignments]
        fixed = set(self.arguments[compiled.n_states + len(compiled.model.inputs) :])
        self.setup, self.varying = [], []
        for name, expression in self.statements:
            if self.used(expression) <= fixed:
                fixed.add(name)
                self.setup.append((name, expression))
            else:
                self.varying.append((name, expression))
        globals_ = {**vars(math), **function.__globals__}
        self.names = {name: globals_[name] for name in self.called
                      if name not in _VECTOR_FUNCTIONS or not vector}  # fmt: skip
        if vector:
            self.names.update({f"vm_{name}": _vector_intrinsic(name) for name in _VECTOR_FUNCTIONS})

    def used(self, node: ast.AST) -> set[str]:
        """The variables an expression reads."""
        return {n.id for n in ast.walk(node) if isinstance(n, ast.Name) and n.id not in self.called}

    def code(self, node: ast.AST) -> str:
        return ast.unparse(self.rename.visit(ast.parse(ast.unparse(node), mode="eval").body))


@lru_cache(maxsize=32)
def _program(compiled, vector: bool, exponents: tuple = (), forces=None) -> _Program:
    return _Program(compiled, vector, exponents, forces)


#: numpy and math functions a force function may call, by the math module's name
_MATH_NAMES = {
    "sqrt": "sqrt", "sin": "sin", "cos": "cos", "tan": "tan", "arcsin": "asin",
    "arccos": "acos", "arctan": "atan", "arctan2": "atan2", "asin": "asin", "acos": "acos",
    "atan": "atan", "atan2": "atan2", "exp": "exp", "expm1": "expm1", "log": "log",
    "log1p": "log1p", "log10": "log10", "sinh": "sinh", "cosh": "cosh", "tanh": "tanh",
    "hypot": "hypot",
}  # fmt: skip


class _NotStraight(Exception):
    """A force function that is not straight-line arithmetic on its arguments."""


@lru_cache(maxsize=32)
def _force_program(inputs, compiled) -> tuple | None:
    """A jitted ``inputs(t, state, parameters)`` as statements of the model's program:
    ``((name, expression), ...)`` and the expressions of the inputs, in the names of the
    lambdified right-hand side (``state[3]`` is ``u``, ``parameters[0]`` is ``m``, numbers of
    the closure are written out, ``np.arctan2`` is ``atan2``), or None when the function is
    not straight-line code (assignments, then ``return np.array([...])`` or a tuple of the
    inputs) of numbers, arithmetic and the functions of ``_MATH_NAMES``.

    The loops then evaluate the forces with the equations, in the same operations: a batch
    vectorises them over its bodies, and one body allocates no array of inputs per stage.
    """
    function = getattr(inputs, "py_func", None)
    try:
        tree = ast.parse(textwrap.dedent(inspect.getsource(function))).body[0]
        free = inspect.getclosurevars(function)
    except (OSError, TypeError, SyntaxError, ValueError):
        return None
    scope = {**free.builtins, **free.globals, **free.nonlocals}
    n, n_inputs = compiled.n_states, len(compiled.model.inputs)
    arguments = [a.arg for a in ast.parse(inspect.getsource(compiled.scalar)).body[0].args.args]
    if (not isinstance(tree, ast.FunctionDef) or len(tree.args.args) != 3 or tree.args.vararg
            or tree.args.kwarg or tree.args.kwonlyargs or tree.args.defaults
            or "t" in arguments):  # fmt: skip
        return None
    time, state, parameters = (a.arg for a in tree.args.args)
    local: set[str] = set()

    def translate(node: ast.AST) -> str:
        return ast.unparse(_Straight(time, state, parameters, local, scope, arguments,
                                     n, n_inputs).visit(node))  # fmt: skip

    *body, result = tree.body
    statements = []
    try:
        for statement in body:
            if isinstance(statement, ast.Expr) and isinstance(statement.value, ast.Constant):
                continue  # a docstring
            if not isinstance(statement, ast.Assign) or len(statement.targets) != 1:
                raise _NotStraight
            target, value = statement.targets[0], statement.value
            if isinstance(target, ast.Name):
                pairs = [(target, value)]
            elif (isinstance(target, ast.Tuple) and isinstance(value, ast.Tuple)
                  and len(target.elts) == len(value.elts)
                  and all(isinstance(e, ast.Name) for e in target.elts)):  # fmt: skip
                pairs = list(zip(target.elts, value.elts, strict=True))
            else:
                raise _NotStraight
            values = [translate(v) for _, v in pairs]  # before the names are bound
            for (name, _), text in zip(pairs, values, strict=True):
                if name.id in local or name.id in (time, state, parameters):
                    raise _NotStraight  # the program assigns each name once
                local.add(name.id)
                statements.append((f"f_{name.id}", text))
        if not isinstance(result, ast.Return):
            raise _NotStraight
        value = result.value
        if (isinstance(value, ast.Call) and len(value.args) == 1 and not value.keywords
                and isinstance(value.func, ast.Attribute) and value.func.attr == "array"
                and isinstance(value.func.value, ast.Name)
                and scope.get(value.func.value.id) is np):  # fmt: skip
            value = value.args[0]
        if not isinstance(value, (ast.List, ast.Tuple)) or len(value.elts) != n_inputs:
            raise _NotStraight
        outputs = tuple(translate(element) for element in value.elts)
    except _NotStraight:
        return None
    return tuple(statements), outputs


class _Straight(ast.NodeTransformer):
    """Translate one expression of a force function (see :func:`_force_program`)."""

    def __init__(self, time, state, parameters, local, scope, arguments, n, n_inputs):
        self.time, self.state, self.parameters = time, state, parameters
        self.local, self.scope, self.arguments = local, scope, arguments
        self.n, self.n_inputs = n, n_inputs

    def generic_visit(self, node: ast.AST) -> ast.AST:
        allowed = (ast.BinOp, ast.UnaryOp, ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow,
                   ast.USub, ast.UAdd, ast.Load, ast.Constant)  # fmt: skip
        if not isinstance(node, allowed):
            raise _NotStraight
        if isinstance(node, ast.Constant) and (
            isinstance(node.value, bool) or not isinstance(node.value, (int, float))
        ):
            raise _NotStraight
        return super().generic_visit(node)

    def visit_Name(self, node: ast.Name) -> ast.AST:
        if node.id in self.local:
            return ast.Name(f"f_{node.id}", ast.Load())
        if node.id == self.time:
            return ast.Name("t", ast.Load())
        value = self.scope.get(node.id)
        if (
            node.id in (self.state, self.parameters)
            or isinstance(value, bool)
            or not isinstance(value, (int, float))
        ):
            raise _NotStraight
        if not math.isfinite(value):
            raise _NotStraight
        number = float(value) if isinstance(value, float) else int(value)
        if math.copysign(1.0, number) < 0:  # -c, so that (-c) ** 2 keeps its parentheses
            return ast.UnaryOp(ast.USub(), ast.Constant(-number))
        return ast.Constant(number)  # a number of the closure or the module, frozen as numba does

    def visit_Subscript(self, node: ast.Subscript) -> ast.AST:
        if not isinstance(node.value, ast.Name):
            raise _NotStraight
        # an index of integers, which may be numbers of the closure (``state[RATES + 1]``); no
        # power (an integer that could take long to compute; a division is a float, refused below)
        index = ast.fix_missing_locations(ast.Expression(self.visit(node.slice)))
        if any(isinstance(n, ast.Pow) for n in ast.walk(index)):
            raise _NotStraight
        index = eval(compile(index, "<index>", "eval"), {"__builtins__": {}})
        if type(index) is not int or index < 0:
            raise _NotStraight
        if node.value.id == self.state and index < self.n:
            return ast.Name(self.arguments[index], ast.Load())
        offset = self.n + self.n_inputs
        if node.value.id == self.parameters and offset + index < len(self.arguments):
            return ast.Name(self.arguments[offset + index], ast.Load())
        raise _NotStraight

    def visit_Call(self, node: ast.Call) -> ast.AST:
        function = node.func
        if isinstance(function, ast.Attribute) and isinstance(function.value, ast.Name):
            module, name = self.scope.get(function.value.id), function.attr
            known = module is np or module is math
        elif isinstance(function, ast.Name):
            name = function.id
            value = self.scope.get(name)
            known = value is not None and value in (getattr(np, name, None),
                                                    getattr(math, name, None))  # fmt: skip
        else:
            known = False
        if not known or name not in _MATH_NAMES or node.keywords:
            raise _NotStraight
        args = [self.visit(argument) for argument in node.args]
        return ast.Call(ast.Name(_MATH_NAMES[name], ast.Load()), args, [])


def _fixed_exponents(compiled, params: np.ndarray) -> tuple:
    """``((name, value), ...)`` for the exponent parameters (:class:`_Program`) that are 0.0
    or 1.0 for every body of ``params`` (n_parameters, bodies): the jet's thrust law
    ``(V/V_e)**0 (rho/rho_e)**1`` is then compiled without ``pow``."""
    fixed = []
    for name, row in sorted(_program(compiled, False).exponents.items()):
        values = params[row]
        first = float(values[0]) if values.size else None
        if first in (0.0, 1.0) and (values.size == 1 or (values == first).all()):
            fixed.append((name, first))
    return tuple(fixed)


@lru_cache(maxsize=32)
def _block_program(compiled, vector: bool, exponents: tuple = (),
                   forces=None) -> tuple[str, int, dict]:  # fmt: skip
    """The source of ``rhs_block(w)`` for one model, the number of workspace rows it needs for
    intermediate values, and the names it refers to.

    The lambdified right-hand side is a list of assignments ``x_k = expression`` and a tuple
    of results. Each maximal run of assignments becomes one loop over the block's bodies;
    values used by a later loop are kept in workspace rows. An assignment whose value is a
    piecewise chain with function calls in its branches (the ISA atmosphere's layers) is a
    loop of its own: when every body of the block is in the same branch, that branch alone
    runs as a vector loop; otherwise the chain runs body by body.
    """
    program = _program(compiled, vector, exponents, forces)
    arguments, statements, outputs = program.arguments, program.statements, program.outputs
    setup, varying, used, code = program.setup, program.varying, program.used, program.code
    names = program.names
    states = set(arguments[: compiled.n_states])
    pairs = _sincos_pairs(program, states) if vector and _fused_multiply_add() else {}
    partner = {sine: cosine for sine, cosine in pairs.values()}  # computed together
    segments: list[tuple[str, list]] = [("plain", setup)]
    if pairs:  # each pair where the first of its two statements was
        from mecvoo import _fast_math

        angle_of = {name: x for x, pair in pairs.items() for name in pair}
        varying, placed = [], set()
        for name, value in program.varying:
            x = angle_of.get(name)
            if x is None:
                varying.append((name, value))
            elif x not in placed:
                placed.add(x)
                varying.append((pairs[x][0], ast.Name(x)))
        names = {
            **names,
            "fm_sincos": _fast_math.sincos,
            "fm_trig_outside": _fast_math.trig_outside,
            "sin": math.sin,
            "cos": math.cos,
            "atan2": math.atan2,
        }
    # then runs of plain statements, and single piecewise statements with calls
    for name, value in varying:
        chain = _branches(value)
        if chain is not None:
            segments.append(("piecewise", [(name, value, chain)]))
        elif len(segments) > 1 and segments[-1][0] == "plain":
            segments[-1][1].append((name, value))
        else:
            segments.append(("plain", [(name, value)]))
    results = [(i, value) for i, value in enumerate(outputs)]
    if len(segments) > 1 and segments[-1][0] == "plain":  # the results join the last loop
        segments[-1][1].extend(results)
    else:
        segments.append(("plain", results))

    boolean = {name for name, value in statements if _boolean(value)}
    defined_in = {}
    for k, (_, items) in enumerate(segments):
        for item in items:
            if isinstance(item[0], str):
                defined_in[item[0]] = k
                if item[0] in partner:
                    defined_in[partner[item[0]]] = k
    rows: dict[str, int] = {}  # intermediate values needed by a later segment
    for k, (_, items) in enumerate(segments):
        for item in items:
            for name in sorted(used(item[1])):  # sorted: the same source in every process
                if name in defined_in and defined_in[name] < k and name not in rows:
                    rows[name] = len(rows)

    def loads(names: set[str], local: set[str]) -> list[str]:
        lines = []
        for name in sorted(names - local - {"t"}):  # t: an argument of rhs_block
            if name in arguments and name not in program.computed:
                lines.append(f"v_{name} = w[{_offset('arg', arguments.index(name))} + j]")
            elif name in boolean:
                lines.append(f"v_{name} = w[{_offset('tmp', rows[name])} + j] != 0.0")
            else:
                lines.append(f"v_{name} = w[{_offset('tmp', rows[name])} + j]")
        return lines

    def row(name: str) -> str:
        return f"w[{_offset('tmp', rows[name])} + j]"

    def store(name: str) -> str:
        return f"{row(name)} = {f'1.0 if v_{name} else 0.0' if name in boolean else f'v_{name}'}"

    def loop(body: list[str], indent: str = "    ") -> list[str]:
        inner = indent + "    "
        return [f"{indent}for j in range(lanes):", *(inner + line for line in body)]

    lines = ["def setup_block(w, lanes):", "    pass"]
    for k, (kind, items) in enumerate(segments):
        if k == 1 and pairs:
            lines += ["\n\ndef rhs_pass(w, lanes, v_t):", "    outside = False"]
        elif k == 1:
            lines.append("\n\ndef rhs_block(w, lanes, v_t):")
        if kind == "plain":
            needed = set().union(*(used(value) for _, value in items))
            local = {name for name, _ in items if isinstance(name, str)}
            local |= {partner[name] for name in local if name in partner}
            body = loads(needed, local)
            for name, value in items:
                if name in partner:  # sin and cos of a state
                    angle = code(value)
                    body.append(f"v_{name}, v_{partner[name]} = fm_sincos({angle})")
                    body.append(f"outside |= fm_trig_outside({angle})")
                elif isinstance(name, str):
                    body.append(f"v_{name} = {code(value)}")
                else:  # the index of a result
                    body.append(f"w[{_offset('out', name)} + j] = {code(value)}")
            defined = [n for name, _ in items if name in local for n in (name, partner.get(name))]
            body += [store(name) for name in defined if name in rows]
            lines += loop(body)
        else:
            ((name, value, chain),) = items
            tests = [test for test, _ in chain[:-1]]
            index = " else ".join(f"{k} if {code(test)}" for k, test in enumerate(tests))
            index += f" else {len(tests)}"
            needed = set().union(*(used(test) for test in tests))
            lines += ["    low = 1 << 30", "    high = -1"]
            lines += loop([*loads(needed, set()), f"branch = {index}",
                           "low = min(low, branch)", "high = max(high, branch)"])  # fmt: skip
            keyword = "if"
            for k, (_, branch) in enumerate(chain):
                lines.append(f"    {keyword} low == high == {k}:")
                keyword = "elif"
                lines += loop(
                    [*loads(used(branch), set()), f"v_{name} = {code(branch)}", store(name)]
                    if name in rows else ["pass"],
                    "        ",
                )  # fmt: skip
            lines.append("    else:")
            lines += loop(
                [*loads(used(value), set()), f"v_{name} = {code(value)}", store(name)]
                if name in rows else ["pass"],
                "        ",
            )  # fmt: skip
    if pairs:
        # a body with an angle |x| > 2^20, inf or NaN: the pass again, with that angle replaced
        # by atan2(sin x, cos x) from libm (the stage's copy of the state: no other statement
        # reads it)
        fix = []
        for x in pairs:
            argument = f"w[{_offset('arg', arguments.index(x))} + j]"
            fix += [f"v_{x} = {argument}", f"if fm_trig_outside(v_{x}):",
                    f"    {argument} = atan2(sin(v_{x}), cos(v_{x}))"]  # fmt: skip
        lines += ["    return outside", "\n\ndef rhs_block(w, lanes, v_t):",
                  "    if rhs_pass(w, lanes, v_t):", *loop(fix, "        "),
                  "        rhs_pass(w, lanes, v_t)"]  # fmt: skip
    return "\n".join(lines) + "\n", len(rows), names


def _offset(region: str, row: int) -> str:
    """A workspace row's first element, as a name the loop's source binds to a constant."""
    return f"{region.upper()}_{row}"


@lru_cache(maxsize=32)
def _block_loop(compiled, inputs, vector: bool, cache: bool = True, exponents: tuple = (),
                forces=None):  # fmt: skip
    """Generate and compile the batched RK4 loop (see the module docstring).

    The workspace of a block is one array of rows of ``BLOCK`` values: the state ``S``, the
    right-hand side's arguments ``ARG`` (the stage state ``X``, the inputs ``U`` and the
    parameters ``P``), its results ``OUT`` and intermediate values ``TMP``, and the stages
    ``K1 K2 K3``. Every index is a constant offset plus the body ``j``, so LLVM sees that
    rows never overlap within a vector and needs no run-time alias checks.
    """
    n = compiled.n_states
    n_inputs = len(compiled.model.inputs)
    n_parameters = len(compiled.model.parameters)
    source, n_tmp, names = _block_program(compiled, vector, exponents, forces)
    layout = {"S": n, "X": n, "U": n_inputs, "P": n_parameters, "OUT": n, "K1": n, "K2": n,
              "K3": n, "TMP": n_tmp}  # fmt: skip
    start, row = {}, 0
    for region, size in layout.items():
        start[region] = row
        row += size
    constants = {f"ARG_{i}": (start["X"] + i) * BLOCK for i in range(n + n_inputs + n_parameters)}
    constants |= {f"OUT_{i}": (start["OUT"] + i) * BLOCK for i in range(n)}
    constants |= {f"TMP_{i}": (start["TMP"] + i) * BLOCK for i in range(n_tmp)}
    rows = row

    def rows_loop(target: str, value: str) -> str:
        body = "\n".join(
            f"            {target.format(i=i)} = {value.format(i=i)}" for i in range(n)
        )
        return f"        for j in range(lanes):\n{body}"

    def region(name: str) -> str:
        return f"w[{start[name] * BLOCK} + {{i}} * {BLOCK} + j]"

    S, X, OUT, K1, K2, K3, U, P = (region(r) for r in ("S", "X", "OUT", "K1", "K2", "K3", "U", "P"))
    if inputs is None:
        fill_inputs = "pass"
    else:
        stores = "\n".join(f"        {U.format(i=i)} = value[{i}]" for i in range(n_inputs))
        fill_inputs = f"""for j in range(count):
        for i in range({n}):
            body_state[i] = {X.format(i="i")}
        value = inputs(t, body_state, body_parameters[j], data)
{stores}"""
    loop_source = f"""
def stage(w, t, data, body_state, body_parameters, count, lanes):
    {fill_inputs}
    rhs_block(w, lanes, t)


def fly_block(x0, params, data, t0, dt, steps, every, history, first, lanes):
    count = min(lanes, x0.shape[1] - first)
    w = np.zeros({rows * BLOCK})
    body_state = np.empty({n})
    body_parameters = np.empty(({BLOCK}, {n_parameters}))
    for j in range(lanes):
        body = first + min(j, count - 1)  # pad the last block with its last body
        for i in range({n}):
            {S.format(i="i")} = x0[i, body]
        for i in range({n_parameters}):
            {P.format(i="i")} = params[i, body]
            body_parameters[j, i] = params[i, body]
    setup_block(w, lanes)
    for j in range(count):
        for i in range({n}):
            history[i, 0, first + j] = {S.format(i="i")}
    for k in range(steps):
        t = t0 + k * dt
{rows_loop(X, S)}
        stage(w, t, data, body_state, body_parameters, count, lanes)
{rows_loop(K1, OUT)}
{rows_loop(X, S + " + 0.5 * dt * " + K1)}
        stage(w, t + 0.5 * dt, data, body_state, body_parameters, count, lanes)
{rows_loop(K2, OUT)}
{rows_loop(X, S + " + 0.5 * dt * " + K2)}
        stage(w, t + 0.5 * dt, data, body_state, body_parameters, count, lanes)
{rows_loop(K3, OUT)}
{rows_loop(X, S + " + dt * " + K3)}
        stage(w, t + dt, data, body_state, body_parameters, count, lanes)
{rows_loop(S, S + " + (dt / 6.0) * (" + K1 + " + 2.0 * (" + K2 + " + " + K3 + ") + " + OUT + ")")}
        if (k + 1) % every == 0:
            for j in range(count):
                for i in range({n}):
                    history[i, (k + 1) // every, first + j] = {S.format(i="i")}


def run(x0, params, data, t0, dt, steps, every, history, lanes):
    for block in prange((x0.shape[1] + lanes - 1) // lanes):
        fly_block(x0, params, data, t0, dt, steps, every, history, block * lanes, lanes)
"""
    label = f"<mecvoo block rk4 loop for {compiled.model.name}>"
    if inputs is None and cache:
        cached = _cached_loop(source + loop_source, names, constants)
        if cached is not None:
            return cached
    namespace = {"np": np, "prange": numba.prange, "inputs": inputs, **names, **constants}
    exec(compile(source, label, "exec"), namespace)
    for name in ("setup_block", "rhs_pass", "rhs_block"):
        if name in namespace:
            namespace[name] = numba.njit(namespace[name], error_model="numpy")
    exec(compile(loop_source, label, "exec"), namespace)
    for name in ("stage", "fly_block"):
        namespace[name] = numba.njit(namespace[name], error_model="numpy")
    return numba.njit(parallel=True, error_model="numpy")(namespace["run"])


def _cache_directory() -> Path | None:
    """Where generated loops are kept as modules, so numba caches their machine code on disk
    (``MECVOO_CACHE_DIR``, default ``~/.cache/mecvoo``); None when it cannot be written."""
    directory = Path(os.environ.get("MECVOO_CACHE_DIR") or Path.home() / ".cache" / "mecvoo")
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None
    return directory if os.access(directory, os.W_OK) else None


_BLOCK_FUNCTIONS = {"setup_block": "", "rhs_pass": "", "rhs_block": "", "stage": "",
                    "fly_block": "", "run": "parallel=True, "}  # fmt: skip


def _cached_loop(source: str, names: dict, constants: dict, functions=_BLOCK_FUNCTIONS):
    """The loop of ``source`` (no inputs function) from a module file named by its hash,
    compiled with ``cache=True``: a new process -- a dask worker -- loads the machine code
    instead of compiling again. None when the names cannot be imported by a module."""
    imports = []
    for name, value in sorted(names.items()):
        if name.startswith("vm_"):
            imports.append(f"{name} = _vector_intrinsic({name[3:]!r})")
        elif name.startswith("fm_"):
            imports.append(f"from mecvoo._fast_math import {name[3:]} as {name}")
        elif getattr(math, name, None) is value:
            imports.append(f"from math import {name}")
        else:
            return None
    decorated = "\n" + source
    for name, options in functions.items():
        decorated = decorated.replace(
            f"\ndef {name}(",
            f"\n@numba.njit({options}error_model='numpy', cache=True)\ndef {name}(",
        )
    if any(name.startswith("fm_") for name in names):  # numba's cache does not see a change
        from mecvoo._fast_kernels import _fast_math_digest  # of _fast_math: the hash does

        imports.append(f"# mecvoo._fast_math {_fast_math_digest()}")
    header = [
        '"""Generated by mecvoo._fast (an RK4 loop of one model); safe to delete."""',
        "import numba",
        "import numpy as np",
        "from numba import prange",
        "from mecvoo._fast import _vector_intrinsic",
        *imports,
        *(f"{name} = {value}" for name, value in constants.items()),
    ]
    text = "\n".join(header) + "\n\n" + decorated
    key = hashlib.sha256(f"{numba.__version__}\n{text}".encode()).hexdigest()[:24]
    directory = _cache_directory()
    if directory is None:
        return None
    path = directory / f"mecvoo_loop_{key}.py"
    if not path.exists():
        temporary = path.with_suffix(f".{os.getpid()}.{threading.get_ident()}.tmp")
        temporary.write_text(text)
        os.replace(temporary, path)  # atomic: concurrent processes write the same text
    name = f"mecvoo_loop_{key}"
    with _BUILDING:  # threads of one process (a dask worker's) load it once, and whole
        if name not in sys.modules:  # numba's cache finds the module's globals by its name
            spec = importlib.util.spec_from_file_location(name, path)
            module = importlib.util.module_from_spec(spec)
            sys.modules[name] = module
            try:
                spec.loader.exec_module(module)
            except BaseException:
                del sys.modules[name]
                raise
        return sys.modules[name].run


#: Held while a loop is generated, compiled or imported, by one thread of a process (a dask
#: worker's threads start together): CPython 3.11's ``ast.parse`` fails when threads parse at
#: once ("AST constructor recursion depth mismatch"), and a half-executed loop module has no
#: ``run`` yet. The compiled loops themselves run concurrently.
_BUILDING = threading.RLock()


def rk4(compiled, inputs, state, params, t0, dt, steps, every, vector=None) -> np.ndarray:
    """Fixed-step RK4 of ``compiled`` for states (n, ...) and parameters (n_parameters, ...).

    One body (``state`` of shape (n,)) runs the serial loop; a batch (n, ...) runs the
    blocked loop, with libmvec's vector functions unless ``vector`` is False (default: where
    they are available).
    """
    batch = state.shape[1:]
    x0 = np.ascontiguousarray(state.reshape(state.shape[0], -1))
    p = np.ascontiguousarray(params.reshape(params.shape[0], -1))
    history = np.empty((x0.shape[0], steps // every + 1, x0.shape[1]))
    data = np.asarray(getattr(inputs, "data", np.zeros(1)), dtype=float)
    with _BUILDING:  # one thread at a time writes and compiles loops; then they fly at once
        exponents = _fixed_exponents(compiled, p)
        forces = None
        if inputs is not None and getattr(inputs, "kernel", None) is None and is_jitted(inputs):
            forces = _force_program(inputs, compiled)  # None: called as it is
        kernel = None
        if inputs is not None and forces is None:
            kernel = _with_data(inputs, len(compiled.model.inputs))
        if batch:
            vector = vector_math() if vector is None else (vector and vector_math())
            loop = _block_loop(compiled, kernel, vector, exponents=exponents, forces=forces)
        else:
            loop = _loop(compiled, kernel, exponents, forces)
    if not batch:
        loop(x0, p, data, float(t0), float(dt), int(steps), int(every), history)
    elif x0.shape[1]:  # the block size is an argument: a literal trip count is unrolled
        loop(x0, p, data, float(t0), float(dt), int(steps), int(every), history, BLOCK)
    return history.reshape((x0.shape[0], steps // every + 1, *batch))
