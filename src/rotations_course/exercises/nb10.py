"""Exercises of notebook 10-seeing-the-sphere: project, unproject, fibres, the short way."""

from __future__ import annotations

import numpy as np

from rotations.quaternion import Quaternion

from .. import sphere
from ..i18n import N_, _
from . import (
    Mistake,
    call,
    describe_value,
    exercise,
    expect_close,
    quiet,
    require_quaternion,
)

NOTEBOOK = "10-seeing-the-sphere"


def _point(got, context):
    """The learner's projected point as an array (3,), or a Mistake."""
    if isinstance(got, Quaternion):
        raise Mistake(_(
            "{context} should be a point of 3-D space, an array of 3 numbers "
            "(x, y, z), not a Quaternion ({got})"
        ).format(context=context, got=got))
    try:
        p = np.asarray(got, dtype=float)
    except (TypeError, ValueError):
        raise Mistake(_("{context} should be an array of 3 numbers, got {got}").format(
            context=context, got=describe_value(got))) from None
    if p.shape != (3,):
        raise Mistake(_("{context} should be an array of 3 numbers (x, y, z), got "
                        "shape {shape} ({got})").format(
            context=context, shape=p.shape, got=describe_value(got)))
    return p


# ----------------------------------------------------------------------
# 10-project: the stereographic projection from -1
# ----------------------------------------------------------------------
_GENERIC = Quaternion.from_axis_angle([1.0, -2.0, 2.0], 1.3)
_BACK = Quaternion.from_axis_angle([2.0, 1.0, -1.0], 4.4)  # w < 0
_PROJECT_CASES = (
    (_GENERIC, N_("a turn of 74.5° (w > 0)")),
    (_BACK, N_("a turn of 252.1° (w < 0)")),
    (Quaternion(0.0, 0.0, 0.0, 1.0), N_("the half turn k")),
    (Quaternion(1.0, 0.0, 0.0, 0.0), N_("the identity")),
)


def _project_solution(q):
    return q.vector / (1 + q.w)


@exercise(
    "10-project",
    notebook=NOTEBOOK,
    prompt=N_("Write my_project(q): the point v / (1 + w) of the projection from -1."),
    solution=_project_solution,
    mistakes=[
        (lambda q: q.vector / (1 - q.w), "from +1"),
        (lambda q: q.vector, "divide the vector part"),
        (lambda q: Quaternion.pure(q.vector / (1 + q.w)), "not a Quaternion"),
        (lambda q: q.vector / (1 + abs(q.w)), "w < 0"),
    ],
)
def _project_check(answer):
    for q, note in _PROJECT_CASES:
        context = f"my_project({q}) ({_(note)})"
        with quiet():
            got = _point(call(answer, q, what=context), context)
        expected = sphere.project(q)
        if np.allclose(got, expected, atol=1e-9):
            continue
        v, w = q.vector, q.w
        if w < 0 and np.allclose(got, v / (1 - w), atol=1e-9):
            raise Mistake(_(
                "{context}: expected {expected}, got "
                "{got}; here w < 0: divide by 1 + w, not 1 + |w|"
            ).format(context=context, expected=describe_value(expected),
                     got=describe_value(got)))
        if w < 1 and np.allclose(got, v / (1 - w), atol=1e-9):
            raise Mistake(_(
                "{context}: you projected from +1, v / (1 - w); the course "
                "projects from -1, so that the identity goes to the centre: "
                "v / (1 + w) (expected {expected})"
            ).format(context=context, expected=describe_value(expected)))
        if np.allclose(got, v, atol=1e-9):
            raise Mistake(_(
                "{context}: that is the vector part v itself; divide the vector "
                "part by 1 + w (expected {expected})"
            ).format(context=context, expected=describe_value(expected)))
        expect_close(got, expected, context)


# ----------------------------------------------------------------------
# 10-unproject: its inverse
# ----------------------------------------------------------------------
_UNPROJECT_CASES = (
    (np.array([0.0, 0.0, 0.0]), N_("the centre")),
    (np.array([0.3, -0.4, 0.5]), N_("inside the unit sphere")),
    (np.array([1.5, 2.0, -1.0]), N_("outside the unit sphere")),
)


