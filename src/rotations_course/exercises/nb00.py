"""Exercises of notebook 00-start-here: a first taste of the checks."""

from __future__ import annotations

from rotations.quaternion import Quaternion

from ..i18n import N_, _
from . import Mistake, call, exercise, expect_close

NOTEBOOK = "00-start-here"

# Printed by hint("00-..."): a nudge, never the answer.
HINTS = {
    "00-jk-product": N_("multiply with `*`, j on the left; the cycle i -> j -> k -> i "
                        "says which unit to expect (and the order of a product matters)."),
    "00-conjugate": N_("build a new Quaternion(w, x, y, z), scalar first, from q.w, q.x, "
                       "q.y, q.z: which of the four components change sign?"),
}


@exercise(
    "00-jk-product",
    notebook=NOTEBOOK,
    prompt=N_("Compute the product j k with the Quaternion class."),
    solution=Quaternion(0, 1, 0, 0),
    mistakes=[
        (Quaternion(0, -1, 0, 0), "k j"),
        (Quaternion(0, 0, 0, 1), "expected i"),
        ((0, 1, 0, 0), "should be a Quaternion"),
    ],
)
def _jk(answer):
    if not isinstance(answer, Quaternion):
        raise Mistake(
            _("the answer should be a Quaternion, got {answer} (of type {type})").format(
                answer=repr(answer), type=type(answer).__name__)
        )
    if answer.allclose(Quaternion(0, -1, 0, 0)):
        raise Mistake(_("you found -i, which is k j: the order of a product matters"))
    expect_close(answer, Quaternion(0, 1, 0, 0), _("j * k (expected i)"))


def _conjugate(q):
    return Quaternion(q.w, -q.x, -q.y, -q.z)


@exercise(
    "00-conjugate",
    notebook=NOTEBOOK,
    prompt=N_("Write conjugate(q) returning w - x i - y j - z k, from q.w, q.x, q.y, q.z."),
    solution=_conjugate,
    mistakes=[
        (lambda q: -q, "conjugate(1 + 2i + 3j + 4k)"),
        (lambda q: q, "expected 1 - 2i - 3j - 4k"),
        (lambda q: (q.w, -q.x, -q.y, -q.z), "should be a Quaternion"),
        ("not a function", "expected a function"),
    ],
)
def _conj(answer):
    for q in (Quaternion(1, 2, 3, 4), Quaternion(-0.5, 0, 1.5, -2)):
        expect_close(call(answer, q), Quaternion(q.w, -q.x, -q.y, -q.z), f"conjugate({q})")
