"""mecvoo._codegen: compiled functions with exact Jacobians, and programs kept on disk.

The Jacobian is checked against sympy's own derivative of the expressions (an independent
route: symbolic differentiation of the whole expression, not the chain rule through the
common-subexpression program); the disk cache is checked by what it does (a second process
finds the program and never builds the expressions again).
"""

import inspect
import math
import os
import re
import subprocess
import sys
import textwrap

import numpy as np
import pytest
import sympy as sp

from mecvoo import _codegen

x, y, z = sp.symbols("x y z", real=True)
EXPRESSIONS = [sp.sin(x) * sp.exp(y) + z**2, sp.atan2(y, x) * sp.sqrt(x**2 + y**2 + 1)]
ARGUMENTS = (x, y, z)
WRT = (x, y)


def _reference(point):
    values = [float(e.subs(dict(zip(ARGUMENTS, point, strict=True)))) for e in EXPRESSIONS]
    jacobian = [
        [float(sp.diff(e, v).subs(dict(zip(ARGUMENTS, point, strict=True)))) for v in WRT]
        for e in EXPRESSIONS
    ]
    return values, jacobian


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("MECVOO_CACHE_DIR", str(tmp_path))
    return tmp_path / "codegen"


def test_the_jacobian_is_sympys_derivative():
    function = _codegen.compile_function(EXPRESSIONS, ARGUMENTS, WRT, "math", "probe")
    point = (0.7, -0.3, 1.9)
    values, jacobian = function(*point)
    expected_values, expected_jacobian = _reference(point)
    np.testing.assert_allclose(values, expected_values, rtol=1e-15)
    np.testing.assert_allclose(jacobian, expected_jacobian, rtol=1e-14)


def test_a_cached_program_is_written_once_and_found_without_building(cache):
    calls = []

    def build():
        calls.append(1)
        return EXPRESSIONS, ARGUMENTS, WRT

    first = _codegen.cached_function(build, "probe key", module="numpy", name="probe_numpy")
    assert calls == [1]
    assert len(list(cache.glob("mecvoo_codegen_probe_numpy_*.py"))) == 1
    x_values = np.linspace(0.1, 1.0, 5)
    values, jacobian = first(x_values, 0.2, 3.0)
    for k, xv in enumerate(x_values):
        expected_values, expected_jacobian = _reference((xv, 0.2, 3.0))
        np.testing.assert_allclose([v[k] for v in values], expected_values, rtol=1e-15)
        np.testing.assert_allclose(np.broadcast_to(jacobian[0][0], x_values.shape)[k],
                                   expected_jacobian[0][0], rtol=1e-14)  # fmt: skip

    def refuse():
        raise AssertionError("the program is on disk: build must not be called")

    second = _codegen.cached_function(refuse, "probe key", module="numpy", name="probe_numpy")
    assert second(0.5, 0.2, 3.0)[0] == first(0.5, 0.2, 3.0)[0]
    _codegen.cached_function(build, "another key", module="numpy", name="probe_numpy")
    assert calls == [1, 1], "another key is another program"


def test_a_new_process_loads_the_program_from_disk(cache):
    _codegen.cached_function(lambda: (EXPRESSIONS, ARGUMENTS, WRT), "process key", name="probe")
    script = textwrap.dedent(
        """
        from mecvoo import _codegen

        def refuse():
            raise SystemExit("built again")

        f = _codegen.cached_function(refuse, "process key", name="probe")
        print(repr(f(0.7, -0.3, 1.9)[0][0]))
        """
    )
    environment = {**os.environ, "MECVOO_CACHE_DIR": str(cache.parent)}
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          env=environment, check=False)  # fmt: skip
    assert done.returncode == 0, done.stderr + done.stdout
    assert float(done.stdout) == pytest.approx(math.sin(0.7) * math.exp(-0.3) + 1.9**2, rel=1e-15)


def test_the_code_version_names_the_sources():
    version = _codegen.code_version()
    assert len(version) == 16 and int(version, 16) >= 0
    assert _codegen.code_version() == version


# --- constants in generated code ---------------------------------------------------------------

#: doubles that sympy's 15-digit printing misses (it prints 1/216.65 as 0.00461573967228248), the
#: extremes, and random doubles over 40 decades
CONSTANTS = [
    1 / 216.65,  # the ISA's 11-20 km layer, 1/T [1/K]
    9.80665 * 0.0289644 / 8.31446,  # g0 M / R* [K/m]
    -0.1,
    5e-324,
    2.2250738585072014e-308,
    1.7976931348623157e308,
    *np.random.default_rng(3).uniform(1.0, 10.0, 200) * 10.0 ** np.arange(-20, 20).repeat(5),
]


@pytest.mark.parametrize("module", ["math", "numpy"])
def test_generated_code_computes_with_the_very_doubles_of_the_expressions(module):
    x = sp.Symbol("x")
    missed = [c for c in CONSTANTS if float(sp.lambdify([x], sp.Float(c) * x, module)(1.0)) != c]
    assert len(missed) > len(CONSTANTS) // 2  # what sympy's printer does, for the record
    for c in CONSTANTS:
        assert float(_codegen.lambdify([x], sp.Float(c) * x, module)(1.0)) == c, c
    program = _codegen.compile_function([sp.Float(c) * x for c in CONSTANTS], [x], module=module)
    assert [float(v) for v in program(1.0)] == CONSTANTS


def test_a_float_of_more_than_double_precision_keeps_its_digits():
    x = sp.Symbol("x")
    third = sp.Float("0.333333333333333333333333333333", 30)
    source = inspect.getsource(_codegen.lambdify([x], third * x, "math"))
    assert "0.333333333333333333333333333333" in source


def test_the_bundled_aircraft_s_model_reads_its_constants_exactly():
    from mecvoo.aircraft import load_aircraft
    from mecvoo.flight_model import flight_model

    model = flight_model(load_aircraft("airbus_course"))
    source = inspect.getsource(model.compile().scalar)
    literals = {float(t) for t in re.findall(r"(?<![\w.])\d+\.\d*(?:e[-+]?\d+)?", source)}
    floats = {abs(float(f)) for e in model.rhs for f in e.atoms(sp.Float)}
    assert 1 / 216.65 in floats  # the ISA's layers are in the equations
    assert floats <= literals, sorted(floats - literals)[:5]
