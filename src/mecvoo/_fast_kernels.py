"""Closed forms compiled from their one definition: straight-line Python and numba loops.

Every closed form of :mod:`mecvoo.earth` and :mod:`mecvoo.rotations` is written once, against
the namespace ``ns`` (:mod:`mecvoo._backend.namespaces`). This module runs such a kernel once
with *tracing* values instead of numbers: each operation records a node, so the kernel becomes a
graph of arithmetic, ufunc calls and selections (``ns.where``). The graph is then printed as
source code and compiled:

* **numba loops** (the ``fast`` extra): for a numpy batch, the kernel traced with the numpy
  namespace's own definitions (its ``sqrt``, ``norm``, ``where`` ... recorded through numpy's
  ufunc protocol) becomes one loop over the points, compiled with ``error_model="numpy"`` (NaN
  in, NaN out, no exception) and ``nogil``, cached on disk (the generated source is written once
  to :func:`cache_directory`, so numba's cache finds it in the next process), and run on all
  cores by splitting the batch between threads (:data:`POINTS_PER_THREAD`). A serial loop on
  threads compiles in half the time of numba's ``parallel=True`` and needs no threading layer.
  Each point computes exactly the operations of the numpy path, in the same order, in the same
  floating type, so the results agree with it to the last bit wherever the compiled ``libm``
  functions are numpy's (float64 on x86-64 without AVX-512) and to round-off otherwise.
* **vectorised numba loops** for a float64 kernel whose ordinary points need only arithmetic,
  ``sqrt``, selections and ``sin``, ``cos``, ``atan2``, ``cbrt`` (:class:`_VectorPlan`): the
  loop body has no branch and calls the vectorisable forms of :mod:`mecvoo._fast_math`
  (within 1.3 ulp), so LLVM computes 4 points per AVX2 instruction; the points on a rare
  branch, or outside a function's domain (NaN, infinities, zeros ...), are flagged and
  recomputed by the loop above, one by one, with the C library's functions.
* **straight-line Python** for a call on Python floats: the kernel traced with the ``math``
  namespace's functions becomes one Python function with its constants folded, which saves the
  namespace's method calls and branch tests; it returns the same floats bit for bit.

In the loops that are not vectorised, a selection ``ns.where(c, a, b)`` is printed as
``if c: ... else: ...``, and every node is computed in the innermost branch that all of its uses
share, so the rare branches of a formula (the focal disc, the far points of
``ecef_to_geodetic``) cost nothing to ordinary points. The branch tests of the numpy path
(``ns.any_true``) are traced as true: the guarded forms are the ones that hold for every point;
their conditions are the rare ones that the vectorised loops flag. A kernel that does something
the tracer cannot follow (a Python ``if`` on a value) is not compiled: the numpy or math path
runs instead.

The compiled loop pays from :data:`COMPILED_MIN_SIZE` points on (measured: see its comment);
smaller batches, dask arrays, other dtypes and calls without numba take the numpy path.
"""

from __future__ import annotations

import hashlib
import itertools
import math
import os
import sys
import tempfile
import threading
import types
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["COMPILED_MIN_SIZE", "compiled_batch", "float_kernel", "python_kernel"]

#: Smallest batch (points after broadcasting) that takes the compiled loop. Measured with
#: ``python benchmarks/bench_earth.py --threshold`` on 2 cores (AMD EPYC, shared): the compiled
#: loops take 0.3 to 0.9 of the numpy path's time from 4 points on (their fixed cost is a few
#: microseconds, against numpy's tens of ufunc calls); below 64 points that saves microseconds
#: while the first compiled call of a process pays for numba's start-up (about 2 s here), so
#: the compiled loops start at 64.
COMPILED_MIN_SIZE = 64
#: Points each thread must get before a batch is split between the cores (handing a share to
#: the thread pool costs some tens of microseconds; ``ecef_to_geodetic`` on one core is slower
#: compiled than numpy's SIMD loops from a few thousand points on, so both cores start early).
POINTS_PER_THREAD = 4096

_FLOAT_TYPES = (np.float64, np.float32)


class Untraceable(TypeError):
    """The kernel did something with a traced value that has no graph form."""


# --- the graph ---------------------------------------------------------------------------------


class Node:
    """One value of a traced kernel: an input, or an operation on nodes and constants."""

    __slots__ = ("args", "dtype", "graph", "index", "op", "scalar")
    __array_priority__ = 1000

    def __init__(self, graph, op, args, dtype, scalar) -> None:
        self.graph, self.op, self.args = graph, op, args
        self.dtype, self.scalar = dtype, scalar
        self.index = len(graph.nodes)

    # Python operators record themselves; numpy's ufuncs come through __array_ufunc__.
    def _binary(self, op, other, reflected=False):
        args = (other, self) if reflected else (self, other)
        return self.graph.operation(op, args)

    def __add__(self, other):
        return self._binary("+", other)

    def __radd__(self, other):
        return self._binary("+", other, True)

    def __sub__(self, other):
        return self._binary("-", other)

    def __rsub__(self, other):
        return self._binary("-", other, True)

    def __mul__(self, other):
        return self._binary("*", other)

    def __rmul__(self, other):
        return self._binary("*", other, True)

    def __truediv__(self, other):
        return self._binary("/", other)

    def __rtruediv__(self, other):
        return self._binary("/", other, True)

    def __pow__(self, other):
        return self._binary("**", other)

    def __rpow__(self, other):
        return self._binary("**", other, True)

    def __lt__(self, other):
        return self._binary("<", other)

    def __le__(self, other):
        return self._binary("<=", other)

    def __gt__(self, other):
        return self._binary(">", other)

    def __ge__(self, other):
        return self._binary(">=", other)

    def __eq__(self, other):  # type: ignore[override]
        return self._binary("==", other)

    def __ne__(self, other):  # type: ignore[override]
        return self._binary("!=", other)

    def __and__(self, other):
        return self._binary("&", other)

    def __rand__(self, other):
        return self._binary("&", other, True)

    def __or__(self, other):
        return self._binary("|", other)

    def __ror__(self, other):
        return self._binary("|", other, True)

    def __neg__(self):
        return self.graph.operation("neg", (self,))

    def __pos__(self):
        return self

    def __abs__(self):
        return self.graph.operation("abs", (self,))

    def __invert__(self):
        if self.dtype != "b":
            raise Untraceable("~ of a number")
        return self.graph.operation("not", (self,))

    __hash__ = object.__hash__

    def __bool__(self):
        raise Untraceable("a Python branch on a traced value")

    def __float__(self):
        raise Untraceable("float() of a traced value")

    def __array_ufunc__(self, ufunc, method, *inputs, **kwargs):
        if method != "__call__" or kwargs or ufunc.nout != 1:
            raise Untraceable(f"numpy {ufunc.__name__}.{method}")
        return self.graph.operation(ufunc, inputs)

    def __array_function__(self, func, types, args, kwargs):
        if func is np.where and not kwargs and len(args) == 3:
            return self.graph.where(*args)
        raise Untraceable(f"numpy {func.__name__}")


