"""Exercises of notebook 07-animation-demo: forward kinematics, unwrapping, angular speed."""

from __future__ import annotations

import numpy as np

from rotations import wrap_angle as _wrap
from rotations.quaternion import Quaternion

from ..i18n import N_, _
from . import Mistake, call, describe_value, exercise, expect_close

NOTEBOOK = "07-animation-demo"

# Printed by hint("07-..."): a nudge, never the answer.
HINTS = {
    "07-chain-fk": N_("keep two running values, the world rotation W (start: "
                      "Quaternion.identity()) and the position x (start: the origin); for "
                      "each bone, first update W (on which side does local[k] go?), then "
                      "move x by the bone turned by the new W."),
    "07-unwrap": N_("wrap the difference a1 - a0 into [-pi, pi) first (np.mod helps), "
                    "then move from a0 by t times the wrapped difference."),
    "07-max-angular-speed": N_("for unit quaternions |q . r| = cos(theta / 2), theta the 3-D "
                               "angle; np.sum(a[:-1] * a[1:], axis=1) gives every dot "
                               "product at once and np.diff(t) every time step."),
}


def _deg(a):
    return f"{float(np.rad2deg(a)):.1f}°"


# ----------------------------------------------------------------------
# 07-chain-fk: forward kinematics of a chain of bones
# ----------------------------------------------------------------------
def _chain_positions(local, offsets):
    world = Quaternion.identity()
    x = np.zeros(3)
    out = [x]
    for L, o in zip(local, offsets, strict=True):
        world = world * L
        x = x + world.rotate(o)
        out.append(x)
    return np.array(out)


def _chain_wrong_order(local, offsets):
    world = Quaternion.identity()
    x = np.zeros(3)
    out = [x]
    for L, o in zip(local, offsets, strict=True):
        world = L * world
        x = x + world.rotate(o)
        out.append(x)
    return np.array(out)


def _chain_local_only(local, offsets):
    x = np.zeros(3)
    out = [x]
    for L, o in zip(local, offsets, strict=True):
        x = x + L.rotate(o)
        out.append(x)
    return np.array(out)


def _chain_no_root(local, offsets):
    return _chain_positions(local, offsets)[1:]


def _chain_cases():
    z = [0.0, 0.0, 1.0]
    x = [1.0, 0.0, 0.0]
    qz = Quaternion.from_axis_angle(z, np.pi / 2)
    qx = Quaternion.from_axis_angle(x, np.pi / 2)
    q1 = Quaternion.from_axis_angle([1.0, 2.0, 2.0], 0.7)
    q2 = Quaternion.from_axis_angle([0.0, 1.0, -1.0], 1.1)
    q3 = Quaternion.from_axis_angle([3.0, -1.0, 2.0], -0.4)
    return [
        (N_("a quarter turn about z, then a quarter turn about x"), [qz, qx],
         [[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]]),
        (N_("three random rotations"), [q1, q2, q3],
         [[0.0, 0.0, -0.3], [0.0, 0.0, -0.27], [0.0, 0.0, -0.09]]),
    ]


@exercise(
    "07-chain-fk",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write chain_positions(local, offsets) for a chain of joints 0, 1, ..., n "
        "(n = len(local) = len(offsets)), joint k the parent of joint k + 1: joint 0 "
        "at the origin, W_k = W_{k-1} * local[k] (W_{-1} = 1), "
        "x_{k+1} = x_k + W_k.rotate(offsets[k]), where offsets[k] is the bone from "
        "joint k to joint k + 1 in joint k's frame; return the (n + 1, 3) array of "
        "positions."
    ),
    solution=_chain_positions,
    mistakes=[
        (_chain_wrong_order, "wrong order"),
        (_chain_local_only, "parent"),
        (_chain_no_root, "expected shape (3, 3)"),
    ],
)
def _check_chain(answer):
    for what, local, offsets in _chain_cases():
        context = _("chain_positions on {what}").format(what=_(what))
        got = call(answer, local, [np.array(o) for o in offsets], what=context)
        expected = _chain_positions(local, offsets)
        try:
            g = np.asarray(got, dtype=float)
        except (TypeError, ValueError):
            raise Mistake(_("{context} should return an array of positions, got "
                            "{got}").format(context=context, got=describe_value(got))) \
                from None
        if g.shape == expected.shape:
            if np.allclose(g, _chain_wrong_order(local, offsets), atol=1e-9):
                raise Mistake(_(
                    "{context}: you multiplied the rotations in the wrong order "
                    "(local * parent); the world rotation is W_parent * local, "
                    "the local rotation acting first, in the parent's frame"
                ).format(context=context))
            if np.allclose(g, _chain_local_only(local, offsets), atol=1e-9):
                raise Mistake(_(
                    "{context}: each bone was turned by its own local rotation only; "
                    "it must be turned by the accumulated rotation of its parent "
                    "chain, W_k = W_{{k-1}} * local[k]"
                ).format(context=context))
        expect_close(g, expected, context)