def _unproject_solution(p):
    n2 = float(np.dot(p, p))
    return Quaternion(1 - n2, *(2 * np.asarray(p))) / (1 + n2)


@exercise(
    "10-unproject",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write my_unproject(p): the unit quaternion whose projection from -1 "
        "is the point p."
    ),
    solution=_unproject_solution,
    mistakes=[
        (lambda p: Quaternion(1 - np.dot(p, p), *p) / (1 + np.dot(p, p)),
         "2 p / (1 + |p|²)"),
        (lambda p: Quaternion(np.dot(p, p) - 1, *(2 * p)) / (1 + np.dot(p, p)),
         "should be 1, the identity"),
        (lambda p: Quaternion(1.0, *p).normalized(), "central projection"),
        (lambda p: np.concatenate([[1 - p @ p], 2 * p]) / (1 + p @ p),
         "should be a Quaternion"),
    ],
)
def _unproject_check(answer):
    for p, note in _UNPROJECT_CASES:
        context = f"my_unproject({describe_value(p)}) ({_(note)})"
        with quiet():
            got = require_quaternion(call(answer, p.copy(), what=context), context)
        expected = sphere.unproject(p)
        if got.allclose(expected, atol=1e-9):
            continue
        norm = float(got.norm())
        if not p.any() and got.allclose(-expected, atol=1e-9):
            raise Mistake(_(
                "{context}: the centre should be 1, the identity, got {got}; "
                "the real part is (1 - |p|²) / (1 + |p|²)"
            ).format(context=context, got=got))
        if got.allclose(Quaternion(1.0, *p).normalized(), atol=1e-9):
            raise Mistake(_(
                "{context}: normalising 1 + p inverts the central projection "
                "v / w, not the projection from -1 (expected {expected}, got {got})"
            ).format(context=context, expected=expected, got=got))
        if abs(norm - 1) > 1e-6:
            raise Mistake(_(
                "{context}: got {got}, of norm {norm:.4f}, not a point of S³; "
                "the vector part is 2 p / (1 + |p|²)"
            ).format(context=context, got=got, norm=norm))
        raise Mistake(_(
            "{context}: expected {expected}, got {got}, whose projection is "
            "{projection}, not p"
        ).format(context=context, expected=expected, got=got,
                 projection=describe_value(sphere.project(got))))


# ----------------------------------------------------------------------
# 10-fibre: the quaternions turning a to b
# ----------------------------------------------------------------------
_A = np.array([1.0, 2.0, 2.0]) / 3
_B = np.array([0.0, 0.6, -0.8])
_FIBRE_TIMES = (0.0, 0.7, 1.9, 3.0)


def _fibre_solution(a, b, t):
    return sphere.shortest_arc(a, b) * Quaternion.pure(t * np.asarray(a)).exp()


@exercise(
    "10-fibre",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write fibre_point(a, b, t): for every t a unit quaternion turning the "
        "unit vector a to b, running round the whole fibre as t varies."
    ),
    solution=_fibre_solution,
    mistakes=[
        (lambda a, b, t: sphere.shortest_arc(a, b), "the same quaternion"),
        (lambda a, b, t: sphere.shortest_arc(a, b) * Quaternion.pure(t * b).exp(),
         "leave a in place"),
        (lambda a, b, t: Quaternion.pure(t * a).exp() * sphere.shortest_arc(a, b),
         "leave a in place"),
        (lambda a, b, t: _fibre_solution(a, b, t).conjugate(), "turns b to a"),
    ],
)
def _fibre_check(answer):
    got_all = []
    for t in _FIBRE_TIMES:
        context = _("fibre_point(a, b, {t:g}) with a = {a}, b = {b}").format(
            t=t, a=describe_value(_A), b=describe_value(_B))
        with quiet():
            got = require_quaternion(call(answer, _A.copy(), _B.copy(), t,
                                          what=context), context)
        norm = float(got.norm())
        if abs(norm - 1) > 1e-9:
            raise Mistake(_("{context}: got {got}, of norm {norm:.6g}: a rotation "
                            "quaternion has norm 1").format(context=context, got=got, norm=norm))
        image = got.rotate(_A)
        if np.allclose(image, _B, atol=1e-9):
            got_all.append(got.as_array())
            continue
        if np.allclose(got.rotate(_B), _A, atol=1e-9):
            raise Mistake(_("{context}: {got} turns b to a, not a to b: "
                            "that is the inverse (the conjugate)").format(context=context, got=got))
        raise Mistake(_(
            "{context}: {got} turns a to {image}, not to b; "
            "the extra turn must leave a in place (e^(a t) on the right, acting "
            "first) or leave b in place (e^(b t) on the left, acting last)"
        ).format(context=context, got=got, image=describe_value(image)))
    spread = max(np.linalg.norm(g - got_all[0]) for g in got_all)
    if spread < 1e-6:
        raise Mistake(_(
            "fibre_point(a, b, t) gives the same quaternion for every t: the "
            "fibre is a whole circle of S³; follow the turn by e^(a t)"
        ))


