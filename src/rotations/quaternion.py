"""The textbook quaternion, written once in components.

Conventions (the same throughout the course):

* Hamilton's rules ``i**2 = j**2 = k**2 = i*j*k = -1``, hence ``i*j = k``.
* Scalar first: ``q = w + x i + y j + z k``; :meth:`Quaternion.as_array`
  gives ``(..., 4)`` arrays ordered ``(w, x, y, z)``.  SciPy's ``Rotation``
  is scalar *last* by default: convert explicitly, never implicitly.
* Active rotations of column vectors in a right-handed frame:
  ``q.rotate(v)`` is the vector part of ``q (0 + v) q*`` and equals
  ``q.to_matrix() @ v``.
* Composition: "first ``q1``, then ``q2``" is ``q2 * q1``.

A component may be a Python number, a NumPy array (then the quaternion is a
batch and every operation broadcasts) or a SymPy expression (then the
operations build formulas).  The same code serves the three cases, which is
how the notebooks derive the multiplication table and the rotation formula
from the code that computes numerically.

For fast work on large ``(N, 4)`` arrays use :mod:`rotations.batch`.
"""

from __future__ import annotations

import numbers

import numpy as np

from ._backend import functions, is_symbolic
from .euler import LOCK_TOLERANCE

__all__ = ["Quaternion"]

#: Tolerance on ``|norm2 - 1|`` for methods that need a unit quaternion.
UNIT_TOLERANCE = 1e-6


def _component(value, name):
    """Validate one component; lists become float arrays."""
    if isinstance(value, bool) or isinstance(value, np.bool_):
        raise TypeError(f"quaternion component {name} is a boolean ({value!r})")
    if isinstance(value, numbers.Real):
        return value
    if isinstance(value, numbers.Complex):
        raise TypeError(
            f"quaternion component {name} must be real, got the complex "
            f"number {value!r}"
        )
    if isinstance(value, (list, tuple)):
        value = np.asarray(value, dtype=float)
    if isinstance(value, np.ndarray):
        if value.dtype.kind not in "iuf":
            raise TypeError(
                f"quaternion component {name} must be a real array, "
                f"got dtype {value.dtype}"
            )
        return value
    if is_symbolic(value):
        return value
    raise TypeError(
        f"quaternion component {name} must be a real number, a NumPy array "
        f"or a SymPy expression, got {type(value).__name__}"
    )


def _is_zero(value):
    """Exact zero test for a number, an array (all entries) or SymPy."""
    if is_symbolic(value):
        return value == 0
    return bool(np.all(np.asarray(value) == 0))


def _fmt(value):
    """Short, type-free text for one component (no ``np.float64(...)``)."""
    if is_symbolic(value):
        return str(value)
    if isinstance(value, np.ndarray):
        return np.array2string(value, precision=6, separator=", ")
    if isinstance(value, (numbers.Integral,)):
        return str(int(value))
    return f"{float(value):.6g}"


