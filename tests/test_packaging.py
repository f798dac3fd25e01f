"""The set-up stays coherent: pyproject, environment.yml, Makefile, CI, import cost."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    tomllib = pytest.importorskip("tomli")

ROOT = Path(__file__).resolve().parent.parent


def _name(requirement: str) -> str:
    return re.split(r"[<>=!~\[ ;]", requirement.strip(), maxsplit=1)[0].lower().replace("_", "-")


def _pyproject():
    return tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))


def _conda_names():
    """Package names of environment.yml (conda list and pip list), without a YAML parser."""
    names, pip = set(), set()
    in_pip = in_deps = False
    for line in (ROOT / "environment.yml").read_text(encoding="utf-8").splitlines():
        stripped = line.split("#", 1)[0].rstrip()
        if stripped and not stripped.startswith(" "):
            in_deps = stripped == "dependencies:"
            continue
        if not in_deps:
            continue
        if not stripped.strip().startswith("- "):
            continue
        item = stripped.strip()[2:].strip()
        if item == "pip:":
            in_pip = True
            continue
        indent = len(line) - len(line.lstrip())
        if in_pip and indent >= 6:
            if not item.startswith("-e"):
                pip.add(_name(item))
            continue
        in_pip = False
        names.add(_name(item))
    return names, pip


def test_environment_names_the_runtime_and_test_packages():
    project = _pyproject()["project"]
    wanted = {_name(r) for r in project["dependencies"]}
    wanted |= {_name(r) for r in project["optional-dependencies"]["test"]}
    wanted |= {_name(r) for r in project["optional-dependencies"]["lab"]}
    conda, pip = _conda_names()
    missing = wanted - conda - pip
    assert not missing, f"environment.yml lacks {sorted(missing)}"
    extra = (conda | pip) - wanted - {"python", "pip"}
    assert not extra, f"environment.yml has {sorted(extra)} that pyproject.toml does not"


def test_environment_installs_the_package_editable():
    text = (ROOT / "environment.yml").read_text(encoding="utf-8")
    assert re.search(r"^\s+- -e \.\s*$", text, flags=re.M)


def test_lower_bounds_are_pinned():
    project = _pyproject()["project"]
    reqs = list(project["dependencies"])
    for extra in ("test", "lab"):
        reqs += project["optional-dependencies"][extra]
    unpinned = [r for r in reqs if ">=" not in r]
    assert not unpinned, f"no lower bound on {unpinned}"


def test_ci_runs_the_readme_test_command():
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert "make test" in readme
    assert re.search(r"^\s*(\S+=\S+\s+)*make test\s*$", ci, flags=re.M), ci


def test_makefile_has_the_readme_targets():
    makefile = (ROOT / "Makefile").read_text(encoding="utf-8")
    for target in ("setup", "lab", "test"):
        assert re.search(rf"^{target}:", makefile, flags=re.M), target
    assert "-m venv" in makefile and "notebooks/00-start-here.ipynb" in makefile


def test_import_loads_numpy_only():
    code = (
        "import sys, rotations, rotations.batch;"
        "heavy = [m for m in ('sympy', 'matplotlib', 'scipy', 'IPython') if m in sys.modules];"
        "print(','.join(heavy))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "", f"import rotations pulled in {out.stdout.strip()}"


def test_version_is_consistent():
    import rotations

    assert rotations.__version__ == _pyproject()["project"]["version"]