# ----------------------------------------------------------------------
# 10-short-way: read the sign of q . r on the projection
# ----------------------------------------------------------------------
def _dot_of_shadows(p, s):
    """q·r for q, r the unit quaternions projecting to p and s."""
    return float(sphere.unproject(p).dot(sphere.unproject(s)))


_SHORT_CASES = (
    (np.array([0.2, 0.1, 0.0]), np.array([0.0, 0.5, 0.3])),
    (np.array([3.0, 0.0, 0.0]), np.array([0.1, 0.0, 0.0])),
    (np.array([2.0, 1.0, 0.0]), np.array([1.5, 2.0, 0.5])),
    (np.array([3.0, 0.0, 0.0]), np.array([-3.0, 0.0, 0.0])),
    (np.array([0.5, 0.0, 0.0]), np.array([-1.5, 0.5, 0.0])),
)


def _short_solution(p, s):
    return _dot_of_shadows(p, s) >= 0


@exercise(
    "10-short-way",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write takes_short_way(p, s): True if the slerp from q to r, without "
        "a sign flip, is the short way, given only their projections p and s."
    ),
    solution=lambda p, s: (
        (1 - p @ p) * (1 - s @ s) + 4 * (p @ s) >= 0
    ),
    mistakes=[
        (lambda p, s: float(p @ s) >= 0, "unproject first"),
        (lambda p, s: bool(p @ p < 1 and s @ s < 1), "unit ball"),
        (lambda p, s: _dot_of_shadows(p, s), "True or False"),
        (lambda p, s: _dot_of_shadows(p, s) < 0, "expected"),
    ],
)
def _short_check(answer):
    for p, s in _SHORT_CASES:
        d = _dot_of_shadows(p, s)
        context = (f"takes_short_way({describe_value(p)}, {describe_value(s)}) "
                   f"(q·r = {d:.3f})")
        with quiet():
            got = call(answer, p.copy(), s.copy(), what=context)
        if not isinstance(got, (bool, np.bool_)):
            raise Mistake(_("{context} should be True or False, got {got}").format(
                context=context, got=describe_value(got)))
        expected = d >= 0
        if bool(got) == expected:
            continue
        if (float(p @ s) >= 0) == bool(got):
            raise Mistake(_(
                "{context}: expected {expected}, got {got}; the dot product "
                "of the shadows, p·s = {ps:.3f}, is not q·r: "
                "unproject first"
            ).format(context=context, expected=expected, got=bool(got), ps=float(p @ s)))
        if bool(got) == bool(p @ p < 1 and s @ s < 1):
            raise Mistake(_(
                "{context}: expected {expected}, got {got}; outside the "
                "unit ball w < 0, but two points with w < 0 can be close: "
                "whether both lie in the unit ball does not decide; q·r does"
            ).format(context=context, expected=expected, got=bool(got)))
        raise Mistake(_("{context}: expected {expected}, got {got}").format(
            context=context, expected=expected, got=bool(got)))
