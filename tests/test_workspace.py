"""The learner's workspace (tools/workspace.py, ``make lab``) and solutions on demand.

* The first run writes a copy of every notebook: solutions stubbed, the
  exercises' stored verdicts gone (a demonstration's kept), every other output
  kept, signed so that Jupyter trusts it (checked with a fresh notary reading
  the same database, as the Jupyter server does), matplotlibrc beside them.
* A second run after a learner's edit leaves the edit; a missing copy is
  added; a change of the course notebook is reported, with the command to
  refresh; a refresh keeps the learner's copy as ``NAME.old-DATE.ipynb``.
* ``tools/check_submissions.py`` marks a workspace copy with an answer filled in.
* ``hint`` and ``solution`` print, and fail clearly on an unknown name.
"""

from __future__ import annotations

import datetime
import shutil

import nbformat
import numpy as np
import pytest
from nbformat.sign import NotebookNotary

import check_submissions
import student_copies as sc
import workspace as ws
from rotations_course.exercises import get_exercise, hint, list_exercises, solution
from rotations_course.exercises.solutions import UnknownExercise

DAY = datetime.date(2026, 12, 17)
NOTEBOOKS = sc.notebook_paths()


@pytest.fixture()
def notary(tmp_path):
    """A notary with its own secret and database (not the user's Jupyter data folder)."""
    data = tmp_path / "jupyter-data"
    data.mkdir()
    return NotebookNotary(data_dir=str(data))


@pytest.fixture()
def course(tmp_path, monkeypatch):
    """A throwaway copy of notebooks/, which the tools then read instead of the real one."""
    folder = tmp_path / "notebooks"
    folder.mkdir()
    for path in NOTEBOOKS:
        shutil.copy2(path, folder / path.name)
    shutil.copy2(sc.NOTEBOOKS / "matplotlibrc", folder / "matplotlibrc")
    monkeypatch.setattr(sc, "NOTEBOOKS", folder)
    monkeypatch.setattr(ws, "NOTEBOOKS", folder)
    monkeypatch.setattr(ws, "notebook_paths", lambda: sorted(folder.glob("[0-9][0-9]-*.ipynb")))
    return folder


def _has_outputs(cell):
    return cell.cell_type == "code" and bool(cell.get("outputs"))


def test_first_run_writes_stubbed_signed_copies_with_their_figures(tmp_path, notary):
    out = tmp_path / "workspace"
    added, stale = ws.update(out, DAY, notary)
    assert [p.name for p in added] == [p.name for p in NOTEBOOKS] and not stale
    assert (out / "matplotlibrc").read_text() == (sc.NOTEBOOKS / "matplotlibrc").read_text()
    checker = NotebookNotary(data_dir=notary.data_dir)  # a fresh one, as the server's
    for path in NOTEBOOKS:
        master = nbformat.read(path, as_version=4)
        copy = nbformat.read(out / path.name, as_version=4)
        assert checker.check_signature(copy), f"{path.name}: the copy is not trusted"
        assert len(copy.cells) == len(master.cells)
        verdicts = sc.verdict_cells(master)
        for index, (m, c) in enumerate(zip(master.cells, copy.cells, strict=True)):
            where = f"{path.name}, cell {index}"
            if m.cell_type == "code" and sc.BEGIN in m.source:
                assert c.source == sc.stub_source(m.source), where
                assert c.source != m.source, f"{where}: the solution survived"
            else:
                assert c.source == m.source, where
            if index in verdicts:
                assert not c.outputs, f"{where}: the stored verdict survived"
            elif _has_outputs(m) and sc.BEGIN not in m.source:
                kept = [o for o in m.outputs if sc.WIDGET_VIEW not in o.get("data", {})]
                assert c.outputs == kept, f"{where}: outputs lost"
        images = sum("image/png" in o.get("data", {}) for c in copy.cells
                     for o in c.get("outputs", []))
        masters = sum("image/png" in o.get("data", {}) for c in master.cells
                      for o in c.get("outputs", []))
        assert images == masters, f"{path.name}: {images} of {masters} figures kept"
        record = copy.metadata[ws.META]
        assert record == {"source": f"notebooks/{path.name}",
                          "source_sha256": ws.source_hash(master), "copied": "2026-12-17"}
    # Every verdict of the master copies is gone, except the demonstrations'.
    text = "".join(o.get("text", "") for p in NOTEBOOKS
                   for c in nbformat.read(out / p.name, as_version=4).cells
                   for o in c.get("outputs", []))
    assert "correct!" not in text


def test_the_demonstration_of_a_wrong_answer_keeps_its_output(tmp_path, notary):
    ws.update(tmp_path, DAY, notary)
    copy = nbformat.read(tmp_path / "00-start-here.ipynb", as_version=4)
    demo = [c for c in copy.cells if c.cell_type == "code" and "check(" in c.source
            and c.outputs]
    assert demo and "✘ 00-jk-product" in demo[0].outputs[0].text