_COMPARISONS = frozenset({"<", "<=", ">", ">=", "==", "!="})


class Graph:
    """The nodes of one traced kernel, in creation (topological) order, shared when equal."""

    def __init__(self) -> None:
        self.nodes: list[Node] = []
        self._known: dict[tuple, Node] = {}
        #: conditions that the numpy kernel guards with ``ns.any_true`` (its rare branches), and
        #: the operands of their ``|``: indices of nodes true for few points, if any
        self.rare: set[int] = set()

    def mark_rare(self, condition) -> None:
        """Record that ``condition`` (and each operand of its ``|``) is true for few points."""
        if isinstance(condition, Node) and condition.index not in self.rare:
            self.rare.add(condition.index)
            if condition.op == "|":
                for operand in condition.args:
                    self.mark_rare(operand)

    def input(self, dtype: str, scalar: bool) -> Node:
        node = Node(self, "input", (), dtype, scalar)
        self.nodes.append(node)
        return node

    def operation(self, op, args) -> Node:
        args = tuple(_constant(arg) if not isinstance(arg, Node) else arg for arg in args)
        key = (op, tuple(arg.index if isinstance(arg, Node) else _key(arg) for arg in args))
        known = self._known.get(key)
        if known is not None:
            return known
        nodes = [arg for arg in args if isinstance(arg, Node)]
        if any(node.graph is not self for node in nodes):
            raise Untraceable("values of two traces mixed")
        node = Node(self, op, args, _result_dtype(op, nodes), all(n.scalar for n in nodes))
        self.nodes.append(node)
        self._known[key] = node
        return node

    def where(self, condition, if_true, if_false):
        if not isinstance(condition, Node):
            if isinstance(condition, (bool, np.bool_)):
                return if_true if condition else if_false
            raise Untraceable("where() with a condition that is not traced")
        if condition.dtype != "b":
            raise Untraceable("where() with a condition that is not a comparison")
        return self.operation("where", (condition, if_true, if_false))


def _constant(value):
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, float, np.integer, np.floating)):
        return float(value)
    raise Untraceable(f"a constant of type {type(value).__name__}")


def _key(constant) -> tuple:
    if isinstance(constant, bool):
        return ("b", constant)
    return ("f", constant.hex())  # distinguishes -0.0 from 0.0


def _result_dtype(op, nodes: list[Node]) -> str:
    if op in _COMPARISONS or op in ("&", "|", "not"):
        return "b"
    if op == "where":
        nodes = nodes[1:]
    floats = [node.dtype for node in nodes if node.dtype != "b"]
    if not floats:
        return "f8"
    return "f4" if all(dtype == "f4" for dtype in floats) else "f8"


# --- tracing namespaces ------------------------------------------------------------------------


def _select_max(keys, candidates, where, nan_first: bool):
    """The candidate of the largest key, the first one among equals: ``max(range, key=...)``
    of the math namespace, or numpy's ``argmax`` (``nan_first``: the first NaN key wins)."""
    best_key, best = keys[0], list(candidates[0])
    for key, candidate in zip(keys[1:], candidates[1:], strict=True):
        better = key > best_key
        if nan_first:
            better = better | ((key != key) & (best_key == best_key))
        best = [where(better, new, old) for new, old in zip(candidate, best, strict=True)]
        best_key = where(better, key, best_key)
    return best


def _numpy_tracer(numpy_ns, graph: Graph):
    """The numpy namespace itself, with the few methods that inspect arrays replaced."""

    class NumpyTrace(type(numpy_ns)):
        def where(self, condition, if_true, if_false):
            return graph.where(condition, if_true, if_false)

        def any_true(self, condition) -> bool:
            graph.mark_rare(condition)
            return True

        def epsilon(self, value) -> float:
            single = isinstance(value, Node) and value.dtype == "f4"
            return float(np.finfo(np.float32 if single else np.float64).eps)

        def select_max(self, keys, candidates):
            return _select_max(keys, candidates, self.where, nan_first=True)

    return NumpyTrace()


class _MathTrace:
    """The math namespace with every function recorded by name (bound back to it when the
    source is executed), so the generated code calls exactly the functions it would."""

    name = "math"
    symbolic = False

    def __init__(self, math_ns, graph: Graph) -> None:
        self._ns, self._graph = math_ns, graph
        self.pi = math_ns.pi

    def __getattr__(self, name):
        function = getattr(self._ns, name)
        if not callable(function):
            return function

        def record(*args):
            if not any(isinstance(arg, Node) for arg in args):
                return function(*args)
            return self._graph.operation(("call", name, function), args)

        return record

    def where(self, condition, if_true, if_false):
        return self._graph.where(condition, if_true, if_false)

    def any_true(self, condition) -> bool:
        return True

    def epsilon(self, value) -> float:
        return self._ns.epsilon(1.0)

    def select_max(self, keys, candidates):
        return _select_max(keys, candidates, self.where, nan_first=False)


# --- printing the graph as code ----------------------------------------------------------------


