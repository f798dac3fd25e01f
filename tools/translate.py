"""The course in other languages: translation catalogues, their check, and the translated notebooks.

Usage (from the repository root)::

    python tools/translate.py update              # refresh every catalogue from the sources
    python tools/translate.py check               # what is missing or stale, or nothing
    python tools/translate.py build --out DIR     # French notebooks (not executed) in DIR
    python tools/translate.py build --execute --out DIR 03 05   # some, executed in French

The English notebooks are the one source: their code is never copied.  The
French lives in gettext ``.po`` catalogues (the format Sphinx and Jupyter Book
use for translations, read and written with polib):

* ``notebooks/locale/fr/NN-name.po``, one per notebook.  Each markdown cell is
  one entry: its ``msgctxt`` is the cell's id, its ``msgid`` the English text
  the translation was made from, its ``msgstr`` the French.  The sentences a
  code cell prints or draws are entries too: ``msgctxt`` "<cell id> code",
  ``msgid`` the Python string literal as written in the cell (quotes and ``f``
  prefix included), ``msgstr`` the Python literal that replaces it, with the
  same ``{fields}``.  Identifiers, SymPy symbol names and exercise names are
  not entries (see ``SKIP_CALLS``); comments stay in English.
* ``src/rotations_course/locale/fr/<module>.po``, one per module of the course
  package: the messages it marks with ``_("...")`` (see
  :mod:`rotations_course.i18n`), read at run time.

``update`` adds an entry for every new cell or message, keeps the translations
of unchanged ones, and marks a translation ``fuzzy`` when its English text
changed (the old English stays beside it, as ``#| msgid``, for the translator
to compare).  ``check`` fails on an entry with no translation, a fuzzy one, a
catalogue made from another text than the notebook's current cell, a
translation that is not a Python literal with the same fields, or a markdown
translation with another number of headings.  ``build`` refuses to build from
a catalogue that does not pass ``check``.

In a translated notebook, links to a section of a notebook (``03-x.ipynb#A-heading``)
lead to the translated heading, and ``setup()`` becomes ``setup(lang="fr")``,
so that the package's verdicts and figures speak French in that notebook.
"""

from __future__ import annotations

import argparse
import ast
import difflib
import re
import string
import sys
from dataclasses import dataclass, field
from pathlib import Path

import nbformat
import polib

import student_copies  # the sibling tools (this folder is on sys.path when it runs)
from kernel_runner import NotebookFailed

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"
PACKAGE = ROOT / "src" / "rotations_course"
#: The languages the course is translated into (English is the source).
LANGUAGES = ("fr",)
CODE = "code"

#: Calls whose string arguments are names, not sentences: SymPy symbols,
#: exercise names, warning filters and the like.
SKIP_CALLS = frozenset({
    "symbols", "Symbol", "Function", "var", "check", "hint", "solution", "get_exercise",
    "filterwarnings", "simplefilter", "set_printoptions", "einsum", "getattr", "hasattr",
    "setattr", "import_module", "startswith", "endswith", "split", "splitlines", "strip",
    "replace", "format_exc", "sympify", "parse_expr", "Integral", "environ", "setdefault",
})
#: Calls and keywords whose string arguments are shown (even a single word).
DISPLAY_CALLS = frozenset({
    "print", "set_title", "set_xlabel", "set_ylabel", "set_zlabel", "suptitle", "title",
    "xlabel", "ylabel", "text", "text2D", "annotate", "legend", "Markdown", "display",
    "FloatSlider", "IntSlider", "FloatText", "Checkbox", "Dropdown", "ToggleButtons",
})
DISPLAY_KEYWORDS = frozenset({"label", "title", "xlabel", "ylabel", "description"})
_WORD = r"[^\W\d_]{2,}"
_PHRASE = re.compile(rf"{_WORD}\W[^\n]*?\b{_WORD}")
_HEADING = re.compile(r"^(#{1,6})\s+(.+?)\s*#*\s*$", re.MULTILINE)
HEADER = {
    "Project-Id-Version": "rotations course",
    "MIME-Version": "1.0",
    "Content-Type": "text/plain; charset=UTF-8",
    "Content-Transfer-Encoding": "8bit",
}


