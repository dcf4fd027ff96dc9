"""Sort Clutter end to end over the bus (`rhtamp solve`, every service its own process):
the Husky + UR5 drives between the tables, carries cylinders in its tray, docks off its
planned pose and re-plans from where it stands."""

from __future__ import annotations

import json
import subprocess
import sys


def _solve(*args: str) -> tuple[int, dict[str, object]]:
    proc = subprocess.run(
        [sys.executable, "-m", "clients.cli", "solve", *args, "--json"],
        capture_output=True, text=True, timeout=1200, check=False,
    )
    assert proc.stdout.strip(), f"no output; stderr:\n{proc.stderr[-3000:]}"
    return proc.returncode, json.loads(proc.stdout.strip().splitlines()[-1])


def test_four_cylinders_sorted_with_drives_the_tray_and_the_docking_error() -> None:
    code, out = _solve("sort_clutter/4_cylinders", "--horizon", "4", "--seed", "1",
                       "--dock-noise", "0.03", "--move-prob", "0")
    assert code == 0 and out["status"] == "succeeded", out
    actions = out["actions"]
    assert isinstance(actions, list)
    drives = [a for a in actions if a.startswith("navigate(")]
    assert len(drives) >= 3  # to the cylinders, then to each target table
    loaded = {a[len("load("):].split(",")[0] for a in actions if a.startswith("load(")}
    unloaded = {a[len("unload("):].split(",")[0] for a in actions if a.startswith("unload(")}
    assert loaded and loaded == unloaded
    # Every cylinder ends stacked on its target, the last action a stack.
    assert str(actions[-1]).startswith("stack(")
    # A 3 cm docking error (std dev) leaves the base off its pose at least once here:
    # seen as a mismatch and re-planned from where it stands.
    assert isinstance(out["mismatches"], int) and out["mismatches"] >= 1
    assert isinstance(out["replans"], int) and out["replans"] >= 1
