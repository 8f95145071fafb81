"""Reading input files safely: one place for every file the project reads.

Every reader opens its file through :func:`input_file` (it must exist, be a regular file, be
readable and not exceed a size limit) and parses YAML through :func:`read_yaml`, a safe loader
that also refuses

- a key given twice in one mapping (the last one would silently win),
- nesting deeper than :data:`MAX_YAML_DEPTH` levels (the parser would exhaust the stack),
- aliases that expand to more than :data:`MAX_YAML_NODES` values (a small file of aliases can
  stand for millions of elements),
- values that cannot be built (an integer of thousands of digits, an impossible date),
- text with control characters (written as escapes such as ``"\x07"``; they would end up in
  ids, file names and XML reports).

File references inside input files (a plan's reference data, failure cases, uncertainty file)
are resolved by :func:`confined_path`: relative to the file that names them, and refused when
they leave the plan's and model's folders unless the user allows another folder
(:func:`allowed_roots`, ``--allow-path DIR``).

Errors are :class:`~hqcert.errors.InputError` naming the file and the line, and never show
more of the file than the offending token (:func:`~hqcert.errors.token`). The mapping
returned for a YAML file remembers the line of every field, so that a schema error can name
the line too (:func:`line_of`).
"""

from __future__ import annotations

import contextlib
import os
import re
import stat
from contextvars import ContextVar
from pathlib import Path
from typing import Any

import yaml

from hqcert.atomic import note_input
from hqcert.errors import InputError, clip, token

MAX_INPUT_BYTES = 1024**3
"""Largest input file read [bytes] (load histories and flight logs included)."""

MAX_YAML_BYTES = 16 * 1024**2
"""Largest YAML file read [bytes]."""

MAX_YAML_DEPTH = 64
"""Deepest nesting of YAML collections accepted."""

MAX_YAML_NODES = 2_000_000
"""Most values a YAML document may stand for once its aliases are expanded."""


def input_file(path: str | os.PathLike, what: str = "file", *, max_bytes: int = MAX_INPUT_BYTES):
    """``path`` as a :class:`~pathlib.Path` after checking it can be read as an input file.

    Parameters
    ----------
    path : path-like
        The file.
    what : str
        What the file is, for the message (e.g. ``"run description"``).
    max_bytes : int
        Size limit [bytes].

    Raises
    ------
    InputError
        Missing, a folder or another non-regular file (a device, a pipe), unreadable, or larger
        than ``max_bytes``.
    """
    file = Path(path)
    try:
        info = file.stat()
    except FileNotFoundError:
        raise InputError(f"{what} not found", file=file) from None
    except OSError as exc:
        reason = exc.strerror or type(exc).__name__
        raise InputError(f"cannot read {what} ({reason})", file=file) from None
    if stat.S_ISDIR(info.st_mode):
        raise InputError(f"is a folder, expected a {what}", file=file)
    if not stat.S_ISREG(info.st_mode):
        raise InputError(f"is not a regular file, expected a {what}", file=file)
    if info.st_size > max_bytes:
        raise InputError(
            f"{what} is {info.st_size / 1024**2:.1f} MiB, larger than the "
            f"{max_bytes / 1024**2:.0f} MiB limit",
            file=file,
        )
    if not os.access(file, os.R_OK):
        raise InputError(f"cannot read {what} (permission denied)", file=file)
    note_input(file)
    return file


def read_text(path: str | os.PathLike, what: str = "file", *, max_bytes: int = MAX_INPUT_BYTES):
    """The UTF-8 text of an input file checked by :func:`input_file`.

    Raises
    ------
    InputError
        As :func:`input_file`, or when the bytes are not UTF-8 (the byte offset is named).
    """
    file = input_file(path, what, max_bytes=max_bytes)
    try:
        with file.open("rb") as handle:
            data = handle.read(max_bytes + 1)
    except OSError as exc:
        raise InputError(
            f"cannot read {what} ({exc.strerror or type(exc).__name__})", file=file
        ) from None
    if len(data) > max_bytes:
        raise InputError(f"{what} is larger than the {max_bytes // 1024**2} MiB limit", file=file)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InputError(
            f"not UTF-8 text (byte {exc.start} is {data[exc.start]:#04x})", file=file
        ) from None


