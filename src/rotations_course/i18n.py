"""The course's languages: the words that the course package prints and draws.

The course is written in English; a French edition is built from the same
notebooks (``make slides LANG=fr``, ``make lab LANG=fr``, see the README).  The
notebooks' prose is translated by ``tools/translate.py`` from the catalogues
beside them (``notebooks/locale/fr/*.po``).  What the *package* says at run
time (the verdicts of ``check``, hints, the titles, labels and legends of its
figures) is translated here, from the catalogues of
``rotations_course/locale/fr/*.po``: gettext ``.po`` files, one per module,
read with polib.

Conventions:

* ``_("...")`` marks a message and returns it in the current language.  The
  argument is a literal (``tools/translate.py`` finds the messages by reading
  the source); a message with values has named fields, filled in after
  translation: ``_("{name} is not a unit quaternion").format(name=name)``.
* Call ``_`` when the message is shown, not at import: the language can
  change after the module is imported.  A text kept in a variable (an
  exercise's prompt) is marked with ``N_("...")``, which returns it
  unchanged, and shown with ``_(text)``.
* The current language is the one given to :func:`set_language` (or to
  ``setup(lang=...)`` at the top of a notebook), else the environment variable
  ``ROTATIONS_LANG``, else English.  A message without a translation is shown
  in English.

Examples
--------
>>> from rotations_course.i18n import _, set_language
>>> set_language("fr")
>>> _("correct!")
'correct !'
>>> set_language("en")
>>> _("correct!")
'correct!'
"""

from __future__ import annotations

import functools
import os
from pathlib import Path

__all__ = ["LANGUAGES", "N_", "_", "catalogue", "gettext", "language", "set_language"]

#: The languages of the course: English (the source) first.
LANGUAGES = ("en", "fr")
#: The environment variable read when no language was set.
ENVIRONMENT_VARIABLE = "ROTATIONS_LANG"
LOCALE = Path(__file__).resolve().parent / "locale"

_current: str | None = None


def _checked(lang: str) -> str:
    if lang not in LANGUAGES:
        raise ValueError(
            f"unknown language {lang!r}: the course is written in "
            + " and ".join(repr(x) for x in LANGUAGES)
        )
    return lang


def set_language(lang: str | None) -> None:
    """Make ``lang`` (``"en"`` or ``"fr"``) the language of what the package says.

    ``None`` goes back to the environment variable ``ROTATIONS_LANG`` (or English).

    Raises
    ------
    ValueError
        If ``lang`` is not one of :data:`LANGUAGES`.
    """
    global _current
    _current = None if lang is None else _checked(lang)


def language() -> str:
    """The current language: set by :func:`set_language`, else ``ROTATIONS_LANG``, else ``"en"``.

    Raises
    ------
    ValueError
        If ``ROTATIONS_LANG`` names a language the course does not have.
    """
    if _current is not None:
        return _current
    value = os.environ.get(ENVIRONMENT_VARIABLE, "").strip()
    if not value:
        return "en"
    try:
        return _checked(value)
    except ValueError as err:
        raise ValueError(f"{ENVIRONMENT_VARIABLE}={value}: {err}") from None


@functools.cache
def catalogue(lang: str) -> dict[str, str]:
    """The translations of ``lang``: English message to translated message.

    Only finished entries count (a translation marked fuzzy, that is made
    from an older English text, is left out, so the English shows).
    """
    import polib

    _checked(lang)
    entries: dict[str, str] = {}
    for path in sorted((LOCALE / lang).glob("*.po")):
        for entry in polib.pofile(str(path)).translated_entries():
            entries[entry.msgid] = entry.msgstr
    return entries


def gettext(message: str) -> str:
    """``message`` in the current language (English if it has no translation).

    Parameters
    ----------
    message : str
        The English text, as written in the source.

    Returns
    -------
    str
        Its translation, or ``message`` itself.
    """
    lang = language()
    if lang == "en":
        return message
    return catalogue(lang).get(message, message)


_ = gettext


def N_(message: str) -> str:  # noqa: N802  (gettext's name for "mark only")
    """Mark ``message`` for translation and return it unchanged (translate it with ``_`` later)."""
    return message
