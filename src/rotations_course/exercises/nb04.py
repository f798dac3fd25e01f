"""Exercises of notebook 04-quaternion-algebra: a product, division, commuting, roots of -1."""

from __future__ import annotations

import numpy as np
import sympy as sp

from rotations import Quaternion

from ..algebra import i, j, k
from ..i18n import N_, _
from . import Mistake, call, describe_value, exercise, expect_close, require_quaternion

NOTEBOOK = "04-quaternion-algebra"


def _same(got, value):
    return isinstance(got, Quaternion) and got.allclose(value, atol=1e-9)


# ----------------------------------------------------------------------
# 04-product-by-hand
# ----------------------------------------------------------------------
P = Quaternion(1, 2, 3, 4)
Q = Quaternion(2, -1, 1, 3)


@exercise(
    "04-product-by-hand",
    notebook=NOTEBOOK,
    prompt=N_(
        "By hand, compute p q for p = 1 + 2i + 3j + 4k and q = 2 - i + j + 3k, "
        "and type the result as Quaternion(w, x, y, z) of numbers (not a SymPy "
        "expression); check it with Quaternion(1, 2, 3, 4) * Quaternion(2, -1, 1, 3)."
    ),
    solution=Quaternion(-11, 8, -3, 16),
    mistakes=[
        (Quaternion(-11, -2, 17, 6), "other order"),
        (Quaternion(15, 8, -3, 16), "minus"),
        (Quaternion(-11, 8, -3, 6), "expected -11 + 8i - 3j + 16k"),
        ((-11, 8, -3, 16), "should be a Quaternion"),
        (-11 + 8 * i - 3 * j + 16 * k, "SymPy expression"),
        (sp.Symbol("p", real=True) * sp.Symbol("q", real=True), "SymPy expression"),
    ],
)
def _check_product(answer):
    context = _("p q for p = 1 + 2i + 3j + 4k, q = 2 - i + j + 3k")
    if isinstance(answer, sp.Basic):
        raise Mistake(
            _("{context} should be a Quaternion, got the SymPy expression {answer}: in "
              "notebook 04, i, j, k are SymPy symbols; type the numbers as "
              "Quaternion(w, x, y, z), scalar first").format(context=context, answer=answer)
        )
    require_quaternion(answer, context)
    want = P * Q
    if _same(answer, Q * P) and not _same(answer, want):
        raise Mistake(
            _("{context}: you found {found}, which is q p, the product in the other "
              "order: the cross product V x V' changes sign when the factors swap").format(
                context=context, found=Q * P)
        )
    if (np.isclose(float(answer.w), 2 + 13) and not np.isclose(float(answer.w), want.w)):
        raise Mistake(
            _("{context}: the scalar part should be a a' - V.V' = 2 - 13 = -11, you got "
              "{got:g} = a a' + V.V': i**2 = j**2 = k**2 = -1 bring a minus "
              "sign").format(context=context, got=float(answer.w))
        )
    expect_close(answer, want, context)


# ----------------------------------------------------------------------
# 04-left-divide: solve a x = b, with a product that does not commute
# ----------------------------------------------------------------------
def _left_divide(a, b):
    return a.inverse() * b


_DIVIDE_CASES = (
    (Quaternion(1, 2, 3, 4), Quaternion(2, -1, 1, 3)),
    (Quaternion(0.5, -1, 0, 2), Quaternion(0, 1, 0, 0)),
)


@exercise(
    "04-left-divide",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write left_divide(a, b) returning the quaternion x such that a * x == b "
        "(a is not zero)."
    ),
    solution=_left_divide,
    mistakes=[
        (lambda a, b: b * a.inverse(), "x * a = b"),
        (lambda a, b: a.conjugate() * b, "a is not a unit quaternion"),
        (lambda a, b: b * a.conjugate() / a.norm2(), "x * a = b"),
        (lambda a, b: a * b, "expected"),
    ],
)
def _check_left_divide(answer):
    for a, b in _DIVIDE_CASES:
        where = f"left_divide({a}, {b})"
        got = require_quaternion(call(answer, a, b, what=where), where)
        want = a.inverse() * b
        if _same(got, want):
            continue
        if _same(got, b * a.inverse()):
            raise Mistake(
                _("{where}: b a^-1 solves x * a = b, not a * x = b: the product does "
                  "not commute, so multiply by a^-1 on the side where a is").format(where=where)
            )
        if _same(got, a.conjugate() * b):
            raise Mistake(
                _("{where}: a* b is right only when a is a unit quaternion; here "
                  "a is not a unit quaternion (|a|^2 = {norm2:g}): "
                  "a^-1 = a* / |a|^2").format(where=where, norm2=float(a.norm2()))
            )
        raise Mistake(_("{where}: expected {want}, got {got}; check: a * x should "
                        "be b, yours gives {product}").format(
                            where=where, want=want, got=got, product=a * got))


# ----------------------------------------------------------------------
# 04-commutes-with-i: which quaternions commute with i?
# ----------------------------------------------------------------------
def _commutes_with_i(q):
    return bool(np.isclose(q.y, 0.0) and np.isclose(q.z, 0.0))


