"""Error types that the command line turns into one-line messages and exit codes."""

from __future__ import annotations


class InputError(Exception):
    """Bad input: a file, field or value that cannot be used (CLI exit code 2).

    Parameters
    ----------
    message : str
        What is wrong, in words a user can act on.
    file : str or path-like, optional
        The file the bad value came from.
    field : str, optional
        The field (dotted path) inside that file.
    """

    def __init__(self, message: str, *, file: object | None = None, field: str | None = None):
        self.message = message
        self.file = None if file is None else str(file)
        self.field = field
        super().__init__(self.__str__())

    def __str__(self) -> str:
        where = ": ".join(part for part in (self.file, self.field) if part)
        return f"{where}: {self.message}" if where else self.message


class AnalysisError(Exception):
    """A run that cannot produce a result (e.g. an unstable model where stability is required)."""


def clip(text: str, limit: int = 120) -> str:
    """``text`` on one line, cut to ``limit`` characters (an ellipsis marks the cut)."""
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[: limit - 1] + "…"


def token(value: object, limit: int = 40) -> str:
    """``value`` as it may appear in a message: its repr, cut to ``limit`` characters.

    Messages name the offending token and never echo more of an input than that (a line of a
    file can be a secret or a megabyte long).
    """
    return clip(repr(value), limit)
