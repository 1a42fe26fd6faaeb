"""Compiled functions of sympy expressions, with their exact Jacobians.

:func:`compile_function` turns a list of sympy expressions into one Python function (on the
``math`` module for numbers, or on numpy for batches) and, given the variables to
differentiate by, returns their Jacobian as well. The Jacobian is exact -- no finite
differences -- but it is not obtained by differentiating each output expression symbolically,
which for the equations of motion of an aircraft (atan2, an atmosphere in layers, the solved
``alpha_dot`` terms) yields expressions hundreds of times larger than the function itself.
Instead the function is first written as a straight-line program of common subexpressions
(``sympy.cse``), and each line is differentiated by the chain rule in turn, in the same
program (forward-mode differentiation of the program, as in A. Griewank and A. Walther,
*Evaluating Derivatives*, 2nd ed., SIAM 2008, ch. 3): the Jacobian costs a small multiple of
the function.
"""

from __future__ import annotations

import hashlib
import importlib.util
import itertools
import math
import os
from collections.abc import Callable, Sequence
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter

__all__ = ["cached_function", "code_version", "compile_function", "lambdify"]


class _ExactFloats:
    """Print a double-precision sympy Float as Python's ``repr`` of the double: the shortest
    literal that reads back as the same number. sympy prints 15 significant digits, which for
    9 in 10 doubles reads back as a neighbour (1/216.65 = 0.004615739672282483 is printed
    0.00461573967228248): the generated code would compute with constants up to 5e-16 off."""

    def _print_Float(self, expr: sp.Float) -> str:
        value = float(expr)
        if expr._prec == 53 and math.isfinite(value) and sp.Float(value)._mpf_ == expr._mpf_:
            return repr(value)
        return super()._print_Float(expr)


class _MathPrinter(_ExactFloats, PythonCodePrinter):
    """Python code on the math module (``math.sin``); Piecewise as conditional expressions."""


class _NumPyPrinter(_ExactFloats, NumPyPrinter):
    """Python code on numpy (``numpy.sin``)."""


def _printer(module: str, **settings: Any):
    if module == "math":
        return _MathPrinter({"fully_qualified_modules": True, "standard": "python3", **settings})
    return _NumPyPrinter({"fully_qualified_modules": True, **settings})


def lambdify(arguments: Sequence, expressions: Any, module: str, **options: Any) -> Callable:
    """``sympy.lambdify`` on the ``math`` or ``numpy`` module with the printer settings
    lambdify uses by default, but constants printed exactly (:class:`_ExactFloats`)."""
    printer = _printer(module, fully_qualified_modules=False, inline=True,
                       allow_unknown_functions=True, user_functions={})  # fmt: skip
    return sp.lambdify(arguments, expressions, modules=module, printer=printer, **options)


