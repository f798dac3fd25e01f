r"""Interpolating orientations: lerp, nlerp, slerp, squad and their rivals.

All functions take the interpolation parameter ``t`` as a number or an
array; with an array of shape ``(T,)`` and two single quaternions the result
is a batch quaternion whose components have shape ``(T,)``.

Angles: for unit quaternions ``q`` and ``r``, ``theta = arccos(|q . r|)`` is
the angle between them *in 4-D*.  The 3-D rotation taking one orientation to
the other turns by ``2 theta`` (the slides call ``theta`` "the angle between
q0 and q1" without saying it is half the 3-D angle).

Because ``q`` and ``-q`` are the same rotation, the arc from ``q`` to ``r``
may go the long way round: with ``shortest=True`` (the default) ``r`` is
replaced by ``-r`` when ``q . r < 0``.

References: Shoemake 1985, "Animating rotation with quaternion curves"
(SIGGRAPH) for slerp; Shoemake 1987, "Quaternion calculus and fast
animation" (SIGGRAPH course notes) and Dam, Koch & Lillholm 1998,
"Quaternions, interpolation and animation" (DIKU TR-98/5) for squad.
"""

from __future__ import annotations

import numpy as np

from ._backend import functions, is_symbolic
from .quaternion import Quaternion

__all__ = [
    "lerp",
    "nlerp",
    "slerp",
    "slerp_power",
    "euler_lerp",
    "matrix_lerp",
    "piecewise_slerp",
    "squad",
    "angular_distance",
]


def _as_t(t):
    if is_symbolic(t):
        return t
    t = np.asarray(t, dtype=float)
    return float(t) if t.ndim == 0 else t


def _quaternion(q, name):
    if isinstance(q, Quaternion):
        return q
    try:
        return Quaternion.from_array(q)
    except (TypeError, ValueError) as exc:
        raise TypeError(
            f"{name} must be a Quaternion or an array (..., 4) ordered (w, x, y, z)"
        ) from exc


def _flip_to_same_hemisphere(q, r):
    """``r`` or ``-r``, whichever is closer to ``q`` (``q . r >= 0``)."""
    d = q.dot(r)
    if is_symbolic(d):
        if d.is_number and d < 0:
            return -r
        return r
    sign = np.where(np.asarray(d) < 0, -1.0, 1.0)
    if sign.ndim == 0:
        return -r if sign < 0 else r
    return Quaternion(*(sign * c for c in r.components))


def lerp(q, r, t):
    """The chord ``(1 - t) q + t r``: not unit, not uniform.

    No sign flip: this is the plain linear interpolation of the components.
    """
    q, r, t = _quaternion(q, "q"), _quaternion(r, "r"), _as_t(t)
    return (1 - t) * q + t * r


def nlerp(q, r, t, shortest=True):
    """The chord normalised, ``lerp / ||lerp||``: the right path at the wrong speed.

    Raises
    ------
    ValueError
        If the chord passes through 0 (``r = -q`` with ``shortest=False``).
    """
    q, r, t = _quaternion(q, "q"), _quaternion(r, "r"), _as_t(t)
    if shortest:
        r = _flip_to_same_hemisphere(q, r)
    return lerp(q, r, t).normalized()


def slerp(q, r, t, shortest=True):
    r"""Spherical linear interpolation, the sine-weight formula.

    .. math::

        s(t) = \frac{\sin((1-t)\theta)}{\sin\theta} q
               + \frac{\sin(t\theta)}{\sin\theta} r,
        \qquad \cos\theta = q \cdot r

    Parameters
    ----------
    q, r : Quaternion
        Unit quaternions (the start and the end).
    t : float, array or SymPy expression
        ``s(0) = q``, ``s(1) = r``.
    shortest : bool
        Replace ``r`` by ``-r`` when ``q . r < 0``, so that the 3-D rotation
        takes the short way (at most a half turn).

    Returns
    -------
    Quaternion

    Notes
    -----
    ``theta`` is computed as ``2 atan2(||q - r||, ||q + r||)``, accurate for
    small angles where ``arccos`` loses half the digits, and the weights as
    ratios of ``sinc`` functions, accurate down to ``theta = 0``: for
    ``q = r`` the result is ``q`` for every ``t``, with no 0/0.  (The
    interpolated quaternion itself hardly suffers from ``arccos``: for a
    small ``theta`` the weights are close to ``1 - t`` and ``t`` whatever
    ``theta`` is, so ``arccos`` clamped to 1 with a lerp fallback near 0 is
    accurate too; the atan2 form matters most where the angle is the
    answer, as in :func:`angular_distance`.)

    Raises
    ------
    ValueError
        If ``shortest=False`` and ``r = -q``: every great circle through
        ``q`` reaches ``-q``, so the arc is not unique.
    """
    q, r, t = _quaternion(q, "q"), _quaternion(r, "r"), _as_t(t)
    if shortest:
        r = _flip_to_same_hemisphere(q, r)
    f = functions(*q.components, *r.components, t)
    if f.symbolic:
        theta = f.acos(q.dot(r))
        return (f.sin((1 - t) * theta) / f.sin(theta)) * q + (
            f.sin(t * theta) / f.sin(theta)
        ) * r
    theta = 2 * np.arctan2(np.asarray((q - r).norm()), np.asarray((q + r).norm()))
    if np.any(np.isclose(theta, np.pi, rtol=0, atol=1e-12)):
        raise ValueError(
            "slerp from q to -q is not unique (every great circle joins them); "
            "use shortest=True, or pick an intermediate key"
        )
    wq = _sin_ratio_weight(1 - t, theta)
    wr = _sin_ratio_weight(t, theta)
    return wq * q + wr * r


