"""Every committed notebook follows the course's rules (beyond what nbval checks).

nbval proves the stored outputs are what the code produces; these tests check
the rest of the contract: executed, no stray errors, no machine paths, slide
metadata on every cell, lines that fit a slide, a title, goals, a summary and
exercises, widget cells marked for nbval.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]-*.ipynb"))
SLIDE_TYPES = {"slide", "subslide", "fragment", "skip", "notes", "-"}
PATH = re.compile(r"(?<![\w.:/~])/(?:home|root|tmp|work|usr|opt|var|Users)/[\w.-]+|site-packages")
MAX_CODE_LINE = 79  # reveal.js cuts lines longer than about 70-80 characters


def load(path):
    return json.loads(path.read_text(encoding="utf-8"))


def ids(paths):
    return [p.stem for p in paths]


@pytest.fixture(params=NOTEBOOKS, ids=ids(NOTEBOOKS))
def nb(request):
    return request.param, load(request.param)


def code_cells(nb):
    return [c for c in nb["cells"] if c["cell_type"] == "code" and "".join(c["source"]).strip()]


def test_every_code_cell_was_executed(nb):
    path, data = nb
    unrun = [i for i, c in enumerate(code_cells(data)) if c.get("execution_count") is None]
    assert not unrun, f"{path.name}: code cells {unrun} were never executed"


def test_errors_only_where_intended(nb):
    path, data = nb
    for c in code_cells(data):
        tags = c["metadata"].get("tags", [])
        has_error = any(o["output_type"] == "error" for o in c.get("outputs", []))
        assert has_error == ("raises-exception" in tags), (
            f"{path.name}: cell {''.join(c['source'])[:60]!r}: error output "
            f"{'without' if has_error else 'expected by'} the raises-exception tag"
        )


def test_no_machine_paths_in_outputs(nb):
    path, data = nb
    for c in code_cells(data):
        text = json.dumps(c.get("outputs", []))
        text = re.sub(r"[A-Za-z0-9+/=\\]{80,}", "", text)  # base64 images
        m = PATH.search(text)
        assert not m, f"{path.name}: a machine path in an output: {m.group(0)!r}"


def test_every_cell_has_slide_metadata(nb):
    path, data = nb
    for n, c in enumerate(data["cells"]):
        kind = c["metadata"].get("slideshow", {}).get("slide_type")
        assert kind in SLIDE_TYPES, f"{path.name}: cell {n} has slide_type {kind!r}"
    assert data["cells"][0]["metadata"]["slideshow"]["slide_type"] == "slide"


def test_code_fits_on_a_slide(nb):
    path, data = nb
    for c in code_cells(data):
        for line in "".join(c["source"]).splitlines():
            assert len(line) <= MAX_CODE_LINE, f"{path.name}: line too long for a slide: {line!r}"


def test_narrative_structure(nb):
    path, data = nb
    md = ["".join(c["source"]) for c in data["cells"] if c["cell_type"] == "markdown"]
    assert md and md[0].lstrip().startswith("# "), f"{path.name}: first cell is not a title"
    text = "\n".join(md).lower()
    assert "you will learn" in text, f"{path.name}: no 'what you will learn'"
    headings = [line.strip().lower() for m in md for line in m.splitlines() if line.startswith("#")]
    assert any(h.startswith("## summary") for h in headings), f"{path.name}: no Summary section"
    assert any(h.startswith("## exercise") for h in headings), f"{path.name}: no Exercises section"


def test_exercises_are_checked(nb):
    path, data = nb
    cells = data["cells"]
    for n, c in enumerate(cells):
        if "solution" not in c["metadata"].get("tags", []):
            continue
        src = "".join(c["source"])
        assert "### BEGIN SOLUTION" in src and "### END SOLUTION" in src, path.name
        nxt = next((d for d in cells[n + 1:] if d["cell_type"] == "code"), None)
        assert nxt is not None and "check(" in "".join(nxt["source"]), (
            f"{path.name}: solution cell {n} is not followed by a check(...) cell"
        )


def test_widget_cells_are_ignored_by_nbval(nb):
    path, data = nb
    for c in code_cells(data):
        src = "".join(c["source"])
        if re.search(r"\binteract(ive)?\s*\(|widgets\.\w+\(", src):
            assert "nbval-ignore-output" in c["metadata"].get("tags", []), (
                f"{path.name}: widget cell {src[:50]!r} lacks nbval-ignore-output"
            )


def test_notebook_size(nb):
    path, _ = nb
    assert path.stat().st_size < 5_000_000, f"{path.name} is {path.stat().st_size} bytes"