def test_a_second_run_keeps_the_learners_edit_and_adds_what_is_missing(tmp_path, notary):
    ws.update(tmp_path, DAY, notary)
    mine = tmp_path / "00-start-here.ipynb"
    nb = nbformat.read(mine, as_version=4)
    nb.cells[-1].source = "# my own attempt\n" + nb.cells[-1].source
    nbformat.write(nb, mine)
    before = mine.read_bytes()
    (tmp_path / "03-complex-numbers.ipynb").unlink()
    added, stale = ws.update(tmp_path, DAY, notary)
    assert [p.name for p in added] == ["03-complex-numbers.ipynb"]
    assert mine.read_bytes() == before
    assert stale == []  # the learner's edit is not an upstream change


def test_an_upstream_change_is_reported_and_a_refresh_keeps_the_old_copy(
        tmp_path, course, notary, capsys):
    out = tmp_path / "workspace"
    ws.update(out, DAY, notary)
    source = course / "03-complex-numbers.ipynb"
    nb = nbformat.read(source, as_version=4)
    nb.cells[0].source += "\n\nA new sentence upstream."
    nbformat.write(nb, source)
    mine = out / "03-complex-numbers.ipynb"
    learner = nbformat.read(mine, as_version=4)
    learner.cells[1].source = "my notes"
    nbformat.write(learner, mine)

    added, stale = ws.update(out, DAY, notary)
    assert added == [] and [(p.name, why) for p, why in stale] == [
        ("03-complex-numbers.ipynb", "changed upstream since your copy of 2026-12-17")]
    assert nbformat.read(mine, as_version=4).cells[1].source == "my notes"

    capsys.readouterr()  # the command line says how to refresh:
    assert ws.main(["--out", str(out)]) == 0
    said = capsys.readouterr().out
    assert "03-complex-numbers.ipynb: changed upstream" in said and "make refresh NB=03" in said

    later = DAY + datetime.timedelta(days=2)
    target, kept = ws.refresh("03", out, later, notary)
    assert kept == out / "03-complex-numbers.old-2026-12-19.ipynb"
    assert nbformat.read(kept, as_version=4).cells[1].source == "my notes"
    fresh = nbformat.read(target, as_version=4)
    assert fresh.cells[0].source.endswith("A new sentence upstream.")
    assert fresh.metadata[ws.META]["copied"] == "2026-12-19"
    assert NotebookNotary(data_dir=notary.data_dir).check_signature(fresh)
    assert ws.update(out, later, notary) == ([], [])
    # A second refresh the same day does not overwrite the first old copy.
    _, again = ws.refresh("03-complex-numbers", out, later, notary)
    assert again.name == "03-complex-numbers.old-2026-12-19-2.ipynb"
    assert kept.exists()


def test_refresh_of_an_unknown_notebook_names_the_notebooks(tmp_path, notary):
    out = tmp_path / "workspace"
    with pytest.raises(ws.WorkspaceError, match=r"no course notebook called '42'.*00-start-here"):
        ws.refresh("42", out, DAY, notary)
    with pytest.raises(ws.WorkspaceError, match="no course notebook called '0'"):
        ws.refresh("0", out, DAY, notary)
    assert not out.exists()  # nothing written


def test_check_submissions_marks_a_workspace_copy_with_an_answer(tmp_path, notary):
    ws.update(tmp_path, DAY, notary)
    mine = tmp_path / "00-start-here.ipynb"
    nb = nbformat.read(mine, as_version=4)
    stub = next(c for c in nb.cells if "answer = ..." in c.source)
    stub.source = stub.source.replace("answer = ...", "answer = j * k")
    nbformat.write(nb, mine)
    results = dict((name, ok) for name, ok, _ in check_submissions.verdicts(mine))
    assert results == {"00-jk-product": True, "00-conjugate": False}


def test_solution_prints_the_notebooks_reference_solution(capsys):
    solution("07-unwrap")
    said = capsys.readouterr().out
    assert " ".join(said.split()).startswith(
        f"Reference solution of 07-unwrap ({get_exercise('07-unwrap').prompt})")
    assert "def lerp_angle(a0, a1, t):" in said and "np.mod(a1 - a0 + np.pi" in said
    assert sc.BEGIN in said and sc.END in said


def test_every_exercise_has_a_solution_to_print():
    from rotations_course.exercises.solutions import solution_text

    for name in list_exercises():
        text = solution_text(name)
        assert text.strip() and "NotImplementedError" not in text, name


def test_hint_prints_the_prompt_and_the_hint_never_the_solution(capsys):
    hint("07-unwrap")
    said = capsys.readouterr().out
    assert max(len(line) for line in said.splitlines()) <= 70  # fits a slide
    words = " ".join(said.split())
    assert words.startswith(f"Exercise 07-unwrap: {get_exercise('07-unwrap').prompt}")
    assert "Hint: wrap the difference" in words and 'solution("07-unwrap")' in words
    assert "np.mod(a1 - a0 + np.pi" not in said


