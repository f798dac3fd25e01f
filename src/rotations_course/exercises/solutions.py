"""Hints and reference solutions, printed only when a learner asks for them.

In a workspace copy (``make lab``) the solutions are stubs.  A learner who is
stuck asks, in a cell of their own::

    from rotations_course.exercises import hint, solution

    hint("06-slerp")       # a hint, if the exercise has one (else its prompt)
    solution("06-slerp")   # the reference solution, as the course notebook has it

Nothing is shown unless one of these is called with the exercise's name.

The solution printed is the code between ``### BEGIN SOLUTION`` and
``### END SOLUTION`` in the course's own notebook (``notebooks/NN-name.ipynb``,
the cell just before the exercise's last ``check`` call), so that it reads as
the notebook's answer; where that notebook cannot be found (an installed
package without the repository), the registered reference solution's code is
printed instead.  Hints are written next to the exercises, in a dictionary
``HINTS = {"NN-name": "..."}`` of the module ``nbNN.py``.
"""

from __future__ import annotations

import importlib
import inspect
import json
import re
import textwrap
from pathlib import Path

from ..i18n import _

__all__ = ["UnknownExercise", "hint", "solution", "solution_text"]

NOTEBOOKS = Path(__file__).resolve().parents[3] / "notebooks"
BEGIN, END = "### BEGIN SOLUTION", "### END SOLUTION"
WIDTH = 70  # the lines printed, short enough for a slide


class UnknownExercise(KeyError):
    """No exercise has the name asked for (the message lists the valid names)."""

    def __str__(self):
        return str(self.args[0])


def _exercise(name):
    from . import get_exercise

    if not isinstance(name, str):
        raise TypeError(f"the exercise's name is a string like '06-slerp', got {name!r}")
    try:
        return get_exercise(name)
    except KeyError as err:
        raise UnknownExercise(err.args[0]) from None


def _hints(name) -> dict:
    try:
        module = importlib.import_module(f"{__package__}.nb{name[:2]}")
    except ImportError:
        return {}
    return getattr(module, "HINTS", {})


def _from_notebook(ex) -> str | None:
    """The solution cell's source in the course notebook, or None if not found."""
    path = NOTEBOOKS / f"{ex.notebook}.ipynb"
    if not path.exists():
        return None
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    calls = re.compile(r"""\bcheck\(\s*["']""" + re.escape(ex.name) + r"""["']""")
    found = None
    for index, cell in enumerate(cells):
        if cell["cell_type"] == "code" and calls.search("".join(cell["source"])):
            found = index
    if found is None:
        return None
    for cell in reversed(cells[:found]):
        source = "".join(cell["source"])
        if cell["cell_type"] == "code" and BEGIN in source:
            return source.rstrip("\n")
    return None


def solution_text(name: str) -> str:
    """The reference solution of exercise ``name``, as text.

    Parameters
    ----------
    name : str
        The exercise's name, as registered (``"06-slerp"``).

    Returns
    -------
    str
        The solution cell of the course notebook, or the registered solution's
        code (a function's source, a value's repr).

    Raises
    ------
    UnknownExercise
        A ``KeyError``: no exercise has that name; the message lists the valid names.
    """
    ex = _exercise(name)
    text = _from_notebook(ex)
    if text is not None:
        return text
    if callable(ex.solution) and not isinstance(ex.solution, type):
        try:
            return textwrap.dedent(inspect.getsource(ex.solution)).rstrip("\n")
        except (OSError, TypeError):
            pass
    return f"answer = {ex.solution!r}"


def solution(name: str) -> None:
    """Print the reference solution of exercise ``name`` (only when asked).

    Examples
    --------
    >>> solution("00-jk-product")  # doctest: +SKIP
    Reference solution of 00-jk-product (Compute the product j k ...):
    ### BEGIN SOLUTION
    answer = j * k
    ### END SOLUTION
    """
    text = solution_text(name)
    print(textwrap.fill(_("Reference solution of {name} ({prompt})").format(
        name=name, prompt=_(_exercise(name).prompt)), WIDTH))
    print()
    print(text)


def hint(name: str) -> None:
    """Print a hint for exercise ``name``: never its solution.

    Raises
    ------
    UnknownExercise
        A ``KeyError``: no exercise has that name; the message lists the valid names.
    """
    ex = _exercise(name)
    written = _hints(name).get(name)
    print(textwrap.fill(_("Exercise {name}: {prompt}").format(name=name, prompt=_(ex.prompt)),
                        WIDTH))
    if written:
        print(textwrap.fill(_("Hint: {hint}").format(hint=_(written)), WIDTH))
    else:
        print(_("No hint is written for this exercise yet; re-read its section."))
    print(_('Still stuck? solution("{name}") prints the reference solution.').format(name=name))
