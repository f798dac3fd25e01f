"""The French edition: catalogues complete and fresh, the staleness check, the built notebooks.

The catalogues (``notebooks/locale/fr/*.po``, ``src/rotations_course/locale/fr/*.po``)
must translate every markdown cell, every shown literal and every package
message, from the English text as it is now.  The tests on a copy edit an
English cell on purpose and check that the check names it.  The last tests
read the French notebooks that ``make slides LANG=fr`` built and executed.
"""

from __future__ import annotations

import json
import re
import shutil

import nbformat
import polib
import pytest
from conftest import EDITIONS, ROOT, skip_or_fail

import translate

FRENCH = EDITIONS[1]
COURSE = translate.notebook_paths()


def test_every_catalogue_is_complete_and_made_from_the_current_english():
    reports = translate.check("fr")
    assert not reports, "run `python tools/translate.py update`, then translate:\n" + \
        translate.format_reports(reports)


# -- the check, on a copy of one notebook and its catalogue ----------------------


@pytest.fixture
def copy_of_03(tmp_path, monkeypatch):
    """notebooks/03 and its French catalogue, copied; the tool pointed at the copy."""
    source = ROOT / "notebooks" / "03-complex-numbers.ipynb"
    shutil.copy2(source, tmp_path / source.name)
    (tmp_path / "locale" / "fr").mkdir(parents=True)
    shutil.copy2(translate.notebook_catalogue(source, "fr"),
                 tmp_path / "locale" / "fr" / (source.stem + ".po"))
    monkeypatch.setattr(translate, "NOTEBOOKS", tmp_path)
    return tmp_path / source.name


def edit_cell(path, index_of_markdown, new_source):
    nb = nbformat.read(path, as_version=4)
    cells = [c for c in nb.cells if c.cell_type == "markdown"]
    cell = cells[index_of_markdown]
    old = cell.source
    cell.source = new_source(old)
    nbformat.write(nb, path)
    return cell.id, old


def problems(lang="fr"):
    return [p for r in translate.check(lang, ["03"]) for p in r.problems]


def test_the_copy_passes_before_any_edit(copy_of_03):
    assert problems() == []


def test_an_edited_english_cell_makes_its_translation_stale(copy_of_03):
    cell_id, old = edit_cell(copy_of_03, 1, lambda s: s.replace("\n", " (edited)\n", 1))
    found = problems()
    assert len(found) == 1, found
    assert found[0].startswith("stale:") and f"(id {cell_id})" in found[0]
    assert "(edited)" in found[0]  # the difference is shown
    with pytest.raises(translate.TranslationError, match="stale"):
        translate.build("fr", copy_of_03.parent / "out", ["03"])


def test_update_keeps_the_old_translation_marked_fuzzy_with_its_english(copy_of_03):
    cell_id, old = edit_cell(copy_of_03, 1, lambda s: s + "\n\nA new sentence.")
    translate.update("fr", ["03"])
    po = polib.pofile(str(copy_of_03.parent / "locale" / "fr" / "03-complex-numbers.po"))
    entry = next(e for e in po if e.msgctxt == cell_id)
    assert "fuzzy" in entry.flags and entry.previous_msgid == old and entry.msgstr
    found = problems()
    assert len(found) == 1 and found[0].startswith("stale:") and "fuzzy" in found[0]


def test_a_new_cell_without_translation_is_missing(copy_of_03):
    nb = nbformat.read(copy_of_03, as_version=4)
    nb.cells.insert(3, nbformat.v4.new_markdown_cell("A cell nobody has translated."))
    nbformat.write(nb, copy_of_03)
    assert any(p.startswith("missing:") and "nobody has translated" in p for p in problems())
    translate.update("fr", ["03"])  # the entry now exists, still empty
    assert any(p.startswith("missing:") for p in problems())


def _retranslate(path, pick, change):
    po = polib.pofile(str(path))
    entry = next(e for e in po if pick(e))
    entry.msgstr = change(entry.msgstr)
    po.save(str(path))


def test_a_code_translation_must_keep_the_fields_of_the_english(copy_of_03):
    catalogue = copy_of_03.parent / "locale" / "fr" / "03-complex-numbers.po"
    _retranslate(catalogue, lambda e: e.msgctxt.endswith(" code") and "{" in e.msgid,
                 lambda s: re.sub(r"\{[^{}]*\}", "{oops}", s, count=1))
    assert any(p.startswith("invalid:") and "fields" in p for p in problems())
    _retranslate(catalogue, lambda e: e.msgctxt.endswith(" code"), lambda s: s[:-1])
    assert any(p.startswith("invalid:") and "not a Python literal" in p for p in problems())


def test_a_markdown_translation_keeps_the_headings(copy_of_03):
    catalogue = copy_of_03.parent / "locale" / "fr" / "03-complex-numbers.po"
    _retranslate(catalogue, lambda e: translate.headings(e.msgid),
                 lambda s: "\n".join(line for line in s.splitlines() if not line.startswith("#")))
    assert any(p.startswith("invalid:") and "headings" in p for p in problems())


def test_an_fstring_inside_underscore_is_refused(tmp_path, monkeypatch):
    module = tmp_path / "m.py"
    module.write_text('x = 1\nprint(_(f"x is {x}"))\n')
    monkeypatch.setattr(translate, "ROOT", tmp_path)
    with pytest.raises(translate.TranslationError, match="named fields|cannot be"):
        translate.package_messages(module)


