"""Build the lecture decks: one offline reveal.js deck per notebook, and an index.

Usage (from the repository root, or through ``make slides``, which first
installs the pinned JavaScript of ``lecture/package.json`` with ``npm ci``)::

    python tools/build_slides.py                        # every notebook
    python tools/build_slides.py notebooks/03-*.ipynb   # some of them
    python tools/build_slides.py --out /some/dir        # elsewhere than lecture/build

Builds on nbconvert: its ``SlidesExporter`` (reveal template, through the
course's template ``lecture/templates/rotations-reveal``) makes each deck from
the notebook as committed, outputs included (nothing is re-executed), and its
``TagRemovePreprocessor`` applies the cell tags listed below.  This tool exists
for what nbconvert does not do: decks that work offline, exercises shown as
the learners get them, and a few fixes of the markdown.

Offline: every script and style sheet is a local copy under ``lib/`` beside
the decks (reveal.js 4, MathJax 2, require.js, jQuery, copied from
``lecture/node_modules``; nbconvert links them from CDNs, and RISE needs a
kernel), so the folder works from ``file://`` or any static web server; the
build fails if any ``http(s)://`` script or style sheet is left in a deck.
Outputs that load a known CDN file get the local copy instead (matplotlib's
animations and font-awesome 4, see ``OUTPUT_REWRITES``).

Markdown: an inline formula written over several lines is put on one line
(see ``join_inline_math_lines``), and a link to another notebook of the course
leads to its deck.

Widgets: a widget needs a kernel, and the notebooks put a static figure next
to every widget, so the slide build drops the widget outputs
(``application/vnd.jupyter.widget-view+json``) and the notebook's saved widget
state; the widget cell's code stays on its slide, the static figure beside it
shows what it draws.

Cell tags (nbconvert's ``TagRemovePreprocessor``, see ``TAG_REMOVAL``):

* ``slide-hide-input``: the deck shows the cell's outputs, not its code.
  Authors tag figure cells whose plotting code (figure size, labels,
  legends) would push the figure below the slide's edge; the figures carry
  their titles, labels and legends.
* ``solution``: the deck shows the cell without outputs (see below).
* ``slide-leave-out``: the deck leaves the cell out.

Exercises: the decks show what the learners get, not the answers.  A cell
with a solution region (``### BEGIN SOLUTION`` ... ``### END SOLUTION``, the
cells tagged ``solution``) shows the stub of ``tools/student_copies.py``
(``raise NotImplementedError``, ``name = ...``) and no output; the
``check(...)`` cell right after it (whose stored output says "correct!") is
tagged ``slide-leave-out`` here, its slide start moved to the next cell.
The solutions are in the notebooks, not in the decks.

Degrees in formulas: MathJax 2 sets ``°`` in ``$20°$`` as a spaced operator;
the template maps ``°`` in TeX to ``{}^{\\circ}`` (outside ``\\text{...}``)
before MathJax parses it, so authors may write either.
"""

from __future__ import annotations

import argparse
import copy
import html
import json
import re
import shutil
import sys
from pathlib import Path

import nbformat

sys.path.insert(0, str(Path(__file__).resolve().parent))
import student_copies  # noqa: E402  (the sibling tool: the exercises' stubs)

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"
LECTURE = ROOT / "lecture"
NODE_MODULES = LECTURE / "node_modules"
TEMPLATES = LECTURE / "templates"
TEMPLATE = "rotations-reveal"
OUT = LECTURE / "build"
DECK_SUFFIX = ".slides.html"

WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"

# Cell tags read by the slide build (see the module docstring).
HIDE_INPUT = "slide-hide-input"
SOLUTION = "solution"
LEAVE_OUT = "slide-leave-out"

# What nbconvert's TagRemovePreprocessor does with them.
TAG_REMOVAL = {
    "remove_input_tags": {HIDE_INPUT},
    "remove_all_outputs_tags": {SOLUTION},
    "remove_cell_tags": {LEAVE_OUT},
}

