"""Exercises of notebook 06-interpolation-slerp: slerp by hand, its angle, its power form,
squad's control points."""

from __future__ import annotations

import numpy as np

from rotations.interpolation import angular_distance, nlerp, slerp
from rotations.quaternion import Quaternion
from rotations.quaternion import same_rotation as _close_up_to_sign

from ..i18n import N_, _
from . import (
    Mistake,
    call,
    describe_value,
    exercise,
    expect_close,
    expect_same_rotation,
    quiet,
    require_quaternion,
)

NOTEBOOK = "06-interpolation-slerp"


def _has_nan(q):
    return bool(np.any(np.isnan(q.as_array())))


# The inputs of the checks.  Q . R > 0; with -R the dot product is negative.
_Q = Quaternion.from_axis_angle([1.0, 2.0, 3.0], 0.8)
_R = Quaternion.from_axis_angle([-1.0, 0.5, 2.0], 2.2)
#: q = r exactly, q . r = 1 exactly: theta = 0.
_SAME = Quaternion(0.5, 0.5, 0.5, 0.5)
#: A unit quaternion whose q . q rounds to 1.0000000000000002.
_ROUNDED = Quaternion(0.2, 0.4, 0.4, 0.8)


# ----------------------------------------------------------------------
# 06-slerp: implement slerp, checked on its edge cases
# ----------------------------------------------------------------------
def _slerp_solution(q, r, t):
    d = q.dot(r)
    if d < 0:  # -r is the same rotation: take the short way
        r, d = -r, -d
    d = min(d, 1.0)  # rounding may push q.r above 1
    theta = np.arccos(d)
    if theta < 1e-6:  # sin(theta) = 0: use the limit, lerp
        return ((1 - t) * q + t * r).normalized()
    return (np.sin((1 - t) * theta) * q + np.sin(t * theta) * r) / np.sin(theta)


def _slerp_no_sign_flip(q, r, t):
    d = min(q.dot(r), 1.0)
    theta = np.arccos(d)
    if theta < 1e-6:
        return ((1 - t) * q + t * r).normalized()
    return (np.sin((1 - t) * theta) * q + np.sin(t * theta) * r) / np.sin(theta)


def _slerp_nan_weights(q, r, t):
    d = q.dot(r)
    if d < 0:
        r, d = -r, -d
    theta = np.arccos(min(d, 1.0))
    a = np.sin((1 - t) * theta) / np.sin(theta)  # 0 / 0 = NaN when q = r
    b = np.sin(t * theta) / np.sin(theta)
    return a * q + b * r


def _slerp_divides_by_zero(q, r, t):
    d = q.dot(r)
    if d < 0:
        r, d = -r, -d
    theta = np.arccos(min(d, 1.0))
    return (np.sin((1 - t) * theta) * q + np.sin(t * theta) * r) / np.sin(theta)


def _slerp_no_clip(q, r, t):
    d = q.dot(r)
    if d < 0:
        r, d = -r, -d
    theta = np.arccos(d)
    if theta < 1e-6:
        return ((1 - t) * q + t * r).normalized()
    return (np.sin((1 - t) * theta) * q + np.sin(t * theta) * r) / np.sin(theta)


def _slerp_3d_angle(q, r, t):
    d = q.dot(r)
    if d < 0:
        r, d = -r, -d
    theta = 2 * np.arccos(min(d, 1.0))
    if theta < 1e-6:
        return ((1 - t) * q + t * r).normalized()
    return (np.sin((1 - t) * theta) * q + np.sin(t * theta) * r) / np.sin(theta)


def _call_slerp(answer, q, r, t, context, trap=None):
    try:
        with quiet():
            got = call(answer, q, r, t, what=context)
    except Mistake as m:
        if trap is None:
            raise
        raise Mistake(_("{mistake}; {trap}").format(mistake=m, trap=_(trap))) from None
    return require_quaternion(got, context)


_THETA_ZERO_TRAP = N_(
    "here q = r, so θ = 0 and sin θ = 0: sin((1-t)θ) / sin θ is 0/0; when θ "
    "is (nearly) 0, return the limit, the normalised lerp (1-t) q + t r (or q)"
)
_CLIP_TRAP = N_(
    "here q = r, but q·r is computed as 1.0000000000000002 by rounding, and "
    "arccos of a number above 1 is NaN: clip q·r to at most 1 before arccos"
)


