"""Euler angles for all twelve axis sequences, intrinsic and extrinsic.

Conventions (as in SciPy and SymPy):

* A sequence is three axis letters with no two consecutive ones equal.
  Upper case (``"ZYX"``) means *intrinsic*: each rotation turns about an
  axis of the frame already turned.  Lower case (``"zyx"``) means
  *extrinsic*: each rotation turns about a fixed axis of the world.
* Intrinsic ``"ABC"`` with angles ``(a, b, c)`` is the matrix
  ``R_A(a) @ R_B(b) @ R_C(c)``; extrinsic ``"abc"`` is
  ``R_C(c) @ R_B(b) @ R_A(a)``.  Hence intrinsic ``"ZYX"`` with ``(a, b, c)``
  equals extrinsic ``"xyz"`` with ``(c, b, a)``.
* Tait-Bryan sequences (three different axes, e.g. yaw-pitch-roll
  ``"ZYX"``) have the middle angle in ``[-pi/2, pi/2]`` and lock at
  ``+-pi/2``; proper Euler sequences (first axis = last, e.g. ``"ZXZ"``) have
  it in ``[0, pi]`` and lock at 0 and ``pi``.  The outer angles are returned
  in ``[-pi, pi]``.

At a gimbal lock only the sum (or difference) of the outer angles is
determined.  :func:`quaternion_to_euler` then emits a
:class:`GimbalLockWarning`, sets the *third* angle to 0 and puts the whole
rotation into the first one: the triple returned is valid (it gives back the
same rotation) but not the only one.

The conversion from a quaternion follows the direct method of Bernardes &
Viollet (2022), "Quaternion to Euler angles conversion: a direct, general and
computationally efficient method", PLoS ONE 17(11): e0276302.
"""

from __future__ import annotations

import warnings

import numpy as np

from ._backend import is_symbolic

__all__ = [
    "SEQUENCES",
    "GimbalLockWarning",
    "parse_sequence",
    "euler_to_matrix",
    "euler_to_quaternion",
    "matrix_to_euler",
    "quaternion_to_euler",
]

_AXIS_SEQUENCES = (
    "xyz", "xzy", "yxz", "yzx", "zxy", "zyx",  # Tait-Bryan
    "xyx", "xzx", "yxy", "yzy", "zxz", "zyz",  # proper Euler
)

#: The 24 valid sequences: 12 extrinsic (lower case), 12 intrinsic (upper case).
SEQUENCES = tuple(s.upper() for s in _AXIS_SEQUENCES) + _AXIS_SEQUENCES

#: Default tolerance (radians) on the middle angle to declare a gimbal lock.
LOCK_TOLERANCE = 1e-7


class GimbalLockWarning(UserWarning):
    """The middle Euler angle is at a singular value: the outer angles are not unique."""


def parse_sequence(seq):
    """Check an Euler sequence and split it.

    Parameters
    ----------
    seq : str
        For example ``"ZYX"`` (intrinsic) or ``"zyx"`` (extrinsic).

    Returns
    -------
    axes : tuple of three ints
        Axis indices (0 for x, 1 for y, 2 for z) in the order written.
    intrinsic : bool

    Raises
    ------
    ValueError
        If ``seq`` is not one of :data:`SEQUENCES`; the message lists them.
    """
    if not isinstance(seq, str) or seq not in SEQUENCES:
        raise ValueError(
            f"unknown Euler sequence {seq!r}: use three axis letters, no two "
            "consecutive ones equal, all upper case (intrinsic) or all lower case "
            "(extrinsic); valid sequences are " + ", ".join(SEQUENCES)
        )
    return tuple("xyz".index(c) for c in seq.lower()), seq.isupper()


def _split_angles(angles):
    """Three angles from a triple (numbers or SymPy) or an array ``(..., 3)``."""
    if isinstance(angles, (list, tuple)) and is_symbolic(*angles) or is_symbolic(angles):
        items = list(angles)
        if len(items) != 3:
            raise ValueError(f"an Euler sequence needs 3 angles, got {len(items)}")
        return tuple(items)
    arr = np.asarray(angles, dtype=float)
    if arr.ndim == 0 or arr.shape[-1] != 3:
        raise ValueError(
            f"an Euler sequence needs 3 angles: expected shape (3,) or (..., 3), "
            f"got shape {arr.shape}"
        )
    if arr.ndim == 1:
        return tuple(float(a) for a in arr)
    return arr[..., 0], arr[..., 1], arr[..., 2]


def euler_to_matrix(angles, seq):
    """The rotation matrix of Euler angles.

    Parameters
    ----------
    angles : array_like, shape (3,) or (..., 3), or three SymPy expressions
        Angles in radians, in the order of ``seq``.
    seq : str
        One of :data:`SEQUENCES`, e.g. ``"ZYX"`` (intrinsic yaw, pitch, roll).

    Returns
    -------
    ndarray ``(..., 3, 3)``, or a SymPy ``Matrix`` for symbolic angles.

    Examples
    --------
    >>> import sympy
    >>> a, b, c = sympy.symbols("a b c")
    >>> euler_to_matrix((a, b, c), "ZYX") == euler_to_matrix((c, b, a), "xyz")
    True
    """
    from .matrices import rot_axis

    axes, intrinsic = parse_sequence(seq)
    parts = _split_angles(angles)
    mats = [rot_axis(ax, ang) for ax, ang in zip(axes, parts, strict=True)]
    if not intrinsic:
        mats = mats[::-1]
    return mats[0] @ mats[1] @ mats[2]


_UNIT_AXES = ((1, 0, 0), (0, 1, 0), (0, 0, 1))


