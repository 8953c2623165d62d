"""The docstrings' examples run (every module of the installed package)."""

from __future__ import annotations

import doctest
import importlib

import pytest

# Every module with code (the stubs have none).
MODULES = ["suregrasp", "suregrasp._api", "suregrasp._errors", "suregrasp._inputs", "suregrasp._plot"]


@pytest.mark.parametrize("name", MODULES)
def test_doctests(name):
    if name == "suregrasp._plot":
        pytest.importorskip("matplotlib")
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS, raise_on_error=False, verbose=False)
    assert result.failed == 0, f"{result.failed} of {result.attempted} examples failed in {name}"
    # (The exceptions' examples run with the package: their __module__ is "suregrasp".)
    if name not in ("suregrasp._inputs", "suregrasp._errors"):
        assert result.attempted > 0, f"no examples in {name}"
