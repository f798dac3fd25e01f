"""Exercises of notebook 08-cost-and-performance: count, weigh, decide."""

from __future__ import annotations

import numbers

import numpy as np

from rotations.quaternion import Quaternion

from ..i18n import N_, _
from ..opcount import OpCount, count_ops
from . import Mistake, call, describe_value, exercise

NOTEBOOK = "08-cost-and-performance"


# ----------------------------------------------------------------------
# 08-z-product-count
# ----------------------------------------------------------------------
def _z_product_cost():
    """The count of the product of two rotations about z, from the formula."""
    import sympy

    w1, z1, w2, z2 = sympy.symbols("w1 z1 w2 z2", real=True)
    return count_ops(Quaternion(w1, 0, 0, z1) * Quaternion(w2, 0, 0, z2))


def _as_pair(answer):
    if isinstance(answer, OpCount):
        return answer.mul, answer.add
    if (
        isinstance(answer, (tuple, list))
        and len(answer) == 2
        and all(isinstance(a, numbers.Integral) and not isinstance(a, bool) for a in answer)
    ):
        return int(answer[0]), int(answer[1])
    raise Mistake(
        _("give a pair of integers (multiplications, additions), e.g. (16, 12), "
          "or the OpCount that count_ops returns; got {got}").format(
            got=describe_value(answer))
    )


@exercise(
    "08-z-product-count",
    notebook=NOTEBOOK,
    prompt=N_("Count by hand: how many multiplications and additions does the product of "
              "two rotations about z, (w1 + z1 k)(w2 + z2 k), cost? Answer (mul, add)."),
    solution=(4, 2),
    mistakes=[
        ((16, 12), "general product"),
        ((2, 4), "swapped"),
        ((4, 4), "one addition"),
        ("4 mul + 2 add", "pair of integers"),
    ],
)
def _z_product(answer):
    cost = _z_product_cost()
    expected = (cost.mul, cost.add)
    got = _as_pair(answer)
    if got == expected:
        return
    if got == (16, 12):
        raise Mistake(_(
            "(16, 12) is the cost of a general product; here x = y = 0 in both "
            "factors, so most of the sixteen terms vanish: count the terms left"
        ))
    if got == expected[::-1]:
        raise Mistake(
            _("you swapped the two numbers: the answer is (multiplications, additions), "
              "got {got}").format(got=got)
        )
    if got[0] == expected[0] and got[1] == 2 * expected[1]:
        raise Mistake(
            _("the multiplications are right ({mul}), but a sum of two terms takes "
              "one addition, not two").format(mul=got[0])
        )
    raise Mistake(
        _("expected {mul} multiplications and {add} additions, got {got}: "
          "write (w1 + z1 k)(w2 + z2 k) out with k k = -1 and count the products and "
          "sums that are left").format(mul=expected[0], add=expected[1], got=got)
    )


# ----------------------------------------------------------------------
# 08-memory
# ----------------------------------------------------------------------
_SHAPES = {
    "matrix": (3, 3),
    "quaternion": (4,),
    "axis-angle": (4,),
    "rotation vector": (3,),
}


def _memory(n, representation, dtype):
    numbers_per_rotation = {"matrix": 9, "quaternion": 4, "axis-angle": 4,
                            "rotation vector": 3}[representation]
    return n * numbers_per_rotation * np.dtype(dtype).itemsize


_MEMORY_CASES = [
    (1000, "quaternion", np.float64),
    (1000, "matrix", np.float64),
    (250, "axis-angle", np.float64),
    (250, "rotation vector", np.float64),
    (10**6, "quaternion", np.float32),
    (10**6, "matrix", np.float32),
]