def euler_to_quaternion(angles, seq):
    """The unit quaternion of Euler angles (see :func:`euler_to_matrix`).

    Built as the product of the three elementary quaternions, in the same
    order as the matrices: ``q_A(a) q_B(b) q_C(c)`` for intrinsic ``"ABC"``.

    Returns
    -------
    Quaternion
        With array components for a batch of angles ``(..., 3)``.
    """
    from .quaternion import Quaternion

    axes, intrinsic = parse_sequence(seq)
    parts = _split_angles(angles)
    quats = [
        Quaternion.from_axis_angle(_UNIT_AXES[ax], ang, normalize=False)
        for ax, ang in zip(axes, parts, strict=True)
    ]
    if not intrinsic:
        quats = quats[::-1]
    return quats[0] * quats[1] * quats[2]


def _wrap(a):
    """Wrap angles to ``[-pi, pi]`` (keeping ``pi`` itself)."""
    return np.where(np.abs(a) > np.pi, np.mod(a + np.pi, 2 * np.pi) - np.pi, a)


def quaternion_to_euler(q, seq, lock_tol=LOCK_TOLERANCE):
    """Euler angles of a rotation given as a quaternion.

    Parameters
    ----------
    q : Quaternion or array_like (..., 4) ordered (w, x, y, z)
        Need not be normalised; must not be zero.
    seq : str
        One of :data:`SEQUENCES`.
    lock_tol : float
        Distance (radians) of the middle angle to its singular values below
        which the rotation is treated as a gimbal lock.  There the triple
        returned reproduces the rotation to about ``lock_tol``.

    Returns
    -------
    ndarray, shape (3,) or (..., 3)
        Angles in the order of ``seq``: outer angles in ``[-pi, pi]``, middle
        angle in ``[-pi/2, pi/2]`` (Tait-Bryan) or ``[0, pi]`` (proper Euler).

    Warns
    -----
    GimbalLockWarning
        At a gimbal lock; the third angle is then set to 0.
    """
    from .quaternion import Quaternion

    axes, intrinsic = parse_sequence(seq)
    if isinstance(q, Quaternion):
        if q.is_symbolic:
            raise TypeError("quaternion_to_euler needs numeric components")
        arr = q.as_array()
    else:
        arr = np.asarray(q, dtype=float)
        if arr.ndim == 0 or arr.shape[-1] != 4:
            raise ValueError(
                f"expected a Quaternion or an array (..., 4) ordered (w, x, y, z), "
                f"got shape {arr.shape}"
            )
    norm = np.linalg.norm(arr, axis=-1)
    if np.any(norm == 0):
        raise ValueError("the zero quaternion is not a rotation: it has no Euler angles")
    arr = arr / norm[..., None]
    # Work with the extrinsic sequence; intrinsic "ABC" (a, b, c) is
    # extrinsic "cba" (c, b, a).
    i, j, k = axes[::-1] if intrinsic else axes
    symmetric = i == k
    if symmetric:
        k = 3 - i - j
    eps = (i - j) * (j - k) * (k - i) // 2  # +1 for a cyclic order, -1 otherwise
    w = arr[..., 0]
    qi, qj, qk = arr[..., 1 + i], arr[..., 1 + j], arr[..., 1 + k]
    if symmetric:
        a, b, c, d = w, qi, qj, qk * eps
    else:
        a, b, c, d = w - qj, qi + qk * eps, qj + w, qk * eps - qi
    middle = 2 * np.arctan2(np.hypot(c, d), np.hypot(a, b))
    half_sum = np.arctan2(b, a)
    half_diff = np.arctan2(d, c)
    first = half_sum - half_diff
    third = half_sum + half_diff
    lock_zero = np.abs(middle) <= lock_tol
    lock_pi = np.abs(middle - np.pi) <= lock_tol
    locked = lock_zero | lock_pi
    if np.any(locked):
        if intrinsic:
            # The user's third angle is the extrinsic first one: set it to 0.
            third = np.where(lock_zero, 2 * half_sum, np.where(lock_pi, 2 * half_diff, third))
            first = np.where(locked, 0.0, first)
        else:
            first = np.where(lock_zero, 2 * half_sum, np.where(lock_pi, -2 * half_diff, first))
            third = np.where(locked, 0.0, third)
        n = int(np.count_nonzero(locked))
        where = "" if np.ndim(locked) == 0 else f" for {n} of {np.size(locked)} rotations"
        lock_at = "0 or 180 degrees" if symmetric else "+-90 degrees"
        warnings.warn(
            GimbalLockWarning(
                f"gimbal lock in sequence {seq!r}{where}: the middle angle is at "
                f"{lock_at}, so only a combination of the first and third angles "
                "is determined; the third angle was set to 0"
            ),
            stacklevel=3,
        )
    if not symmetric:
        third = third * eps
        middle = middle - np.pi / 2
    out = np.stack([_wrap(first), middle, _wrap(third)], axis=-1)
    if intrinsic:
        out = out[..., ::-1]
    return np.ascontiguousarray(out)


def matrix_to_euler(R, seq, lock_tol=LOCK_TOLERANCE):
    """Euler angles of a rotation matrix (see :func:`quaternion_to_euler`).

    Raises
    ------
    ValueError
        If ``R`` is not a rotation matrix (the message says why).
    """
    from .quaternion import Quaternion

    parse_sequence(seq)
    if is_symbolic(R):
        R = np.array(R.evalf(), dtype=float)
    return quaternion_to_euler(Quaternion.from_matrix(R), seq, lock_tol=lock_tol)