class Quaternion:
    r"""A quaternion ``w + x i + y j + z k``.

    Parameters
    ----------
    w, x, y, z : number, array_like or SymPy expression
        The scalar part ``w`` and the vector part ``(x, y, z)``.  Arrays
        broadcast against each other: a quaternion with array components is
        a batch of quaternions.

    Notes
    -----
    Operations: ``p + q``, ``p - q``, ``-q``, ``p * q`` (the Hamilton
    product, not commutative), ``a * q`` and ``q * a`` for a real ``a``,
    ``q / a``, ``q ** t`` (a real power, through :meth:`exp` and :meth:`log`).
    Division by a quaternion is refused because ``p q^{-1}`` and
    ``q^{-1} p`` differ: write the one you mean.

    Examples
    --------
    >>> i, j, k = Quaternion(0, 1, 0, 0), Quaternion(0, 0, 1, 0), Quaternion(0, 0, 0, 1)
    >>> i * j
    Quaternion(0, 0, 0, 1)
    >>> j * i
    Quaternion(0, 0, 0, -1)
    >>> q = Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
    >>> np.round(q.rotate([1, 0, 0]), 12)
    array([0., 1., 0.])
    """

    __slots__ = ("w", "x", "y", "z")
    __array_ufunc__ = None  # let ``ndarray * Quaternion`` reach __rmul__
    __hash__ = None

    def __init__(self, w=0, x=0, y=0, z=0):
        self.w = _component(w, "w")
        self.x = _component(x, "x")
        self.y = _component(y, "y")
        self.z = _component(z, "z")

    # ------------------------------------------------------------------
    # Construction and conversion to other containers
    # ------------------------------------------------------------------
    @classmethod
    def identity(cls):
        """The quaternion ``1``, the rotation that does nothing."""
        return cls(1, 0, 0, 0)

    @classmethod
    def pure(cls, v):
        """The pure quaternion ``0 + v`` of a 3-vector (or a batch ``(..., 3)``)."""
        x, y, z = _vector_components(v, "v")
        return cls(0, x, y, z)

    @classmethod
    def from_array(cls, a):
        """Build from an array ``(..., 4)`` ordered ``(w, x, y, z)``.

        A SymPy ``Matrix`` or a list of SymPy expressions is accepted too.
        """
        if is_symbolic(a) or (
            isinstance(a, (list, tuple)) and is_symbolic(*a)
        ):
            items = list(a)
            if len(items) != 4:
                raise ValueError(f"expected 4 components (w, x, y, z), got {len(items)}")
            return cls(*items)
        arr = np.array(a, dtype=float)  # a copy: the quaternion owns its components
        if arr.ndim == 0 or arr.shape[-1] != 4:
            raise ValueError(
                f"expected an array of shape (..., 4) ordered (w, x, y, z), "
                f"got shape {arr.shape}"
            )
        return cls(arr[..., 0], arr[..., 1], arr[..., 2], arr[..., 3])

    def as_array(self):
        """The components as an array of shape ``(..., 4)``, ``(w, x, y, z)``.

        For SymPy components the array has ``dtype=object``.
        """
        comps = self.components
        if is_symbolic(*comps):
            return np.array(comps, dtype=object)
        return np.stack(np.broadcast_arrays(*comps), axis=-1).astype(float)

    @property
    def components(self):
        """The tuple ``(w, x, y, z)``."""
        return (self.w, self.x, self.y, self.z)

    def __iter__(self):
        return iter(self.components)

    @property
    def scalar(self):
        """The scalar (real) part ``w``."""
        return self.w

    @property
    def vector(self):
        """The vector part ``(x, y, z)``.

        A SymPy column ``Matrix`` for symbolic components, otherwise an array
        of shape ``(..., 3)``.
        """
        if is_symbolic(self.x, self.y, self.z):
            import sympy

            return sympy.Matrix([self.x, self.y, self.z])
        return np.stack(np.broadcast_arrays(self.x, self.y, self.z), axis=-1)

    @property
    def shape(self):
        """Broadcast shape of the components (``()`` for a single quaternion)."""
        if is_symbolic(*self.components):
            return ()
        return np.broadcast_shapes(*(np.shape(c) for c in self.components))

    def at(self, index):
        """The quaternion(s) at ``index`` of a batch, e.g. ``s.at(0)`` or ``s.at(slice(1, None))``.

        (Iterating over a quaternion yields its four components, so batch
        entries are reached through this method rather than ``[]``.)
        """
        if not self.shape:
            raise IndexError("a single quaternion is not a batch: it has no entries to index")
        comps = np.broadcast_arrays(*(np.asarray(c) for c in self.components))
        picked = [c[index] for c in comps]
        if np.ndim(picked[0]) == 0:
            picked = [float(c) for c in picked]
        return Quaternion(*picked)

    @property
    def is_symbolic(self):
        """True if any component is a SymPy expression."""
        return is_symbolic(*self.components)

    def applyfunc(self, f):
        """Apply ``f`` to every component, e.g. ``q.applyfunc(sympy.expand)``."""
        return Quaternion(*(f(c) for c in self.components))

    # ------------------------------------------------------------------
    # Arithmetic
    # ------------------------------------------------------------------
    @staticmethod
    def _coerce(other):
        """A Quaternion from a Quaternion or a real scalar, else None."""
        if isinstance(other, Quaternion):
            return other
        if isinstance(other, numbers.Real) or is_symbolic(other):
            return Quaternion(other, 0, 0, 0)
        if isinstance(other, np.ndarray) and other.dtype.kind in "iuf":
            return Quaternion(other, 0, 0, 0)
        return None

    def __add__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        return Quaternion(self.w + o.w, self.x + o.x, self.y + o.y, self.z + o.z)

    __radd__ = __add__

    def __sub__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        return Quaternion(self.w - o.w, self.x - o.x, self.y - o.y, self.z - o.z)

    def __rsub__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        return o - self

    def __neg__(self):
        return Quaternion(-self.w, -self.x, -self.y, -self.z)

    def __pos__(self):
        return self

    def __mul__(self, other):
        if isinstance(other, Quaternion):
            a1, b1, c1, d1 = self.components
            a2, b2, c2, d2 = other.components
            # Hamilton product: the sixteen terms of
            # (a1 + b1 i + c1 j + d1 k)(a2 + b2 i + c2 j + d2 k)
            # grouped by the multiplication table.
            return Quaternion(
                a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2,
                a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2,
                a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2,
                a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2,
            )
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        s = o.w
        return Quaternion(self.w * s, self.x * s, self.y * s, self.z * s)

    def __rmul__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        s = o.w
        return Quaternion(s * self.w, s * self.x, s * self.y, s * self.z)

    def __truediv__(self, other):
        if isinstance(other, Quaternion):
            raise TypeError(
                "q / p is ambiguous for quaternions (p^-1 q and q p^-1 differ): "
                "write q * p.inverse() or p.inverse() * q"
            )
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        s = o.w
        if not is_symbolic(s) and np.any(np.asarray(s) == 0):
            raise ZeroDivisionError("division of a quaternion by zero")
        return Quaternion(self.w / s, self.x / s, self.y / s, self.z / s)

    def __rtruediv__(self, other):
        raise TypeError(
            "a / q is ambiguous for quaternions: write a * q.inverse()"
        )

    def __pow__(self, t):
        """Real power ``q ** t = exp(t log q)``.

        Integer powers are computed by repeated products (exact, also for
        symbolic components); other real ``t`` (a number, an array or a SymPy
        expression) go through :meth:`log` and :meth:`exp`.
        """
        if isinstance(t, Quaternion):
            raise TypeError("a quaternion exponent is not supported: use exp() and log()")
        if isinstance(t, numbers.Integral) and not isinstance(t, bool):
            n = int(t)
            base = self if n >= 0 else self.inverse()
            result = Quaternion.identity()
            for _ in range(abs(n)):
                result = result * base
            return result
        if not (isinstance(t, numbers.Real) or is_symbolic(t)
                or isinstance(t, np.ndarray)):
            raise TypeError(f"the exponent must be real, got {type(t).__name__}")
        return (t * self.log()).exp()

    def __eq__(self, other):
        """Exact equality of all components (use :meth:`allclose` for floats)."""
        if not isinstance(other, Quaternion):
            o = self._coerce(other)
            if o is None:
                return NotImplemented
            other = o
        if is_symbolic(*self.components, *other.components):
            return all(a == b for a, b in zip(self, other, strict=True))
        return all(
            bool(np.all(np.asarray(a) == np.asarray(b)))
            for a, b in zip(self, other, strict=True)
        )

    def allclose(self, other, atol=1e-12, rtol=0.0):
        """True if all components are within ``atol + rtol * |other|``."""
        return np.allclose(
            self.as_array(), Quaternion._coerce(other).as_array(), atol=atol, rtol=rtol
        )

    # ------------------------------------------------------------------
    # Conjugate, norm, inverse
    # ------------------------------------------------------------------
    def conjugate(self):
        """``q* = w - x i - y j - z k``."""
        return Quaternion(self.w, -self.x, -self.y, -self.z)

    def norm2(self):
        """The squared norm ``w**2 + x**2 + y**2 + z**2`` (equals ``q q*``)."""
        return self.w**2 + self.x**2 + self.y**2 + self.z**2

    def norm(self):
        """The norm ``sqrt(norm2)``."""
        return functions(*self.components).sqrt(self.norm2())

    __abs__ = norm

    def dot(self, other):
        """The 4-D dot product ``w w' + x x' + y y' + z z'``."""
        return (
            self.w * other.w + self.x * other.x + self.y * other.y + self.z * other.z
        )

    def _check_nonzero(self, what, error=ValueError):
        if self.is_symbolic:
            if _is_zero(self.norm2()):
                raise error(f"the zero quaternion has no {what}")
            return
        n2 = np.asarray(self.norm2())
        if np.any(n2 == 0):
            if n2.ndim == 0:
                raise error(f"the zero quaternion has no {what}")
            where = np.argwhere(n2 == 0)[0]
            raise error(
                f"the zero quaternion has no {what} "
                f"(batch entry {tuple(int(i) for i in where)} is 0)"
            )

    def inverse(self):
        """``q^-1 = q* / ||q||**2``; raises ``ZeroDivisionError`` for ``q = 0``."""
        self._check_nonzero("inverse", ZeroDivisionError)
        n2 = self.norm2()
        c = self.conjugate()
        return Quaternion(c.w / n2, c.x / n2, c.y / n2, c.z / n2)

    def normalized(self):
        """``q / ||q||``; raises ``ValueError`` for the zero quaternion."""
        self._check_nonzero("direction (it cannot be normalised)")
        n = self.norm()
        return Quaternion(self.w / n, self.x / n, self.y / n, self.z / n)

    def _require_unit(self, method):
        """Refuse a numeric quaternion that is not of norm 1."""
        if self.is_symbolic:
            return
        self._check_nonzero("rotation")
        n2 = np.asarray(self.norm2(), dtype=float)
        err = np.abs(n2 - 1.0)
        if np.any(err > UNIT_TOLERANCE):
            worst = float(np.sqrt(n2.flat[int(np.argmax(err))]))
            raise ValueError(
                f"{method}() needs a unit quaternion, but the norm is {worst:.6g}; "
                f"call q.normalized() first"
            )

    # ------------------------------------------------------------------
    # Exponential, logarithm
    # ------------------------------------------------------------------
    def exp(self):
        r"""``exp(w + v) = e^w (cos|v| + sin|v| v/|v|)``.

        The factor ``sin|v| / |v|`` is evaluated as a ``sinc`` in NumPy, so
        a zero vector part is handled exactly.
        """
        f = functions(*self.components)
        n = f.sqrt(self.x**2 + self.y**2 + self.z**2)
        ew = f.exp(self.w)
        if f.symbolic:
            s = 1 if _is_zero(n) else f.sin(n) / n
        else:
            s = np.sinc(n / np.pi)
        return Quaternion(ew * f.cos(n), ew * s * self.x, ew * s * self.y, ew * s * self.z)

    def log(self):
        r"""``log q = ln||q|| + atan2(|v|, w) v/|v|``.

        For a unit quaternion ``cos(phi) + sin(phi) n`` (``phi`` in
        ``[0, pi]``) this is the pure quaternion ``phi n``.  A positive real
        ``q`` has the real logarithm ``ln q``.  ``log`` is undefined for 0 and
        has no unique vector part for a negative real ``q`` (every axis
        fits): both raise ``ValueError``.
        """
        f = functions(*self.components)
        self._check_nonzero("logarithm")
        if f.symbolic:
            nv = f.sqrt(self.x**2 + self.y**2 + self.z**2)
        else:  # hypot: no underflow of x**2 for tiny vector parts
            nv = np.hypot(np.hypot(self.x, self.y), self.z)
        if f.symbolic:
            if _is_zero(nv):
                if (self.w < 0) == True:  # noqa: E712 (SymPy booleans)
                    raise ValueError(
                        "log of a negative real quaternion has no unique axis"
                    )
                s = 1 / self.w
            else:
                s = f.atan2(nv, self.w) / nv
            ln_norm = f.log(self.norm2()) / 2
        else:
            w = np.asarray(self.w, dtype=float)
            nv = np.asarray(nv, dtype=float)
            bad = (nv == 0) & (w < 0)
            if np.any(bad):
                raise ValueError(
                    "log of a negative real quaternion (a turn of 2*pi in 4-D) "
                    "has no unique axis"
                )
            with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
                s = np.where(nv == 0, 1.0 / np.where(w == 0, 1.0, w),
                             np.arctan2(nv, w) / np.where(nv == 0, 1.0, nv))
            ln_norm = np.log(np.asarray(self.norm2(), dtype=float)) / 2
            if s.ndim == 0:
                s, ln_norm = float(s), float(ln_norm)
        return Quaternion(ln_norm, s * self.x, s * self.y, s * self.z)

    # ------------------------------------------------------------------
    # Rotations
    # ------------------------------------------------------------------
    @classmethod
    def from_axis_angle(cls, axis, angle, normalize=True):
        r"""The unit quaternion ``cos(angle/2) + sin(angle/2) n`` of a rotation.

        Parameters
        ----------
        axis : array_like, shape (3,) or (..., 3), or three SymPy expressions
            The rotation axis; it is normalised unless ``normalize=False``
            (useful when a symbolic axis is known to be a unit vector).
        angle : number, array or SymPy expression
            The rotation angle in radians (right-hand rule about ``axis``).

        Returns
        -------
        Quaternion

        Raises
        ------
        ValueError
            If the axis is the zero vector.
        """
        x, y, z = _vector_components(axis, "axis")
        f = functions(x, y, z, angle)
        if normalize:
            n2 = x**2 + y**2 + z**2
            if f.symbolic:
                if _is_zero(n2):
                    raise ValueError("the rotation axis is the zero vector")
            elif np.any(np.asarray(n2) == 0):
                raise ValueError("the rotation axis is the zero vector")
            n = f.sqrt(n2)
            x, y, z = x / n, y / n, z / n
        half = angle / 2
        s = f.sin(half)
        return cls(f.cos(half), s * x, s * y, s * z)

    def to_axis_angle(self):
        """The axis (unit vector) and angle in ``[0, pi]`` of the rotation.

        ``q`` and ``-q`` give the same answer.  For the identity rotation the
        axis is arbitrary: ``(1, 0, 0)`` is returned with angle 0.

        Returns
        -------
        axis : ndarray, shape (3,) or (..., 3)
        angle : float or ndarray
        """
        if self.is_symbolic:
            raise TypeError("to_axis_angle() needs numeric components")
        self._check_nonzero("rotation axis")
        q = self.normalized()
        w = np.asarray(q.w, dtype=float)
        sign = np.where(w < 0, -1.0, 1.0)
        v = q.vector * sign[..., None]
        nv = np.linalg.norm(v, axis=-1)
        angle = 2 * np.arctan2(nv, np.abs(w))
        with np.errstate(divide="ignore", invalid="ignore"):
            axis = np.where(nv[..., None] > 0, v / np.where(nv == 0, 1, nv)[..., None],
                            np.array([1.0, 0.0, 0.0]))
        if angle.ndim == 0:
            angle = float(angle)
        return axis, angle

    def rotate(self, v):
        """Rotate the vector ``v`` (shape ``(3,)`` or ``(..., 3)``): ``q (0+v) q*``.

        ``q`` must be a unit quaternion (checked for numeric components).
        Returns an array for numeric input, a SymPy ``Matrix`` for symbolic.
        """
        self._require_unit("rotate")
        r = self * Quaternion.pure(v) * self.conjugate()
        return r.vector

    def to_matrix(self):
        """The 3x3 rotation matrix of a unit quaternion, ``R @ v == q.rotate(v)``.

        A SymPy ``Matrix`` for symbolic components (with ``w**2 + x**2 + y**2
        + z**2 = 1`` used to write the diagonal as ``1 - 2(y**2 + z**2)``...),
        otherwise an array of shape ``(..., 3, 3)``.
        """
        self._require_unit("to_matrix")
        w, x, y, z = self.components
        rows = [
            [1 - 2 * (y**2 + z**2), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x**2 + z**2), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x**2 + y**2)],
        ]
        if self.is_symbolic:
            import sympy

            return sympy.Matrix(rows)
        shape = self.shape
        return np.stack(
            [np.stack([np.broadcast_to(e, shape) for e in row], axis=-1) for row in rows],
            axis=-2,
        ).astype(float)

    @classmethod
    def from_matrix(cls, R, tol=1e-6):
        """The unit quaternion (``w >= 0``) of a rotation matrix.

        Uses Shepperd's choice of the largest of ``trace, R00, R11, R22``
        (Shepperd 1978; Markley 2008), so half turns, where ``w = 0``, are
        exact.

        Parameters
        ----------
        R : array_like, shape (3, 3) or (..., 3, 3), or a SymPy Matrix
        tol : float
            Tolerance of the rotation check (see
            :func:`rotations.matrices.check_rotation_matrix`).

        Raises
        ------
        ValueError
            If ``R`` is not 3x3, not orthonormal within ``tol``, or has
            determinant -1 (a reflection).
        """
        from .matrices import check_rotation_matrix

        if is_symbolic(R):
            return _from_symbolic_matrix(R)
        R = check_rotation_matrix(R, tol=tol)
        return _shepperd(R)

    @classmethod
    def from_euler(cls, angles, seq):
        """The quaternion of Euler angles; see :func:`rotations.euler.euler_to_quaternion`."""
        from .euler import euler_to_quaternion

        return euler_to_quaternion(angles, seq)

    def to_euler(self, seq, lock_tol=LOCK_TOLERANCE):
        """Euler angles of this rotation; see :func:`rotations.euler.quaternion_to_euler`."""
        from .euler import quaternion_to_euler

        return quaternion_to_euler(self, seq, lock_tol=lock_tol)

    # ------------------------------------------------------------------
    # Display
    # ------------------------------------------------------------------
    def __repr__(self):
        return "Quaternion({})".format(", ".join(_fmt(c) for c in self.components))

    def __str__(self):
        if any(isinstance(c, np.ndarray) for c in self.components):
            return repr(self)
        if self.is_symbolic:
            return _algebraic(self.components, str, _str_term)
        return _algebraic(self.components, _fmt, lambda c, u: _fmt(c) + u)

    def _repr_latex_(self):
        if any(isinstance(c, np.ndarray) for c in self.components):
            return None
        if self.is_symbolic:
            import sympy

            return "$" + _algebraic(self.components, sympy.latex, _latex_term) + "$"
        return "$" + _algebraic(self.components, _fmt, lambda c, u: _fmt(c) + " " + u) + "$"


