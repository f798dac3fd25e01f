"""Symbolic derivations of the quaternion algebra (notebooks 03 and 04).

The multiplication table of the quaternions is *derived* here, not typed in:
:func:`derive_multiplication_table` takes Hamilton's four relations
``i**2 = j**2 = k**2 = i*j*k = -1`` as input (any values may be given
instead of ``-1``), and obtains the six products of two different units by
multiplying a relation on the left or on the right by a unit and
substituting a square, with SymPy's non-commutative symbols, one recorded
step at a time.  Change a relation and the table changes with it (and may
stop being associative, which :func:`associativity_failures` detects).

Other helpers:

* :class:`MultiplicationTable`, :func:`parse_table` (a table typed as text,
  such as the one on the slides, to be checked) and
  :func:`table_from_quaternion` (the table computed by
  :class:`rotations.Quaternion` on the basis units);
* :func:`reduce_units`, :func:`unit_components`, :func:`quaternion_to_expr`:
  expand products of expressions ``a + b i + c j + d k`` in non-commutative
  symbols and reduce them with a table (the sixteen-term product);
* :func:`pair_from_quaternion`, :func:`quaternion_from_pair`,
  :func:`cayley_dickson_product`: a quaternion as a pair of complex numbers,
  ``q = (w + x i) + (y + z i) j``, and the product
  ``(a + b j)(c + d j) = (a c - b conj(d)) + (a d + b conj(c)) j``;
* :func:`complex_to_matrix`: ``x + i y`` as the real matrix
  ``[[x, -y], [y, x]]``.

Convention of every table: the entry in row ``a`` and column ``b`` is the
product ``a b`` (row on the left), as on the slides.

Importing this module imports SymPy (``import rotations`` does not).
"""

from __future__ import annotations

import itertools
import numbers
from dataclasses import dataclass

import numpy as np
import sympy as sp

from rotations._backend import is_symbolic
from rotations.quaternion import Quaternion

from .i18n import _

__all__ = [
    "i",
    "j",
    "k",
    "UNITS",
    "DerivationError",
    "Step",
    "Derivation",
    "MultiplicationTable",
    "hamilton_relations",
    "derive_multiplication_table",
    "associativity_failures",
    "parse_table",
    "table_from_quaternion",
    "quaternion_to_expr",
    "reduce_units",
    "unit_components",
    "expr_to_quaternion",
    "pair_from_quaternion",
    "quaternion_from_pair",
    "cayley_dickson_product",
    "complex_to_matrix",
]

#: The imaginary units, as SymPy *non-commutative* symbols (``i*j != j*i``).
i, j, k = sp.symbols("i j k", commutative=False)

#: The basis ``1, i, j, k`` in the order of the rows and columns of a table.
UNITS = (sp.S.One, i, j, k)

_IMAGINARY = (i, j, k)
_NAMES = {sp.S.One: "1", i: "i", j: "j", k: "k"}


class DerivationError(ValueError):
    """A step of the derivation cannot be carried out with the given relations."""


# ----------------------------------------------------------------------
# Relations
# ----------------------------------------------------------------------
def hamilton_relations(i2=-1, j2=-1, k2=-1, ijk=-1):
    """Hamilton's relations as a dict ``{i**2: -1, j**2: -1, k**2: -1, i*j*k: -1}``.

    Pass another value for one of them to see what it changes, e.g.
    ``hamilton_relations(k2=1)`` or ``hamilton_relations(ijk=1)``.
    """
    values = (i2, j2, k2, ijk)
    return dict(zip(_RELATION_KEYS, (sp.sympify(v) for v in values), strict=True))


_RELATION_KEYS = (i**2, j**2, k**2, i * j * k)
_RELATION_TEXT = "i**2, j**2, k**2, i*j*k"