@exercise(
    "08-memory",
    notebook=NOTEBOOK,
    prompt=N_("Write memory(n, representation, dtype) returning the bytes that n rotations "
              "take in an array of that dtype."),
    solution=_memory,
    mistakes=[
        (lambda n, r, d: n * {"matrix": 9, "quaternion": 4, "axis-angle": 4,
                              "rotation vector": 3}[r], "not bytes"),
        (lambda n, r, d: n * {"matrix": 16, "quaternion": 4, "axis-angle": 4,
                              "rotation vector": 3}[r] * 8, "9 numbers"),
        (lambda n, r, d: n * {"matrix": 9, "quaternion": 4, "axis-angle": 3,
                              "rotation vector": 3}[r] * 8, "axis-angle stores"),
        (lambda n, r, d: n * {"matrix": 9, "quaternion": 4, "axis-angle": 4,
                              "rotation vector": 4}[r] * 8, "rotation vector stores"),
        (lambda n, r, d: n * {"matrix": 9, "quaternion": 4, "axis-angle": 4,
                              "rotation vector": 3}[r] * 8, "takes 4 bytes"),
    ],
)
def _memory_check(answer):
    for n, rep, dtype in _MEMORY_CASES:
        expected = np.empty((n, *_SHAPES[rep]), dtype=dtype).nbytes
        shown = f"memory({n}, {rep!r}, np.{np.dtype(dtype).name})"
        got = call(answer, n, rep, dtype, what=shown)
        if isinstance(got, (bool, np.bool_)) or not isinstance(got, (numbers.Integral,
                                                                      numbers.Real)):
            raise Mistake(_("{call} should be a number of bytes, got {got}").format(
                call=f"memory({n}, {rep!r}, ...)", got=describe_value(got)))
        if got == expected:
            continue
        context = _("{call}: expected {expected} bytes, got {got}").format(
            call=shown, expected=expected, got=describe_value(got))
        size = np.dtype(dtype).itemsize
        if got * size == expected:
            raise Mistake(_("{context}: that is the count of numbers, not bytes; "
                            "multiply by the size of one number (np.dtype(dtype).itemsize)"
                            ).format(context=context))
        if size == 4 and got == 2 * expected:
            raise Mistake(_("{context}: a float32 number takes 4 bytes, not 8 "
                            "(use np.dtype(dtype).itemsize)").format(context=context))
        per = got / (n * size)
        if rep == "matrix" and per == 16:
            raise Mistake(_("{context}: a rotation matrix is 3x3, 9 numbers (a 4x4 "
                            "homogeneous matrix also holds a translation)"
                            ).format(context=context))
        if rep == "axis-angle" and per == 3:
            raise Mistake(_("{context}: axis-angle stores the unit axis (3 numbers) and "
                            "the angle (1); 3 numbers is the rotation vector angle * axis"
                            ).format(context=context))
        if rep == "rotation vector" and per == 4:
            raise Mistake(_("{context}: a rotation vector stores only angle * axis, "
                            "3 numbers").format(context=context))
        raise Mistake(context)


# ----------------------------------------------------------------------
# 08-break-even
# ----------------------------------------------------------------------
def _break_even(convert, direct, matrix):
    if direct <= matrix:
        raise ValueError("converting never pays off when the matrix is not cheaper per vector")
    n = 1
    while convert + n * matrix >= n * direct:
        n += 1
    return n


_BREAK_EVEN_CASES = [(100, 30, 15), (30, 30, 15), (24, 30, 15), (0, 30, 15), (45, 30, 15),
                     (39, 28, 15)]


def _ceil_ratio(convert, direct, matrix):
    return -(-convert // (direct - matrix))


@exercise(
    "08-break-even",
    notebook=NOTEBOOK,
    prompt=N_("Write break_even(convert, direct, matrix): the smallest number of vectors N "
              "for which converting once and applying the matrix is strictly cheaper."),
    solution=_break_even,
    mistakes=[
        (_ceil_ratio, "a tie"),
        (lambda c, d, m: c // (d - m), "still costs more"),
        (lambda c, d, m: c / (d - m) + 1, "an integer"),
        (lambda c, d, m: 1, "still costs more"),
    ],
)
def _break_even_check(answer):
    for convert, direct, matrix in _BREAK_EVEN_CASES:
        expected = _break_even(convert, direct, matrix)
        shown = f"break_even({convert}, {direct}, {matrix})"
        got = call(answer, convert, direct, matrix, what=shown)
        if isinstance(got, bool) or not isinstance(got, numbers.Integral):
            raise Mistake(_("{call} should be an integer number of vectors, got {got}"
                            ).format(call=shown, got=describe_value(got)))
        got = int(got)
        if got == expected:
            continue
        head = _("{call}: expected {expected}, got {got}").format(
            call=shown, expected=expected, got=got)
        if got < 1:
            raise Mistake(_("{head}: a number of vectors is at least 1").format(head=head))
        conv, dir_ = convert + got * matrix, got * direct
        costs = _("at N = {n} converting costs {convert} + {n} x {matrix} = {total} "
                  "operations and the direct formula {n} x {direct} = {direct_total}").format(
            n=got, convert=convert, matrix=matrix, total=conv, direct=direct,
            direct_total=dir_)
        if conv == dir_:
            raise Mistake(_("{head}: {costs}, a tie: converting is not yet strictly cheaper"
                            ).format(head=head, costs=costs))
        if conv > dir_:
            raise Mistake(_("{head}: {costs}, so converting still costs more").format(
                head=head, costs=costs))
        raise Mistake(_("{head}: converting is already cheaper at N = {expected} "
                        "(the smallest such N is asked)").format(head=head, expected=expected))
