"""Fast rotations on batches of quaternions stored in ``(N, 4)`` float64 arrays.

This module is the fast counterpart of the textbook class
:class:`rotations.Quaternion`: plain functions on NumPy arrays, written for
speed, and tested against the textbook class and against SciPy.

Conventions (the same throughout the course):

* Hamilton's rules ``i**2 = j**2 = k**2 = i*j*k = -1``, hence ``i*j = k``.
* Scalar first: a quaternion ``w + x i + y j + z k`` is the row
  ``(w, x, y, z)``; a batch is an array of shape ``(N, 4)``.  SciPy's
  ``Rotation`` is scalar *last* by default: convert explicitly, e.g.
  ``Rotation.from_quat(q, scalar_first=True)`` or
  ``Rotation.from_quat(q[:, [1, 2, 3, 0]])``.
* Active rotations of column vectors in a right-handed frame:
  ``rotate(q, v)`` is the vector part of ``q (0 + v) q*`` and equals
  ``to_matrix(q) @ v``.
* Composition: "first ``q1``, then ``q2``" is ``multiply(q2, q1)``.

Every function accepts any array-like of real numbers (lists, integer
arrays, non-contiguous views such as ``a[::2]``, Fortran-ordered arrays)
and checks shapes: a wrong shape raises ``ValueError`` stating the expected
shape and the shape received.

* **Shapes.** A batch may have any leading shape, ``(..., 4)`` (or
  ``(..., 3)`` for vectors, ``(..., 3, 3)`` for matrices): it is reshaped
  to ``(-1, 4)`` inside and the result has the same leading shape.  The
  batch arguments of one call must have the same leading shape; a single
  quaternion ``(4,)`` (or vector ``(3,)``) is broadcast against them.
* **Dtypes.** Everything is computed in float64: float32 (or integer)
  input is *promoted*, and the result is float64 (``out`` must be
  float64).  Convert back with ``.astype(np.float32)`` if needed.
* **NaN.** NaN entries are not refused: they propagate to the rows of the
  result that depend on them, and to no other row (``from_matrix`` with
  its default ``tol`` is the exception: it refuses them, naming the row).

No function normalises its input unless it says so: the rotation formulas
assume unit quaternions (use :func:`normalize` first).

How it is fast (the figures are measured by ``benchmarks/bench.py``):

* :func:`multiply` has an optional compiled kernel,
  ``rotations._chamilton`` (``src/rotations/_chamilton.c``, built at
  install time when a C compiler is present; :data:`KERNEL` says whether
  it is used): one pass over the rows, at the speed of memory.  No NumPy
  form measured came near it (about three times slower: every ufunc is a
  separate pass over the data, and the product needs at least six).
* Without the kernel (and everywhere else in this module: NumPy only), the
  Hamilton product uses the Cayley--Dickson form of a quaternion as a pair
  of complex numbers (see the comment in :func:`multiply`): an ``(N, 4)``
  float64 array *is*, in memory, an ``(N, 2)`` complex128 array, and the
  product needs 7 complex ufunc passes instead of 28 real ones.
* Long batches are processed in blocks of :data:`BLOCK` rows with
  preallocated temporaries and ``out=`` arguments, so the intermediate
  arrays stay in the CPU cache instead of travelling to main memory.
* Inside a block, the work is done on columns (``q[:, 0]``...) or on a
  transposed copy of the block, ``(4, m)``: NumPy is slow on rows of 4
  entries (an ``(m, 4) * (m, 1)`` broadcast loops over the short rows) and
  fast on long contiguous rows.  Masked operations (``where=``) are avoided
  too: they are slow, and arithmetic blends do the same job.
* A single quaternion applied to many vectors is first turned into a
  matrix: applying a matrix (9 multiplications, 6 additions per vector) is
  cheaper than ``q v q*``, and ``matmul`` does it at memory speed.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "BLOCK",
    "KERNEL",
    "conjugate",
    "from_matrix",
    "multiply",
    "normalize",
    "rotate",
    "slerp",
    "to_matrix",
]

#: Rows per block.  A block of 8192 quaternions is 256 KiB, so the arrays a
#: function touches per block (a few hundred KiB to 1 MiB) stay in the L2
#: and L3 caches.  Measured on a 2-core AMD EPYC (512 KiB to 1 MiB L2 per
#: core): 8-32 k rows are best (within the noise of a shared machine);
#: 1-2 k rows lose to the Python overhead per block (about 1 us per ufunc
#: call), 64 k rows and whole arrays (no blocks) to the memory bandwidth
#: (2-3x slower at N = 1e6 without blocks).
BLOCK = 8192

_F8 = np.float64
_C16 = np.complex128

try:  # the optional compiled kernel of multiply (src/rotations/_chamilton.c)
    from . import _chamilton
except ImportError:  # not built (no C compiler at install time)
    _chamilton = None

#: Which implementation :func:`multiply` uses on batches: ``"C"`` (the
#: optional compiled kernel ``rotations._chamilton``, one pass over the
#: rows, built at install time when a C compiler is present) or ``"NumPy"``
#: (pairs of complex numbers in blocks, see :func:`multiply`).  Both are
#: tested against the textbook :class:`rotations.Quaternion` product.
#: Set it to ``"NumPy"`` to use the NumPy path although the kernel is built.
KERNEL = "C" if _chamilton is not None else "NumPy"

_ORDER = "ordered (w, x, y, z)"

# Below this ratio |q0 - q1| / |q0 + q1| the slerp angle is replaced by
# 2e-150: sin(t * 2e-150) / sin(2e-150) is then exactly t in float64, the
# limit of the slerp weights, and the error made is O(angle**2) < 1e-299.
_TINY_RATIO = 1e-150


# ----------------------------------------------------------------------
# Argument checking
# ----------------------------------------------------------------------
def _real_array(a, name):
    """``a`` as a float64 array, refusing complex, boolean and object data."""
    arr = np.asarray(a)
    if arr.dtype.kind not in "iuf":
        hint = ""
        if arr.dtype.kind == "O":
            hint = " (for symbolic work use rotations.Quaternion)"
        raise TypeError(
            f"{name} must be an array of real numbers, got dtype {arr.dtype}{hint}"
        )
    return np.asarray(arr, dtype=_F8)


def _quat(q, name):
    """Check a quaternion argument: shape ``(4,)`` or ``(..., 4)``."""
    q = _real_array(q, name)
    if q.ndim >= 1 and q.shape[-1] == 4:
        return q
    raise ValueError(
        f"{name} must have shape (..., 4) or (4,), {_ORDER}, got {q.shape}"
    )


def _vec(v, name):
    """Check a vector argument: shape ``(3,)`` or ``(..., 3)``."""
    v = _real_array(v, name)
    if v.ndim >= 1 and v.shape[-1] == 3:
        return v
    raise ValueError(f"{name} must have shape (..., 3) or (3,), got {v.shape}")


def _lead_shape(args):
    """The common leading shape of the batch arguments, None if all are single.

    ``args`` is a list of ``(name, array, core)``: ``core`` is the number of
    trailing axes of one item (1 for a quaternion or a vector, 2 for a
    matrix, 0 for ``t``).  An argument with only its core axes is single
    and is broadcast.
    """
    lead, first = None, None
    for name, a, core in args:
        if a.ndim == core:
            continue
        shape = a.shape[: a.ndim - core]
        if lead is None:
            lead, first = shape, (name, a.shape)
        elif shape != lead:
            raise ValueError(
                f"{first[0]} and {name} must have the same leading shape (or one "
                f"of them be a single value), got shapes {first[1]} and {a.shape}"
            )
    return lead


def _flat(a, core):
    """``a`` with its leading axes merged into one (single values unchanged)."""
    return a if a.ndim <= core + 1 else a.reshape((-1,) + a.shape[a.ndim - core:])


def _deliver(result, out):
    """Copy ``result`` into ``out`` (checked) if given; return what the caller gets."""
    if out is None:
        return result
    np.copyto(_out(out, result.shape), result)
    return out


def _rows(args):
    """The common number of rows N of the batch arguments, None if none is a batch.

    ``args`` is a list of ``(name, array)``.  A quaternion or a vector is a
    batch when it is 2-D; ``t`` (the only argument named so) when it is 1-D.
    Single values are broadcast and do not count.
    """
    n, first = None, None
    for name, a in args:
        if a.ndim != (1 if name == "t" else 2):
            continue
        if n is None:
            n, first = a.shape[0], (name, a.shape)
        elif a.shape[0] != n:
            raise ValueError(
                f"{first[0]} and {name} must have the same number of rows N "
                f"(or one of them be a single value), got shapes {first[1]} "
                f"and {a.shape}"
            )
    return n


def _out(out, shape):
    """Check ``out`` (or allocate it): a writable float64 array of ``shape``."""
    if out is None:
        return np.empty(shape, dtype=_F8)
    if not isinstance(out, np.ndarray):
        raise TypeError(f"out must be a NumPy array, got {type(out).__name__}")
    if out.shape != shape or out.dtype != _F8:
        raise ValueError(
            f"out must be a float64 array of shape {shape}, got a {out.dtype} "
            f"array of shape {out.shape}"
        )
    if not out.flags.writeable:
        raise ValueError("out must be writable, got a read-only array")
    return out


def _overlaps(out, *inputs):
    """True if ``out`` may share memory with one of the inputs."""
    return any(np.may_share_memory(out, a) for a in inputs)


def _cview(block, buf):
    """An ``(m, 4)`` float64 block as ``(m, 2)`` complex128, without copying.

    Rows whose four entries are not adjacent in memory (a Fortran-ordered
    array, a column slice with a step) are first copied into ``buf``.
    """
    if block.strides[1] != 8:
        m = block.shape[0]
        np.copyto(buf[:m], block)
        block = buf[:m]
    return block.view(_C16)


def _scalar_pair(q):
    """The Cayley--Dickson pair ``(w + x i, y + z i)`` of one quaternion."""
    return complex(q[0], q[1]), complex(q[2], q[3])


# ----------------------------------------------------------------------
# Product, conjugate, normalisation
# ----------------------------------------------------------------------
def multiply(p, q, out=None):
    """Hamilton product ``p * q`` of quaternions, row by row.

    "First ``q``, then ``p``" is ``multiply(p, q)``.

    Parameters
    ----------
    p, q : array_like, shape (..., 4) or (4,)
        Quaternions ordered ``(w, x, y, z)``; a single quaternion of shape
        ``(4,)`` is broadcast against the rows of the other argument.
    out : ndarray, shape (..., 4) or (4,), optional
        Where to write the result (it may be ``p`` or ``q``).

    Returns
    -------
    ndarray, shape (..., 4), or (4,) if both arguments are single
        ``p[n] * q[n]`` for every row ``n``.

    Notes
    -----
    Not normalised (the product of unit quaternions is a unit quaternion up
    to rounding).  NaN entries give NaN rows.  Batches go through the
    compiled kernel when it is built (:data:`KERNEL` is ``"C"``), otherwise
    through the NumPy path; the two agree to rounding (a few 1e-16).

    Examples
    --------
    >>> import numpy as np
    >>> from rotations import batch
    >>> i, j = np.array([0., 1, 0, 0]), np.array([0., 0, 1, 0])
    >>> batch.multiply(i, j)        # i j = k
    array([0., 0., 0., 1.])
    >>> batch.multiply(j, i)        # j i = -k
    array([ 0.,  0.,  0., -1.])
    >>> batch.multiply(np.array([[1., 0, 0, 0], [0, 1, 0, 0]]), j)
    array([[0., 0., 1., 0.],
           [0., 0., 0., 1.]])
    """
    p = _quat(p, "p")
    q = _quat(q, "q")
    lead = _lead_shape([("p", p, 1), ("q", q, 1)])
    if lead is not None and len(lead) != 1:
        res = multiply(_flat(p, 1), _flat(q, 1))
        return _deliver(res.reshape(lead + (4,)), out)
    n = _rows([("p", p), ("q", q)])
    shape = (4,) if n is None else (n, 4)
    out = _out(out, shape)
    # Cayley--Dickson: since (y + z i) j = y j + z i j = y j + z k,
    #     q = w + x i + y j + z k = (w + x i) + (y + z i) j = a + b j
    # with complex a, b (in the plane 1, i).  Moving j past a complex number
    # conjugates it: j (c0 + c1 i) = c0 j + c1 j i = c0 j - c1 k
    # = (c0 - c1 i) j, i.e. j c = conj(c) j, and j j = -1.  Hence
    #     (a + b j)(c + d j) = a c + a d j + b j c + b j d j
    #                        = a c + a d j + b conj(c) j + b conj(d) j j
    #                        = (a c - b conj(d)) + (a d + b conj(c)) j.
    # A row (w, x, y, z) of float64 is, in memory, the pair (a, b) of
    # complex128: the NumPy path (_pair_product) makes seven complex ufunc
    # passes per block; the compiled kernel, when built, one pass over the
    # rows with the 16-term textbook product.  (Both are checked against the
    # textbook Quaternion product in tests/unit/test_batch.py.)
    if n is None:
        a, b = _scalar_pair(p)
        c, d = _scalar_pair(q)
        r0 = a * c - b * d.conjugate()
        r1 = a * d + b * c.conjugate()
        out[:] = (r0.real, r0.imag, r1.real, r1.imag)
        return out
    if _overlaps(out, p, q):
        # Rows of out are written before all rows of p and q are read.
        np.copyto(out, multiply(p, q))
        return out
    if _chamilton is not None and KERNEL == "C":
        _compiled_product(p, q, out)
    else:
        _pair_product(p, q, out, n)
    return out


def _compiled_product(p, q, out):
    """:func:`multiply` of batches by the compiled kernel, one pass in C.

    The kernel reads C-contiguous float64 rows: other layouts (views with a
    step, Fortran order) are copied first, and a non-contiguous ``out`` is
    written through a contiguous buffer.
    """
    target = out if out.flags.c_contiguous else np.empty(out.shape, dtype=_F8)
    _chamilton.multiply(np.ascontiguousarray(p), np.ascontiguousarray(q), target)
    if target is not out:
        np.copyto(out, target)


def _pair_product(p, q, out, n):
    """:func:`multiply` of batches in NumPy: complex pairs, in blocks.

    ``p`` and ``q`` are ``(n, 4)`` or ``(4,)``, ``out`` is ``(n, 4)`` and
    shares no memory with them.
    """
    m0 = min(BLOCK, n)
    u_buf = np.empty(m0, dtype=_C16)
    v_buf = np.empty(m0, dtype=_C16)
    p_buf = np.empty((m0, 4)) if p.ndim == 2 and p.strides[1] != 8 else None
    q_buf = np.empty((m0, 4)) if q.ndim == 2 and q.strides[1] != 8 else None
    direct = out.strides[1] == 8
    o_buf = None if direct else np.empty((m0, 4))
    if p.ndim == 1:
        a, b = _scalar_pair(p)
    if q.ndim == 1:
        c, d = _scalar_pair(q)
        c_bar, d_bar = c.conjugate(), d.conjugate()
    mul, sub, add, conj = np.multiply, np.subtract, np.add, np.conjugate
    # Seven passes per block (profile in benchmarks/bench.py's docstring):
    # the conjugates of c and d in one pass over the whole (m, 2) block of
    # q, written into the block of out (which they reach first: no extra
    # buffer in the cache), then 4 products and 2 sums.
    for s in range(0, n, BLOCK):
        e = min(s + BLOCK, n)
        m = e - s
        if p.ndim == 2:
            P = _cview(p[s:e], p_buf)
            a, b = P[:, 0], P[:, 1]
        O = out[s:e].view(_C16) if direct else o_buf[:m].view(_C16)
        o0, o1 = O[:, 0], O[:, 1]
        u, v = u_buf[:m], v_buf[:m]
        if q.ndim == 2:
            Q = _cview(q[s:e], q_buf)
            c, d = Q[:, 0], Q[:, 1]
            conj(Q, out=O)         # (conj(c), conj(d)), scratch
            mul(b, o1, out=u)      # b conj(d)
            mul(b, o0, out=v)      # b conj(c)
        else:
            mul(b, d_bar, out=u)
            mul(b, c_bar, out=v)
        mul(a, c, out=o0)
        sub(o0, u, out=o0)         # a c - b conj(d)
        mul(a, d, out=o1)
        add(o1, v, out=o1)         # a d + b conj(c)
        if not direct:
            np.copyto(out[s:e], o_buf[:m])


def conjugate(q, out=None):
    """Quaternion conjugate ``q* = w - x i - y j - z k``, row by row.

    For a unit quaternion the conjugate is the inverse: the opposite
    rotation.

    Parameters
    ----------
    q : array_like, shape (..., 4) or (4,)
        Quaternions ordered ``(w, x, y, z)``.
    out : ndarray, same shape as ``q``, optional
        Where to write the result (it may be ``q``).

    Returns
    -------
    ndarray, same shape as ``q``

    Examples
    --------
    >>> from rotations import batch
    >>> batch.conjugate([1., 2, 3, 4])
    array([ 1., -2., -3., -4.])
    """
    q = _quat(q, "q")
    if q.ndim > 2:
        return _deliver(conjugate(_flat(q, 1)).reshape(q.shape), out)
    out = _out(out, q.shape)
    if q.ndim == 1:
        out[:] = (q[0], -q[1], -q[2], -q[3])
        return out
    if out is not q and _overlaps(out, q):
        np.copyto(out, conjugate(q))
        return out
    # In the pair form q = a + b j the conjugate is conj(a) - b j: two
    # complex passes over the array instead of a (4,)-broadcast product.
    if q.strides[1] == 8 and out.strides[1] == 8:
        Q, O = q.view(_C16), out.view(_C16)
        np.conjugate(Q[:, 0], out=O[:, 0])
        np.negative(Q[:, 1], out=O[:, 1])
    else:
        np.copyto(out[:, 0], q[:, 0])
        np.negative(q[:, 1:], out=out[:, 1:])
    return out


def _sum_squares(a, out):
    """Row sums of squares of an ``(m, 4)`` block; ``a`` is overwritten."""
    np.multiply(a, a, out=a)
    np.add(a[:, 0], a[:, 1], out=out)
    np.add(out, a[:, 2], out=out)
    np.add(out, a[:, 3], out=out)
    return out


def _scale_rows(a, s, out):
    """``out = a * s[:, None]`` for an ``(m, 4)`` block, fast.

    A ``(m, 1)`` broadcast makes NumPy loop over rows of 4 entries; the
    weights repeated 4 times make it one contiguous pass (measured about
    2x faster including the repeat).
    """
    np.multiply(a, np.repeat(s, 4).reshape(-1, 4), out=out)
    return out


def normalize(q, out=None):
    """Unit quaternions ``q / |q|``, row by row.

    Parameters
    ----------
    q : array_like, shape (..., 4) or (4,)
        Quaternions ordered ``(w, x, y, z)``, none of them zero.
    out : ndarray, same shape as ``q``, optional
        Where to write the result (it may be ``q``).

    Returns
    -------
    ndarray, same shape as ``q``
        Each row divided by its Euclidean norm.  Very small or very large
        rows (norm below 1e-154 or above 1e154, where the squared norm
        would underflow or overflow) are rescaled first, so they are
        normalised accurately too.  A row containing NaN gives NaN, a row
        containing an infinity gives NaN.

    Raises
    ------
    ValueError
        If a row is the zero quaternion, which has no direction; the
        message names the (first) row.  (Rows are processed in blocks: when
        the error is raised, ``out`` may already hold some results.)

    Examples
    --------
    >>> from rotations import batch
    >>> batch.normalize([[0., 3, 0, 4], [2, 0, 0, 0]])
    array([[0. , 0.6, 0. , 0.8],
           [1. , 0. , 0. , 0. ]])
    """
    q = _quat(q, "q")
    if q.ndim > 2:
        return _deliver(normalize(_flat(q, 1)).reshape(q.shape), out)
    out = _out(out, q.shape)
    if q.ndim == 1:
        np.copyto(out, normalize(q[None, :])[0])
        return out
    n = q.shape[0]
    if _overlaps(out, q) and out is not q:
        np.copyto(out, normalize(q))
        return out
    m0 = min(BLOCK, n)
    sq_buf = np.empty((m0, 4))
    scale_buf = np.empty(m0)
    tiny, huge = np.finfo(_F8).tiny, np.finfo(_F8).max
    with np.errstate(over="ignore", under="ignore", divide="ignore", invalid="ignore"):
        for s in range(0, n, BLOCK):
            e = min(s + BLOCK, n)
            m = e - s
            blk, sq, scale = q[s:e], sq_buf[:m], scale_buf[:m]
            np.copyto(sq, blk)
            _sum_squares(sq, scale)
            # Rows whose squared norm is 0, subnormal or infinite (or NaN)
            # are redone below, divided first by their largest entry.
            bad = ~((scale >= tiny) & (scale <= huge))
            np.sqrt(scale, out=scale)
            np.divide(1.0, scale, out=scale)
            if not bad.any():
                _scale_rows(blk, scale, out[s:e])
                continue
            rows = np.flatnonzero(bad)
            sub = blk[rows]
            big = np.abs(sub).max(axis=1)
            if np.any(big == 0):
                first = s + int(rows[np.flatnonzero(big == 0)[0]])
                count = int(np.count_nonzero(~np.any(q, axis=1)))
                more = f" ({count} zero rows in all)" if count > 1 else ""
                raise ValueError(
                    f"row {first} of q is the zero quaternion, which has no "
                    f"direction and cannot be normalised{more}"
                )
            sub /= big[:, None]
            sub /= np.sqrt(np.einsum("ij,ij->i", sub, sub))[:, None]
            _scale_rows(blk, scale, out[s:e])
            out[s + rows] = sub
    return out


# ----------------------------------------------------------------------
# Rotating vectors, matrices
# ----------------------------------------------------------------------
def _matrix_one(q):
    """The 3x3 matrix of one quaternion (a ``(4,)`` array): the block code on one row."""
    return _to_matrix_rows(np.asarray(q, dtype=_F8).reshape(1, 4), np.empty((1, 3, 3)))[0]


def rotate(q, v, out=None):
    """Rotate vectors by unit quaternions: the vector part of ``q (0 + v) q*``.

    Parameters
    ----------
    q : array_like, shape (..., 4) or (4,)
        Unit quaternions ordered ``(w, x, y, z)`` (not normalised here).
    v : array_like, shape (..., 3) or (3,)
        The vectors.  Rows are paired: ``q[n]`` turns ``v[n]``; a single
        quaternion turns every vector, a single vector is turned by every
        quaternion.
    out : ndarray, shape (..., 3) or (3,), optional
        Where to write the result (it may be ``v``).

    Returns
    -------
    ndarray, shape (..., 3), or (3,) if both arguments are single
        The rotated vectors, ``to_matrix(q) @ v`` row by row.

    Notes
    -----
    With ``u`` the vector part of ``q``, the pairwise formula is
    ``v' = v + w t + u x t`` with ``t = 2 u x v`` (the expanded
    ``q (0 + v) q*`` for a unit quaternion: 18 multiplications and 12
    additions, against 32 and 24 for two general Hamilton products).  One
    quaternion applied to many vectors is first converted to a matrix,
    then applied with ``matmul`` (9 multiplications and 6 additions per
    vector): matrices are the faster way to *apply* a rotation,
    quaternions the faster way to *compose* them.  NaN entries give NaN
    rows.

    Examples
    --------
    >>> import numpy as np
    >>> from rotations import batch
    >>> quarter_z = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]
    >>> np.round(batch.rotate(quarter_z, [[1., 0, 0], [0, 1, 0]]), 12) + 0.0
    array([[ 0.,  1.,  0.],
           [-1.,  0.,  0.]])
    """
    q = _quat(q, "q")
    v = _vec(v, "v")
    lead = _lead_shape([("q", q, 1), ("v", v, 1)])
    if lead is not None and len(lead) != 1:
        res = rotate(_flat(q, 1), _flat(v, 1))
        return _deliver(res.reshape(lead + (3,)), out)
    n = _rows([("q", q), ("v", v)])
    shape = (3,) if n is None else (n, 3)
    out = _out(out, shape)
    if _overlaps(out, q, v):
        np.copyto(out, rotate(q, v))
        return out
    if q.ndim == 1:
        R = _matrix_one(q)
        if v.ndim == 1:
            np.copyto(out, R @ v)
        else:
            np.matmul(v, R.T, out=out)
        return out
    if v.ndim == 1:
        v = np.broadcast_to(v, (n, 3))
    m0 = min(BLOCK, n)
    tmp = np.empty((8, m0))
    mul, sub, add = np.multiply, np.subtract, np.add
    for s in range(0, n, BLOCK):
        e = min(s + BLOCK, n)
        m = e - s
        qb, vb, ob = q[s:e], v[s:e], out[s:e]
        w, x, y, z = qb[:, 0], qb[:, 1], qb[:, 2], qb[:, 3]
        v0, v1, v2 = vb[:, 0], vb[:, 1], vb[:, 2]
        t0, t1, t2, a, b, x2, y2, z2 = tmp[:, :m]
        mul(x, 2.0, out=x2)
        mul(y, 2.0, out=y2)
        mul(z, 2.0, out=z2)
        # t = 2 u x v
        mul(y2, v2, out=t0)
        mul(z2, v1, out=a)
        sub(t0, a, out=t0)
        mul(z2, v0, out=t1)
        mul(x2, v2, out=a)
        sub(t1, a, out=t1)
        mul(x2, v1, out=t2)
        mul(y2, v0, out=a)
        sub(t2, a, out=t2)
        # v' = v + w t + u x t, one component at a time: component k of
        # v is read before component k of out is written, so the order
        # is safe even for out = v (which is, however, routed above).
        mul(y, t2, out=a)
        mul(z, t1, out=b)
        sub(a, b, out=a)
        mul(w, t0, out=b)
        add(a, b, out=a)
        add(a, v0, out=ob[:, 0])
        mul(z, t0, out=a)
        mul(x, t2, out=b)
        sub(a, b, out=a)
        mul(w, t1, out=b)
        add(a, b, out=a)
        add(a, v1, out=ob[:, 1])
        mul(x, t1, out=a)
        mul(y, t0, out=b)
        sub(a, b, out=a)
        mul(w, t2, out=b)
        add(a, b, out=a)
        add(a, v2, out=ob[:, 2])
    return out


def to_matrix(q, out=None):
    """Rotation matrices of unit quaternions, ``R @ v == rotate(q, v)``.

    Parameters
    ----------
    q : array_like, shape (..., 4) or (4,)
        Unit quaternions ordered ``(w, x, y, z)``, any leading shape (not
        normalised here: a non-unit ``q`` gives ``|q|^2`` times the
        rotation matrix of ``q / |q|``).
    out : ndarray, shape (..., 3, 3) or (3, 3), optional
        Where to write the result.

    Returns
    -------
    ndarray, shape (..., 3, 3), or (3, 3) for a single quaternion

    Notes
    -----
    ``q`` and ``-q`` give the same matrix.  NaN entries give NaN matrices.
    The entries are written in the homogeneous form (see
    :func:`_to_matrix_rows`), exact where the mathematics has zeros.

    See Also
    --------
    rotations.Quaternion.to_matrix : the same matrix, one quaternion (or a
        batch) at a time, also for SymPy components.

    Examples
    --------
    >>> import numpy as np
    >>> from rotations import batch
    >>> quarter_z = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]
    >>> np.round(batch.to_matrix(quarter_z), 12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    >>> batch.to_matrix(batch.normalize([1., 0, 0, 1]))[0, 0]   # exactly 0
    np.float64(0.0)
    """
    q = _quat(q, "q")
    if q.ndim > 2:
        res = to_matrix(_flat(q, 1))
        return _deliver(res.reshape(q.shape[:-1] + (3, 3)), out)
    if q.ndim == 1:
        out = _out(out, (3, 3))
        np.copyto(out, _matrix_one(q))
        return out
    n = q.shape[0]
    out = _out(out, (n, 3, 3))
    if _overlaps(out, q):
        np.copyto(out, to_matrix(q))
        return out
    _to_matrix_rows(q, out)
    return out


def _to_matrix_rows(q, out):
    """:func:`to_matrix` of a checked ``(N, 4)`` array into ``out`` ``(N, 3, 3)``.

    The homogeneous form of the matrix, the one the textbook class uses::

        [[ww + xx - yy - zz, 2 (xy - wz),       2 (xz + wy)      ],
         [2 (xy + wz),       ww - xx + yy - zz, 2 (yz - wx)      ],
         [2 (xz - wy),       2 (yz + wx),       ww - xx - yy + zz]]

    Unlike ``1 - 2 (yy + zz)`` it does not assume ``|q| = 1`` to the last
    bit, and it gives exact zeros where they are due: for ``w = z`` (a
    quarter turn about z) ``ww - zz`` is exactly 0.  For a non-unit ``q``
    it is ``|q|^2`` times the rotation matrix.
    """
    n = q.shape[0]
    m0 = min(BLOCK, n)
    tmp = np.empty((13, m0))
    mul, sub, add = np.multiply, np.subtract, np.add
    for s in range(0, n, BLOCK):
        e = min(s + BLOCK, n)
        m = e - s
        qb, R = q[s:e], out[s:e]
        w, x, y, z = qb[:, 0], qb[:, 1], qb[:, 2], qb[:, 3]
        ww, xx, yy, zz, x2, y2, z2, xy, xz, yz, wx, wy, wz = tmp[:, :m]
        mul(w, w, out=ww)
        mul(x, x, out=xx)
        mul(y, y, out=yy)
        mul(z, z, out=zz)
        mul(x, 2.0, out=x2)
        mul(y, 2.0, out=y2)
        mul(z, 2.0, out=z2)
        mul(x, y2, out=xy)
        mul(x, z2, out=xz)
        mul(y, z2, out=yz)
        mul(w, x2, out=wx)
        mul(w, y2, out=wy)
        mul(w, z2, out=wz)
        # the diagonal from four sums: ww + xx, yy + zz, ww - xx, yy - zz
        add(ww, xx, out=x2)
        add(yy, zz, out=y2)
        sub(x2, y2, out=R[:, 0, 0])
        sub(ww, xx, out=x2)
        sub(yy, zz, out=y2)
        add(x2, y2, out=R[:, 1, 1])
        sub(x2, y2, out=R[:, 2, 2])
        sub(xy, wz, out=R[:, 0, 1])
        add(xy, wz, out=R[:, 1, 0])
        add(xz, wy, out=R[:, 0, 2])
        sub(xz, wy, out=R[:, 2, 0])
        sub(yz, wx, out=R[:, 1, 2])
        add(yz, wx, out=R[:, 2, 1])
    return out


def from_matrix(R, tol=1e-6, out=None):
    """Unit quaternions (``w >= 0``) of rotation matrices.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3) or (3, 3)
        Rotation matrices acting on column vectors.
    tol : float or None, optional
        Largest accepted entry of ``|R^T R - I|``; matrices with a negative
        determinant (reflections) and matrices with NaN or infinite entries
        are refused too.  ``None`` skips the check (faster; the result is
        meaningless for a matrix far from a rotation, and NaN entries give
        NaN rows).
    out : ndarray, shape (..., 4) or (4,), optional
        Where to write the result.

    Returns
    -------
    ndarray, shape (..., 4), or (4,) for a single matrix
        Ordered ``(w, x, y, z)``, ``w >= 0``.  For a half turn (``w = 0``)
        the largest of ``|x|, |y|, |z|`` is taken positive.

    Raises
    ------
    ValueError
        If ``R`` has the wrong shape, or (unless ``tol`` is None) a matrix
        is not a rotation; the message names the first such matrix.

    Notes
    -----
    Shepperd's method (Shepperd 1978, J. Guidance Control 1(3); Markley
    2008, "Unit quaternion from rotation matrix", J. Guidance Control Dyn.
    31(2)).  The symmetric matrix ``C = 4 q q^T`` can be read off ``R``:
    its diagonal is ``(1 + tr R, 1 + R00 - R11 - R22, 1 - R00 + R11 - R22,
    1 - R00 - R11 + R22)`` and its other entries are the sums and
    differences of symmetric entries of ``R`` (``C01 = R21 - R12``,
    ``C12 = R10 + R01``...).  Each row of ``C`` is ``4 q_k q``; the row of
    the largest diagonal entry (the largest of ``tr R, R00, R11, R22``,
    hence of ``|q_k|``, at least 1/2) is normalised.  No cancellation, and
    half turns (``w = 0``, where the trace formula alone fails) are exact.
    That row is then multiplied once more by ``C`` (a power step): for a
    matrix orthonormal only to ``delta`` (say 1e-7), the result is the
    quaternion of the *nearest* rotation (the polar factor of ``R``) to
    ``O(delta^2)``, not merely to ``O(delta)``: the dominant eigenvector of
    ``C`` is that quaternion (Bar-Itzhack 2000, J. Guidance Control Dyn.
    23(6)), and the other eigenvalues of ``C`` are ``O(delta)``.

    Examples
    --------
    >>> import numpy as np
    >>> from rotations import batch
    >>> batch.from_matrix(np.diag([1., -1, -1]))   # half turn about x
    array([0., 1., 0., 0.])
    """
    M = _real_array(R, "R")
    if M.ndim < 2 or M.shape[-2:] != (3, 3):
        raise ValueError(f"R must have shape (..., 3, 3) or (3, 3), got {M.shape}")
    if M.ndim > 3:
        res = from_matrix(M.reshape(-1, 3, 3), tol=tol)
        return _deliver(res.reshape(M.shape[:-2] + (4,)), out)
    single = M.ndim == 2
    out = _out(out, (4,) if single else (M.shape[0], 4))
    if single or _overlaps(out, M):
        np.copyto(out, _from_matrix(M.reshape(-1, 3, 3), tol, single=single))
    else:
        _from_matrix(M, tol, out)
    return out


def _from_matrix(M, tol, out=None, single=False):
    """:func:`from_matrix` on a checked ``(N, 3, 3)`` float64 array."""
    n = M.shape[0]
    if out is None:
        out = np.empty((n, 4))
    m0 = min(BLOCK, n)
    # Structure of arrays: row 3 i + j of S holds the entries R[:, i, j] of
    # a block, so every operation below runs on contiguous rows in cache.
    S_buf = np.empty((9, m0))
    C_buf = np.empty((4, 4, m0))
    W_buf = np.empty((3, 4, m0))
    G_buf = np.empty((4, m0))
    T_buf = np.empty((6, m0))
    B_buf = np.empty((5, m0), dtype=bool)
    mul, add, sub = np.multiply, np.add, np.subtract
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        for s in range(0, n, BLOCK):
            e = min(s + BLOCK, n)
            m = e - s
            S, C, G = S_buf[:, :m], C_buf[:, :, :m], G_buf[:, :m]
            T, B = T_buf[:, :m], B_buf[:, :m]
            np.copyto(S, M[s:e].reshape(m, 9).T)
            if tol is not None:
                _check_block(S, T, s, tol, single)
            r00, r01, r02, r10, r11, r12, r20, r21, r22 = S
            tr = T[0]
            add(r00, r11, out=tr)
            add(tr, r22, out=tr)
            # The diagonal of C, written as in the textbook class.
            add(tr, 1.0, out=C[0, 0])
            add(r00, 1.0, out=C[1, 1])
            sub(C[1, 1], r11, out=C[1, 1])
            sub(C[1, 1], r22, out=C[1, 1])
            sub(1.0, r00, out=C[2, 2])
            add(C[2, 2], r11, out=C[2, 2])
            sub(C[2, 2], r22, out=C[2, 2])
            sub(1.0, r00, out=C[3, 3])
            sub(C[3, 3], r11, out=C[3, 3])
            add(C[3, 3], r22, out=C[3, 3])
            sub(r21, r12, out=C[0, 1])
            sub(r02, r20, out=C[0, 2])
            sub(r10, r01, out=C[0, 3])
            add(r10, r01, out=C[1, 2])
            add(r02, r20, out=C[1, 3])
            add(r21, r12, out=C[2, 3])
            for i, j in ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)):
                np.copyto(C[j, i], C[i, j])
            # One-hot weights of the first largest of (tr, R00, R11, R22):
            # B[k] is first "R_kk beats every candidate before it", then
            # "candidate k wins".  B[4] is a scratch row.
            best = T[1]
            np.greater(r00, tr, out=B[1])
            np.maximum(r00, tr, out=best)
            np.greater(r11, best, out=B[2])
            np.maximum(r11, best, out=best)
            np.greater(r22, best, out=B[3])
            np.logical_not(B[3], out=B[4])
            np.logical_and(B[2], B[4], out=B[2])      # 2 wins: 2 and not 3
            np.logical_or(B[2], B[3], out=B[4])
            np.logical_not(B[4], out=B[4])            # neither 2 nor 3 wins
            np.logical_and(B[1], B[4], out=B[1])      # 1 wins
            np.logical_not(B[1], out=B[0])
            np.logical_and(B[0], B[4], out=B[0])      # 0 wins: none of 1, 2, 3
            np.copyto(G, B[:4])
            # q (times 4 q_k) = the chosen row of C, as a weighted sum of rows
            # (branch-free: NumPy's masked copies are slower than this).
            row, tmp, Q = W_buf[:, :, :m]
            mul(C[0], G[0], out=row)
            for k in (1, 2, 3):
                mul(C[k], G[k], out=tmp)
                add(row, tmp, out=row)
            # One power step, Q = C row.  For a rotation C = 4 q q^T; for a
            # matrix orthonormal to delta only, C = 4 q q^T + O(delta) whose
            # dominant eigenvector is the quaternion of the nearest rotation
            # (Bar-Itzhack 2000): the row is that eigenvector to O(delta), C
            # times the row to O(delta^2) (the other eigenvalues are O(delta)).
            for i in range(4):
                mul(C[i, 0], row[0], out=Q[i])
                for j in (1, 2, 3):
                    mul(C[i, j], row[j], out=tmp[0])
                    add(Q[i], tmp[0], out=Q[i])
            # normalise, with w >= 0 (w + 0.0 turns a -0.0 into +0.0)
            n2, sign = T[3], T[4]
            mul(Q[0], Q[0], out=n2)
            for k in (1, 2, 3):
                mul(Q[k], Q[k], out=sign)
                add(n2, sign, out=n2)
            np.sqrt(n2, out=n2)
            np.divide(1.0, n2, out=n2)
            add(Q[0], 0.0, out=sign)
            np.copysign(n2, sign, out=n2)
            mul(Q, n2, out=out[s:e].T)
    return out


def _check_block(S, T, start, tol, single):
    """Refuse the matrices of a block (rows of ``S``) that are not rotations."""

    def name(i):
        return "R" if single else f"R[{start + i}]"

    r00, r01, r02, r10, r11, r12, r20, r21, r22 = S
    err, a, b = T[0], T[1], T[2]
    mul = np.multiply
    # err = max |R^T R - I| over the six distinct entries of R^T R,
    # (R^T R)_ij = R0i R0j + R1i R1j + R2i R2j.
    first = True
    for i, j in ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)):
        mul(S[i], S[j], out=a)
        mul(S[3 + i], S[3 + j], out=b)
        np.add(a, b, out=a)
        mul(S[6 + i], S[6 + j], out=b)
        np.add(a, b, out=a)
        if i == j:
            np.subtract(a, 1.0, out=a)
        np.absolute(a, out=a)
        if first:
            np.copyto(err, a)
            first = False
        else:
            np.maximum(err, a, out=err)
    bad = ~(err <= tol)          # NaN entries give NaN errors: refused too
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        if not np.isfinite(S[:, i]).all():
            raise ValueError(f"{name(i)} has NaN or infinite entries")
        raise ValueError(
            f"{name(i)} is not a rotation matrix: R^T R differs from the "
            f"identity by {err[i]:.3g} (tolerance {tol:g}); use "
            f"rotations.orthonormalize first, or pass tol=None"
        )
    # det R = R00 (R11 R22 - R12 R21) - R01 (R10 R22 - R12 R20)
    #       + R02 (R10 R21 - R11 R20)
    det, c = T[0], T[3]
    np.multiply(r11, r22, out=a)
    np.multiply(r12, r21, out=b)
    np.subtract(a, b, out=a)
    np.multiply(r00, a, out=det)
    np.multiply(r10, r22, out=a)
    np.multiply(r12, r20, out=b)
    np.subtract(a, b, out=a)
    np.multiply(r01, a, out=c)
    np.subtract(det, c, out=det)
    np.multiply(r10, r21, out=a)
    np.multiply(r11, r20, out=b)
    np.subtract(a, b, out=a)
    np.multiply(r02, a, out=c)
    np.add(det, c, out=det)
    if np.any(det < 0):
        i = int(np.flatnonzero(det < 0)[0])
        raise ValueError(
            f"{name(i)} is not a rotation matrix: det = {det[i]:.3g} is "
            f"negative, a reflection (a rotation has det = +1)"
        )


# ----------------------------------------------------------------------
# Interpolation
# ----------------------------------------------------------------------
def slerp(q0, q1, t, out=None):
    """Spherical linear interpolation between unit quaternions, row by row.

    ``slerp(q0, q1, 0) = q0`` and ``slerp(q0, q1, 1) = +-q1``; in between,
    the rotation turns at constant angular speed along the shortest path.

    Parameters
    ----------
    q0, q1 : array_like, shape (..., 4) or (4,)
        Unit quaternions ordered ``(w, x, y, z)`` (not normalised here).
        Rows are paired; a single quaternion is broadcast.
    t : float or array_like, shape (...,)
        Interpolation parameter, one per row or one for all rows; values
        outside ``[0, 1]`` extrapolate along the same great circle.
    out : ndarray, shape (..., 4) or (4,), optional
        Where to write the result.

    Returns
    -------
    ndarray, shape (..., 4), or (4,) if all arguments are single
        ``(sin((1 - t) theta) q0 + sin(t theta) q1') / sin(theta)`` where
        ``q1' = +-q1`` is the sign of ``q1`` nearer to ``q0`` (the shortest
        path: ``q1`` and ``-q1`` are the same rotation) and ``theta`` the
        4-D angle between ``q0`` and ``q1'``, half the 3-D rotation angle
        between the two orientations.  At ``t = 1`` the result is ``q1'``,
        which may be ``-q1``.

    Notes
    -----
    The angle is computed as ``theta = 2 atan(|q0 - q1'| / |q0 + q1'|)``,
    accurate for tiny and for large angles (``arccos(q0 . q1)`` loses half
    the digits near 0), and ``q0 . q1 < 0`` is detected as
    ``|q0 - q1| > |q0 + q1|``.  The weights ``sin(t theta) / sin(theta)``
    are exact in float64 down to theta of order 1e-300; ``theta = 0``
    (``q0 = +-q1``) is replaced by 2e-150, where the weights are exactly
    ``1 - t`` and ``t``: no 0/0 and no NaN.  Two zero quaternions, or NaN
    entries, give NaN rows.

    See Also
    --------
    rotations.slerp : the textbook slerp (the one definition of the
        weights, on Quaternion objects, also symbolic; ``shortest=False``
        keeps the long way).  This tuned path is tested against it.

    Examples
    --------
    >>> import numpy as np
    >>> from rotations import batch
    >>> identity = [1., 0, 0, 0]
    >>> half_z = [0., 0, 0, 1]              # half turn about z
    >>> np.round(batch.slerp(identity, half_z, [0, 0.5, 1]), 12)
    array([[1.        , 0.        , 0.        , 0.        ],
           [0.70710678, 0.        , 0.        , 0.70710678],
           [0.        , 0.        , 0.        , 1.        ]])
    """
    q0 = _quat(q0, "q0")
    q1 = _quat(q1, "q1")
    t = _real_array(t, "t")
    lead = _lead_shape([("q0", q0, 1), ("q1", q1, 1), ("t", t, 0)])
    if lead is not None and len(lead) != 1:
        res = slerp(_flat(q0, 1), _flat(q1, 1), t.reshape(-1) if t.ndim else t)
        return _deliver(res.reshape(lead + (4,)), out)
    n = _rows([("q0", q0), ("q1", q1), ("t", t)])
    shape = (4,) if n is None else (n, 4)
    out = _out(out, shape)
    if n is None:
        np.copyto(out, slerp(q0[None], q1[None], t[None])[0])
        return out
    if _overlaps(out, q0, q1, t):
        np.copyto(out, slerp(q0, q1, t))
        return out
    if q0.ndim == 1:
        q0 = np.broadcast_to(q0, (n, 4))
    if q1.ndim == 1:
        q1 = np.broadcast_to(q1, (n, 4))
    scalar_t = t.ndim == 0
    if scalar_t:
        two_t, two_1mt = 2.0 * float(t), 2.0 - 2.0 * float(t)
    m0 = min(BLOCK, n)
    # Structure of arrays: a block of q0 (and of q1) is copied transposed,
    # (4, m), so that the per-row weights multiply contiguous rows.
    P_buf = np.empty((4, 4, m0))
    tmp = np.empty((5, m0))
    W_buf = np.empty((2, m0))
    mul, add, sub, div = np.multiply, np.add, np.subtract, np.divide
    with np.errstate(invalid="ignore", divide="ignore"):
        for s in range(0, n, BLOCK):
            e = min(s + BLOCK, n)
            m = e - s
            A, B, D, S = P_buf[:, :, :m]
            d2, s2, r, k, sign = tmp[:, :m]
            W = W_buf[:, :m]
            np.copyto(A, q0[s:e].T)
            np.copyto(B, q1[s:e].T)
            sub(A, B, out=D)
            add(A, B, out=S)
            mul(D, D, out=D)
            mul(S, S, out=S)
            add(D[0], D[1], out=d2)
            add(d2, D[2], out=d2)
            add(d2, D[3], out=d2)          # |q0 - q1|^2
            add(S[0], S[1], out=s2)
            add(s2, S[2], out=s2)
            add(s2, S[3], out=s2)          # |q0 + q1|^2
            # q0 . q1 < 0 (|q0 - q1| > |q0 + q1|): use -q1, the shorter way
            sub(s2, d2, out=sign)
            np.copysign(1.0, sign, out=sign)
            # r = tan(theta / 2) = |q0 - q1'| / |q0 + q1'| <= 1
            np.minimum(d2, s2, out=r)
            np.maximum(d2, s2, out=k)
            div(r, k, out=r)
            np.sqrt(r, out=r)
            np.maximum(r, _TINY_RATIO, out=r)
            # 1 / sin(theta) = (1 + r^2) / (2 r)
            mul(r, r, out=k)
            add(k, 1.0, out=k)
            div(k, r, out=k)
            mul(k, 0.5, out=k)
            np.arctan(r, out=r)            # theta / 2
            if scalar_t:
                mul(r, two_1mt, out=W[0])
                mul(r, two_t, out=W[1])
            else:
                tb = t[s:e]
                mul(tb, -2.0, out=W[0])
                add(W[0], 2.0, out=W[0])
                mul(W[0], r, out=W[0])     # (1 - t) theta
                mul(tb, 2.0, out=W[1])
                mul(W[1], r, out=W[1])     # t theta
            np.sin(W, out=W)
            mul(W, k, out=W)               # the two weights
            mul(W[1], sign, out=W[1])
            mul(A, W[0], out=A)
            mul(B, W[1], out=B)
            add(A, B, out=out[s:e].T)
    return out
