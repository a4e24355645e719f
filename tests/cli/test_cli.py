"""The ``softgrasp`` dispatcher: version, help, unknown commands."""

from __future__ import annotations

import subprocess
import sys

import pytest

import softgrasp_rs
from softgrasp_rs.cli import main


def test_version(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0
    assert softgrasp_rs.__version__ in capsys.readouterr().out


def test_no_command_prints_help(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([]) == 2
    assert "COMMAND" in capsys.readouterr().out


def test_unknown_command_is_a_usage_error() -> None:
    with pytest.raises(SystemExit) as exc:
        main(["no-such-command"])
    assert exc.value.code == 2


def test_console_script_runs() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "softgrasp_rs.cli", "--help"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert "reproduce" in out.stdout
