"""A knocked-over cylinder, end to end in one process: the real reasoner (Pinocchio,
coal), motion planner (OMPL) and simulator (PyBullet) bind, plan and execute a pick of
a cylinder lying on its side and a place that stands it upright again; and a static
run in which every released object stays where it was set down."""

from __future__ import annotations

import math
from pathlib import Path

from proto.messages import (
    Action,
    CheckRequest,
    CreateWorld,
    ExecuteRequest,
    MotionRequest,
    RunRef,
    WorldState,
)
from proto.scene import Pose, Scene
from services.common.scenarios import load_scene
from services.executive.state import observed_world
from services.geometry.poses import axis_tilt
from services.motion_planner.core import plan_motion
from services.reasoner.core import check
from services.simulator import Simulator
from tests.e2e.test_changing import _solve

SCENE = "tests/e2e/scenes/knocked_over.yaml"
UPRIGHT = Pose()


def _pick_and_place(
    sim: Simulator, obj: str, scene: Scene | None = None, grasps_from_above: bool = False
) -> list[tuple[str | None, Pose, list[float]]]:
    """Bind pick(obj) and place(obj) in one check, then plan and execute each from the
    observed world: (held, pose of obj, finger-to-obj distances) after each."""
    scene = scene or load_scene(SCENE)
    sim.create(CreateWorld(run_id="r", scene=scene, seed=0))
    world: WorldState = observed_world(scene, sim.observe(RunRef(run_id="r")))
    actions = [Action(name="pick", args=[obj, "table"]), Action(name="place", args=[obj, "table"])]
    reply = check(
        CheckRequest(
            state=world, actions=actions, seed=0, grasps_from_above=grasps_from_above
        )
    )
    assert reply.failure is None, reply.failure
    out = []
    for g in reply.geometry:
        motion = plan_motion(
            MotionRequest(state=world, geometry=g, timeout_s=10.0, attempts=3, seed=0)
        )
        assert motion.status == "ok", motion.failure
        done = sim.execute(
            ExecuteRequest(
                run_id="r",
                action=g.action,
                object_id=g.object_id,
                gripper="close" if g.action.name == "pick" else "open",
                approach=motion.approach,
                engage=motion.engage,
                retreat=motion.retreat,
            )
        )
        obs = sim.observe(RunRef(run_id="r"))
        w = sim.world("r")
        out.append((done.holding, obs.objects[obj], w.finger_distances(obj)))
        world = observed_world(scene, obs)
    return out


def test_lying_cylinder_is_picked_from_above_and_set_down_upright(sim: Simulator) -> None:
    scene = load_scene(SCENE)
    lying = next(o for o in scene.objects if o.id == "object_0")
    assert axis_tilt(lying.pose, UPRIGHT) > math.radians(80)

    (held, lifted, _), (after, placed, fingers) = _pick_and_place(sim, "object_0")
    assert held == "object_0"
    assert lifted.xyz[2] > lying.pose.xyz[2] + 0.03  # off the table, in the hand
    assert after is None
    assert axis_tilt(placed, UPRIGHT) < math.radians(5)  # righted
    assert min(fingers) > 0.005  # both fingers parted from it


def test_static_run_disturbs_nothing_it_sets_down(tmp_path: Path) -> None:
    """clutter_table/15/problem_5, Panda, h=6: a released cylinder used to stay stuck to
    one pad as the hand opened (an anchored contact) and the retreat tipped it 27
    degrees; the hand then caught it instead of the goal object. In a static scene
    any mismatch means the robot disturbed something."""
    out, evs = _solve(tmp_path, "clutter_table/15/problem_5", "--robot", "panda", "--horizon", "6")
    assert out["status"] == "succeeded", out
    kinds = [e["kind"] for e in evs]
    assert "execution" in kinds and "mismatch" not in kinds
    assert out["mismatches"] == 0