def test_the_shown_literals_of_a_cell_and_not_the_names():
    source = (
        'a, b = sp.symbols("alpha beta")\n'
        'check("03-polar", polar)\n'
        'print("the angle is", f"{a:.2f} rad")\n'
        'ax.set_title("Roll")\n'
        'data = {"xyz": 1}\n'
        'def f():\n    """A docstring, not shown."""\n    return "two words here"\n'
    )
    found = [lit.text for lit in translate.shown_literals(source)]
    assert found == ['"the angle is"', 'f"{a:.2f} rad"', '"Roll"', '"two words here"']


# -- building a notebook in French -------------------------------------------------


def test_a_translated_notebook_speaks_french_and_keeps_the_code():
    english = ROOT / "notebooks" / "09-why-quaternions.ipynb"
    anchors = translate.anchor_maps("fr")
    nb = translate.translate_notebook(english, "fr", anchors)
    source = nbformat.read(english, as_version=4)
    assert nb.metadata["rotations"]["language"] == "fr"
    assert [c.cell_type for c in nb.cells] == [c.cell_type for c in source.cells]
    assert [c.id for c in nb.cells] == [c.id for c in source.cells]
    setup_calls = [c.source for c in nb.cells if "setup(" in c.source and c.cell_type == "code"]
    assert setup_calls and all("setup(lang='fr')" in s for s in setup_calls)
    assert all(c.outputs == [] for c in nb.cells if c.cell_type == "code")
    # links to sections of 08 lead to 08's French headings
    french_08 = translate.translate_notebook(
        ROOT / "notebooks" / "08-cost-and-performance.ipynb", "fr", anchors)
    targets = {translate.anchor(h) for c in french_08.cells if c.cell_type == "markdown"
               for h in translate.headings(c.source)}
    links = [m.group(2) for c in nb.cells if c.cell_type == "markdown"
             for m in translate._LINK.finditer(c.source)
             if m.group(1) == "08-cost-and-performance.ipynb"]
    assert links, "09 links to sections of 08"
    english_targets = {translate.anchor(h) for c in nbformat.read(
        ROOT / "notebooks" / "08-cost-and-performance.ipynb", as_version=4).cells
        if c.cell_type == "markdown" for h in translate.headings(c.source)}
    for link in links:
        if link in anchors["08-cost-and-performance"].values():
            assert link in targets
        else:  # a link to no heading of 08 (not one the English has either)
            assert link not in english_targets, link


def test_the_package_speaks_french_when_asked(monkeypatch):
    import matplotlib

    matplotlib.use("agg")
    from rotations_course import i18n, plotting

    monkeypatch.delenv(i18n.ENVIRONMENT_VARIABLE, raising=False)
    try:
        i18n.set_language("fr")
        fig = plotting.plot_complex_plane(1 + 1j)
        french = fig.axes[0].get_title()
        i18n.set_language("en")
        english = plotting.plot_complex_plane(1 + 1j).axes[0].get_title()
    finally:
        i18n.set_language(None)
    assert english == "The complex plane"
    assert french == i18n.catalogue("fr")["The complex plane"] != english


def test_the_language_comes_from_the_environment_and_is_checked(monkeypatch):
    from rotations_course import i18n

    i18n.set_language(None)
    monkeypatch.setenv(i18n.ENVIRONMENT_VARIABLE, "fr")
    assert i18n.language() == "fr" and i18n._("correct!") != "correct!"
    monkeypatch.setenv(i18n.ENVIRONMENT_VARIABLE, "de")
    with pytest.raises(ValueError, match="ROTATIONS_LANG=de.*'en' and 'fr'"):
        i18n.language()
    with pytest.raises(ValueError, match="unknown language 'klingon'"):
        i18n.set_language("klingon")
    monkeypatch.delenv(i18n.ENVIRONMENT_VARIABLE)
    assert i18n.language() == "en" and i18n._("no such message") == "no such message"


# -- the French notebooks as built and executed (make slides LANG=fr) -----------


@pytest.mark.parametrize("english", COURSE, ids=lambda p: p.stem)
def test_the_built_french_notebook_ran_in_french(english):
    path = FRENCH.notebook(english)
    nb = nbformat.read(path, as_version=4)
    if nb.metadata.get("rotations", {}).get("language") != "fr":
        skip_or_fail(f"{path.name} is not a French build: run `{FRENCH.make}`")
    text = json.dumps([c.get("outputs", []) for c in nb.cells], ensure_ascii=False)
    assert not re.search(r"/(?:work|root|home|tmp)/", text), "a machine path in the outputs"
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        errors = [o for o in cell.outputs if o.output_type == "error"]
        if "raises-exception" not in cell.metadata.get("tags", []):
            assert not errors, f"{path.name}, cell {cell.id}: {errors[0].ename}"
        out = "".join(o.get("text", "") for o in cell.outputs if o.output_type == "stream")
        for line in out.splitlines():
            if line.startswith(("✔", "✘")):
                assert re.match(r"[✔✘] \d\d-[a-z0-9-]+ : ", line), f"{path.name}: {line!r}"
                assert "correct!" not in line and "not answered" not in line, line
