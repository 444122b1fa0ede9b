"""A one-degree-of-freedom model: masses, rigid bodies, springs, dampers and loads in a plane.

Every position, rotation and elongation is a sympy expression in the generalized coordinate
q(t), the time t (for prescribed motions and loads) and constant parameters. The model only
stores its elements; the energies below are computed from them on request, and the three
methods of :mod:`sdofkit.eom._methods` turn them into an equation of motion.
"""

from __future__ import annotations

from typing import Any

import sympy
from sympy.physics.mechanics import dynamicsymbols

from ._elements import (
    Damper,
    Force,
    Gravity,
    Moment,
    PointMass,
    RigidBody,
    Spring,
    _check_coordinate,
    _constant,
    _geometry,
    _moves,
    t,
)

__all__ = [
    "Damper",
    "Force",
    "Gravity",
    "Model",
    "Moment",
    "PointMass",
    "RigidBody",
    "Spring",
    "coordinate",
    "t",
]

def coordinate(name: str = "q") -> sympy.Expr:
    """Return the generalized coordinate q(t), an undefined function of :data:`t`.

    Parameters
    ----------
    name : str, optional
        Its name, as printed (``"theta"`` prints θ). Default ``"q"``.

    Returns
    -------
    sympy.Expr
        ``name(t)``, the same object ``sympy.physics.mechanics.dynamicsymbols(name)`` gives.

    Raises
    ------
    ValueError
        If ``name`` is not a single non-empty name.

    Examples
    --------
    >>> from sdofkit import eom
    >>> x = eom.coordinate("x")
    >>> x, x.diff(eom.t)
    (x(t), Derivative(x(t), t))
    """
    if not isinstance(name, str) or not name.strip() or any(ch in name for ch in " ,:;()"):
        raise ValueError(f"name must be one non-empty name without spaces or commas, got {name!r}")
    return dynamicsymbols(name)