@exercise(
    "06-slerp",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write my_slerp(q, r, t) with the sine-weight formula: the short way "
        "(replace r by -r when q·r < 0), finite at θ = 0, robust to rounding."
    ),
    solution=_slerp_solution,
    mistakes=[
        (_slerp_no_sign_flip, "you forgot the sign flip when q·r < 0"),
        (_slerp_nan_weights, "sin θ = 0"),
        (_slerp_divides_by_zero, "sin θ = 0"),
        (_slerp_no_clip, "clip q·r"),
        (nlerp, "that is nlerp"),
        (_slerp_3d_angle, "θ is the 4-D angle"),
        (lambda q, r, t: (1 - t) * q + t * r, "expected"),
    ],
)
def _slerp_check(answer):
    # 1. A generic pair, at the ends and in between.
    for t in (0.0, 1.0, 0.25, 0.5):
        context = _("my_slerp(q, r, {t:g}) with q = {q}, r = {r}").format(t=t, q=_Q, r=_R)
        got = _call_slerp(answer, _Q, _R, t, context)
        expected = slerp(_Q, _R, t)
        if _has_nan(got):
            raise Mistake(_("{context}: got NaN ({got}); expected {expected}").format(
                context=context, got=got, expected=expected))
        if _close_up_to_sign(got, expected):
            continue
        if _close_up_to_sign(got, nlerp(_Q, _R, t)):
            raise Mistake(_(
                "{context}: that is nlerp, the normalised chord: the right path at the "
                "wrong speed; use the sine weights (expected {expected}, got {got})"
            ).format(context=context, expected=expected, got=got))
        if _close_up_to_sign(got, _slerp_3d_angle(_Q, _R, t)):
            raise Mistake(_(
                "{context}: θ is the 4-D angle between q and r, arccos(q·r), half the "
                "3-D rotation angle; you used 2 arccos(q·r) (expected {expected}, "
                "got {got})"
            ).format(context=context, expected=expected, got=got))
        expect_same_rotation(got, expected, context)
    # 2. theta = 0 exactly.
    context = _("my_slerp(q, q, 0.3) with q = {q} (θ = 0)").format(q=_SAME)
    got = _call_slerp(answer, _SAME, _SAME, 0.3, context, trap=_THETA_ZERO_TRAP)
    if _has_nan(got):
        raise Mistake(_("{context}: got NaN; {trap}").format(
            context=context, trap=_(_THETA_ZERO_TRAP)))
    expect_same_rotation(got, _SAME, context)
    # 3. q . r < 0: the short way is towards -r.
    r = -_R
    for t in (0.5, 0.25):
        context = _("my_slerp(q, r, {t:g}) with q = {q}, r = {r} (q·r < 0)").format(
            t=t, q=_Q, r=r)
        got = _call_slerp(answer, _Q, r, t, context)
        expected = slerp(_Q, r, t)
        if _close_up_to_sign(got, expected):
            continue
        if _close_up_to_sign(got, slerp(_Q, r, t, shortest=False)):
            raise Mistake(_(
                "{context}: you forgot the sign flip when q·r < 0: this path turns "
                "{long:.1f} degrees the long way; "
                "replace r by -r (the same rotation) to turn "
                "{short:.1f} degrees (expected "
                "{expected}, got {got})"
            ).format(context=context, long=np.rad2deg(2 * np.arccos(_Q.dot(r))),
                     short=np.rad2deg(angular_distance(_Q, r)), expected=expected, got=got))
        expect_same_rotation(got, expected, context)
    # 4. q = r with q . r rounded above 1.
    context = _("my_slerp(q, q, 0.5) with q = {q}").format(q=_ROUNDED)
    got = _call_slerp(answer, _ROUNDED, _ROUNDED, 0.5, context, trap=_CLIP_TRAP)
    if _has_nan(got):
        raise Mistake(_("{context}: got NaN; {trap}").format(
            context=context, trap=_(_CLIP_TRAP)))
    expect_same_rotation(got, _ROUNDED, context)


# ----------------------------------------------------------------------
# 06-angle-between: the 3-D angle between two orientations
# ----------------------------------------------------------------------
def _angle_solution(q, r):
    # the atan2 form: accurate for small angles too (|q - r| and |q + r|,
    # with r flipped to the side of q)
    if q.dot(r) < 0:
        r = -r
    return 4 * np.arctan2((q - r).norm(), (q + r).norm())


