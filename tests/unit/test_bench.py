"""`rhtamp bench`: grid expansion, resumption, the report's numbers, charts, one real run."""

from __future__ import annotations

import io
import json
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from clients.bench.deployment import Layout
from clients.bench.grid import (
    Overrides,
    Trial,
    expand,
    expand_scenarios,
    instance_index,
    parse_instances,
    parse_mode,
)
from clients.bench.paper import TABLE_2, TABLE_4, TABLES
from clients.bench.report import benchmarks, render, write_report
from clients.bench.runner import (
    TrialRecord,
    latest,
    load_records,
    pending,
    record_for,
    run_trials,
)
from clients.local import LocalStack
from proto.runs import RunResult, Timing

# shared/ lies beside the checkout (the developers' and CI's layout).
PAPER_TEXT = Path(__file__).resolve().parents[3] / "shared" / "paper" / "rh-tamp-paper.txt"
TWO = ["clutter_table/15/problem_0", "clutter_table/15/problem_1"]


# ---------------------------------------------------------------- grid


def test_static_grid_has_one_trial_per_instance_robot_mode() -> None:
    trials = expand(TWO, robots=("panda", "ur5"), modes=("2", "4", "inf", "baseline"), trials=5)
    assert len(trials) == 2 * 2 * 4
    assert {t.seed for t in trials} == {0}
    assert all(t.static and t.benchmark == "clutter_table/static" for t in trials)
    assert {t.mode for t in trials} == {"h=2", "h=4", "h=inf", "baseline"}
    assert len({t.key for t in trials}) == len(trials)


def test_changing_grid_has_deterministic_seeds_per_cell() -> None:
    over = Overrides(move_prob=0.2)
    a = expand(TWO, modes=("4", "baseline"), trials=3, base_seed=10, overrides=over)
    b = expand(TWO, modes=("4", "baseline"), trials=3, base_seed=10, overrides=over)
    assert a == b
    assert len(a) == 2 * 1 * 2 * 3
    cells: dict[tuple[str, str], list[int]] = {}
    for t in a:
        assert not t.static and t.benchmark == "clutter_table/changing"
        cells.setdefault((t.scenario, t.mode), []).append(t.seed)
    assert all(sorted(s) == [10, 11, 12] for s in cells.values())
    req = next(t for t in a if t.mode == "baseline").request()
    assert (
        req.baseline and req.horizon == "inf" and req.move_prob == 0.2 and req.seed in (10, 11, 12)
    )


def test_largest_scenes_come_first() -> None:
    trials = expand(["clutter_table/15/problem_0", "clutter_table/40/problem_0"], modes=("4",))
    assert [t.size for t in trials] == [40, 15]


def test_scenario_globs_sizes_and_instances() -> None:
    names = expand_scenarios(["clutter_table/15/problem_*"])
    assert len(names) == 15
    assert names.index("clutter_table/15/problem_2") < names.index("clutter_table/15/problem_10")
    both = expand_scenarios([], sizes=[15, 20])
    assert len(both) == 30 and both[15].startswith("clutter_table/20/")
    keep = parse_instances("0-2,7")
    assert keep == {0, 1, 2, 7}
    assert [n for n in names if instance_index(n) in keep][-1] == "clutter_table/15/problem_7"
    assert expand_scenarios(["scenarios/clutter_table/15/problem_3.yaml"]) == [
        "clutter_table/15/problem_3"
    ]


@pytest.mark.parametrize(
    ("call", "field"),
    [
        (lambda: expand_scenarios(["clutter_table/99/*"]), "scenarios"),
        (lambda: expand_scenarios(["clutter_table/15/nope"]), "scenario"),
        (lambda: expand(TWO, robots=("kuka",)), "robots"),
        (lambda: expand(TWO, trials=0), "trials"),
        (lambda: expand(TWO, modes=("0",)), "modes"),
        (lambda: Overrides(move_prob=1.5), "move_prob"),
        (lambda: parse_instances("a-b"), "instances"),
        (lambda: Layout(workers=0), "workers"),
        (lambda: LocalStack(replicas={"nope": 2}), "replicas"),
    ],
)
def test_bad_input_names_the_field(call: Any, field: str) -> None:
    with pytest.raises(ValueError, match=field):
        call()