class _Printer:
    """Prints a traced graph as Python statements.

    A node's *scope* is the list of branch decisions ``(condition, taken)`` under which it is
    needed: the longest one that all of its uses share. ``where(c, a, b)`` is printed as
    ``if c: ... else: ...`` with the nodes that only its branches need inside (printed again
    in another ``if c`` block that needs them too, rather than computed for every point); a
    ``where`` on a condition already decided by an enclosing block is just its branch. Before a
    loop, the outer-level nodes that depend on scalar inputs only are printed once (``hoist``).
    """

    def __init__(self, graph: Graph, outputs: list, names: dict, world: str) -> None:
        self.graph, self.outputs, self.world = graph, outputs, world
        self.names = dict(names)  # node index -> expression (inputs)
        self.constants: dict[tuple, str] = {}  # (key, dtype) -> global name (float32 only)
        self.globals: dict[str, Any] = {}
        self.scope = self._place()
        self.outputs_set = _IdentitySet(item for item in outputs if isinstance(item, Node))
        #: print the ``unchecked`` form of the functions that have one (``math.sqrt`` itself,
        #: which raises ValueError where the namespace's sqrt returns NaN)
        self.unchecked = False

    def _place(self) -> dict[int, tuple]:
        scope: dict[int, tuple] = {}
        self.uses: dict[int, int] = {}
        for item in self.outputs:
            if isinstance(item, Node):
                scope[item.index] = ()
        for node in reversed(self.graph.nodes):
            if node.index not in scope:
                continue
            here = scope[node.index]
            decided = self.decision(node.args[0], here) if node.op == "where" else None
            for position, arg in enumerate(node.args):
                if not isinstance(arg, Node):
                    continue
                inner = here
                if node.op == "where":
                    if decided is not None and (not position or decided != (position == 1)):
                        continue  # the enclosing blocks decide the condition: one branch only
                    if position and decided is None:
                        inner = (*here, (node.args[0].index, position == 1))
                old = scope.get(arg.index)
                scope[arg.index] = inner if old is None else _common_prefix(old, inner)
                self.uses[arg.index] = self.uses.get(arg.index, 0) + 1
        return scope

    def decision(self, condition, path: tuple) -> bool | None:
        """The value of a condition that the branch decisions of ``path`` fix, else None: the
        condition of an enclosing block, or ``&``, ``|``, ``not`` of such (``special``, the
        ``|`` of two conditions, is false where both are known to be)."""
        if isinstance(condition, bool):
            return condition
        decided = dict(path).get(condition.index)
        if decided is not None or condition.op not in ("&", "|", "not"):
            return decided
        values = [self.decision(arg, path) for arg in condition.args]
        if condition.op == "not":
            return None if values[0] is None else not values[0]
        absorbing = condition.op == "|"  # True decides an |, False an &
        if absorbing in values:
            return absorbing
        return None if None in values else not absorbing

    def value(self, item, dtype: str, names: dict) -> str:
        if isinstance(item, Node):
            return names[item.index]
        if isinstance(item, bool):
            return repr(item)
        if self.world == "numba" and dtype == "f4":
            key = (_key(item), dtype)
            if key not in self.constants:
                name = f"_c{len(self.constants)}"
                self.constants[key] = name
                self.globals[name] = np.float32(item)
            return self.constants[key]
        if math.isnan(item):
            return "nan"
        if math.isinf(item):
            return "inf" if item > 0 else "-inf"
        return repr(item)

    def expression(self, node: Node, names: dict) -> str:
        op = node.op
        context = node.dtype
        if op in _COMPARISONS:  # constants take the nodes' type (NEP 50)
            floats = [arg.dtype for arg in node.args if isinstance(arg, Node)]
            context = "f4" if floats and all(d == "f4" for d in floats) else "f8"
        args = [self.value(arg, context, names) for arg in node.args]
        if isinstance(op, str):
            if op == "neg":
                return f"-{args[0]}"
            if op == "abs":
                return f"abs({args[0]})"
            if op == "not":
                return f"not {args[0]}"
            return f"{args[0]} {op} {args[1]}"
        if isinstance(op, tuple):  # ("call", name) of the math namespace
            inline = getattr(op[2], "unchecked" if self.unchecked else "inline", None)
            inline = inline or getattr(op[2], "inline", None)
            return inline.format(*args) if inline else f"{op[1]}({', '.join(args)})"
        return f"np.{op.__name__}({', '.join(args)})"  # a numpy ufunc

    def block(
        self, path: tuple, roots: Sequence, indent: str, names: dict, hoisted: bool | None = None
    ) -> list[str]:
        """The statements of the block ``path`` that compute ``roots``. ``names`` holds what is
        already computed (updated); ``hoisted`` True prints only the nodes that depend on
        scalar inputs, False only the others, None everything."""
        needed = set()
        stack = [item for item in roots if isinstance(item, Node)]
        while stack:
            node = stack.pop()
            if node.index in names or node.index in needed:
                continue
            if self.scope[node.index][: len(path)] != path:
                raise AssertionError("a node placed outside the block that needs it")
            needed.add(node.index)
            stack.extend(self._needs(node))
        lines = []
        here = [
            index
            for index in sorted(needed)
            if self.scope[index] == path
            and (hoisted is None or self.graph.nodes[index].scalar == hoisted)
        ]
        for position, index in enumerate(here):
            if index in names:
                continue
            node = self.graph.nodes[index]
            if node.op != "where":
                expression = self.expression(node, names)
                if self._inline(node, expression):  # Python: one use, in this block
                    names[index] = f"({expression})"
                    continue
                lines.append(f"{indent}v{index} = {expression}")
                names[index] = f"v{index}"
                continue
            condition = node.args[0]
            decided = self.decision(condition, path)
            if decided is not None:  # the enclosing blocks have decided the condition
                branch = node.args[1] if decided else node.args[2]
                lines += self.block(path, [branch], indent, names)
                if isinstance(branch, Node):  # the same value under another name
                    names[index] = names[branch.index]
                else:
                    lines.append(f"{indent}v{index} = {self.value(branch, node.dtype, names)}")
                    names[index] = f"v{index}"
                continue
            group = [node]  # later selections on the same condition share its if block
            for other in here[position + 1 :]:
                candidate = self.graph.nodes[other]
                if (
                    other not in names
                    and candidate.op == "where"
                    and candidate.args[0] is condition
                    and self._ready(candidate, path, names, group)
                ):
                    group.append(candidate)
            lines += self._if_block(group, path, indent, names)
        return lines

    def _inline(self, node: Node, expression: str) -> bool:
        """Whether to write a node into the expression of its only use (straight-line Python
        only: fewer stores and loads; numba's compiler does this itself)."""
        return (
            self.world == "python"
            and self.uses.get(node.index, 0) == 1
            and node not in self.outputs_set
            and expression.count("(") < 12
        )

    def _ready(self, node: Node, path: tuple, names: dict, group: list) -> bool:
        """Whether everything the branches of ``node`` need from the block ``path`` (or from
        the selections of ``group``) is already computed."""
        stack = [arg for arg in node.args[1:] if isinstance(arg, Node)]
        seen = set()
        while stack:
            item = stack.pop()
            if item.index in names or item.index in seen:
                continue
            if any(item is member for member in group) or self.scope[item.index] == path:
                return False
            seen.add(item.index)
            stack.extend(self._needs(item))
        return True

    def _needs(self, node: Node) -> list[Node]:
        """The nodes that ``node`` is computed from, in the block where it is placed: of a
        selection that this block decides, only the branch taken."""
        args = node.args
        if node.op == "where":
            decided = self.decision(args[0], self.scope[node.index])
            if decided is not None:
                args = [args[1] if decided else args[2]]
        return [arg for arg in args if isinstance(arg, Node)]

    def _if_block(self, group: list, path: tuple, indent: str, names: dict) -> list:
        """``if c: ... else: ...`` for selections on the same condition ``c``."""
        condition = group[0].args[0]
        test = self.value(condition, "b", names)
        parts = []
        for taken in (True, False):
            inner = dict(names)
            branches = [node.args[1] if taken else node.args[2] for node in group]
            block = self.block((*path, (condition.index, taken)), branches, indent + "    ", inner)
            values = [self.value(b, n.dtype, inner) for b, n in zip(branches, group, strict=True)]
            parts.append((block, values))
        for node in group:
            names[node.index] = f"v{node.index}"
        (taken_lines, if_true), (other_lines, if_false) = parts
        if not taken_lines and not other_lines and len(group) == 1:
            return [f"{indent}v{group[0].index} = {if_true[0]} if {test} else {if_false[0]}"]
        lines = [f"{indent}if {test}:", *taken_lines]
        lines += [f"{indent}    v{n.index} = {v}" for n, v in zip(group, if_true, strict=True)]
        lines += [f"{indent}else:", *other_lines]
        lines += [f"{indent}    v{n.index} = {v}" for n, v in zip(group, if_false, strict=True)]
        return lines


