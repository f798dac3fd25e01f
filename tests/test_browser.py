"""What a person sees, in a real browser: the decks, and the widgets in JupyterLab.

Debian's chromium driven by playwright (see conftest.py: skipped without a
chromium, a failure then if ROTATIONS_REQUIRE_BROWSER is set).

* Each deck of ``lecture/build`` (``make slides``) opens from ``file://``
  with every request outside the folder refused and recorded; reveal.js lays
  out its slides, MathJax has typeset every formula with its own fonts (no
  raw ``$`` or ``\\(`` in the visible text, no MathJax error), the speaker
  view opens with the notes; screenshots of the title slide, of the first
  slide with a formula and of the first exercise go to ``build/screenshots/``.
* Every slide of every deck fits in reveal's height, all fragments shown
  (``tools/slide_heights.py`` measures it; run it on a notebook to see which
  slides to split).
* A small deck built for the test: ``°`` in a formula is a superscript
  circle; a long output line stays one line (scrolling sideways) in a
  smaller monospace font, a long error wraps between words.
* JupyterLab, started on loopback in a throwaway copy of the notebooks, opens
  ``01-euler-angles.ipynb``, runs it, moves a slider of the Euler-angle widget
  and the figure changes, with no error on the page.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import nbformat
import pytest
from conftest import EDITION_NOTEBOOKS, skip_or_fail

import build_slides
import slide_heights

ROOT = Path(__file__).resolve().parent.parent
BUILD = build_slides.OUT
SCREENSHOTS = ROOT / "build" / "screenshots"
NOTEBOOKS = build_slides.notebook_paths()
VIEWPORT = {"width": 1280, "height": 800}

# Text left in the page that MathJax should have typeset.
RAW_TEX = re.compile(r"\$|\\\(|\\\)|\\\[|\\\]|\\[A-Za-z]{2,}")

# The visible text of the slides, outside code (which MathJax leaves alone).
VISIBLE_TEXT_JS = """
() => {
  const skip = new Set(['SCRIPT', 'STYLE', 'PRE', 'CODE', 'TEXTAREA', 'ASIDE']);
  const out = [];
  const walk = (node) => {
    if (node.nodeType === Node.TEXT_NODE) { out.push(node.textContent); return; }
    if (node.nodeType !== Node.ELEMENT_NODE || skip.has(node.tagName)) return;
    if (node.classList.contains('MJX_Assistive_MathML')) return;
    for (const child of node.childNodes) walk(child);
  };
  walk(document.querySelector('.reveal .slides'));
  return out.join(' ');
}
"""

# (h, v, number of fragments) of the slide to show as "a math slide": the
# first after the title with a displayed formula, else with any formula,
# else the title slide if it has one.
MATH_SLIDE_JS = """
() => {
  const found = {display: null, inline: null};
  const tops = [...document.querySelectorAll('.reveal .slides > section')];
  for (let h = 0; h < tops.length; h++) {
    const inner = tops[h].querySelectorAll(':scope > section');
    const stack = inner.length ? [...inner] : [tops[h]];
    for (let v = 0; v < stack.length; v++) {
      const visible = sel => [...stack[v].querySelectorAll(sel)]
        .filter(m => !m.closest('aside.notes')).length > 0;
      const here = [h, v, stack[v].querySelectorAll('.fragment').length];
      if (h === 0 && v === 0) {
        if (visible('.mjx-chtml')) found.title = here;
        continue;
      }
      if (!found.display && visible('.MJXc-display')) found.display = here;
      if (!found.inline && visible('.mjx-chtml')) found.inline = here;
    }
  }
  return found.display || found.inline || found.title || null;
}
"""


def markdown_has_math(nb) -> bool:
    return any(
        "$" in c.source for c in nb.cells
        if c.cell_type == "markdown"
        and c.metadata.get("slideshow", {}).get("slide_type") not in ("skip", "notes")
    )


class DeckPage:
    """A deck opened in a fresh page, every request outside lecture/build refused."""

    def __init__(self, browser, deck: Path):
        self.context = browser.new_context(viewport=VIEWPORT)
        self.page = self.context.new_page()
        self.remote: list[str] = []
        self.problems: list[str] = []
        self.context.route("**/*", self._route)
        self.page.on("pageerror", lambda err: self.problems.append(f"page error: {err}"))
        self.page.on("console", self._console)
        self.page.on("requestfailed",
                     lambda r: self.problems.append(f"failed request: {r.url}"))
        self.page.goto(deck.as_uri())
        self.page.wait_for_selector(".reveal.ready", state="attached", timeout=30_000)
        # reveal.js is an AMD module here (loaded by require.js): fetch its handle.
        self.page.evaluate(
            "() => new Promise(ok => require(['lib/reveal.js/dist/reveal.js'],"
            " R => { window.Reveal = R; ok(); }))"
        )
        self.page.evaluate("() => Reveal.configure({transition: 'none'})")
        self.settle()

    def _route(self, route):
        url = route.request.url
        if url.startswith(("file://", "data:", "about:", "blob:")):
            route.continue_()
        else:
            self.remote.append(url)
            route.abort()

    def _console(self, message):
        if message.type == "error":
            self.problems.append(f"console error: {message.text}")

    def settle(self):
        """Wait until MathJax has done its queue and the fonts are loaded."""
        self.page.evaluate("() => new Promise(ok => MathJax.Hub.Queue(ok))")
        self.page.evaluate("() => document.fonts.ready.then(() => true)")
        self.page.wait_for_timeout(150)

    def show(self, h, v, fragment=None):
        args = f"{h}, {v}" + ("" if fragment is None else f", {fragment}")
        self.page.evaluate(f"() => Reveal.slide({args})")
        self.settle()
        self.page.wait_for_timeout(600)  # the fragments' fade-in

    def close(self):
        self.context.close()


@pytest.fixture(scope="module")
def screenshots():
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    return SCREENSHOTS


@pytest.mark.parametrize(("edition", "english"), EDITION_NOTEBOOKS)
def test_deck_renders_offline_with_typeset_math(edition, english, chromium_browser, screenshots):
    notebook = edition.notebook(english)
    deck = edition.deck(notebook)
    nb = nbformat.read(notebook, as_version=4)
    shot = f"{edition.lang}-{notebook.stem}"
    view = DeckPage(chromium_browser, deck)
    try:
        page = view.page
        # reveal.js laid the slides out at its size, scaled into the window.
        total = page.evaluate("() => Reveal.getTotalSlides()")
        assert total >= 2, f"{deck.name}: {total} slide(s)"
        box = page.evaluate(
            "() => { const r = Reveal.getCurrentSlide().getBoundingClientRect();"
            " return [r.width, r.height, getComputedStyle(Reveal.getCurrentSlide()).display]; }"
        )
        assert box[0] > 300 and box[1] > 100 and box[2] != "none", box
        assert page.evaluate("() => Reveal.getConfig().width") == 960

        # MathJax typeset everything, with its own (local) fonts.
        text = page.evaluate(VISIBLE_TEXT_JS)
        leftovers = sorted({m.group(0) for m in RAW_TEX.finditer(text)})
        assert not leftovers, f"{deck.name}: raw TeX left in the slides: {leftovers}"
        assert "Math Processing Error" not in text
        assert page.evaluate("() => document.querySelectorAll('.mjx-merror').length") == 0
        if markdown_has_math(nb):
            assert page.evaluate("() => document.querySelectorAll('.mjx-chtml').length") > 0
            fonts = page.evaluate(
                "() => [...document.fonts].filter(f => f.family.startsWith('MJXc-TeX'))"
                ".map(f => f.status)"
            )
            assert "loaded" in fonts, f"{deck.name}: MathJax's fonts did not load: {fonts}"

        view.show(0, 0)
        page.screenshot(path=str(screenshots / f"{shot}-title.png"))
        first_math = page.evaluate(MATH_SLIDE_JS)
        if markdown_has_math(nb):
            assert first_math is not None, f"{deck.name}: no slide shows typeset math"
        if first_math is not None:
            h, v, fragments = first_math
            view.show(h, v, fragments - 1 if fragments else None)
            page.screenshot(path=str(screenshots / f"{shot}-math.png"))

        exercise = page.evaluate(EXERCISE_SLIDE_JS)
        if exercise is not None:
            view.show(*exercise)
            page.screenshot(path=str(screenshots / f"{shot}-exercise.png"))

        assert not view.remote, f"{deck.name} asked the network for {view.remote}"
        assert not view.problems, f"{deck.name}: {view.problems}"
    finally:
        view.close()


# (h, v, last fragment) of the first slide showing an exercise's stub.
EXERCISE_SLIDE_JS = """
() => {
  for (const pre of document.querySelectorAll('.reveal .slides pre')) {
    if (!pre.textContent.includes('### BEGIN SOLUTION')) continue;
    const slide = pre.closest('section');
    const idx = Reveal.getIndices(slide);
    return [idx.h, idx.v || 0, slide.querySelectorAll('.fragment').length - 1];
  }
  return null;
}
"""


@pytest.mark.parametrize(("edition", "english"), EDITION_NOTEBOOKS)
def test_every_slide_fits_in_the_deck_height(edition, english, chromium_browser):
    """No slide is cut at the bottom: content height <= reveal's height (+ a few px)."""
    notebook = edition.notebook(english)
    deck = edition.deck(notebook)
    slides = slide_heights.measure_deck(chromium_browser, deck)
    assert slides, f"{deck.name}: no slide measured"
    tall = [s for s in slides if s.too_tall()]
    assert not tall, (
        f"{len(tall)} slide(s) of {deck.name} taller than {tall[0].limit} px "
        f"(split them; `python tools/slide_heights.py {notebook.relative_to(ROOT)}`):\n"
        + "\n".join(s.line() for s in tall)
    )