def test_mode_labels() -> None:
    assert [parse_mode(m) for m in ("2", "h=4", "inf", "INF", "baseline")] == [
        "h=2",
        "h=4",
        "h=inf",
        "h=inf",
        "baseline",
    ]


def test_layout_replicates_workers_and_executives() -> None:
    assert Layout(workers=2, replicas=2).stack_replicas() == {
        "reasoner": 2,
        "motion_planner": 2,
        "executive": 1,
    }
    assert Layout(workers=6, replicas=1).stack_replicas()["executive"] == 2


# ---------------------------------------------------------------- resumption


def _result(trial: Trial, ok: bool = True, planning: float = 1.0) -> RunResult:
    return RunResult(
        run_id=f"r-{trial.scenario[-1]}-{trial.mode}",
        status="succeeded" if ok else "failed",
        message="goal reached" if ok else "time limit of 600 s reached",
        actions=["pick(object_0, table)"],
        timing=Timing(task_planning_s=planning, execution_s=10.0, wall_s=planning + 1),
    )


def test_grasps_from_above_trials_are_other_trials() -> None:
    """Beyond the paper: a policy set on the bench keys its trials apart (the keys
    without one stay as they were, so existing results files still resume), goes into
    the request, and the record says whether the run ended using them."""
    plain = expand(TWO[:1], modes=("4",))[0]
    above = expand(TWO[:1], modes=("4",), overrides=Overrides(grasps_from_above="always"))[0]
    assert plain.key == "clutter_table/15/problem_0|panda|h=4|0|-|-|-"
    assert above.key == plain.key + "|grasps_from_above=always"
    assert above.request().grasps_from_above == "always"
    assert plain.request().grasps_from_above == "last_resort"  # the request's default
    result = _result(above).model_copy(update={"grasps_from_above": True})
    record = record_for(above, result, 1.0, 2.0, 1.0)
    assert record.grasps_from_above == "always" and record.used_grasps_from_above
    assert record.key == above.key


def test_resumption_skips_trials_already_in_the_file(tmp_path: Path) -> None:
    trials = expand(TWO, modes=("4",))
    out = tmp_path / "r.jsonl"
    first = record_for(trials[0], _result(trials[0]), 1.0, 2.0, 1.0)
    # A torn last line, as a killed run leaves it.
    out.write_text(first.model_dump_json() + "\n" + '{"benchmark": "clu')
    ran: list[str] = []

    def submit(t: Trial) -> TrialRecord:
        ran.append(t.scenario)
        return record_for(t, _result(t), 3.0, 4.0, 1.0)

    log = io.StringIO()
    s = run_trials(trials, out, submit, workers=2, stream=log, heartbeat_s=0)
    assert ran == [trials[1].scenario]
    assert (s.total, s.skipped, s.ran, s.succeeded) == (2, 1, 1, 1)
    assert {r.scenario for r in load_records(out)} == set(TWO)
    assert "[1/1] ok 1 failed 0" in log.getvalue() and "ETA" in log.getvalue()
    ran.clear()
    again = run_trials(trials, out, submit, stream=io.StringIO(), heartbeat_s=0)
    assert ran == [] and again.ran == 0


def test_retry_failed_runs_failed_trials_again(tmp_path: Path) -> None:
    trials = expand(TWO, modes=("4",))
    done = {
        trials[0].key: record_for(trials[0], _result(trials[0], ok=False), 1, 2, 1),
        trials[1].key: record_for(trials[1], _result(trials[1]), 1, 2, 1),
    }
    assert pending(trials, done) == []
    assert pending(trials, done, retry_failed=True) == [trials[0]]
    newer = record_for(trials[0], _result(trials[0]), 5, 6, 1)
    assert latest([*done.values(), newer])[trials[0].key].succeeded


# ---------------------------------------------------------------- report


