"""The learner's workspace: copies of the notebooks of one's own (``make lab``).

Usage (from the repository root, or through ``make lab`` / ``make refresh``)::

    python tools/workspace.py                        # add the missing copies, report changes
    python tools/workspace.py --refresh 03           # a fresh copy of 03 (the old one kept)
    python tools/workspace.py --out /some/dir        # elsewhere than workspace/

On first use it writes into ``workspace/`` (ignored by git) a learner copy of
every notebook: the solutions replaced by the stubs of ``make student``
(``tools/student_copies.py``), the stored verdicts of the exercises' checks
removed, every other output kept (a learner reads the figures before running
anything), and the copy *signed* with nbformat's notary, in the Jupyter data
folder JupyterLab reads, so that JupyterLab trusts its outputs (the HTML and
images show without re-running).  ``notebooks/matplotlibrc`` is copied along:
the kernel starts in ``workspace/`` and draws in the course's style.

A learner's file is never overwritten.  A later run only adds the copies that
are missing, and lists the notebooks whose content (their cells' sources)
changed upstream since the copy was made: each copy records, in its metadata,
the hash of its source and the day it was made.  ``--refresh NAME`` renames
the learner's copy to ``NAME.old-YYYY-MM-DD.ipynb`` and writes a fresh one.

Builds on nbformat (reading, writing, ``NotebookNotary`` for the signature)
and on ``tools/student_copies.py`` for the stubs; nothing in Jupyter keeps a
learner's copies apart from the teacher's, which is why it exists.
"""

from __future__ import annotations

import argparse
import datetime
import hashlib
import json
import sys
from pathlib import Path

import nbformat
from nbformat.sign import NotebookNotary

from student_copies import (
    NOTEBOOKS,
    StubError,
    copy_matplotlibrc,
    notebook_paths,
    student_copy,
)

ROOT = Path(__file__).resolve().parent.parent
WORKSPACE = ROOT / "workspace"
#: Each edition: the notebooks its copies are made from, and its workspace.
#: The French notebooks are built and executed by tools/translate.py
#: (``make lab LANG=fr`` does it first).
EDITIONS = {
    "en": (None, WORKSPACE),
    "fr": (ROOT / "build" / "fr" / "notebooks", WORKSPACE / "fr"),
}
META = "rotations_workspace"  # the notebook metadata key of a workspace copy
REFRESH_HINT = "make refresh NB={stem}"


class WorkspaceError(ValueError):
    """A request the workspace cannot honour (unknown notebook, ...)."""


def source_hash(nb) -> str:
    """SHA-256 of a notebook's cells (types and sources): what a learner reads and edits.

    Outputs are left out: re-executing an unchanged notebook changes the bytes
    of its images, which is no reason to refresh a learner's copy.
    """
    cells = [[cell.cell_type, cell.source] for cell in nb.cells]
    return hashlib.sha256(json.dumps(cells, ensure_ascii=False).encode()).hexdigest()


def learner_copy(nb, name: str, today: datetime.date | None = None, source: Path | None = None):
    """The workspace version of a notebook node: stubs, no verdicts, other outputs kept."""
    copy = student_copy(nb, name, keep_outputs=True)
    where = f"notebooks/{name}"
    if source is not None and source != NOTEBOOKS:
        try:
            where = (source / name).relative_to(ROOT).as_posix()
        except ValueError:
            where = name
    copy.metadata[META] = {
        "source": where,
        "source_sha256": source_hash(nb),
        "copied": (today or datetime.date.today()).isoformat(),
    }
    return copy


def sign(nb, notary: NotebookNotary | None = None) -> None:
    """Sign ``nb`` (mark it trusted) with Jupyter's notary, as JupyterLab checks it."""
    (notary or NotebookNotary()).sign(nb)


def _write(nb, path: Path, notary: NotebookNotary) -> None:
    sign(nb, notary)
    nbformat.write(nb, path)


def _old_name(path: Path, today: datetime.date) -> Path:
    """``03-x.old-2026-12-17.ipynb``, or ``...-2``, ``-3`` if that exists already."""
    base = f"{path.stem}.old-{today.isoformat()}"
    candidate, n = path.with_name(base + ".ipynb"), 2
    while candidate.exists():
        candidate, n = path.with_name(f"{base}-{n}.ipynb"), n + 1
    return candidate


def source_notebooks(source: Path | None = None) -> list[Path]:
    """The notebooks of an edition's folder (default: the English ones), in course order."""
    if source is None or source == NOTEBOOKS:
        return notebook_paths()
    paths = notebook_paths(source)
    if not paths:
        raise WorkspaceError(f"{source} holds no notebook: the French workspace is made from "
                             "the French notebooks, which `make lab LANG=fr` builds first")
    return paths


