"""Make the student copies: every notebook with its solutions replaced by stubs.

Usage (from the repository root, or through ``make student``)::

    python tools/student_copies.py                        # every notebook
    python tools/student_copies.py notebooks/03-*.ipynb   # some of them
    python tools/student_copies.py --out /some/dir        # elsewhere than build/student

In each code cell, the lines between ``### BEGIN SOLUTION`` and
``### END SOLUTION`` (the markers stay, so a learner sees where to write)
become a stub, following the course's exercise convention:

* inside a function body: ``raise NotImplementedError``, at the markers'
  indentation;
* top-level assignments ``name = expression`` (or ``a, b = ...``, or
  ``name: type = ...``): ``name = ...`` for each assigned name, in order.

Anything else between the markers (a loop, a bare expression, an indented
region outside a function) stops the tool with a message naming the notebook
and the cell: the stub would not be clear.  A cell tagged ``solution``
without markers stops it too (its answer would be handed out).  Every output
is cleared, as is the saved widget state; ``notebooks/matplotlibrc`` is copied
along, so the copies draw their figures in the course's style when the kernel
starts in their folder (as JupyterLab does).

``check(name, answer)`` reports both stubs as "not answered yet".

Builds on nbformat only.  It follows nbgrader's conventions (its
``### BEGIN SOLUTION`` markers and ``raise NotImplementedError`` stub, as its
``ClearSolutions`` preprocessor does) and adds the ``name = ...`` stub and the
checks on what a region may hold; nbgrader itself is not used because it
brings a database and a JupyterHub workflow that a course of self-checked
exercises does not need.
"""

from __future__ import annotations

import argparse
import ast
import copy
import re
import shutil
import sys
from dataclasses import dataclass
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"
OUT = ROOT / "build" / "student"
BEGIN = "### BEGIN SOLUTION"
END = "### END SOLUTION"
STUB_RAISE = "raise NotImplementedError"


class StubError(ValueError):
    """A solution region that the tool cannot turn into a clear stub."""


@dataclass
class Region:
    """The lines strictly between a BEGIN and an END marker (0-based, end exclusive)."""

    begin: int  # index of the BEGIN marker line
    end: int  # index of the END marker line
    indent: str


def find_regions(source: str, where: str = "cell") -> list[Region]:
    """The solution regions of a cell's source, checked for pairing."""
    regions, open_at = [], None
    lines = source.splitlines()
    for n, line in enumerate(lines):
        text = line.strip()
        if text == BEGIN:
            if open_at is not None:
                raise StubError(f"{where}: {BEGIN!r} at line {n + 1} before the previous {END!r}")
            open_at = n
        elif text == END:
            if open_at is None:
                raise StubError(f"{where}: {END!r} at line {n + 1} without a {BEGIN!r}")
            indent = lines[open_at][: len(lines[open_at]) - len(lines[open_at].lstrip())]
            regions.append(Region(open_at, n, indent))
            open_at = None
    if open_at is not None:
        raise StubError(f"{where}: {BEGIN!r} at line {open_at + 1} has no {END!r}")
    return regions


def _assigned_names(target, where: str) -> list[str]:
    if isinstance(target, ast.Name):
        return [target.id]
    if isinstance(target, ast.Tuple | ast.List):
        names = []
        for element in target.elts:
            names += _assigned_names(element, where)
        return names
    if isinstance(target, ast.Starred):
        return _assigned_names(target.value, where)
    raise StubError(
        f"{where}: the solution assigns to {ast.unparse(target)!r}; only plain names "
        "(name = expression) can become a placeholder"
    )


def _functions(tree) -> list[ast.AST]:
    return [n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef | ast.AsyncFunctionDef)]


def _stub_lines(source_lines: list[str], region: Region, tree, where: str) -> list[str]:
    body = source_lines[region.begin + 1 : region.end]
    code = [line for line in body if line.strip() and not line.strip().startswith("#")]
    if not code:
        raise StubError(f"{where}: the solution region at line {region.begin + 1} is empty")
    if region.indent:
        # Inside a function: the region's lines (1-based begin+2 .. end) lie in its body.
        first, last = region.begin + 2, region.end
        inside = [
            f for f in _functions(tree)
            if f.lineno < first
            and f.end_lineno >= _last_statement_line(tree, first, last)
            and len(region.indent) > f.col_offset
        ]
        if not inside:
            raise StubError(
                f"{where}: the indented solution region at line {region.begin + 1} is not "
                "inside a function body (it should be the body of a def, or top-level "
                "assignments name = expression)"
            )
        return [region.indent + STUB_RAISE]
    try:
        statements = ast.parse("\n".join(body)).body
    except SyntaxError as err:
        raise StubError(f"{where}: the solution region does not parse on its own: {err}") from None
    names: list[str] = []
    for node in statements:
        if isinstance(node, ast.Assign):
            for target in node.targets:
                names += _assigned_names(target, where)
        elif isinstance(node, ast.AnnAssign) and node.value is not None:
            names += _assigned_names(node.target, where)
        else:
            raise StubError(
                f"{where}: the solution region at line {region.begin + 1} holds a "
                f"{type(node).__name__} statement ({ast.unparse(node).splitlines()[0]!r}); "
                "it must be the body of a function or top-level assignments name = expression"
            )
    names = list(dict.fromkeys(names))
    return [f"{name} = ..." for name in names]


