"""The result sets' manifest (`rhtamp bench plan`) and the commit a record names."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from clients.bench.plan import foreign_commits, load_manifest, main, set_trials
from clients.bench.runner import TrialRecord, code_version

ROOT = Path(__file__).resolve().parents[2]


def _git(where: Path, *args: str) -> str:
    return subprocess.run(
        ["git", "-c", "user.email=t@t", "-c", "user.name=t", *args],
        cwd=where, capture_output=True, text=True, check=True,
    ).stdout.strip()


def test_the_committed_manifest_loads_and_names_each_paper_table() -> None:
    manifest = load_manifest(ROOT / "docs/results/plan.yaml")
    counts = {name: len(set_trials(s)) for name, s in manifest.sets.items()}
    # 90 instances x 2 robots x 5 horizons; x 6 modes; 2 scenes x 2 x 6 x 5 seeds;
    # 3 Sort Clutter scenes x 6 modes x 15 seeds; 35 generated instances x 2 robots x
    # (static, changing).
    assert counts == {
        "static": 900, "changing_clutter": 1080, "changing_non_monotonic": 120,
        "changing_sort_clutter": 270, "validation": 140,
    }


def test_a_bad_manifest_is_refused_naming_the_field(tmp_path: Path) -> None:
    bad = tmp_path / "plan.yaml"
    bad.write_text(
        "sets:\n  s:\n    title: t\n    grids:\n"
        "      - {scenarios: [x], robots: [panda], modes: [4], seeds: 3}\n"
    )
    with pytest.raises(ValueError, match=r"sets\.s\.grids\.0\.seeds"):
        load_manifest(bad)
    assert main([str(bad)]) == 2


def test_a_trial_in_two_grids_of_a_set_runs_once(tmp_path: Path) -> None:
    plan = tmp_path / "plan.yaml"
    plan.write_text(
        "sets:\n  s:\n    title: t\n    grids:\n"
        "      - {scenarios: [clutter_table/15/problem_0], robots: [panda], modes: [4, inf]}\n"
        "      - {scenarios: [clutter_table/15/problem_0], robots: [panda], modes: [4]}\n"
    )
    trials = set_trials(load_manifest(plan).sets["s"])
    assert [t.mode for t in trials] == ["h=4", "h=inf"]


def _record(version: str) -> str:
    return TrialRecord(
        benchmark="clutter_table/static", scenario="clutter_table/15/problem_0",
        family="clutter_table", size=15, static=True, robot="panda", mode="h=4", trial=0,
        seed=0, time_limit_s=600.0, status="succeeded", code_version=version,
    ).model_dump_json()


def test_a_set_begun_on_other_code_is_not_continued(tmp_path: Path) -> None:
    plan = tmp_path / "plan.yaml"
    plan.write_text(
        "sets:\n  s:\n    title: t\n    grids:\n"
        "      - {scenarios: [clutter_table/15/problem_0], robots: [panda], modes: [4]}\n"
    )
    results = tmp_path / "s.jsonl"
    results.write_text(_record("aaaaaaaaaaaa") + "\n" + _record("bbbbbbbbbbbb") + "\n")
    assert foreign_commits(results, "bbbbbbbbbbbb") == ["aaaaaaaaaaaa"]
    assert foreign_commits(results, "cccccccccccc") == ["aaaaaaaaaaaa", "bbbbbbbbbbbb"]
    assert foreign_commits(tmp_path / "missing.jsonl", "bbbbbbbbbbbb") == []
    # The checkout's own code is some commit other than aaaa...: refused before any run
    # (or, with uncommitted code, refused for that), the file untouched.
    before = results.read_text()
    assert main([str(plan)]) == 2
    assert results.read_text() == before


def test_code_version_is_the_commit_the_code_last_changed_in(tmp_path: Path) -> None:
    _git(tmp_path, "init", "-q")
    (tmp_path / "services").mkdir()
    (tmp_path / "services" / "x.py").write_text("x = 1\n")
    _git(tmp_path, "add", "-A")
    _git(tmp_path, "commit", "-qm", "code")
    code_commit = _git(tmp_path, "rev-parse", "HEAD")[:12]
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "notes.md").write_text("results\n")
    _git(tmp_path, "add", "-A")
    _git(tmp_path, "commit", "-qm", "docs")
    assert code_version(tmp_path) == code_commit  # a docs commit runs the same code
    (tmp_path / "docs" / "notes.md").write_text("more results\n")
    assert code_version(tmp_path) == code_commit  # results being written are not code
    (tmp_path / "services" / "x.py").write_text("x = 2\n")
    assert code_version(tmp_path) == f"{code_commit}-dirty"
