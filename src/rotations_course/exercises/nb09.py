"""Exercises of notebook 09-why-quaternions: the whole course in four questions.

* ``09-choose``: pick the representation for a task, given its constraints;
* ``09-detect-lock``: tell from a matrix whether its ZYX angles are locked;
* ``09-compose-then-interpolate``: compose two turns, then slerp the total;
* ``09-euler-keys``: keys given as Euler angles, the short constant-speed turn.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from rotations.euler import euler_to_matrix
from rotations.interpolation import angular_distance, euler_lerp, nlerp, slerp
from rotations.matrices import rot_x, rot_y, rot_z
from rotations.quaternion import Quaternion
from rotations.quaternion import same_rotation as _same_rotation

from ..i18n import N_, _
from . import Mistake, call, describe_value, exercise, quiet

NOTEBOOK = "09-why-quaternions"


def _deg(a):
    return float(np.rad2deg(a))


class _Texts(Mapping):
    """A read-only mapping whose values are marked texts, shown in the current language."""

    def __init__(self, texts):
        self._texts = dict(texts)

    def __getitem__(self, key):
        return _(self._texts[key])

    def __iter__(self):
        return iter(self._texts)

    def __len__(self):
        return len(self._texts)

    def __repr__(self):
        return repr(dict(self))


# ----------------------------------------------------------------------
# 09-choose: the representation for the task
# ----------------------------------------------------------------------
#: The names a learner may answer with, and the spellings accepted for each.
REPRESENTATIONS = ("euler angles", "matrix", "axis-angle", "rotation vector", "quaternion")
_ALIASES = {
    "euler": "euler angles",
    "euler angle": "euler angles",
    "angles": "euler angles",
    "rotation matrix": "matrix",
    "axis angle": "axis-angle",
    "axis and angle": "axis-angle",
    "rotvec": "rotation vector",
    "quaternions": "quaternion",
    "unit quaternion": "quaternion",
    # the French names, for the French edition
    "angles d'euler": "euler angles",
    "angles d’euler": "euler angles",
    "matrice": "matrix",
    "matrice de rotation": "matrix",
    "axe-angle": "axis-angle",
    "axe angle": "axis-angle",
    "vecteur de rotation": "rotation vector",
    "quaternion unitaire": "quaternion",
}

#: The tasks of exercise 09-choose: key -> what the task is.
#: (Its values are shown in the current language.)
TASKS = _Texts({
    "mesh": N_("turn the 100 000 vertices of a mesh by one rotation"),
    "gyro": N_("accumulate 1 000 small gyroscope turns per second, repairing "
               "the rounding drift cheaply"),
    "keyframes": N_("go from one key orientation to the next at a constant "
                    "angular speed"),
    "pilot": N_("let a pilot type a heading, a pitch and a bank angle"),
    "storage": N_("store each rotation in 3 numbers, with no equation between "
                  "them and no gimbal lock"),
})

_CHOICE = {
    "mesh": "matrix",
    "gyro": "quaternion",
    "keyframes": "quaternion",
    "pilot": "euler angles",
    "storage": "rotation vector",
}

#: Why a wrong choice is wrong: (task, wrong answer) -> the reason.
_WHY = {
    ("mesh", "quaternion"): N_(
        "q v q* costs 30 operations per vector and R v 15: convert the quaternion "
        "to a matrix once (26 operations), then apply the matrix (notebook 08)"
    ),
    ("mesh", "euler angles"): N_(
        "three angles must be turned into a matrix anyway (6 sines and cosines); "
        "keep the matrix and apply it, 15 operations per vector"
    ),
    ("gyro", "matrix"): N_(
        "composing matrices costs 45 operations against 28 for quaternions, and "
        "re-orthonormalising 40 against 12 to renormalise a quaternion (notebook 08)"
    ),
    ("gyro", "euler angles"): N_(
        "Euler angles have no composition formula (each turn means converting "
        "there and back), and they lock at pitch ±90°"
    ),
    ("keyframes", "euler angles"): N_(
        "interpolating the angles leaves the shortest path and turns at an uneven "
        "speed (notebooks 01 and 06)"
    ),
    ("keyframes", "matrix"): N_(
        "interpolating the nine entries leaves the rotations, and orthonormalising "
        "them back gives an uneven speed (notebook 02)"
    ),
    ("pilot", "quaternion"): N_(
        "nobody types four numbers of norm 1: a heading, a pitch and a bank are "
        "Euler angles (convert them once, then compute with quaternions)"
    ),
    ("storage", "quaternion"): N_(
        "a quaternion stores 4 numbers tied by |q| = 1; a rotation vector "
        "angle × axis stores 3 numbers and no equation"
    ),
    ("storage", "axis-angle"): N_(
        "axis-angle stores 4 numbers tied by |n| = 1; a rotation vector "
        "angle × axis stores 3 numbers and no equation"
    ),
    ("storage", "euler angles"): N_(
        "three angles are 3 numbers with no equation too, but they lock at pitch "
        "±90°; a rotation vector angle × axis has no lock"
    ),
    ("storage", "matrix"): N_("a matrix stores 9 numbers tied by 6 equations (RᵀR = I)"),
}


def _normalise_name(value):
    if not isinstance(value, str):
        raise Mistake(
            _("each choice should be a string, one of {names}; got {got}").format(
                names=", ".join(REPRESENTATIONS), got=describe_value(value))
        )
    name = " ".join(value.strip().lower().replace("_", " ").split())
    name = _ALIASES.get(name, name)
    if name not in REPRESENTATIONS:
        raise Mistake(
            _("unknown representation {value}: use one of {names}").format(
                value=repr(value), names=", ".join(REPRESENTATIONS))
        )
    return name


@exercise(
    "09-choose",
    notebook=NOTEBOOK,
    prompt=N_(
        "Give a dict mapping each task of TASKS to the representation to use: "
        "'euler angles', 'matrix', 'axis-angle', 'rotation vector' or 'quaternion'."
    ),
    solution=dict(_CHOICE),
    mistakes=[
        ({key: "quaternion" for key in TASKS}, "convert the quaternion to a matrix once"),
        ({**_CHOICE, "keyframes": "matrix"}, "leaves the rotations"),
        ({**_CHOICE, "storage": "quaternion"}, "3 numbers and no equation"),
        ({**_CHOICE, "pilot": "quat"}, "unknown representation 'quat'"),
        ({"mesh": "matrix"}, "no choice for the task 'gyro'"),
        (["matrix", "quaternion"], "should be a dict"),
    ],
)
def _check_choose(answer):
    if not isinstance(answer, dict):
        raise Mistake(
            _("the answer should be a dict {{task: representation}}, got {got} "
              "(of type {kind})").format(got=describe_value(answer),
                                         kind=type(answer).__name__)
        )
    for key, task in TASKS.items():
        expected = _CHOICE[key]
        if key not in answer:
            raise Mistake(_("no choice for the task {key} ({task})").format(
                key=repr(key), task=task))
        got = _normalise_name(answer[key])
        if got != expected:
            why = _WHY.get((key, got))
            if why:
                raise Mistake(_("task {key} ({task}): not the {got} but the {expected}: "
                                "{why}").format(key=repr(key), task=task, got=got,
                                                expected=expected, why=_(why)))
            raise Mistake(_("task {key} ({task}): not the {got} but the {expected}").format(
                key=repr(key), task=task, got=got, expected=expected))
    extra = sorted(set(answer) - set(TASKS), key=str)
    if extra:
        raise Mistake(_("unknown task(s) {extra}: the tasks are {tasks}").format(
            extra=", ".join(map(repr, extra)), tasks=", ".join(TASKS)))


# ----------------------------------------------------------------------
# 09-detect-lock: is this matrix at the gimbal lock of ZYX?
# ----------------------------------------------------------------------
LOCK_TOL = 1e-6


def _is_locked(R):
    R = np.asarray(R, dtype=float)
    return bool(np.hypot(R[0, 0], R[1, 0]) < LOCK_TOL)  # |cos(pitch)|


def _zyx(yaw, pitch, roll):
    return euler_to_matrix(np.deg2rad([yaw, pitch, roll]), "ZYX")


def _lock_cases():
    """(description, matrix, locked?, hint if the answer is wrong)."""
    near = np.pi / 2 - 1e-7
    almost = np.deg2rad(89.92)
    return [
        (N_("euler_to_matrix([40°, 90°, 10°], 'ZYX'), pitch 90°"), _zyx(40, 90, 10), True,
         N_("at the lock the matrix is an ordinary rotation (RᵀR = I, det 1): the lock "
            "is in the angles; for ZYX, R[2, 0] = −sin(pitch)")),
        (N_("euler_to_matrix([−30°, −90°, 50°], 'ZYX'), pitch −90°"), _zyx(-30, -90, 50),
         True, N_("the lock is at pitch +90° and at −90° (R[2, 0] = +1)")),
        (N_("rot_z(0.3) @ rot_y(π/2 − 1e-7) @ rot_x(0.2), pitch 1e-7 rad from 90°"),
         rot_z(0.3) @ rot_y(near) @ rot_x(0.2), True,
         N_("here R[2, 0] = −0.999999999999995, not exactly −1: compare with a "
            "tolerance, never with ==")),
        (N_("euler_to_matrix([10°, 89.92°, 0°], 'ZYX'), pitch 0.0014 rad from 90°"),
         euler_to_matrix([np.deg2rad(10), almost, 0.0], "ZYX"), False,
         N_("near the lock |R[2, 0]| = cos δ ≈ 1 − δ²/2, so a tolerance of 1e-6 on "
            "R[2, 0] accepts δ up to 0.0014 rad: test |cos(pitch)| = "
            "hypot(R[0, 0], R[1, 0]) < 1e-6 instead")),
        (N_("rot_x(0.7) @ rot_y(π/2), ZYX pitch 49.9°"), rot_x(0.7) @ rot_y(np.pi / 2),
         False, N_("R[0, 2] = 1 here, but for ZYX the pitch is in R[2, 0] "
                   "(R[0, 2] is sin(pitch) of the sequence XYZ)")),
        (N_("euler_to_matrix([50°, −35°, 60°], 'ZYX'), pitch −35°"), _zyx(50, -35, 60),
         False, None),
        (N_("the identity, pitch 0°"), np.eye(3), False, None),
    ]


@exercise(
    "09-detect-lock",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write is_locked(R): True when the ZYX pitch of the rotation matrix R is "
        "within 1e-6 rad of ±90°."
    ),
    solution=_is_locked,
    mistakes=[
        (lambda R: bool(R[2, 0] == -1), "pitch −90°"),
        (lambda R: bool(abs(R[2, 0]) == 1), "never with =="),
        (lambda R: bool(abs(abs(R[2, 0]) - 1) < 1e-6), "hypot(R[0, 0], R[1, 0])"),
        (lambda R: bool(abs(R[0, 2]) > 1 - 1e-12), "for ZYX, R[2, 0] = −sin(pitch)"),
        (lambda R: bool(abs(np.linalg.det(R) - 1) > 1e-6), "ordinary rotation"),
        (lambda R: "yes" if abs(R[2, 0]) > 0.999 else "no", "True or False"),
    ],
)
def _check_lock(answer):
    for where, R, expected, hint in _lock_cases():
        context = f"is_locked({_(where)})"
        with quiet(Warning):
            got = call(answer, R.copy(), what=context)
        if not isinstance(got, (bool, np.bool_)):
            raise Mistake(_("{context} should be True or False, got {got}").format(
                context=context, got=describe_value(got)))
        if bool(got) != expected:
            if hint:
                raise Mistake(_("{context}: expected {expected}, got {got}: {hint}").format(
                    context=context, expected=expected, got=bool(got), hint=_(hint)))
            raise Mistake(_("{context}: expected {expected}, got {got}").format(
                context=context, expected=expected, got=bool(got)))


# ----------------------------------------------------------------------
# 09-compose-then-interpolate
# ----------------------------------------------------------------------
def _turn_at(q1, q2, t):
    return slerp(Quaternion.identity(), q2 * q1, t)


def _compose_cases():
    z120 = Quaternion.from_axis_angle([0, 0, 1], np.deg2rad(120))
    z160 = Quaternion.from_axis_angle([0, 0, 1], np.deg2rad(160))
    x90 = Quaternion.from_axis_angle([1, 0, 0], np.pi / 2)
    y90 = Quaternion.from_axis_angle([0, 1, 0], np.pi / 2)
    return [
        (N_("90° about x"), x90, N_("90° about y"), y90, 1.0),
        (N_("90° about x"), x90, N_("90° about y"), y90, 0.25),
        (N_("120° about z"), z120, N_("160° about z"), z160, 0.25),
    ]


@exercise(
    "09-compose-then-interpolate",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write turn_at(q1, q2, t): a body at the identity turns by q1, then by q2, in "
        "one smooth turn at constant angular speed, the short way; its orientation "
        "at t in [0, 1]."
    ),
    solution=_turn_at,
    mistakes=[
        (lambda q1, q2, t: slerp(Quaternion.identity(), q1 * q2, t), "wrong order"),
        (lambda q1, q2, t: nlerp(Quaternion.identity(), q2 * q1, t), "constant"),
        (lambda q1, q2, t: slerp(Quaternion.identity(), q2 * q1, t, shortest=False),
         "the long way"),
        (lambda q1, q2, t: slerp(q1, q2, t), "from q1 to q2"),
    ],
)
def _check_compose(answer):
    one = Quaternion.identity()
    for n1, q1, n2, q2, t in _compose_cases():
        context = _("turn_at({first}, then {second}, t = {t})").format(
            first=_(n1), second=_(n2), t=t)
        with quiet(Warning):
            got = call(answer, q1, q2, t, what=context)
        if not isinstance(got, Quaternion):
            raise Mistake(
                _("{context} should be a Quaternion, got {got} (of type {kind})").format(
                    context=context, got=describe_value(got), kind=type(got).__name__)
            )
        total = q2 * q1
        expected = slerp(one, total, t)
        if _same_rotation(got, expected):
            continue
        if _same_rotation(got, slerp(one, q1 * q2, t)):
            raise Mistake(
                _("{context}: wrong order: q1 * q2 turns by q2 first; 'first q1, then "
                  "q2' is q2 * q1").format(context=context)
            )
        if total.w < 0 and _same_rotation(got, slerp(one, total, t, shortest=False)):
            long_way = 360 - _deg(angular_distance(one, total))
            raise Mistake(
                _("{context}: the long way: q2 q1 has w = {w:.4f} < 0, so the body turns "
                  "{long_way:.1f}° instead of {short_way:.1f}°; interpolate to "
                  "−(q2 q1)").format(context=context, w=float(total.w), long_way=long_way,
                                     short_way=_deg(angular_distance(one, total)))
            )
        if _same_rotation(got, slerp(q1, q2, t)):
            raise Mistake(
                _("{context}: that interpolates from q1 to q2; the body starts at the "
                  "identity and ends at q2 * q1").format(context=context)
            )
        if _same_rotation(got, nlerp(one, total, t)):
            raise Mistake(
                _("{context}: that is nlerp, on the right path but not at constant "
                  "angular speed; use slerp").format(context=context)
            )
        raise Mistake(
            _("{context}: expected {expected} (or its negative), got {got}").format(
                context=context, expected=describe_value(expected), got=describe_value(got))
        )


# ----------------------------------------------------------------------
# 09-euler-keys: keys as Euler angles, the short turn between them
# ----------------------------------------------------------------------
def _key_turn(a0, a1, t):
    q0 = Quaternion.from_euler(a0, "ZYX")
    q1 = Quaternion.from_euler(a1, "ZYX")
    return slerp(q0, q1, t)


def _euler_cases():
    return [
        ((0.0, -20.0, 0.0), (150.0, 40.0, 100.0), 0.3),
        ((170.0, 10.0, 0.0), (-170.0, 20.0, 5.0), 0.5),
    ]


@exercise(
    "09-euler-keys",
    notebook=NOTEBOOK,
    prompt=N_(
        "Write key_turn(a0, a1, t): a0 and a1 are ZYX Euler angles (radians) of two "
        "keys; return the orientation at t of the short, constant-speed turn."
    ),
    solution=_key_turn,
    mistakes=[
        (lambda a0, a1, t: euler_lerp(a0, a1, t, "ZYX"), "interpolated the three angles"),
        (lambda a0, a1, t: slerp(Quaternion.from_euler(a0, "ZYX"),
                                 Quaternion.from_euler(a1, "ZYX"), t, shortest=False),
         "q0·q1"),
        (lambda a0, a1, t: slerp(Quaternion.from_euler(a0, "zyx"),
                                 Quaternion.from_euler(a1, "zyx"), t), "extrinsic"),
    ],
)
def _check_euler_keys(answer):
    for d0, d1, t in _euler_cases():
        a0, a1 = np.deg2rad(d0), np.deg2rad(d1)
        shown = ", ".join(f"{x:g}°" for x in d0), ", ".join(f"{x:g}°" for x in d1)
        context = f"key_turn([{shown[0]}], [{shown[1]}], t = {t})"
        with quiet(Warning):
            got = call(answer, a0.copy(), a1.copy(), t, what=context)
        if not isinstance(got, Quaternion):
            raise Mistake(
                _("{context} should be a Quaternion, got {got} (of type {kind})").format(
                    context=context, got=describe_value(got), kind=type(got).__name__)
            )
        q0, q1 = Quaternion.from_euler(a0, "ZYX"), Quaternion.from_euler(a1, "ZYX")
        expected = slerp(q0, q1, t)
        if _same_rotation(got, expected):
            continue
        if _same_rotation(got, euler_lerp(a0, a1, t, "ZYX")):
            raise Mistake(
                _("{context}: you interpolated the three angles (the slides' yellow "
                  "path): not the short path, not at constant speed; convert the keys to "
                  "quaternions and slerp").format(context=context)
            )
        if q0.dot(q1) < 0 and _same_rotation(got, slerp(q0, q1, t, shortest=False)):
            short_way = _deg(angular_distance(q0, q1))
            raise Mistake(
                _("{context}: q0·q1 = {dot:.4f} < 0, so this slerp goes the long way "
                  "({long_way:.1f}° instead of {short_way:.1f}°): use −q1").format(
                    context=context, dot=float(q0.dot(q1)), long_way=360 - short_way,
                    short_way=short_way)
            )
        x0, x1 = Quaternion.from_euler(a0, "zyx"), Quaternion.from_euler(a1, "zyx")
        if _same_rotation(got, slerp(x0, x1, t)):
            raise Mistake(
                _("{context}: lower-case 'zyx' is extrinsic (fixed axes); the keys are "
                  "intrinsic 'ZYX' (yaw, pitch, roll)").format(context=context)
            )
        raise Mistake(
            _("{context}: expected {expected} (or its negative), got {got}").format(
                context=context, expected=describe_value(expected), got=describe_value(got))
        )