def find_notebook(name: str, source: Path | None = None) -> Path:
    """The course notebook named ``name``: ``03``, ``03-complex-numbers`` or its file name."""
    stem = name.removesuffix(".ipynb")
    paths = source_notebooks(source)
    matches = [p for p in paths if p.stem == stem or p.stem.startswith(f"{stem}-")]
    if not matches:
        known = ", ".join(p.stem for p in paths)
        raise WorkspaceError(f"no course notebook called {name!r}; the notebooks are: {known}")
    return matches[0]  # one at most: the numbers NN are unique


def update(out: Path = WORKSPACE, today: datetime.date | None = None,
           notary: NotebookNotary | None = None,
           source: Path | None = None) -> tuple[list[Path], list[tuple[Path, str]]]:
    """Add the missing copies to ``out``; return (added, [(copy, why it is out of date)]).

    ``source`` is the folder of the notebooks the copies are made from (the
    French edition's: ``build/fr/notebooks``).
    """
    today = today or datetime.date.today()
    notary = notary or NotebookNotary()
    out.mkdir(parents=True, exist_ok=True)
    copy_matplotlibrc(out)  # the course's, not the learner's: kept current
    added, stale = [], []
    sources = [(path, nbformat.read(path, as_version=4)) for path in source_notebooks(source)]
    missing = [(path, nb) for path, nb in sources if not (out / path.name).exists()]
    copies = [(path, learner_copy(nb, path.name, today, source)) for path, nb in missing]
    for path, copy in copies:  # every copy made first: nothing written if one fails
        _write(copy, out / path.name, notary)
        added.append(out / path.name)
    for path, nb in sources:
        if (out / path.name) in added:
            continue
        mine = nbformat.read(out / path.name, as_version=4)
        record = mine.metadata.get(META, {})
        if "source_sha256" not in record:
            why = "not made by the workspace tool (no record of its source)"
        elif record["source_sha256"] != source_hash(nb):
            why = f"changed upstream since your copy of {record['copied']}"
        else:
            continue
        stale.append((out / path.name, why))
    return added, stale


def refresh(name: str, out: Path = WORKSPACE, today: datetime.date | None = None,
            notary: NotebookNotary | None = None,
            source: Path | None = None) -> tuple[Path, Path | None]:
    """A fresh copy of one notebook; the learner's copy is renamed, never lost.

    Returns
    -------
    (Path, Path or None)
        The fresh copy, and where the learner's copy now is (None if there was none).
    """
    today = today or datetime.date.today()
    path = find_notebook(name, source)
    copy = learner_copy(nbformat.read(path, as_version=4), path.name, today, source)
    target = out / path.name
    out.mkdir(parents=True, exist_ok=True)
    kept = None
    if target.exists():
        kept = _old_name(target, today)
        target.rename(kept)
    _write(copy, target, notary or NotebookNotary())
    return target, kept


def _shown(path: Path) -> str:
    try:
        return str(path.relative_to(Path.cwd()))
    except ValueError:
        return str(path)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=None,
                        help="the workspace folder (default: workspace/, workspace/fr/)")
    parser.add_argument("--lang", default="en", choices=sorted(EDITIONS),
                        help="the edition (fr: copies of the French notebooks, in workspace/fr)")
    parser.add_argument("--refresh", metavar="NOTEBOOK",
                        help="replace this notebook's copy by a fresh one, keeping yours "
                             "beside it (e.g. 03 or 03-complex-numbers)")
    args = parser.parse_args(argv)
    source, default_out = EDITIONS[args.lang]
    args.out = args.out or default_out
    try:
        if args.refresh:
            target, kept = refresh(args.refresh, args.out, source=source)
            if kept:
                print(f"your copy is now {_shown(kept)}")
            print(f"fresh copy: {_shown(target)}")
            return 0
        added, stale = update(args.out, source=source)
    except (StubError, WorkspaceError) as err:
        print(f"workspace: {err}", file=sys.stderr)
        return 1
    if added:
        print(f"workspace: {len(added)} new cop{'y' if len(added) == 1 else 'ies'} in "
              f"{_shown(args.out)}: " + ", ".join(p.name for p in added))
    else:
        print(f"workspace: {_shown(args.out)} has every notebook; your files are left as they are")
    for path, why in stale:
        stem = path.stem
        hint = REFRESH_HINT.format(stem=stem.split('-')[0])
        if args.lang != "en":
            hint += f" LANG={args.lang}"
        print(f"  {path.name}: {why}; for the new version (yours is kept as "
              f"{stem}.old-DATE.ipynb): {hint}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