# ----------------------------------------------------------------------
# 07-unwrap: interpolate one angle the short way round
# ----------------------------------------------------------------------
def _lerp_angle(a0, a1, t):
    return a0 + t * _wrap(a1 - a0)


def _lerp_angle_plain(a0, a1, t):
    return (1 - t) * a0 + t * a1


def _lerp_angle_mod(a0, a1, t):
    return a0 + t * np.mod(a1 - a0, 2 * np.pi)


def _lerp_angle_abs(a0, a1, t):
    return a0 + t * np.abs(_wrap(a1 - a0))


@exercise(
    "07-unwrap",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write lerp_angle(a0, a1, t) interpolating an angle (radians) from a0 to a1 "
        "the short way round, for t a number or an array."
    ),
    solution=_lerp_angle,
    mistakes=[
        (_lerp_angle_plain, "long way round"),
        (_lerp_angle_mod, "from -170.0° to 170.0°"),
        (_lerp_angle_abs, "wrong direction"),
    ],
)
def _check_unwrap(answer):
    t = np.linspace(0.0, 1.0, 5)
    cases = [(170.0, -170.0), (-170.0, 170.0), (30.0, 80.0), (100.0, -20.0), (-45.0, 200.0)]
    for d0, d1 in cases:
        a0, a1 = np.deg2rad(d0), np.deg2rad(d1)
        context = _("lerp_angle({d0:.1f}°, {d1:.1f}°, t) (in radians)").format(d0=d0, d1=d1)
        got = call(answer, a0, a1, t, what=context)
        try:
            g = np.asarray(got, dtype=float)
        except (TypeError, ValueError):
            raise Mistake(_("{context} should return numbers, got {got}").format(
                context=context, got=describe_value(got))) from None
        if g.shape != t.shape:
            raise Mistake(_(
                "{context} with t an array of shape {shape} should return the same "
                "shape, got shape {got}"
            ).format(context=context, shape=t.shape, got=g.shape))
        expected = _lerp_angle(a0, a1, t)
        off = np.abs(_wrap(g - expected))
        if np.all(off < 1e-9):
            continue
        mid = float(g[2])
        turn = abs(float(g[-1] - g[0]))
        short = abs(float(_wrap(a1 - a0)))
        if turn > np.pi + 1e-9:
            raise Mistake(_(
                "from {d0:.1f}° to {d1:.1f}° your angle turns {turn}, the long way "
                "round (at t = 0.5 it is {mid}, expected "
                "{expected}): take the difference a1 - a0 wrapped into "
                "[-180°, 180°) before interpolating"
            ).format(d0=d0, d1=d1, turn=_deg(turn), mid=_deg(mid), expected=_deg(expected[2])))
        if abs(turn - short) < 1e-9:
            raise Mistake(_(
                "from {d0:.1f}° to {d1:.1f}° your angle turns by the right amount but "
                "in the wrong direction (at t = 0.5: {mid}, expected "
                "{expected}): keep the sign of the wrapped difference"
            ).format(d0=d0, d1=d1, mid=_deg(mid), expected=_deg(expected[2])))
        raise Mistake(_(
            "{context} at t = 0.5: expected {expected} (up to 360°), got {mid}"
        ).format(context=context, expected=_deg(expected[2]), mid=_deg(mid)))