#: numpy ufuncs with a vectorisable float64 form in :mod:`mecvoo._fast_math`: its name, and the
#: name of its domain test (true where the C library's value must be used)
_VECTOR_FUNCTIONS = {
    np.sin: ("sin", "trig_outside"),
    np.cos: ("cos", "trig_outside"),
    np.arctan2: ("atan2", "atan2_outside"),
    np.cbrt: ("cbrt", "cbrt_outside"),
}
#: numpy ufuncs that numba compiles to vector instructions as they are
_VECTOR_UFUNCS = frozenset(
    {np.add, np.subtract, np.multiply, np.divide, np.negative, np.absolute, np.sqrt,
     np.maximum, np.minimum, np.copysign, np.floor, np.rint}
)  # fmt: skip
#: operators of the graph that compile to vector instructions
_VECTOR_OPS = frozenset({"+", "-", "*", "/", "neg", "abs", "not", "&", "|", "where", *_COMPARISONS})
#: Points per block of the vectorised loop: the points it flags in a block are recomputed
#: right after it (their flags are kept in a buffer of this size).
VECTOR_BLOCK = 512


class _VectorPlan:
    """A kernel's ordinary points as one loop without branches, which LLVM vectorises.

    The rare branches of a numpy kernel are its selections ``where(c, special, ordinary)`` on
    a condition ``c`` that it guards with ``ns.any_true`` (:attr:`Graph.rare`); ``sin``,
    ``cos``, ``atan2`` and ``cbrt`` have vectorisable forms (:mod:`mecvoo._fast_math`), each
    valid on a domain. The plan keeps the ordinary value of each rare selection, computes both
    values of the other selections and picks one (LLVM makes these blends), calls the
    vectorisable functions, and flags the points where a rare condition holds or an argument
    is outside its function's domain. The loop then recomputes the flagged points with
    ``exact``, the kernel as :func:`_exact_loop` computes it. A point that is not flagged goes
    through the ordinary branch of every rare selection, as on the numpy path, so it gets the
    same value but for the last bits of the vectorised functions.
    """

    def __init__(self, graph: Graph, inputs: list, outputs: list) -> None:
        self.graph, self.inputs, self.outputs = graph, inputs, outputs
        self.conditions: list[Node] = []  # the rare conditions of the ordinary values: flagged
        self.alias: dict[int, Any] = {}  # rare selection -> its ordinary value (node or number)
        self.needed: set[int] = set()
        self._pending: list = []
        stack = [self.ordinary(item) for item in outputs]
        while stack or self._pending:
            if not stack:
                stack, self._pending = self._pending, []
            node = stack.pop()
            if not isinstance(node, Node) or node.index in self.needed:
                continue
            self.needed.add(node.index)
            stack.extend(self.ordinary(arg) for arg in node.args)

    @classmethod
    def of(cls, graph: Graph, inputs: list, outputs: list) -> _VectorPlan | None:
        """The plan of a float64 kernel all of whose ordinary operations vectorise, else None."""
        if any(node.dtype != "f8" for node in inputs):
            return None
        plan = cls(graph, inputs, outputs)
        for index in plan.needed:
            node = graph.nodes[index]
            if node.op == "input":
                continue
            if isinstance(node.op, str):
                vectorises = node.op in _VECTOR_OPS
            else:
                vectorises = node.op in _VECTOR_FUNCTIONS or node.op in _VECTOR_UFUNCS
            if node.dtype == "f4" or not vectorises:
                return None
        return plan

    def ordinary(self, item):
        """``item``, or the ordinary value of a rare selection (whose condition is flagged)."""
        chain = []
        while (
            isinstance(item, Node)
            and item.op == "where"
            and isinstance(item.args[0], Node)
            and item.args[0].index in self.graph.rare
        ):
            condition = item.args[0]
            if all(condition is not known for known in self.conditions):
                self.conditions.append(condition)
                self._pending.append(condition)
            chain.append(item.index)
            item = item.args[2]
        for index in chain:
            self.alias[index] = item
        return item

    def loop(self, printer: _Printer) -> str:
        """The source of ``run``: the vectorised loop by blocks, then ``exact`` on the flagged
        points of each block (or on every point, if a flag depends on scalar inputs only)."""
        names = _input_names(self.inputs, "s", "x")
        hoisted, body, scalar_flags, point_flags = [], [], [], []
        for index in sorted(self.needed):
            node = self.graph.nodes[index]
            if node.op == "input":
                continue
            for arg in node.args:  # rare selections stand for their ordinary values
                if isinstance(arg, Node) and arg.index not in names:
                    names[arg.index] = printer.value(self.alias[arg.index], arg.dtype, names)
            flags = scalar_flags if node.scalar else point_flags
            if node.op == "where":
                test, if_true, if_false = (printer.value(a, node.dtype, names) for a in node.args)
                expression = f"{if_true} if {test} else {if_false}"
            elif node.op in _VECTOR_FUNCTIONS and not node.scalar:  # scalars: the C library
                function, domain = _VECTOR_FUNCTIONS[node.op]
                arguments = ", ".join(printer.value(arg, "f8", names) for arg in node.args)
                expression = f"_fm.{function}({arguments})"
                flags.append(f"_fm.{domain}({arguments})")
            else:
                expression = printer.expression(node, names)
            (hoisted if node.scalar else body).append(f"v{index} = {expression}")
            names[index] = f"v{index}"
        for condition in self.conditions:
            (scalar_flags if condition.scalar else point_flags).append(names[condition.index])
        scalar_flags = list(dict.fromkeys(scalar_flags))  # once each (sin and cos share one)
        point_flags = list(dict.fromkeys(point_flags))
        arguments = _arguments(self.inputs)
        loads = [f"x{i} = a{i}[j]" for i, node in enumerate(self.inputs) if not node.scalar]
        stores = [
            f"out[{row}, j] = {printer.value(self.ordinary(item), 'f8', names)}"
            for row, item in enumerate(self.outputs)
        ]
        point = [f"s{i}" if node.scalar else f"a{i}[j]" for i, node in enumerate(self.inputs)]
        exact = [
            f"result = exact({', '.join(point)})",
            *(f"out[{row}, j] = result[{row}]" for row in range(len(self.outputs))),
        ]
        lines = [f"def run({', '.join([*arguments, 'out', 'start', 'stop'])}):"]
        lines += _indent(hoisted, 1)
        if scalar_flags:
            lines.append(f"    if {' or '.join(scalar_flags)}:")
            lines.append("        for j in range(start, stop):")
            lines += _indent(exact, 3)
            lines.append("        return")
        if not point_flags:
            lines.append("    for j in range(np.uint64(start), np.uint64(stop)):  # no wraparound")
            lines += _indent(loads + body + stores, 2)
            return "\n" + "\n".join(lines) + "\n"
        lines += [
            f"    flags = np.empty({VECTOR_BLOCK}, np.bool_)",
            f"    for first in range(start, stop, {VECTOR_BLOCK}):",
            f"        last = min(first + {VECTOR_BLOCK}, stop)",
            "        origin = np.uint64(first)",
            "        flagged = 0",
            "        for j in range(origin, np.uint64(last)):  # unsigned: no wraparound",
        ]
        lines += _indent([*loads, *body, *stores, f"bad = {' | '.join(point_flags)}"], 3)
        lines += _indent(["flags[j - origin] = bad", "flagged += bad"], 3)
        lines += ["        if flagged:", "            for j in range(first, last):"]
        lines += ["                if flags[j - first]:", *_indent(exact, 5)]
        return "\n" + "\n".join(lines) + "\n"


