"""One call at the top of every notebook: ``from rotations_course.notebook import setup; setup()``.

It makes the notebooks' outputs short and reproducible:

* warnings print as ``GimbalLockWarning: message`` (no file path, which would
  differ from machine to machine), every time they occur;
* NumPy prints 4 decimals, no ``np.float64(...)`` wrappers (NumPy 2), and
  tiny round-off as 0;
* in IPython, errors shown on purpose print as ``ValueError: message``
  without the stack of frames (``%xmode Minimal``);
* SymPy, if asked, prints as LaTeX;
* inline figures are stored at twice the pixel density of their displayed
  size (the inline backend's "retina" PNGs), sharp on a high-resolution
  screen and on a projector.
"""

from __future__ import annotations

import warnings

import numpy as np

__all__ = ["setup"]

#: The inline backend's figure format: PNGs with twice the pixels, shown at the same size.
FIGURE_FORMAT = "retina"


def _short_warning(message, category, filename, lineno, line=None):
    return f"{category.__name__}: {message}\n"


def _retina_figures():
    """Store the inline figures as retina PNGs, now and when pyplot starts later."""
    try:
        from matplotlib_inline.backend_inline import set_matplotlib_formats
        from matplotlib_inline.config import InlineBackend
    except ImportError:  # not in a Jupyter kernel
        return
    InlineBackend.instance().figure_formats = {FIGURE_FORMAT}
    set_matplotlib_formats(FIGURE_FORMAT)


def setup(sympy_printing=True, lang=None):
    """Configure warnings, NumPy printing and IPython errors for the course.

    ``lang`` (``"en"`` or ``"fr"``) is the language of the package's verdicts
    and figures in this kernel (see :mod:`rotations_course.i18n`); the French
    notebooks call ``setup(lang="fr")``.  By default it is left as it is.
    """
    from rotations.euler import GimbalLockWarning

    if lang is not None:
        from .i18n import set_language

        set_language(lang)

    warnings.formatwarning = _short_warning
    warnings.simplefilter("always", GimbalLockWarning)
    np.set_printoptions(precision=4, suppress=True, legacy="1.25")
    try:
        from IPython import get_ipython
    except ImportError:  # plain Python: nothing more to do
        return
    ip = get_ipython()
    if ip is not None:
        ip.InteractiveTB.set_mode(mode="Minimal")
        _retina_figures()
        if sympy_printing:
            import sympy

            sympy.init_printing(use_latex="mathjax")
