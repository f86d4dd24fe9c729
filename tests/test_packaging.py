"""What ``pip install`` puts on the path: the project's own import package and nothing else.

Why: the wheel must not claim a generic top-level name (the repository's ``converters/`` folder
installs as ``p4p_sumo.converters``), and the package list in ``pyproject.toml`` is written out by
hand, so a new sub-package that is not listed would silently be left out of the install.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    tomllib = pytest.importorskip("tomli")

REPO_ROOT = Path(__file__).resolve().parent.parent
#: Import name -> folder of the repository it is built from (``[tool.setuptools.package-dir]``).
PACKAGE_ROOTS = {"p4p_sumo": REPO_ROOT / "p4p_sumo", "p4p_sumo.converters": REPO_ROOT / "converters"}


def installed_data_files() -> list[str]:
    """Where the WOMD schema and every shipped weights file must land in the install."""
    weights = sorted(p for p in (REPO_ROOT / "p4p_sumo" / "models" / "weights").iterdir() if p.suffix in (".pt", ".json"))
    assert weights, "no shipped weights in p4p_sumo/models/weights"
    return ["p4p_sumo/converters/proto/womd_scenario.proto", *(str(p.relative_to(REPO_ROOT)) for p in weights)]


def packages_in_tree() -> set[str]:
    """Every folder with an ``__init__.py``, by the import name it installs under."""
    found = set()
    for name, root in PACKAGE_ROOTS.items():
        for init in root.rglob("__init__.py"):
            found.add(".".join([name, *init.parent.relative_to(root).parts]))
    return found


def test_pyproject_lists_every_package_of_the_tree():
    config = tomllib.loads((REPO_ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    assert config["package-dir"] == {name: str(root.relative_to(REPO_ROOT)) for name, root in PACKAGE_ROOTS.items()}
    listed = set(config["packages"])
    tree = packages_in_tree()
    assert listed == tree, f"not listed: {sorted(tree - listed)}; listed but not in the tree: {sorted(listed - tree)}"


def test_pip_install_gives_one_top_level_package(tmp_path):
    # --no-build-isolation builds with this environment's setuptools (no download).
    pytest.importorskip("setuptools", minversion="68")
    # Build from a copy: an in-tree build would leave build/ and *.egg-info in the repository.
    source = tmp_path / "source"
    skip = shutil.ignore_patterns("__pycache__", "*.egg-info", "build")
    for name in ("p4p_sumo", "converters"):
        shutil.copytree(REPO_ROOT / name, source / name, ignore=skip)
    for name in ("pyproject.toml", "README.md"):
        shutil.copy2(REPO_ROOT / name, source / name)
    target = tmp_path / "target"
    pip = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--no-build-isolation",
         "--disable-pip-version-check", "--no-cache-dir", "--target", str(target), str(source)],
        check=False, capture_output=True, text=True,
    )
    assert pip.returncode == 0, pip.stdout + pip.stderr

    # bin/ is where pip --target puts the console script, not an import package.
    assert sorted(p.name for p in (target / "bin").iterdir()) == ["p4p-sumo"]
    top_level = {p.name for p in target.iterdir() if not p.name.endswith(".dist-info")} - {"bin"}
    assert top_level == {"p4p_sumo"}, f"top-level entries besides p4p_sumo: {sorted(top_level - {'p4p_sumo'})}"
    installed = {".".join(init.parent.relative_to(target).parts) for init in target.rglob("__init__.py")}
    assert installed == packages_in_tree()
    missing = [path for path in installed_data_files() if not (target / path).is_file()]
    assert not missing, f"data files not installed: {missing}"