def _indent(lines: list[str], levels: int) -> list[str]:
    return [" " * (4 * levels) + line for line in lines]


class _IdentitySet:
    """Membership by identity (nodes compare by building a comparison node)."""

    def __init__(self, items) -> None:
        self._ids = {id(item) for item in items}

    def __contains__(self, item) -> bool:
        return id(item) in self._ids


def _common_prefix(a: tuple, b: tuple) -> tuple:
    common = []
    for x, y in zip(a, b, strict=False):
        if x != y:
            break
        common.append(x)
    return tuple(common)


def _trace(kernel: Callable, parameters: tuple, tracer_for, signature: Sequence[tuple]):
    """Run ``kernel(*inputs, *parameters, ns)`` on tracing inputs of the given (dtype, scalar)
    signature; returns the graph, its inputs and its outputs."""
    graph = Graph()
    inputs = [graph.input(dtype, scalar) for dtype, scalar in signature]
    outputs = list(kernel(*inputs, *parameters, tracer_for(graph)))
    for item in outputs:
        if not isinstance(item, Node):
            _constant(item)  # numbers only
    return graph, inputs, outputs


# --- straight-line Python for the math namespace -----------------------------------------------

_PYTHON: dict[tuple, Any] = {}
_PYTHON_LAST: dict[Callable, tuple] = {}


def python_kernel(kernel: Callable, count: int, parameters: tuple, math_ns) -> Callable | None:
    """``kernel`` as one Python function of its ``count`` float inputs (returning the list of
    outputs), equal bit for bit to ``kernel(*inputs, *parameters, math_ns)``; None if the
    tracer cannot follow it.

    The last function of each kernel is checked first: comparing the parameters' tuple stops
    at their identity, which is much cheaper than hashing an Ellipsoid.
    """
    last = _PYTHON_LAST.get(kernel)
    if last is not None and last[0] == count and last[1] == parameters:
        return last[2]
    key = (kernel, count, parameters)
    try:
        function = _PYTHON.get(key, False)
    except TypeError:  # unhashable parameters
        return None
    if function is False:
        function = _PYTHON[key] = _build_python(kernel, count, parameters, math_ns)
    _PYTHON_LAST[kernel] = (count, parameters, function)
    return function


def _build_python(kernel: Callable, count: int, parameters: tuple, math_ns) -> Callable | None:
    try:
        graph, inputs, outputs = _trace(
            kernel, parameters, lambda g: _MathTrace(math_ns, g), [("f8", True)] * count
        )
    except Untraceable:
        return None
    names = {node.index: f"x{i}" for i, node in enumerate(inputs)}
    arguments = ", ".join(names.values())

    def body(unchecked: bool, indent: str) -> str:
        printer = _Printer(graph, outputs, names, "python")
        printer.unchecked = unchecked
        lines = printer.block((), outputs, indent, printer.names)
        results = ", ".join(printer.value(item, "f8", printer.names) for item in outputs)
        return "".join(f"{line}\n" for line in lines) + f"{indent}return [{results}]\n"

    source = f"def _checked({arguments}):\n" + body(False, "    ")
    if any(isinstance(node.op, tuple) and hasattr(node.op[2], "unchecked") for node in graph.nodes):
        source += (  # math.sqrt raises ValueError where the namespace's sqrt returns NaN
            f"\n\ndef kernel({arguments}):\n    try:\n"
            + body(True, "        ")
            + "    except ValueError:  # the checked form: NaN where math.sqrt raises\n"
            + f"        return _checked({arguments})\n"
        )
    else:
        source += "\n\nkernel = _checked\n"
    scope: dict[str, Any] = {"nan": math.nan, "inf": math.inf, "_sqrt": math.sqrt}
    for node in graph.nodes:
        if isinstance(node.op, tuple):
            scope[node.op[1]] = getattr(math_ns, node.op[1])
    exec(compile(source, f"<mecvoo kernel {kernel.__qualname__}>", "exec"), scope)
    function = scope["kernel"]
    function.source = source
    return function


# --- Python floats: straight-line Python, then a compiled scalar function ------------------------

#: Calls of one kernel on Python floats (in one process) after which its compiled scalar form
#: (:func:`_build_scalar`) replaces the straight-line Python, by what getting it costs. Measured
#: on 2 cores (AMD EPYC, shared): the compiled form saves about 3 us a call (``ecef_to_geodetic``
#: 7.3 -> 2.6 us); its machine code takes 0.02 s to load from numba's disk cache once numba runs
#: in the process, 1.1 s when numba must start first, and 1.4 to 2.2 s to compile. Each count
#: is about that cost divided by the saving (the ski-rental rule: switch once the calls have
#: lost as much time as switching costs), so a loop of calls never spends more than about twice
#: what the best choice in hindsight would have, and a few calls never start numba.
FLOAT_CALLS_TO_LOAD = 10_000
FLOAT_CALLS_TO_START = 300_000
FLOAT_CALLS_TO_COMPILE = 600_000


class FloatKernel:
    """How one kernel is evaluated on Python floats now, and the calls left before that changes.

    ``function(*inputs)`` returns the list of outputs (straight-line Python) while ``outputs``
    is 0; once compiled (``compiled``, the numba dispatcher), ``function(*inputs, out)`` writes
    the ``outputs`` values into a float64 array ``out`` of that size (which costs less than
    boxing a tuple of floats and converting it to an array).
    """

    __slots__ = (
        "calls",
        "compiled",
        "count",
        "function",
        "kernel",
        "outputs",
        "parameters",
        "source",
    )

    def __init__(self, kernel: Callable, count: int, parameters: tuple, function) -> None:
        self.kernel, self.count, self.parameters = kernel, count, parameters
        self.function = function
        self.outputs = 0
        self.compiled = None  # the numba dispatcher of the compiled form
        self.calls = FLOAT_CALLS_TO_LOAD if function is not None else 0
        self.source: str | None = None  # of the compiled scalar function, once traced

    def inline(self) -> tuple:
        """What :data:`FLOAT_COMPILED` holds of a compiled entry."""
        return (self.parameters, self.count, self.function, self.outputs)


