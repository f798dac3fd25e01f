"""Re-execute course notebooks in place, so that their committed outputs are fresh.

Usage (from the repository root, or through ``make execute``)::

    python tools/execute_notebooks.py                      # every notebook
    python tools/execute_notebooks.py notebooks/03-*.ipynb # some of them

Each notebook runs top to bottom in a fresh kernel started in ``notebooks/``
(so ``notebooks/matplotlibrc`` applies, as under JupyterLab and nbval).
Cells tagged ``raises-exception`` may fail; any other error stops with the
cell's message.  Timing metadata is not recorded, so re-running an unchanged
notebook leaves its JSON unchanged apart from image bytes.  Prints the time
each notebook took.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

import nbformat
from jupyter_client.manager import KernelManager
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"


KERNELSPEC = {"name": "python3", "display_name": "Python 3 (ipykernel)", "language": "python"}


def tidy(nb) -> None:
    """Drop authoring metadata (jupytext) and name the kernel the course uses."""
    nb.metadata.pop("jupytext", None)
    nb.metadata["kernelspec"] = dict(KERNELSPEC)
    for cell in nb.cells:
        cell.metadata.pop("lines_to_next_cell", None)
        cell.metadata.pop("execution", None)


def execute(path: Path, timeout: int = 600) -> float:
    """Execute one notebook in place; return the seconds it took."""
    nb = nbformat.read(path, as_version=4)
    tidy(nb)
    # IPC sockets, not TCP ports: kernels started side by side (several
    # authors, or make -j) cannot then race for the same free port.
    # The socket files go in a private temporary folder (an absolute path:
    # the kernel runs in notebooks/, this script wherever it was started).
    sockets = tempfile.mkdtemp(prefix="rotations-kernel-")
    km = KernelManager(kernel_name="python3", transport="ipc",
                       ip=os.path.join(sockets, "ipc"))
    client = NotebookClient(
        nb,
        km=km,
        timeout=timeout,
        kernel_name="python3",
        resources={"metadata": {"path": str(NOTEBOOKS)}},
        record_timing=False,
        store_widget_state=True,
    )
    start = time.perf_counter()
    try:
        client.execute()
    finally:
        if km.has_kernel:  # a kernel manager passed in is ours to shut down
            km.shutdown_kernel()
        shutil.rmtree(sockets, ignore_errors=True)
    elapsed = time.perf_counter() - start
    nbformat.write(nb, path)
    return elapsed


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("notebooks", nargs="*", type=Path,
                        help="notebooks to run (default: all in notebooks/)")
    args = parser.parse_args(argv)
    paths = args.notebooks or sorted(NOTEBOOKS.glob("[0-9][0-9]-*.ipynb"))
    failed = 0
    for path in paths:
        try:
            seconds = execute(path)
        except CellExecutionError as err:
            failed += 1
            print(f"FAILED {path.name}:\n{err}", file=sys.stderr)
            continue
        print(f"{path.name}: {seconds:.1f} s")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