class TranslationError(RuntimeError):
    """A catalogue is missing, incomplete or stale; the message lists what and where."""


# ----------------------------------------------------------------------
# What is translated: markdown cells, shown literals, package messages
# ----------------------------------------------------------------------
@dataclass(frozen=True)
class Literal:
    """A string literal of a cell: its source text and where it stands."""

    text: str
    start: tuple[int, int]  # (line from 1, UTF-8 byte column)
    end: tuple[int, int]


def _literal_value(node) -> str:
    if isinstance(node, ast.Constant):
        return node.value
    return "".join(v.value for v in node.values if isinstance(v, ast.Constant))


def _call_name(node: ast.Call) -> str:
    func = node.func
    return func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")


class _LiteralFinder(ast.NodeVisitor):
    def __init__(self, source: str):
        self.source = source
        self.found: list[Literal] = []
        self.shown = 0

    def _record(self, node, shown: bool) -> None:
        value = _literal_value(node)
        if _PHRASE.search(value) or (shown and re.search(_WORD, value)):
            self.found.append(Literal(ast.get_source_segment(self.source, node),
                                      (node.lineno, node.col_offset),
                                      (node.end_lineno, node.end_col_offset)))

    def _visit_shown(self, node) -> None:
        self.shown += 1
        self.visit(node)
        self.shown -= 1

    def visit_Call(self, node: ast.Call) -> None:
        name = _call_name(node)
        if name in SKIP_CALLS:
            return
        self.visit(node.func)
        for arg in node.args:
            if name in DISPLAY_CALLS:
                self._visit_shown(arg)
            else:
                self.visit(arg)
        for kw in node.keywords:
            if name in DISPLAY_CALLS or kw.arg in DISPLAY_KEYWORDS:
                self._visit_shown(kw.value)
            else:
                self.visit(kw.value)

    def visit_List(self, node) -> None:
        """A list of texts is shown alike: a word beside a phrase counts too (panel titles)."""
        texts = [e for e in node.elts if isinstance(e, ast.Constant) and isinstance(e.value, str)]
        if texts and len(texts) == len(node.elts) and any(_PHRASE.search(e.value) for e in texts):
            self.shown += 1
            self.generic_visit(node)
            self.shown -= 1
        else:
            self.generic_visit(node)

    visit_Tuple = visit_List

    def visit_Constant(self, node: ast.Constant) -> None:
        if isinstance(node.value, str):
            self._record(node, self.shown > 0)

    def visit_JoinedStr(self, node: ast.JoinedStr) -> None:
        self._record(node, self.shown > 0)  # not inside: its fields are code

    def _skip_docstring(self, node) -> None:
        body = node.body
        docstring = body[0] if (body and isinstance(body[0], ast.Expr)
                                and isinstance(body[0].value, ast.Constant)
                                and isinstance(body[0].value.value, str)) else None
        for child in ast.iter_child_nodes(node):
            if child is not docstring:
                self.visit(child)

    visit_FunctionDef = visit_AsyncFunctionDef = visit_ClassDef = _skip_docstring

    def visit_Import(self, node) -> None:
        return

    visit_ImportFrom = visit_Import


def _parse_cell(source: str):
    """The cell's syntax tree, IPython's magics (``%...``, ``!...``) turned into calls.

    IPython's own transformer keeps the lines and columns of the rest.
    """
    if re.search(r"^\s*[%!]", source, re.MULTILINE):
        from IPython.core.inputtransformer2 import TransformerManager

        transformed = TransformerManager().transform_cell(source)
        if transformed.count("\n") == source.count("\n") + (not source.endswith("\n")):
            return ast.parse(transformed)
    return ast.parse(source)


def shown_literals(source: str) -> list[Literal]:
    """The string literals of a code cell that a learner reads (printed, drawn, displayed).

    A literal counts if it holds a phrase (two words), or if it is an argument
    of a call that shows it (``print``, ``set_title``, ``label=`` ...).
    """
    finder = _LiteralFinder(source)
    finder.visit(_parse_cell(source))
    return finder.found


