"""Exercises of notebook 01-euler-angles: compose a sequence, find its lock, use the lock."""

from __future__ import annotations

import numpy as np

from rotations.euler import euler_to_matrix
from rotations.matrices import rot_x, rot_y, rot_z

from ..i18n import N_, _
from . import Mistake, call, describe_value, exercise, expect_close

NOTEBOOK = "01-euler-angles"


# ----------------------------------------------------------------------
# 01-euler-xyz: the matrix of the intrinsic sequence "XYZ"
# ----------------------------------------------------------------------
def _euler_xyz(a, b, c):
    return rot_x(a) @ rot_y(b) @ rot_z(c)


_XYZ_INPUTS = ((0.3, -0.5, 1.1), (1.2, 0.4, -0.7))


@exercise(
    "01-euler-xyz",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write euler_xyz(a, b, c): the matrix of the intrinsic sequence 'XYZ' "
        "(a about x, then b about the new y, then c about the newest z), "
        "built from rot_x, rot_y and rot_z."
    ),
    solution=_euler_xyz,
    mistakes=[
        (lambda a, b, c: rot_z(c) @ rot_y(b) @ rot_x(a), "reversed order"),
        (lambda a, b, c: rot_x(a) * rot_y(b) * rot_z(c), "entry by entry"),
        (lambda a, b, c: rot_x(c) @ rot_y(b) @ rot_z(a), "euler_xyz(0.3, -0.5, 1.1)"),
        (lambda a, b, c: rot_x(a) @ rot_y(b), "expected"),
    ],
)
def _check_euler_xyz(answer):
    for a, b, c in _XYZ_INPUTS:
        where = f"euler_xyz({a}, {b}, {c})"
        got = call(answer, a, b, c, what=where)
        try:
            got = np.asarray(got, dtype=float)
        except (TypeError, ValueError):
            raise Mistake(
                _("{where} should be a 3x3 matrix, got {got}").format(
                    where=where, got=describe_value(got))
            ) from None
        if got.shape != (3, 3):
            raise Mistake(_("{where} should be a 3x3 matrix, got shape {shape}").format(
                where=where, shape=got.shape))
        if np.allclose(got, rot_z(c) @ rot_y(b) @ rot_x(a)):
            raise Mistake(_(
                "{where}: you multiplied in the reversed order, rot_z(c) @ rot_y(b) "
                "@ rot_x(a), which is the extrinsic sequence 'xyz' (turns about the "
                "fixed axes); turns about the moving axes multiply in the order they "
                "are made"
            ).format(where=where))
        if np.allclose(got, rot_x(a) * rot_y(b) * rot_z(c)):
            raise Mistake(_(
                "{where}: `*` multiplies NumPy arrays entry by entry; the matrix "
                "product is `@`"
            ).format(where=where))
        expect_close(got, euler_to_matrix([a, b, c], "XYZ"), where)


# ----------------------------------------------------------------------
# 01-lock-angles: where does a sequence lock?
# ----------------------------------------------------------------------
def _lock_angles(seq):
    if seq[0].lower() == seq[2].lower():  # proper Euler: first axis = last
        return (0.0, np.pi)
    return (-np.pi / 2, np.pi / 2)  # Tait-Bryan: three different axes


_LOCK_CASES = ("ZYX", "xzy", "ZXZ", "yxy", "XYZ", "zyz")


def _lock_answer(value, where):
    try:
        arr = np.sort(np.asarray(list(value), dtype=float).ravel())
    except (TypeError, ValueError):
        raise Mistake(
            _("{where} should be a tuple of angles, got {got}").format(
                where=where, got=describe_value(value))
        ) from None
    return arr