def _rendering_notebook():
    """A formula with degrees, a long output line, a long error."""
    nb = nbformat.v4.new_notebook()
    title = nbformat.v4.new_markdown_cell(
        "# Rendering\n\nturns of $20°$, $x^2°$ and $\\text{at 20°}$, and $90^\\circ$")
    words = "the hand path measured against the arc of the slerp path"
    table = nbformat.v4.new_code_cell('print("...")')
    table.outputs = [nbformat.v4.new_output(
        "stream", name="stdout", text=f"Euler angles: {words}; {words}\n")]
    error = nbformat.v4.new_code_cell("fail()")
    error.outputs = [nbformat.v4.new_output(
        "error", ename="ValueError", evalue=f"{words} and {words}: {words}",
        traceback=[f"ValueError: {words} and {words}: {words}"])]
    for cell in (title, table, error):
        cell.metadata["slideshow"] = {"slide_type": "-"}
    nb.cells = [title, table, error]
    return nb


@pytest.fixture(scope="module")
def rendering_deck(tmp_path_factory):
    try:
        build_slides.check_node_modules()
    except build_slides.BuildError as err:
        skip_or_fail(str(err))
    out = tmp_path_factory.mktemp("rendering")
    source = out / "99-rendering.ipynb"
    nbformat.write(_rendering_notebook(), source)
    return build_slides.build([source], out)[0]