_FLOAT: dict[tuple, FloatKernel] = {}
_FLOAT_LAST: dict[Callable, FloatKernel] = {}
_STARTED: list[bool] = []  # numba has compiled or loaded something in this process
#: kernel -> (parameters, count, function, outputs) of its last compiled form, for
#: ``_MathNamespace.blockwise`` to check inline (a tuple is the quickest to read)
FLOAT_COMPILED: dict[Callable, tuple] = {}


def float_kernel(kernel: Callable, count: int, parameters: tuple, math_ns) -> FloatKernel | None:
    """How ``kernel(*inputs, *parameters, math_ns)`` is evaluated on ``count`` Python floats;
    None if the tracer cannot follow the kernel.

    The kernel's straight-line Python (:func:`python_kernel`) until it has been called often
    enough for compiling to pay (:data:`FLOAT_CALLS_TO_LOAD`); then, where numba is installed,
    a compiled scalar function of the graph and printer of the batch loops, which agrees with
    the numpy path to round-off. The last entry of each kernel is checked first: comparing the
    parameters' tuple stops at their identity, which is much cheaper than hashing an Ellipsoid.
    """
    entry = _FLOAT_LAST.get(kernel)
    if entry is None or entry.parameters != parameters or entry.count != count:
        key = (kernel, count, parameters)
        try:
            entry = _FLOAT.get(key)
        except TypeError:  # unhashable parameters
            return None
        if entry is None:
            function = python_kernel(kernel, count, parameters, math_ns)
            entry = _FLOAT[key] = FloatKernel(kernel, count, parameters, function)
        _FLOAT_LAST[kernel] = entry
        if entry.outputs:
            FLOAT_COMPILED[kernel] = entry.inline()
    calls = entry.calls
    if calls:
        entry.calls = calls - 1
        if calls == 1:
            _promote(entry)
    return entry if entry.function is not None else None


def forget_float_kernels() -> None:
    """Forget how each kernel is evaluated on floats and how often it was called (tests and
    benchmarks: the next calls start again from the straight-line Python)."""
    with _LOCK:
        _FLOAT.clear()
        _FLOAT_LAST.clear()
        FLOAT_COMPILED.clear()
        for route in _ROUTES:
            route.known = None


class FloatRoute:
    """A public function whose numeric work is one ``ns.blockwise(kernel, inputs, *parameters)``
    call, declared so that its ``accepts`` wrapper can call the kernel's compiled scalar form
    itself once there is one (:func:`float_route`).

    The wrapper's fast lane (every argument a finite Python float in its domain, or its
    default) then skips the function's body, :func:`~mecvoo._backend.namespaces.namespace` and
    the ``blockwise`` lookup: ``ecef_to_geodetic`` on 3 floats costs the lane's type tests, one
    array and the compiled call (about 1.5 us instead of 3). Until the kernel is compiled, and
    for parameters other than the ones it was compiled for, the lane calls the function as
    before and, once :data:`FLOAT_COMPILED` holds the kernel's compiled form for that call's
    parameters, keeps it in :attr:`known` (``(function, outputs, *variable parameters)``,
    checked by identity).

    ``inputs`` are the function's parameters whose floats are the kernel's inputs, in order (a
    :class:`~mecvoo._backend.arguments.Components` parameter gives its components);
    ``parameters`` are the kernel's parameters, each the name of one of the function's
    parameters (variable) or of a module-level object (constant, e.g. a finishing kernel).
    """

    __slots__ = (
        "constants", "inputs", "kernel", "known", "module", "name", "parameters", "shape",
    )  # fmt: skip

    def __init__(
        self, kernel: str, inputs: Sequence[str], parameters: Sequence[str], shape: tuple = ()
    ) -> None:
        self.name = kernel
        self.inputs, self.parameters = tuple(inputs), tuple(parameters)
        self.shape = tuple(shape)  # of the result (the kernel's outputs reshaped), () if flat
        self.kernel = self.constants = self.module = None
        self.known: tuple | None = None
        _ROUTES.append(self)

    def variable(self, names: Sequence[str]) -> tuple[str, ...]:
        """The kernel parameters that are the function's parameters ``names``."""
        return tuple(name for name in self.parameters if name in names)

    def learn(self, count: int, *variable: Any) -> None:
        """After a call that took the body: keep the kernel's compiled form if it is the one
        for this call's parameters (``variable``: the values of :meth:`variable`'s names)."""
        if self.kernel is None:
            scope = sys.modules[self.module].__dict__
            self.kernel = scope[self.name]
            self.constants = {name: scope[name] for name in self.parameters if name in scope}
        entry = FLOAT_COMPILED.get(self.kernel)
        if entry is None or entry[1] != count:
            return
        values = iter(variable)
        parameters = tuple(
            self.constants[name] if name in self.constants else next(values)
            for name in self.parameters
        )
        if entry[0] == parameters:
            self.known = (entry[2], entry[3], *variable)


_ROUTES: list[FloatRoute] = []


def float_route(
    kernel: str, inputs: Sequence[str], parameters: Sequence[str] = (), shape: tuple = ()
) -> Callable:
    """Declare a public function's :class:`FloatRoute` (apply it under ``accepts``)::

        @accepts(r_ecef=POSITION, model=ELLIPSOID)
        @float_route("_geodetic_components", inputs=["r_ecef"], parameters=["model"])
        def ecef_to_geodetic(r_ecef, model=WGS84): ...

    The kernel and constant parameters are looked up by name in the function's module at the
    first call (they may be defined after it). ``shape`` reshapes the outputs, e.g. ``(3, 3)``
    for a matrix computed by ``blockwise_matrix``. The route must say what the body does: the
    tests compare every routed function with its body on the compiled path.
    """

    def declare(function: Callable) -> Callable:
        route = FloatRoute(kernel, inputs, parameters, shape)
        route.module = function.__module__
        function.__mecvoo_float_route__ = route
        return function

    return declare


def _promote(entry: FloatKernel) -> None:
    """The calls of ``entry`` have run out: compile its scalar function if that pays now, else
    count down to when it will (:data:`FLOAT_CALLS_TO_LOAD` and the two counts after it)."""
    import importlib.util

    if importlib.util.find_spec("numba") is None:
        return
    with _LOCK:
        if entry.source is None:
            from mecvoo._backend.namespaces import NUMPY

            entry.source = _scalar_source(entry, NUMPY) or ""
            cached = bool(entry.source) and _machine_code_cached(entry.source)
            if entry.source and not (cached and _STARTED):
                later = FLOAT_CALLS_TO_START if cached else FLOAT_CALLS_TO_COMPILE
                entry.calls = max(1, later - FLOAT_CALLS_TO_LOAD)
                return
        if entry.source and not entry.outputs:
            compiled = _build_scalar(entry.source, entry.count)
            if compiled is not None:
                entry.compiled, entry.function, entry.outputs = compiled
                FLOAT_COMPILED[entry.kernel] = entry.inline()