def compile_function(
    expressions: Sequence[sp.Expr],
    arguments: Sequence[sp.Symbol],
    wrt: Sequence[sp.Symbol] | None = None,
    module: str = "math",
    name: str = "function",
    jit: bool = False,
    digest: str | None = None,
) -> Callable:
    """``f(*arguments) -> values`` or, with ``wrt``, ``-> (values, jacobian)``.

    ``values`` is a list of the expressions' values and ``jacobian[i][j]`` the derivative of
    expression ``i`` by ``wrt[j]`` (numbers or, for ``module="numpy"``, arrays that broadcast
    against the arguments; entries that are identically zero are the number 0).

    With ``jit=True`` (``module="math"``; where numba is installed) the function is compiled
    by numba and returns arrays ``values`` (n,) and ``jacobian`` (n, len(wrt)); its source is
    written to mecvoo's cache folder (:func:`cache_folder`) and imported from there, so that
    numba caches the machine code on disk and a new process loads it instead of compiling.
    ``digest`` names the program on disk (:func:`cached_function` gives it; by default it is
    a hash of the expressions), and a program without numba is written there too.
    """
    if jit and module != "math":
        raise ValueError("jit=True compiles the math-module version")
    if jit and _numba_available() and digest is None:
        # the generated program's text depends on set orders (hash randomisation); the
        # expressions' srepr does not: it names the cached module
        key = sp.srepr((tuple(expressions), tuple(arguments), tuple(wrt or ())))
        digest = hashlib.sha1(f"{name}:{key}".encode()).hexdigest()[:20]
        cached = _load_cached(name, digest)
        if cached is not None:
            return cached
    printer = _printer(module)
    counter = itertools.count()  # local: the same expressions give the same source
    replacements, reduced = sp.cse(list(expressions), symbols=_fresh_symbols())
    lines = []
    variables = list(wrt or ())
    index = {symbol: j for j, symbol in enumerate(variables)}
    # derivative[symbol] = {j: code name of d symbol / d wrt[j]} for the nonzero ones
    derivative: dict[sp.Symbol, dict[int, str]] = {v: {index[v]: "1.0"} for v in variables}

    def differentiate(expression: sp.Expr, target: str) -> dict[int, str]:
        if isinstance(expression, (sp.logic.boolalg.Boolean, sp.core.relational.Relational)):
            return {}  # a condition (of a Piecewise): no derivative
        terms: dict[int, list[str]] = {}
        for atom in sorted(expression.free_symbols, key=str):  # a reproducible source
            chain = derivative.get(atom)
            if not chain:
                continue
            partial = sp.diff(expression, atom)
            if partial == 0:
                continue
            partial_name = f"_p{next(counter)}"
            lines.append(f"    {partial_name} = {printer.doprint(partial)}")
            for j, through in chain.items():
                terms.setdefault(j, []).append(
                    partial_name if through == "1.0" else f"{partial_name} * {through}"
                )
        names = {}
        for j, parts in terms.items():
            names[j] = f"{target}_d{j}"
            lines.append(f"    {names[j]} = {' + '.join(parts)}")
        return names

    for symbol, expression in replacements:
        lines.append(f"    {symbol} = {printer.doprint(expression)}")
        if variables:
            found = differentiate(expression, str(symbol))
            if found:
                derivative[symbol] = found
    outputs, rows = [], []
    for i, expression in enumerate(reduced):
        lines.append(f"    _out{i} = {printer.doprint(expression)}")
        outputs.append(f"_out{i}")
        if variables:
            found = differentiate(expression, f"_out{i}")
            rows.append("[" + ", ".join(found.get(j, "0") for j in range(len(variables))) + "]")
    names = [printer.doprint(argument) for argument in arguments]
    if jit and _numba_available():
        return _jitted(name, digest, names, lines, outputs, rows, len(variables))
    body = "\n".join(lines)
    result = f"[{', '.join(outputs)}]"
    if variables:
        result = f"({result}, [{', '.join(rows)}])"
    source = f"def {name}({', '.join(names)}):\n{body}\n    return {result}\n"
    folder = cache_folder() if digest is not None else None
    if folder is not None:
        module_source = f"import math\nimport numpy\n\n\n{source}"
        function = getattr(_write_module(folder, name, digest, module_source), name)
    else:
        scope: dict[str, Any] = {"math": __import__("math"), "numpy": np}
        exec(compile(source, f"<mecvoo compiled {name}>", "exec"), scope)
        function = scope[name]
    function.source = source
    return function


def cached_function(
    build: Callable[[], tuple[Sequence[sp.Expr], Sequence[sp.Symbol], Sequence[sp.Symbol] | None]],
    key: str,
    *,
    module: str = "math",
    name: str = "function",
    jit: bool = False,
) -> Callable:
    """:func:`compile_function` of ``build() -> (expressions, arguments, wrt)``, kept on disk
    under ``key``; a new process that finds the program there neither calls ``build`` nor
    differentiates anything.

    ``key`` says what determines the expressions (for an aircraft: its model's structure and
    which function); mecvoo's own source (:func:`code_version`) is part of the name on disk,
    so that a changed mecvoo never loads a program an older one wrote.
    """
    numbered = jit and _numba_available()
    identity = f"{name}:{module}:{numbered}:{key}:{code_version()}"
    digest = hashlib.sha1(identity.encode()).hexdigest()[:20]
    folder = cache_folder()
    path = None if folder is None else folder / f"{_module_name(name, digest)}.py"
    if path is not None and path.exists():
        if numbered:
            return _load_cached(name, digest)
        function = getattr(_import(folder, path.stem), name)
        function.source = path.read_text()
        return function
    expressions, arguments, wrt = build()
    return compile_function(expressions, arguments, wrt, module, name, jit,
                            digest=digest if folder is not None else None)  # fmt: skip