# ----------------------------------------------------------------------
# 07-max-angular-speed: the largest angular speed of sampled orientations
# ----------------------------------------------------------------------
def _max_angular_speed(q, t):
    a = q.as_array()
    d = np.abs(np.sum(a[:-1] * a[1:], axis=1))
    angles = 2 * np.arccos(np.clip(d, -1.0, 1.0))
    return float(np.max(angles / np.diff(t)))


def _speed_no_abs(q, t):
    a = q.as_array()
    d = np.sum(a[:-1] * a[1:], axis=1)
    return float(np.max(2 * np.arccos(np.clip(d, -1.0, 1.0)) / np.diff(t)))


def _speed_half_angle(q, t):
    a = q.as_array()
    d = np.abs(np.sum(a[:-1] * a[1:], axis=1))
    return float(np.max(np.arccos(np.clip(d, -1.0, 1.0)) / np.diff(t)))


def _speed_no_dt(q, t):
    a = q.as_array()
    d = np.abs(np.sum(a[:-1] * a[1:], axis=1))
    return float(np.max(2 * np.arccos(np.clip(d, -1.0, 1.0))))


def _speed_cases():
    # A turn of 120 degrees about an oblique axis at constant speed, whose
    # samples change sign half way (as conversions that force w >= 0 do), then
    # an uneven turn sampled at uneven times.
    t1 = np.linspace(0.0, 1.0, 21)
    axis = np.array([1.0, -2.0, 2.0]) / 3.0
    q1 = Quaternion.from_axis_angle(axis, np.deg2rad(120.0) * t1 + np.deg2rad(100.0))
    sign = np.where(t1 < 0.5, 1.0, -1.0)
    q1 = Quaternion(*(sign * c for c in q1.components))
    t2 = np.array([0.0, 0.1, 0.25, 0.3, 0.6, 1.0])
    angle = np.deg2rad([0.0, 10.0, 40.0, 45.0, 60.0, 70.0])
    q2 = Quaternion.from_axis_angle([0.0, 0.0, 1.0], angle)
    return [
        (N_("a 120° turn in 21 samples, whose sign flips half way"), q1, t1),
        (N_("an uneven turn about z sampled at t = 0, 0.1, 0.25, 0.3, 0.6, 1"), q2, t2),
    ]


@exercise(
    "07-max-angular-speed",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write max_angular_speed(q, t): max over n of angle(q[n], q[n+1]) / "
        "(t[n+1] - t[n]), the 3-D angle between successive samples of a batch "
        "Quaternion divided by each one's own time step (the times may be uneven), "
        "in radians per unit t."
    ),
    solution=_max_angular_speed,
    mistakes=[
        (_speed_no_abs, "sign"),
        (_speed_half_angle, "half"),
        (_speed_no_dt, "divide"),
    ],
)
def _check_speed(answer):
    for what, q, t in _speed_cases():
        context = _("max_angular_speed on {what}").format(what=_(what))
        got = call(answer, q, t, what=context)
        expected = _max_angular_speed(q, t)
        try:
            g = float(np.asarray(got, dtype=float))
        except (TypeError, ValueError):
            raise Mistake(_("{context} should return one number, got {got}").format(
                context=context, got=describe_value(got))) from None
        if abs(g - expected) < 1e-6:
            continue
        shown = _("{context}: expected {expected:.2f}°/unit t, "
                  "got {got:.2f}°/unit t").format(
            context=context, expected=np.rad2deg(expected), got=np.rad2deg(g))
        if abs(g - expected / 2) < 1e-6:
            raise Mistake(_(
                "{shown}: half the right value; arccos(q·r) is the angle in 4-D, "
                "half the 3-D rotation angle (multiply by 2)"
            ).format(shown=shown))
        if abs(g - _speed_no_abs(q, t)) < 1e-6 and g > expected:
            raise Mistake(_(
                "{shown}: where the samples change sign q·r < 0 and you measured the "
                "long way round; q and -q are the same orientation, use |q·r|"
            ).format(shown=shown))
        dt = np.diff(t)
        if abs(g - _speed_no_dt(q, t)) < 1e-6:
            raise Mistake(_(
                "{shown}: that is the largest angle between samples; divide each "
                "angle by its time step (here from {low:.3g} to {high:.3g})"
            ).format(shown=shown, low=dt.min(), high=dt.max()))
        raise Mistake(shown)
