"""Tests of the fast batch layer :mod:`rotations.batch`.

Two oracles: the textbook class :class:`rotations.Quaternion` (the same
algebra written in components) and SciPy's ``Rotation`` / ``Slerp``, which
is scalar *last*: every conversion below is explicit.  All randomness is
seeded (NumPy generators with fixed seeds, Hypothesis derandomised); no
timings here (see ``benchmarks/bench.py``).
"""

from __future__ import annotations

import doctest
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.spatial.transform import Rotation, Slerp

from rotations import Quaternion, batch

# Every test runs with both implementations of batch.multiply (the compiled
# kernel and the NumPy path): see each_kernel in tests/conftest.py.
pytestmark = pytest.mark.usefixtures("each_kernel")

SETTINGS = settings(derandomize=True, deadline=None, max_examples=60)

ATOL = 1e-14


# ----------------------------------------------------------------------
# Helpers
# ----------------------------------------------------------------------
def unit(rng, n):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def to_scipy(q):
    """SciPy rotations of scalar-first quaternions (SciPy is scalar last)."""
    return Rotation.from_quat(np.asarray(q)[..., [1, 2, 3, 0]])


def from_scipy(r):
    """Scalar-first quaternions of SciPy rotations."""
    return r.as_quat()[..., [3, 0, 1, 2]]


def textbook(q):
    return Quaternion.from_array(q)


def same_rotation(a, b, atol=ATOL):
    """Rows of ``a`` equal rows of ``b`` up to the sign (q and -q)."""
    a, b = np.atleast_2d(a), np.atleast_2d(b)
    err = np.minimum(np.abs(a - b).max(axis=1), np.abs(a + b).max(axis=1))
    return bool(np.all(err <= atol))


def angle4(a, b):
    """4-D angle between unit quaternions, robust near 0."""
    return 2 * np.arctan2(
        np.linalg.norm(a - b, axis=-1), np.linalg.norm(a + b, axis=-1)
    )


def half_turn(axis):
    n = np.asarray(axis, dtype=float)
    n = n / np.linalg.norm(n)
    return 2 * np.outer(n, n) - np.eye(3)


@st.composite
def unit_batches(draw, max_rows=24):
    """(N, 4) unit quaternions: random, axis-aligned, half turns, signs."""
    n = draw(st.integers(1, max_rows))
    raw = draw(
        arrays(
            np.float64,
            (n, 4),
            elements=st.one_of(
                st.sampled_from([0.0, 1.0, -1.0, 0.5, -0.5]),
                st.floats(-1, 1, allow_nan=False, width=64),
            ),
        )
    )
    norms = np.linalg.norm(raw, axis=1)
    raw[norms < 1e-3] = (1.0, 0.0, 0.0, 0.0)
    return raw / np.linalg.norm(raw, axis=1, keepdims=True)


def layouts(a):
    """The same values as a C array, a strided view and a Fortran array."""
    a = np.asarray(a, dtype=float)
    wide = np.zeros((len(a), a.shape[1] + 3))
    wide[:, 1:-2] = a
    return {
        "C": np.ascontiguousarray(a),
        "step 2": np.repeat(a, 2, axis=0)[::2],
        "Fortran": np.asfortranarray(a),
        "negative step": np.ascontiguousarray(a[::-1])[::-1],
        "columns of a wider array": wide[:, 1:-2],
    }


# ----------------------------------------------------------------------
# The Cayley-Dickson identity and the product
# ----------------------------------------------------------------------
def test_cayley_dickson_identity_matches_textbook_product():
    """(a + b j)(c + d j) = (ac - b conj(d)) + (ad + b conj(c)) j, q = a + b j."""
    rng = np.random.default_rng(1)
    p, q = rng.normal(size=(50, 4)), rng.normal(size=(50, 4))
    a, b = p[:, 0] + 1j * p[:, 1], p[:, 2] + 1j * p[:, 3]
    c, d = q[:, 0] + 1j * q[:, 1], q[:, 2] + 1j * q[:, 3]
    first = a * c - b * np.conj(d)
    second = a * d + b * np.conj(c)
    pair = np.stack([first.real, first.imag, second.real, second.imag], axis=1)
    expected = (textbook(p) * textbook(q)).as_array()
    np.testing.assert_allclose(pair, expected, atol=1e-13)
    np.testing.assert_allclose(batch.multiply(p, q), expected, atol=1e-13)


