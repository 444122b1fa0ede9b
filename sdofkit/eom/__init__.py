r"""Equations of motion of one-degree-of-freedom systems, symbolically (chapters 2 and 3).

Describe a system as a :class:`Model` of point masses, rigid bodies, springs, dampers and
loads moving in a plane with one generalized coordinate q(t); derive its equation of
motion three ways and see that they agree; then find its equilibria, linearise it and
judge the stability of each equilibrium.

=========================  ===============================================================
name                       what it does
=========================  ===============================================================
:data:`t`                  the time symbol
:func:`coordinate`         the generalized coordinate q(t)
:class:`Model`             ``add_mass``, ``add_rigid_body``, ``add_spring``, ``add_damper``,
                           ``add_force``, ``add_moment``, ``add_gravity``
:func:`dalembert`          dynamic equilibrium: one force or moment balance
:func:`virtual_work`       δW = 0 for a virtual displacement δq
:func:`lagrange`           Lagrange's equation with L = T − V, Rayleigh's R and Q
:class:`EquationOfMotion`  ``expr = 0``; m*, c*, k*, p* when linear; ``terms``
:func:`equilibria`         static equilibrium positions
:func:`linearize`          first-order Taylor series about an equilibrium
:func:`stability`          stable, indifferent or unstable, from ẍ + a·ẋ + b·x = 0
:func:`to_first_order`     the numeric right-hand side f(t, y) for ``solve_ivp``
:func:`simulate`           the (nonlinear) motion in time, as a :class:`~sdofkit.Response`
:func:`latex`              LaTeX with dots for time derivatives
:func:`latex_terms`        LaTeX of an equation's terms, element by element
``examples``               the named models of the lectures, with their textbook results
=========================  ===============================================================
"""

from . import examples
from ._analysis import Stability, equilibria, linearize, stability
from ._dalembert import DalembertNotApplicable, dalembert
from ._equation import EquationOfMotion, latex, latex_terms
from ._methods import lagrange, virtual_work
from ._model import Model, coordinate, t
from ._numeric import simulate, to_first_order

__all__ = [
    "DalembertNotApplicable",
    "EquationOfMotion",
    "Model",
    "Stability",
    "coordinate",
    "dalembert",
    "equilibria",
    "examples",
    "lagrange",
    "latex",
    "latex_terms",
    "linearize",
    "simulate",
    "stability",
    "t",
    "to_first_order",
    "virtual_work",
]
