"""Shared by the tests: the repository's root and the `linesail` command line they compare
against (LINESAIL_CLI, else the release or debug build in the Cargo target folder)."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path
from typing import Any, List

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _find_cli() -> str:
    given = os.environ.get("LINESAIL_CLI")
    if given:
        return given
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    for profile in ("release", "debug"):
        exe = target / profile / "linesail"
        if exe.is_file():
            return str(exe)
    found = shutil.which("linesail")
    if found:
        return found
    raise RuntimeError(
        "the tests compare with the linesail command line: build it (cargo build --release) "
        "or point LINESAIL_CLI at it"
    )


class Cli:
    """The command line, run from the repository's root."""

    def __init__(self, exe: str) -> None:
        self.exe = exe

    def run(self, *args: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [self.exe, *args], cwd=ROOT, capture_output=True, text=True, timeout=600
        )

    def json(self, *args: str) -> Any:
        p = self.run(*args)
        assert p.returncode == 0, p.stderr
        return json.loads(p.stdout)

    def error(self, *args: str) -> str:
        """The message of a refused command (exit 2), without its `error: ` prefix."""
        p = self.run(*args)
        assert p.returncode == 2, (p.returncode, p.stderr)
        text = p.stderr.strip()
        assert text.startswith("error: "), text
        return text[len("error: "):]


@pytest.fixture(scope="session")
def cli() -> Cli:
    return Cli(_find_cli())


@pytest.fixture(autouse=True)
def _at_root(monkeypatch: pytest.MonkeyPatch) -> None:
    # Case and spread files are named relative to the repository, as on the command line.
    monkeypatch.chdir(ROOT)


def names(rows: List[str]) -> List[str]:
    return [r.split()[0] for r in rows if r.strip()]