_COMMUTE_CASES = (
    Quaternion(1, 0, 0, 0), Quaternion(0, 1, 0, 0), Quaternion(2, -3, 0, 0),
    Quaternion(0, 0, 1, 0), Quaternion(0, 0, 0, 1), Quaternion(1, 2, 0, 0.5),
    Quaternion(0, 0, 2, 3), Quaternion(1, 0, 0, -1e-3), Quaternion(3, 0, 0, 0),
    Quaternion(0, 1, 1, -1),
)


@exercise(
    "04-commutes-with-i",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write commutes_with_i(q) returning True exactly when q i = i q, from the "
        "components of q only (without multiplying quaternions)."
    ),
    solution=_commutes_with_i,
    mistakes=[
        (lambda q: bool(np.isclose(q.x, 0.0)), "commutes_with_i(i) should be True"),
        (lambda q: bool(np.isclose(q.x, 0) and np.isclose(q.y, 0)
                        and np.isclose(q.z, 0)), "a + b i"),
        (lambda q: bool(np.isclose(q.z, 0.0)), "commutes_with_i(j) should be False"),
        (lambda q: True, "commutes_with_i(j) should be False"),
        (lambda q: bool(np.isclose(q.y + q.z, 0.0)), "part across i"),
        (lambda q: "yes", "True or False"),
    ],
)
def _check_commutes_with_i(answer):
    unit_i = Quaternion(0, 1, 0, 0)
    for q in _COMMUTE_CASES:
        where = f"commutes_with_i({q})"
        got = call(answer, q, what=where)
        if not isinstance(got, (bool, np.bool_)):
            raise Mistake(_("{where} should be True or False, got {got}").format(
                where=where, got=describe_value(got)))
        expected = (q * unit_i).allclose(unit_i * q, atol=1e-12)
        if bool(got) == expected:
            continue
        if expected:
            raise Mistake(
                _("{where} should be True: q i - i q = 2 V x i, and V = "
                  "{vector} is "
                  "parallel to i (or zero): every a + b i commutes with i").format(
                    where=where,
                    vector=describe_value(np.array([q.x, q.y, q.z], dtype=float)))
            )
        raise Mistake(
            _("{where} should be False: q i - i q = 2 V x i is not zero, as V has a "
              "part across i (in j or k)").format(where=where)
        )


# ----------------------------------------------------------------------
# 04-roots-of-minus-one: quaternions whose square is -1
# ----------------------------------------------------------------------
_ROOTS = (
    Quaternion(0, 0.6, 0.8, 0),
    Quaternion(0, 0, 0.6, -0.8),
    Quaternion(0, 2 / 3, 1 / 3, 2 / 3),
)
_UNITS = [Quaternion(*row) for row in np.vstack([np.eye(4)[1:], -np.eye(4)[1:]])]


@exercise(
    "04-roots-of-minus-one",
    notebook=NOTEBOOK,
    prompt=N_(
        "Give a tuple of three different quaternions, none of them +-i, +-j or "
        "+-k, whose square is -1."
    ),
    solution=_ROOTS,
    mistakes=[
        ((Quaternion(0, 1, 1, 0), Quaternion(0, 0, 1, 1), Quaternion(0, 1, 0, 1)),
         "not a unit vector"),
        ((Quaternion(1, 1, 0, 0),) + _ROOTS[1:], "scalar part"),
        ((Quaternion(0, 1, 0, 0),) + _ROOTS[1:], "the units themselves"),
        ((_ROOTS[0], _ROOTS[0], _ROOTS[1]), "three different"),
        (_ROOTS[:2], "three"),
        ((-1, -1, -1), "should be a Quaternion"),
    ],
)
def _check_roots(answer):
    try:
        roots = list(answer)
    except TypeError:
        roots = None
    if roots is None or len(roots) != 3:
        raise Mistake(_("the answer should be a tuple of three quaternions, got "
                        "{answer}").format(answer=describe_value(answer)))
    for n, r in enumerate(roots):
        require_quaternion(r, _("quaternion {number}").format(number=n + 1))
        if any(_same(r, u) for u in _UNITS):
            raise Mistake(_("quaternion {number}, {root}, is one of the units themselves; "
                            "find others").format(number=n + 1, root=r))
        square = r * r
        if _same(square, Quaternion(-1, 0, 0, 0)):
            continue
        if not np.isclose(float(r.w), 0.0):
            raise Mistake(
                _("quaternion {number}, {root}: its square is {square}, not -1: a scalar "
                  "part a != 0 adds a vector part 2 a V to the square").format(
                    number=n + 1, root=r, square=square)
            )
        raise Mistake(
            _("quaternion {number}, {root}: its square is {square} = -|V|^2: V is not a "
              "unit vector (|V|^2 = "
              "{norm2:g})").format(
                number=n + 1, root=r, square=square,
                norm2=float(r.x) ** 2 + float(r.y) ** 2 + float(r.z) ** 2)
        )
    for m in range(3):
        for n in range(m):
            if _same(roots[m], roots[n]):
                raise Mistake(_("quaternions {first} and {second} are the same: give "
                                "three different ones").format(first=n + 1, second=m + 1))