def _scalar_source(entry: FloatKernel, numpy_ns) -> str | None:
    """The module of the kernel's compiled scalar function ``scalar(x0, ..., out)``: the kernel
    traced with the numpy namespace on float64 scalars, printed as the per-point function of
    the vectorised loops is (:func:`_exact_function`: the rare branches in ``if`` blocks)."""
    signature = [("f8", True)] * entry.count
    try:
        graph, inputs, outputs = _trace(
            entry.kernel, entry.parameters, lambda g: _numpy_tracer(numpy_ns, g), signature
        )
    except Untraceable:
        return None
    printer = _Printer(graph, outputs, _input_names(inputs, "x", "x"), "numba")
    body = printer.block((), outputs, "    ", printer.names)
    stores = [
        f"    out[{row}] = {printer.value(item, 'f8', printer.names)}"
        for row, item in enumerate(outputs)
    ]
    arguments = ", ".join([*(f"x{i}" for i in range(len(inputs))), "out"])
    kernel = entry.kernel
    return (
        f"# generated by mecvoo._fast_kernels from {kernel.__module__}.{kernel.__qualname__}\n"
        f"# parameters: {', '.join(map(_describe, entry.parameters))}\n"
        f"# outputs: {len(outputs)}\nimport numpy as np\n\n\n"
        f"def scalar({arguments}):\n" + "".join(f"{line}\n" for line in body + stores)
    )


def _build_scalar(source: str, count: int):
    """The module's ``scalar`` compiled by numba for ``count`` float64 and a float64 array
    (loaded from numba's disk cache if it is there; no other signature is compiled later: an
    int argument is converted), with its number of outputs; None if numba cannot compile it."""
    import numba

    scope = _load(source)
    options = {"error_model": "numpy", "nogil": True}
    function = numba.njit(cache=scope["__file__"] is not None, **options)(scope["scalar"])
    try:
        function.compile((*(numba.float64,) * count, numba.float64[::1]))
    except numba.core.errors.NumbaError:  # pragma: no cover - the straight-line Python stays
        return None
    function.disable_compile()
    function.source = source
    _STARTED.append(True)
    outputs = int(source.split("# outputs: ", 1)[1].split("\n", 1)[0])
    # the compiled signature's own entry point: the same machine code, called without the
    # dispatcher's search by argument types (0.5 us instead of 0.8 us for 3 floats)
    (overload,) = function.overloads.values()
    return function, getattr(overload, "entry_point", function), outputs


def _machine_code_cached(source: str) -> bool:
    """Whether numba's disk cache holds machine code of a generated module (its index file is
    written next to the module's source, in ``__pycache__``)."""
    path = _source_path(source)
    if path is None or not path.exists():
        return False
    return any((path.parent / "__pycache__").glob(f"{path.stem}.*.nbi"))


# --- numba loops over a batch --------------------------------------------------------------------

_COMPILED: dict[tuple, Any] = {}
_LOCK = threading.Lock()


def compiled_batch(kernel: Callable, inputs: Sequence, parameters: tuple, numpy_ns):
    """``numpy_ns.blockwise(kernel, inputs, *parameters)`` as one compiled loop, or None when
    the compiled path does not apply (numba missing, a small batch, another dtype, a kernel
    the tracer cannot follow)."""
    from mecvoo import _fast

    if not _fast.available():
        return None
    signature, shape = _signature(inputs)
    if signature is None or math.prod(shape) < COMPILED_MIN_SIZE:
        return None
    key = (kernel, parameters, signature)
    try:
        loop = _COMPILED.get(key)
    except TypeError:  # unhashable parameters
        return None
    if loop is None:
        with _LOCK:
            loop = _COMPILED.get(key)
            if loop is None:
                loop = _build_loop(kernel, parameters, signature, numpy_ns)
                _COMPILED[key] = loop
    if loop is False:
        return None
    run, count = loop
    size = math.prod(shape)
    arguments = []
    for item, (code, scalar) in zip(inputs, signature, strict=True):
        if scalar:
            value = item[()] if isinstance(item, np.ndarray) else item
            arguments.append(np.float32(value) if code == "f4" else value)
        elif item.shape == shape:
            arguments.append(item.reshape(-1))
        else:
            arguments.append(np.broadcast_to(item, shape).reshape(-1))
    dtype = np.result_type(*inputs, 1.0)
    out = np.empty((count, size), dtype)
    _run_threaded(run, arguments, out, size)
    return out.reshape((count, *shape))


_POOL: list = []


def _threads() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