# Each formula of the slide: [its TeX, superscripts drawn, MathJax errors].
FORMULAS_JS = """
() => MathJax.Hub.getAllJax(Reveal.getCurrentSlide()).map(jax => {
  const frame = document.getElementById(jax.inputID + '-Frame');
  return [jax.originalText, frame.querySelectorAll('.mjx-sup').length,
          frame.querySelectorAll('.mjx-merror').length];
})
"""

# Each output pre: [mime type, lines drawn, font size, overflows sideways, white-space].
OUTPUTS_JS = """
() => [...Reveal.getCurrentSlide().querySelectorAll('.jp-OutputArea-output > pre')]
  .map(pre => {
    const style = getComputedStyle(pre);
    const inner = pre.clientHeight - parseFloat(style.paddingTop)
      - parseFloat(style.paddingBottom);
    return [pre.parentElement.dataset.mimeType,
            Math.round(inner / parseFloat(style.lineHeight)),
            parseFloat(style.fontSize), pre.scrollWidth > pre.clientWidth + 1,
            style.whiteSpace];
  })
"""


def test_degrees_in_formulas_and_long_output_lines(rendering_deck, chromium_browser,
                                                   screenshots):
    view = DeckPage(chromium_browser, rendering_deck)
    try:
        view.show(0, 0)
        formulas = {tex: (sups, errors) for tex, sups, errors in view.page.evaluate(FORMULAS_JS)}
        assert formulas == {
            "20°": (1, 0),  # the degree sign as a superscript circle, like 90^\circ
            "x^2°": (2, 0),  # valid after another superscript
            "\\text{at 20°}": (0, 0),  # text stays text
            "90^\\circ": (1, 0),
        }, formulas
        code_font = view.page.evaluate(
            "() => parseFloat(getComputedStyle(document.querySelector("
            "'.jp-InputArea pre, .highlight pre')).fontSize)")
        (out_mime, out_lines, out_font, out_wide, _), (err_mime, err_lines, _, err_wide, _) = (
            view.page.evaluate(OUTPUTS_JS))
        assert out_mime == "text/plain" and err_mime == "application/vnd.jupyter.stderr"
        # The output line is longer than the slide: kept on one line, not cut
        # mid-word into the next; in a smaller font than the code, still readable.
        assert (out_lines, out_wide) == (1, True)
        assert 15 <= out_font < code_font
        # The error wraps, between words.
        assert err_lines >= 2 and not err_wide
        view.page.screenshot(path=str(screenshots / "rendering-rules.png"))
        assert not view.problems, view.problems
    finally:
        view.close()