def test_kernel_setting_chooses_the_implementation(each_kernel, monkeypatch):
    """batch.KERNEL decides which path multiply takes (a spy on the kernel)."""
    calls = []

    class Spy:
        @staticmethod
        def multiply(p, q, out):
            calls.append(p.shape)
            return real.multiply(p, q, out)

    real = batch._chamilton
    monkeypatch.setattr(batch, "_chamilton", Spy if real is not None else None)
    rng = np.random.default_rng(3)
    p, q = rng.normal(size=(7, 4)), rng.normal(size=(7, 4))
    result = batch.multiply(p, q)
    assert calls == ([(7, 4)] if each_kernel == "C" else [])
    np.testing.assert_allclose(result, (textbook(p) * textbook(q)).as_array(), atol=ATOL)


@pytest.mark.skipif(batch._chamilton is None, reason="the compiled kernel is not built")
@pytest.mark.parametrize("args, message", [
    ((np.ones((2, 4), np.float32), np.ones((2, 4)), np.empty((2, 4))),
     "p must hold float64 numbers (format 'd'), got format 'f'"),
    ((np.ones((2, 4)), np.ones(6), np.empty((2, 4))),
     "q must hold whole quaternions (4 numbers each), got 6 numbers"),
    ((np.ones((3, 4)), np.ones((2, 4)), np.empty((2, 4))),
     "p and q must have the rows of out (2) or be a single quaternion, got 3 and 2 rows"),
])
def test_compiled_kernel_refuses_what_it_cannot_read(args, message):
    """The kernel checks its buffers itself: no read past an array."""
    with pytest.raises(ValueError) as info:
        batch._chamilton.multiply(*args)
    assert str(info.value) == message


@pytest.mark.skipif(batch._chamilton is None, reason="the compiled kernel is not built")
def test_compiled_kernel_refuses_a_read_only_out_and_a_non_contiguous_one():
    out = np.empty((2, 4))
    out.flags.writeable = False
    with pytest.raises(ValueError, match="read-only"):
        batch._chamilton.multiply(np.ones((2, 4)), np.ones((2, 4)), out)
    with pytest.raises(ValueError, match="not C-contiguous"):
        batch._chamilton.multiply(np.ones((2, 4)), np.ones((2, 4)), np.empty((2, 8))[:, :4])


@pytest.mark.parametrize(
    ("left", "right", "product"),
    [
        ("i", "j", "k"), ("j", "k", "i"), ("k", "i", "j"),
        ("j", "i", "-k"), ("k", "j", "-i"), ("i", "k", "-j"),
        ("i", "i", "-1"), ("j", "j", "-1"), ("k", "k", "-1"), ("1", "i", "i"),
    ],
)
def test_multiplication_table(left, right, product):
    basis = {"1": [1.0, 0, 0, 0], "i": [0.0, 1, 0, 0], "j": [0.0, 0, 1, 0],
             "k": [0.0, 0, 0, 1]}
    sign = -1.0 if product.startswith("-") else 1.0
    expected = sign * np.array(basis[product.lstrip("-")])
    np.testing.assert_array_equal(batch.multiply(basis[left], basis[right]), expected)
    many = batch.multiply(np.tile(basis[left], (3, 1)), np.tile(basis[right], (3, 1)))
    np.testing.assert_array_equal(many, np.tile(expected, (3, 1)))


@SETTINGS
@given(unit_batches(), unit_batches())
def test_multiply_matches_textbook_and_scipy(p, q):
    n = min(len(p), len(q))
    p, q = p[:n], q[:n]
    result = batch.multiply(p, q)
    np.testing.assert_allclose(
        result, (textbook(p) * textbook(q)).as_array(), atol=ATOL
    )
    # SciPy: r1 * r2 is also "first r2, then r1".
    assert same_rotation(result, from_scipy(to_scipy(p) * to_scipy(q)), 1e-12)


def test_multiply_is_composition_first_q_then_p():
    rng = np.random.default_rng(2)
    p, q, v = unit(rng, 7), unit(rng, 7), rng.normal(size=(7, 3))
    np.testing.assert_allclose(
        batch.rotate(batch.multiply(p, q), v),
        batch.rotate(p, batch.rotate(q, v)),
        atol=1e-13,
    )