_ALLOWED_ROOTS: ContextVar[tuple[Path, ...]] = ContextVar("hqcert_allowed_roots", default=())


@contextlib.contextmanager
def allowed_roots(*folders: str | os.PathLike):
    """Allow file references into ``folders`` (besides the plan's and model's) in the block."""
    extra = tuple(Path(f).resolve() for f in folders)
    reset = _ALLOWED_ROOTS.set(_ALLOWED_ROOTS.get() + extra)
    try:
        yield
    finally:
        _ALLOWED_ROOTS.reset(reset)


def confined_path(
    reference: str | os.PathLike, *, base: Path, roots, file: Path | None, field: str
) -> Path:
    """``reference`` resolved relative to the folder ``base``, refused outside ``roots``.

    Parameters
    ----------
    reference : path-like
        The path as written in the input file.
    base : pathlib.Path
        The folder of the file that names it.
    roots : iterable of path-like
        The folders it may point into (the plan's and the model's); the folders of
        :func:`allowed_roots` are added.
    file : pathlib.Path or None
        The file that names it (for the message).
    field : str
        The field that names it.

    Raises
    ------
    InputError
        When the resolved path (symbolic links followed) is outside every allowed folder.
    """
    resolved = (Path(base) / reference).resolve()
    allowed = [Path(r).resolve() for r in roots] + list(_ALLOWED_ROOTS.get())
    if not any(resolved.is_relative_to(root) for root in allowed):
        raise InputError(
            f"path {token(str(reference), 80)} leaves the plan and model folders; allow its "
            "folder explicitly with --allow-path DIR",
            file=file,
            field=field,
        )
    return resolved


class YamlMapping(dict):
    """The top-level mapping of a YAML file; ``lines`` maps field paths to 1-based lines."""

    lines: dict[tuple, int]


def read_yaml(path: str | os.PathLike, what: str = "file") -> Any:
    """Parse a YAML input file safely (see the module notes for what is refused).

    Parameters
    ----------
    path : path-like
        The file.
    what : str
        What the file is, for the messages.

    Returns
    -------
    object
        The document; a top-level mapping is a :class:`YamlMapping` carrying the line of
        every field.

    Raises
    ------
    InputError
        Naming the file, the line and column, and at most the offending token.
    """
    file = Path(path)
    text = read_text(file, what, max_bytes=MAX_YAML_BYTES)
    loader = None
    try:
        loader = _SafeLoader(text)
        node = loader.get_single_node()
        if node is None:
            return None
        _check_expansion(node)
        _check_text(node)
        data = loader.construct_document(node)
    except yaml.MarkedYAMLError as exc:
        raise _marked_error(exc, file) from None
    except yaml.reader.ReaderError as exc:
        raise InputError(
            f"malformed YAML: character {_code_point(exc.character)} at character "
            f"{exc.position} is not allowed",
            file=file,
        ) from None
    except yaml.YAMLError as exc:
        raise InputError(f"malformed YAML: {clip(str(exc))}", file=file) from None
    except RecursionError:
        raise InputError("malformed YAML: nested too deeply", file=file) from None
    finally:
        if loader is not None:
            loader.dispose()
    if isinstance(data, dict):
        data = YamlMapping(data)
        data.lines = _lines(node)
    return data


def line_of(data: Any, loc: tuple) -> int | None:
    """The line of the field ``loc`` (or of its closest parent) in a :func:`read_yaml` mapping."""
    lines = getattr(data, "lines", None)
    if not lines:
        return None
    loc = tuple(loc)
    while loc:
        if loc in lines:
            return lines[loc]
        loc = loc[:-1]
    return None


class _Refused(yaml.MarkedYAMLError):
    """A YAML construct refused by the safe loader (duplicate key, too deep, too large)."""