def test_index_opens_each_deck_in_course_order(chromium_browser, screenshots):
    index = BUILD / "index.html"
    if not index.exists():
        skip_or_fail("lecture/build/index.html is missing: run `make slides`")
    context = chromium_browser.new_context(viewport=VIEWPORT)
    page = context.new_page()
    try:
        page.goto(index.as_uri())
        links = page.locator("ol.decks a")
        names = [links.nth(k).get_attribute("href") for k in range(links.count())]
        assert names == [build_slides.deck_name(nb) for nb in NOTEBOOKS]
        page.screenshot(path=str(screenshots / "index.png"))
        links.last.click()
        page.wait_for_selector(".reveal.ready", state="attached", timeout=30_000)
        assert page.url.split("#")[0].endswith(names[-1])
    finally:
        context.close()


def test_speaker_view_shows_the_notes(chromium_browser, screenshots):
    with_notes = [
        nb for nb in NOTEBOOKS
        if any(c.metadata.get("slideshow", {}).get("slide_type") == "notes"
               for c in nbformat.read(nb, as_version=4).cells)
    ]
    if not with_notes:
        pytest.skip("no notebook has speaker notes yet")
    notebook = with_notes[0]
    deck = BUILD / build_slides.deck_name(notebook)
    if not deck.exists():
        skip_or_fail(f"{deck.name} is missing: run `make slides`")
    view = DeckPage(chromium_browser, deck)
    try:
        # The first slide that has notes, and its notes' first words.
        h, v, words = view.page.evaluate(
            """() => {
              const aside = document.querySelector('aside.notes');
              const slide = aside.closest('section');
              const idx = Reveal.getIndices(slide);
              return [idx.h, idx.v || 0, aside.textContent.trim().split(/\\s+/).slice(0, 4)];
            }"""
        )
        view.show(h, v)
        with view.page.expect_popup(timeout=15_000) as popup_info:
            view.page.keyboard.press("s")
        popup = popup_info.value
        popup.wait_for_load_state()
        popup.wait_for_function(
            "words => document.body && document.body.innerText.includes(words.join(' '))",
            arg=words, timeout=15_000,
        )
        popup.set_viewport_size(VIEWPORT)
        popup.wait_for_timeout(500)
        popup.screenshot(path=str(screenshots / f"{notebook.stem}-speaker-view.png"))
        popup.close()
        assert not view.remote, view.remote
    finally:
        view.close()