def test_multiply_broadcasts_a_single_quaternion():
    rng = np.random.default_rng(3)
    p, q = unit(rng, 5), unit(rng, 5)
    one = q[2]
    np.testing.assert_allclose(
        batch.multiply(p, one), (textbook(p) * textbook(one)).as_array(), atol=ATOL
    )
    np.testing.assert_allclose(
        batch.multiply(one, p), (textbook(one) * textbook(p)).as_array(), atol=ATOL
    )
    single = batch.multiply(p[0], one)
    assert single.shape == (4,)
    np.testing.assert_allclose(single, (textbook(p[0]) * textbook(one)).as_array(),
                               atol=ATOL)


def test_multiply_accepts_lists_and_integers():
    np.testing.assert_array_equal(
        batch.multiply([[0, 1, 0, 0]], [[0, 0, 1, 0]]), [[0.0, 0, 0, 1]]
    )


def test_conjugate_matches_textbook():
    rng = np.random.default_rng(4)
    q = rng.normal(size=(9, 4))
    np.testing.assert_array_equal(batch.conjugate(q), textbook(q).conjugate().as_array())
    np.testing.assert_array_equal(batch.conjugate(q[3]), textbook(q[3]).conjugate().as_array())
    # q q* = |q|^2
    np.testing.assert_allclose(
        batch.multiply(q, batch.conjugate(q))[:, 0], np.sum(q * q, axis=1), rtol=1e-14
    )


# ----------------------------------------------------------------------
# Normalisation
# ----------------------------------------------------------------------
def test_normalize_matches_textbook():
    rng = np.random.default_rng(5)
    q = rng.normal(size=(33, 4)) * rng.uniform(0.1, 10, size=(33, 1))
    np.testing.assert_allclose(
        batch.normalize(q), textbook(q).normalized().as_array(), atol=ATOL
    )
    np.testing.assert_allclose(batch.normalize(q[0]), q[0] / np.linalg.norm(q[0]),
                               atol=ATOL)


def test_normalize_tiny_and_huge_rows_accurately():
    q = np.array([[3e-200, 0, 0, 4e-200], [3e200, 0, 4e200, 0], [5e-320, 0, 0, 0],
                  [1.0, 1.0, 1.0, 1.0]])
    expected = np.array([[0.6, 0, 0, 0.8], [0.6, 0, 0.8, 0], [1.0, 0, 0, 0],
                         [0.5, 0.5, 0.5, 0.5]])
    np.testing.assert_allclose(batch.normalize(q), expected, atol=ATOL)


def test_normalize_zero_row_names_the_row():
    q = np.ones((20000, 4))
    q[17000] = 0.0
    with pytest.raises(ValueError, match=r"row 17000 of q is the zero quaternion"):
        batch.normalize(q)
    q[12] = 0.0
    with pytest.raises(ValueError, match=r"row 12 of q .*\(2 zero rows in all\)"):
        batch.normalize(q)
    with pytest.raises(ValueError, match=r"row 0 of q is the zero quaternion"):
        batch.normalize([0, 0, 0, 0])


def test_nan_propagates_to_its_row_only():
    rng = np.random.default_rng(6)
    q, q2, v = unit(rng, 4), unit(rng, 4), rng.normal(size=(4, 3))
    q[1, 2] = np.nan
    results = (
        batch.multiply(q, q2), batch.multiply(q2, q), batch.rotate(q, v),
        batch.normalize(q), batch.slerp(q, q2, 0.3), batch.slerp(q2, q, 0.3),
        batch.to_matrix(q).reshape(4, 9),
    )
    for result in results:
        assert np.isnan(result[1]).any()
        assert np.isfinite(np.delete(result, 1, axis=0)).all()


# ----------------------------------------------------------------------
# Rotating vectors and matrices
# ----------------------------------------------------------------------
@SETTINGS
@given(unit_batches(), st.integers(0, 2**32 - 1))
def test_rotate_matches_textbook_matrix_and_scipy(q, seed):
    v = np.random.default_rng(seed).normal(size=(len(q), 3))
    result = batch.rotate(q, v)
    np.testing.assert_allclose(result, textbook(q).rotate(v), atol=1e-13)
    np.testing.assert_allclose(
        result, np.einsum("nij,nj->ni", batch.to_matrix(q), v), atol=1e-13
    )
    np.testing.assert_allclose(result, to_scipy(q).apply(v), atol=1e-13)


