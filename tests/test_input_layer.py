"""The safe input layer: hostile YAML and unreadable files give one-line errors naming the line."""

import pytest

from hqcert.errors import InputError, token
from hqcert.model.files import validate
from hqcert.model.linear_io import LinearModelFile
from hqcert.reading import MAX_YAML_DEPTH, MAX_YAML_NODES, input_file, line_of, read_yaml


def _refused(tmp_path, text: str | bytes, name="f.yaml") -> str:
    path = tmp_path / name
    (path.write_bytes if isinstance(text, bytes) else path.write_text)(text)
    with pytest.raises(InputError) as info:
        read_yaml(path)
    message = str(info.value)
    assert "\n" not in message and message.startswith(str(path))
    return message


def test_duplicate_key_names_key_and_line(tmp_path):
    message = _refused(tmp_path, "name: x\nmass_kg: 1.0\nother: 2\nmass_kg: 2.0\n")
    assert "duplicate key 'mass_kg'" in message and "line 4" in message


def test_duplicate_key_in_nested_mapping(tmp_path):
    message = _refused(tmp_path, "a:\n  - {b: 1, b: 2}\n")
    assert "duplicate key 'b'" in message and "line 2" in message


def test_merge_key_overrides_are_not_duplicates(tmp_path):
    path = tmp_path / "m.yaml"
    path.write_text("base: &b {x: 1, y: 2}\nuse:\n  <<: *b\n  y: 3\n")
    assert read_yaml(path)["use"] == {"x": 1, "y": 3}


@pytest.mark.parametrize("depth", [MAX_YAML_DEPTH + 1, 5000])
def test_deep_nesting_refused_before_recursion_limit(tmp_path, depth):
    message = _refused(tmp_path, "a: " + "[" * depth + "]" * depth + "\n")
    assert f"nested deeper than {MAX_YAML_DEPTH} levels" in message


def test_nesting_at_the_limit_is_read(tmp_path):
    depth = MAX_YAML_DEPTH - 1  # the top-level mapping is one level
    path = tmp_path / "ok.yaml"
    path.write_text("a: " + "[" * depth + "]" * depth + "\n")
    node = read_yaml(path)["a"]
    for _ in range(depth - 1):
        node = node[0]
    assert node == []


def test_alias_bomb_refused_without_expanding(tmp_path):
    # nine levels of ten aliases each stand for 10**9 values in a file of about 400 bytes
    text = "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n" + "".join(
        f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]\n" for i in range(1, 10)
    )
    assert len(text) < 1000
    message = _refused(tmp_path, text)
    assert f"aliases expand to more than {MAX_YAML_NODES} values" in message


def test_modest_aliases_are_read(tmp_path):
    path = tmp_path / "ok.yaml"
    path.write_text("a: &a [1, 2]\nb: [*a, *a, *a]\n")
    assert read_yaml(path)["b"] == [[1, 2]] * 3


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("mass_kg: " + "9" * 5000 + "\n", "cannot be read"),
        ("when: 2020-13-45\n", "'2020-13-45' cannot be read (month must be in 1..12)"),
        ("a: !!python/object:os.system x\n", "could not determine a constructor"),
        ("a: [1, 2\n", "line 2"),
        ("a: b\x00\n", "character U+0000"),
    ],
)
def test_unbuildable_values_and_syntax(tmp_path, text, expected):
    message = _refused(tmp_path, text)
    assert expected in message and len(message) < 260


def test_non_utf8_names_the_byte(tmp_path):
    assert "not UTF-8 text (byte 3 is 0xe9)" in _refused(tmp_path, "a: é\n".encode("latin-1"))


def test_unreadable_inputs(tmp_path):
    with pytest.raises(InputError, match="file not found"):
        input_file(tmp_path / "missing.yaml")
    with pytest.raises(InputError, match="is a folder, expected a file"):
        read_yaml(tmp_path)
    with pytest.raises(InputError, match="is not a regular file"):
        read_yaml("/dev/zero")  # would never end if read
    big = tmp_path / "big.csv"
    big.write_bytes(b"0" * 2048)
    with pytest.raises(InputError, match="larger than the"):
        input_file(big, max_bytes=1024)


def test_schema_error_names_field_path_and_line(tmp_path):
    path = tmp_path / "lin.yaml"
    path.write_text(
        "name: x\nstates:\n  - {name: u, unit: m/s}\nA: [[-1.0]]\nB: [[1.0]]\n"
        "C: [[1.0]]\nD: [[0.0]]\ninputs:\n  - {name: d, unit: '%'}\n"
        "outputs:\n  - {name: u, unit: m/s, bogus: 1}\n"
    )
    data = read_yaml(path)
    assert line_of(data, ("outputs", 0, "bogus")) == 11
    with pytest.raises(InputError) as info:
        validate(LinearModelFile, data, file=path)
    assert str(info.value).startswith(f"{path}: outputs.0.bogus: unknown key (line 11)")


def test_token_is_cut():
    assert token("x" * 500) == "'" + "x" * 38 + "…"
    assert token("short") == "'short'"


@pytest.mark.parametrize("escape", ["\\x07", "\\x1b[2J", "\\0", "\\x85"])
def test_control_characters_in_text_refused(tmp_path, escape):
    message = _refused(tmp_path, f'checks:\n  - id: "pitch{escape}bw"\n')
    assert "control character U+" in message and "line 2" in message


def test_tabs_and_newlines_in_text_are_kept(tmp_path):
    path = tmp_path / "ok.yaml"
    path.write_text('notes: "a\\tb"\ndescription: |\n  two\n  lines\n')
    assert read_yaml(path) == {"notes": "a\tb", "description": "two\nlines\n"}