@exercise(
    "01-lock-angles",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write lock_angles(seq) returning the values (radians, in a tuple) of "
        "the middle angle at which the Euler sequence seq locks, within its "
        "range: [-pi/2, pi/2] for Tait-Bryan sequences, [0, pi] for proper "
        "Euler sequences."
    ),
    solution=_lock_angles,
    mistakes=[
        (lambda seq: (-np.pi / 2, np.pi / 2), "proper Euler"),
        (lambda seq: (-90, 90) if seq[0].lower() != seq[2].lower() else (0, 180),
         "degrees"),
        (lambda seq: (np.pi / 2,) if seq[0].lower() != seq[2].lower() else (np.pi,),
         "expected 2 values"),
        (lambda seq: (0.0, np.pi) if seq.isupper() else (-np.pi / 2, np.pi / 2),
         "lock_angles('ZYX'): 'ZYX' has three different axes"),
        (lambda seq: (-np.pi / 4, np.pi / 4), "lock_angles('ZYX'): expected"),
    ],
)
def _check_lock_angles(answer):
    for seq in _LOCK_CASES:
        where = f"lock_angles({seq!r})"
        got = _lock_answer(call(answer, seq, what=where), where)
        expected = np.sort(np.asarray(_lock_angles(seq)))
        proper = seq[0].lower() == seq[2].lower()
        if got.size != expected.size:
            raise Mistake(_(
                "{where}: expected 2 values of the middle angle, got {size} "
                "({got}); a sequence locks at both ends of its range"
            ).format(where=where, size=got.size, got=describe_value(got)))
        if np.allclose(got, np.rad2deg(expected)):
            raise Mistake(_(
                "{where}: {got} looks like degrees; the course's "
                "code works in radians (np.deg2rad converts)"
            ).format(where=where, got=describe_value(got)))
        if proper and np.allclose(got, [-np.pi / 2, np.pi / 2]):
            raise Mistake(_(
                "{where}: {seq} is a proper Euler sequence (first axis = last): "
                "it locks when the middle angle is 0 or pi, where the first and the "
                "last axles coincide; +-pi/2 is the lock of Tait-Bryan sequences"
            ).format(where=where, seq=repr(seq)))
        if not proper and np.allclose(got, [0.0, np.pi]):
            raise Mistake(_(
                "{where}: {seq} has three different axes (a Tait-Bryan "
                "sequence): it locks at -pi/2 and pi/2; 0 and pi are the locks of "
                "proper Euler sequences (first axis = last)"
            ).format(where=where, seq=repr(seq)))
        expect_close(got, expected, where)


# ----------------------------------------------------------------------
# 01-another-triple: two triples, one matrix, at the lock
# ----------------------------------------------------------------------
_GIVEN = (0.7, np.pi / 2, 0.2)
_ANOTHER = (0.5, np.pi / 2, 0.0)


@exercise(
    "01-another-triple",
    notebook=NOTEBOOK,
    prompt=N_(
        "The 'ZYX' angles (0.7, pi/2, 0.2) (radians) are at the lock. Give "
        "another triple (yaw, pitch, roll) with roll = 0 that gives the same "
        "rotation matrix."
    ),
    solution=_ANOTHER,
    mistakes=[
        ((0.9, np.pi / 2, 0.0), "yaw - roll"),
        ((0.7, np.pi / 2, 0.0), "not the same rotation"),
        ((np.rad2deg(0.5), 90.0, 0.0), "degrees"),
        ((0.5, 1.5708, 0.0), "use np.pi / 2"),
        (_GIVEN, "the triple given"),
        ("0.5, pi/2, 0", "three numbers"),
    ],
)
def _check_another_triple(answer):
    try:
        got = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        got = None
    if got is None or got.shape != (3,):
        raise Mistake(
            _("the answer should be three numbers (yaw, pitch, roll) in radians, got "
              "{got}").format(got=describe_value(answer))
        )
    if np.allclose(got, _GIVEN):
        raise Mistake(_("that is the triple given: find another one, with roll = 0"))
    if np.isclose(abs(got[1]), 90.0):
        raise Mistake(_(
            "{got} looks like degrees; the angles are in radians "
            "(pitch pi/2, not 90)"
        ).format(got=describe_value(got)))
    if abs(got[2]) > 1e-9:
        raise Mistake(_("the roll should be 0, got {roll:.6g}").format(roll=got[2]))
    target = euler_to_matrix(_GIVEN, "ZYX")
    matrix = euler_to_matrix(got, "ZYX")
    if np.allclose(matrix, target, atol=1e-9):
        return
    if 0 < abs(got[1] - np.pi / 2) < 1e-3 and np.allclose(matrix, target, atol=1e-3):
        raise Mistake(_(
            "{got} is nearly right, but its pitch {pitch:.6g} is a "
            "rounded pi/2, which is not quite at the lock (the matrices differ by "
            "{difference:.1e}): use np.pi / 2, not a rounded value"
        ).format(got=describe_value(got), pitch=got[1],
                 difference=np.abs(matrix - target).max()))
    if np.isclose(got[1], np.pi / 2) and np.isclose(
        np.cos(got[0] - (_GIVEN[0] + _GIVEN[2])), 1.0
    ):
        raise Mistake(_(
            "{got} keeps yaw + roll = 0.9, the rule at pitch -90 "
            "degrees; at pitch +90 degrees only yaw - roll is determined"
        ).format(got=describe_value(got)))
    raise Mistake(_(
        "{got} is not the same rotation as (0.7, pi/2, 0.2): with "
        "roll 0 the yaw alone must do what yaw and roll did together"
    ).format(got=describe_value(got)))