def test_rotate_one_quaternion_many_vectors_and_back():
    rng = np.random.default_rng(7)
    q, v = unit(rng, 1)[0], rng.normal(size=(100, 3))
    np.testing.assert_allclose(batch.rotate(q, v), textbook(q).rotate(v), atol=1e-13)
    qs = unit(rng, 100)
    np.testing.assert_allclose(batch.rotate(qs, v[0]), textbook(qs).rotate(v[0]),
                               atol=1e-13)
    single = batch.rotate(q, v[0])
    assert single.shape == (3,)
    np.testing.assert_allclose(single, textbook(q).rotate(v[0]), atol=1e-13)


def test_quarter_turn_about_z_is_active():
    q = [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]
    np.testing.assert_allclose(batch.rotate(q, [1.0, 0, 0]), [0, 1, 0], atol=1e-15)
    np.testing.assert_allclose(batch.rotate([q], [[1.0, 0, 0]]), [[0, 1, 0]], atol=1e-15)


@SETTINGS
@given(unit_batches())
def test_to_matrix_matches_textbook_and_scipy(q):
    R = batch.to_matrix(q)
    np.testing.assert_allclose(R, textbook(q).to_matrix(), atol=ATOL)
    np.testing.assert_allclose(R, to_scipy(q).as_matrix(), atol=1e-13)
    np.testing.assert_allclose(batch.to_matrix(q[0]), R[0], atol=0)


@SETTINGS
@given(unit_batches())
def test_from_matrix_round_trip_and_oracles(q):
    R = batch.to_matrix(q)
    back = batch.from_matrix(R)
    assert np.all(back[:, 0] >= 0)
    assert same_rotation(back, q, 1e-13)
    np.testing.assert_allclose(back, Quaternion.from_matrix(R).as_array(), atol=1e-13)
    assert same_rotation(back, from_scipy(Rotation.from_matrix(R)), 1e-13)


@pytest.mark.parametrize(
    ("matrix", "expected"),
    [
        (np.diag([1.0, -1, -1]), [0.0, 1, 0, 0]),
        (np.diag([-1.0, 1, -1]), [0.0, 0, 1, 0]),
        (np.diag([-1.0, -1, 1]), [0.0, 0, 0, 1]),
        (np.eye(3), [1.0, 0, 0, 0]),
    ],
)
def test_from_matrix_is_exact_on_axis_half_turns(matrix, expected):
    np.testing.assert_array_equal(batch.from_matrix(matrix), expected)
    np.testing.assert_array_equal(batch.from_matrix(matrix[None]), [expected])


def test_from_matrix_half_turns_about_any_axis():
    rng = np.random.default_rng(8)
    axes = np.vstack([rng.normal(size=(20, 3)), [[1, 1, 0], [0, 1, -1], [1, 1, 1]]])
    R = np.array([half_turn(a) for a in axes])
    q = batch.from_matrix(R)
    np.testing.assert_array_equal(q[:, 0], 0.0)          # w = 0 exactly
    n = axes / np.linalg.norm(axes, axis=1, keepdims=True)
    assert same_rotation(q, np.column_stack([np.zeros(len(n)), n]), 1e-15)
    biggest = np.argmax(np.abs(q[:, 1:]), axis=1)
    assert np.all(q[np.arange(len(q)), 1 + biggest] > 0)
    assert same_rotation(q, from_scipy(Rotation.from_matrix(R)), 1e-15)
    np.testing.assert_allclose(q, Quaternion.from_matrix(R).as_array(), atol=1e-15)
    np.testing.assert_allclose(batch.to_matrix(q), R, atol=1e-15)


def test_from_matrix_refuses_non_rotations():
    with pytest.raises(ValueError, match=r"^R is not a rotation matrix: R\^T R "
                                         r"differs from the identity by 3 "):
        batch.from_matrix(2 * np.eye(3))
    with pytest.raises(ValueError, match=r"^R\[1\] is not a rotation matrix: .* by 3 "
                                         r"\(tolerance 1e-06\); use "
                                         r"rotations.orthonormalize first"):
        batch.from_matrix(np.stack([np.eye(3), 2 * np.eye(3)]))
    stack = np.stack([np.eye(3), np.eye(3), np.diag([1.0, 1, -1])])
    with pytest.raises(ValueError, match=r"R\[2\] is not a rotation matrix: det = -1 "
                                         r"is negative, a reflection"):
        batch.from_matrix(stack)
    nearly = np.eye(3) + 1e-9
    np.testing.assert_allclose(batch.from_matrix(nearly), [1.0, 0, 0, 0], atol=1e-9)
    with pytest.raises(ValueError, match=r"tolerance 1e-12"):
        batch.from_matrix(nearly, tol=1e-12)
    # tol=None skips the check
    assert batch.from_matrix(2 * np.eye(3), tol=None).shape == (4,)


