"""Fixtures: the command-line tool to compare with (see ``_support``)."""

from __future__ import annotations

from pathlib import Path

import pytest

from _support import Cli, find_cli


@pytest.fixture(scope="session")
def cli() -> Path:
    return find_cli()


@pytest.fixture(scope="session")
def run_cli(cli: Path) -> Cli:
    return Cli(cli)
