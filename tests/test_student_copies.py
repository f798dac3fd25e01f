"""Student copies (tools/student_copies.py, ``make student``): stubs that run and check.

For every notebook: no solution text survives in its copy, no output is
left, and the copy runs top to bottom in a fresh kernel (started in a folder
holding the course's matplotlibrc, as the copies are handed out) with each
exercise's ``check`` reporting "not answered yet".  In the same run, right
after each of those checks, the notebook's own solution is put back into the
stub (between the markers, as a learner would write it) and the check run
again must pass; then the stub is run again, so that the rest of the copy
runs exactly as a learner's copy would.
"""

from __future__ import annotations

import copy
import re

import nbformat
import pytest
from conftest import EDITION_IDS, EDITION_PAIRS

import student_copies as sc

NOTEBOOKS = sc.notebook_paths()
ROLE = "student-copies-test"  # cell metadata key marking the cells this test inserts


# -- the stub rules ------------------------------------------------------------


def test_function_body_becomes_raise_not_implemented():
    source = (
        "def conjugate(q):\n"
        '    """The conjugate."""\n'
        "    ### BEGIN SOLUTION\n"
        "    w, x = q.w, q.x\n"
        "    return Quaternion(w, -x, -q.y, -q.z)\n"
        "    ### END SOLUTION\n"
    )
    assert sc.stub_source(source) == (
        "def conjugate(q):\n"
        '    """The conjugate."""\n'
        "    ### BEGIN SOLUTION\n"
        "    raise NotImplementedError\n"
        "    ### END SOLUTION\n"
    )


def test_a_method_body_becomes_raise_not_implemented():
    source = (
        "class A:\n"
        "    def f(self):\n"
        "        ### BEGIN SOLUTION\n"
        "        return 1\n"
        "        ### END SOLUTION\n"
    )
    assert "        raise NotImplementedError\n" in sc.stub_source(source)


def test_top_level_assignments_become_ellipsis_placeholders():
    source = (
        "### BEGIN SOLUTION\n"
        "axis = np.array([0, 0, 1])\n"
        "angle, turns = np.pi / 2, (\n"
        "    1\n"
        ")\n"
        "ratio: float = 0.5\n"
        "axis = axis / 2\n"
        "### END SOLUTION\n"
        "print('after')\n"
    )
    assert sc.stub_source(source) == (
        "### BEGIN SOLUTION\n"
        "axis = ...\n"
        "angle = ...\n"
        "turns = ...\n"
        "ratio = ...\n"
        "### END SOLUTION\n"
        "print('after')\n"
    )


def test_two_regions_in_one_cell():
    source = (
        "### BEGIN SOLUTION\na = 1\n### END SOLUTION\n"
        "def f():\n    ### BEGIN SOLUTION\n    return a\n    ### END SOLUTION\n"
    )
    assert sc.stub_source(source) == (
        "### BEGIN SOLUTION\na = ...\n### END SOLUTION\n"
        "def f():\n    ### BEGIN SOLUTION\n    raise NotImplementedError\n"
        "    ### END SOLUTION\n"
    )


@pytest.mark.parametrize(
    ("source", "fragment"),
    [
        ("### BEGIN SOLUTION\nfor i in range(3):\n    x = i\n### END SOLUTION\n", "For statement"),
        ("### BEGIN SOLUTION\nprint(1)\n### END SOLUTION\n", "Expr statement"),
        ("### BEGIN SOLUTION\nq.w = 1\n### END SOLUTION\n", "'q.w'"),
        ("if True:\n    ### BEGIN SOLUTION\n    x = 1\n    ### END SOLUTION\n",
         "not inside a function"),
        ("### BEGIN SOLUTION\n### END SOLUTION\n", "empty"),
        ("### BEGIN SOLUTION\nx = 1\n", "has no"),
        ("x = 1\n### END SOLUTION\n", "without"),
    ],
)
def test_unclear_regions_stop_the_tool_naming_the_cell(source, fragment):
    with pytest.raises(sc.StubError, match="99-demo.ipynb, cell 3") as err:
        sc.stub_source(source, where="99-demo.ipynb, cell 3")
    assert fragment in str(err.value)


def test_a_solution_tag_without_markers_stops_the_tool():
    nb = nbformat.v4.new_notebook()
    cell = nbformat.v4.new_code_cell("answer = 42")
    cell.metadata["tags"] = ["solution"]
    nb.cells = [nbformat.v4.new_markdown_cell("# T"), cell]
    with pytest.raises(sc.StubError, match=r"99-demo.ipynb, cell 2 \('answer = 42'\).*no"):
        sc.student_copy(nb, "99-demo.ipynb")


def test_write_copies_brings_matplotlibrc_along(tmp_path):
    written = sc.write_copies(NOTEBOOKS[:1], tmp_path)
    assert [p.name for p in written] == [NOTEBOOKS[0].name]
    assert (tmp_path / "matplotlibrc").read_text() == (
        sc.NOTEBOOKS / "matplotlibrc"
    ).read_text()


# -- every notebook ------------------------------------------------------------


def solution_cells(nb) -> list[int]:
    return [
        i for i, c in enumerate(nb.cells)
        if c.cell_type == "code" and sc.find_regions(c.source)
    ]


def next_code_cell(nb, index: int) -> int:
    for j in range(index + 1, len(nb.cells)):
        if nb.cells[j].cell_type == "code":
            return j
    raise AssertionError(f"solution cell {index + 1} is the last code cell: no check follows")