def headings(markdown: str) -> list[str]:
    """The headings of a markdown text, in order (text only)."""
    fence = re.compile(r"^```.*?^```", re.MULTILINE | re.DOTALL)
    return [m.group(2) for m in _HEADING.finditer(fence.sub("", markdown))]


def anchor(heading: str) -> str:
    """The anchor JupyterLab and nbconvert give a heading: its text, spaces as ``-``."""
    return re.sub(r"[*_`]", "", heading).strip().replace(" ", "-")


def template_entries(nb) -> list[polib.POEntry]:
    """The entries of a notebook's catalogue, untranslated, in cell order."""
    entries: list[polib.POEntry] = []
    for number, cell in enumerate(nb.cells):
        if cell.cell_type == "markdown" and cell.source.strip():
            entries.append(polib.POEntry(
                msgctxt=cell.id, msgid=cell.source, msgstr="",
                comment=f"markdown cell {number}"))
        elif cell.cell_type == "code":
            seen = set()
            for lit in shown_literals(cell.source):
                if lit.text in seen:
                    continue
                seen.add(lit.text)
                entries.append(polib.POEntry(
                    msgctxt=f"{cell.id} {CODE}", msgid=lit.text, msgstr="",
                    comment=f"code cell {number}: a Python literal, translated as a Python "
                            "literal with the same {fields}"))
    return entries


def package_messages(module: Path) -> list[tuple[str, int]]:
    """The messages a module marks: (text, line), first occurrence each.

    A message is the literal argument of ``_("...")`` (translated where it is
    shown) or of ``N_("...")`` (only marked: a text kept in a variable, such
    as an exercise's prompt, and passed to ``_`` when shown).
    """
    tree = ast.parse(module.read_text(encoding="utf-8"))
    found: dict[str, int] = {}
    for node in ast.walk(tree):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                and node.func.id in ("_", "N_") and node.args):
            arg = node.args[0]
            if isinstance(arg, ast.JoinedStr):
                raise TranslationError(
                    f"{module.relative_to(ROOT)}:{node.lineno}: an f-string cannot be "
                    "translated: write _(\"... {x} ...\").format(x=...)")
            if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                found.setdefault(arg.value, node.lineno)
    return sorted(found.items(), key=lambda item: item[1])


def package_modules() -> list[Path]:
    return sorted(p for p in PACKAGE.rglob("*.py") if p.name != "i18n.py")


def module_catalogue_name(module: Path) -> str:
    return ".".join(module.relative_to(PACKAGE).with_suffix("").parts) + ".po"


# ----------------------------------------------------------------------
# Catalogues: where they are, update, check
# ----------------------------------------------------------------------
def _selected(paths: list[Path], selection, name) -> list[Path]:
    return [p for p in paths if any(name(p).startswith(str(item)) for item in selection)]


def notebook_paths(selection=()) -> list[Path]:
    """The notebooks (all, or those whose name starts with one of ``selection``)."""
    paths = student_copies.notebook_paths(NOTEBOOKS)
    return _selected(paths, selection, lambda p: p.name) if selection else paths


def selected_modules(selection=()) -> list[Path]:
    """The package's modules (all, or those whose catalogue name starts with ``selection``)."""
    modules = package_modules()
    if not selection:
        return modules
    return _selected(modules, selection, module_catalogue_name)


def _check_selection(selection) -> None:
    for item in selection:
        if not (notebook_paths([item]) or selected_modules([item])):
            raise TranslationError(
                f"nothing is called {item!r}: give a notebook's number or name "
                f"({', '.join(p.stem[:2] for p in notebook_paths())}) or a module's catalogue "
                f"name ({', '.join(module_catalogue_name(m)[:-3] for m in package_modules())})")


def notebook_catalogue(notebook: Path, lang: str) -> Path:
    return notebook.parent / "locale" / lang / (notebook.stem + ".po")


