"""Auto-checked exercises: ``check(name, answer)`` gives a learner one short verdict.

How an exercise works in a notebook
-----------------------------------
The solution cell is tagged ``solution`` and holds the answer between the
markers ``### BEGIN SOLUTION`` and ``### END SOLUTION``; the next cell calls
``check``::

    def double(q):
        ### BEGIN SOLUTION
        return q * 2
        ### END SOLUTION

    check("00-double", double)

or, for a value::

    ### BEGIN SOLUTION
    answer = Quaternion(0, 0, 0, 1)
    ### END SOLUTION

    check("00-ij", answer)

In a student copy the code between the markers becomes
``raise NotImplementedError`` inside a function body, or ``answer = ...``
(the Ellipsis placeholder) for a top-level assignment; ``check`` reports
both as "not answered yet".

``check`` never shows a traceback: a wrong answer gets what is wrong and on
which input, an answer that raises gets the error's message.

How an exercise is registered
-----------------------------
Each notebook has a module ``rotations_course/exercises/nbNN.py`` that registers its
exercises next to their reference solutions::

    @exercise("00-double", notebook="00-start-here",
              prompt="Write double(q) returning 2 q.",
              solution=lambda q: q * 2,
              mistakes=[(lambda q: q, "expected")])
    def _(answer):
        q = Quaternion(1, 2, 3, 4)
        expect_close(call(answer, q), Quaternion(2, 4, 6, 8), f"double({q!r})")

The test function raises :class:`Mistake` with a helpful sentence when the
answer is wrong.  ``mistakes`` lists typical wrong answers and a fragment of
the verdict each must receive; the test suite checks them all, together with
the reference solution.
"""

from __future__ import annotations

import importlib
import pkgutil
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from ..i18n import _
from ._helpers import (
    Mistake,
    call,
    describe_value,
    expect_close,
    expect_same_rotation,
    expect_symbolic_equal,
    quiet,
    require_callable,
    require_quaternion,
)
from .solutions import hint as hint  # on demand only
from .solutions import solution as solution

__all__ = [
    "check",
    "exercise",
    "get_exercise",
    "list_exercises",
    "Mistake",
    "call",
    "describe_value",
    "expect_close",
    "expect_same_rotation",
    "expect_symbolic_equal",
    "quiet",
    "require_callable",
    "require_quaternion",
]


@dataclass
class Exercise:
    """One registered exercise."""

    name: str
    notebook: str
    prompt: str
    test: Callable[[Any], None]
    solution: Any
    mistakes: list = field(default_factory=list)


_REGISTRY: dict[str, Exercise] = {}
_LOADED = False


def exercise(name, *, notebook, prompt, solution, mistakes=()):
    """Decorator registering ``test`` as the checker of exercise ``name``.

    Parameters
    ----------
    name : str
        ``"NN-short-name"``, NN the notebook number.
    notebook : str
        The notebook's file stem, e.g. ``"05-quaternion-rotations"``.
    prompt : str
        One sentence saying what to answer.
    solution : object
        The reference answer (a value or a function); it must pass.
    mistakes : sequence of (answer, fragment)
        Typical wrong answers, each with a piece of text its verdict must
        contain (tested).
    """

    def register(test):
        if name in _REGISTRY:
            raise ValueError(f"exercise {name!r} is registered twice")
        _REGISTRY[name] = Exercise(name, notebook, prompt, test, solution, list(mistakes))
        return test

    return register


def _load_all():
    global _LOADED
    if _LOADED:
        return
    for info in pkgutil.iter_modules(__path__):
        if info.name.startswith("nb"):
            importlib.import_module(f"{__name__}.{info.name}")
    _LOADED = True


def list_exercises(notebook=None):
    """Names of the registered exercises (of one notebook if given), in order."""
    _load_all()
    return sorted(n for n, e in _REGISTRY.items() if notebook in (None, e.notebook))


def get_exercise(name):
    """The :class:`Exercise` called ``name``; ``KeyError`` lists the valid names."""
    _load_all()
    try:
        return _REGISTRY[name]
    except KeyError:
        raise KeyError(
            _("no exercise called {name}; the exercises are: {names}").format(
                name=repr(name), names=", ".join(list_exercises()))
        ) from None


def _verdict(name, ok, text):
    mark = "✔" if ok else "✘"
    print(_("{mark} {name}: {text}").format(mark=mark, name=name, text=text))
    return ok


def check(name, answer):
    """Check a learner's ``answer`` to exercise ``name`` and print one verdict.

    Parameters
    ----------
    name : str
        The exercise's name, as written in the notebook.
    answer : object
        A value or a function, as the exercise asks.  ``...`` (Ellipsis)
        means "not answered yet".

    Returns
    -------
    bool
        True if the answer is correct.
    """
    try:
        ex = get_exercise(name)
    except KeyError as err:
        return _verdict(name, False, err.args[0])
    if answer is Ellipsis:
        return _verdict(name, False, _("not answered yet: replace the ... with your answer"))
    try:
        ex.test(answer)
    except NotImplementedError:
        return _verdict(
            name, False, _("not answered yet: replace `raise NotImplementedError` with your code")
        )
    except Mistake as m:
        return _verdict(name, False, str(m))
    except Exception as err:  # the learner's code, or an unexpected kind of answer
        return _verdict(
            name, False,
            _("checking your answer raised {error}: {message}").format(
                error=type(err).__name__, message=err),
        )
    return _verdict(name, True, _("correct!"))