def _check_relations(relations):
    """The four values ``(i**2, j**2, k**2, i*j*k)`` of ``relations``, validated."""
    if isinstance(relations, (list, tuple)):
        try:
            relations = {eq.lhs: eq.rhs for eq in relations}
        except AttributeError:
            raise TypeError(
                "relations must be a dict {i**2: value, ...} or a list of "
                "sympy.Eq(i**2, value), ..."
            ) from None
    if not isinstance(relations, dict):
        raise TypeError(
            f"relations must be a dict {{i**2: value, ...}}, got {type(relations).__name__}"
        )
    keys = [sp.sympify(key) for key in relations]
    missing = [str(key) for key in _RELATION_KEYS if key not in keys]
    extra = [str(key) for key in keys if key not in _RELATION_KEYS]
    if missing or extra:
        parts = []
        if missing:
            parts.append("missing " + ", ".join(missing))
        if extra:
            parts.append("unexpected " + ", ".join(extra))
        raise ValueError(
            f"the relations must give exactly {_RELATION_TEXT} ({'; '.join(parts)})"
        )
    values = {sp.sympify(key): sp.sympify(v) for key, v in relations.items()}
    for key, value in values.items():
        if not value.is_commutative or value.has(*_IMAGINARY):
            raise ValueError(f"the value of {key} must be a real scalar, got {value}")
    return tuple(values[key] for key in _RELATION_KEYS)


# ----------------------------------------------------------------------
# Terms c * unit
# ----------------------------------------------------------------------
def _split(expr):
    """``c * u`` as ``(c, u)`` with ``u`` one of ``1, i, j, k``; else ValueError."""
    expr = sp.sympify(expr)
    if expr == 0:
        return sp.S.Zero, sp.S.One
    c, nc = expr.args_cnc()
    coeff = sp.Mul(*c)
    if not nc:
        return coeff, sp.S.One
    if len(nc) == 1 and nc[0] in _IMAGINARY:
        return coeff, nc[0]
    raise ValueError(f"{expr} is not a multiple of one unit 1, i, j or k")


def _word(expr):
    """The non-commutative part of a term as a tuple of units, powers unrolled."""
    _c, nc = sp.sympify(expr).args_cnc()
    word = []
    for factor in nc:
        if isinstance(factor, sp.Pow) and factor.base in _IMAGINARY:
            n = factor.exp
            if not (n.is_Integer and n > 0):
                raise ValueError(f"cannot reduce the power {factor}")
            word.extend([factor.base] * int(n))
        elif factor in _IMAGINARY:
            word.append(factor)
        else:
            raise ValueError(f"{factor} is not one of the units i, j, k")
    return tuple(word)


# ----------------------------------------------------------------------
# The table
# ----------------------------------------------------------------------
class MultiplicationTable:
    """A multiplication table of the basis ``1, i, j, k``.

    ``table[a, b]`` is the product ``a b`` (row ``a`` on the left), an
    expression ``c * u`` with ``u`` one of :data:`UNITS` (``a``, ``b`` may be
    given as units or as the strings ``"1", "i", "j", "k"``).  Printed as a
    grid; displayed as a LaTeX array in a notebook.
    """

    def __init__(self, entries):
        self._entries = {}
        for a in UNITS:
            for b in UNITS:
                if (a, b) not in entries:
                    raise ValueError(f"the table has no entry for {_NAMES[a]}*{_NAMES[b]}")
                value = sp.sympify(entries[a, b])
                _split(value)  # validates
                self._entries[a, b] = value

    @staticmethod
    def _unit(u):
        if isinstance(u, str):
            for unit, name in _NAMES.items():
                if u.strip() == name:
                    return unit
        else:
            u = sp.sympify(u)
            if u in UNITS:
                return u
        raise KeyError(f"{u!r} is not one of the units 1, i, j, k")

    def __getitem__(self, key):
        a, b = key
        return self._entries[self._unit(a), self._unit(b)]

    def product(self, a, b):
        """The product of two units as ``(coefficient, unit)``."""
        return _split(self[a, b])

    def rows(self):
        """The 16 entries as 4 lists, rows and columns in the order 1, i, j, k."""
        return [[self._entries[a, b] for b in UNITS] for a in UNITS]

    def as_matrix(self):
        """The entries as a 4x4 SymPy ``Matrix``."""
        return sp.Matrix(self.rows())

    def differences(self, other):
        """The cells where ``self`` and ``other`` differ: ``[(a*b, mine, theirs), ...]``."""
        out = []
        for a in UNITS:
            for b in UNITS:
                mine, theirs = self._entries[a, b], other[a, b]
                if sp.expand(mine - theirs) != 0:
                    out.append((f"{_NAMES[a]}{_NAMES[b]}", mine, theirs))
        return out

    def __eq__(self, other):
        if not isinstance(other, MultiplicationTable):
            return NotImplemented
        return not self.differences(other)

    __hash__ = None

    def __repr__(self):
        cells = [["·"] + [_NAMES[b] for b in UNITS]]
        cells += [[_NAMES[a]] + [str(e) for e in row] for a, row in zip(UNITS, self.rows(),
                                                                       strict=True)]
        width = max(len(c) for row in cells for c in row)
        lines = ["  ".join(c.rjust(width) for c in row) for row in cells]
        return "\n".join(lines)

    def _repr_latex_(self):
        head = " & ".join(["\\cdot"] + [_NAMES[b] for b in UNITS])
        body = [
            " & ".join([_NAMES[a]] + [sp.latex(e) for e in row])
            for a, row in zip(UNITS, self.rows(), strict=True)
        ]
        return (
            "$$\\begin{array}{c|cccc}" + head + " \\\\ \\hline "
            + " \\\\ ".join(body) + "\\end{array}$$"
        )