def package_catalogue(module: Path, lang: str) -> Path:
    return PACKAGE / "locale" / lang / module_catalogue_name(module)


def _new_catalogue(lang: str, what: str) -> polib.POFile:
    po = polib.POFile(wrapwidth=78)
    po.metadata = {**HEADER, "Language": lang}
    po.header = f"{what}: the {lang} translation. Written by tools/translate.py update."
    return po


def _key(entry) -> tuple[str | None, str]:
    return (entry.msgctxt, entry.msgid)


def merge(template: list[polib.POEntry], old: polib.POFile | None, lang: str,
          what: str) -> polib.POFile:
    """A catalogue with ``template``'s entries and ``old``'s translations.

    A markdown cell whose text changed keeps its translation, marked fuzzy,
    with the English it was made from as ``previous_msgid``.
    """
    po = _new_catalogue(lang, what)
    exact, by_context = {}, {}
    for entry in (old or []):
        if entry.obsolete:
            continue
        exact[_key(entry)] = entry
        if entry.msgctxt and not entry.msgctxt.endswith(f" {CODE}"):
            by_context[entry.msgctxt] = entry
    for new in template:
        was = exact.get(_key(new))
        if was is None and new.msgctxt in by_context:
            was = by_context[new.msgctxt]
            if was.msgstr or "fuzzy" in was.flags:  # made from another English text
                new.flags.append("fuzzy")
            new.previous_msgid = was.previous_msgid or was.msgid
            new.msgstr = was.msgstr
            new.tcomment = was.tcomment
        elif was is not None:
            new.msgstr = was.msgstr
            new.flags = list(was.flags)
            new.previous_msgid = was.previous_msgid
            new.tcomment = was.tcomment
        po.append(new)
    return po


def _write_if_changed(po: polib.POFile, path: Path) -> bool:
    text = str(po) + "\n"
    if path.exists() and path.read_text(encoding="utf-8") == text:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return True


def _read(path: Path) -> polib.POFile | None:
    return polib.pofile(str(path), wrapwidth=78) if path.exists() else None


def update(lang: str, selection=()) -> list[Path]:
    """Refresh the catalogues (all, or the selected ones); return those written."""
    _check_selection(selection)
    written = []
    for notebook in notebook_paths(selection):
        path = notebook_catalogue(notebook, lang)
        po = merge(template_entries(nbformat.read(notebook, as_version=4)), _read(path),
                   lang, notebook.stem)
        if _write_if_changed(po, path):
            written.append(path)
    for module in selected_modules(selection):
        messages = package_messages(module)
        path = package_catalogue(module, lang)
        if not messages:
            if path.exists():
                path.unlink()
                written.append(path)
            continue
        rel = module.relative_to(PACKAGE.parent).as_posix()
        template = [polib.POEntry(msgid=text, msgstr="", occurrences=[(rel, str(line))])
                    for text, line in messages]
        po = merge(template, _read(path), lang, module_catalogue_name(module)[:-3])
        if _write_if_changed(po, path):
            written.append(path)
    return written


def _fields_of_literal(text: str) -> tuple[str, list]:
    """('f' or 's', the sorted fields) of a Python string literal's source."""
    try:
        # in parentheses: a literal written over several lines parses as one
        node = ast.parse("(" + text.strip() + ")", mode="eval").body
    except SyntaxError as err:
        raise ValueError(f"not a Python literal ({err.msg})") from None
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return "s", sorted(_format_fields(node.value))
    if isinstance(node, ast.JoinedStr):
        fields = [(ast.unparse(v.value), v.conversion,
                   ast.unparse(v.format_spec) if v.format_spec else "")
                  for v in node.values if isinstance(v, ast.FormattedValue)]
        return "f", sorted(fields)
    raise ValueError("not a string literal")


def _format_fields(text: str) -> list[str]:
    try:
        return [f for _, f, _, _ in string.Formatter().parse(text) if f is not None]
    except ValueError:
        return []