def _needs_parens(c):
    import sympy

    return isinstance(c, sympy.Add)


def _str_term(c, unit):
    text = str(c)
    return f"({text})*{unit}" if _needs_parens(c) else f"{text}*{unit}"


def _latex_term(c, unit):
    import sympy

    text = sympy.latex(c)
    return rf"\left({text}\right) {unit}" if _needs_parens(c) else f"{text} {unit}"


def _negative(c):
    if is_symbolic(c):
        return c.could_extract_minus_sign()
    return c < 0


def _algebraic(comps, fmt_scalar, fmt_term):
    """``w + x i + y j + z k`` with zero terms dropped and signs merged."""
    terms = []
    for c, unit in zip(comps, ("", "i", "j", "k"), strict=True):
        if _is_zero(c):
            continue
        neg = bool(_negative(c))
        if neg and unit == "" and is_symbolic(c) and _needs_parens(c):
            neg = False  # a scalar sum prints as it is ("-" + "-a + b" was wrong)
        mag = -c if neg else c
        if unit == "":
            body = fmt_scalar(mag)
        elif mag == 1:
            body = unit
        else:
            body = fmt_term(mag, unit)
        terms.append((neg, body))
    if not terms:
        return "0"
    out = ("-" if terms[0][0] else "") + terms[0][1]
    for neg, body in terms[1:]:
        out += (" - " if neg else " + ") + body
    return out


