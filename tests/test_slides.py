"""The lecture decks built by ``make slides`` (tools/build_slides.py): offline and complete.

These tests read ``lecture/build/``; ``make test`` builds it first (``make
slides``).  Run alone, without a build, they skip and say so (a failure when
ROTATIONS_REQUIRE_BROWSER is set, as in CI).  The browser checks of the same
decks are in test_browser.py.
"""

from __future__ import annotations

import html
import json
import re
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import nbformat
import pytest
from conftest import EDITION_NOTEBOOKS, EDITIONS, skip_or_fail

import build_slides
import student_copies

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = build_slides.notebook_paths()


class _Resources(HTMLParser):
    """The scripts, style sheets, images and links of a page."""

    def __init__(self):
        super().__init__()
        self.loaded: list[str] = []  # what the page loads by itself
        self.links: list[str] = []  # <a href>

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag in ("script", "img", "iframe", "source") and attrs.get("src"):
            self.loaded.append(attrs["src"])
        elif tag == "link" and attrs.get("href"):
            self.loaded.append(attrs["href"])
        elif tag == "a" and attrs.get("href"):
            self.links.append(attrs["href"])


def resources(path: Path) -> _Resources:
    parser = _Resources()
    parser.feed(path.read_text(encoding="utf-8"))
    return parser


class _Text(HTMLParser):
    """The text of a page's slides as a reader sees it (code unhighlighted)."""

    def __init__(self):
        super().__init__()
        self.parts: list[str] = []
        self._skip = 0

    def handle_starttag(self, tag, attrs):
        if tag in ("script", "style"):
            self._skip += 1

    def handle_endtag(self, tag):
        if tag in ("script", "style") and self._skip:
            self._skip -= 1

    def handle_data(self, data):
        if not self._skip:
            self.parts.append(data)


def page_text(html_text: str) -> str:
    parser = _Text()
    parser.feed(html_text)
    return "".join(parser.parts)


def solution_lines(nb) -> list[str]:
    """The lines of the notebook's solutions that appear nowhere else in it."""
    elsewhere = "\n".join(c.source for c in student_copies.student_copy(nb).cells)
    lines = []
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        source = cell.source.splitlines()
        for region in student_copies.find_regions(cell.source):
            for line in source[region.begin + 1 : region.end]:
                line = line.strip()
                if len(line) >= 8 and not line.startswith("#") and line not in elsewhere:
                    lines.append(line)
    return lines


# A check's verdict on a right answer: "✔ 00-jk-product: correct!".
VERDICT_CORRECT = re.compile(r"✔ \d\d-[a-z0-9-]+ ?: correct")  # English or French


# -- the build tool itself (no build needed) --------------------------------


@pytest.mark.parametrize(
    "text",
    [
        '<script src="https://cdn.example/x.js"></script>',
        "<script type='text/javascript' src='//cdn.example/x.js'>",
        '<link rel="stylesheet" href="http://cdn.example/x.css">',
        "@import url(https://fonts.example/css?family=Lato);",
        "src: url('https://fonts.example/a.woff')",
        "import mermaid from 'https://cdn.example/mermaid.mjs';",
    ],
)
def test_remote_resources_are_detected(text):
    assert build_slides.remote_resources(text)


def test_links_and_local_paths_are_not_remote_resources():
    text = (
        '<a href="https://github.com/computationalmodelling/nbval">nbval</a>'
        '<script src="lib/require.js"></script><link rel="stylesheet" href="lib/x.css">'
        "<p>see https://example.org</p>"
    )
    assert build_slides.remote_resources(text) == []