def _short_diff(old: str, new: str) -> str:
    lines = difflib.unified_diff(old.splitlines(), new.splitlines(), "translated from",
                                 "the cell now", lineterm="", n=0)
    return "\n".join("        " + line for line in list(lines)[2:12])


@dataclass
class Report:
    """What ``check`` found in one catalogue."""

    catalogue: Path
    problems: list[str] = field(default_factory=list)

    def add(self, text: str) -> None:
        self.problems.append(text)


def check_entries(template: list[polib.POEntry], po: polib.POFile | None, report: Report,
                  kind: str) -> None:
    """Compare a catalogue with what it should translate; add each problem to ``report``."""
    if po is None:
        report.add("the catalogue does not exist: run `python tools/translate.py update`")
        return
    exact = {_key(e): e for e in po if not e.obsolete}
    by_context = {e.msgctxt: e for e in po if not e.obsolete and e.msgctxt}
    wanted = {_key(e) for e in template}
    for new in template:
        where = f"{new.comment or 'message'} (id {new.msgctxt})" if new.msgctxt else \
            f"message {new.msgid[:60]!r}"
        entry = exact.get(_key(new))
        if entry is None:
            old = by_context.get(new.msgctxt)
            if kind == "notebook" and old is not None and not new.msgctxt.endswith(CODE):
                report.add(f"stale: {where} changed since its translation was made from it:\n"
                           + _short_diff(old.msgid, new.msgid))
            else:
                report.add(f"missing: {where} has no translation: {new.msgid[:70]!r}")
            continue
        if "fuzzy" in entry.flags:
            report.add(f"stale: {where} is marked fuzzy (its English changed; the text it "
                       "was made from is the #| msgid above it)")
            continue
        if not entry.msgstr.strip():
            report.add(f"missing: {where} has no translation: {new.msgid[:70]!r}")
            continue
        if kind == "notebook" and new.msgctxt.endswith(CODE):
            try:
                wanted_fields = _fields_of_literal(entry.msgid)
                got_fields = _fields_of_literal(entry.msgstr)
            except ValueError as err:
                report.add(f"invalid: {where}: the translation {entry.msgstr[:60]!r} is {err}")
                continue
            if wanted_fields != got_fields:
                report.add(f"invalid: {where}: the translation {entry.msgstr[:60]!r} has "
                           f"fields {got_fields[1]}, the English {wanted_fields[1]}")
        elif kind == "notebook":
            if len(headings(entry.msgid)) != len(headings(entry.msgstr)):
                report.add(f"invalid: {where}: {len(headings(entry.msgstr))} headings in the "
                           f"translation, {len(headings(entry.msgid))} in the English")
        elif sorted(_format_fields(entry.msgid)) != sorted(_format_fields(entry.msgstr)):
            report.add(f"invalid: {where}: the translation has the fields "
                       f"{sorted(_format_fields(entry.msgstr))}, the English "
                       f"{sorted(_format_fields(entry.msgid))}")
    stale_contexts = {e.msgctxt for e in template
                      if e.msgctxt and not e.msgctxt.endswith(f" {CODE}")}
    for entry in po:
        if entry.msgctxt in stale_contexts:
            continue  # reported above: the same cell, changed
        if not entry.obsolete and _key(entry) not in wanted:
            what = entry.comment or entry.msgid[:60]
            report.add(f"obsolete: {what!r} (id {entry.msgctxt}) is no longer in the "
                       "source: run `python tools/translate.py update`")


def check(lang: str, selection=()) -> list[Report]:
    """The catalogues (all, or the selected ones) that have problems, each with its list."""
    _check_selection(selection)
    reports = []
    for notebook in notebook_paths(selection):
        path = notebook_catalogue(notebook, lang)
        report = Report(path)
        check_entries(template_entries(nbformat.read(notebook, as_version=4)), _read(path),
                      report, "notebook")
        reports.append(report)
    catalogues = []  # (path, catalogue or None) of every selected module, read once
    for module in selected_modules(selection):
        path = package_catalogue(module, lang)
        po = _read(path)
        catalogues.append((path, po))
        messages = package_messages(module)
        if not messages:
            continue
        report = Report(path)
        check_entries([polib.POEntry(msgid=m, msgstr="") for m, _ in messages],
                      po, report, "package")
        reports.append(report)
    _check_consistency(catalogues, reports)
    return [r for r in reports if r.problems]