@pytest.mark.parametrize("ask", [hint, solution])
def test_an_unknown_exercise_is_refused_with_the_valid_names(ask, capsys):
    with pytest.raises(UnknownExercise, match=r"no exercise called '06-slerpp'.*07-unwrap"):
        ask("06-slerpp")
    with pytest.raises(TypeError, match="a string like '06-slerp'"):
        ask(6)
    assert capsys.readouterr().out == ""
    assert str(UnknownExercise("no exercise called 'x'")) == "no exercise called 'x'"


# -- the 07 animation: an APNG that plays without a kernel or JavaScript ------------


def _png_frames(data: bytes):
    import io

    from PIL import Image

    image = Image.open(io.BytesIO(data))
    frames = []
    for k in range(getattr(image, "n_frames", 1)):
        image.seek(k)
        frames.append(image.convert("RGB").tobytes())
    return image.size, frames


def test_animated_png_writes_one_frame_per_update_and_refuses_bad_input():
    import matplotlib

    matplotlib.use("agg")
    import matplotlib.pyplot as plt

    from rotations_course.plotting import animated_png

    fig, ax = plt.subplots(figsize=(2, 2), dpi=50)
    ax.set_ylim(0, 5)
    (line,) = ax.plot([0, 1], [0, 0])
    for artists in ((), (line,)):  # drawn in full, and blitted
        png = animated_png(fig, lambda k: line.set_ydata([0, k]), range(5), artists=artists)
        size, frames = _png_frames(png)
        assert size == (200, 200)  # twice the figure's dpi: retina
        assert len(frames) == 5 and len(set(frames)) == 5
    with pytest.raises(ValueError, match="at least two frames, got 1"):
        animated_png(fig, lambda k: None, [0])
    with pytest.raises(ValueError, match="colors must be from 2 to 256, got 300"):
        animated_png(fig, lambda k: None, [0, 1], colors=300)
    plt.close(fig)


def test_animate_skeletons_refuses_motions_of_different_lengths():
    from rotations_course.plotting import animate_skeletons

    with pytest.raises(ValueError, match=r"lengths \[3, 2\], 2 titles, 2 colours"):
        animate_skeletons([np.zeros((3, 2, 3)), np.zeros((2, 2, 3))], [-1, 0],
                          titles=["a", "b"], colors=["r", "b"])


def _images(name):
    nb = nbformat.read(sc.NOTEBOOKS / name, as_version=4)
    return [(i, o) for i, c in enumerate(nb.cells) for o in c.get("outputs", [])
            if "image/png" in o.get("data", {})]


def test_the_stored_07_animation_has_40_frames_and_more_that_move():
    import base64

    found = [o for _, o in _images("07-animation-demo.ipynb")
             if len(_png_frames(base64.b64decode(o["data"]["image/png"]))[1]) > 1]
    assert len(found) == 1, "07 should store exactly one animated PNG"
    size, frames = _png_frames(base64.b64decode(found[0]["data"]["image/png"]))
    assert len(frames) >= 40 and len(set(frames)) >= 40
    assert size[0] >= 1200  # larger frames than the 204 px of the JavaScript player
    assert (sc.NOTEBOOKS / "07-animation-demo.ipynb").stat().st_size < 2_000_000


# Once every notebook is re-executed with setup()'s retina format, this can
# cover them all (today only 07 is).
@pytest.mark.parametrize("name", ["07-animation-demo.ipynb"])
def test_figures_are_stored_at_twice_their_displayed_size(name):
    import base64

    assert _images(name)
    for index, output in _images(name):
        size, _ = _png_frames(base64.b64decode(output["data"]["image/png"]))
        shown = output.get("metadata", {}).get("image/png", {})
        assert (shown.get("width"), shown.get("height")) == (size[0] // 2, size[1] // 2), (
            f"{name}, cell {index}: {size} px shown as {shown}")


def test_the_french_workspace_is_made_from_the_french_notebooks(tmp_path, notary):
    from conftest import EDITIONS

    french = EDITIONS[1]
    source = french.notebook(NOTEBOOKS[3])  # skips (or fails in CI) before make slides LANG=fr
    out = tmp_path / "workspace" / "fr"
    added, stale = ws.update(out, DAY, notary, source=source.parent)
    assert [p.name for p in added] == [p.name for p in NOTEBOOKS] and not stale
    master = nbformat.read(source, as_version=4)
    copy = nbformat.read(out / source.name, as_version=4)
    assert copy.metadata[ws.META]["source"] == f"build/fr/notebooks/{source.name}"
    assert copy.cells[0].source == master.cells[0].source != \
        nbformat.read(NOTEBOOKS[3], as_version=4).cells[0].source
    stubs = [c for c in copy.cells if c.cell_type == "code" and sc.BEGIN in c.source]
    assert stubs and all(c.source == sc.stub_source(m.source) for c, m in zip(
        stubs, [m for m in master.cells if m.cell_type == "code" and sc.BEGIN in m.source],
        strict=True))
    text = "".join(o.get("text", "") for c in copy.cells for o in c.get("outputs", []))
    assert "correct !" not in text and "correct!" not in text
    with pytest.raises(ws.WorkspaceError, match="LANG=fr"):
        ws.update(tmp_path / "elsewhere", DAY, notary, source=tmp_path / "empty")