def _tiny_notebook():
    nb = nbformat.v4.new_notebook()
    nb.metadata["widgets"] = {"application/vnd.jupyter.widget-state+json": {"state": {}}}
    title = nbformat.v4.new_markdown_cell("# A *tiny* deck\n\nwith $x^2$")
    title.metadata["slideshow"] = {"slide_type": "slide"}
    widget = nbformat.v4.new_code_cell("interact(f, angle=(0, 90))")
    widget.outputs = [
        nbformat.v4.new_output(
            "display_data",
            data={
                "application/vnd.jupyter.widget-view+json": {
                    "model_id": "abc", "version_major": 2, "version_minor": 0
                },
                "text/plain": "interactive(children=(IntSlider(value=45),))",
            },
        )
    ]
    figure = nbformat.v4.new_code_cell("plt.show()")
    figure.outputs = [
        nbformat.v4.new_output("display_data", data={"image/png": "iVBORw0KGgo=",
                                                     "text/plain": "<Figure>"})
    ]
    notes = nbformat.v4.new_markdown_cell("Say this aloud.")
    notes.metadata["slideshow"] = {"slide_type": "notes"}
    nb.cells = [title, widget, figure, notes]
    return nb


def test_prepare_drops_widget_outputs_and_state_keeps_the_static_figure():
    nb = build_slides.prepare(_tiny_notebook())
    assert "widgets" not in nb.metadata
    assert nb.cells[1].outputs == []
    assert nb.cells[1].source.startswith("interact(")
    assert nb.cells[2].outputs[0]["data"]["image/png"]
    assert nb.metadata["title"] == "A tiny deck"


def test_a_deck_is_offline_and_has_its_notes(tmp_path):
    source = tmp_path / "99-tiny.ipynb"
    nbformat.write(_tiny_notebook(), source)
    deck = build_slides.build_deck(source, tmp_path)
    text = deck.read_text(encoding="utf-8")
    assert build_slides.remote_resources(text) == []
    assert '<aside class="notes">' in text and "Say this aloud." in text
    assert "widget-view+json" not in text and "interactive(children" not in text
    assert "data:image/png;base64,iVBORw0KGgo=" in text
    loaded = resources(deck).loaded
    assert "lib/require.js" in loaded and "lib/jquery.min.js" in loaded
    assert any(src.startswith("lib/mathjax/MathJax.js") for src in loaded)
    assert "lib/reveal.js/plugin/notes/notes.js" in text


def _exercise_notebook():
    """A title, an assignment exercise, a function exercise, a demo check."""
    nb = nbformat.v4.new_notebook()

    def cell(kind, source, slide="fragment", tags=(), outputs=()):
        new = nbformat.v4.new_markdown_cell if kind == "md" else nbformat.v4.new_code_cell
        c = new(source)
        c.metadata["slideshow"] = {"slide_type": slide}
        if tags:
            c.metadata["tags"] = list(tags)
        if kind != "md":
            c.outputs = [nbformat.v4.new_output("stream", name="stdout", text=t)
                         for t in outputs]
        return c

    nb.cells = [
        cell("md", "# Exercises", "slide"),
        cell("code", 'check("99-demo", k * j)', outputs=["✘ 99-demo: the order\n"]),
        cell("md", "**Exercise 99-product.** Compute jk.", "subslide"),
        cell("code", "### BEGIN SOLUTION\nanswer = j * k\n### END SOLUTION",
             tags=["solution"], outputs=["leaked\n"]),
        cell("code", 'check("99-product", answer)', outputs=["✔ 99-product: correct!\n"]),
        cell("md", "**Exercise 99-conj.** Write conj(q).", "subslide"),
        cell("code", "def conj(q):\n    ### BEGIN SOLUTION\n    return q.conjugate()\n"
             "    ### END SOLUTION", tags=["solution"]),
        cell("code", 'check("99-conj", conj)', "subslide",
             outputs=["✔ 99-conj: correct!\n"]),
        cell("md", "Then compare with a classmate."),
    ]
    return nb


def test_the_deck_shows_the_exercise_stubs_and_no_check_of_them():
    nb = build_slides.prepare(_exercise_notebook())
    cells = nb.cells

    def tags(cell):
        return cell.metadata.get("tags", [])

    assert cells[3].source == "### BEGIN SOLUTION\nanswer = ...\n### END SOLUTION"
    assert "raise NotImplementedError" in cells[6].source
    assert "conjugate()" not in cells[6].source
    # The solutions lose their outputs in the deck (tag read by TagRemovePreprocessor) ...
    assert build_slides.SOLUTION in tags(cells[3]) and build_slides.SOLUTION in tags(cells[6])
    # ... the checks of the two exercises are left out ...
    assert build_slides.LEAVE_OUT in tags(cells[4]) and build_slides.LEAVE_OUT in tags(cells[7])
    # ... and the subslide that the second check started now starts at the next cell.
    assert cells[8].metadata.slideshow.slide_type == "subslide"
    # A check that is not an exercise's (a wrong answer shown on purpose) stays.
    assert cells[1].metadata.slideshow.slide_type == "fragment"
    assert build_slides.LEAVE_OUT not in tags(cells[1])
    assert cells[1].outputs[0]["text"].startswith("✘")


