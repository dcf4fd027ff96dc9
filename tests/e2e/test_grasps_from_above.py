"""Grasps from above (beyond the paper, asked for per run), end to end: a cylinder whose
level side grasps are all blocked in a ring of neighbours is picked by its upper end,
held through the lift in the physics, and set down upright; and `rhtamp solve` passes
the choice on to the reasoner."""

from __future__ import annotations

import math

from proto.scene import Pose, Scene
from services.common.scenarios import load_scene
from services.geometry.poses import axis_tilt
from services.simulator import Simulator
from tests.e2e.test_knocked_over import _pick_and_place
from tests.e2e.test_solve import _solve

RING = "clutter_table/35/problem_0"  # object_0's level grasps all touch a neighbour


def _ur5_ring() -> Scene:
    scene = load_scene(RING)
    return scene.model_copy(update={"robot": scene.robot.model_copy(update={"name": "ur5"})})


def test_a_grasp_from_above_holds_and_sets_the_cylinder_down_upright(sim: Simulator) -> None:
    scene = _ur5_ring()
    start = next(o for o in scene.objects if o.id == "object_0").pose
    (held, lifted, _), (after, placed, fingers) = _pick_and_place(
        sim, "object_0", scene, grasps_from_above=True
    )
    assert held == "object_0"
    assert lifted.xyz[2] > start.xyz[2] + 0.03  # off the table, in the hand
    assert after is None
    assert axis_tilt(placed, Pose()) < math.radians(5)
    assert math.dist(placed.xyz[:2], start.xyz[:2]) > 0.05  # it went somewhere else
    assert min(fingers) > 0.005


def test_solve_passes_the_choice_to_the_reasoner() -> None:
    code, out = _solve(RING, "--robot", "ur5", "--horizon", "4", "--grasps-from-above", "always")
    assert code == 0 and out["status"] == "succeeded", out
    # Reached from above at once; with the paper's grasps alone it needs objects moved.
    assert out["actions"] == ["pick(object_0, table)"], out["actions"]