# The major versions nbconvert's reveal template works with (reveal.js 5 and
# MathJax 3 break it).
REQUIRED_MAJOR = {
    "reveal.js": "4", "mathjax": "2", "requirejs": "2", "jquery": "3", "font-awesome": "4",
}

# What the decks load: (source under lecture/node_modules, destination under lib/).
ASSETS = [
    ("reveal.js/dist/reveal.js", "reveal.js/dist/reveal.js"),
    ("reveal.js/dist/reveal.css", "reveal.js/dist/reveal.css"),
    ("reveal.js/dist/theme/white.css", "reveal.js/dist/theme/white.css"),
    ("reveal.js/dist/theme/fonts/source-sans-pro", "reveal.js/dist/theme/fonts/source-sans-pro"),
    ("reveal.js/plugin/notes", "reveal.js/plugin/notes"),
    ("reveal.js/LICENSE", "reveal.js/LICENSE"),
    ("requirejs/require.js", "require.js"),
    ("jquery/dist/jquery.min.js", "jquery.min.js"),
    ("mathjax/MathJax.js", "mathjax/MathJax.js"),
    ("mathjax/LICENSE", "mathjax/LICENSE"),
    ("mathjax/config/TeX-AMS_CHTML-full.js", "mathjax/config/TeX-AMS_CHTML-full.js"),
    ("mathjax/config/Safe.js", "mathjax/config/Safe.js"),
    ("mathjax/config/local", "mathjax/config/local"),
    ("mathjax/extensions", "mathjax/extensions"),
    ("mathjax/jax/input/TeX", "mathjax/jax/input/TeX"),
    ("mathjax/jax/output/CommonHTML", "mathjax/jax/output/CommonHTML"),
    ("mathjax/jax/element", "mathjax/jax/element"),
    ("mathjax/fonts/HTML-CSS/TeX/woff", "mathjax/fonts/HTML-CSS/TeX/woff"),
    ("mathjax/fonts/HTML-CSS/TeX/otf", "mathjax/fonts/HTML-CSS/TeX/otf"),
    ("mathjax/localization", "mathjax/localization"),
    ("font-awesome/css/font-awesome.min.css", "font-awesome/css/font-awesome.min.css"),
    ("font-awesome/fonts", "font-awesome/fonts"),
]

# CDN addresses that notebook outputs themselves contain, and their local copy:
# matplotlib's animations (FuncAnimation.to_jshtml) draw their buttons with
# font-awesome 4 from a CDN.
OUTPUT_REWRITES = [
    (re.compile(r"(?:https?:)?//[^\s\"'<>]*/font-awesome/4\.[0-9.]+/css/font-awesome(?:\.min)?\.css"),
     "lib/font-awesome/css/font-awesome.min.css"),
]

# nbconvert's SlidesExporter options: every URL points into lib/.
EXPORTER_OPTIONS = {
    "reveal_url_prefix": "lib/reveal.js",
    "require_js_url": "lib/require.js",
    "jquery_url": "lib/jquery.min.js",
    "mathjax_url": "lib/mathjax/MathJax.js?config=TeX-AMS_CHTML-full,Safe",
    "jupyter_widgets_base_url": "lib/",
    "reveal_theme": "white",
    "reveal_transition": "slide",
    "reveal_number": "c/t",
    "reveal_scroll": True,
    "exclude_input_prompt": True,
    "exclude_output_prompt": True,
}