def _run_threaded(run, arguments: list, out: np.ndarray, size: int) -> None:
    """``run(*arguments, out, start, stop)`` over [0, size), split between the cores' threads
    when each gets at least :data:`POINTS_PER_THREAD` points (the loop releases the GIL)."""
    threads = max(1, min(_threads(), size // POINTS_PER_THREAD))
    if threads == 1:
        run(*arguments, out, 0, size)
        return
    if not _POOL:
        with _LOCK:
            if not _POOL:
                from concurrent.futures import ThreadPoolExecutor

                _POOL.append(ThreadPoolExecutor(_threads(), thread_name_prefix="mecvoo"))
    bounds = [size * k // threads for k in range(threads + 1)]
    shares = list(itertools.pairwise(bounds))
    futures = [_POOL[0].submit(run, *arguments, out, *share) for share in shares[1:]]
    run(*arguments, out, *shares[0])  # this thread takes the first share
    for future in futures:
        future.result()


def _signature(inputs: Sequence) -> tuple[tuple | None, tuple]:
    """Per input (dtype code, scalar) and the broadcast shape; None if an input is not a
    float64/float32 numpy array or a float. Python floats are weak (NEP 50): float32 when
    every array is float32."""
    signature = []
    shapes = []
    for item in inputs:
        if isinstance(item, np.ndarray):
            if item.dtype not in _FLOAT_TYPES:
                return None, ()
            code = "f4" if item.dtype == np.float32 else "f8"
            signature.append((code, item.ndim == 0))
            shapes.append(item.shape)
        elif isinstance(item, np.float32):
            signature.append(("f4", True))
        elif isinstance(item, np.float64):
            signature.append(("f8", True))
        elif type(item) is float:
            signature.append((None, True))
        else:
            return None, ()
    try:
        shape = np.broadcast_shapes(*shapes)
    except ValueError:
        return None, ()
    strong = [code for code, _ in signature if code is not None]
    weak = "f4" if strong and all(code == "f4" for code in strong) else "f8"
    return tuple((code or weak, scalar) for code, scalar in signature), shape


def _build_loop(kernel, parameters, signature, numpy_ns):
    import numba

    try:
        graph, inputs, outputs = _trace(
            kernel, parameters, lambda g: _numpy_tracer(numpy_ns, g), signature
        )
    except Untraceable:
        return False
    plan = _VectorPlan.of(graph, inputs, outputs)
    out_dtype = "f4" if all(dtype == "f4" for dtype, _ in signature) else "f8"
    if plan is None:
        printer = _Printer(graph, outputs, _input_names(inputs, "s", "x"), "numba")
        code = _exact_loop(printer, inputs, outputs, out_dtype)
    else:
        printer = _Printer(graph, outputs, _input_names(inputs, "x", "x"), "numba")
        code = _exact_function(printer, inputs, outputs, out_dtype) + plan.loop(printer)
    described = ", ".join(map(_describe, parameters))
    header = (
        f"# generated by mecvoo._fast_kernels from {kernel.__module__}.{kernel.__qualname__}\n"
        f"# parameters: {described}\n# inputs (dtype, scalar): {signature!r}\n"
    )
    if plan is not None:  # numba's cache does not see a change of _fast_math: the hash does
        header += f"# mecvoo._fast_math {_fast_math_digest()}\n"
        header += "from mecvoo import _fast_math as _fm\n"
    constants = sorted(printer.globals.items())
    source = (
        header
        + "import numpy as np\n\n"
        + "".join(f"{name} = np.float32({float(value)!r})\n" for name, value in constants)
        + "\n"
        + code
    )
    scope = _load(source)
    options = {"error_model": "numpy", "nogil": True}
    cache = scope["__file__"] is not None
    if "exact" in scope and not hasattr(scope["exact"], "py_func"):  # compiled once per module
        scope["exact"] = numba.njit(cache=cache, **options)(scope["exact"])
    run = numba.njit(cache=cache, **options)(scope["run"])
    run.source = source
    run.vectorised = plan is not None
    _STARTED.append(True)
    return run, len(outputs)


def _input_names(inputs: list, scalar: str, array: str) -> dict:
    """node index -> variable name of each input: ``s0`` or ``x0`` by position."""
    return {node.index: f"{scalar if node.scalar else array}{i}" for i, node in enumerate(inputs)}


def _arguments(inputs: list) -> list[str]:
    """The loop's parameters: scalars as they are, arrays as ``a0``, ``a1`` ..."""
    return [f"s{i}" if node.scalar else f"a{i}" for i, node in enumerate(inputs)]


def _exact_loop(printer: _Printer, inputs: list, outputs: list, out_dtype: str) -> str:
    """``run``: the kernel's every operation per point, its rare branches in ``if`` blocks."""
    known = printer.names
    hoisted = printer.block((), outputs, "    ", known, hoisted=True)
    body = printer.block((), outputs, "        ", known, hoisted=False)
    loads = [f"        x{i} = a{i}[j]" for i, node in enumerate(inputs) if not node.scalar]
    stores = [
        f"        out[{row}, j] = {printer.value(item, out_dtype, known)}"
        for row, item in enumerate(outputs)
    ]
    return (
        f"\ndef run({', '.join([*_arguments(inputs), 'out', 'start', 'stop'])}):\n"
        + "".join(f"{line}\n" for line in hoisted)
        + "    for j in range(np.uint64(start), np.uint64(stop)):  # unsigned: no wraparound\n"
        + "".join(f"{line}\n" for line in loads + body + stores)
    )


def _exact_function(printer: _Printer, inputs: list, outputs: list, out_dtype: str) -> str:
    """``exact``: the kernel on one point, as :func:`_exact_loop` computes it (the C library's
    functions, the rare branches in ``if`` blocks), returning the tuple of its outputs."""
    known = printer.names
    body = printer.block((), outputs, "    ", known)
    results = ", ".join(printer.value(item, out_dtype, known) for item in outputs)
    arguments = ", ".join(f"x{i}" for i in range(len(inputs)))
    return (
        f"\ndef exact({arguments}):\n"
        + "".join(f"{line}\n" for line in body)
        + f"    return ({results},)\n"
    )


_DIGEST: list[str] = []


def _fast_math_digest() -> str:
    """A hash of mecvoo._fast_math's source (read once)."""
    if not _DIGEST:
        source = Path(__file__).with_name("_fast_math.py").read_bytes()
        _DIGEST.append(hashlib.sha256(source).hexdigest()[:16])
    return _DIGEST[0]


def _describe(parameter) -> str:
    """A parameter as the generated source's comment shows it (no addresses: the source must be
    the same in every process for numba's cache to find it)."""
    if callable(parameter) and hasattr(parameter, "__qualname__"):
        return f"{parameter.__module__}.{parameter.__qualname__}"
    return repr(parameter)


def cache_directory() -> Path | None:
    """Where generated loop sources (and numba's cache of them) are kept: ``MECVOO_CACHE_DIR``,
    else ``$XDG_CACHE_HOME/mecvoo`` or ``~/.cache/mecvoo``, else the temporary directory; None if
    none is writable (the loops are then compiled in every process)."""
    candidates = []
    if os.environ.get("MECVOO_CACHE_DIR"):
        candidates.append(Path(os.environ["MECVOO_CACHE_DIR"]))
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    candidates += [Path(base) / "mecvoo", Path(tempfile.gettempdir()) / "mecvoo-cache"]
    for directory in candidates:
        kernels = directory / "kernels"
        try:
            kernels.mkdir(parents=True, exist_ok=True)
        except OSError:
            continue
        if os.access(kernels, os.W_OK):
            return kernels
    return None


def _source_path(source: str) -> Path | None:
    """Where :func:`_load` writes a generated module: named by its content's hash."""
    directory = cache_directory()
    if directory is None:
        return None
    return directory / f"kernel_{hashlib.sha256(source.encode()).hexdigest()[:24]}.py"


def _load(source: str) -> dict:
    """Execute a generated module from a file named by its content's hash, so that numba can
    cache its compiled code between processes (the file is written once and never changed)."""
    digest = hashlib.sha256(source.encode()).hexdigest()[:24]
    path = _source_path(source)
    if path is not None:
        if not path.exists() or path.read_text() != source:
            temporary = path.with_suffix(f".{os.getpid()}.tmp")
            try:
                temporary.write_text(source)
                os.replace(temporary, path)
            except OSError:
                path = None
    filename = str(path) if path is not None else f"<mecvoo kernel {digest}>"
    # numba finds a cached loop's globals by importing its module: register it
    name = f"mecvoo._fast_kernels.generated_{digest}"
    module = sys.modules.get(name)
    if module is None:
        module = types.ModuleType(name)
        module.__file__ = str(path) if path is not None else None
        exec(compile(source, filename, "exec"), module.__dict__)
        sys.modules[name] = module
    return module.__dict__
