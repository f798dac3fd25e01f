"""Exercises of notebook 02-rotation-matrices: a moved axis, recognise, the lerp's det."""

from __future__ import annotations

import numpy as np

from rotations import rodrigues, rot_x, rot_y, rot_z

from ..i18n import N_, _
from . import Mistake, call, describe_value, exercise, expect_close

NOTEBOOK = "02-rotation-matrices"


def _matrix(value, where):
    try:
        M = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise Mistake(_("{where} should be a 3x3 matrix, got {got}").format(
            where=where, got=describe_value(value))) from None
    if M.shape != (3, 3):
        raise Mistake(_("{where} should be a 3x3 matrix, got shape {shape}").format(
            where=where, shape=M.shape))
    return M


# ----------------------------------------------------------------------
# 02-moved-axis: a turn about an axis that a rotation has moved
# ----------------------------------------------------------------------
def _moved_axis(R, angle):
    return R @ rot_x(angle) @ R.T


_MOVED_CASES = (
    ("rot_z(pi/2)", rot_z(np.pi / 2), 0.6),
    ("rot_y(0.4) @ rot_z(-1.1)", rot_y(0.4) @ rot_z(-1.1), -1.3),
)


@exercise(
    "02-moved-axis",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write moved_axis(R, angle): the matrix of a turn by angle about the "
        "axis R e_x (where R takes the x axis), built from R, rot_x and matrix "
        "products only (no rodrigues)."
    ),
    solution=_moved_axis,
    mistakes=[
        (lambda R, a: rot_x(a) @ R, "first R, then a turn about the fixed x"),
        (lambda R, a: R @ rot_x(a), "first a turn about x, then R"),
        (lambda R, a: R.T @ rot_x(a) @ R, "R.T @ rot_x(angle) @ R"),
        (lambda R, a: R @ rot_x(a) * R.T, "entry by entry"),
        (lambda R, a: rot_x(a), "about the fixed x axis"),
    ],
)
def _check_moved_axis(answer):
    for name, R, angle in _MOVED_CASES:
        where = f"moved_axis({name}, {angle})"
        got = _matrix(call(answer, R.copy(), angle, what=where), where)
        expected = rodrigues(R[:, 0], angle)
        if np.allclose(got, expected, atol=1e-9):
            continue
        if np.allclose(got, R @ rot_x(angle) * R.T):
            raise Mistake(_(
                "{where}: `*` multiplies NumPy arrays entry by entry; the matrix "
                "product is `@`"
            ).format(where=where))
        if np.allclose(got, rot_x(angle)):
            raise Mistake(_(
                "{where}: that is the turn about the fixed x axis; the axis asked "
                "for is R e_x, where R has taken x"
            ).format(where=where))
        if np.allclose(got, rot_x(angle) @ R):
            raise Mistake(_(
                "{where}: rot_x(angle) @ R is 'first R, then a turn about the "
                "fixed x': it does not leave the axis R e_x in place. Undo R, turn "
                "about x, redo R"
            ).format(where=where))
        if np.allclose(got, R @ rot_x(angle)):
            raise Mistake(_(
                "{where}: R @ rot_x(angle) is 'first a turn about x, then R': it "
                "moves the axis R e_x. Undo R first (R.T), turn about x, then redo R"
            ).format(where=where))
        if np.allclose(got, R.T @ rot_x(angle) @ R):
            raise Mistake(_(
                "{where}: R.T @ rot_x(angle) @ R turns about R.T e_x, not R e_x: "
                "the matrix that acts first is on the right, so R.T goes there"
            ).format(where=where))
        raise Mistake(_(
            "{where}: not the turn by {angle} about R e_x = "
            "{axis} (it should leave that axis in place; yours "
            "sends it to {image})"
        ).format(where=where, angle=angle, axis=describe_value(R[:, 0]),
                 image=describe_value(got @ R[:, 0])))


# ----------------------------------------------------------------------
# 02-is-rotation: recognise a rotation matrix
# ----------------------------------------------------------------------
def _is_rotation(M):
    M = np.asarray(M, dtype=float)
    return bool(
        np.allclose(M.T @ M, np.eye(3), atol=1e-9)
        and np.isclose(np.linalg.det(M), 1.0, atol=1e-9)
    )