def _last_statement_line(tree, first: int, last: int) -> int:
    """The last line of the statements that start within lines first..last (1-based)."""
    ends = [
        n.end_lineno for n in ast.walk(tree)
        if isinstance(n, ast.stmt) and first <= n.lineno <= last
    ]
    return max(ends, default=last)


def stub_source(source: str, where: str = "cell") -> str:
    """The source of a cell with each solution region replaced by its stub."""
    regions = find_regions(source, where)
    if not regions:
        return source
    try:
        tree = ast.parse(source)
    except SyntaxError as err:
        raise StubError(f"{where}: the cell does not parse: {err}") from None
    lines = source.splitlines()
    out, pos = [], 0
    for region in regions:
        out += lines[pos : region.begin + 1]
        out += _stub_lines(lines, region, tree, where)
        pos = region.end
    out += lines[pos:]
    result = "\n".join(out) + ("\n" if source.endswith("\n") else "")
    try:
        ast.parse(result)
    except SyntaxError as err:  # pragma: no cover - a guard on the rules above
        raise StubError(f"{where}: the student version would not parse: {err}") from None
    return result


def cell_label(notebook_name: str, index: int, cell) -> str:
    first = next((ln.strip() for ln in cell.source.splitlines() if ln.strip()), "")
    return f"{notebook_name}, cell {index + 1} ({first[:50]!r})"


WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"


def student_copy(nb, notebook_name: str = "notebook", keep_outputs: bool = False):
    """The student version of a notebook node (a new node; the input is untouched).

    Parameters
    ----------
    nb : nbformat.NotebookNode
        A course notebook.
    notebook_name : str
        Its file name, for the error messages.
    keep_outputs : bool
        False (``make student``): every output is cleared.  True (the
        learner's workspace, ``tools/workspace.py``): the outputs are kept
        except those of the solution cells, the stored verdicts of the
        exercises' checks (see :func:`verdict_cells`) and the widgets' views
        (dead without a kernel).

    Raises
    ------
    StubError
        A solution region that cannot become a clear stub, or a cell tagged
        ``solution`` without markers.
    """
    nb = copy.deepcopy(nb)
    nb.metadata.pop("widgets", None)
    verdicts = verdict_cells(nb)
    for index, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        where = cell_label(notebook_name, index, cell)
        has_markers = bool(find_regions(cell.source, where))
        if "solution" in cell.metadata.get("tags", []) and not has_markers:
            raise StubError(f"{where}: tagged 'solution' but has no {BEGIN!r} ... {END!r}")
        if has_markers:
            cell.source = stub_source(cell.source, where)
        cell.metadata.pop("execution", None)
        if keep_outputs and not has_markers and index not in verdicts:
            cell.outputs = [o for o in cell.outputs if WIDGET_VIEW not in o.get("data", {})]
            continue
        cell.outputs = []
        cell.execution_count = None
    return nb


def check_names(source: str) -> list[str]:
    """The exercise names that a cell passes to ``check("name", ...)``."""
    return re.findall(r"""\bcheck\(\s*["']([^"']+)["']""", source)


def verdict_cells(nb) -> dict[int, list[str]]:
    """``{cell index: exercise names}`` of the cells holding each exercise's verdict.

    For every exercise name, the *last* code cell calling ``check("name", ...)``
    is the exercise's own check; an earlier call with the same name is the
    notebook's demonstration (00 shows what a wrong answer looks like), whose
    stored output stays.  ``tools/check_submissions.py`` reads the same cells.
    """
    last: dict[str, int] = {}
    for index, cell in enumerate(nb.cells):
        if cell.cell_type == "code":
            for name in check_names(cell.source):
                last[name] = index
    cells: dict[int, list[str]] = {}
    for name, index in last.items():
        cells.setdefault(index, []).append(name)
    return cells


def notebook_paths(folder: Path | None = None) -> list[Path]:
    """The course's notebooks ``NN-name.ipynb`` of ``folder`` (default ``notebooks/``), in order."""
    return sorted((folder or NOTEBOOKS).glob("[0-9][0-9]-*.ipynb"))


def copy_matplotlibrc(folder: Path) -> None:
    """Copy the course's ``notebooks/matplotlibrc`` into ``folder`` (where kernels start)."""
    rc = NOTEBOOKS / "matplotlibrc"
    if rc.exists():
        shutil.copy2(rc, folder / "matplotlibrc")


def write_copies(notebooks=None, out: Path = OUT) -> list[Path]:
    """Write the student copies (and matplotlibrc) into ``out``; return their paths."""
    notebooks = [Path(p) for p in notebooks] if notebooks else notebook_paths()
    copies = []
    for path in notebooks:  # stub every notebook first: write nothing if one fails
        nb = nbformat.read(path, as_version=4)
        copies.append((path.name, student_copy(nb, path.name)))
    out.mkdir(parents=True, exist_ok=True)
    copy_matplotlibrc(out)
    written = []
    for name, nb in copies:
        nbformat.write(nb, out / name)
        written.append(out / name)
    return written


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("notebooks", nargs="*", type=Path,
                        help="notebooks to copy (default: all in notebooks/)")
    parser.add_argument("--out", type=Path, default=OUT,
                        help="output folder (default: build/student)")
    args = parser.parse_args(argv)
    try:
        written = write_copies(args.notebooks, args.out)
    except StubError as err:
        print(f"student_copies: {err}", file=sys.stderr)
        return 1
    for path in written:
        print(path.name)
    print(f"{len(written)} student cop{'y' if len(written) == 1 else 'ies'} in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
