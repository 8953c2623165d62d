"""The exceptions and warnings of suregrasp (pure Python: the extension module raises them)."""

from __future__ import annotations

__all__ = ["InputError", "InternalError", "PartWarning"]


class InputError(ValueError):
    """Bad input: one message naming the field at fault, as the command line names it.

    ``field`` is the part-file field (``"vertices[1][0]"``, ``"cof"``, ``"mu.max"``,
    ``"uncertainty.ori"``, ``"avoid_edges[0]"``) or the argument (``"phi"``, ``"kind"``);
    ``problem`` is the text the CLI prints after it, so ``str(error)`` is the CLI's message
    without the file's name: ``field "cof": the COF (20, 1) lies outside the part's convex
    hull``.

    >>> e = InputError("mu", "the friction coefficient must be a finite number >= 0, got -1")
    >>> str(e)
    'field "mu": the friction coefficient must be a finite number >= 0, got -1'
    >>> e.field, isinstance(e, ValueError)
    ('mu', True)
    """

    __module__ = "suregrasp"

    field: str
    problem: str

    def __init__(self, field: str, problem: str) -> None:
        super().__init__(f'field "{field}": {problem}')
        self.field = field
        self.problem = problem

    def __reduce__(self):  # pickling (e.g. from a process pool) keeps both parts
        return (type(self), (self.field, self.problem))


class InternalError(RuntimeError):
    """A bug in suregrasp (a panic in the Rust core, caught before it reached Python)."""

    __module__ = "suregrasp"


class PartWarning(UserWarning):
    """The outline was accepted but changed (its convex hull taken, vertices dropped, ...)."""

    __module__ = "suregrasp"