def _is_rotation_cases():
    R = rot_z(0.7) @ rot_y(-1.1) @ rot_x(2.3)  # round-off: R^T R is not exactly I
    n = np.array([1.0, 2.0, 2.0]) / 3
    return (
        (N_("a product of three rotations"), R, True),
        (N_("the reflection diag(1, 1, -1)"), np.diag([1.0, 1.0, -1.0]), False),
        (N_("the shear [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]] (det 1)"),
         np.array([[1.0, 0.5, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]), False),
        (N_("2 R, a rotation scaled by 2"), 2 * R, False),
        (N_("the midpoint of the entries of I and a half turn"),
         (np.eye(3) + rodrigues(n, np.pi)) / 2, False),
        (N_("minus the identity (det -1)"), -np.eye(3), False),
        (N_("the identity"), np.eye(3), True),
    )


@exercise(
    "02-is-rotation",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write is_rotation(M) returning True exactly when the 3x3 array M is a "
        "rotation matrix (M^T M = I and det M = 1, within a tolerance 1e-9)."
    ),
    solution=_is_rotation,
    mistakes=[
        (lambda M: bool(np.allclose(M.T @ M, np.eye(3))), "reflection"),
        (lambda M: bool(np.isclose(np.linalg.det(M), 1.0)), "shear"),
        (lambda M: bool((M.T @ M == np.eye(3)).all() and np.linalg.det(M) == 1),
         "tolerance"),
        (lambda M: "yes", "True or False"),
    ],
)
def _check_is_rotation(answer):
    for name, M, expected in _is_rotation_cases():
        where = f"is_rotation({_(name)})"  # name: English, tested below
        got = call(answer, M.copy(), what=where)
        if not isinstance(got, (bool, np.bool_)):
            raise Mistake(_("{where} should be True or False, got {got}").format(
                where=where, got=describe_value(got)))
        if bool(got) == expected:
            continue
        if expected:
            raise Mistake(_(
                "{where} should be True: floating-point round-off makes M^T M "
                "differ from I by about 1e-16, so compare with a tolerance "
                "(np.allclose, np.isclose), never with =="
            ).format(where=where))
        if "reflection" in name or "det -1" in name:
            raise Mistake(_(
                "{where} should be False: it satisfies M^T M = I but it is a "
                "reflection, det = -1; check the determinant too"
            ).format(where=where))
        if "shear" in name:
            raise Mistake(_(
                "{where} should be False: det = 1 but M^T M is not I (the columns "
                "are not perpendicular unit vectors); check M^T M = I too"
            ).format(where=where))
        raise Mistake(_("{where} should be False: M^T M is not the identity").format(
            where=where))


# ----------------------------------------------------------------------
# 02-smallest-det: how far from a rotation does the entrywise lerp go?
# ----------------------------------------------------------------------
def _smallest_det(alpha):
    return (0.5, (1 + np.cos(alpha)) / 2)


_ALPHAS = (np.pi / 2, 2.0, np.pi / 3, np.pi)


