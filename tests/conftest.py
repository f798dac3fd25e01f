"""Shared pytest configuration of the course's tests.

Besides the hypothesis profile, a fixture that runs a test on both
implementations of ``batch.multiply`` (``each_kernel``), and the fixtures of
the slide, student-copy and browser tests.  The browser tests drive Debian's
chromium (``apt-get install chromium``) through playwright from PyPI, with
no browser download.  Without a chromium (or without playwright) they are
skipped with a message naming what to install; with
``ROTATIONS_REQUIRE_BROWSER=1`` in the environment (CI sets it in
``.ci/run``) every such skip is a failure instead, so CI always runs them.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest
from hypothesis import settings

# The machines running the tests are shared and noisy: a property test is
# judged on its assertions, never on how long one example took.
settings.register_profile("course", deadline=None)
settings.load_profile("course")

# -- the two implementations of batch.multiply --------------------------------

KERNEL_VARIABLE = "ROTATIONS_REQUIRE_KERNEL"


@pytest.fixture(params=["C", "NumPy"])
def each_kernel(request, monkeypatch):
    """Run a test once with each implementation of ``batch.multiply``.

    "C" is the optional compiled kernel (``rotations._chamilton``): where it
    is not built the test is skipped, or fails with
    ``ROTATIONS_REQUIRE_KERNEL=1`` in the environment (CI sets it in
    ``.ci/run``: its machines have a C compiler).
    """
    from rotations import batch

    if request.param == "C" and batch._chamilton is None:
        skip_or_fail("the compiled kernel rotations._chamilton is not built (no C "
                     "compiler when `make setup` ran?): install gcc, then `make setup`",
                     KERNEL_VARIABLE)
    monkeypatch.setattr(batch, "KERNEL", request.param)
    return request.param


# -- slides, student copies, browser ------------------------------------------

ROOT = Path(__file__).resolve().parent.parent
TOOLS = ROOT / "tools"  # the build scripts, imported by the tests
if str(TOOLS) not in sys.path:
    sys.path.insert(0, str(TOOLS))

REQUIRE_VARIABLE = "ROTATIONS_REQUIRE_BROWSER"


def skip_or_fail(reason: str, variable: str = REQUIRE_VARIABLE):
    """Skip the test, or fail it when ``variable`` is set (the browser tests' by default)."""
    if os.environ.get(variable, "").strip() not in ("", "0", "false", "no"):
        pytest.fail(f"{reason} ({variable} is set, so this is a failure)", pytrace=False)
    pytest.skip(reason)


@pytest.fixture(scope="session")
def chromium_browser():
    """A headless Debian chromium driven by playwright (skips if there is none)."""
    # How chromium is found and started is shared with tools/slide_heights.py
    # (the authors' check that every slide fits); imported here, not at
    # collection, so that the unit tests need none of the slide tooling.
    from slide_heights import (
        CHROMIUM_ARGS,
        CHROMIUM_PACKAGE,
        CHROMIUM_VARIABLE,
        find_chromium,
    )

    executable = find_chromium()
    if executable is None:
        skip_or_fail(
            "no chromium found for the browser tests: install Debian's package "
            f"`{CHROMIUM_PACKAGE}` (apt-get install {CHROMIUM_PACKAGE}) or set "
            f"{CHROMIUM_VARIABLE} to a chromium executable"
        )
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        skip_or_fail(
            "playwright is not installed: pip install -e '.[test]' "
            "(the browser itself is Debian's chromium; never run `playwright install`)"
        )
    manager = sync_playwright().start()
    try:
        browser = manager.chromium.launch(
            executable_path=executable, headless=True, args=CHROMIUM_ARGS
        )
    except Exception as err:
        manager.stop()
        skip_or_fail(f"chromium at {executable} did not start under playwright: {err}")
    yield browser
    browser.close()
    manager.stop()


# -- the two editions ---------------------------------------------------------
# The English notebooks are committed; the French ones are built from them and
# the catalogues, and executed, by `make slides LANG=fr` (tools/translate.py),
# into build/fr/notebooks.  The deck and student-copy tests run on both.


class Edition:
    """One edition of the course: where its notebooks, decks and student copies are."""

    def __init__(self, lang: str, notebooks: Path, decks: Path, students: Path, make: str):
        self.lang, self.notebooks, self.decks, self.students = lang, notebooks, decks, students
        self.make = make  # the command that builds it

    def notebook(self, english: Path) -> Path:
        """This edition's version of an English notebook (required to exist)."""
        path = self.notebooks / english.name
        if not path.exists():
            skip_or_fail(f"{path.relative_to(ROOT)} is missing: run `{self.make}`")
        return path

    def deck(self, notebook: Path) -> Path:
        """The built deck of ``notebook`` in this edition, required fresher than the notebook."""
        from build_slides import deck_name  # the slide tools only when a deck is asked for

        path = self.decks / deck_name(notebook)
        if not path.exists() or path.stat().st_mtime < notebook.stat().st_mtime:
            skip_or_fail(f"{path.name} is missing or older than {notebook.name}: "
                         f"run `{self.make}`")
        return path

    def __repr__(self) -> str:
        return self.lang


EDITIONS = [
    Edition("en", ROOT / "notebooks", ROOT / "lecture" / "build", ROOT / "build" / "student",
            "make slides"),
    Edition("fr", ROOT / "build" / "fr" / "notebooks", ROOT / "lecture" / "build" / "fr",
            ROOT / "build" / "student-fr", "make slides LANG=fr"),
]
COURSE_NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]-*.ipynb"))
#: (edition, English notebook) for every deck, as plain tuples (for a
#: parametrized fixture), with ids like ``fr-03-complex-numbers``.
EDITION_PAIRS = [(e, nb) for e in EDITIONS for nb in COURSE_NOTEBOOKS]
EDITION_IDS = [f"{e.lang}-{nb.stem}" for e, nb in EDITION_PAIRS]
#: The same pairs as ``pytest.param`` (for ``parametrize``).
EDITION_NOTEBOOKS = [pytest.param(*pair, id=i) for pair, i in zip(EDITION_PAIRS, EDITION_IDS,
                                                                  strict=True)]