class Model:
    """A one-degree-of-freedom model in a plane, described by the coordinate q(t).

    Build it element by element; each ``add_*`` method checks its arguments and returns the
    model, so that calls can be chained. Positions are in a fixed frame, x to the right and y
    up; rotations are counterclockwise.

    Parameters
    ----------
    q : sympy.Expr
        The generalized coordinate, made by :func:`coordinate`.

    Raises
    ------
    ValueError
        If ``q`` is not a function of :data:`t` alone.

    Examples
    --------
    The box car: a mass on a spring and a damper, pushed by p(t).

    >>> import sympy
    >>> from sdofkit import eom
    >>> x = eom.coordinate("x")
    >>> m, c, k = sympy.symbols("m c k", positive=True)
    >>> car = (eom.Model(x).add_mass(m, x, 0).add_spring(k, x).add_damper(c, x)
    ...        .add_force(sympy.Function("p")(eom.t), 0, x, 0))
    >>> car.kinetic_energy
    m*Derivative(x(t), t)**2/2
    >>> car.parameters
    (c, k, m)
    """

    def __init__(self, q: sympy.Expr) -> None:
        self.q = _check_coordinate(q)
        self._elements: list[Any] = []

    def __repr__(self) -> str:
        names = ", ".join(getattr(e, "name", "gravity") for e in self._elements)
        return f"Model({self.q}: {names or 'empty'})"

    def _name(self, name: str, kind: type, label: str) -> str:
        if not isinstance(name, str):
            raise ValueError(f"name must be a string, got {name!r}")
        count = sum(isinstance(e, kind) for e in self._elements) + 1
        return name or f"{label} {count}"

    def add_mass(self, m: object, x: object, y: object, name: str = "") -> Model:
        """Add a point mass m [kg] at the position (x, y) [m].

        Parameters
        ----------
        m : number or sympy.Expr
            Mass [kg]; constant, not known to be <= 0.
        x, y : number or sympy.Expr
            Position [m], expressions in q(t), t and constants; at least one holds q.
        name : str, optional
            Name in messages and term lists. Default ``"mass N"``.

        Returns
        -------
        Model
            This model, for chaining.

        Raises
        ------
        ValueError
            If ``m`` is not a positive constant, or the position does not depend on q.
        """
        q = self.q
        mass = PointMass(
            _constant("m", m, q, "positive"), _geometry("x", x, q), _geometry("y", y, q),
            self._name(name, PointMass, "mass"),
        )
        _moves("mass", mass.name, q, mass.x, mass.y)
        self._elements.append(mass)
        return self

    def add_rigid_body(
        self, m: object, J: object, x: object, y: object, theta: object, name: str = ""
    ) -> Model:
        """Add a rigid body: mass m [kg], centroidal inertia J [kg·m²], centroid (x, y) [m],
        rotation theta [rad].

        Parameters
        ----------
        m : number or sympy.Expr
            Mass [kg]; constant, not known to be <= 0.
        J : number or sympy.Expr
            Moment of inertia about the centroid [kg·m²]; constant, not known to be < 0
            (a bar of length L: m·L²/12).
        x, y : number or sympy.Expr
            Position of the centroid [m], expressions in q(t), t and constants.
        theta : number or sympy.Expr
            Rotation of the body [rad], counterclockwise. One of x, y, theta holds q.
        name : str, optional
            Name in messages and term lists. Default ``"body N"``.

        Returns
        -------
        Model
            This model, for chaining.

        Raises
        ------
        ValueError
            If ``m`` or ``J`` is not a constant of the right sign, or nothing depends on q.
        """
        q = self.q
        body = RigidBody(
            _constant("m", m, q, "positive"), _constant("J", J, q, "nonnegative"),
            _geometry("x", x, q), _geometry("y", y, q), _geometry("theta", theta, q),
            self._name(name, RigidBody, "body"),
        )
        _moves("rigid body", body.name, q, body.x, body.y, body.theta)
        self._elements.append(body)
        return self

    def add_spring(self, k: object, elongation: object, name: str = "") -> Model:
        """Add a linear spring of stiffness k [N/m], its elongation an expression in q and t.

        A support that moves by x_g(t) is just an elongation such as ``q - xg``.

        Parameters
        ----------
        k : number or sympy.Expr
            Stiffness [N/m]; constant, not known to be < 0.
        elongation : number or sympy.Expr
            Elongation [m] from the unstretched length, in q(t), t and constants.
        name : str, optional
            Name in messages and term lists. Default ``"spring N"``.

        Returns
        -------
        Model
            This model, for chaining.

        Raises
        ------
        ValueError
            If ``k`` is not a nonnegative constant or the elongation does not depend on q.
        """
        q = self.q
        spring = Spring(
            _constant("k", k, q, "nonnegative"), _geometry("elongation", elongation, q),
            self._name(name, Spring, "spring"),
        )
        _moves("spring", spring.name, q, spring.elongation)
        self._elements.append(spring)
        return self

    def add_damper(self, c: object, elongation: object, name: str = "") -> Model:
        """Add a linear viscous damper c [N·s/m]; its force is c times the elongation rate.

        Parameters
        ----------
        c : number or sympy.Expr
            Damping coefficient [N·s/m]; constant, not known to be < 0.
        elongation : number or sympy.Expr
            Elongation [m], in q(t), t and constants.
        name : str, optional
            Name in messages and term lists. Default ``"damper N"``.

        Returns
        -------
        Model
            This model, for chaining.

        Raises
        ------
        ValueError
            If ``c`` is not a nonnegative constant or the elongation does not depend on q.
        """
        q = self.q
        damper = Damper(
            _constant("c", c, q, "nonnegative"), _geometry("elongation", elongation, q),
            self._name(name, Damper, "damper"),
        )
        _moves("damper", damper.name, q, damper.elongation)
        self._elements.append(damper)
        return self

    def add_force(self, Fx: object, Fy: object, x: object, y: object, name: str = "") -> Model:
        """Add an external force (Fx, Fy) [N], possibly time-dependent, applied at (x, y).

        A distributed load on a rigid part enters as its resultant, applied where the
        resultant acts (a uniform load w·L at mid-length).

        Parameters
        ----------
        Fx, Fy : number or sympy.Expr
            Components of the force [N], in t, q(t) and constants.
        x, y : number or sympy.Expr
            Point of application [m], expressions in q(t), t and constants; one holds q.
        name : str, optional
            Name in messages and term lists. Default ``"force N"``.

        Returns
        -------
        Model
            This model, for chaining.

        Raises
        ------
        ValueError
            If an argument is not an expression in q, t and constants, or the point does
            not move with q (the force would do no work).
        """
        q = self.q
        force = Force(
            _geometry("Fx", Fx, q), _geometry("Fy", Fy, q), _geometry("x", x, q),
            _geometry("y", y, q), self._name(name, Force, "force"),
        )
        _moves("force", force.name, q, force.x, force.y)
        self._elements.append(force)
        return self

    def add_moment(self, M: object, theta: object, name: str = "") -> Model:
        """Add an external moment M [N·m] (counterclockwise) on a part rotating by theta.

        Parameters
        ----------
        M : number or sympy.Expr
            The moment [N·m], in t, q(t) and constants.
        theta : number or sympy.Expr
            Rotation [rad] of the part it acts on; must depend on q.
        name : str, optional
            Name in messages and term lists. Default ``"moment N"``.

        Returns
        -------
        Model
            This model, for chaining.

        Raises
        ------
        ValueError
            If an argument is not an expression in q, t and constants, or theta does not
            depend on q.
        """
        q = self.q
        moment = Moment(
            _geometry("M", M, q), _geometry("theta", theta, q), self._name(name, Moment, "moment")
        )
        _moves("moment", moment.name, q, moment.theta)
        self._elements.append(moment)
        return self

    def add_gravity(self, g: object) -> Model:
        """Add gravity g [m/s²]: every mass of the model weighs m·g, acting in −y.

        Parameters
        ----------
        g : number or sympy.Expr
            Acceleration of gravity [m/s²]; a constant, not known to be <= 0.

        Returns
        -------
        Model
            This model, for chaining.

        Raises
        ------
        ValueError
            If ``g`` is not a positive constant, or gravity was already added.
        """
        if any(isinstance(e, Gravity) for e in self._elements):
            raise ValueError("gravity was already added to this model (weights would double)")
        self._elements.append(Gravity(_constant("g", g, self.q, "positive")))
        return self

    # --- what the methods read ----------------------------------------------------------

    @property
    def elements(self) -> tuple[Any, ...]:
        """Every element, in the order added."""
        return tuple(self._elements)

    @property
    def bodies(self) -> tuple[PointMass | RigidBody, ...]:
        """The point masses and rigid bodies, in the order added."""
        return tuple(e for e in self._elements if isinstance(e, PointMass | RigidBody))

    @property
    def g(self) -> sympy.Expr:
        """Acceleration of gravity [m/s²]; 0 without :meth:`add_gravity`."""
        found = [e.g for e in self._elements if isinstance(e, Gravity)]
        return found[0] if found else sympy.Integer(0)

    @property
    def parameters(self) -> tuple[sympy.Symbol, ...]:
        """The constant symbols of the model, sorted by name."""
        found: set[sympy.Symbol] = set()
        for e in self._elements:
            for value in vars(e).values():
                if isinstance(value, sympy.Basic):
                    found |= value.free_symbols
        return tuple(sorted(found - {t}, key=lambda s: s.name))

    def _of(self, kind: type) -> list[Any]:
        return [e for e in self._elements if isinstance(e, kind)]

    @property
    def kinetic_energy(self) -> sympy.Expr:
        """T = Σ ½·m·(ẋ² + ẏ²) + Σ ½·J·θ̇² [J]."""
        total = sympy.Integer(0)
        for b in self.bodies:
            total += b.m * (b.x.diff(t) ** 2 + b.y.diff(t) ** 2) / 2
            if isinstance(b, RigidBody):
                total += b.J * b.theta.diff(t) ** 2 / 2
        return total

    @property
    def potential_energy(self) -> sympy.Expr:
        """V = Σ ½·k·e² + Σ m·g·y [J] (springs and weights)."""
        total = sum((s.k * s.elongation**2 / 2 for s in self._of(Spring)), sympy.Integer(0))
        return total + sum((b.m * self.g * b.y for b in self.bodies), sympy.Integer(0))

    @property
    def dissipation(self) -> sympy.Expr:
        """Rayleigh's dissipation function R = Σ ½·c·ė² [W]."""
        return sum((d.c * d.elongation.diff(t) ** 2 / 2 for d in self._of(Damper)),
                   sympy.Integer(0))

    @property
    def generalized_force(self) -> sympy.Expr:
        """Q = Σ (Fx·∂x/∂q + Fy·∂y/∂q) + Σ M·∂θ/∂q: the virtual work of the loads per δq."""
        q = self.q
        total = sympy.Integer(0)
        for f in self._of(Force):
            total += f.Fx * f.x.diff(q) + f.Fy * f.y.diff(q)
        for mo in self._of(Moment):
            total += mo.M * mo.theta.diff(q)
        return total