@exercise(
    "02-smallest-det",
    notebook=NOTEBOOK,
    prompt=N_(
        "For M(t) = (1 - t) R0 + t R1, with R1 = R0 followed by a turn of angle "
        "alpha (radians): write smallest_det(alpha) returning (t, det) where "
        "det M(t) is smallest over [0, 1], from the law of det M, by hand."
    ),
    solution=_smallest_det,
    mistakes=[
        (lambda a: (0.5, 1 - (1 - np.cos(a)) / 4), "forgot the factor 2"),
        (lambda a: (0.5, 0.0), "only for a half turn"),
        (lambda a: (0.5, (1 + np.cos(np.deg2rad(a))) / 2), "degrees"),
        (lambda a: (a / 2, (1 + np.cos(a)) / 2), "t(1-t) is largest"),
        (lambda a: (0.5, np.cos(a / 2)), "squared"),
        (lambda a: 0.5, "two numbers"),
    ],
)
def _check_smallest_det(answer):
    for alpha in _ALPHAS:
        where = f"smallest_det({alpha:.6g})"
        value = call(answer, alpha, what=where)
        try:
            got = np.asarray(value, dtype=float).ravel()
        except (TypeError, ValueError):
            got = None
        if got is None or got.shape != (2,):
            raise Mistake(_("{where} should be two numbers (t, det), got "
                            "{got}").format(where=where, got=describe_value(value)))
        t, det = got
        c = np.cos(alpha)
        if not 0 <= t <= 1:
            raise Mistake(_("{where}: t = {t:.6g} is not in [0, 1], where t is a "
                            "fraction of the way from R0 to R1, not an angle").format(
                                where=where, t=t))
        if not np.isclose(t, 0.5):
            raise Mistake(_("{where}: det M(t) = 1 - 2t(1-t)(1 - cos alpha) is "
                            "smallest where t(1-t) is largest; not at t = "
                            "{t:.6g}").format(where=where, t=t))
        if np.isclose(det, 1 - (1 - c) / 4) and not np.isclose(c, 1):
            raise Mistake(_("{where}: det = {det:.6g}: at t = 1/2, 2t(1-t) = 1/2; "
                            "you forgot the factor 2 of the law").format(where=where, det=det))
        if np.isclose(det, 0.0) and not np.isclose(c, -1):
            raise Mistake(_("{where}: det = 0 happens only for a half turn "
                            "(alpha = pi); use the law with this alpha").format(where=where))
        if np.isclose(det, (1 + np.cos(np.deg2rad(alpha))) / 2):
            raise Mistake(_("{where}: det = {det:.6g} treats alpha as degrees; "
                            "alpha is in radians (np.cos takes radians)").format(
                                where=where, det=det))
        if np.isclose(det, np.cos(alpha / 2)) and not np.isclose(det, (1 + c) / 2):
            raise Mistake(_("{where}: det = {det:.6g} = cos(alpha/2); the "
                            "determinant is |z|^2, the modulus squared").format(
                                where=where, det=det))
        expect_close(det, (1 + c) / 2, _("{where}: the smallest det").format(where=where))


# ----------------------------------------------------------------------
# 02-singular-midpoint: build two rotations whose entrywise midpoint is singular
# ----------------------------------------------------------------------
_SINGULAR = (np.eye(3), rot_z(np.pi))


def _rotation_or_mistake(M, which):
    err = np.abs(M.T @ M - np.eye(3)).max()
    if err > 1e-9:
        raise Mistake(_("{which} is not a rotation: |M^T M - I| up to {err:.3g}").format(
            which=which, err=err))
    if np.linalg.det(M) < 0:
        raise Mistake(_("{which} has det -1: a reflection (or -I), not a rotation").format(
            which=which))


@exercise(
    "02-singular-midpoint",
    notebook=NOTEBOOK,
    prompt=N_(
        "Give two rotation matrices (R0, R1), neither the identity times -1, "
        "whose entrywise midpoint (R0 + R1) / 2 is singular (det 0)."
    ),
    solution=_SINGULAR,
    mistakes=[
        ((np.eye(3), -np.eye(3)), "R1 has det -1"),
        ((np.eye(3), np.eye(3)), "R1 = R0"),
        ((np.eye(3), rot_z(np.pi / 2)), "det of the midpoint is 0.5"),
        ((np.eye(3), rot_z(3.14159)), "use np.pi"),
        ((np.eye(3), 2 * rot_z(np.pi)), "not a rotation"),
        (np.eye(3), "a pair"),
    ],
)
def _check_singular_midpoint(answer):
    try:
        pair = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        pair = None
    if pair is None or pair.shape != (2, 3, 3):
        raise Mistake(_("the answer should be a pair (R0, R1) of 3x3 matrices, got "
                        "{got}").format(got=describe_value(answer)))
    R0, R1 = pair
    _rotation_or_mistake(R0, "R0")
    _rotation_or_mistake(R1, "R1")
    if np.allclose(R0, R1):
        raise Mistake(_("R1 = R0: the midpoint is R0 itself, a rotation (det 1)"))
    det = np.linalg.det((R0 + R1) / 2)
    if abs(det) < 1e-12:
        return
    angle = np.arccos(np.clip((np.trace(R1 @ R0.T) - 1) / 2, -1, 1))
    if abs(det) < 1e-4:
        raise Mistake(_(
            "nearly: the turn from R0 to R1 is {angle:.8f} rad, a rounded pi, and "
            "the midpoint's det is {det:.1e}; use np.pi"
        ).format(angle=angle, det=det))
    raise Mistake(_(
        "the det of the midpoint is {det:.4g}: R1 is R0 followed by a turn of "
        "{degrees:.1f} degrees; by the law of det M at t = 1/2, which "
        "turn makes it 0?"
    ).format(det=det, degrees=np.rad2deg(angle)))