def test_from_matrix_names_the_first_bad_matrix_of_a_long_batch():
    R = np.tile(np.eye(3), (3 * batch.BLOCK, 1, 1))
    R[batch.BLOCK + 5] *= 1.001
    R[2 * batch.BLOCK + 1, 2, 2] = -1.0
    with pytest.raises(ValueError, match=rf"^R\[{batch.BLOCK + 5}\] is not a rotation matrix: "
                                         r"R\^T R differs from the identity by 0.002 "):
        batch.from_matrix(R)
    R[batch.BLOCK + 5] = np.eye(3)
    with pytest.raises(ValueError, match=rf"^R\[{2 * batch.BLOCK + 1}\] is not a rotation "
                                         r"matrix: det = -1 is negative"):
        batch.from_matrix(R)


def test_from_matrix_non_finite_entries():
    R = np.stack([np.eye(3)] * 3)
    R[1, 0, 2] = np.nan
    with pytest.raises(ValueError, match=r"^R\[1\] has NaN or infinite entries"):
        batch.from_matrix(R)
    with pytest.raises(ValueError, match=r"^R has NaN or infinite entries"):
        batch.from_matrix(np.diag([1.0, np.inf, 1.0]))
    q = batch.from_matrix(R, tol=None)               # unchecked: NaN row
    assert np.isnan(q[1]).all()
    np.testing.assert_array_equal(q[[0, 2]], [[1.0, 0, 0, 0]] * 2)


# ----------------------------------------------------------------------
# Slerp
# ----------------------------------------------------------------------
def scipy_pairwise_slerp(q0, q1, t):
    r0, r1 = to_scipy(q0), to_scipy(q1)
    t = np.broadcast_to(np.asarray(t, dtype=float), (len(q0),))[:, None]
    return from_scipy(r0 * Rotation.from_rotvec(t * (r0.inv() * r1).as_rotvec()))


@SETTINGS
@given(unit_batches(), unit_batches(), st.floats(0, 1))
def test_slerp_matches_scipy_pairwise_formula(q0, q1, t):
    n = min(len(q0), len(q1))
    q0, q1 = q0[:n], q1[:n]
    result = batch.slerp(q0, q1, t)
    np.testing.assert_allclose(np.linalg.norm(result, axis=1), 1.0, atol=1e-15)
    # Exactly opposite orientations (a half turn apart) have two shortest
    # paths; compare the others only.
    ok = np.abs(np.sum(q0 * q1, axis=1)) > 1e-6
    assert same_rotation(result[ok], scipy_pairwise_slerp(q0, q1, t)[ok], 1e-12)


def test_slerp_endpoints_and_per_row_t():
    rng = np.random.default_rng(9)
    q0, q1 = unit(rng, 50), unit(rng, 50)
    np.testing.assert_allclose(batch.slerp(q0, q1, 0.0), q0, atol=1e-15)
    assert same_rotation(batch.slerp(q0, q1, 1.0), q1, 1e-15)
    t = rng.random(50)
    per_row = batch.slerp(q0, q1, t)
    one_by_one = np.array([batch.slerp(a, b, s) for a, b, s in zip(q0, q1, t, strict=True)])
    np.testing.assert_allclose(per_row, one_by_one, atol=1e-15)
    assert same_rotation(per_row, scipy_pairwise_slerp(q0, q1, t), 1e-12)


def test_slerp_matches_scipy_slerp_class_and_speed_is_constant():
    rng = np.random.default_rng(10)
    q0, q1 = unit(rng, 2)
    t = np.linspace(0, 1, 41)
    path = batch.slerp(q0, q1, t)              # single q0, q1, many t
    assert path.shape == (41, 4)
    scipy_path = from_scipy(Slerp([0, 1], to_scipy(np.stack([q0, q1])))(t))
    assert same_rotation(path, scipy_path, 1e-12)
    steps = angle4(path[1:], path[:-1])
    np.testing.assert_allclose(steps, steps.mean(), rtol=1e-10)
    # the angle from q0 grows linearly with t
    np.testing.assert_allclose(angle4(path, path[0]), t * angle4(path[-1], q0),
                               atol=1e-13)