def parse_table(text):
    """Read a table typed as text, as on the slides::

        .   1   i   j   k
        1   1   i   j   k
        i   i  -1   k  -j
        j   j  -k  -1   i
        k   k   j  -i  -1

    The first line gives the column units (a leading corner mark such as
    ``.`` is ignored), each other line a row unit and its four products.
    """
    lines = [line.split() for line in text.strip().splitlines() if line.strip()]
    if len(lines) != 5:
        raise ValueError(f"a table has a header line and 4 rows, got {len(lines)} lines")
    header = lines[0][-4:]
    if len(lines[0]) not in (4, 5):
        raise ValueError(f"the header line must name the 4 columns, got {lines[0]}")
    names = {"i": i, "j": j, "k": k}
    cols = [MultiplicationTable._unit(h) for h in header]
    entries = {}
    for row in lines[1:]:
        if len(row) != 5:
            raise ValueError(f"each row has its unit and 4 entries, got {row}")
        a = MultiplicationTable._unit(row[0])
        for b, token in zip(cols, row[1:], strict=True):
            entries[a, b] = sp.sympify(token, locals=names)
    return MultiplicationTable(entries)


def associativity_failures(table):
    """The triples of units with ``(a b) c != a (b c)`` in ``table``.

    Returns a list of ``(word, left, right)``, e.g. ``("jij", i, -i)``;
    empty if the table is associative on the basis (hence everywhere).
    """
    out = []
    for a, b, c in itertools.product(UNITS, repeat=3):
        c1, u1 = table.product(a, b)
        c2, u2 = table.product(u1, c)
        left = c1 * c2 * u2
        c3, u3 = table.product(b, c)
        c4, u4 = table.product(a, u3)
        right = c3 * c4 * u4
        if sp.expand(left - right) != 0:
            out.append((_NAMES[a] + _NAMES[b] + _NAMES[c], left, right))
    return out


# ----------------------------------------------------------------------
# The derivation
# ----------------------------------------------------------------------
@dataclass(frozen=True)
class Step:
    """One step: from an equation, multiply by a unit, substitute a square, solve.

    Attributes
    ----------
    product : Expr
        The product derived, e.g. ``i*j``.
    start : Eq
        The equation the step starts from (a relation or an earlier result).
    side : str
        ``"left"`` or ``"right"``: where both sides are multiplied.
    factor : Symbol
        The unit they are multiplied by.
    multiplied : Eq
        ``start`` with both sides multiplied.
    relation : Eq
        The square substituted, e.g. ``Eq(k**2, -1)``.
    substituted : Eq
        ``multiplied`` after the substitution.
    result : Eq
        ``product = c * unit``.
    """

    product: sp.Expr
    start: sp.Eq
    side: str
    factor: sp.Symbol
    multiplied: sp.Eq
    relation: sp.Eq
    substituted: sp.Eq
    result: sp.Eq

    @property
    def operation(self):
        """E.g. ``"multiply on the right by k"``."""
        return _operation(self.side, self.factor)

    def lines(self):
        """The step as four short lines of text."""
        return [
            _("start from   {equation}").format(equation=_eq_str(self.start)),
            _("{operation}:  {equation}").format(operation=self.operation,
                                                 equation=_eq_str(self.multiplied)),
            _("use {relation}:  {equation}").format(relation=_eq_str(self.relation),
                                                    equation=_eq_str(self.substituted)),
            _("hence        {equation}").format(equation=_eq_str(self.result)),
        ]

    def latex_cells(self):
        """The step as six LaTeX cells: start, operation, multiplied, square, after, result."""
        return [
            _eq_latex(self.start),
            (_("\\times {factor} \\text{{ on the right}}") if self.side == "right"
             else _("\\times {factor} \\text{{ on the left}}")).format(factor=self.factor),
            _eq_latex(self.multiplied),
            _eq_latex(self.relation),
            _eq_latex(self.substituted),
            _eq_latex(self.result),
        ]

    def latex(self):
        """The step on one line, in LaTeX."""
        start, operation, multiplied, relation, substituted, result = self.latex_cells()
        return _(
            "{start} \\text{{, }} {operation} \\text{{: }} {multiplied}"
            " \\text{{; with }} {relation} \\text{{: }} {substituted}"
            " \\;\\Rightarrow\\; {result}"
        ).format(start=start, operation=operation, multiplied=multiplied,
                 relation=relation, substituted=substituted, result=result)

    def __repr__(self):
        return "\n".join(self.lines())

    def _repr_latex_(self):
        return "$" + self.latex() + "$"