# -- JupyterLab ------------------------------------------------------------------

EULER = "01-euler-angles.ipynb"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _not_course_files(folder, names):
    """Checkpoints, and anything but files and folders (a kernel's sockets)."""
    return [
        name for name in names
        if name == ".ipynb_checkpoints"
        or not (os.path.isfile(os.path.join(folder, name))
                or os.path.isdir(os.path.join(folder, name)))
    ]


def serve_jupyterlab(base, root, **env):
    """Run a JupyterLab server on loopback for ``root``; yield (url, token, root).

    Its settings, workspaces, config and runtime live under ``base``: every
    cell rendered (no virtual scrolling), the kernel started without asking,
    no news fetched.  ``env`` adds variables (such as ``JUPYTER_DATA_DIR``).
    Stops the server when the generator is closed.
    """
    settings = base / "settings"
    for plugin, values in {
        "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {
            "windowingMode": "none", "autoStartDefaultKernel": True},
        "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
            "fetchNews": "false", "checkForUpdates": False},
    }.items():
        path = settings / plugin
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(values))
    port, token = free_port(), os.urandom(12).hex()
    env = dict(os.environ,
               JUPYTERLAB_SETTINGS_DIR=str(settings),
               JUPYTERLAB_WORKSPACES_DIR=str(base / "workspaces"),
               JUPYTER_CONFIG_DIR=str(base / "config"),
               JUPYTER_RUNTIME_DIR=str(base / "runtime"), **env)
    env.pop("MPLBACKEND", None)  # the kernel's inline figures, whatever the caller set
    log = open(base / "jupyterlab.log", "w")  # closed at teardown
    process = subprocess.Popen(
        [sys.executable, "-m", "jupyterlab", "--no-browser", "--allow-root",
         "--ip=127.0.0.1", f"--port={port}", "--ServerApp.port_retries=0",
         f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={root}",
         "--LabApp.expose_app_in_browser=True"],
        cwd=root, env=env, stdout=log, stderr=subprocess.STDOUT,
    )
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 90
    while True:
        try:
            urllib.request.urlopen(f"{url}/api/status?token={token}", timeout=2)
            break
        except OSError:
            if process.poll() is not None or time.monotonic() > deadline:
                process.kill()
                log.close()
                pytest.fail("JupyterLab did not start:\n" + (base / "jupyterlab.log").read_text())
            time.sleep(0.5)
    try:
        yield url, token, root
    finally:
        process.terminate()
        try:
            process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            process.kill()
        log.close()


@pytest.fixture(scope="module")
def jupyterlab(tmp_path_factory):
    """A JupyterLab server on loopback, in a throwaway copy of the notebooks."""
    if not (ROOT / "notebooks" / EULER).exists():
        pytest.skip(f"notebooks/{EULER} has not landed yet: the JupyterLab widget test "
                    "waits for it")
    base = tmp_path_factory.mktemp("lab")
    work = base / "notebooks"
    shutil.copytree(ROOT / "notebooks", work, ignore=_not_course_files)
    yield from serve_jupyterlab(base, work)


# A slider's handle: ipywidgets 7 draws it with jQuery UI, 8 with noUiSlider.
SLIDER_HANDLE = ".ui-slider-handle, .noUi-handle"

# Every code cell of the open notebook: its tags and the types of its outputs.
CELLS_JS = """
() => {
  const panel = window.jupyterapp.shell.currentWidget;
  const cells = panel.content.model.cells;
  const out = [];
  for (let i = 0; i < cells.length; i++) {
    const cell = cells.get(i);
    if (cell.type !== 'code') continue;
    const outputs = [];
    for (let k = 0; k < cell.outputs.length; k++) {
      const o = cell.outputs.get(k).toJSON();
      outputs.push([o.output_type, o.output_type === 'error' ? o.ename + ': ' + o.evalue : '']);
    }
    out.push({tags: cell.getMetadata('tags') || [], count: cell.executionCount,
              outputs: outputs});
  }
  return out;
}
"""