# A script or style sheet fetched from another host: <script src=...>,
# <link href=...>, CSS @import / url(...), a JS module import.
_REMOTE = re.compile(
    r"""<script\b[^>]*\bsrc\s*=\s*["']?\s*(?:https?:)?//[^\s"'>]*"""
    r"""|<link\b[^>]*\bhref\s*=\s*["']?\s*(?:https?:)?//[^\s"'>]*"""
    r"""|@import\s+(?:url\()?\s*["']?\s*(?:https?:)?//[^\s"')]*"""
    r"""|url\(\s*["']?\s*(?:https?:)?//[^\s"')]*"""
    r"""|\bimport\s[^;'"]*\bfrom\s*["']\s*(?:https?:)?//[^\s"']*"""
    r"""|\bimport\s*\(\s*["']\s*(?:https?:)?//[^\s"']*""",
    re.IGNORECASE,
)


class BuildError(RuntimeError):
    """The decks cannot be built; the message says why and what to do."""


def remote_resources(text: str) -> list[str]:
    """The remote scripts and style sheets that an HTML or CSS text would load."""
    return [m.group(0) for m in _REMOTE.finditer(text)]


def notebook_paths() -> list[Path]:
    """The course's notebooks, in course order (their NN- prefix)."""
    return sorted(NOTEBOOKS.glob("[0-9][0-9]-*.ipynb"))


def deck_name(notebook: Path) -> str:
    return notebook.stem + DECK_SUFFIX


def notebook_title(nb) -> str:
    """The first level-1 heading of the notebook, as plain text."""
    for cell in nb.cells:
        if cell.cell_type != "markdown":
            continue
        for line in cell.source.splitlines():
            if line.startswith("# "):
                return re.sub(r"[*_`]", "", line[2:]).strip()
    return ""


def check_node_modules(node_modules: Path = NODE_MODULES) -> dict[str, str]:
    """The installed versions of the decks' JavaScript; fails with a hint if absent."""
    versions = {}
    for package, major in REQUIRED_MAJOR.items():
        meta = node_modules / package / "package.json"
        if not meta.exists():
            raise BuildError(
                f"{package} is not installed in lecture/node_modules: run `make slides` "
                "(or `npm ci` in lecture/) first"
            )
        version = json.loads(meta.read_text(encoding="utf-8"))["version"]
        if version.split(".")[0] != major:
            raise BuildError(
                f"{package} {version} is installed, the decks need {package} {major}.x "
                "(nbconvert's reveal template): see lecture/package.json"
            )
        versions[package] = version
    return versions


def copy_assets(out: Path, node_modules: Path = NODE_MODULES) -> None:
    """Copy the decks' scripts, styles and fonts into ``out/lib``."""
    lib = out / "lib"
    if lib.exists():
        shutil.rmtree(lib)
    for source, dest in ASSETS:
        src, dst = node_modules / source, lib / dest
        dst.parent.mkdir(parents=True, exist_ok=True)
        if src.is_dir():
            shutil.copytree(src, dst)
        else:
            shutil.copy2(src, dst)


def prepare(nb, name: str = "notebook"):
    """A copy of the notebook ready for the slides.

    Widget outputs and state dropped; solutions replaced by their stubs and
    tagged ``solution``, their checks tagged ``slide-leave-out`` (the
    exporter's ``TagRemovePreprocessor`` then removes what the tags say; see
    the module docstring).  ``name`` names the notebook in error messages.
    """
    nb = copy.deepcopy(nb)
    nb.metadata.pop("widgets", None)
    title = notebook_title(nb)
    if title:
        nb.metadata["title"] = title
    stub_solutions(nb, name)
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            cell.source = link_decks(join_inline_math_lines(cell.source))
        if cell.cell_type != "code":
            continue
        cell.outputs = [o for o in cell.outputs if WIDGET_VIEW not in o.get("data", {})]
        for output in cell.outputs:
            data = output.get("data", {})
            if "text/html" in data:
                data["text/html"] = localize(data["text/html"])
    return nb


def slide_type(cell) -> str:
    return cell.metadata.get("slideshow", {}).get("slide_type", "-")


def add_tag(cell, tag: str) -> None:
    tags = cell.metadata.setdefault("tags", [])
    if tag not in tags:
        tags.append(tag)