def test_a_built_deck_holds_no_solution_and_no_verdict(tmp_path):
    source = tmp_path / "99-exercises.ipynb"
    nbformat.write(_exercise_notebook(), source)
    text = page_text(build_slides.build_deck(source, tmp_path).read_text(encoding="utf-8"))
    assert "answer = ..." in text and "raise NotImplementedError" in text
    for leak in ("j * k", "conjugate()", "leaked", "correct!", 'check("99-product"'):
        assert leak not in text, leak
    assert "✘ 99-demo" in text and "compare with a classmate" in text


def test_a_solution_cell_without_markers_stops_the_build():
    nb = _exercise_notebook()
    nb.cells[3].source = "answer = j * k"
    with pytest.raises(build_slides.BuildError, match="tagged 'solution'"):
        build_slides.prepare(nb, "99-exercises.ipynb")


def _figure_cell(source, tags=(), error=False):
    cell = nbformat.v4.new_code_cell(source)
    cell.metadata["slideshow"] = {"slide_type": "fragment"}
    if tags:
        cell.metadata["tags"] = list(tags)
    cell.outputs = [nbformat.v4.new_output(
        "display_data", data={"image/png": "iVBORw0KGgo=", "text/plain": "<Figure>"})]
    if error:
        cell.outputs.append(nbformat.v4.new_output("error", ename="E", evalue="x",
                                                   traceback=[]))
    return cell


PLOT = "fig, ax = plt.subplots()\nax.plot(x, y)\nax.set_title('t')\nax.legend()\nplt.show()"


def _deck_of_cells(tmp_path, *cells):
    nb = _tiny_notebook()
    nb.cells[2:3] = list(cells)
    source = tmp_path / "99-figure.ipynb"
    nbformat.write(nb, source)
    return build_slides.build_deck(source, tmp_path).read_text(encoding="utf-8")


def test_a_cell_tagged_hide_input_shows_its_figure_without_its_code(tmp_path):
    text = _deck_of_cells(tmp_path, _figure_cell(PLOT, tags=[build_slides.HIDE_INPUT]))
    assert "data:image/png;base64,iVBORw0KGgo=" in text
    assert "set_title" not in page_text(text)


def test_only_the_tag_hides_code_not_the_length_of_a_figure_cell(tmp_path):
    """The old implicit rule (long figure code hidden) is gone: untagged code is shown."""
    hidden = nbformat.v4.new_code_cell("x = 1\ny = 2", metadata={"tags": [build_slides.HIDE_INPUT]})
    hidden.outputs = [nbformat.v4.new_output("stream", name="stdout", text="printed 3\n")]
    text = page_text(_deck_of_cells(tmp_path, _figure_cell(PLOT), hidden))
    assert "set_title" in text and "ax.legend()" in text
    assert "y = 2" not in text and "printed 3" in text


def test_a_cell_tagged_leave_out_is_not_in_the_deck(tmp_path):
    gone = nbformat.v4.new_code_cell("secret_step = 42")
    gone.metadata["tags"] = [build_slides.LEAVE_OUT]
    gone.outputs = [nbformat.v4.new_output("stream", name="stdout", text="secret output\n")]
    text = page_text(_deck_of_cells(tmp_path, gone, _figure_cell("plt.show()")))
    assert "secret_step" not in text and "secret output" not in text
    assert "plt.show()" in text


def test_a_formula_spanning_lines_is_joined_so_no_line_starts_a_list():
    source = (
        "The slide groups it as\n$(aa') + (ab')i\n+ (cd' - c'd)i$: and $x$\n\n"
        "$$a\n+ b$$ and `$HOME\n+ x`\n```\n$a\n+ b$\n```\n"
    )
    assert build_slides.join_inline_math_lines(source) == (
        "The slide groups it as\n$(aa') + (ab')i + (cd' - c'd)i$: and $x$\n\n"
        "$$a\n+ b$$ and `$HOME\n+ x`\n```\n$a\n+ b$\n```\n"
    )


