r"""Equilibria, linearisation and stability of an equation of motion.

Near an equilibrium q_eq the motion of q̈ = f(q, q̇) is governed, to first order in the
deviation x = q − q_eq, by ẍ + a·ẋ + b·x = 0 with a = −∂f/∂q̇ and b = −∂f/∂q at (q_eq, 0);
the roots of s² + a·s + b = 0 decide whether a small disturbance dies out, persists or grows.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import sympy
from sympy.core.function import AppliedUndef

from ._elements import _constant, t
from ._equation import EquationOfMotion, _state_symbols
from ._model import coordinate

__all__ = ["Stability", "equilibria", "linearize", "stability"]

Verdict = Literal["asymptotically stable", "indifferent", "unstable"]


def _check_equation(eq: object) -> EquationOfMotion:
    if not isinstance(eq, EquationOfMotion):
        raise ValueError(f"eq must be an EquationOfMotion, got {type(eq).__name__}")
    return eq


def _static_residual(eq: EquationOfMotion) -> tuple[sympy.Expr, sympy.Symbol]:
    """expr at rest (q̇ = q̈ = 0), loads and support motions removed, in a plain symbol X."""
    f, (a, v, x) = _state_symbols(eq.expr, eq.q)
    f = f.subs({a: 0, v: 0})
    # Prescribed functions of t (support motions, loads) are set to zero ...
    f = f.replace(lambda e: isinstance(e, AppliedUndef), lambda e: sympy.Integer(0)).doit()
    # ... and the terms that still vary in time (p0·sin ωt) are loads too.
    f = sympy.expand(sympy.expand_trig(f))
    kept = [term for term in sympy.Add.make_args(f) if not term.has(t)]
    return sympy.Add(*kept), x


def equilibria(eq: EquationOfMotion) -> tuple[sympy.Expr, ...]:
    """Static equilibrium positions: the roots q_eq of the equation at rest, without loads.

    Parameters
    ----------
    eq : EquationOfMotion
        The (possibly nonlinear) equation.

    Returns
    -------
    tuple of sympy.Expr
        The positions q_eq found by ``sympy.solve``, in sympy's sorted order (for periodic
        equations, the ones in one period).

    Raises
    ------
    ValueError
        If ``eq`` is not an EquationOfMotion, every position is an equilibrium (nothing
        restores the system), or sympy cannot solve the equation.

    Notes
    -----
    At rest q̇ = q̈ = 0; time-varying loads and support motions are set to zero, so the
    static forces (weights, a constant W) stay and shift the equilibrium.

    Examples
    --------
    >>> from sdofkit import eom
    >>> eom.equilibria(eom.lagrange(eom.examples.simple_pendulum()))
    (0, pi)
    """
    eq = _check_equation(eq)
    static, x = _static_residual(eq)
    if sympy.simplify(static) == 0:
        raise ValueError(
            "every position is an equilibrium of this equation: nothing restores it "
            "(no spring, no weight with a lever arm)"
        )
    # Factor by factor: sympy.solve alone can miss roots of a product of trigonometric
    # factors (sin θ·(k·a²·cos θ − m·g·L) loses θ = π).
    roots: set[sympy.Expr] = set()
    for factor, _ in sympy.factor_list(static)[1]:
        if not factor.has(x):
            continue
        try:
            roots |= {sympy.simplify(r) for r in sympy.solve(factor, x)}
        except NotImplementedError:
            raise ValueError(f"sympy cannot solve {factor} = 0 for the equilibria") from None
    return tuple(sorted(roots, key=sympy.default_sort_key))


def linearize(
    eq: EquationOfMotion, about: object = 0, x: sympy.Expr | None = None
) -> EquationOfMotion:
    r"""Linearise an equation of motion about a static equilibrium q = q_eq.

    .. math::

        f(q, \dot q, \ddot q, t) \approx f_0(t) + \frac{\partial f}{\partial \ddot q}\ddot x
        + \frac{\partial f}{\partial \dot q}\dot x + \frac{\partial f}{\partial q}x,
        \qquad x = q - q_{eq}

    with every derivative taken at (q_eq, 0, 0): the first-order Taylor series of ``expr``.

    Parameters
    ----------
    eq : EquationOfMotion
        The (possibly nonlinear) equation.
    about : number or sympy.Expr, optional
        The equilibrium q_eq, a constant. Default 0.
    x : sympy.Expr, optional
        The coordinate of the deviation x(t) = q(t) − q_eq. Default q itself when
        ``about`` is 0, else a new coordinate q̄(t) (named q's name + ``"bar"``, which
        prints with a bar, e.g. x̄; ``x`` if q's name is not a plain word).

    Returns
    -------
    EquationOfMotion
        m*·ẍ + c*·ẋ + k*·x = p*(t), ``method="linearized"``. A coefficient that varies in
        time (a load times a change of lever arm) is kept, and then m, c, k, p are None.

    Raises
    ------
    ValueError
        If ``about`` is not a constant or is not an equilibrium (the equation at rest and
        without loads does not vanish there).

    Examples
    --------
    The pendulum about its upright position has a negative stiffness:

    >>> import sympy
    >>> from sdofkit import eom
    >>> lin = eom.linearize(eom.lagrange(eom.examples.simple_pendulum()), about=sympy.pi)
    >>> lin.m, lin.k
    (L**2*m, -L*g*m)
    """
    eq = _check_equation(eq)
    q = eq.q
    about = _constant("about", about, q)
    static, xs = _static_residual(eq)
    if sympy.simplify(static.subs(xs, about)) != 0:
        raise ValueError(
            f"about = {about} is not an equilibrium: at rest the equation leaves "
            f"{sympy.simplify(static.subs(xs, about))} unbalanced (see eom.equilibria)"
        )
    if x is None:
        name = q.func.__name__
        x = q if about == 0 else coordinate(name + "bar" if name.isalpha() else "x")
    f, (a, v, xq) = _state_symbols(eq.expr, q)
    at = {a: 0, v: 0, xq: about}
    coefficients = [sympy.simplify(f.diff(s).subs(at)) for s in (a, v, xq)]
    rest = sympy.simplify(f.subs(at))
    states = (x.diff(t, 2), x.diff(t), x)
    expr = sum((c * s for c, s in zip(coefficients, states, strict=True)), rest)
    return EquationOfMotion(expr, x, method="linearized")


@dataclass(frozen=True)
class Stability:
    """The verdict on ẍ + a·ẋ + b·x = 0 and the roots it rests on.

    Parameters
    ----------
    verdict : {"asymptotically stable", "indifferent", "unstable"}
        What a small disturbance does: die out, persist with bounded amplitude, or grow.
    roots : tuple of sympy.Expr
        s1 = −a/2 − √(a²/4 − b) and s2 = −a/2 + √(a²/4 − b) [1/s].
    a, b : sympy.Expr
        The coefficients [1/s], [1/s²].
    """

    verdict: Verdict
    roots: tuple[sympy.Expr, sympy.Expr]
    a: sympy.Expr
    b: sympy.Expr


def _sign(name: str, value: object) -> int:
    expr = _constant(name, value, coordinate("q"))
    if expr.is_real is False:
        raise ValueError(f"{name} must be real, got {expr}")
    for sign, known in ((0, expr.is_zero), (1, expr.is_positive), (-1, expr.is_negative)):
        if known:
            return sign
    raise ValueError(
        f"the sign of {name} = {expr} is not known: declare its symbols positive=True "
        "(or negative=True), or substitute numbers"
    )


def stability(a: object, b: object) -> Stability:
    r"""Stability of the equilibrium of ẍ + a·ẋ + b·x = 0, from the signs of a and b.

    .. math:: s^2 + a\,s + b = 0, \qquad s_{1,2} = -\frac a2 \mp \sqrt{\frac{a^2}{4} - b}

    Parameters
    ----------
    a : number or sympy.Expr
        Damping coefficient a [1/s] (c/m); its sign must be known to sympy.
    b : number or sympy.Expr
        Stiffness coefficient b [1/s²] (k/m); its sign must be known to sympy.

    Returns
    -------
    Stability
        ``verdict`` and ``roots``:

        =================  ===========================  =======================
        a, b               roots                        verdict
        =================  ===========================  =======================
        a > 0, b > 0       both with Re s < 0           "asymptotically stable"
        a = 0, b > 0       ±i√b                         "indifferent"
        a > 0, b = 0       0 and −a                     "indifferent"
        a = 0, b = 0       0, twice: x = x0 + v0·t      "unstable"
        a < 0 or b < 0     one with Re s > 0            "unstable"
        =================  ===========================  =======================

    Raises
    ------
    ValueError
        If a or b is not a real constant, or sympy cannot tell its sign.

    Notes
    -----
    The two boundaries b = 0 are decided by the roots: with a > 0 one root is 0, so a
    disturbance leaves the system at rest in a shifted position, neither returning nor
    running away (indifferent, like a ball on a flat floor with friction); with a = 0 the
    double root 0 gives x = x0 + v0·t, which grows without bound from any v0 ≠ 0.

    Examples
    --------
    >>> import sympy
    >>> from sdofkit import eom
    >>> eom.stability(0.4, 4).verdict
    'asymptotically stable'
    >>> k, m = sympy.symbols("k m", positive=True)
    >>> result = eom.stability(0, k / m)
    >>> result.verdict, result.roots
    ('indifferent', (-I*sqrt(k)/sqrt(m), I*sqrt(k)/sqrt(m)))
    """
    sa, sb = _sign("a", a), _sign("b", b)
    a, b = sympy.sympify(a), sympy.sympify(b)
    root = sympy.sqrt(a**2 / 4 - b)
    roots = (-a / 2 - root, -a / 2 + root)
    if sa < 0 or sb < 0 or (sa == 0 and sb == 0):
        verdict: Verdict = "unstable"
    elif sa > 0 and sb > 0:
        verdict = "asymptotically stable"
    else:
        verdict = "indifferent"
    return Stability(verdict, roots, a, b)
