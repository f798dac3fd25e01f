"""The batch contract of issue 13: exact matrices, any leading shape, NaN and float32.

Also the slerp weights' one definition: ``batch.slerp``'s tuned path (tan of
the half angle, in place) against :func:`rotations.slerp` (sine ratios).
"""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.spatial.transform import Rotation

from rotations import Quaternion, batch, slerp

# Every test runs with both implementations of batch.multiply (the compiled
# kernel and the NumPy path): see each_kernel in tests/conftest.py.
pytestmark = pytest.mark.usefixtures("each_kernel")

QUARTER_Z = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]


def test_to_matrix_exact_zeros_like_scipy():
    """SciPy's test_as_matrix_single_nd_quaternion: scalar-last [0, 0, 1, 1]."""
    q = batch.normalize([1.0, 0, 0, 1])            # (w, x, y, z) = (1, 0, 0, 1) / sqrt 2
    assert_allclose(batch.to_matrix(q), QUARTER_Z, atol=1e-16)
    assert_allclose(batch.to_matrix(q[None])[0], QUARTER_Z, atol=1e-16)
    assert_allclose(batch.to_matrix(np.tile(q, (3, 2, 1))), np.tile(QUARTER_Z, (3, 2, 1, 1)),
                    atol=1e-16)
    ref = Rotation.from_quat([0, 0, 1, 1]).as_matrix()
    assert_allclose(ref, QUARTER_Z, atol=1e-16)      # the oracle agrees


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_to_matrix_exact_zeros_for_quarter_and_half_turns(axis):
    e = np.zeros(4)
    e[0], e[1 + axis] = 1.0, 1.0
    for q in (batch.normalize(e), np.eye(4)[1 + axis]):
        R = batch.to_matrix(q)
        ref = Rotation.from_quat(np.roll(q, -1)).as_matrix()
        zeros = np.abs(ref) < 0.5
        assert np.all(R[zeros] == 0.0)
        assert_allclose(R, ref, atol=1e-16)