def _rec(**kw: Any) -> dict[str, Any]:
    base: dict[str, Any] = {
        "benchmark": "clutter_table/static",
        "scenario": "clutter_table/15/problem_0",
        "family": "clutter_table",
        "size": 15,
        "static": True,
        "robot": "panda",
        "mode": "h=4",
        "trial": 0,
        "seed": 0,
        "time_limit_s": 600.0,
        "status": "succeeded",
        "message": "goal reached",
        "actions": 5,
        "replans": 2,
    }
    base.update(kw)
    p = base.get("task_planning_s", 0.0) + base.get("motion_planning_s", 0.0)
    base.setdefault("planning_s", p)
    base.setdefault("total_s", p + base.get("execution_s", 0.0))
    return base


def _hand_made(path: Path) -> None:
    rows = [
        # Static, h=4: three instances, one failing; planning 1 and 3 s when it succeeds.
        _rec(task_planning_s=0.5, motion_planning_s=0.5, execution_s=10.0),
        _rec(scenario="clutter_table/15/problem_1", task_planning_s=2.0, motion_planning_s=1.0,
             execution_s=20.0),
        _rec(scenario="clutter_table/15/problem_2", status="failed",
             message="time limit of 600 s reached", task_planning_s=600.0),
        # h=2: one instance succeeded, planning 4 s.
        _rec(mode="h=2", task_planning_s=4.0, execution_s=30.0, actions=7, replans=3),
        # Changing, baseline: two seeds, total 20 and 40 s.
        _rec(benchmark="clutter_table/changing", static=False, mode="baseline", seed=0,
             move_prob=0.2, task_planning_s=5.0, execution_s=15.0),
        _rec(benchmark="clutter_table/changing", static=False, mode="baseline", seed=1,
             move_prob=0.2, task_planning_s=10.0, execution_s=30.0),
    ]  # fmt: skip
    path.write_text("".join(json.dumps(r) + "\n" for r in rows))


def test_report_rates_medians_and_paper_numbers(tmp_path: Path) -> None:
    f = tmp_path / "hand.jsonl"
    _hand_made(f)
    records = load_records(f)
    static = {b.name: b for b in benchmarks(records)}["clutter_table/static"]
    cell = static.rows[("panda", "clutter_table", 15)]["h=4"]
    assert (cell.trials, cell.successes) == (3, 2)
    assert cell.rate == pytest.approx(200 / 3)
    assert cell.median_planning_s == pytest.approx(2.0)  # the failure's 600 s is left out
    assert cell.mean_total_s == pytest.approx((11.0 + 23.0) / 2)
    assert static.modes == ["h=2", "h=4"]

    md = render(records, source="hand.jsonl")
    assert "| panda | Clutter 15 | 100.0 (1/1) vs 100.0 | 66.7 (2/3) vs 100.0 | 100 | 100 |" in md
    assert "Srivastava [1]" in md and "Akbari [5]" in md and "Table 2" in md
    assert "| panda | Clutter 15 | 4.00 / 4.00 | 2.00 / 2.00 |" in md
    assert "| panda | Clutter 15 | 7.0 / 3.0 | 5.0 / 2.0 |" in md
    # Changing environment: mean total 30 s next to the paper's Table 4 baseline, 29.190 s.
    assert "| panda | Clutter 15 | 30.0 vs 29.2 |" in md and "Table 4" in md
    assert "| panda | Clutter 15 | 100.0 (2/2) vs 100.0 |" in md  # Table 3, baseline
    assert "move_prob=0.2" in md
    failing = md.split("## Failing trials", 1)[1]
    assert "clutter_table/15/problem_2 | panda | h=4 | 0 | failed | time limit of 600 s" in failing
    assert "problem_1" not in failing


def test_report_writes_a_chart_per_benchmark_and_robot(tmp_path: Path) -> None:
    f = tmp_path / "hand.jsonl"
    _hand_made(f)
    md = write_report(f, tmp_path / "out" / "hand.md")
    pngs = sorted(p.name for p in (tmp_path / "out").glob("*.png"))
    assert pngs == ["hand-clutter_table-changing-panda.png", "hand-clutter_table-static-panda.png"]
    for p in pngs:
        assert (tmp_path / "out" / p).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert f"]({p})" in md.read_text()


