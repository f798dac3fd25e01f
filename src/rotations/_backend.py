"""Pick NumPy or SymPy functions by the type of the values they act on.

The textbook classes of this package are written once, in components.  A
component may be a Python number, a NumPy array (a batch) or a SymPy
expression.  Transcendental functions (``sqrt``, ``sin``, ``atan2``...) must
come from SymPy when any input is symbolic and from NumPy otherwise.

SymPy is never imported here: a value is symbolic only if SymPy is already
loaded and the value is a SymPy object, so ``import rotations`` stays cheap.
"""

from __future__ import annotations

import sys
from types import SimpleNamespace

import numpy as np

_NUMERIC = SimpleNamespace(
    sqrt=np.sqrt,
    sin=np.sin,
    cos=np.cos,
    atan2=np.arctan2,
    acos=np.arccos,
    exp=np.exp,
    log=np.log,
    pi=np.pi,
    symbolic=False,
)

_SYMBOLIC = None


def _symbolic_namespace():
    global _SYMBOLIC
    if _SYMBOLIC is None:
        import sympy

        _SYMBOLIC = SimpleNamespace(
            sqrt=sympy.sqrt,
            sin=sympy.sin,
            cos=sympy.cos,
            atan2=sympy.atan2,
            acos=sympy.acos,
            exp=sympy.exp,
            log=sympy.log,
            pi=sympy.pi,
            symbolic=True,
        )
    return _SYMBOLIC


def is_symbolic(*values) -> bool:
    """True if any of ``values`` is a SymPy object (never imports SymPy)."""
    sympy = sys.modules.get("sympy")
    if sympy is None:
        return False
    basic = (sympy.Basic, sympy.MatrixBase)
    return any(isinstance(v, basic) for v in values)


def functions(*values):
    """The namespace of math functions suited to ``values``."""
    return _symbolic_namespace() if is_symbolic(*values) else _NUMERIC
