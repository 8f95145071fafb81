"""Resume stores: every batch hashed in the manifest; tampered batches recomputed, not trusted."""

import hashlib
import json

import pandas as pd
import pytest

from hqcert.cli.main import main
from hqcert.errors import InputError
from hqcert.uncertainty import montecarlo
from hqcert.uncertainty.store import MANIFEST, STORE_MARK, open_store
from test_montecarlo import spec_of, study_of


@pytest.fixture(scope="module")
def case():
    return study_of(spec_of(samples=60))


def _run(case, store):
    study, design = case
    return montecarlo.run(montecarlo.evaluate_linear, study, design, batch_size=20, store=store)


def test_manifest_lists_the_hash_of_every_batch(case, tmp_path):
    _run(case, tmp_path)
    manifest = json.loads((tmp_path / MANIFEST).read_text())
    files = sorted(tmp_path.glob("batch-*.parquet"))
    assert [f.name for f in files] == sorted(manifest["batches"])
    for f in files:
        assert manifest["batches"][f.name] == hashlib.sha256(f.read_bytes()).hexdigest()


def test_a_tampered_batch_is_recomputed_and_reported(case, tmp_path, capsys):
    full = _run(case, tmp_path)
    batch = tmp_path / "batch-000000020.parquet"
    frame = pd.read_parquet(batch)
    column = frame.columns[0]
    frame[column] = 1.0e6  # tampered numbers, written as a valid parquet file
    frame.to_parquet(batch)
    resumed = _run(case, tmp_path)
    pd.testing.assert_frame_equal(resumed, full, check_exact=True)  # not the tampered values
    assert resumed.attrs["store"]["recomputed_batches"] == ["batch-000000020.parquet"]
    assert resumed.attrs["store"]["reused_batches"] == 2
    assert "batch-000000020.parquet: does not match its SHA-256" in capsys.readouterr().err
    assert _run(case, tmp_path).attrs["store"]["recomputed_batches"] == []  # now repaired


def test_truncated_batch_and_stray_files(case, tmp_path):
    full = _run(case, tmp_path)
    (tmp_path / "batch-000000040.parquet").write_bytes(b"PAR1")
    (tmp_path / "batch-abc.parquet").write_text("stray")
    (tmp_path / "notes.txt").write_text("stray")
    resumed = _run(case, tmp_path)
    pd.testing.assert_frame_equal(resumed, full, check_exact=True)
    saved = resumed.attrs["store"]
    assert saved["recomputed_batches"] == ["batch-000000040.parquet"]
    assert saved["ignored_files"] == ["batch-abc.parquet", "notes.txt"]


@pytest.mark.parametrize(
    ("manifest", "message"),
    [
        ("{not json", "not valid JSON"),
        ("[1, 2]", "not a batch manifest"),
        ('{"study": 3, "batches": {}}', "not a batch manifest"),
        ('{"study": {}, "batches": {"batch-000000000.parquet": 5}}', "not a batch manifest"),
    ],
)
def test_corrupt_manifest_is_bad_input(case, tmp_path, manifest, message):
    (tmp_path / MANIFEST).write_text(manifest)
    with pytest.raises(InputError, match=message):
        _run(case, tmp_path)


def test_a_store_of_another_study_is_refused(case, tmp_path):
    _run(case, tmp_path)
    study, _ = case
    _, other = study_of(spec_of(samples=60, seed=9))
    with pytest.raises(InputError, match="another study"):
        montecarlo.run(montecarlo.evaluate_linear, study, other, batch_size=20, store=tmp_path)


def test_what_is_not_a_store_is_refused(tmp_path):
    a_file = tmp_path / "file"
    a_file.write_text("x")
    with pytest.raises(InputError, match="is a file"):
        open_store(a_file)
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "thesis.tex").write_text("x")
    with pytest.raises(InputError, match="is not a folder of saved Monte Carlo batches"):
        open_store(tmp_path / "docs")
    store = open_store(tmp_path / "new")
    assert (store / STORE_MARK).is_file() and open_store(store) == store
    (store / STORE_MARK).write_text('{"format": "other"}')
    with pytest.raises(InputError, match="not an hqcert batch-store mark"):
        open_store(store)


def test_resume_into_a_non_store_exits_2_before_work(tmp_path, capsys):
    (tmp_path / "keep.txt").write_text("x")
    assert main(["assess", "--resume", str(tmp_path), "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "is not a folder of saved Monte Carlo batches" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["keep.txt"]


def test_the_report_says_which_batches_were_recomputed(monkeypatch):
    from hqcert.report.write import render_html
    from report_results import monte_carlo_results

    results = monte_carlo_results()
    study = type(results.uncertainty)
    plain = study.to_dict
    saved = {
        "folder": "runs/batches/hover",
        "reused_batches": 9,
        "recomputed_batches": ["batch-000000200.parquet"],
        "ignored_files": ["notes.txt"],
    }
    monkeypatch.setattr(study, "to_dict", lambda self: plain(self) | {"resume": {"hover": saved}})
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    html = render_html(results)
    assert (
        "Resumed hover from the saved batches in <code>runs/batches/hover</code>: 9 reused" in html
    )
    assert "did not match the manifest's SHA-256: batch-000000200.parquet" in html
    assert "ignored files the manifest does not list: notes.txt" in html