def stub_solutions(nb, name: str = "notebook") -> None:
    """Solutions become the student copies' stubs; the check after each is left out.

    Changes ``nb`` in place.  A solution cell keeps its slide metadata and is
    tagged ``solution`` (the deck drops its outputs).  The ``check(...)``
    cell that follows it is tagged ``slide-leave-out``; when it starts a
    slide or a subslide, the next cell starts it instead, so the slides keep
    their structure.
    """
    try:
        student = student_copies.student_copy(nb, name)
    except student_copies.StubError as err:
        raise BuildError(f"the solutions cannot be stubbed: {err}") from None
    solution_at = []
    for index, (cell, copied) in enumerate(zip(nb.cells, student.cells, strict=True)):
        if cell.cell_type != "code":
            continue
        if copied.source != cell.source or SOLUTION in cell.metadata.get("tags", []):
            cell.source = copied.source
            add_tag(cell, SOLUTION)
            solution_at.append(index)
    for index in solution_at:
        after = index + 1
        if after < len(nb.cells) and is_check(nb.cells[after]):
            leave_out(nb.cells, after)


def is_check(cell) -> bool:
    """A code cell that checks an exercise: ``check("NN-name", ...)``."""
    return cell.cell_type == "code" and bool(student_copies.check_names(cell.source))


def leave_out(cells, index: int) -> None:
    """Tag ``cells[index]`` to be left out, its slide start moved to the next cell.

    nbconvert's ``remove_cell_tags`` removes the cell; if it started a slide,
    the next cell shown (one that continues a slide) starts it instead.
    """
    cell = cells[index]
    kind = slide_type(cell)
    if kind in ("slide", "subslide"):
        following = next(
            (c for c in cells[index + 1:]
             if slide_type(c) not in ("skip", "notes")
             and LEAVE_OUT not in c.metadata.get("tags", [])),
            None,
        )
        if following is not None and slide_type(following) in ("-", "fragment"):
            following.metadata.setdefault("slideshow", {})["slide_type"] = kind
    add_tag(cell, LEAVE_OUT)


_NOTEBOOK_LINK = re.compile(r"\]\((\d\d-[a-z0-9-]+)\.ipynb(?:#[^)\s]*)?\)")


def link_decks(markdown: str) -> str:
    """Links to a course notebook, ``[...](NN-name.ipynb)``, lead to its deck."""
    return _NOTEBOOK_LINK.sub(lambda m: f"]({m.group(1)}{DECK_SUFFIX})", markdown)


_FENCE = re.compile(r"^(```|~~~).*?^\1[ \t]*$", re.MULTILINE | re.DOTALL)
_MATH_OR_CODE = re.compile(r"`+[^`]*`+|\$\$.+?\$\$|(?<!\\)\$(?!\$)(?:[^$\\]|\\.)+?\$", re.DOTALL)


def join_inline_math_lines(markdown: str) -> str:
    """Put each inline formula ``$...$`` that spans lines on one line.

    nbconvert's markdown parser reads the lines of a paragraph before the
    formulas in it, so a formula whose second line starts with ``+`` or
    ``-`` becomes a list item and stays raw TeX in the deck (JupyterLab sets
    the formulas aside first and shows it right).  Code and ``$$`` blocks are
    left alone; a blank line ends a paragraph, so no formula spans one.
    """

    def fix(match):
        text = match.group(0)
        if text.startswith("`") or text.startswith("$$") or "\n\n" in text:
            return text
        return re.sub(r"[ \t]*\n[ \t]*", " ", text)

    parts, pos = [], 0
    for fence in _FENCE.finditer(markdown):
        parts.append(_MATH_OR_CODE.sub(fix, markdown[pos : fence.start()]))
        parts.append(fence.group(0))
        pos = fence.end()
    parts.append(_MATH_OR_CODE.sub(fix, markdown[pos:]))
    return "".join(parts)


