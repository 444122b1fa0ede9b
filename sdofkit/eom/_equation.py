"""The result of every method: an equation of motion ``expr = 0`` in one coordinate q(t)."""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy
from sympy.core.function import AppliedUndef
from sympy.physics.vector.printing import vlatex

from ._elements import _check_coordinate, _sympify, t

__all__ = ["EquationOfMotion", "latex", "latex_terms", "tidy"]


def _derivatives(q: sympy.Expr) -> tuple[sympy.Expr, sympy.Expr]:
    return q.diff(t), q.diff(t, 2)


def _state_symbols(expr: sympy.Expr, q: sympy.Expr) -> tuple[sympy.Expr, tuple]:
    """``expr`` with q̈, q̇, q replaced by plain symbols (A, V, X), and those symbols."""
    a, v, x = sympy.Dummy("A"), sympy.Dummy("V"), sympy.Dummy("X")
    qd, qdd = _derivatives(q)
    return expr.subs(qdd, a).subs(qd, v).subs(q, x), (a, v, x)


def tidy(expr: sympy.Expr) -> sympy.Expr:
    """Expanded, sin² + cos² = 1 applied: the one form every method returns.

    After ``expand_trig`` (sin 2θ = 2·sin θ·cos θ) the expression is, for each angle, a
    polynomial in its sine and cosine; its remainder modulo sin² + cos² − 1 (sympy's
    ``reduced``, sine first) is unique, with the sine at most to the first power. Two
    equal equations therefore come out identical, and faster than with ``trigsimp``.
    """
    expr = sympy.expand(sympy.expand_trig(sympy.expand(expr)))
    angles = {f.args[0] for f in expr.atoms(sympy.sin, sympy.cos)}
    for angle in sorted(angles, key=sympy.default_sort_key):
        s, c = sympy.Dummy("s"), sympy.Dummy("c")
        poly = expr.subs({sympy.sin(angle): s, sympy.cos(angle): c})
        try:
            _, rest = sympy.reduced(poly, [s**2 + c**2 - 1], s, c)
        except sympy.PolynomialError:  # not a polynomial in them (1/cos θ): leave it
            continue
        expr = sympy.expand(rest.subs({s: sympy.sin(angle), c: sympy.cos(angle)}))
    return expr


def _is_constant(expr: sympy.Expr) -> bool:
    return not expr.has(t) and not expr.atoms(AppliedUndef) and not expr.has(sympy.Derivative)


def _linear_parts(expr: sympy.Expr, q: sympy.Expr) -> tuple[sympy.Expr | None, ...]:
    """(m, c, k, p) of ``expr = m·q̈ + c·q̇ + k·q − p(t)``, or four None if it is not so."""
    f, (a, v, x) = _state_symbols(expr, q)
    coefficients = []
    for s in (a, v, x):
        coefficient = tidy(f.diff(s))
        if coefficient.has(a, v, x) or not _is_constant(coefficient):
            return None, None, None, None
        coefficients.append(sympy.simplify(coefficient))
    p = -sympy.simplify(f.subs({a: 0, v: 0, x: 0}))
    return (*coefficients, p)