def open_and_run_all(page, url: str, token: str, name: str) -> None:
    """Open notebook ``name`` in JupyterLab and run all its cells; wait until the kernel is idle."""
    page.goto(f"{url}/lab/tree/{name}?token={token}")
    page.wait_for_function(
        "() => window.jupyterapp && window.jupyterapp.shell.currentWidget"
        " && window.jupyterapp.shell.currentWidget.sessionContext"
        " && window.jupyterapp.shell.currentWidget.sessionContext.session"
        " && window.jupyterapp.shell.currentWidget.sessionContext.session.kernel",
        timeout=90_000,
    )
    page.evaluate(
        "() => window.jupyterapp.shell.currentWidget.sessionContext.ready"
    )
    page.evaluate(
        "() => window.jupyterapp.commands.execute('notebook:run-all-cells')"
    )
    page.wait_for_function(
        """() => {
          const p = window.jupyterapp.shell.currentWidget;
          const cells = p.content.model.cells;
          let pending = false;
          for (let i = 0; i < cells.length; i++) {
            const c = cells.get(i);
            if (c.type === 'code' && c.sharedModel.getSource().trim()
                && c.executionCount === null) pending = true;
          }
          return !pending && p.sessionContext.session.kernel.status === 'idle';
        }""",
        timeout=180_000, polling=500,
    )


def test_jupyterlab_runs_01_and_the_euler_widget_redraws(jupyterlab, chromium_browser,
                                                           screenshots):
    url, token, work = jupyterlab
    context = chromium_browser.new_context(viewport={"width": 1400, "height": 1000})
    page = context.new_page()
    problems = []
    page.on("pageerror", lambda err: problems.append(f"page error: {err}"))
    try:
        open_and_run_all(page, url, token, EULER)
        cells = page.evaluate(CELLS_JS)
        errors = [
            (i, o[1]) for i, c in enumerate(cells) for o in c["outputs"]
            if o[0] == "error" and "raises-exception" not in c["tags"]
        ]
        assert not errors, f"{EULER} raised in JupyterLab: {errors}"
        assert page.locator("text=Error displaying widget").count() == 0

        # The Euler-angle widget: an interact with sliders drawing a figure.
        widget = page.locator(".widget-interact").filter(has=page.locator(".widget-slider")).filter(
            has=page.locator("img")).first
        widget.scroll_into_view_if_needed(timeout=30_000)
        image = widget.locator("img").first
        image.wait_for(timeout=30_000)
        before = image.get_attribute("src")
        page.screenshot(path=str(screenshots / "jupyterlab-01-widget-before.png"))
        handle = widget.locator(SLIDER_HANDLE).first
        handle.focus()
        for _ in range(8):
            handle.press("ArrowRight")
        after, deadline = before, time.monotonic() + 60
        while after == before and time.monotonic() < deadline:
            page.wait_for_timeout(250)
            images = widget.locator("img")
            after = images.first.get_attribute("src") if images.count() else before
        assert after != before, "the figure did not change when the slider moved"
        # Let the kernel catch up with the last key press before the screenshot.
        page.wait_for_function(
            "() => window.jupyterapp.shell.currentWidget.sessionContext.session"
            ".kernel.status === 'idle'", timeout=60_000, polling=250,
        )
        page.wait_for_timeout(500)
        page.screenshot(path=str(screenshots / "jupyterlab-01-widget-after.png"))
        widget_errors = widget.locator(
            ".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.stderr']"
        )
        assert widget_errors.count() == 0, widget_errors.first.inner_text()
        assert not problems, problems
    finally:
        context.close()


# -- RISE: the live slideshow (jupyterlab-rise) --------------------------------