def _sin_ratio_weight(s, theta):
    """``sin(s theta) / sin(theta)`` as ``s sinc(s theta) / sinc(theta)``."""
    return s * np.sinc(s * theta / np.pi) / np.sinc(theta / np.pi)


def slerp_power(q, r, t, shortest=True):
    r"""Slerp in the slides' power form ``s(t) = (r q^{-1})^t q``.

    The power goes through :meth:`Quaternion.log` and :meth:`Quaternion.exp`:
    ``(r q^{-1})^t = exp(t log(r q^{-1}))``.  Equal to :func:`slerp` (the
    notebooks prove it); slower, but it says what slerp *is*: a constant
    angular velocity turn about the fixed axis of ``r q^{-1}``.
    """
    q, r, t = _quaternion(q, "q"), _quaternion(r, "r"), _as_t(t)
    if shortest:
        r = _flip_to_same_hemisphere(q, r)
    return ((r * q.inverse()) ** t) * q


def angular_distance(q, r):
    """The 3-D rotation angle (in ``[0, pi]``) between the orientations ``q`` and ``r``.

    Equal to ``2 arccos(|q . r|)`` for unit quaternions, computed stably.
    """
    q, r = _quaternion(q, "q"), _quaternion(r, "r")
    r = _flip_to_same_hemisphere(q, r)
    qn, rn = q.normalized(), r.normalized()
    a = 4 * np.arctan2(np.asarray((qn - rn).norm()), np.asarray((qn + rn).norm()))
    return float(a) if np.ndim(a) == 0 else a


def euler_lerp(start, end, t, seq="ZYX"):
    """Interpolate the three Euler angles linearly, as the slides' yellow path does.

    Parameters
    ----------
    start, end : Quaternion or array_like of 3 angles (radians)
        Orientations; a Quaternion is first converted to angles of ``seq``.
    t : float or array
    seq : str
        The Euler sequence (see :mod:`rotations.euler`).

    Returns
    -------
    Quaternion
        The orientation ``from_euler((1 - t) a0 + t a1, seq)``.

    Notes
    -----
    No angle is wrapped: from 170 degrees to -170 degrees the interpolation
    turns 340 degrees the long way, one of the ways Euler interpolation goes
    wrong.
    """
    from .euler import euler_to_quaternion, parse_sequence

    parse_sequence(seq)
    a0 = start.to_euler(seq) if isinstance(start, Quaternion) else np.asarray(start, float)
    a1 = end.to_euler(seq) if isinstance(end, Quaternion) else np.asarray(end, float)
    if a0.shape != (3,) or a1.shape != (3,):
        raise ValueError(
            f"start and end must be Quaternions or 3 angles, got shapes {a0.shape} "
            f"and {a1.shape}"
        )
    t = np.asarray(t, dtype=float)
    angles = (1 - t)[..., None] * a0 + t[..., None] * a1
    return euler_to_quaternion(angles, seq)


def matrix_lerp(R0, R1, t, orthonormalize=False):
    """Interpolate the nine entries of two rotation matrices.

    Parameters
    ----------
    R0, R1 : array_like (3, 3) or Quaternion
    t : float or array (T,)
    orthonormalize : bool
        Project each interpolated matrix on the nearest rotation (SVD); the
        result is then a rotation, but it does not turn at constant speed.

    Returns
    -------
    ndarray, shape (3, 3) or (T, 3, 3)
        Not a rotation in general (unless ``orthonormalize=True``).
    """
    from .matrices import check_rotation_matrix
    from .matrices import orthonormalize as project

    R0 = R0.to_matrix() if isinstance(R0, Quaternion) else check_rotation_matrix(R0)
    R1 = R1.to_matrix() if isinstance(R1, Quaternion) else check_rotation_matrix(R1)
    t = np.asarray(t, dtype=float)[..., None, None]
    M = (1 - t) * R0 + t * R1
    return project(M) if orthonormalize else M


