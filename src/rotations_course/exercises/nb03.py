"""Exercises of notebook 03-complex-numbers."""

from __future__ import annotations

import cmath
import math

import numpy as np

from ..i18n import N_, _
from . import Mistake, call, describe_value, exercise, expect_close

NOTEBOOK = "03-complex-numbers"


def _close(a, b, atol=1e-9):
    try:
        return bool(np.allclose(np.asarray(a, dtype=complex), np.asarray(b, dtype=complex),
                                atol=atol, rtol=0))
    except (TypeError, ValueError):
        return False


def _pair(got, context):
    """A learner's (real, imaginary) pair, or a Mistake saying what it is instead."""
    if isinstance(got, (complex, np.complexfloating)):
        raise Mistake(_(
            "{context} should be a pair (real part, imaginary part) of real numbers, "
            "got the complex number {got}: the exercise asks you to use the formula"
        ).format(context=context, got=got))
    if not isinstance(got, (tuple, list)) or len(got) != 2:
        raise Mistake(_(
            "{context} should be a pair (real part, imaginary part), got "
            "{got}"
        ).format(context=context, got=describe_value(got)))
    return got


# ----------------------------------------------------------------------
# 03-half-angle: the number w such that w z w turns z by theta
# ----------------------------------------------------------------------
def _half_angle(theta):
    return np.exp(1j * theta / 2)


_THETAS = (np.pi / 2, 2.0, -0.7)
_Z = 0.8 - 0.3j


@exercise(
    "03-half-angle",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write half_angle(theta) returning a unit complex number w such that "
        "w * z * w is z turned by theta (radians) for every z."
    ),
    solution=_half_angle,
    mistakes=[
        (lambda th: np.exp(1j * th), "by 2 theta"),
        (lambda th: np.exp(-1j * th / 2), "by -theta"),
        (lambda th: np.exp(1j * np.deg2rad(th) / 2), "degrees"),
        (lambda th: np.cos(th / 2), "not a unit number"),
        (lambda th: 2 * np.exp(1j * th / 2), "not a unit number"),
        (lambda th: np.exp(1j * th) ** 0.25, "what must w^2 be"),
    ],
)
def _check_half_angle(answer):
    for theta in _THETAS:
        where = f"half_angle({theta:.6g})"
        value = call(answer, theta, what=where)
        try:
            w = complex(value)
        except (TypeError, ValueError):
            raise Mistake(_("{where} should be a complex number, got "
                            "{got}").format(where=where, got=describe_value(value))) from None
        if not math.isclose(abs(w), 1.0, abs_tol=1e-9):
            raise Mistake(_(
                "{where} = {w:.6g} is not a unit number (|w| = {modulus:.6g}): then "
                "w z w also stretches z by |w|^2"
            ).format(where=where, w=w, modulus=abs(w)))
        target = cmath.exp(1j * theta) * _Z
        got = w * _Z * w
        if _close(got, target):
            continue
        if _close(got, cmath.exp(2j * theta) * _Z):
            raise Mistake(_("{where}: with w = e^(i theta), w z w turns by 2 theta: "
                            "each side turns by arg w, and the two turns add").format(
                                where=where))
        if _close(got, cmath.exp(-1j * theta) * _Z):
            raise Mistake(_("{where}: your w z w turns by -theta; the sense is "
                            "counter-clockwise for theta > 0").format(where=where))
        if _close(w, cmath.exp(1j * math.radians(theta) / 2)):
            raise Mistake(_("{where}: theta is in radians, not degrees").format(where=where))
        raise Mistake(_(
            "{where}: w z w turns z by {turned:.4g} "
            "degrees, not by theta = {theta:.4g}: w z w = w^2 z, so "
            "what must w^2 be?"
        ).format(where=where, turned=math.degrees(cmath.phase(got / _Z)),
                 theta=math.degrees(theta)))


# ----------------------------------------------------------------------
# 03-polar
# ----------------------------------------------------------------------
def _polar(z):
    return (math.hypot(z.real, z.imag), math.atan2(z.imag, z.real))