def _operation(side, factor):
    """``"multiply on the right by k"`` (``side``: ``"right"`` or ``"left"``)."""
    if side == "right":
        return _("multiply on the right by {factor}").format(factor=factor)
    return _("multiply on the left by {factor}").format(factor=factor)


def _eq(lhs, rhs):
    return sp.Eq(lhs, rhs, evaluate=False)


def _eq_str(eq):
    return f"{eq.lhs} = {eq.rhs}"


def _eq_latex(eq):
    return f"{sp.latex(eq.lhs)} = {sp.latex(eq.rhs)}"


# (product derived, equation it starts from, side, factor).  The square of
# the factor is the relation substituted.  Starting points: the relation
# i*j*k, or an earlier result.
_PLAN = (
    (i * j, i * j * k, "right", k),
    (j * k, i * j * k, "left", i),
    (i * k, i * j, "left", i),
    (k * j, i * j, "right", j),
    (j * i, j * k, "left", j),
    (k * i, k * j, "left", k),
)


@dataclass(frozen=True)
class Derivation:
    """The result of :func:`derive_multiplication_table`.

    Attributes
    ----------
    relations : tuple of Eq
        The four relations used, ``i**2, j**2, k**2, i*j*k``.
    steps : tuple of Step
        The six derived products, in order.
    table : MultiplicationTable
        The full table: units times 1, the squares (given) and the six
        products of two different units (derived).
    """

    relations: tuple
    steps: tuple
    table: MultiplicationTable

    def results(self):
        """The six derived equations ``product = c * unit``."""
        return [s.result for s in self.steps]

    def associativity_failures(self):
        """See :func:`associativity_failures`."""
        return associativity_failures(self.table)

    def __repr__(self):
        out = [_("from {relations}").format(
            relations=", ".join(_eq_str(r) for r in self.relations))]
        for n, s in enumerate(self.steps, 1):
            out.append(_("step {n}, {product}:").format(n=n, product=s.product))
            out.extend("    " + line for line in s.lines())
        return "\n".join(out)

    def _repr_latex_(self):
        head = " & ".join(
            [""] + ["\\text{" + word + "}" for word in (
                _("from"), _("multiply"), _("gives"), _("use"), _("so"), _("hence"))]
        )
        rows = [
            " & ".join([f"\\text{{{n}.}}"] + s.latex_cells())
            for n, s in enumerate(self.steps, 1)
        ]
        return (
            "$$\\begin{array}{r|llllll}" + head + " \\\\ \\hline "
            + " \\\\ ".join(rows) + "\\end{array}$$"
        )