def test_report_of_an_empty_file_is_a_clear_error(tmp_path: Path) -> None:
    f = tmp_path / "empty.jsonl"
    f.write_text("")
    with pytest.raises(ValueError, match="file"):
        write_report(f)


def test_paper_numbers_match_the_paper_text() -> None:
    lines = PAPER_TEXT.read_text().splitlines()
    for table in TABLES:
        a, z = table.lines
        text = lines[a - 1 : z]
        assert text[0].lstrip().startswith(f"Table {table.number}:")
        by_robot: dict[str, list[str]] = {}
        for (robot, label), values in table.rows.items():
            printed = [table.others.get((robot, label), {}).get(o) for o in _others(table)]
            want = [*values.values(), *(p for p in printed if p is not None)]
            found = [
                ln for ln in text if re.fullmatch(rf"{re.escape(label)}( [\d.]+)+", ln.strip())
            ]
            numbers = [[float(x) for x in ln.split()[-len(want) :]] for ln in found]
            assert want in numbers, (table.number, robot, label)
            by_robot.setdefault(label, []).append(robot)
        # A label printed once per robot block: its robots' rows are distinct lines.
        for label, robots in by_robot.items():
            count = sum(1 for ln in text if ln.strip().startswith(label + " "))
            assert count == len(robots), (table.number, label)
    assert TABLE_2.others[("panda", "Clutter 40")] == {"Srivastava [1]": 63, "Akbari [5]": 95}
    assert TABLE_4.value("ur5", "Clutter 30", "baseline") == pytest.approx(374.763)


def _others(table: Any) -> list[str]:
    return list(dict.fromkeys(o for row in table.others.values() for o in row))


# ---------------------------------------------------------------- a real run


def test_real_bench_two_instances_h4(tmp_path: Path) -> None:
    out = tmp_path / "real.jsonl"
    cmd = [
        sys.executable, "-m", "clients.cli", "bench", *TWO, "--modes", "4",
        "--workers", "1", "--replicas", "2", "--out", str(out),
    ]  # fmt: skip
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600, check=False)
    assert proc.returncode == 0, proc.stderr[-3000:]
    lines = out.read_text().splitlines()
    assert len(lines) == 2
    rows = [json.loads(ln) for ln in lines]
    assert {r["scenario"] for r in rows} == set(TWO)
    for r in rows:
        assert r["status"] == "succeeded", r
        assert r["mode"] == "h=4" and r["robot"] == "panda" and r["actions"] >= 1
        assert r["total_s"] == pytest.approx(r["planning_s"] + r["execution_s"])
        assert r["execution_s"] > 0 and r["planning_s"] > 0
    assert "[2/2] ok 2 failed 0" in proc.stderr
    assert (tmp_path / "real.md").exists() and "Clutter 15" in (tmp_path / "real.md").read_text()
    again = subprocess.run(cmd, capture_output=True, text=True, timeout=300, check=False)
    assert again.returncode == 0 and "all 2 trials are in" in again.stderr
    assert len(out.read_text().splitlines()) == 2


def test_code_version_names_the_commit_or_nothing(tmp_path: Path) -> None:
    from clients.bench.runner import code_version

    if (Path(__file__).resolve().parents[2] / ".git").exists():
        assert re.fullmatch(r"[0-9a-f]{12}(-dirty)?", code_version())
    assert code_version(tmp_path) == ""  # not a checkout


def test_the_frame_bench_steps_a_real_world_and_counts_its_frames() -> None:
    from services.simulator.frame_bench import JsonSink, step_cost_us

    sink = JsonSink()
    assert step_cost_us("clutter_table/15/problem_0", sink, robot_s=1.0) > 0
    assert sink.frames == 10  # 10 per second of robot time
    assert sink.bytes / sink.frames > 1000  # the arm and 15 objects, as JSON
    assert step_cost_us("clutter_table/15/problem_0", None, robot_s=0.5) > 0
