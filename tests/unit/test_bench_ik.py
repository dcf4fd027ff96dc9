"""`rhtamp bench ik`: the side-by-side IK benchmark prints its table."""

from __future__ import annotations

import pytest

from clients.bench.ik import main


def test_the_ik_benchmark_prints_both_solvers_side_by_side(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["--targets", "20"]) == 0
    lines = capsys.readouterr().out.splitlines()
    rows = {tuple(c.strip() for c in line.split("|")[1:3]): line for line in lines[2:]}
    assert set(rows) == {
        ("panda", "reachable (20)"), ("panda", "random (20)"),
        ("ur5", "reachable (20)"), ("ur5", "random (20)"),
    }
    for robot in ("panda", "ur5"):
        cells = [c.strip() for c in rows[(robot, "reachable (20)")].split("|")[1:-1]]
        assert cells[4].endswith("x") and cells[6] == "100.0 %"  # every reachable target


def test_a_robot_without_a_closed_form_is_refused() -> None:
    assert main(["--robots", "nosuch"]) == 2