@exercise(
    "06-angle-between",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write rotation_angle_between(q, r), the 3-D angle (radians, in [0, pi]) "
        "of the rotation taking orientation q to orientation r."
    ),
    solution=_angle_solution,
    mistakes=[
        (lambda q, r: np.arccos(min(abs(q.dot(r)), 1.0)), "half the 3-D"),
        (lambda q, r: 2 * np.arccos(min(q.dot(r), 1.0)), "use |q·r|"),
        (lambda q, r: 2 * np.arccos(abs(q.dot(r))), "clip"),
    ],
)
def _angle_check(answer):
    cases = (
        (_Q, _R, "q·r > 0"),
        (_Q, -_R, "q·r < 0"),
        (_ROUNDED, _ROUNDED, _("q = r, with q·r rounded to 1.0000000000000002")),
    )
    for q, r, note in cases:
        context = f"rotation_angle_between({q}, {r}) ({note})"
        with quiet():
            got = call(answer, q, r, what=context)
        expected = angular_distance(q, r)
        try:
            value = float(got)
        except (TypeError, ValueError):
            raise Mistake(_("{context} should be a number, got {value}").format(
                context=context, value=describe_value(got))) from None
        if np.isnan(value):
            raise Mistake(_(
                "{context}: got NaN; q·r is computed as {dot!r} by rounding and "
                "arccos of a number above 1 is NaN: clip |q·r| to at most 1"
            ).format(context=context, dot=q.dot(r)))
        if abs(value - expected) < 1e-9:
            continue
        if expected > 0 and abs(value - expected / 2) < 1e-9:
            raise Mistake(_(
                "{context}: expected {expected:.6f}, got {value:.6f}: arccos(q·r) is "
                "the 4-D angle between q and r, half the 3-D rotation angle"
            ).format(context=context, expected=expected, value=value))
        if abs(value - (2 * np.pi - expected)) < 1e-9:
            raise Mistake(_(
                "{context}: expected {expected:.6f}, got {value:.6f}, the long way "
                "round: -r is the same orientation as r, so use |q·r|"
            ).format(context=context, expected=expected, value=value))
        expect_close(value, expected, context)


# ----------------------------------------------------------------------
# 06-power-form: the slides' s(t) = (r q^-1)^t q
# ----------------------------------------------------------------------
def _power_solution(q, r, t):
    return (r * q.inverse()) ** t * q


@exercise(
    "06-power-form",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write power_slerp(q, r, t) = (r q^-1)^t q with the Quaternion operations "
        "*, inverse() and ** (q·r > 0 in the checks)."
    ),
    solution=_power_solution,
    mistakes=[
        (lambda q, r, t: q ** (1 - t) * r**t, "do not commute"),
        (lambda q, r, t: (r * q.inverse()) ** t, "s(0) should be q"),
        (lambda q, r, t: (q.inverse() * r) ** t * q, "q^-1 r"),
    ],
)
def _power_check(answer):
    for t in (0.0, 1.0, 0.3, 0.8):
        context = _("power_slerp(q, r, {t:g}) with q = {q}, r = {r}").format(t=t, q=_Q, r=_R)
        with quiet():
            got = require_quaternion(call(answer, _Q, _R, t, what=context), context)
        expected = slerp(_Q, _R, t)
        if _close_up_to_sign(got, expected):
            continue
        if t == 0.0:
            raise Mistake(_(
                "{context}: s(0) should be q = {q}, got {got}; multiply "
                "(r q^-1)^t by q on the right"
            ).format(context=context, q=_Q, got=got))
        if _close_up_to_sign(got, _Q.inverse() * _R * _Q) and t == 1.0:
            raise Mistake(_(
                "{context}: s(1) should be r, got q^-1 r q = {got}; q^-1 r is the turn "
                "from q to r in the body frame and belongs on the right, q (q^-1 r)^t; "
                "on the left of q use r q^-1"
            ).format(context=context, got=got))
        if _close_up_to_sign(got, _Q ** (1 - t) * _R**t):
            raise Mistake(_(
                "{context}: q^(1-t) r^t is not slerp because quaternions do not "
                "commute (expected {expected}, got {got})"
            ).format(context=context, expected=expected, got=got))
        expect_same_rotation(got, expected, context)


# ----------------------------------------------------------------------
# 06-squad-controls: squad's control points for uneven key times
# ----------------------------------------------------------------------
def _controls(q_prev, q, q_next, d_prev, d_next, divisor):
    l_prev = (q_prev.inverse() * q).log()      # the segment before q
    l_next = (q.inverse() * q_next).log()      # the segment after q
    a = q * ((l_prev * (d_next / d_prev) - l_next) / divisor).exp()
    b = q * ((l_prev - l_next * (d_prev / d_next)) / divisor).exp()
    return a, b


def _controls_solution(q_prev, q, q_next, d_prev, d_next):
    return _controls(q_prev, q, q_next, d_prev, d_next, divisor=4)


def _controls_shoemake(q_prev, q, q_next, d_prev, d_next):
    s = q * (-((q.inverse() * q_next).log() + (q.inverse() * q_prev).log()) / 4).exp()
    return s, s


def _controls_swapped(q_prev, q, q_next, d_prev, d_next):
    a, b = _controls_solution(q_prev, q, q_next, d_prev, d_next)
    return b, a


def _controls_half(q_prev, q, q_next, d_prev, d_next):
    return _controls(q_prev, q, q_next, d_prev, d_next, divisor=2)