# The RISE cell of the Euler widget: on the slide shown, and not a hidden fragment.
WIDGET_SHOWN_JS = """
(index) => {
  const cell = document.querySelectorAll('.jp-Cell')[index];
  if (!cell) return false;
  const slide = cell.closest('section');
  const fragment = cell.closest('.fragment');
  return slide.classList.contains('present')
      && (!fragment || fragment.classList.contains('visible'));
}
"""


def test_rise_slideshow_of_01_moves_the_euler_widget(jupyterlab, chromium_browser, screenshots):
    """01 as a live RISE slideshow: go to the widget's slide, run it, drag a slider."""
    url, token, work = jupyterlab
    source = nbformat.read(ROOT / "notebooks" / EULER, as_version=4)
    index = next(i for i, c in enumerate(source.cells)
                 if c.cell_type == "code" and "widgets.interact(" in c.source
                 and "yaw_deg" in c.source)
    context = chromium_browser.new_context(viewport=VIEWPORT)
    page = context.new_page()
    try:
        open_and_run_all(page, url, token, EULER)
        # The lecturer selects a cell a little before the widget and starts RISE
        # (its toolbar button, the command RISE:slideshow): a new tab.
        start = max(0, index - 6)
        page.evaluate(f"() => {{ window.jupyterapp.shell.currentWidget.content"
                      f".activeCellIndex = {start}; }}")
        with context.expect_page(timeout=60_000) as opened:
            page.evaluate("() => window.jupyterapp.commands.execute('RISE:slideshow')")
        rise = opened.value
        problems = []
        rise.on("pageerror", lambda err: problems.append(f"page error: {err}"))
        rise.wait_for_selector(".reveal .slides section.present", timeout=90_000)
        assert f"/rise/{EULER}" in rise.url
        for _ in range(30):  # next slide / fragment, as the lecturer's Space bar does
            if rise.evaluate(WIDGET_SHOWN_JS, index):
                break
            rise.keyboard.press("Space")
            rise.wait_for_timeout(300)
        assert rise.evaluate(WIDGET_SHOWN_JS, index), "the widget's slide was never shown"
        cell = rise.locator(".jp-Cell").nth(index)
        cell.locator(".jp-InputArea-editor").click()
        rise.keyboard.press("Control+Enter")  # run it in place (Shift+Enter moves on)
        widget = cell.locator(".widget-interact")
        image = widget.locator("img").first
        image.wait_for(timeout=90_000)
        rise.wait_for_timeout(1000)
        before = image.get_attribute("src")
        rise.screenshot(path=str(screenshots / "rise-01-widget-before.png"))
        # Drag the yaw slider (a key press would also turn reveal's page).
        handle = widget.locator(SLIDER_HANDLE).first
        box = handle.bounding_box()
        middle = box["y"] + box["height"] / 2
        rise.mouse.move(box["x"] + box["width"] / 2, middle)
        rise.mouse.down()
        rise.mouse.move(box["x"] + 60, middle, steps=6)
        rise.mouse.up()
        after, deadline = before, time.monotonic() + 60
        while after == before and time.monotonic() < deadline:
            rise.wait_for_timeout(250)
            after = widget.locator("img").first.get_attribute("src")
        assert after != before, "the figure did not change when the slider moved in RISE"
        assert widget.locator(".widget-readout").first.inner_text().strip() != "-25"
        settled, last = 0, after
        while settled < 4 and time.monotonic() < deadline + 30:  # the last frame drawn
            rise.wait_for_timeout(500)
            now = widget.locator("img").first.get_attribute("src")
            settled, last = (settled + 1, last) if now == last else (0, now)
        rise.screenshot(path=str(screenshots / "rise-01-widget-after.png"))
        assert rise.evaluate(WIDGET_SHOWN_JS, index), "the slideshow left the widget's slide"
        assert cell.locator(".jp-OutputArea-output[data-mime-type="
                            "'application/vnd.jupyter.stderr']").count() == 0
        assert not problems, problems
    finally:
        context.close()