def localize(html_text) -> str:
    """An HTML output with the known CDN addresses replaced by their local copy."""
    if isinstance(html_text, list):
        html_text = "".join(html_text)
    for pattern, local in OUTPUT_REWRITES:
        html_text = pattern.sub(local, html_text)
    return html_text


def make_exporter():
    from nbconvert import SlidesExporter
    from traitlets.config import Config

    config = Config()
    config.SlidesExporter.extra_template_basedirs = [str(TEMPLATES)]
    config.SlidesExporter.template_name = TEMPLATE
    for key, value in EXPORTER_OPTIONS.items():
        setattr(config.SlidesExporter, key, value)
    config.TagRemovePreprocessor.enabled = True
    for key, value in TAG_REMOVAL.items():
        setattr(config.TagRemovePreprocessor, key, value)
    return SlidesExporter(config=config)


def build_deck(notebook: Path, out: Path, exporter=None, lang: str = "en") -> Path:
    """Write the deck of one notebook into ``out``; return its path."""
    exporter = exporter or make_exporter()
    nb = prepare(nbformat.read(notebook, as_version=4), notebook.name)
    body, _ = exporter.from_notebook_node(nb, resources={"metadata": {"name": notebook.stem}})
    remote = remote_resources(body)
    if remote:
        raise BuildError(
            f"{notebook.name}: the deck would load from the network: " + "; ".join(remote[:5])
        )
    if lang != "en":
        body = re.sub(r"<html lang=\"\w+\">", f'<html lang="{lang}">', body, count=1)
    path = out / deck_name(notebook)
    path.write_text(body, encoding="utf-8")
    return path


INDEX_TEMPLATE = """<!DOCTYPE html>
<html lang="{lang}">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>
body {{ font-family: "Source Sans Pro", Helvetica, Arial, sans-serif; max-width: 46em;
       margin: 2em auto; padding: 0 1em; color: #222; line-height: 1.45; }}
h1 {{ font-weight: 600; }}
ol {{ padding-left: 0; list-style: none; }}
li {{ margin: 0.5em 0; font-size: 1.15em; }}
li .nn {{ display: inline-block; width: 2.2em; color: #888; font-variant-numeric: tabular-nums; }}
a {{ color: #2a76dd; text-decoration: none; }}
a:hover {{ text-decoration: underline; }}
.keys {{ color: #555; font-size: 0.95em; border-top: 1px solid #ddd; margin-top: 2em;
         padding-top: 0.5em; }}
kbd {{ border: 1px solid #bbb; border-radius: 3px; padding: 0 0.3em; font-size: 0.9em; }}
</style>
</head>
<body>
<h1>{heading}</h1>
<p>{intro}</p>
<ol class="decks">
{items}
</ol>
<p class="keys">{keys}</p>
<p class="other">{other}</p>
</body>
</html>
"""


# The index's words in each edition (the decks' own text comes from the notebooks).
INDEX_WORDS = {
    "en": {
        "title": "3-D rotations: the lecture decks",
        "heading": "3-D rotations, from complex numbers to quaternions",
        "intro": "The lecture decks, in course order. Each deck is a notebook of the course "
                 "shown as slides; the notebooks themselves run in JupyterLab.",
        "keys": "In a deck: <kbd>&rarr;</kbd>/<kbd>Space</kbd> next, <kbd>&larr;</kbd> "
                "previous, <kbd>S</kbd> speaker view with the notes, <kbd>F</kbd> full "
                "screen, <kbd>Esc</kbd> overview of the slides. To print a deck or save it "
                "as PDF, open it with <code>?print-pdf</code> after its file name and print.",
        "other": '<a href="fr/index.html" hreflang="fr">Version française</a>',
    },
    "fr": {
        "title": "Rotations en 3D : les diapositives du cours",
        "heading": "Rotations en 3D, des nombres complexes aux quaternions",
        "intro": "Les diapositives du cours, dans l’ordre. Chaque présentation est un "
                 "notebook du cours montré en diapositives ; les notebooks eux-mêmes "
                 "s’exécutent dans JupyterLab.",
        "keys": "Dans une présentation : <kbd>&rarr;</kbd>/<kbd>Espace</kbd> suivante, "
                "<kbd>&larr;</kbd> précédente, <kbd>S</kbd> vue de l’orateur avec les notes, "
                "<kbd>F</kbd> plein écran, <kbd>Échap</kbd> vue d’ensemble des diapositives. "
                "Pour imprimer une présentation ou l’enregistrer en PDF, ouvrez-la avec "
                "<code>?print-pdf</code> après le nom du fichier, puis imprimez.",
        "other": '<a href="../index.html" hreflang="en">English edition</a>',
    },
}