@lru_cache(maxsize=1)
def code_version() -> str:
    """A hash of mecvoo's Python sources: part of the name of every program on disk."""
    root = Path(__file__).resolve().parent
    digest = hashlib.sha1()
    for path in sorted(root.rglob("*.py")):
        digest.update(str(path.relative_to(root)).encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def _write_module(folder: Path, name: str, digest: str, source: str) -> Any:
    """Write a generated program as a module of the cache folder (atomically: another
    process never reads half a file) and import it."""
    module_name = _module_name(name, digest)
    path = folder / f"{module_name}.py"
    temporary = folder / f"{module_name}.{os.getpid()}.tmp"
    temporary.write_text(source)
    os.replace(temporary, path)
    return _import(folder, module_name)


def _numba_available() -> bool:
    from mecvoo import _fast

    return _fast.available()


def cache_folder() -> Path | None:
    """Where mecvoo keeps generated code for numba's disk cache: ``$MECVOO_CACHE_DIR``, else
    ``$XDG_CACHE_HOME/mecvoo`` or ``~/.cache/mecvoo``; None if it cannot be written."""
    root = os.environ.get("MECVOO_CACHE_DIR")
    if root is None:
        base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
        root = os.path.join(base, "mecvoo")
    folder = Path(root) / "codegen"
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None
    return folder if os.access(folder, os.W_OK) else None


def _module_name(name: str, digest: str) -> str:
    return f"mecvoo_codegen_{name}_{digest}"


def _import(folder: Path, module_name: str) -> Any:
    """Import a generated module from the cache folder by its name, as numba's disk cache
    will in a new process (the folder goes on ``sys.path``)."""
    import sys

    if str(folder) not in sys.path:
        sys.path.append(str(folder))
    return importlib.import_module(module_name)


def _load_cached(name: str, digest: str) -> Callable | None:
    folder = cache_folder()
    if folder is None or not (folder / f"{_module_name(name, digest)}.py").exists():
        return None
    import numba

    return numba.njit(cache=True)(getattr(_import(folder, _module_name(name, digest)), name))


def _jitted(name: str, digest: str, names: list[str], lines: list[str], outputs, rows,
            n_wrt: int):  # fmt: skip
    """The numba function of the program: arrays out, source on disk so the cache works."""
    import numba

    body = [f"    values = numpy.empty({len(outputs)})"]
    body += lines
    body += [f"    values[{i}] = {out}" for i, out in enumerate(outputs)]
    result = "values"
    if n_wrt:
        body.append(f"    jacobian = numpy.zeros(({len(outputs)}, {n_wrt}))")
        for i, row in enumerate(rows):
            for j, entry in enumerate(row.strip("[]").split(", ")):
                if entry != "0":
                    body.append(f"    jacobian[{i}, {j}] = {entry}")
        result = "values, jacobian"
    source = (
        "import math\nimport numpy\n\n\n"
        f"def {name}({', '.join(names)}):\n" + "\n".join(body) + f"\n    return {result}\n"
    )
    folder = cache_folder()
    if folder is None:  # no disk cache: compile in memory
        scope: dict[str, Any] = {}
        exec(compile(source, f"<mecvoo compiled {name}>", "exec"), scope)
        return numba.njit(scope[name])
    return numba.njit(cache=True)(getattr(_write_module(folder, name, digest, source), name))


def _fresh_symbols():
    for k in itertools.count():
        yield sp.Symbol(f"_x{k}")