def _check_consistency(catalogues, reports: list[Report]) -> None:
    """A package message is one entry at run time: two modules must translate it alike.

    ``catalogues`` lists ``(path, catalogue or None)`` of the package's modules.
    """
    seen: dict[str, tuple[str, Path]] = {}
    for path, po in catalogues:
        for entry in (po or []):
            if not entry.msgstr or entry.obsolete:
                continue
            first = seen.setdefault(entry.msgid, (entry.msgstr, path))
            if first[0] != entry.msgstr:
                report = Report(path)
                report.add(f"inconsistent: {entry.msgid[:60]!r} is translated "
                           f"{entry.msgstr[:60]!r} here and {first[0][:60]!r} in "
                           f"{first[1].name}")
                reports.append(report)


def format_reports(reports: list[Report]) -> str:
    lines = []
    for report in reports:
        try:
            where = report.catalogue.relative_to(ROOT)
        except ValueError:
            where = report.catalogue
        lines.append(f"{where}: {len(report.problems)} problem(s)")
        lines.extend(f"  - {p}" for p in report.problems)
    return "\n".join(lines)


# ----------------------------------------------------------------------
# Building the translated notebooks
# ----------------------------------------------------------------------
def _splice(source: str, replacements: list[tuple[tuple[int, int], tuple[int, int], str]]) -> str:
    """Replace (start, end) spans given as (line from 1, UTF-8 byte column) pairs."""
    data = source.encode("utf-8")
    starts = [0]
    for line in data.split(b"\n"):
        starts.append(starts[-1] + len(line) + 1)

    def offset(pos):
        return starts[pos[0] - 1] + pos[1]

    for start, end, text in sorted(replacements, key=lambda r: offset(r[0]), reverse=True):
        data = data[:offset(start)] + text.encode("utf-8") + data[offset(end):]
    return data.decode("utf-8")


def _setup_calls(source: str, lang: str) -> list:
    """Make every ``setup(...)`` call of a cell ``setup(..., lang=LANG)``."""
    tree = _parse_cell(source)
    found = []
    for node in ast.walk(tree):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                and node.func.id == "setup" and not any(k.arg == "lang" for k in node.keywords)):
            args = [ast.get_source_segment(source, a) for a in node.args]
            args += [ast.get_source_segment(source, k) for k in node.keywords]
            text = f"setup({', '.join([*args, f'lang={lang!r}'])})"
            found.append(((node.lineno, node.col_offset),
                          (node.end_lineno, node.end_col_offset), text))
    return found


_LINK = re.compile(r"\]\(((?:[0-9][0-9]-[\w-]+\.ipynb)?)#([^)\s]+)\)")


def anchor_map(nb, po: polib.POFile) -> dict[str, str]:
    """English heading anchor -> translated heading anchor, for one notebook."""
    translated = {e.msgctxt: e.msgstr for e in po}
    mapping = {}
    for cell in nb.cells:
        if cell.cell_type == "markdown" and cell.id in translated:
            for en, fr in zip(headings(cell.source), headings(translated[cell.id]), strict=False):
                mapping[anchor(en)] = anchor(fr)
    return mapping


def anchor_maps(lang: str) -> dict[str, dict[str, str]]:
    """:func:`anchor_map` of every notebook, by its stem (links may lead to any of them)."""
    return {p.stem: anchor_map(nbformat.read(p, as_version=4), _read(notebook_catalogue(p, lang)))
            for p in notebook_paths()}