def _squad_segment(q0, q1, s0, s1, h):
    return slerp(slerp(q0, q1, h, shortest=False), slerp(s0, s1, h, shortest=False),
                 2 * h * (1 - h), shortest=False)


def _velocity_jump(q_prev, q, q_next, d_prev, d_next, a, b, h=1e-6):
    """|ω after - ω before| at q, squad's segments measured one-sidedly."""
    before = _squad_segment(q_prev, q, q_prev, b, np.array([1 - h, 1.0]))
    after = _squad_segment(q, q_next, a, q_next, np.array([0.0, h]))

    def omega(pair, dt):
        p0, p1 = pair[0], pair[1]
        return 2 * (p1 * p0.conjugate()).log().vector / dt

    w0, w1 = omega(before, h * d_prev), omega(after, h * d_next)
    return float(np.linalg.norm(w1 - w0)), float(np.linalg.norm(w0))


#: Three keys; the checks use even (1, 1) and uneven (1, 4) and (2, 0.5) intervals.
_K0 = Quaternion.from_axis_angle([0.0, 0.0, 1.0], 0.0)
_K1 = Quaternion.from_axis_angle([1.0, 1.0, 0.0], 0.9)
_K2 = Quaternion.from_axis_angle([0.0, 1.0, 2.0], 1.6) * _K1


@exercise(
    "06-squad-controls",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write squad_controls(q_prev, q, q_next, d_prev, d_next) returning (a, b): "
        "the control point leaving q and the one arriving at q, for segments lasting "
        "d_prev (before q) and d_next (after q), so that squad's angular velocity is "
        "continuous at q."
    ),
    solution=_controls_solution,
    mistakes=[
        (_controls_shoemake, "ratio of the intervals"),
        (_controls_swapped, "leaving q"),
        (_controls_half, "velocity jumps"),
    ],
)
def _controls_check(answer):
    for d_prev, d_next in ((1.0, 1.0), (1.0, 4.0), (2.0, 0.5)):
        context = _("squad_controls(q_prev, q, q_next, {d_prev:g}, {d_next:g}) with "
                    "q_prev = {q_prev}, q = {q}, q_next = {q_next}").format(
            d_prev=d_prev, d_next=d_next, q_prev=_K0, q=_K1, q_next=_K2)
        with quiet():
            got = call(answer, _K0, _K1, _K2, d_prev, d_next, what=context)
        if not (isinstance(got, tuple) and len(got) == 2):
            raise Mistake(_("{context} should return a pair (a, b), got {value}").format(
                context=context, value=describe_value(got)))
        a = require_quaternion(got[0], context + ", a")
        b = require_quaternion(got[1], context + ", b")
        if _has_nan(a) or _has_nan(b):
            raise Mistake(_("{context}: got NaN in (a, b) = ({a}, {b})").format(
                context=context, a=a, b=b))
        jump, speed = _velocity_jump(_K0, _K1, _K2, d_prev, d_next, a, b)
        if jump < 1e-4 * max(1.0, speed):
            continue
        if d_prev == d_next:
            raise Mistake(_(
                "{context}: with equal intervals the velocity jumps at q by {jump:.3g} "
                "rad per unit time; both points are then Shoemake's "
                "s = q exp(-(log(q^-1 q_next) + log(q^-1 q_prev)) / 4)"
            ).format(context=context, jump=jump))
        back = _velocity_jump(_K0, _K1, _K2, d_prev, d_next, b, a)[0]
        if back < 1e-4 * max(1.0, speed):
            raise Mistake(_(
                "{context}: a and b are swapped: a is the control point leaving q "
                "(used by the segment after q), b the one arriving at q"
            ).format(context=context))
        shoemake = _controls_shoemake(_K0, _K1, _K2, d_prev, d_next)
        if all(_close_up_to_sign(x, y) for x, y in zip((a, b), shoemake, strict=True)):
            raise Mistake(_(
                "{context}: these are Shoemake's points for equal intervals; with "
                "intervals {d_prev:g} and {d_next:g} the velocity jumps at q by "
                "{jump:.3g} rad per unit time: scale the logarithms by the ratio of "
                "the intervals"
            ).format(context=context, d_prev=d_prev, d_next=d_next, jump=jump))
        raise Mistake(_(
            "{context}: squad's angular velocity jumps at q by {jump:.3g} rad per unit "
            "time (it is {speed:.3g} just before q): the tangent leaving q, "
            "(log(q^-1 q_next) + 2 log(q^-1 a)) / d_next, must equal the tangent "
            "arriving, (log(q_prev^-1 q) - 2 log(q^-1 b)) / d_prev"
        ).format(context=context, jump=jump, speed=speed))
