"""Exercises of notebook 05-quaternion-rotations: build, compose and apply rotations."""

from __future__ import annotations

import numpy as np

from rotations.quaternion import Quaternion
from rotations.quaternion import same_rotation as _same_rotation

from ..i18n import N_, _
from . import (
    Mistake,
    call,
    describe_value,
    exercise,
    expect_close,
    expect_same_rotation,
    require_quaternion,
)

NOTEBOOK = "05-quaternion-rotations"


# ----------------------------------------------------------------------
# 05-axis-angle: the quaternion of a rotation given by an axis and an angle
# ----------------------------------------------------------------------
def _axis_angle_solution(axis, angle):
    n = np.asarray(axis, dtype=float)
    n = n / np.linalg.norm(n)
    return Quaternion(np.cos(angle / 2), *(np.sin(angle / 2) * n))


def _full_angle(axis, angle):
    n = np.asarray(axis, dtype=float)
    n = n / np.linalg.norm(n)
    return Quaternion(np.cos(angle), *(np.sin(angle) * n))


def _axis_not_normalised(axis, angle):
    n = np.asarray(axis, dtype=float)
    return Quaternion(np.cos(angle / 2), *(np.sin(angle / 2) * n))


def _sin_cos_swapped(axis, angle):
    n = np.asarray(axis, dtype=float)
    n = n / np.linalg.norm(n)
    return Quaternion(np.sin(angle / 2), *(np.cos(angle / 2) * n))


_AXIS_ANGLE_CASES = (
    ((0.0, 0.0, 1.0), np.pi / 2),
    ((1.0, 2.0, 2.0), 2 * np.pi / 3),
    ((0.0, 1.0, 0.0), np.pi),
    ((1.0, -1.0, 0.5), 0.3),
)


@exercise(
    "05-axis-angle",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write axis_angle_to_quaternion(axis, angle), the unit quaternion of the "
        "rotation by angle (radians) about axis (any non-zero 3-vector)."
    ),
    solution=_axis_angle_solution,
    mistakes=[
        (_full_angle, "half the angle"),
        (_axis_not_normalised, "normalise the axis"),
        (_sin_cos_swapped, "expected"),
        (lambda axis, angle: (np.cos(angle / 2), *axis), "should be a Quaternion"),
    ],
)
def _axis_angle(answer):
    for axis, angle in _AXIS_ANGLE_CASES:
        context = _("axis_angle_to_quaternion({axis}, {angle:.0f} degrees)").format(
            axis=describe_value(np.array(axis)), angle=np.rad2deg(angle))
        got = require_quaternion(call(answer, axis, angle, what=context), context)
        expected = Quaternion.from_axis_angle(axis, angle)
        if _same_rotation(got, expected):
            continue
        if _same_rotation(got, _full_angle(axis, angle)):
            raise Mistake(
                _("{context}: you used the full angle; q (0 + v) q* turns by twice "
                  "the angle of q, so use half the angle: cos(angle/2) + sin(angle/2) n "
                  "(expected {expected}, got {got})").format(
                    context=context, expected=describe_value(expected),
                    got=describe_value(got))
            )
        norm = float(np.sqrt(float(got.norm2())))
        if abs(norm - 1) > 1e-6:
            raise Mistake(
                _("{context}: the result has norm {norm:.4f}, not 1; normalise the axis "
                  "first, n = axis / |axis| (expected {expected})").format(
                    context=context, norm=norm, expected=describe_value(expected))
            )
        expect_same_rotation(got, expected, context)


# ----------------------------------------------------------------------
# 05-compose: "first qz, then qx"
# ----------------------------------------------------------------------
_QZ = Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
_QX = Quaternion.from_axis_angle([1, 0, 0], np.pi / 2)


@exercise(
    "05-compose",
    notebook=NOTEBOOK,
    prompt=N_(
        "With qz, a quarter turn about z, and qx, a quarter turn about x, give the "
        "quaternion of the rotation 'first qz, then qx'."
    ),
    solution=_QX * _QZ,
    mistakes=[
        (_QZ * _QX, "stands on the right"),
        (_QX + _QZ, "sum"),
        ((_QX * _QZ).as_array(), "should be a Quaternion"),
    ],
)
def _compose(answer):
    got = require_quaternion(answer, _("the answer"))
    expected = _QX * _QZ
    if _same_rotation(got, expected):
        return
    if _same_rotation(got, _QZ * _QX):
        raise Mistake(
            _("you wrote qz * qx, which is 'first qx, then qz': as with matrices "
              "(R2 R1 v), the rotation applied first stands on the right")
        )
    if got.allclose(_QX + _QZ, atol=1e-9):
        raise Mistake(
            _("a sum of quaternions is not the composition of their rotations "
              "(it is not even a unit quaternion): multiply them")
        )
    expect_same_rotation(got, expected, _("first qz, then qx"))


# ----------------------------------------------------------------------
# 05-rotate: the rotation formula by hand
# ----------------------------------------------------------------------
def _rotate_solution(q, v):
    return (q * Quaternion.pure(v) * q.conjugate()).vector


def _one_sided(q, v):
    return (q * Quaternion.pure(v)).vector


def _conjugate_on_the_left(q, v):
    return (q.conjugate() * Quaternion.pure(v) * q).vector


_ROTATE_CASES = (
    (Quaternion.from_axis_angle([0, 0, 1], np.pi / 2), (1.0, 0.0, 0.0)),
    (Quaternion.from_axis_angle([1, 1, 1], 2 * np.pi / 3), (1.0, 2.0, 3.0)),
    (Quaternion.from_axis_angle([1, -2, 0.5], 1.0), (0.0, 0.5, -1.0)),
)


@exercise(
    "05-rotate",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write rotate_by_hand(q, v) returning the vector part of q (0 + v) q* as an "
        "array of 3 numbers, with Quaternion.pure (Quaternion.pure(v) is 0 + v), "
        "products and conjugate only."
    ),
    solution=_rotate_solution,
    mistakes=[
        (_one_sided, "q*"),
        (_conjugate_on_the_left, "opposite"),
        (lambda q, v: q * Quaternion.pure(v) * q.conjugate(), "3 numbers"),
    ],
)
def _rotate(answer):
    for q, v in _ROTATE_CASES:
        context = f"rotate_by_hand({q}, {describe_value(np.array(v))})"
        got = call(answer, q, np.array(v), what=context)
        if isinstance(got, Quaternion):
            raise Mistake(
                _("{context} returned the Quaternion {got}; return its vector part, "
                  "an array of 3 numbers (.vector)").format(context=context, got=got)
            )
        expected = q.to_matrix() @ np.array(v)
        try:
            arr = np.asarray(got, dtype=float)
        except (TypeError, ValueError):
            arr = None  # expect_close below says what is wrong
        if arr is not None and arr.shape == (3,):
            if np.allclose(arr, _one_sided(q, v), atol=1e-9) and not np.allclose(
                arr, expected, atol=1e-9
            ):
                raise Mistake(
                    _("{context}: you computed q (0 + v) alone; multiply by q* on the "
                      "right too (expected {expected}, got "
                      "{got})").format(context=context, expected=describe_value(expected),
                                       got=describe_value(arr))
                )
            if np.allclose(arr, q.conjugate().to_matrix() @ np.array(v), atol=1e-9):
                raise Mistake(
                    _("{context}: q* (0 + v) q rotates by the opposite angle; q goes "
                      "on the left and q* on the right (expected {expected})").format(
                        context=context, expected=describe_value(expected))
                )
        expect_close(got, expected, context)
