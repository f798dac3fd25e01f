"""Building blocks for exercise tests: compare, call, explain."""

from __future__ import annotations

import warnings
from contextlib import contextmanager

import numpy as np

from rotations._backend import is_symbolic
from rotations.quaternion import Quaternion, same_rotation

from ..i18n import _


class Mistake(Exception):
    """Raised by an exercise test; its message is the verdict shown to the learner."""


@contextmanager
def quiet(category=RuntimeWarning):
    """No NumPy floating-point warnings, nor warnings of ``category``, while a learner's code runs.

    The verdict says what went wrong; a warning printed above it would only
    repeat it (``Warning`` silences every warning, gimbal lock's included).
    """
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", category)
        yield


def describe_value(value):
    """Short, readable text for a value in a verdict."""
    if isinstance(value, Quaternion):
        return str(value)
    if isinstance(value, np.ndarray):
        text = np.array2string(value, precision=4, suppress_small=True, separator=", ")
        return " ".join(text.split())  # one line, even for a 2-D array
    if isinstance(value, (float, np.floating)):
        return f"{float(value):.6g}"
    if isinstance(value, np.integer):
        return str(int(value))
    text = repr(value) if not is_symbolic(value) else str(value)
    return text if len(text) <= 120 else text[:117] + "..."


def require_callable(answer, what=None):
    """Refuse an answer that is not callable (``what``: what was expected, "a function")."""
    if not callable(answer):
        raise Mistake(
            _("expected {what}, got {got} (of type {type})").format(
                what=_("a function") if what is None else what,
                got=describe_value(answer), type=type(answer).__name__)
        )


def require_quaternion(got, context):
    """Return ``got`` if it is a Quaternion, else a :class:`Mistake` saying what it is."""
    if not isinstance(got, Quaternion):
        raise Mistake(
            _("{context} should be a Quaternion, got {got} (of type {type})").format(
                context=context, got=describe_value(got), type=type(got).__name__)
        )
    return got


def call(func, *args, what=None):
    """Call the learner's function, turning its errors into a verdict.

    ``NotImplementedError`` passes through (it means "not answered yet").
    """
    require_callable(func)
    try:
        return func(*args)
    except NotImplementedError:
        raise
    except Mistake:
        raise
    except Exception as err:
        shown = what or "{}({})".format(
            getattr(func, "__name__", _("your function")),
            ", ".join(describe_value(a) for a in args),
        )
        raise Mistake(_("{call} raised {error}: {message}").format(
            call=shown, error=type(err).__name__, message=err)) from None


def _as_array(value):
    if isinstance(value, Quaternion):
        return value.as_array()
    if is_symbolic(value):
        return np.array(np.asarray(value.evalf() if hasattr(value, "evalf") else value),
                        dtype=float)
    return np.asarray(value, dtype=float)


def _expected_got(context, expected, got):
    return _("{context}: expected {expected}, got {got}").format(
        context=context, expected=describe_value(expected), got=describe_value(got))


def expect_close(got, expected, context, atol=1e-9):
    """Numbers, arrays or quaternions equal within ``atol``, else a :class:`Mistake`.

    ``context`` says on which input, e.g. ``"slerp(q, r, 0.5)"``.
    """
    if isinstance(expected, Quaternion):
        require_quaternion(got, context)
    try:
        g, e = _as_array(got), _as_array(expected)
    except (TypeError, ValueError):
        raise Mistake(
            _("{context}: expected {expected}, got {got}, which is not a number").format(
                context=context, expected=describe_value(expected), got=describe_value(got))
        ) from None
    if g.shape != e.shape:
        raise Mistake(
            _("{context}: expected shape {expected}, got shape {shape} ({got})").format(
                context=context, expected=e.shape, shape=g.shape, got=describe_value(got))
        )
    if np.any(np.isnan(g)) and not np.any(np.isnan(e)):
        raise Mistake(
            _("{context}: got NaN ({got}); expected {expected}").format(
                context=context, got=describe_value(got), expected=describe_value(expected))
        )
    if not np.allclose(g, e, atol=atol, rtol=0):
        raise Mistake(_expected_got(context, expected, got))


def expect_same_rotation(got, expected, context, atol=1e-9):
    """Quaternions equal up to sign (``q`` and ``-q`` are the same rotation).

    The test is :func:`rotations.same_rotation`, entry by entry in a batch.
    """
    require_quaternion(got, context)
    g, e = got.as_array(), _as_array(expected)
    if g.shape != np.shape(e) or not same_rotation(g, e, atol=atol):
        raise Mistake(
            _("{context}: expected {expected} (or its negative), got {got}").format(
                context=context, expected=describe_value(expected), got=describe_value(got))
        )


def expect_symbolic_equal(got, expected, context):
    """SymPy expressions or matrices equal after ``expand``/``simplify``."""
    import sympy

    try:
        diff = sympy.sympify(got) - sympy.sympify(expected)
    except (sympy.SympifyError, TypeError, ValueError):
        raise Mistake(
            _("{context}: expected an expression like {expected}, got {got}").format(
                context=context, expected=describe_value(expected), got=describe_value(got))
        ) from None
    if isinstance(diff, sympy.MatrixBase):
        zero = diff.applyfunc(lambda e: sympy.simplify(sympy.expand(e))).is_zero_matrix
    else:
        zero = sympy.simplify(sympy.expand(diff)) == 0
    if not zero:
        raise Mistake(_expected_got(context, expected, got))
