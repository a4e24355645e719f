"""Fixtures of the thesis tests: a writable copy of the shipped measurements."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from softgrasp_rs import thesis_data


@pytest.fixture
def data_dir(tmp_path: Path) -> Path:
    """A copy of the shipped data directory under ``tmp_path`` ("lab"), free to edit."""
    target = tmp_path / "lab"
    shutil.copytree(thesis_data.shipped_data_dir(), target)
    return target