def test_links_to_notebooks_lead_to_their_decks():
    assert build_slides.link_decks(
        "see [01](01-euler-angles.ipynb) and [05](05-quaternion-rotations.ipynb#half)"
        " but not [x](https://example.org/01-a.ipynb)"
    ) == (
        "see [01](01-euler-angles.slides.html) and [05](05-quaternion-rotations.slides.html)"
        " but not [x](https://example.org/01-a.ipynb)"
    )


def test_the_pinned_javascript_has_the_versions_the_template_needs():
    package = json.loads((ROOT / "lecture" / "package.json").read_text(encoding="utf-8"))
    lock = json.loads((ROOT / "lecture" / "package-lock.json").read_text(encoding="utf-8"))
    deps = package["dependencies"]
    assert set(deps) == set(build_slides.REQUIRED_MAJOR)
    for name, major in build_slides.REQUIRED_MAJOR.items():
        assert re.fullmatch(r"\d+\.\d+\.\d+", deps[name]), f"{name} is not pinned: {deps[name]}"
        assert deps[name].split(".")[0] == major, f"{name} {deps[name]}: needs {major}.x"
        assert lock["packages"][f"node_modules/{name}"]["version"] == deps[name]
    assert "://" not in json.dumps(lock), "the lock file names a download address"


# -- the built decks (make slides) -------------------------------------------


@pytest.mark.parametrize(("edition", "english"), EDITION_NOTEBOOKS)
def test_every_deck_is_offline(edition, english):
    deck = edition.deck(edition.notebook(english))
    text = deck.read_text(encoding="utf-8")
    remote = build_slides.remote_resources(text)
    assert not remote, f"{deck.name} loads from the network: {remote[:3]}"
    for ref in resources(deck).loaded:
        parts = urlsplit(ref)
        assert not parts.scheme or parts.scheme == "data", f"{deck.name} loads {ref}"
        if parts.scheme == "data":
            continue
        target = edition.decks / unquote(parts.path)
        assert target.exists(), f"{deck.name} loads {ref}, which is not in its folder"


@pytest.mark.parametrize("edition", EDITIONS, ids=repr)
def test_the_local_style_sheets_fetch_nothing_remote(edition):
    if not (edition.decks / "lib").exists():
        skip_or_fail(f"{edition.decks.relative_to(ROOT)}/lib is missing: run `{edition.make}`")
    for css in (edition.decks / "lib").rglob("*.css"):
        assert build_slides.remote_resources(css.read_text(encoding="utf-8")) == [], css.name
        for ref in re.findall(r"url\(\s*['\"]?([^'\")]+)", css.read_text(encoding="utf-8")):
            if not ref.startswith("data:"):
                assert (css.parent / ref.split("?")[0].split("#")[0]).exists(), (css.name, ref)


@pytest.mark.parametrize(("edition", "english"), EDITION_NOTEBOOKS)
def test_deck_has_speaker_notes_and_no_widget_left(edition, english):
    notebook = edition.notebook(english)
    deck = edition.deck(notebook)
    text = deck.read_text(encoding="utf-8")
    nb = nbformat.read(notebook, as_version=4)
    notes = [c for c in nb.cells if c.metadata.get("slideshow", {}).get("slide_type") == "notes"]
    assert text.count('<aside class="notes">') == len(notes)
    assert "lib/reveal.js/plugin/notes/notes.js" in text and "RevealNotes" in text
    assert "widget-view+json" not in text, "a widget output is left in the deck"
    assert "html-manager" not in text, "the widget renderer would be loaded"
    # The static figures (every PNG outside widget outputs and skipped cells)
    # are all there.
    removed = build_slides.TAG_REMOVAL["remove_cell_tags"] | {build_slides.SOLUTION}
    pngs = [
        o for c in build_slides.prepare(nb).cells
        if c.cell_type == "code" and build_slides.slide_type(c) != "skip"
        and not removed & set(c.metadata.get("tags", []))
        for o in c.outputs if "image/png" in o.get("data", {})
    ]
    assert text.count("data:image/png;base64,") >= len(pngs)