def derive_multiplication_table(relations=None):
    """Derive the table of ``1, i, j, k`` from the four defining relations.

    Parameters
    ----------
    relations : dict, optional
        ``{i**2: a, j**2: b, k**2: c, i*j*k: d}`` with the symbols
        :data:`i`, :data:`j`, :data:`k` of this module (a list of
        ``sympy.Eq`` is accepted too).  Default: Hamilton's relations, all
        equal to ``-1`` (see :func:`hamilton_relations`).

    Returns
    -------
    Derivation
        The steps and the table.

    Raises
    ------
    DerivationError
        If a step cannot solve for its product (its coefficient is 0, e.g.
        with ``k**2 = 0``).

    Notes
    -----
    The six steps (with Hamilton's values):

    1. ``ijk = -1`` times ``k`` on the right: ``ij k**2 = -k``, so ``ij = k``;
    2. ``ijk = -1`` times ``i`` on the left: ``i**2 jk = -i``, so ``jk = i``;
    3. ``ij = k`` times ``i`` on the left: ``i**2 j = ik``, so ``ik = -j``;
    4. ``ij = k`` times ``j`` on the right: ``i j**2 = kj``, so ``kj = -i``;
    5. ``jk = i`` times ``j`` on the left: ``j**2 k = ji``, so ``ji = -k``;
    6. ``kj = -i`` times ``k`` on the left: ``k**2 j = -ki``, so ``ki = j``.

    Only associativity and the given relations are used; nothing about the
    answer is typed in.
    """
    if relations is None:
        relations = hamilton_relations()
    values = _check_relations(relations)
    squares = dict(zip(_IMAGINARY, values[:3], strict=True))
    rel_eqs = tuple(_eq(key, v) for key, v in zip(_RELATION_KEYS, values, strict=True))
    known = {i * j * k: rel_eqs[3]}
    steps = []
    for product, source, side, factor in _PLAN:
        start = known[source]
        if side == "right":
            lhs, rhs = start.lhs * factor, start.rhs * factor
        else:
            lhs, rhs = factor * start.lhs, factor * start.rhs
        operation = _operation(side, factor)
        multiplied = _eq(lhs, rhs)
        relation = _eq(factor**2, squares[factor])
        lhs2 = sp.expand(lhs.subs(factor**2, squares[factor]))
        rhs2 = sp.expand(rhs.subs(factor**2, squares[factor]))
        substituted = _eq(lhs2, rhs2)
        result = _solve_for(product, lhs2, rhs2, operation, relation)
        known[product] = result
        steps.append(Step(product, start, side, factor, multiplied, relation,
                          substituted, result))
    entries = {}
    for u in UNITS:
        entries[sp.S.One, u] = u
        entries[u, sp.S.One] = u
    for u, value in squares.items():
        entries[u, u] = value
    for s in steps:
        a, b = _word(s.product)
        entries[a, b] = s.result.rhs
    return Derivation(rel_eqs, tuple(steps), MultiplicationTable(entries))


def _solve_for(product, lhs, rhs, operation, relation):
    """Solve ``lhs = rhs`` (two terms ``c * word``) for the word ``product``."""
    target = _word(product)
    sides = [(lhs, rhs), (rhs, lhs)]
    for here, there in sides:
        if here != 0 and _word(here) == target:
            coeff = sp.Mul(*here.args_cnc()[0])
            if coeff == 0 or coeff.is_zero:
                break
            value = sp.expand(there / coeff)
            try:
                _split(value)
            except ValueError:
                break
            return _eq(product, value)
    raise DerivationError(
        _("cannot solve for {product} after '{operation}' and {relation}: "
          "the equation became {lhs} = {rhs}").format(
            product=product, operation=operation, relation=_eq_str(relation), lhs=lhs, rhs=rhs)
    )


# ----------------------------------------------------------------------
# Expressions a + b i + c j + d k
# ----------------------------------------------------------------------
def quaternion_to_expr(q):
    """The expression ``w + x*i + y*j + z*k`` of a :class:`Quaternion` (non-commutative units)."""
    w, x, y, z = (sp.sympify(c) for c in q.components)
    return w + x * i + y * j + z * k


def reduce_units(expr, table=None):
    """Expand ``expr`` and reduce every product of units with ``table``.

    ``expr`` is a polynomial in the non-commutative units :data:`i`,
    :data:`j`, :data:`k` with commutative coefficients; the result is
    ``w + x*i + y*j + z*k``.  ``table`` defaults to the table derived from
    Hamilton's relations.
    """
    if table is None:
        table = _hamilton_table()
    total = sp.S.Zero
    for term in sp.Add.make_args(sp.expand(sp.sympify(expr))):
        c, _nc = term.args_cnc()
        coeff, unit = sp.Mul(*c), sp.S.One
        for u in _word(term):
            cu, unit = table.product(unit, u)
            coeff = coeff * cu
        total += coeff * unit
    return total