@exercise(
    "03-polar",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write polar(z) returning (r, theta), the modulus and the argument in "
        "(-pi, pi] of the complex number z, from z.real and z.imag."
    ),
    solution=_polar,
    mistakes=[
        (lambda z: (math.hypot(z.real, z.imag), math.atan(z.imag / z.real)), "atan2"),
        (lambda z: (z.real**2 + z.imag**2, math.atan2(z.imag, z.real)), "square root"),
        (lambda z: (math.hypot(z.real, z.imag), math.degrees(math.atan2(z.imag, z.real))),
         "radians"),
        (lambda z: (math.hypot(z.real, z.imag), math.atan2(z.real, z.imag)), "atan2(y, x)"),
    ],
)
def _check_polar(answer):
    for z in [3 + 4j, -1 + 1j, -2 - 2j, 0.5 + 0j, 3j]:
        context = f"polar({str(z).strip('()')})"
        got = _pair(call(answer, z), context)
        r, theta = _polar(z)
        if _close(got[0], r * r) and not _close(r, r * r):
            raise Mistake(_(
                "{context}: the modulus is sqrt(x**2 + y**2) = {r:.4f}, you got "
                "{got:.4f} = x**2 + y**2 (the square root is missing)"
            ).format(context=context, r=r, got=got[0]))
        if not _close(got[0], r):
            raise Mistake(_("{context}: the modulus should be {r:.4f}, got "
                            "{got}").format(context=context, r=r,
                                            got=describe_value(got[0])))
        if _close(got[1], math.degrees(theta)) and not _close(theta, 0):
            raise Mistake(_(
                "{context}: the argument should be {theta:.4f} rad, you got "
                "{got:.4f}, which is in degrees: answer in radians"
            ).format(context=context, theta=theta, got=got[1]))
        if (z.real != 0 and _close(got[1], math.atan(z.imag / z.real))
                and not _close(got[1], theta)):
            raise Mistake(_(
                "{context}: the argument should be {theta:.4f}, got {got:.4f} = "
                "atan(y/x), which is off by pi in the left half-plane (x < 0): use "
                "atan2(y, x), which looks at the signs of x and y"
            ).format(context=context, theta=theta, got=got[1]))
        if _close(got[1], math.atan2(z.real, z.imag)) and not _close(got[1], theta):
            raise Mistake(_(
                "{context}: the argument should be {theta:.4f}, got {got:.4f}: the "
                "arguments of atan2 are swapped, it is atan2(y, x)"
            ).format(context=context, theta=theta, got=got[1]))
        if not _close(got[1], theta):
            raise Mistake(_(
                "{context}: the argument should be {theta:.4f}, got {got}"
            ).format(context=context, theta=theta, got=describe_value(got[1])))


# ----------------------------------------------------------------------
# 03-rotate-about
# ----------------------------------------------------------------------
def _rotate_about(z, c, theta):
    return c + cmath.exp(1j * theta) * (z - c)


@exercise(
    "03-rotate-about",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write rotate_about(z, c, theta) returning the point z turned by the angle "
        "theta (radians, counter-clockwise) about the centre c, all complex."
    ),
    solution=_rotate_about,
    mistakes=[
        (lambda z, c, theta: cmath.exp(1j * theta) * (z - c), "add c back"),
        (lambda z, c, theta: cmath.exp(1j * theta) * z, "about the origin"),
        (lambda z, c, theta: c + cmath.exp(-1j * theta) * (z - c), "clockwise"),
        (lambda z, c, theta: c + cmath.exp(1j * theta) * z, "z - c"),
    ],
)
def _check_rotate_about(answer):
    for z, c, theta in [(2 + 1j, 1 + 1j, math.pi / 2), (3 - 1j, -1 + 2j, 0.7)]:
        context = f"rotate_about({z}, {c}, {theta:.4f})"
        got = call(answer, z, c, theta)
        want = _rotate_about(z, c, theta)
        e = cmath.exp(1j * theta)
        traps = [
            (e * (z - c), N_("you turned z - c but forgot to add c back")),
            (e * z, N_("you turned z about the origin, not about c: turn z - c, then add c")),
            (c + e.conjugate() * (z - c),
             N_("you turned clockwise: a positive angle is counter-clockwise, e^(i theta)")),
            (c + e * z, N_("turn the offset z - c, not z itself")),
        ]
        for value, text in traps:
            if _close(got, value) and not _close(got, want):
                raise Mistake(_("{context}: expected {want:.4f}, got {value:.4f}: {text}").format(
                    context=context, want=want, value=value, text=_(text)))
        if not _close(got, want):
            raise Mistake(_("{context}: expected {want:.4f}, got {got}").format(
                context=context, want=want, got=describe_value(got)))


# ----------------------------------------------------------------------
# 03-matrix
# ----------------------------------------------------------------------
def _as_matrix(z):
    return np.array([[z.real, -z.imag], [z.imag, z.real]])


@exercise(
    "03-matrix",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write as_matrix(z) returning the 2x2 real NumPy array M such that "
        "M @ (u, v) gives the real and imaginary parts of z (u + iv)."
    ),
    solution=_as_matrix,
    mistakes=[
        (lambda z: np.array([[z.real, z.imag], [-z.imag, z.real]]), "conjugate"),
        (lambda z: np.array([[z.real, z.imag], [z.imag, z.real]]), "as_matrix(1j)"),
        (lambda z: np.array([z.real, z.imag]), "expected shape (2, 2)"),
    ],
)
def _check_matrix(answer):
    for z in [1j, 3 + 4j, -0.5 + 2j]:
        context = f"as_matrix({z})"
        got = np.asarray(call(answer, z))
        want = _as_matrix(z)
        if got.shape == (2, 2) and _close(got, want.T) and not _close(got, want):
            raise Mistake(_(
                "{context}: expected {want}, got the transpose, which "
                "is the matrix of the conjugate {conjugate}: the first column is "
                "z times 1, i.e. (x, y)"
            ).format(context=context, want=describe_value(want), conjugate=z.conjugate()))
        if got.shape == (2, 2) and not _close(got, want):
            raise Mistake(_(
                "{context}: expected {want}, got {got}; "
                "its columns should be z*1 = (x, y) and z*i = (-y, x)"
            ).format(context=context, want=describe_value(want), got=describe_value(got)))
        expect_close(got, want, context)
