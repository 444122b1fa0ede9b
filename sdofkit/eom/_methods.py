r"""Three ways to the equation of motion of a :class:`~sdofkit.eom.Model`.

* :func:`virtual_work`: δW = 0 for a virtual displacement δq, inertial forces included.
* :func:`lagrange`: Lagrange's equation for L = T − V with Rayleigh's dissipation R and
  the generalized force Q of the loads, through ``sympy.calculus.euler.euler_equations``.
* :func:`dalembert`: dynamic equilibrium, inertial forces included, written as one force
  balance along the motion or one moment balance about a fixed hinge; where one balance
  is not enough (linked bodies) it raises :class:`DalembertNotApplicable`.

Every method returns ``expr`` with the resisting terms positive and the loads negative, so
the three results can be compared term for term: their difference simplifies to zero.
"""

from __future__ import annotations

import sympy
from sympy.calculus.euler import euler_equations

from ._equation import EquationOfMotion, tidy
from ._model import Damper, Force, Model, Moment, RigidBody, Spring, t

__all__ = ["lagrange", "virtual_work"]


def _check_model(model: object) -> Model:
    if not isinstance(model, Model):
        raise ValueError(f"model must be an eom.Model, got {type(model).__name__}")
    if not model.bodies:
        raise ValueError(
            "model has no mass: add a point mass or a rigid body (add_mass, add_rigid_body); "
            "without inertia there is no equation of motion"
        )
    return model


def _equation(
    model: Model,
    method: str,
    terms: list[tuple[str, sympy.Expr]],
    expr: sympy.Expr | None = None,
) -> EquationOfMotion:
    """The result: ``expr`` (by default the sum of the terms), tidied, and the terms kept."""
    tidied = [(label, tidy(e)) for label, e in terms]
    kept = tuple((label, e) for label, e in tidied if e != 0)
    total = sum((e for _, e in kept), sympy.Integer(0)) if expr is None else expr
    return EquationOfMotion(tidy(total), model.q, method=method, terms=kept)


def _elastic_terms(model: Model) -> list[tuple[str, sympy.Expr]]:
    """Springs and dampers: k·e·∂e/∂q and c·ė·∂e/∂q (their force times the rate of e)."""
    q = model.q
    terms = []
    for e in model.elements:
        if isinstance(e, Spring):
            terms.append((f"elastic force of {e.name}", e.k * e.elongation * e.elongation.diff(q)))
        elif isinstance(e, Damper):
            rate = e.elongation.diff(t)
            terms.append((f"damping force of {e.name}", e.c * rate * e.elongation.diff(q)))
    return terms


def virtual_work(model: Model) -> EquationOfMotion:
    r"""Equation of motion by the principle of virtual displacements.

    For a virtual displacement δq every point moves by δr = (∂r/∂q)·δq and every part
    turns by δθ = (∂θ/∂q)·δq; the work of all forces, inertial ones included, vanishes:

    .. math::

        \delta W = \Big[\sum -m\,\ddot{\mathbf r}\cdot\mathbf r_{,q} - J\ddot\theta\,\theta_{,q}
        - k\,e\,e_{,q} - c\,\dot e\,e_{,q} - m g\,y_{,q}
        + \mathbf F\cdot\mathbf r_{,q} + M\theta_{,q}\Big]\,\delta q = 0

    Reactions of hinges and guides do no work in a displacement they allow, so they never
    appear.

    Parameters
    ----------
    model : Model
        The model.

    Returns
    -------
    EquationOfMotion
        ``expr = −δW/δq``; ``terms`` lists each element's contribution.

    Raises
    ------
    ValueError
        If ``model`` is not a Model or has no mass.

    Examples
    --------
    >>> from sdofkit import eom
    >>> eq = eom.virtual_work(eom.examples.box_car())
    >>> eom.latex(eq)
    'm \\ddot{x} + c \\dot{x} + k x = p'
    """
    model = _check_model(model)
    q, g = model.q, model.g
    terms = []
    for b in model.bodies:
        xq, yq = b.x.diff(q), b.y.diff(q)
        acc = b.x.diff(t, 2) * xq + b.y.diff(t, 2) * yq
        terms.append((f"inertial force of {b.name}", b.m * acc))
        if isinstance(b, RigidBody):
            couple = b.J * b.theta.diff(t, 2) * b.theta.diff(q)
            terms.append((f"inertial couple of {b.name}", couple))
        terms.append((f"weight of {b.name}", b.m * g * yq))
    terms += _elastic_terms(model)
    for e in model.elements:
        if isinstance(e, Force):
            terms.append((f"load {e.name}", -(e.Fx * e.x.diff(q) + e.Fy * e.y.diff(q))))
        elif isinstance(e, Moment):
            terms.append((f"load {e.name}", -e.M * e.theta.diff(q)))
    return _equation(model, "virtual work", terms)


def lagrange(model: Model) -> EquationOfMotion:
    r"""Equation of motion by Lagrange's equation, L = T − V.

    .. math::

        \frac{d}{dt}\frac{\partial L}{\partial\dot q} - \frac{\partial L}{\partial q}
        + \frac{\partial R}{\partial\dot q} = Q

    T is the kinetic energy (translation and rotation of every body), V the strain energy
    of the springs plus the potential of the weights, R = Σ ½·c·ė² Rayleigh's dissipation
    function, and Q the generalized force of the loads (their virtual work per δq).

    Parameters
    ----------
    model : Model
        The model.

    Returns
    -------
    EquationOfMotion
        ``expr`` = left side − Q; ``terms`` holds the four parts (inertia from T, ∂V/∂q,
        ∂R/∂q̇ and −Q).

    Raises
    ------
    ValueError
        If ``model`` is not a Model or has no mass.

    Notes
    -----
    The Euler–Lagrange derivative is sympy's ``euler_equations``; only R and Q, which
    sympy's variational tools do not take, are added by hand.

    Examples
    --------
    >>> from sdofkit import eom
    >>> eq = eom.lagrange(eom.examples.simple_pendulum())
    >>> eom.latex(eq)
    'm L^{2} \\ddot{\\theta} + L g m \\sin{\\left(\\theta \\right)} = 0'
    """
    model = _check_model(model)
    q = model.q
    T, V = model.kinetic_energy, model.potential_energy

    def euler(lagrangian: sympy.Expr) -> sympy.Expr:
        # euler_equations returns Eq(∂L/∂q − d/dt ∂L/∂q̇, 0); its negative is our sign.
        (eq,) = euler_equations(lagrangian, [q], [t])
        return -eq.lhs

    terms = [
        ("inertia, d/dt ∂T/∂q̇ − ∂T/∂q", euler(T)),
        ("stiffness and weights, ∂V/∂q", V.diff(q)),
        ("damping, ∂R/∂q̇", model.dissipation.diff(q.diff(t))),
        ("loads, −Q", -model.generalized_force),
    ]
    # The equation itself from L = T − V in one call, as the source writes it; the terms
    # above only split it for display.
    expr = euler(T - V) + terms[2][1] + terms[3][1]
    return _equation(model, "lagrange", terms, expr)