def test_to_matrix_matches_the_class_on_random_batches():
    rng = np.random.default_rng(3)
    q = rng.normal(size=(500, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    ours = batch.to_matrix(q)
    ref = Quaternion.from_array(q).to_matrix()
    assert_allclose(ours, ref, atol=4e-16)


def test_to_matrix_of_a_non_unit_quaternion_is_a_scaled_rotation():
    q = np.array([2.0, 1.0, -1.0, 3.0])
    R = batch.to_matrix(q)
    assert_allclose(R, q @ q * batch.to_matrix(q / np.linalg.norm(q)), atol=1e-13)


@pytest.mark.parametrize("lead", [(2, 3), (1, 1, 5), (4, 1)])
def test_any_leading_shape(lead):
    rng = np.random.default_rng(0)
    p = batch.normalize(rng.normal(size=lead + (4,)))
    q = batch.normalize(rng.normal(size=lead + (4,)))
    v = rng.normal(size=lead + (3,))
    t = rng.random(lead)
    flat = (-1, 4)

    def back(x, tail):
        return x.reshape(lead + tail)

    assert p.shape == lead + (4,)
    assert np.array_equal(batch.multiply(p, q),
                          back(batch.multiply(p.reshape(flat), q.reshape(flat)), (4,)))
    assert np.array_equal(batch.multiply(p, q[(0,) * len(lead)]),
                          back(batch.multiply(p.reshape(flat), q[(0,) * len(lead)]), (4,)))
    assert np.array_equal(batch.conjugate(p), back(batch.conjugate(p.reshape(flat)), (4,)))
    assert np.array_equal(batch.rotate(p, v),
                          back(batch.rotate(p.reshape(flat), v.reshape(-1, 3)), (3,)))
    R = batch.to_matrix(p)
    assert R.shape == lead + (3, 3)
    assert np.array_equal(R, back(batch.to_matrix(p.reshape(flat)), (3, 3)))
    assert_allclose(np.abs(np.sum(batch.from_matrix(R) * p, axis=-1)), 1.0, atol=1e-12)
    assert np.array_equal(batch.slerp(p, q, t),
                          back(batch.slerp(p.reshape(flat), q.reshape(flat), t.ravel()), (4,)))
    out = np.empty(lead + (4,))
    assert batch.multiply(p, q, out=out) is out
    assert np.array_equal(out, batch.multiply(p, q))


def test_wrong_leading_shapes_are_named():
    with pytest.raises(ValueError, match=r"p and q must have the same leading shape \(or one "
                                         r"of them be a single value\), got shapes \(2, 3, 4\) "
                                         r"and \(3, 2, 4\)"):
        batch.multiply(np.ones((2, 3, 4)), np.ones((3, 2, 4)))
    with pytest.raises(ValueError, match=r"q must have shape \(\.\.\., 4\) or \(4,\), ordered "
                                         r"\(w, x, y, z\), got \(2, 3, 5\)"):
        batch.to_matrix(np.ones((2, 3, 5)))
    with pytest.raises(ValueError, match=r"q0 and t must have the same leading shape .*"
                                         r"\(2, 3, 4\) and \(3,\)"):
        batch.slerp(np.ones((2, 3, 4)), np.ones(4), np.ones(3))
    with pytest.raises(ValueError, match=r"out must be a float64 array of shape \(2, 3, 4\)"):
        batch.multiply(np.ones((2, 3, 4)), np.ones(4), out=np.empty((6, 4)))


def test_nan_policy_documented_propagation():
    """NaN rows give NaN rows, and no other row changes (the module docstring)."""
    rng = np.random.default_rng(1)
    p = batch.normalize(rng.normal(size=(6, 4)))
    q = batch.normalize(rng.normal(size=(6, 4)))
    v = rng.normal(size=(6, 3))
    bad = p.copy()
    bad[2, 1] = np.nan
    t = np.full(6, 0.3)
    for f, args_good, args_bad in [
        (batch.multiply, (p, q), (bad, q)),
        (batch.rotate, (p, v), (bad, v)),
        (batch.to_matrix, (p,), (bad,)),
        (batch.slerp, (p, q, t), (bad, q, t)),
        (batch.normalize, (p,), (bad,)),
        (batch.conjugate, (p,), (bad,)),
    ]:
        good, res = f(*args_good), f(*args_bad)
        assert np.isnan(res[2]).any(), f.__name__
        keep = np.arange(6) != 2
        assert np.array_equal(res[keep], good[keep]), f.__name__
    with pytest.raises(ValueError, match=r"R\[2\] has NaN or infinite entries"):
        batch.from_matrix(batch.to_matrix(bad))


def test_float32_is_promoted_to_float64():
    """Documented: computed and returned in float64."""
    rng = np.random.default_rng(2)
    p32 = batch.normalize(rng.normal(size=(5, 4))).astype(np.float32)
    q32 = batch.normalize(rng.normal(size=(5, 4))).astype(np.float32)
    v32 = rng.normal(size=(5, 3)).astype(np.float32)
    p64, q64 = p32.astype(np.float64), q32.astype(np.float64)
    cases = [
        (batch.multiply(p32, q32), batch.multiply(p64, q64)),
        (batch.rotate(p32, v32), batch.rotate(p64, v32.astype(np.float64))),
        (batch.to_matrix(p32), batch.to_matrix(p64)),
        (batch.slerp(p32, q32, np.float32(0.25)), batch.slerp(p64, q64, 0.25)),
        (batch.normalize(p32), batch.normalize(p64)),
        (batch.from_matrix(batch.to_matrix(p32).astype(np.float32)),
         batch.from_matrix(batch.to_matrix(p32).astype(np.float32).astype(np.float64))),
    ]
    for got, expected in cases:
        assert got.dtype == np.float64
        assert np.array_equal(got, expected)
    with pytest.raises(ValueError, match="out must be a float64 array"):
        batch.multiply(p32, q32, out=np.empty((5, 4), np.float32))


def test_batch_slerp_against_the_one_definition_of_the_weights():
    """batch.slerp's tan-half-angle weights against rotations.slerp's sine ratios."""
    rng = np.random.default_rng(4)
    q0 = batch.normalize(rng.normal(size=(400, 4)))
    # angles from 1e-9 to nearly a half turn in 4-D
    axis = batch.normalize(np.c_[np.zeros(400), rng.normal(size=(400, 3))])
    half = np.geomspace(1e-9, np.pi / 2 - 1e-6, 400)
    step = np.c_[np.cos(half), np.sin(half)[:, None] * axis[:, 1:]]
    q1 = batch.multiply(step, q0)
    q1[::3] *= -1                                   # the sign flip on a third of them
    t = rng.uniform(-0.5, 1.5, 400)                 # extrapolation too
    ours = batch.slerp(q0, q1, t)
    ref = slerp(Quaternion.from_array(q0), Quaternion.from_array(q1), t).as_array()
    assert_allclose(ours, ref, atol=2e-15, rtol=0)


def test_from_matrix_of_a_nearly_orthonormal_matrix_is_the_nearest_rotation():
    """Issue 13.2: input orthonormal to 7 digits gives the nearest rotation to 1e-8."""
    rng = np.random.default_rng(5)
    q = batch.normalize(rng.normal(size=(500, 4)))
    R = batch.to_matrix(q) + rng.normal(scale=1e-7, size=(500, 3, 3))
    U, _, Vt = np.linalg.svd(R)
    nearest = U @ Vt                                # the polar factor (det > 0 here)
    assert np.all(np.linalg.det(nearest) > 0)
    got = batch.from_matrix(R)
    ref = batch.from_matrix(nearest)
    err = np.minimum(np.abs(got - ref).max(axis=1), np.abs(got + ref).max(axis=1))
    assert err.max() < 1e-8
    # Shepperd's row alone is only O(1e-7) away: the refinement is what passes
    assert np.abs(batch.to_matrix(got) - nearest).max() < 1e-8
    assert np.abs(R - nearest).max() > 1e-7
