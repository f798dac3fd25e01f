"""Counting the arithmetic operations of SymPy expressions (notebooks 08 and 09).

:func:`count_ops` walks an expression tree and counts multiplications,
additions (a subtraction *is* an addition), divisions, square roots,
negations and trigonometric calls, into an :class:`OpCount`.  The
formulas counted are the library's own (:mod:`rotations._kernels`), run on
SymPy symbols: see :mod:`rotations_course.programs`.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from rotations.quaternion import Quaternion

from .i18n import _

__all__ = ["OpCount", "count_ops"]


@dataclass(frozen=True)
class OpCount:
    """Numbers of arithmetic operations; ``+`` adds counts, ``* n`` repeats them.

    ``add`` includes subtractions; ``neg`` counts the sign changes that no
    subtraction could absorb (as in ``-a - b``); ``trig`` counts calls to
    ``sin``, ``cos``, ``atan2``...
    """

    mul: int = 0
    add: int = 0
    div: int = 0
    sqrt: int = 0
    neg: int = 0
    trig: int = 0

    def __add__(self, other):
        if other == 0:  # lets sum() start from 0
            return self
        if not isinstance(other, OpCount):
            return NotImplemented
        return OpCount(*(getattr(self, f.name) + getattr(other, f.name) for f in fields(self)))

    __radd__ = __add__

    def __mul__(self, n):
        if not isinstance(n, (int, np.integer)) or isinstance(n, bool):
            return NotImplemented
        return OpCount(*(getattr(self, f.name) * int(n) for f in fields(self)))

    __rmul__ = __mul__

    @property
    def total(self):
        """All operations together."""
        return sum(getattr(self, f.name) for f in fields(self))

    def as_dict(self):
        """``{"mul": ..., "add": ..., ...}``, every field."""
        return {f.name: getattr(self, f.name) for f in fields(self)}

    def __str__(self):
        parts = [f"{v} {k}" for k, v in self.as_dict().items() if v]
        return " + ".join(parts) if parts else _("0 operations")


class _Counter:
    """Walk a SymPy tree; ``visit`` returns whether a sign is left pending.

    A pending sign (the node is ``-(something)``) is free inside a sum,
    where it turns an addition into a subtraction; anywhere else it costs a
    negation.
    """

    def __init__(self, shared, doubling):
        if doubling not in ("mul", "add"):
            raise ValueError(f"doubling must be 'mul' or 'add', got {doubling!r}")
        self.shared = shared
        self.doubling = doubling
        self.memo = {}          # node -> its pending sign (shared mode)
        self.denominators = set()
        self.c = {f.name: 0 for f in fields(OpCount)}

    def root(self, e):
        if self.visit(e):
            self.c["neg"] += 1

    operand = root  # a sign that no sum can absorb costs a negation

    def visit(self, e):
        if e.is_Atom:
            return bool(e.is_Number and e < 0)
        if not self.shared:
            return self._visit(e)
        # -2 w z is 2 w z with its sign flipped: share the product.
        key, flip = e, False
        if e.is_Mul and e.as_coeff_Mul()[0] < 0:
            key, flip = -e, True
            if key.is_Atom:  # -x: nothing to share, the sign is pending
                return self.visit(key) ^ flip
        if key not in self.memo:
            self.memo[key] = self._visit(key)
        return self.memo[key] ^ flip

    def _visit(self, e):
        import sympy

        if e.is_Add:
            signs = [self.visit(a) for a in e.args]
            self.c["add"] += len(e.args) - 1
            return all(signs)
        if e.is_Mul:
            return self._mul(e)
        if e.is_Pow:
            return self._pow(e.base, e.exp)
        if isinstance(e, (sympy.sin, sympy.cos, sympy.tan, sympy.atan, sympy.atan2,
                          sympy.asin, sympy.acos)):
            for a in e.args:
                self.operand(a)
            self.c["trig"] += 1
            return False
        raise ValueError(
            f"count_ops has no rule for {type(e).__name__} (in {e}); "
            "it counts +, -, *, /, integer powers, square roots and trigonometric functions"
        )

    def _mul(self, e):
        coeff, factors = e.as_coeff_mul()
        sign = bool(coeff < 0)
        coeff = abs(coeff)
        num, den = 0, 0
        if coeff != 1:
            if coeff == 2 and self.doubling == "add":
                self.c["add"] += 1  # 2 a = a + a
            else:
                num += 1
        for f in factors:
            if f.is_Pow and f.exp.is_number and f.exp < 0:
                den += 1
                self._pow_factor(f.base, -f.exp)
            else:
                num += 1
                sign ^= self.visit(f)
        self.c["mul"] += max(num - 1, 0) + max(den - 1, 0)
        if den:
            self.c["div"] += 1
        return sign

    def _pow_factor(self, base, exp):
        """A denominator factor ``base**exp`` (``exp > 0``), counted on its own."""
        if self.shared:
            key = (base, exp)
            if key in self.denominators:
                return
            self.denominators.add(key)
        if self._pow(base, exp):
            self.c["neg"] += 1

    def _pow(self, base, exp):
        import sympy

        if exp.is_Integer and exp > 0:
            sign = self.visit(base)
            self.c["mul"] += int(exp) - 1
            return sign and int(exp) % 2 == 1
        if exp.is_Integer and exp < 0:
            self._pow_factor(base, -exp)
            self.c["div"] += 1
            return False
        if exp == sympy.Rational(1, 2):
            self.operand(base)
            self.c["sqrt"] += 1
            return False
        if exp == sympy.Rational(-1, 2):
            self._pow_factor(base, sympy.Rational(1, 2))
            self.c["div"] += 1
            return False
        raise ValueError(
            f"count_ops has no rule for the power {base}**{exp}: "
            "only integer powers and square roots are counted"
        )

    def result(self):
        return OpCount(**self.c)


def _expressions(exprs):
    """Flatten expressions, matrices, quaternions and nested lists into a list."""
    import sympy

    if isinstance(exprs, Quaternion):
        return [sympy.sympify(c) for c in exprs.components]
    if isinstance(exprs, sympy.MatrixBase):
        return list(exprs)
    if isinstance(exprs, (list, tuple, np.ndarray)):
        out = []
        for e in exprs:
            out.extend(_expressions(e))
        return out
    return [sympy.sympify(exprs)]


def count_ops(exprs, *, shared=False, doubling="mul"):
    """Count the arithmetic operations in SymPy expressions.

    Parameters
    ----------
    exprs : SymPy expression, Matrix, Quaternion, or a (nested) list of them
        Every output is counted; the counts are added.
    shared : bool
        If True, a subexpression that occurs several times (up to its sign)
        is counted once, as a program would keep it in a variable.  If
        False (the default) the tree is counted as written.
    doubling : ``"mul"`` or ``"add"``
        How to count ``2 a``: a multiplication, or the addition ``a + a``.

    Returns
    -------
    OpCount

    Notes
    -----
    The rules: a sum of ``n`` terms costs ``n - 1`` additions, a product of
    ``n`` factors ``n - 1`` multiplications (a numeric factor other than
    ``+-1`` counts, ``-1`` does not); dividing by one or several factors
    costs one division (``a / (b c)`` is one multiplication and one
    division); ``a**n`` costs ``n - 1`` multiplications, ``sqrt(a)`` one
    square root.  A minus sign is free inside a sum (``a - b`` is one
    addition) and costs a negation elsewhere (``-a - b`` is one addition and
    one negation).

    SymPy's own ``count_ops(e, visual=True)`` counts ``SUB`` apart from
    ``ADD`` and ``a**2`` as a ``POW``; on sums of products of distinct
    symbols the two counters agree once ``SUB`` is added to ``ADD``.

    Examples
    --------
    >>> import sympy
    >>> a, b, c, d = sympy.symbols("a b c d")
    >>> print(count_ops(a * b - c * d))
    2 mul + 1 add
    >>> print(count_ops(-a - b))
    1 add + 1 neg
    >>> print(count_ops([c + a * b, c - a * b], shared=True))
    1 mul + 2 add
    """
    counter = _Counter(shared, doubling)
    for e in _expressions(exprs):
        counter.root(e)
    return counter.result()
