"""Linear models of an aircraft's full equations of motion at a trim point.

:func:`linearize` evaluates the exact Jacobians of the compiled 6-DOF model
(:meth:`mecvoo.flight_model.AircraftModel.compiled_jacobian`, forward differentiation of the
equations, no finite differences) at a :class:`~mecvoo.trim.TrimResult` and wraps them as a
:class:`~mecvoo.linear.model.LinearModel` in body axes, with the states
``x_n y_n z_n u v w psi theta phi p q r`` and the controls ``delta_e delta_a delta_r thrust``;
``longitudinal()``, ``lateral()``, ``to_form("course")``, ``modes()`` ... follow. The
symbolic Jacobians, in the aircraft's data as symbols, are ``trim.model.jacobian()``.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping

import numpy as np

from mecvoo._backend import Instance, accepts
from mecvoo._codegen import cached_function
from mecvoo.flight_model import CONTROLS
from mecvoo.linear.model import LinearModel
from mecvoo.linear.states import Reference
from mecvoo.trim import TrimResult

__all__ = ["aerodynamic_derivatives", "linearize"]


@accepts(trim=Instance(TrimResult, "a TrimResult of one flight condition (mecvoo.trim.trim)"))
def linearize(trim: TrimResult) -> LinearModel:
    """The linear model ``x' = A x + B u`` of the aircraft about the trim point.

    Parameters
    ----------
    trim : TrimResult
        One trim point (not a batch); its state, controls and parameters (the thrust law is
        referred to its airspeed and density).

    Returns
    -------
    LinearModel
        Body axes, 12 states, 4 controls (angles in rad, thrust in N), with the trim as its
        reference condition and its :func:`aerodynamic_derivatives` (so that
        :func:`mecvoo.linear.approximations` applies).
    """
    if type(trim.V) is not float and np.ndim(trim.V):
        raise ValueError("trim must be one trim point, not a batch: linearize each point")
    model = trim.model
    A, B = model.compiled_jacobian()(trim.state, trim.controls, trim.parameters)
    reference = Reference(
        V=float(trim.V), alpha0=float(trim.alpha), theta0=float(trim.theta),
        beta0=float(trim.beta), phi0=float(trim.phi), g=float(trim.g),
    )  # fmt: skip
    return LinearModel(
        A, B, states=model.state_names, inputs=CONTROLS, axes="body", reference=reference,
        derivatives=_TrimDerivatives(trim),
        description=f"{model.aircraft.name}, linearised at V = {float(trim.V):.6g} m/s, "
        f"h = {float(trim.h):.6g} m ({trim.fixed}; exact Jacobian of the 6-DOF model)",
    )  # fmt: skip


class _TrimDerivatives(Mapping):
    """The :func:`aerodynamic_derivatives` of a trim point, computed when first read (the
    modes of a linearisation do not need them, its approximations do)."""

    def __init__(self, trim: TrimResult):
        self._trim = trim
        self._values: dict | None = None

    def _derivatives(self) -> dict:
        if self._values is None:
            self._values = aerodynamic_derivatives(self._trim)
        return self._values

    def __getitem__(self, name: str) -> float:
        return self._derivatives()[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._derivatives())

    def __len__(self) -> int:
        return len(self._derivatives())

    def __repr__(self) -> str:
        return repr(self._derivatives())

    def __reduce__(self):  # pickled and copied as the dict of values (not the trim's model)
        return dict, (self._derivatives(),)


def _derivative_function(model):
    key = "aerodynamic_derivatives"
    if key not in model._compiled:
        applied = model.outputs["applied_with_alpha_dot"]
        alpha_dot = model.outputs["alpha_dot_symbol"]
        u, v, w, p, q, r = (model.states[i] for i in (3, 4, 5, 9, 10, 11))
        wrt = (u, v, w, p, q, r, *model.inputs, alpha_dot)
        arguments = (*model.states, *model.inputs, alpha_dot, *model.parameters)
        model._compiled[key] = cached_function(lambda: (list(applied), arguments, wrt),
                                               f"forces {model.structure!r}", name="forces",
                                               jit=True)  # fmt: skip
    return model._compiled[key]


@accepts(trim=Instance(TrimResult, "a TrimResult of one flight condition (mecvoo.trim.trim)"))
def aerodynamic_derivatives(trim: TrimResult) -> dict:
    """The dimensional stability derivatives of the aircraft at the trim point, body axes.

    NASA CR-2144's names and definitions (Heffley & Jewell, Section II; see
    :mod:`mecvoo.linear.equations`): per unit mass ``Xu = (1/m) dX/du`` ..., per unit inertia
    ``Mq = (1/Iy) dM/dq``, the lateral moments primed (the course's ``l_x``, ``n_x``)::

        L'_x = (Iz L_x + Ixz N_x) / (Ix Iz - Ixz^2),   N'_x = (Ix N_x + Ixz L_x) / (Ix Iz - Ixz^2)

    and the ``alpha_dot`` terms as derivatives by ``w_dot`` and ``u_dot`` through
    ``alpha_dot = (u w_dot - w u_dot) / (u^2 + w^2)``. Exact (the forces of the flight model
    differentiated by :mod:`mecvoo._codegen`), SI units; the thrust derivatives ``XdT`` ...
    are per newton of the thrust command.

    Parameters
    ----------
    trim : TrimResult
        One trim point.

    Returns
    -------
    dict
        ``Xu, Xw, Xq, Xud, Xwd, Xde, XdT, Zu ... MdT`` and ``Yv, Yp, Yr, Yda, Ydr, Lv ... Ndr``
        (and ``Yb, Lb, Nb`` per radian of sideslip), in SI units (``Xu`` [1/s], ``Mw``
        [1/(m s)], ``Lb`` [1/s^2], ``XdT`` [1/kg] ...).
    """
    model = trim.model
    _, jacobian = _derivative_function(model)(*trim.state, *trim.controls, 0.0, *trim.parameters)
    J = np.array(jacobian, dtype=float)  # rows X Y Z L M N; columns u v w p q r de da dr T ad
    column = {name: k for k, name in enumerate(("u", "v", "w", "p", "q", "r", "de", "da", "dr",
                                                 "dT", "ad"))}  # fmt: skip
    parameters = dict(zip(model.parameter_names, trim.parameters, strict=True))
    m, Ix, Iy, Iz, Ixz = (parameters[k] for k in ("m", "Ixx", "Iyy", "Izz", "Ixz"))
    u0, w0 = float(trim.state[3]), float(trim.state[5])
    speed2 = u0 * u0 + w0 * w0
    by_wd, by_ud = u0 / speed2, -w0 / speed2  # d alpha_dot / d w_dot, d alpha_dot / d u_dot
    out = {}
    for row, name, scale in (("X", 0, m), ("Z", 2, m), ("M", 4, Iy)):
        for tail in ("u", "w", "q", "de", "dT"):
            out[row + tail] = J[name, column[tail]] / scale
        out[row + "wd"] = J[name, column["ad"]] * by_wd / scale
        out[row + "ud"] = J[name, column["ad"]] * by_ud / scale
    det = Ix * Iz - Ixz * Ixz
    for tail in ("v", "p", "r", "da", "dr"):
        k = column[tail]
        out["Y" + tail] = J[1, k] / m
        L, N = J[3, k], J[5, k]
        out["L" + tail] = (Iz * L + Ixz * N) / det
        out["N" + tail] = (Ix * N + Ixz * L) / det
    V = float(trim.V)
    for row in ("Y", "L", "N"):  # per beta as well: d/d(beta) = V d/dv at beta = 0
        out[row + "b"] = V * out[row + "v"]
    return out