@dataclass(frozen=True, repr=False)
class EquationOfMotion:
    r"""An equation of motion of one degree of freedom, ``expr = 0``.

    .. math:: m^*\ddot q + c^*\dot q + k^*q = p^*(t) \quad \text{(when linear)}

    Parameters
    ----------
    expr : sympy.Expr
        The equation as ``expr = 0``, with the resisting terms (inertia, damping,
        stiffness) positive and the loads negative; it must hold q̈.
    q : sympy.Expr
        The generalized coordinate q(t).
    method : str, optional
        How it was derived (``"dalembert"``, ``"virtual work"``, ``"lagrange"``,
        ``"linearized"``, ``"given"``). Default ``"given"``.
    terms : tuple of (str, sympy.Expr), optional
        The contribution of each element or part to ``expr`` (they add up to it), e.g.
        ``("inertial couple of bar", J·θ̈)``. Default empty.

    Attributes
    ----------
    m, c, k, p : sympy.Expr or None
        Generalized mass m*, damping c*, stiffness k* and load p*(t), when ``expr`` is
        linear in q, q̇, q̈ with coefficients that depend neither on q nor on t;
        otherwise None (use :func:`~sdofkit.eom.linearize` first).

    Raises
    ------
    ValueError
        If ``q`` is not a coordinate or ``expr`` is not an expression holding q̈.

    Examples
    --------
    >>> import sympy
    >>> from sdofkit import eom
    >>> y = eom.coordinate("y")
    >>> eq = eom.EquationOfMotion(y.diff(eom.t, 2) + 3 * y.diff(eom.t) + 2 * y - 5, y)
    >>> eq.m, eq.c, eq.k, eq.p
    (1, 3, 2, 5)
    >>> eom.latex(eq)
    '\\ddot{y} + 3 \\dot{y} + 2 y = 5'
    """

    expr: sympy.Expr
    q: sympy.Expr
    method: str = "given"
    terms: tuple[tuple[str, sympy.Expr], ...] = ()
    m: sympy.Expr | None = field(init=False)
    c: sympy.Expr | None = field(init=False)
    k: sympy.Expr | None = field(init=False)
    p: sympy.Expr | None = field(init=False)

    def __post_init__(self) -> None:
        q = _check_coordinate(self.q)
        expr = _sympify("expr", self.expr)
        qdd = q.diff(t, 2)
        if not expr.has(qdd) or any(d.derivative_count > 2 for d in expr.atoms(sympy.Derivative)
                                    if d.expr == q):
            raise ValueError(
                f"expr must be a second-order equation in {q}, holding its acceleration "
                f"and no higher derivative, got {expr}"
            )
        object.__setattr__(self, "expr", expr)
        for name, value in zip("mckp", _linear_parts(expr, q), strict=True):
            object.__setattr__(self, name, value)

    @property
    def is_linear(self) -> bool:
        """True when m*, c*, k* are constants and the equation is linear in q and its rates."""
        return self.m is not None

    @property
    def equation(self) -> sympy.Eq:
        """The equation as ``lhs = rhs``: m*·q̈ + c*·q̇ + k*·q = p* when linear, otherwise
        the terms in q on the left and the rest (loads) on the right."""
        q = self.q
        qd, qdd = _derivatives(q)
        if self.is_linear:
            parts = [(self.m, qdd), (self.c, qd), (self.k, q)]
            lhs = sympy.Add(*[c * s for c, s in parts if c != 0], evaluate=False)
            return sympy.Eq(lhs, self.p, evaluate=False)
        terms = sympy.Add.make_args(sympy.expand(self.expr))
        # Written order: acceleration terms first, then velocity terms, then the rest.
        left = sorted((a for a in terms if a.has(q)), key=lambda a: (not a.has(qdd),
                                                                  not a.has(qd)))
        lhs = sympy.Add(*left, evaluate=False)
        rhs = -sympy.Add(*[a for a in terms if not a.has(q)])
        return sympy.Eq(lhs, rhs, evaluate=False)

    def __repr__(self) -> str:
        return f"EquationOfMotion({self.method}: {sympy.sstr(self.equation, order='none')})"

    def _repr_latex_(self) -> str:
        return f"$\\displaystyle {latex(self)}$"


def latex(expr: object) -> str:
    r"""LaTeX of an expression or equation, with dots for time derivatives (q̈ as \ddot q).

    Parameters
    ----------
    expr : sympy.Basic or EquationOfMotion
        What to print; an :class:`EquationOfMotion` prints as its ``equation``.

    Returns
    -------
    str
        The LaTeX, without surrounding dollars, terms in their written order.

    Examples
    --------
    >>> from sdofkit import eom
    >>> x = eom.coordinate("x")
    >>> eom.latex(x.diff(eom.t, 2))
    '\\ddot{x}'
    """
    if isinstance(expr, EquationOfMotion):
        expr = expr.equation
    return vlatex(expr, order="none")


def latex_terms(eq: EquationOfMotion) -> str:
    r"""LaTeX of the terms of an equation, one per line: what each element contributes.

    Parameters
    ----------
    eq : EquationOfMotion
        An equation from :func:`~sdofkit.eom.dalembert` or
        :func:`~sdofkit.eom.virtual_work` (whose ``terms`` name the elements).

    Returns
    -------
    str
        An ``aligned`` block, ``	ext{label} &: term`` per line, then the sum ``= 0``.

    Raises
    ------
    ValueError
        If ``eq`` is not an EquationOfMotion or has no terms.

    Examples
    --------
    >>> from sdofkit import eom
    >>> print(eom.latex_terms(eom.dalembert(eom.examples.box_car())))
    \begin{aligned}\text{inertial force of car} &: m \ddot{x} \\ ...
    """
    if not isinstance(eq, EquationOfMotion) or not eq.terms:
        raise ValueError("eq must be an EquationOfMotion with terms (from dalembert or "
                         "virtual_work)")
    rows = [rf"\text{{{label}}} &: {latex(term)}" for label, term in eq.terms]
    return r"\begin{aligned}" + r" \\ ".join(rows) + r"\end{aligned}"