def _vector_components(v, name):
    """Split a 3-vector (or a batch ``(..., 3)``, or SymPy) into x, y, z."""
    if is_symbolic(v) or (isinstance(v, (list, tuple)) and is_symbolic(*v)):
        items = list(v)
        if len(items) != 3:
            raise ValueError(f"{name} must have 3 components, got {len(items)}")
        return tuple(items)
    if (isinstance(v, (list, tuple)) and len(v) == 3
            and all(isinstance(c, numbers.Integral) and not isinstance(c, bool) for c in v)):
        return tuple(int(c) for c in v)  # exact integers stay exact (SymPy angles)
    arr = np.asarray(v, dtype=float)
    if arr.ndim == 0 or arr.shape[-1] != 3:
        raise ValueError(f"{name} must have shape (3,) or (..., 3), got shape {arr.shape}")
    if arr.ndim == 1:
        return tuple(float(c) for c in arr)
    return arr[..., 0], arr[..., 1], arr[..., 2]


def _shepperd(R):
    """Vectorised Shepperd/Markley matrix -> quaternion, ``w >= 0``."""
    R = np.asarray(R, dtype=float)
    r00, r11, r22 = R[..., 0, 0], R[..., 1, 1], R[..., 2, 2]
    tr = r00 + r11 + r22
    choice = np.argmax(np.stack([tr, r00, r11, r22], axis=-1), axis=-1)
    s21, d21 = R[..., 2, 1] + R[..., 1, 2], R[..., 2, 1] - R[..., 1, 2]
    s02, d02 = R[..., 0, 2] + R[..., 2, 0], R[..., 0, 2] - R[..., 2, 0]
    s10, d10 = R[..., 1, 0] + R[..., 0, 1], R[..., 1, 0] - R[..., 0, 1]
    # Four times the (unnormalised) quaternion, one candidate per branch; the
    # chosen branch has its largest component >= 1/2, so no cancellation.
    cands = np.stack(
        [
            np.stack([1 + tr, d21, d02, d10], axis=-1),
            np.stack([d21, 1 + r00 - r11 - r22, s10, s02], axis=-1),
            np.stack([d02, s10, 1 - r00 + r11 - r22, s21], axis=-1),
            np.stack([d10, s02, s21, 1 - r00 - r11 + r22], axis=-1),
        ],
        axis=-2,
    )
    q = np.take_along_axis(cands, choice[..., None, None], axis=-2)[..., 0, :]
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    q = np.where(q[..., :1] < 0, -q, q)
    if q.ndim == 1:
        return Quaternion(*(float(c) for c in q))
    return Quaternion.from_array(q)