def translate_notebook(notebook: Path, lang: str, anchors: dict[str, dict[str, str]]):
    """The notebook in ``lang``: markdown and shown literals replaced, outputs cleared."""
    nb = nbformat.read(notebook, as_version=4)
    po = _read(notebook_catalogue(notebook, lang))
    text = {_key(e): e.msgstr for e in po}

    def relink(match):
        target, name = match.group(1), match.group(2)
        stem = Path(target).stem if target else notebook.stem
        return f"]({target}#{anchors.get(stem, {}).get(name, name)})"

    for cell in nb.cells:
        if cell.cell_type == "markdown" and cell.source.strip():
            cell.source = _LINK.sub(relink, text[(cell.id, cell.source)])
        elif cell.cell_type == "code":
            replacements = [(lit.start, lit.end, text[(f"{cell.id} {CODE}", lit.text)])
                            for lit in shown_literals(cell.source)]
            cell.source = _splice(cell.source, replacements)
            cell.source = _splice(cell.source, _setup_calls(cell.source, lang))
            cell.outputs = []
            cell.execution_count = None
    nb.metadata.pop("widgets", None)
    nb.metadata["rotations"] = {"language": lang, "translated_from": notebook.name}
    return nb


def build(lang: str, out: Path, notebooks=(), execute: bool = False, jobs: int = 1) -> list[Path]:
    """Write the notebooks in ``lang`` into ``out`` (executed if asked); return their paths.

    ``jobs`` notebooks are executed at a time (each in its own kernel).

    Raises
    ------
    TranslationError
        If a catalogue is missing, incomplete or stale (the message lists it all).
    """
    paths = notebook_paths(notebooks)
    # the package's catalogues, and the chosen notebooks' (not the others')
    chosen = {notebook_catalogue(p, lang) for p in paths}
    problems = [r for r in check(lang)
                if r.catalogue in chosen or r.catalogue.is_relative_to(PACKAGE)]
    if problems:
        raise TranslationError(
            f"the {lang} catalogues do not match the English notebooks:\n"
            + format_reports(problems))
    anchors = anchor_maps(lang)
    out.mkdir(parents=True, exist_ok=True)
    student_copies.copy_matplotlibrc(out)

    def one(path: Path) -> Path:
        nb = translate_notebook(path, lang, anchors)
        if execute:
            from kernel_runner import run

            result = run(nb, cwd=NOTEBOOKS, name=f"{path.name} ({lang})")
            nb = result.notebook
            print(f"{path.name} ({lang}) executed in {result.seconds:.1f} s", flush=True)
        target = out / path.name
        nbformat.write(nb, target)
        return target

    if jobs > 1 and len(paths) > 1:
        from concurrent.futures import ThreadPoolExecutor

        with ThreadPoolExecutor(jobs) as pool:
            return list(pool.map(one, paths))
    return [one(path) for path in paths]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("command", choices=("update", "check", "build"))
    parser.add_argument("notebooks", nargs="*",
                        help="notebooks, by number or name (default: all)")
    parser.add_argument("--lang", default="fr", choices=LANGUAGES)
    parser.add_argument("--out", type=Path, help="build: the folder for the notebooks")
    parser.add_argument("--execute", action="store_true", help="build: execute them")
    parser.add_argument("--jobs", type=int, default=1, help="build: kernels at a time")
    args = parser.parse_intermixed_args(argv)
    try:
        if args.command == "update":
            written = update(args.lang, args.notebooks)
            for path in written:
                print(f"wrote {path.relative_to(ROOT)}")
            print(f"{len(written)} catalogue(s) changed")
        elif args.command == "check":
            reports = check(args.lang, args.notebooks)
            if reports:
                print(format_reports(reports), file=sys.stderr)
                total = sum(len(r.problems) for r in reports)
                print(f"{total} problem(s) in {len(reports)} catalogue(s)", file=sys.stderr)
                return 1
            print(f"the {args.lang} catalogues are complete and up to date")
        else:
            if args.out is None:
                parser.error("build needs --out DIR")
            built = build(args.lang, args.out, args.notebooks, execute=args.execute,
                          jobs=args.jobs)
            print(f"{len(built)} {args.lang} notebook(s) in {args.out}")
    except TranslationError as err:
        print(f"translate: {err}", file=sys.stderr)
        return 1
    except NotebookFailed as err:  # a French notebook failed to run: the message names the cell
        print(f"translate: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