def unit_components(expr):
    """The coefficients ``(w, x, y, z)`` of ``1, i, j, k`` in a reduced expression."""
    parts = {u: sp.S.Zero for u in UNITS}
    for term in sp.Add.make_args(sp.expand(sp.sympify(expr))):
        c, nc = term.args_cnc()
        if not nc:
            unit = sp.S.One
        elif len(nc) == 1 and nc[0] in _IMAGINARY:
            unit = nc[0]
        else:
            raise ValueError(
                f"the term {term} is not reduced to one unit: call reduce_units first"
            )
        parts[unit] += sp.Mul(*c)
    return tuple(parts[u] for u in UNITS)


def expr_to_quaternion(expr):
    """The :class:`Quaternion` of a reduced expression ``w + x*i + y*j + z*k``."""
    return Quaternion(*unit_components(expr))


_HAMILTON_TABLE = None


def _hamilton_table():
    global _HAMILTON_TABLE
    if _HAMILTON_TABLE is None:
        _HAMILTON_TABLE = derive_multiplication_table().table
    return _HAMILTON_TABLE


def table_from_quaternion():
    """The table computed by :class:`rotations.Quaternion` on the basis units."""
    basis = {
        sp.S.One: Quaternion(1, 0, 0, 0),
        i: Quaternion(0, 1, 0, 0),
        j: Quaternion(0, 0, 1, 0),
        k: Quaternion(0, 0, 0, 1),
    }
    entries = {
        (a, b): quaternion_to_expr(basis[a] * basis[b]) for a in UNITS for b in UNITS
    }
    return MultiplicationTable(entries)


# ----------------------------------------------------------------------
# Cayley-Dickson: a quaternion is a pair of complex numbers
# ----------------------------------------------------------------------
def _conj(z):
    if is_symbolic(z):
        return sp.conjugate(z)
    return np.conj(z)


def pair_from_quaternion(q):
    """``q = (w + x i) + (y + z i) j`` as the complex pair ``(w + x i, y + z i)``.

    SymPy components give SymPy expressions (with ``sympy.I``), numbers give
    Python/NumPy complex numbers.
    """
    w, x, y, z = q.components
    if q.is_symbolic:
        return w + sp.I * x, y + sp.I * z
    if q.shape == ():
        return complex(w, x), complex(y, z)
    return np.asarray(w) + 1j * np.asarray(x), np.asarray(y) + 1j * np.asarray(z)


def quaternion_from_pair(a, b):
    """The :class:`Quaternion` ``a + b j`` of two complex numbers ``a``, ``b``."""
    if is_symbolic(a, b):
        a, b = sp.expand(a), sp.expand(b)
        return Quaternion(sp.re(a), sp.im(a), sp.re(b), sp.im(b))
    a, b = np.asarray(a), np.asarray(b)
    if a.ndim == 0 and b.ndim == 0:
        a, b = complex(a), complex(b)
        return Quaternion(a.real, a.imag, b.real, b.imag)
    return Quaternion(a.real, a.imag, b.real, b.imag)


def cayley_dickson_product(a, b, c, d):
    """``(a + b j)(c + d j) = (a c - b conj(d)) + (a d + b conj(c)) j``.

    ``a, b, c, d`` are complex numbers (Python, NumPy or SymPy); returns the
    pair of the product.  It is the Hamilton product because
    ``j z = conj(z) j`` for a complex ``z`` and ``j**2 = -1``.
    """
    return a * c - b * _conj(d), a * d + b * _conj(c)


# ----------------------------------------------------------------------
# Complex numbers as real matrices
# ----------------------------------------------------------------------
def complex_to_matrix(z):
    """The real 2x2 matrix ``[[x, -y], [y, x]]`` of ``z = x + i y``.

    A SymPy ``Matrix`` for a SymPy expression (real and imaginary parts from
    ``sympy.re``/``sympy.im``, so declare symbols ``real=True``), otherwise
    an ``ndarray``.
    """
    if is_symbolic(z):
        z = sp.expand(z)
        x, y = sp.re(z), sp.im(z)
        return sp.Matrix([[x, -y], [y, x]])
    if isinstance(z, numbers.Number) or np.ndim(z) == 0:
        z = complex(z)
        return np.array([[z.real, -z.imag], [z.imag, z.real]])
    z = np.asarray(z, dtype=complex)
    x, y = z.real, z.imag
    return np.stack([np.stack([x, -y], axis=-1), np.stack([y, x], axis=-1)], axis=-2)