def _from_symbolic_matrix(R):
    """Shepperd's method on a SymPy matrix; the branch picked numerically if possible."""
    import sympy

    R = sympy.Matrix(R)
    if R.shape != (3, 3):
        raise ValueError(f"a rotation matrix is 3x3, got shape {R.shape}")
    tr = R.trace()
    diag = [tr, R[0, 0], R[1, 1], R[2, 2]]
    try:
        values = [float(sympy.N(d)) for d in diag]
        choice = int(np.argmax(values))
    except TypeError:
        choice = 0  # free symbols: the trace branch
    d21, d02, d10 = R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]
    s21, s02, s10 = R[2, 1] + R[1, 2], R[0, 2] + R[2, 0], R[1, 0] + R[0, 1]
    if choice == 0:
        big = sympy.sqrt(1 + tr) / 2
        q = (big, d21 / (4 * big), d02 / (4 * big), d10 / (4 * big))
    elif choice == 1:
        big = sympy.sqrt(1 + R[0, 0] - R[1, 1] - R[2, 2]) / 2
        q = (d21 / (4 * big), big, s10 / (4 * big), s02 / (4 * big))
    elif choice == 2:
        big = sympy.sqrt(1 - R[0, 0] + R[1, 1] - R[2, 2]) / 2
        q = (d02 / (4 * big), s10 / (4 * big), big, s21 / (4 * big))
    else:
        big = sympy.sqrt(1 - R[0, 0] - R[1, 1] + R[2, 2]) / 2
        q = (d10 / (4 * big), s02 / (4 * big), s21 / (4 * big), big)
    q = tuple(sympy.simplify(c) for c in q)
    if q[0].is_number and q[0] < 0:
        q = tuple(-c for c in q)
    return Quaternion(*q)