def restore(student_source: str, original_source: str) -> str:
    """Put the original solution regions back between the student copy's markers."""
    s_lines, o_lines = student_source.splitlines(), original_source.splitlines()
    out, pos = [], 0
    for s_reg, o_reg in zip(sc.find_regions(student_source), sc.find_regions(original_source),
                            strict=True):
        out += s_lines[pos : s_reg.begin + 1] + o_lines[o_reg.begin + 1 : o_reg.end]
        pos = s_reg.end
    return "\n".join(out + s_lines[pos:]) + "\n"


def region_text(source: str) -> list[str]:
    lines = source.splitlines()
    return [
        lines[k].strip()
        for r in sc.find_regions(source)
        for k in range(r.begin + 1, r.end)
        if lines[k].strip() and not lines[k].strip().startswith("#")
    ]


def tagged(cell, role, name=None):
    cell = copy.deepcopy(cell)
    cell.id = f"{cell.get('id', 'cell')}-{role}"  # the run repeats cells: ids stay unique
    cell.metadata[ROLE] = role
    if name:
        cell.metadata[ROLE + "-name"] = name
    return cell


def stdout(cell) -> str:
    return "".join(o.get("text", "") for o in cell.outputs if o.output_type == "stream")


# What a check prints, in each edition (the French as a French learner reads it).
NOT_ANSWERED = {"en": "✘ {name}: not answered yet", "fr": "✘ {name} : pas encore de réponse"}
CORRECT = {"en": "✔ {name}: correct!", "fr": "✔ {name} : correct !"}


@pytest.fixture(scope="module", params=EDITION_PAIRS, ids=EDITION_IDS)
def copies(request):
    """(path, original, student copy, language) of one notebook of one edition."""
    edition, english = request.param
    path = edition.notebook(english)
    original = nbformat.read(path, as_version=4)
    return path, original, sc.student_copy(original, path.name), edition.lang


def test_copy_has_stubs_no_solution_and_no_output(copies):
    path, original, student, _ = copies
    indices = solution_cells(original)
    assert indices, f"{path.name} has no solution cell"
    assert solution_cells(student) == indices
    for i in indices:
        stub_lines = [ln.strip() for ln in student.cells[i].source.splitlines()]
        for line in region_text(original.cells[i].source):
            assert line not in stub_lines, f"{path.name}, cell {i + 1}: {line!r} survived"
        for line in region_text(student.cells[i].source):
            assert re.fullmatch(r"raise NotImplementedError|\w+ = \.\.\.", line), line
    for cell in student.cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None
    assert "widgets" not in student.metadata


@pytest.mark.slow
def test_copy_runs_top_to_bottom_and_solutions_put_back_pass(copies, tmp_path):
    from kernel_runner import run as run_notebook

    path, original, student, lang = copies
    run = copy.deepcopy(student)
    run.cells = []
    checks_after = {next_code_cell(student, i): i for i in solution_cells(student)}
    for j, cell in enumerate(student.cells):
        names = sc.check_names(cell.source)
        if j not in checks_after:
            run.cells.append(cell)
            continue
        i = checks_after[j]
        assert names, f"{path.name}: cell {j + 1}, after solution cell {i + 1}, calls no check"
        run.cells.append(tagged(cell, "stub-check", names[0]))
        restored = nbformat.v4.new_code_cell(restore(student.cells[i].source,
                                                     original.cells[i].source))
        run.cells.append(tagged(restored, "restored"))
        run.cells.append(tagged(cell, "restored-check", names[0]))
        run.cells.append(tagged(student.cells[i], "stub-again"))
    (tmp_path / "matplotlibrc").write_text((sc.NOTEBOOKS / "matplotlibrc").read_text())
    # CellError or NotebookTimeout, naming the notebook and the cell, if any cell fails
    run = run_notebook(run, cwd=tmp_path, name=f"student copy of {path.name} ({lang})").notebook
    verdicts = [(c.metadata[ROLE], c.metadata[ROLE + "-name"], stdout(c))
                for c in run.cells if c.metadata.get(ROLE, "").endswith("check")]
    assert len(verdicts) == 2 * len(checks_after)
    for role, name, out in verdicts:
        if role == "stub-check":
            assert NOT_ANSWERED[lang].format(name=name) in out, f"{path.name}: {out!r}"
        else:
            assert CORRECT[lang].format(name=name) in out, \
                f"{path.name} ({lang}), solution put back: {out!r}"


def test_check_submissions_lists_each_exercise_verdict(tmp_path, capsys):
    import check_submissions

    path = sc.NOTEBOOKS / "00-start-here.ipynb"
    original = nbformat.read(path, as_version=4)
    student = sc.student_copy(original, path.name)
    first = solution_cells(student)[0]
    student.cells[first].source = restore(student.cells[first].source,
                                          original.cells[first].source)
    submission = tmp_path / "alice-00.ipynb"
    nbformat.write(student, submission)
    marks = tmp_path / "marks.csv"
    assert check_submissions.main([str(submission), "--csv", str(marks)]) == 0
    out = capsys.readouterr().out
    assert "alice-00.ipynb  ✔ 00-jk-product: correct!" in out
    assert "alice-00.ipynb  ✘ 00-conjugate: not answered yet" in out
    assert "alice-00.ipynb: 1/2 correct" in out
    assert marks.read_text(encoding="utf-8").splitlines()[:2] == [
        "file,exercise,correct,verdict", "alice-00.ipynb,00-jk-product,True,correct!"
    ]