def test_slerp_takes_the_shortest_path():
    rng = np.random.default_rng(11)
    q0, q1 = unit(rng, 30), unit(rng, 30)
    t = rng.random(30)
    a, b = batch.slerp(q0, q1, t), batch.slerp(q0, -q1, t)
    np.testing.assert_allclose(a, b, atol=1e-15)   # q1 and -q1: same rotation
    # The 4-D angle travelled never exceeds pi/2 (half a 3-D half turn).
    assert np.all(angle4(batch.slerp(q0, q1, 1.0), q0) <= np.pi / 2 + 1e-12)
    # The 3-D angle from q0 is t times the smallest angle between the ends.
    total = np.minimum(angle4(q0, q1), angle4(q0, -q1))
    np.testing.assert_allclose(angle4(a, q0), t * total, atol=1e-12)


@pytest.mark.parametrize("theta", [0.0, 1e-300, 1e-150, 1e-12, 1e-9, 1e-5, 0.1])
def test_slerp_small_angles_are_finite_and_accurate(theta):
    rng = np.random.default_rng(12)
    q0 = unit(rng, 8)
    axis = rng.normal(size=(8, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    # q1 = q0 exp(theta n): theta is the 4-D angle between q0 and q1.
    step = np.column_stack([np.full(8, np.cos(theta)), np.sin(theta) * axis])
    q1 = batch.multiply(q0, step)
    t = np.linspace(0, 1, 8)
    result = batch.slerp(q0, q1, t)
    assert np.isfinite(result).all()
    expected = batch.multiply(
        q0, np.column_stack([np.cos(t * theta), np.sin(t * theta)[:, None] * axis])
    )
    np.testing.assert_allclose(result, expected, atol=2e-16 * 4)
    np.testing.assert_allclose(batch.slerp(q0, -q1, t), expected, atol=2e-16 * 4)


def test_slerp_of_equal_and_opposite_quaternions():
    rng = np.random.default_rng(13)
    q = unit(rng, 5)
    for t in (0.0, 0.25, 1.0, np.linspace(0, 1, 5)):
        np.testing.assert_array_equal(np.isfinite(batch.slerp(q, q, t)), True)
        np.testing.assert_allclose(batch.slerp(q, q, t), q, atol=1e-15)
        np.testing.assert_allclose(batch.slerp(q, -q, t), q, atol=1e-15)


def test_slerp_all_single_and_extrapolation():
    q0 = np.array([1.0, 0, 0, 0])
    q1 = np.array([np.cos(0.5), 0, 0, np.sin(0.5)])
    mid = batch.slerp(q0, q1, 0.5)
    assert mid.shape == (4,)
    np.testing.assert_allclose(mid, [np.cos(0.25), 0, 0, np.sin(0.25)], atol=1e-16)
    np.testing.assert_allclose(batch.slerp(q0, q1, 2.0), [np.cos(1), 0, 0, np.sin(1)],
                               atol=1e-15)


# ----------------------------------------------------------------------
# Layouts, sizes, out=
# ----------------------------------------------------------------------
def all_functions(q2, v, t):
    """Every function, as a function of one quaternion batch argument."""
    return {
        "multiply": lambda a: batch.multiply(a, q2),
        "multiply (right)": lambda a: batch.multiply(q2, a),
        "conjugate": batch.conjugate,
        "normalize": batch.normalize,
        "rotate": lambda a: batch.rotate(a, v),
        "to_matrix": batch.to_matrix,
        "slerp": lambda a: batch.slerp(a, q2, t),
        "slerp (right)": lambda a: batch.slerp(q2, a, t),
    }


@pytest.mark.parametrize("n", [1, 2, 5, batch.BLOCK + 3])
def test_non_contiguous_inputs_give_identical_results(n):
    rng = np.random.default_rng(14)
    q, q2, v, t = unit(rng, n), unit(rng, n), rng.normal(size=(n, 3)), rng.random(n)
    for name, f in all_functions(q2, v, t).items():
        expected = f(q)
        for layout, a in layouts(q).items():
            np.testing.assert_array_equal(f(a), expected, err_msg=f"{name}, {layout}")
    for layout, a in layouts(v).items():
        np.testing.assert_array_equal(batch.rotate(q, a), batch.rotate(q, v), layout)
    R = batch.to_matrix(q)
    matrix_layouts = {
        "C": R,
        "Fortran": np.asfortranarray(R),
        "transposed in memory": R.transpose(0, 2, 1).copy().transpose(0, 2, 1),
        "step 2": np.repeat(R, 2, axis=0)[::2],
    }
    for layout, a in matrix_layouts.items():
        np.testing.assert_array_equal(batch.from_matrix(a), batch.from_matrix(R), layout)


@pytest.mark.parametrize("n", [1, batch.BLOCK - 1, batch.BLOCK, 2 * batch.BLOCK + 1])
def test_sizes_around_the_block_size(n):
    rng = np.random.default_rng(15)
    p, q, v, t = unit(rng, n), unit(rng, n), rng.normal(size=(n, 3)), rng.random(n)
    tp, tq = textbook(p), textbook(q)
    np.testing.assert_allclose(batch.multiply(p, q), (tp * tq).as_array(), atol=ATOL)
    np.testing.assert_allclose(batch.rotate(p, v), tp.rotate(v), atol=1e-13)
    np.testing.assert_allclose(batch.to_matrix(p), tp.to_matrix(), atol=ATOL)
    np.testing.assert_allclose(batch.normalize(2 * p), p, atol=ATOL)
    assert same_rotation(batch.from_matrix(batch.to_matrix(p)), p, 1e-13)
    s = batch.slerp(p, q, t)
    np.testing.assert_allclose(np.linalg.norm(s, axis=1), 1, atol=1e-15)
    # the last row, in the last (short) block, equals the one-row result
    np.testing.assert_allclose(s[-1], batch.slerp(p[-1], q[-1], t[-1]), atol=1e-16)
    f = np.asfortranarray
    np.testing.assert_array_equal(batch.multiply(f(p), f(q)), batch.multiply(p, q))


def test_empty_batches():
    empty = np.empty((0, 4))
    assert batch.multiply(empty, empty).shape == (0, 4)
    assert batch.multiply(empty, [1.0, 0, 0, 0]).shape == (0, 4)
    assert batch.rotate(empty, np.empty((0, 3))).shape == (0, 3)
    assert batch.to_matrix(empty).shape == (0, 3, 3)
    assert batch.from_matrix(np.empty((0, 3, 3))).shape == (0, 4)
    assert batch.normalize(empty).shape == (0, 4)
    assert batch.slerp(empty, empty, 0.5).shape == (0, 4)


def test_out_arguments():
    rng = np.random.default_rng(16)
    p, q, v, t = unit(rng, 6), unit(rng, 6), rng.normal(size=(6, 3)), rng.random(6)
    cases = [
        (batch.multiply, (p, q), (6, 4)),
        (batch.conjugate, (p,), (6, 4)),
        (batch.normalize, (2 * p,), (6, 4)),
        (batch.rotate, (p, v), (6, 3)),
        (batch.rotate, (p[0], v), (6, 3)),
        (batch.to_matrix, (p,), (6, 3, 3)),
        (batch.from_matrix, (batch.to_matrix(p),), (6, 4)),
        (batch.slerp, (p, q, t), (6, 4)),
    ]
    for f, args, shape in cases:
        expected = f(*args)
        for out in (np.empty(shape), np.asfortranarray(np.empty(shape)),
                    np.empty((2 * shape[0],) + shape[1:])[::2]):
            assert f(*args, out=out) is out
            np.testing.assert_array_equal(out, expected, err_msg=f.__name__)


def test_out_may_be_an_input():
    rng = np.random.default_rng(17)
    p, q, v, t = unit(rng, 6), unit(rng, 6), rng.normal(size=(6, 3)), rng.random(6)
    for f, args, k in [
        (batch.multiply, (p, q), 0), (batch.multiply, (p, q), 1),
        (batch.conjugate, (p,), 0), (batch.normalize, (3 * p,), 0),
        (batch.rotate, (p, v), 1), (batch.slerp, (p, q, t), 0),
        (batch.slerp, (p, q, t), 1),
    ]:
        args = [a.copy() for a in args]
        expected = f(*args)
        f(*args, out=args[k])
        np.testing.assert_array_equal(args[k], expected, err_msg=f.__name__)


# ----------------------------------------------------------------------
# Errors
# ----------------------------------------------------------------------
@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: batch.multiply(np.ones((5, 3)), np.ones((5, 4))),
         r"p must have shape \(\.\.\., 4\) or \(4,\), ordered \(w, x, y, z\), got \(5, 3\)"),
        (lambda: batch.multiply(np.ones((5, 4)), np.ones(3)),
         r"q must have shape \(\.\.\., 4\) or \(4,\), ordered \(w, x, y, z\), got \(3,\)"),
        (lambda: batch.multiply(np.ones((5, 4)), np.ones((2, 5, 4))),
         r"p and q must have the same leading shape \(or one of them be a single "
         r"value\), got shapes \(5, 4\) and \(2, 5, 4\)"),
        (lambda: batch.multiply(np.ones((5, 4)), np.ones((3, 4))),
         r"p and q must have the same leading shape .*got shapes \(5, 4\) and \(3, 4\)"),
        (lambda: batch.conjugate(np.ones((4, 4, 1))),
         r"q must have shape .* got \(4, 4, 1\)"),
        (lambda: batch.normalize(5.0), r"q must have shape .* got \(\)"),
        (lambda: batch.rotate(np.ones((5, 4)), np.ones((5, 4))),
         r"v must have shape \(\.\.\., 3\) or \(3,\), got \(5, 4\)"),
        (lambda: batch.rotate(np.ones((5, 3)), np.ones((5, 3))),
         r"q must have shape \(\.\.\., 4\) or \(4,\), ordered \(w, x, y, z\), got \(5, 3\)"),
        (lambda: batch.rotate(np.ones((5, 4)), np.ones((6, 3))),
         r"q and v must have the same leading shape .*\(5, 4\) and \(6, 3\)"),
        (lambda: batch.to_matrix(np.ones((4, 3))), r"q must have shape .* got \(4, 3\)"),
        (lambda: batch.from_matrix(np.ones((4, 4))),
         r"R must have shape \(\.\.\., 3, 3\) or \(3, 3\), got \(4, 4\)"),
        (lambda: batch.from_matrix(np.ones((2, 3, 4))),
         r"R must have shape .* got \(2, 3, 4\)"),
        (lambda: batch.slerp(np.ones((5, 4)), np.ones((5, 3)), 0.5),
         r"q1 must have shape .* got \(5, 3\)"),
        (lambda: batch.slerp(np.ones((5, 4)), np.ones((5, 4)), np.ones(4)),
         r"q0 and t must have the same leading shape .*\(5, 4\) and \(4,\)"),
        (lambda: batch.slerp(np.ones((5, 4)), np.ones((5, 4)), np.ones((5, 1))),
         r"q0 and t must have the same leading shape .*\(5, 4\) and \(5, 1\)"),
        (lambda: batch.multiply(np.ones((5, 4)), np.ones((5, 4)), out=np.empty((5, 3))),
         r"out must be a float64 array of shape \(5, 4\), got a float64 array of "
         r"shape \(5, 3\)"),
        (lambda: batch.to_matrix(np.ones((2, 4)), out=np.empty((2, 3, 3), np.float32)),
         r"out must be a float64 array of shape \(2, 3, 3\), got a float32"),
        (lambda: batch.rotate(np.ones(4), np.ones(3), out=np.empty(3)[None]),
         r"out must be a float64 array of shape \(3,\)"),
    ],
)
def test_shape_errors_state_expected_and_received_shapes(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_read_only_out_and_bad_types():
    out = np.empty((2, 4))
    out.flags.writeable = False
    with pytest.raises(ValueError, match=r"out must be writable"):
        batch.conjugate(np.ones((2, 4)), out=out)
    with pytest.raises(TypeError, match=r"out must be a NumPy array, got list"):
        batch.conjugate(np.ones((2, 4)), out=[0.0] * 4)
    with pytest.raises(TypeError, match=r"q must be an array of real numbers, got "
                                        r"dtype complex128"):
        batch.normalize(np.ones((2, 4), dtype=complex))
    with pytest.raises(TypeError, match=r"dtype bool"):
        batch.to_matrix(np.ones((2, 4), dtype=bool))
    with pytest.raises(TypeError, match=r"dtype object \(for symbolic work use "
                                        r"rotations.Quaternion\)"):
        batch.conjugate(np.array([1, 0, 0, None]))


# ----------------------------------------------------------------------
# Documentation and import cost
# ----------------------------------------------------------------------
def test_docstring_examples():
    result = doctest.testmod(batch, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted >= 8
    assert result.failed == 0


def test_import_batch_loads_numpy_only():
    code = (
        "import sys, rotations.batch; "
        "print(sorted(m for m in ('sympy', 'matplotlib', 'scipy') if m in sys.modules))"
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    assert res.stdout.strip() == "[]"
