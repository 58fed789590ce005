"""Shared fixtures of the Python tests: the evaluation package on sys.path, the scene, the binary."""

import sys
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO_ROOT / "scripts"))


@pytest.fixture(scope="session")
def cornell_box() -> Path:
    return REPO_ROOT / "scenes" / "cornell_box.gltf"


@pytest.fixture(scope="session")
def xilight() -> Path:
    """$XILIGHT (CTest passes the target's path), else the release build."""
    from xilight_eval import xilight_runner

    return xilight_runner.binary()