class _SafeLoader(yaml.SafeLoader):
    """PyYAML's safe loader with duplicate-key and nesting checks."""

    def __init__(self, stream):
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent, index):
        self._depth += 1
        try:
            if self._depth > MAX_YAML_DEPTH:
                mark = self.peek_event().start_mark
                raise _Refused(
                    problem=f"nested deeper than {MAX_YAML_DEPTH} levels", problem_mark=mark
                )
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def construct_mapping(self, node, deep=False):
        if isinstance(node, yaml.MappingNode):
            seen = set()
            for key_node, _ in node.value:
                if key_node.tag == "tag:yaml.org,2002:merge" or not isinstance(
                    key_node, yaml.ScalarNode
                ):
                    continue
                key = (key_node.tag, key_node.value)
                if key in seen:
                    raise _Refused(
                        problem=f"duplicate key {token(key_node.value)}",
                        problem_mark=key_node.start_mark,
                    )
                seen.add(key)
        return super().construct_mapping(node, deep=deep)

    def construct_object(self, node, deep=False):
        try:
            return super().construct_object(node, deep=deep)
        except (ValueError, OverflowError) as exc:
            if isinstance(exc, yaml.YAMLError):
                raise
            raise _Refused(
                problem=f"value {token(node.value if isinstance(node.value, str) else '')} "
                f"cannot be read ({clip(str(exc), 60)})",
                problem_mark=node.start_mark,
            ) from None


def _check_expansion(root) -> None:
    """Refuse a document whose aliases stand for more than :data:`MAX_YAML_NODES` values."""
    sizes: dict[int, int] = {}
    stack = [(root, False)]
    while stack:
        node, children_done = stack.pop()
        if id(node) in sizes:
            continue
        if isinstance(node, yaml.ScalarNode):
            sizes[id(node)] = 1
            continue
        children = (
            [n for pair in node.value for n in pair]
            if isinstance(node, yaml.MappingNode)
            else list(node.value)
        )
        if children_done:
            total = 1 + sum(sizes.get(id(child), 0) for child in children)
            sizes[id(node)] = total
            if total > MAX_YAML_NODES:
                raise _Refused(
                    problem=f"aliases expand to more than {MAX_YAML_NODES} values",
                    problem_mark=node.start_mark,
                )
            continue
        stack.append((node, True))
        stack.extend((child, False) for child in children if id(child) not in sizes)


_CONTROL = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f]")


def _check_text(root) -> None:
    """Refuse scalars holding control characters (tab, line feed and carriage return allowed)."""
    visited: set[int] = set()
    stack = [root]
    while stack:
        node = stack.pop()
        if id(node) in visited:
            continue
        visited.add(id(node))
        if isinstance(node, yaml.ScalarNode):
            found = _CONTROL.search(node.value)
            if found:
                raise _Refused(
                    problem=f"control character {_code_point(found.group())} in a text value",
                    problem_mark=node.start_mark,
                )
        elif isinstance(node, yaml.MappingNode):
            stack.extend(n for pair in node.value for n in pair)
        else:
            stack.extend(node.value)


def _lines(root) -> dict[tuple, int]:
    """Field path → 1-based line of every value reachable from ``root`` (first path only)."""
    lines: dict[tuple, int] = {}
    visited: set[int] = set()
    stack = [((), root)]
    while stack:
        path, node = stack.pop()
        lines.setdefault(path, node.start_mark.line + 1)
        if id(node) in visited or isinstance(node, yaml.ScalarNode):
            continue
        visited.add(id(node))
        if isinstance(node, yaml.MappingNode):
            for key, value in node.value:
                name = key.value if isinstance(key, yaml.ScalarNode) else str(key.start_mark.line)
                lines.setdefault((*path, name), key.start_mark.line + 1)
                stack.append(((*path, name), value))
        else:
            stack.extend(((*path, i), value) for i, value in enumerate(node.value))
    return lines


def _marked_error(exc: yaml.MarkedYAMLError, file: Path) -> InputError:
    mark = exc.problem_mark or exc.context_mark
    where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
    problem = exc.problem or exc.context or "invalid YAML"
    return InputError(f"malformed YAML{where}: {clip(problem)}", file=file)


def _code_point(character) -> str:
    code = character if isinstance(character, int) else ord(character)
    return f"U+{code:04X}"
