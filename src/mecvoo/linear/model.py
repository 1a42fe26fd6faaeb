"""The linear model ``x' = A x + B u``, ``y = C x + D u`` of a flight condition.

A :class:`LinearModel` holds its matrices with the names of its states, inputs and outputs,
the axes its body-axis components are taken in (``"body"`` or ``"stability"``), the reference
condition it was linearised about, and which derivatives were assumed zero. Its
:meth:`~LinearModel.longitudinal` and :meth:`~LinearModel.lateral` parts, its
:meth:`~LinearModel.to_form` (Etkin's or the course's states) and :meth:`~LinearModel.to_axes`
are exact changes of variables (see :mod:`mecvoo.linear.states`). Matrices are numpy arrays,
or sympy matrices when the data are symbols.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property
from itertools import repeat
from typing import TYPE_CHECKING, Any

import numpy as np
import sympy as sp
from sympy.matrices import MatrixBase

from mecvoo.linear import states as _states
from mecvoo.linear.states import FORMS, LATERAL, LONGITUDINAL, Reference

if TYPE_CHECKING:
    import control
    from scipy import signal

    from mecvoo.linear.modes import Modes
    from mecvoo.linear.responses import TransferFunction

__all__ = ["LinearModel"]

_LONGITUDINAL_INPUTS = frozenset({"de", "delta_e", "dT", "delta_T", "throttle", "thrust"})
_LATERAL_INPUTS = frozenset({"da", "delta_a", "dr", "delta_r"})


def _as_matrix(value: Any, name: str, shape: tuple[int, int]):
    if isinstance(value, MatrixBase):
        matrix = sp.Matrix(value)
        if matrix.free_symbols or any(isinstance(e, sp.Basic) and not e.is_Number for e in matrix):
            if matrix.shape != shape:
                raise ValueError(f"{name} must have shape {shape}, got {matrix.shape}")
            return matrix
        value = np.array(matrix.evalf(), dtype=float)
    try:
        array = np.array(value, dtype=float)
    except (TypeError, ValueError):
        array = np.array(value, dtype=object)
        if array.shape != shape:
            raise ValueError(f"{name} must have shape {shape}, got {array.shape}") from None
        return sp.Matrix(array.tolist())
    if array.size == 0 and 0 in shape:
        return array.reshape(shape)
    if array.shape != shape:
        raise ValueError(f"{name} must have shape {shape}, got {array.shape}")
    if not np.isfinite(array).all():
        raise ValueError(f"{name} must be finite, got {array!r}")
    return array


def _names(values: Sequence[str], kind: str) -> tuple[str, ...]:
    if type(values) is tuple:
        names = values
    elif isinstance(values, str) or not isinstance(values, Sequence):
        raise TypeError(f"{kind} must be a sequence of names, got {values!r}")
    else:
        names = tuple(values)
    if not all(map(isinstance, names, repeat(str))):
        raise TypeError(f"{kind} must be strings, got {names!r}")
    if len(set(names)) != len(names):
        raise ValueError(f"{kind} must be unique, got {names!r}")
    return names


def _is_symbolic(*matrices) -> bool:
    return any(isinstance(m, MatrixBase) for m in matrices)


@dataclass(frozen=True, eq=False)
class LinearModel:
    """``x' = A x + B u``, ``y = C x + D u`` with named states, inputs and outputs.

    Parameters
    ----------
    A, B, C, D
        Matrices (numpy arrays, or sympy matrices for symbolic data). ``C`` defaults to the
        identity (the outputs are the states) and ``D`` to zero.
    states, inputs, outputs
        Names. State names from :mod:`mecvoo.linear.states` (``u v w p q r phi theta psi x y
        z``, ``V alpha beta gamma h``) let the model change form and axes; other names are
        kept as they are.
    axes
        ``"body"`` or ``"stability"``: the body-fixed axes of ``u v w p q r phi theta psi``.
    reference
        The :class:`~mecvoo.linear.states.Reference` condition (trim point).
    assumed
        What the model assumed (derivatives taken as zero, for example), as text.
    derivatives
        The dimensional derivatives it was built from, if any (NASA names, its axes).
    """

    A: Any
    B: Any
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    C: Any = None
    D: Any = None
    outputs: tuple[str, ...] | None = None
    axes: str = "body"
    reference: Reference | None = None
    assumed: tuple[str, ...] = ()
    derivatives: Mapping[str, Any] | None = field(default=None, repr=False)
    description: str = ""

    def __post_init__(self):
        set_ = object.__setattr__
        states = _names(self.states, "states")
        inputs = _names(self.inputs, "inputs")
        n, m = len(states), len(inputs)
        set_(self, "states", states)
        set_(self, "inputs", inputs)
        set_(self, "A", _as_matrix(self.A, "A", (n, n)))
        set_(self, "B", _as_matrix(self.B, "B", (n, m)))
        outputs = states if self.outputs is None else _names(self.outputs, "outputs")
        set_(self, "outputs", outputs)
        k = len(outputs)
        symbolic = _is_symbolic(self.A, self.B)
        if self.C is None:  # the defaults need no checking
            if k != n:
                raise ValueError("C must be given when the outputs are not the states")
            set_(self, "C", sp.eye(n) if symbolic else np.eye(n))
        else:
            set_(self, "C", _as_matrix(self.C, "C", (k, n)))
        if self.D is None:
            set_(self, "D", sp.zeros(k, m) if symbolic else np.zeros((k, m)))
        else:
            set_(self, "D", _as_matrix(self.D, "D", (k, m)))
        _states.check_axes(self.axes)
        if self.reference is not None and not isinstance(self.reference, Reference):
            raise TypeError(f"reference must be a Reference, got {type(self.reference).__name__}")
        set_(self, "assumed", tuple(self.assumed))

    # --- construction ----------------------------------------------------------------------

    @classmethod
    def from_dimensional_derivatives(
        cls,
        *,
        V: Any,
        alpha0: Any = 0.0,
        theta0: Any = None,
        g: Any = None,
        longitudinal: Mapping[str, Any] | None = None,
        lateral: Mapping[str, Any] | None = None,
        axes: str = "body",
        primed: bool = True,
        inertia: Mapping[str, Any] | None = None,
        form: str = "etkin",
        description: str = "",
    ) -> LinearModel:
        """The model of published dimensional derivatives (NASA CR-2144's names).

        Missing names are taken as zero and listed in :attr:`assumed`; unknown names are a
        ValueError naming them. The equations are in :mod:`mecvoo.linear.equations`.

        Parameters
        ----------
        V, alpha0, theta0, g
            Airspeed, body angle of attack and pitch attitude of the reference (radians;
            ``theta0`` defaults to ``alpha0``, level flight) and gravity, in the units of the
            derivatives (SI in mecvoo: convert CR-2144's feet with :data:`mecvoo.units.ft`).
        longitudinal
            ``Xu, Xw, Zu, Zw, Zwd, Zq, Mu, Mw, Mwd, Mq, Xde, Zde, Mde`` (CR-2144 Table IX-4);
            also ``Xq, Xud, Xwd, Zud, Mud``, throttle ``XdT, ZdT, MdT`` (adds the input
            ``dT``) and density-gradient ``Xh, Zh, Mh`` (adds the state ``h``).
        lateral
            ``Yv`` or ``Yb`` (``Yb = V Yv``), ``Yp, Yr``, ``Yda_star, Ydr_star`` (the
            control derivatives over ``V``) or ``Yda, Ydr``; ``Lb`` or ``Lv``,
            ``Lp, Lr, Lda, Ldr``; ``Nb`` or ``Nv``, ``Np, Nr, Nda, Ndr`` (CR-2144 Table IX-8).
        axes
            The axes the derivatives are given in: ``"body"`` (CR-2144) or ``"stability"``
            (Etkin & Reid). With body axes, ``u0 = V cos(alpha0)`` and ``w0 = V sin(alpha0)``.
        primed
            True: ``L, N`` are CR-2144's primed ``L'`` and ``N'``. False: unprimed, folded
            with ``inertia``.
        inertia
            ``{"Ixx": ..., "Izz": ..., "Ixz": ...}`` in the derivatives' axes (``primed=False``).
        form
            The states of the result (see :meth:`to_form`); ``"etkin"`` by default.
        description
            Free text kept on the model.

        Returns
        -------
        LinearModel
            The model, with the derivatives as :attr:`derivatives` and the reference condition.
        """
        from mecvoo.linear.equations import build_model
        from mecvoo.units import g0

        assumed = []
        if theta0 is None:
            assumed.append("theta0 = alpha0 (level flight)")
        if g is None:
            g = g0
            assumed.append("g = 9.80665 m/s^2")
        reference = Reference(V, alpha0, theta0, g=g)
        model = build_model(
            reference, longitudinal, lateral, axes, primed, inertia, tuple(assumed), description
        )
        return model if form == "etkin" else model.to_form(form)

    @classmethod
    def from_coefficients(cls, coefficients: Mapping[str, Any], **condition: Any) -> LinearModel:
        """The model of nondimensional coefficients at a flight condition.

        The dimensional derivatives are :func:`mecvoo.linear.dimensional_derivatives` of the
        same arguments (``axes`` gives the model's axes); ``form`` picks the states.

        Parameters
        ----------
        coefficients : mapping
            Nondimensional coefficients per radian [1/rad] (``CL_alpha``, ``Cm_q`` ...).
        **condition
            The flight condition and data of :func:`mecvoo.linear.dimensional_derivatives`
            (``V`` [m/s], ``rho`` [kg/m^3], ``m`` [kg], ``S`` [m^2], ``c`` [m],
            ``rate_reference`` ...), and ``form`` and ``axes``.

        Returns
        -------
        LinearModel
            The model, with its derivatives and its reference condition.
        """
        from mecvoo.linear.derivatives import model_from_coefficients

        return model_from_coefficients(coefficients, **condition)

    # --- description -----------------------------------------------------------------------

    @property
    def symbolic(self) -> bool:
        """True when the matrices are sympy matrices."""
        return _is_symbolic(self.A, self.B, self.C, self.D)

    @property
    def form(self) -> str:
        """The state form: ``"etkin"``, ``"etkin_beta"``, ``"course"``, ``"rigid_body"`` or
        ``"custom"``."""
        for form in FORMS:
            if self._form_states(form, check=False) == self.states:
                return form
        return "custom"

    def describe(self) -> str:
        """One line: states, inputs, axes and form."""
        text = (
            f"{len(self.states)} states ({', '.join(self.states)}), inputs "
            f"({', '.join(self.inputs) or 'none'}), {self.axes} axes, "
            f"{_states.describe_form(self.form)}"
        )
        if self.reference is not None:
            ref = self.reference
            text += f"; reference V = {_short(ref.V)}, alpha0 = {_short(ref.alpha0)} rad, "
            text += f"theta0 = {_short(ref.theta0)} rad"
        return text

    def __repr__(self) -> str:
        lines = [f"LinearModel: {self.describe()}"]
        if self.assumed:
            lines.append(f"  assumed: {', '.join(self.assumed)}")
        if not self.symbolic:
            with np.printoptions(precision=5, suppress=False, linewidth=100):
                lines.append("  A =\n" + _indent(np.array2string(np.asarray(self.A))))
                lines.append("  B =\n" + _indent(np.array2string(np.asarray(self.B))))
        else:
            lines.append("  A =\n" + _indent(sp.pretty(self.A, use_unicode=True)))
            lines.append("  B =\n" + _indent(sp.pretty(self.B, use_unicode=True)))
        return "\n".join(lines)

    def _repr_latex_(self) -> str:
        state = r"\begin{bmatrix}" + r"\\".join(_latex_name(s) for s in self.states)
        state += r"\end{bmatrix}"
        control = r"\begin{bmatrix}" + r"\\".join(_latex_name(s) for s in self.inputs)
        control += r"\end{bmatrix}"
        A = sp.Matrix(self.A) if self.symbolic else sp.Matrix(np.round(self.A, 6))
        B = sp.Matrix(self.B) if self.symbolic else sp.Matrix(np.round(self.B, 6))
        caption = self.describe().replace("_", r"\_").replace("&", r"\&")
        return (
            rf"$\dot{{{state}}} = {sp.latex(A)}\,{state} + {sp.latex(B)}\,{control}"
            rf"\quad\text{{({caption})}}$"
        )

    # --- numeric and symbolic --------------------------------------------------------------

    def subs(self, values: Mapping) -> LinearModel:
        """The model with sympy symbols replaced by ``values`` (numeric when all are given).

        Parameters
        ----------
        values : mapping
            ``{symbol: value}``, as for ``sympy.Matrix.subs``; values in the units of the
            symbols' quantities (SI).

        Returns
        -------
        LinearModel
            The model with the matrices and the reference condition substituted.
        """
        if not self.symbolic:
            return self

        def put(matrix):
            return matrix.subs(values) if isinstance(matrix, MatrixBase) else matrix

        reference = self.reference
        if reference is not None:
            reference = Reference(
                **{
                    name: _subs_scalar(getattr(reference, name), values)
                    for name in ("V", "alpha0", "theta0", "beta0", "phi0", "g")
                }
            )
        return replace(
            self, A=put(self.A), B=put(self.B), C=put(self.C), D=put(self.D), reference=reference
        )

    def numeric(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``(A, B, C, D)`` as float arrays; TypeError naming the free symbols if any."""
        if self.symbolic:
            free = set().union(
                *(sp.Matrix(m).free_symbols for m in (self.A, self.B, self.C, self.D))
            )
            if free:
                raise TypeError(
                    "the model is symbolic (free symbols "
                    f"{', '.join(sorted(map(str, free)))}): give them values with "
                    "model.subs({...}) first"
                )
            return tuple(
                np.array(sp.Matrix(m).evalf(), dtype=float)
                for m in (self.A, self.B, self.C, self.D)
            )
        return self.A, self.B, self.C, self.D

    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of ``A`` (numeric models)."""
        return np.linalg.eigvals(self.numeric()[0])

    # --- parts, forms and axes -------------------------------------------------------------

    def _part(self, group: frozenset, name: str, ignore_coupling: bool) -> LinearModel:
        keep = [i for i, s in enumerate(self.states) if _canonical_or_none(s) in group]
        if not keep:
            raise ValueError(f"the model has no {name} states (states {self.states})")
        input_keep = [j for j in range(len(self.inputs)) if self._input_group(j) == name]
        if not ignore_coupling and not self.symbolic:
            A = np.abs(self.numeric()[0])
            scale = max(A.max(initial=0.0), 1e-300)
            coupling = [(A[i, j] / scale, self.states[i], self.states[j])
                        for i in range(len(self.states)) for j in range(len(self.states))
                        if (i in keep) != (j in keep) and A[i, j] > 0]  # fmt: skip
            worst = max(coupling, default=(0.0, "", ""))
            if worst[0] > 1e-9:
                raise ValueError(
                    f"the {name} motion is coupled to the rest: A[{worst[1]}, {worst[2]}] is "
                    f"{worst[0]:.3g} of the largest entry of A (a turn, a sideslip or a banked "
                    "reference); pass ignore_coupling=True to take the block anyway"
                )
        index = np.array(keep)
        if self.symbolic:
            A = self.A.extract(keep, keep)
            B = self.B.extract(keep, input_keep) if input_keep else sp.zeros(len(keep), 0)
        else:
            A = self.A[np.ix_(index, index)]
            B = self.B[np.ix_(index, np.array(input_keep, dtype=int))]
        return LinearModel(
            A,
            B,
            tuple(self.states[i] for i in keep),
            tuple(self.inputs[j] for j in input_keep),
            axes=self.axes,
            reference=self.reference,
            assumed=self.assumed,
            derivatives=self.derivatives,
            description=f"{name} part of {self.description}".strip(),
        )

    def _input_group(self, j: int) -> str:
        name = self.inputs[j]
        if name in _LONGITUDINAL_INPUTS:
            return "longitudinal"
        if name in _LATERAL_INPUTS:
            return "lateral"
        column = (
            np.abs(np.asarray(self.numeric()[1], dtype=float)[:, j])
            if not self.symbolic
            else np.array([0.0 if e == 0 else 1.0 for e in self.B[:, j]])
        )
        lon = sum(
            column[i] for i, s in enumerate(self.states) if _canonical_or_none(s) in LONGITUDINAL
        )
        lat = sum(column[i] for i, s in enumerate(self.states) if _canonical_or_none(s) in LATERAL)
        return "longitudinal" if lon >= lat else "lateral"

    def longitudinal(self, ignore_coupling: bool = False) -> LinearModel:
        """The longitudinal part: states ``u w q theta V alpha gamma x z h``, inputs
        ``de``/``dT`` (or any input that acts on them).

        Raises ValueError when the longitudinal and lateral motions are coupled (a reference
        in a turn or a sideslip) unless ``ignore_coupling=True``.

        Parameters
        ----------
        ignore_coupling : bool
            Take the block even if the longitudinal and lateral motions are coupled.

        Returns
        -------
        LinearModel
            The longitudinal states and inputs and their block of the matrices.
        """
        return self._part(LONGITUDINAL, "longitudinal", ignore_coupling)

    def lateral(self, ignore_coupling: bool = False) -> LinearModel:
        """The lateral-directional part: states ``v beta p r phi psi y``, inputs ``da dr``.

        Raises ValueError when the motions are coupled unless ``ignore_coupling=True``.

        Parameters
        ----------
        ignore_coupling : bool
            Take the block even if the lateral and longitudinal motions are coupled.

        Returns
        -------
        LinearModel
            The lateral states and inputs and their block of the matrices.
        """
        return self._part(LATERAL, "lateral", ignore_coupling)

    def _form_states(self, form: str, check: bool = True) -> tuple[str, ...] | None:
        if form not in FORMS:
            raise ValueError(f"form must be one of {', '.join(FORMS)}, got {form!r}")
        names = [_canonical_or_none(s) for s in self.states]
        if None in names:
            if check:
                unknown = [s for s, c in zip(self.states, names, strict=True) if c is None]
                raise ValueError(f"states {unknown} have no meaning this model can convert")
            return None
        longitudinal, lateral = FORMS[form]
        has_lon = any(n in LONGITUDINAL and n not in {"x", "z", "h"} for n in names)
        has_lat = any(n in LATERAL and n not in {"psi", "y"} for n in names)
        extra = [
            s for s, n in zip(self.states, names, strict=True) if n in {"psi", "x", "y", "z", "h"}
        ]
        new = (list(longitudinal) if has_lon else []) + (list(lateral) if has_lat else [])
        if form == "rigid_body":
            order = {n: i for i, n in enumerate((*_states.BODY_STATES, "h"))}
            new = sorted(new + [_states.canonical_name(s) for s in extra], key=order.__getitem__)
            return tuple(new)
        return tuple(new + extra)

    def with_states(self, states: Sequence[str], axes: str | None = None) -> LinearModel:
        """The same model in other state variables (an exact change of variables).

        Parameters
        ----------
        states : sequence of str
            As many names as the model has states, from :mod:`mecvoo.linear.states`.
        axes : {"body", "stability"}, optional
            The axes of the new states; the model's by default.

        Returns
        -------
        LinearModel
            ``A' = M A M^-1``, ``B' = M B``, ``C' = C M^-1`` with ``x' = M x``.
        """
        axes = self.axes if axes is None else _states.check_axes(axes)
        states = _names(states, "states")
        if len(states) != len(self.states):
            raise ValueError(f"states must have {len(self.states)} names, got {states!r}")
        M = _states.change_of_variables(self.states, self.axes, states, axes, self.reference)
        if isinstance(M, MatrixBase) or self.symbolic:
            M = sp.Matrix(M)
            inverse = M.inv()
            A = (M * sp.Matrix(self.A) * inverse).applyfunc(sp.simplify)
            B = (M * sp.Matrix(self.B)).applyfunc(sp.simplify)
            C = (sp.Matrix(self.C) * inverse).applyfunc(sp.simplify)
        else:
            inverse = np.linalg.inv(M)
            A, B, C = M @ self.A @ inverse, M @ self.B, self.C @ inverse
        outputs = states if self.outputs == self.states else self.outputs
        if outputs == states:
            C = sp.eye(len(states)) if isinstance(C, MatrixBase) else np.eye(len(states))
        return replace(self, A=A, B=B, C=C, states=states, outputs=outputs, axes=axes)

    def to_form(self, form: str, axes: str | None = None) -> LinearModel:
        """The model in a named state form (and axes), by the exact change of variables.

        ``"etkin"``: ``(u, w, q, theta)`` and ``(v, p, r, phi)``; ``"etkin_beta"``:
        ``(beta, p, r, phi)`` laterally; ``"course"``: ``(V, alpha, q, theta)`` and
        ``(phi, beta, p, r)``; ``"rigid_body"``: ``u v w p q r phi theta psi x y z``. States
        without a counterpart in the form (``psi``, positions) are kept at the end.

        Parameters
        ----------
        form : {"etkin", "etkin_beta", "course", "rigid_body"}
            The named state form.
        axes : {"body", "stability"}, optional
            The axes of the new states; the model's by default.

        Returns
        -------
        LinearModel
            The model in the states of ``form`` (see :meth:`with_states`).
        """
        return self.with_states(self._form_states(form), axes)

    def to_axes(self, axes: str) -> LinearModel:
        """The same states in other axes (``"body"`` or ``"stability"``).

        Parameters
        ----------
        axes : {"body", "stability"}
            The new axes.

        Returns
        -------
        LinearModel
            The model with the same state names in ``axes`` (see :meth:`with_states`).
        """
        return self.with_states(self.states, axes)

    def with_outputs(self, outputs: Sequence[str]) -> LinearModel:
        """The model with outputs chosen among the state variables (and any variable they
        determine: ``V``, ``alpha``, ``beta``, ``gamma``, ``h``, the other axes' components
        given as ``"p_stability"``, ... ) or the inputs (a feed-through).

        Parameters
        ----------
        outputs : sequence of str
            The names of the outputs.

        Returns
        -------
        LinearModel
            The model with new ``C`` and ``D`` (each output in its SI unit).
        """
        outputs = _names(outputs, "outputs")
        n, m = len(self.states), len(self.inputs)
        rows_C, rows_D = [], []
        for name in outputs:
            c, d = self._output_row(name)
            rows_C.append(c)
            rows_D.append(d)
        del n, m
        if self.symbolic or any(isinstance(r, MatrixBase) for r in rows_C):
            C = sp.Matrix.vstack(*[sp.Matrix(r).reshape(1, len(self.states)) for r in rows_C])
            D = sp.Matrix(rows_D)
        else:
            C, D = np.array(rows_C, dtype=float), np.array(rows_D, dtype=float)
        return replace(self, C=C, D=D, outputs=outputs)

    def _output_row(self, name: str):
        m = len(self.inputs)
        if name in self.states:
            row = [0] * len(self.states)
            row[self.states.index(name)] = 1
            return row, [0] * m
        if name in self.inputs:
            row = [0] * m
            row[self.inputs.index(name)] = 1
            return [0] * len(self.states), row
        base, _, axes = name.partition("_")
        if axes in _states.AXES and base in {"u", "v", "w", "p", "q", "r", "phi", "theta", "psi"}:
            variable, target_axes = base, axes
        else:
            variable, target_axes = name, self.axes
        M = _states.change_of_variables(
            self.states, self.axes, [variable], target_axes, self.reference
        )
        row = list(M[0, :]) if isinstance(M, MatrixBase) else list(M[0])
        return row, [0] * m

    # --- interoperability -------------------------------------------------------------------

    def to_scipy(self) -> signal.StateSpace:
        """A ``scipy.signal.StateSpace`` with the same matrices.

        Returns
        -------
        scipy.signal.StateSpace
            ``(A, B, C, D)`` as float arrays.
        """
        from scipy import signal

        return signal.StateSpace(*self.numeric())

    def to_control(self) -> control.StateSpace:
        """A python-control ``StateSpace`` with the state, input and output names.

        Needs the optional extra ``control`` (``pip install mecvoo[control]``).

        Returns
        -------
        control.StateSpace
            ``(A, B, C, D)`` as float arrays, with the names.
        """
        try:
            import control
        except ImportError as error:  # pragma: no cover - depends on the environment
            raise ImportError(
                "to_control() needs python-control: pip install 'mecvoo[control]'"
            ) from error
        A, B, C, D = self.numeric()
        return control.ss(
            A,
            B,
            C,
            D,
            states=list(self.states),
            inputs=list(self.inputs),
            outputs=list(self.outputs),
        )

    # --- analysis (see modes and responses) -------------------------------------------------

    def modes(self) -> Modes:
        """The labelled modes: :func:`mecvoo.linear.modes`.

        Returns
        -------
        Modes
            The modes by name (eigenvalues [1/s], natural frequency [rad/s], damping ratio).
        """
        from mecvoo.linear.modes import modes

        return modes(self)

    def transfer_function(self, output: str, input: str) -> TransferFunction:
        """The transfer function ``output(s) / input(s)``: see
        :func:`mecvoo.linear.transfer_function`.

        Parameters
        ----------
        output : str
            A state, an output, or a variable the states determine (``"gamma"``).
        input : str
            The name of one of the model's inputs.

        Returns
        -------
        TransferFunction
            ``output(s) / input(s)`` [SI unit of ``output`` per unit of ``input``].
        """
        from mecvoo.linear.responses import transfer_function

        return transfer_function(self, output, input)

    @cached_property
    def _probe(self):
        from mecvoo.linear.modes import _probe_matrix

        return _probe_matrix(self)


def _canonical_or_none(name: str) -> str | None:
    try:
        return _states.canonical_name(name)
    except ValueError:
        return None


def _subs_scalar(value, values):
    if isinstance(value, sp.Basic):
        value = value.subs(values)
        return float(value) if value.is_number else value
    return value


def _short(value) -> str:
    if isinstance(value, sp.Basic):
        return str(value)
    return f"{value:.6g}"


def _indent(text: str) -> str:
    return "\n".join("    " + line for line in text.splitlines())


_LATEX_NAMES = {
    "theta": r"\theta",
    "phi": r"\phi",
    "psi": r"\psi",
    "alpha": r"\alpha",
    "beta": r"\beta",
    "gamma": r"\gamma",
    "de": r"\delta_e",
    "da": r"\delta_a",
    "dr": r"\delta_r",
    "dT": r"\delta_T",
}


def _latex_name(name: str) -> str:
    if name in _LATEX_NAMES:
        return _LATEX_NAMES[name]
    if name.startswith("delta_"):
        return rf"\delta_{{{name[6:]}}}"
    return name.replace("_", r"\_")