def _keys(keys):
    if isinstance(keys, Quaternion):
        arr = keys.as_array()
    else:
        arr = np.array(
            [k.as_array() if isinstance(k, Quaternion) else np.asarray(k, float) for k in keys]
        )
    if arr.ndim != 2 or arr.shape[1] != 4 or arr.shape[0] < 2:
        raise ValueError(
            f"keys must be at least two quaternions (an array (K, 4)), got shape {arr.shape}"
        )
    norms = np.linalg.norm(arr, axis=1)
    if np.any(norms == 0):
        raise ValueError("a key is the zero quaternion, which is not a rotation")
    arr = arr / norms[:, None]
    # Consecutive keys in the same hemisphere: each segment takes the short way.
    for n in range(1, len(arr)):
        if np.dot(arr[n - 1], arr[n]) < 0:
            arr[n] = -arr[n]
    return arr


def _segments(times, t, n_keys):
    if times is None:
        times = np.arange(n_keys, dtype=float)
    times = np.asarray(times, dtype=float)
    if times.shape != (n_keys,) or np.any(np.diff(times) <= 0):
        raise ValueError(f"times must be {n_keys} increasing values, one per key")
    t = np.asarray(t, dtype=float)
    if np.any(t < times[0]) or np.any(t > times[-1]):
        raise ValueError(
            f"t must lie in [{times[0]:g}, {times[-1]:g}], the range of the key times"
        )
    seg = np.clip(np.searchsorted(times, t, side="right") - 1, 0, n_keys - 2)
    h = (t - times[seg]) / (times[seg + 1] - times[seg])
    return seg, h


def piecewise_slerp(keys, t, times=None):
    """Slerp between consecutive keys: continuous, but the velocity jumps at keys.

    Parameters
    ----------
    keys : sequence of Quaternion, or array (K, 4)
        Key orientations (K >= 2).
    t : float or array
        In ``[times[0], times[-1]]``.
    times : array (K,), optional
        Key times, increasing; default ``0, 1, ..., K - 1``.

    Returns
    -------
    Quaternion
    """
    k = _keys(keys)
    seg, h = _segments(times, t, len(k))
    q0 = Quaternion.from_array(k[seg])
    q1 = Quaternion.from_array(k[seg + 1])
    return slerp(q0, q1, h, shortest=False)


def _squad_controls(k):
    """Shoemake's inner control points of squad.

    ``s_n = q_n exp(-(log(q_n^-1 q_{n+1}) + log(q_n^-1 q_{n-1})) / 4)``.

    At the two ends the key itself is used (``s_0 = q_0``, and likewise for the
    last key).  That is not a zero end tangent: the velocity at the first
    (last) key is that of the first (last) slerp segment.
    """
    s = k.copy()
    for n in range(1, len(k) - 1):
        qn = Quaternion.from_array(k[n])
        inv = qn.inverse()
        a = (inv * Quaternion.from_array(k[n + 1])).log()
        b = (inv * Quaternion.from_array(k[n - 1])).log()
        s[n] = (qn * (-(a + b) / 4).exp()).as_array()
    return s


def squad(keys, t, times=None):
    """Spherical quadrangle interpolation (Shoemake 1987): a smooth curve through keys.

    ``squad(h) = slerp(slerp(q_n, q_{n+1}, h), slerp(s_n, s_{n+1}, h), 2h(1 - h))``
    with the control points of :func:`_squad_controls`.  Unlike
    :func:`piecewise_slerp` the angular velocity is continuous at the keys:
    the curve is C¹, not C² (the velocity has kinks there, the angular
    acceleration jumps).  At the first and last keys the velocity is that of
    the first and last slerp segments.

    Parameters and returns as :func:`piecewise_slerp`.
    """
    k = _keys(keys)
    s = _squad_controls(k)
    seg, h = _segments(times, t, len(k))
    q0, q1 = Quaternion.from_array(k[seg]), Quaternion.from_array(k[seg + 1])
    s0, s1 = Quaternion.from_array(s[seg]), Quaternion.from_array(s[seg + 1])
    outer = slerp(q0, q1, h, shortest=False)
    inner = slerp(s0, s1, h, shortest=False)
    return slerp(outer, inner, 2 * h * (1 - h), shortest=False)
