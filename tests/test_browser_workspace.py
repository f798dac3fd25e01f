"""The learner's workspace in a real JupyterLab, before anything is run.

A workspace (tools/workspace.py, as ``make lab`` writes it) is made in a
throwaway folder, signed with a notary whose database is the server's
(``JUPYTER_DATA_DIR``), and served by JupyterLab on loopback from that folder.
Without running a cell:

* the Jupyter server reports every code cell of every copy as trusted;
* 00 opens with its stubs and no stored "correct!" verdict;
* in 07 the animation's image is an APNG of at least 40 frames and what the
  browser draws of it changes in time (it plays).

Screenshots of 00 and of 07's animation go to ``build/screenshots/``.  Skipped
with a message without chromium or playwright (see conftest.py).
"""

from __future__ import annotations

import base64
import io
import json
import urllib.request

import nbformat
import pytest
from nbformat.sign import NotebookNotary
from test_browser import SCREENSHOTS, serve_jupyterlab

import workspace as ws

ANIMATION = "07-animation-demo.ipynb"
START = "00-start-here.ipynb"


@pytest.fixture(scope="module")
def lab_workspace(tmp_path_factory):
    """JupyterLab serving a fresh workspace; yields (url, token, folder)."""
    base = tmp_path_factory.mktemp("lab-workspace")
    data = base / "jupyter-data"
    data.mkdir()
    folder = base / "workspace"
    ws.update(folder, notary=NotebookNotary(data_dir=str(data)))
    yield from serve_jupyterlab(base, folder, JUPYTER_DATA_DIR=str(data))


def test_the_server_trusts_every_workspace_copy(lab_workspace):
    url, token, folder = lab_workspace
    for path in sorted(folder.glob("[0-9][0-9]-*.ipynb")):
        with urllib.request.urlopen(
                f"{url}/api/contents/{path.name}?content=1&token={token}", timeout=30) as r:
            model = json.load(r)
        trusted = [c["metadata"].get("trusted") for c in model["content"]["cells"]
                   if c["cell_type"] == "code"]
        assert trusted and all(t is True for t in trusted), f"{path.name} is not trusted"


def _open(page, url, token, name, folder):
    """Open a workspace notebook; wait until its every cell is there (nothing is run)."""
    cells = len(nbformat.read(folder / name, as_version=4).cells)
    page.goto(f"{url}/lab/tree/{name}?token={token}")
    page.wait_for_function(
        "([name, cells]) => { const w = window.jupyterapp"
        " && window.jupyterapp.shell.currentWidget;"
        " return w && w.context && w.context.path === name && w.content"
        " && w.content.widgets.length === cells; }",
        arg=[name, cells], timeout=90_000,
    )
    page.wait_for_timeout(1500)


def test_00_opens_with_stubs_and_no_verdicts(lab_workspace, chromium_browser):
    url, token, folder = lab_workspace
    context = chromium_browser.new_context(viewport={"width": 1400, "height": 1000})
    page = context.new_page()
    try:
        _open(page, url, token, START, folder)
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(SCREENSHOTS / "workspace-00-top.png"))
        panel = page.evaluate("() => window.jupyterapp.shell.currentWidget.id")
        notebook = page.locator(f"[id='{panel}'] .jp-Notebook")
        text = notebook.inner_text()
        assert "answer = ..." in text and "raise NotImplementedError" in text
        assert "answer = j * k" not in text
        outputs = "\n".join(notebook.locator(".jp-OutputArea").all_inner_texts())
        assert "✘ 00-jk-product: you found -i" in outputs  # the demonstration stays
        assert "✔" not in outputs, "a stored verdict is shown"
        stub = notebook.locator(".jp-Cell", has_text="answer = ...").first
        stub.scroll_into_view_if_needed()
        page.wait_for_timeout(300)
        page.screenshot(path=str(SCREENSHOTS / "workspace-00-exercise.png"))
        counts = page.evaluate(
            "() => window.jupyterapp.shell.currentWidget.content.widgets"
            ".filter(w => w.model.type === 'code').map(w => w.model.trusted)")
        assert counts and all(counts), "JupyterLab shows 00 as untrusted"
    finally:
        context.close()


def _frames(png: bytes) -> int:
    from PIL import Image

    return getattr(Image.open(io.BytesIO(png)), "n_frames", 1)


def test_the_07_animation_plays_before_anything_runs(lab_workspace, chromium_browser):
    url, token, folder = lab_workspace
    nb = nbformat.read(folder / ANIMATION, as_version=4)
    animated = [(i, o) for i, c in enumerate(nb.cells) for o in c.get("outputs", [])
                if "image/png" in o.get("data", {})
                and _frames(base64.b64decode(o["data"]["image/png"])) >= 40]
    assert len(animated) == 1, "the workspace copy of 07 should hold one animation"
    index, stored = animated[0][0], [animated[0][1]]

    context = chromium_browser.new_context(viewport={"width": 1400, "height": 1000})
    page = context.new_page()
    try:
        _open(page, url, token, ANIMATION, folder)
        page.wait_for_function(
            "i => window.jupyterapp.shell.currentWidget.content.widgets[i]"
            ".node.querySelector('.jp-OutputArea-output img')", arg=index, timeout=90_000)
        panel = page.evaluate("() => window.jupyterapp.shell.currentWidget.id")
        cell = page.locator(f"[id='{panel}'] .jp-Notebook .jp-Cell").nth(index)
        image = cell.locator(".jp-OutputArea-output img").first
        image.scroll_into_view_if_needed(timeout=30_000)
        page.wait_for_function("img => img.complete && img.naturalWidth > 0",
                               arg=image.element_handle(), timeout=30_000)
        shots = []  # the animation lasts 51 x 80 ms + 1 s: about 5 s
        for _ in range(12):
            shots.append(image.screenshot())
            page.wait_for_timeout(300)
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(SCREENSHOTS / "workspace-07-animation.png"))
        assert len(set(shots)) >= 3, (
            f"the animation showed {len(set(shots))} distinct picture(s) in 12 screenshots")
        # What plays is the stored output itself (nothing was run).
        src = image.get_attribute("src")
        assert src == "data:image/png;base64," + stored[0]["data"]["image/png"].replace("\n", "")
    finally:
        context.close()


def test_the_07_animation_plays_in_the_deck(chromium_browser):
    """The deck shows the same stored APNG, and it plays there too (no kernel)."""
    from conftest import EDITIONS
    from test_browser import DeckPage

    import build_slides

    view = DeckPage(chromium_browser, EDITIONS[0].deck(build_slides.NOTEBOOKS / ANIMATION))
    try:
        page = view.page
        found = page.evaluate(
            "() => [...document.querySelectorAll('img')].map((img, i) => [i, img.src.length])"
            ".sort((a, b) => b[1] - a[1])[0]")
        assert found is not None, "no image in the 07 deck"
        image = page.locator("img").nth(found[0])
        where = image.evaluate("img => Reveal.getIndices(img.closest('section'))")
        view.show(where["h"], where.get("v") or 0, 99)
        shots = []
        for _ in range(12):
            shots.append(image.screenshot())
            page.wait_for_timeout(300)
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(SCREENSHOTS / "deck-07-animation.png"))
        assert _frames(base64.b64decode(image.get_attribute("src").split(",", 1)[1])) >= 40
        assert len(set(shots)) >= 3, (
            f"the deck's animation showed {len(set(shots))} distinct picture(s)")
        assert not view.problems, view.problems
    finally:
        view.close()