@pytest.mark.parametrize(("edition", "english"), EDITION_NOTEBOOKS)
def test_no_solution_in_any_deck(edition, english):
    """The decks show the exercises' stubs: the solutions are in the notebooks only."""
    notebook = edition.notebook(english)
    deck = edition.deck(notebook)
    text = page_text(deck.read_text(encoding="utf-8"))
    nb = nbformat.read(notebook, as_version=4)
    leaked = [line for line in solution_lines(nb) if line in text]
    assert not leaked, f"{deck.name} shows solution lines: {leaked[:5]}"
    verdicts = VERDICT_CORRECT.findall(text)
    assert not verdicts, f"{deck.name} shows a check's verdict on the solution: {verdicts}"
    if any(student_copies.find_regions(c.source) for c in nb.cells if c.cell_type == "code"):
        assert student_copies.BEGIN in text, f"{deck.name} shows no exercise stub"


@pytest.mark.parametrize(("edition", "english"), EDITION_NOTEBOOKS)
def test_deck_links_lead_to_decks_not_notebooks(edition, english):
    deck = edition.deck(edition.notebook(english))
    for href in resources(deck).links:
        parts = urlsplit(href)
        if parts.scheme or href.startswith("#") or not parts.path:
            continue
        assert not parts.path.endswith(".ipynb"), f"{deck.name} links to {href}"
        name = Path(unquote(parts.path)).name
        if name.endswith(build_slides.DECK_SUFFIX):
            source = ROOT / "notebooks" / (name[: -len(build_slides.DECK_SUFFIX)] + ".ipynb")
            if source.exists():
                assert (deck.parent / Path(unquote(parts.path))).exists(), \
                    f"{deck.name} links to {href}: no such deck"


@pytest.mark.parametrize("edition", EDITIONS, ids=repr)
def test_index_links_every_deck_in_course_order(edition):
    index = edition.decks / "index.html"
    if not index.exists():
        skip_or_fail(f"{index.relative_to(ROOT)} is missing: run `{edition.make}`")
    links = [link for link in resources(index).links if link.endswith(build_slides.DECK_SUFFIX)]
    expected = [build_slides.deck_name(nb) for nb in NOTEBOOKS]
    assert links == expected, f"run `{edition.make}` to rebuild the index"
    text = index.read_text(encoding="utf-8")
    assert build_slides.remote_resources(text) == []
    assert f'<html lang="{edition.lang}">' in text
    for english in NOTEBOOKS:
        title = build_slides.notebook_title(
            nbformat.read(edition.notebook(english), as_version=4))
        assert title and html.escape(title) in text
    # each index leads to the other edition's
    other = "fr/index.html" if edition.lang == "en" else "../index.html"
    if edition.lang == "fr" or (EDITIONS[1].decks / "index.html").exists():
        assert other in resources(index).links


# -- the README's gallery (make gallery) -------------------------------------


def test_gallery_figures_come_from_tagged_cells_and_the_readme_shows_them(tmp_path):
    import gallery

    written, missing = gallery.write(tmp_path)
    for path in written:
        assert path.read_bytes().startswith(b"\x89PNG\r\n\x1a\n"), path.name
    for tag, (stem, _) in gallery.EXPECTED.items():
        if (ROOT / "notebooks" / f"{stem}.ipynb").exists():
            assert tmp_path / f"{tag[len(gallery.PREFIX):]}.png" in written, (
                f"{stem}.ipynb has no cell tagged {tag} with a PNG output"
            )
        else:
            assert any(tag in note for note in missing)
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    shown = re.findall(r"\((lecture/gallery/[a-z0-9-]+\.png)\)", readme)
    assert shown, "the README shows no gallery figure"
    for rel in shown:
        assert (ROOT / rel).exists(), f"README shows {rel}, which is missing: run `make gallery`"
    committed = {p.name for p in gallery.OUT.glob("*.png")}
    assert {p.name for p in written} <= committed, "run `make gallery`"