def build_index(out: Path, notebooks: list[Path], lang: str = "en") -> Path:
    """Write ``out/index.html`` linking the decks that exist, in course order."""
    items = []
    for notebook in notebooks:
        deck = out / deck_name(notebook)
        if not deck.exists():
            continue
        title = notebook_title(nbformat.read(notebook, as_version=4)) or notebook.stem
        number = notebook.stem[:2]
        items.append(
            f'<li><span class="nn">{number}</span>'
            f'<a href="{html.escape(deck.name)}">{html.escape(title)}</a></li>'
        )
    path = out / "index.html"
    words = INDEX_WORDS[lang]
    if lang == "en" and not (out / "fr" / "index.html").exists():
        words = {**words, "other": ""}
    path.write_text(INDEX_TEMPLATE.format(items="\n".join(items), lang=lang, **words),
                    encoding="utf-8")
    return path


def build(notebooks=None, out: Path = OUT, node_modules: Path = NODE_MODULES,
          lang: str = "en") -> list[Path]:
    """Build the decks of ``notebooks`` (default: all) and the index into ``out``.

    The index lists every notebook of the folder the notebooks come from
    (``notebooks/``, or ``build/fr/notebooks`` for the French edition) whose
    deck exists; ``lang`` is the language of its words.
    """
    check_node_modules(node_modules)
    notebooks = [Path(p) for p in notebooks] if notebooks else notebook_paths()
    if not notebooks:
        raise BuildError("no notebook to build: notebooks/NN-*.ipynb is empty")
    out.mkdir(parents=True, exist_ok=True)
    copy_assets(out, node_modules)
    exporter = make_exporter()
    decks = [build_deck(nb, out, exporter, lang) for nb in notebooks]
    folder = notebooks[0].resolve().parent
    build_index(out, sorted(set(student_copies.notebook_paths(folder))
                            | {p.resolve() for p in notebooks}, key=lambda p: p.name), lang)
    return decks


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("notebooks", nargs="*", type=Path,
                        help="notebooks to turn into decks (default: all in notebooks/)")
    parser.add_argument("--out", type=Path, default=OUT,
                        help="output folder (default: lecture/build)")
    parser.add_argument("--lang", default="en", choices=sorted(INDEX_WORDS),
                        help="the edition: the index's language and the decks' lang attribute "
                             "(the French notebooks come from tools/translate.py)")
    parser.add_argument("--index-only", action="store_true",
                        help="rewrite only the index of the decks already in --out")
    args = parser.parse_args(argv)
    if args.index_only:
        out = args.out.resolve()
        notebooks = args.notebooks or notebook_paths()
        print(build_index(out, sorted(Path(p).resolve() for p in notebooks), args.lang))
        return 0
    try:
        decks = build(args.notebooks, args.out.resolve(), lang=args.lang)
    except BuildError as err:
        print(f"build_slides: {err}", file=sys.stderr)
        return 1
    for deck in decks:
        print(f"{deck.name}")
    print(f"{len(decks)} deck(s) and index.html in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
