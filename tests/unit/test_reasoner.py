"""The reasoner core on real scenes: side grasps, placements, failure causes, the IK cache."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from proto.messages import Action, ActionGeometry, CheckReply, CheckRequest, HeldObject, WorldState
from proto.scene import Cylinder, Goal, MovableObject, Pose, Scene, Slot, Surface
from services.common.scenarios import load_scene
from services.geometry import grasps
from services.geometry.collision import CollisionWorld
from services.geometry.robot import RobotModel, load_robot
from services.geometry.timing import segment_duration
from services.geometry.transforms import pose_to_se3, se3_to_pose
from services.reasoner.context import ReasonerOptions
from services.reasoner.core import check

CLUTTER = "clutter_table/15/problem_0"


@pytest.fixture(scope="module")
def robot() -> RobotModel:
    return load_robot("panda")


@pytest.fixture(scope="module")
def clutter() -> Scene:
    return load_scene(CLUTTER)


def home_state(scene: Scene, robot: RobotModel, held: HeldObject | None = None) -> WorldState:
    return WorldState(scene=scene, q=[float(v) for v in robot.home], held=held)


def act(name: str, obj: str, support: str = "table") -> Action:
    return Action(name=name, args=[obj, support])


def run(
    scene: Scene,
    robot: RobotModel,
    *actions: Action,
    seed: int = 0,
    hints: list[ActionGeometry] | None = None,
) -> CheckReply:
    return check(
        CheckRequest(
            state=home_state(scene, robot), actions=list(actions), seed=seed, hints=hints or []
        )
    )


def without(scene: Scene, ids: set[str]) -> Scene:
    out = scene.model_copy(deep=True)
    out.objects = [o for o in out.objects if o.id not in ids]
    return out


def moved(scene: Scene, obj: str, dx: float, dy: float) -> Scene:
    out = scene.model_copy(deep=True)
    o = out.object(obj)
    o.pose = Pose(xyz=(o.pose.xyz[0] + dx, o.pose.xyz[1] + dy, o.pose.xyz[2]), rpy=o.pose.rpy)
    return out


def assert_pick_geometry(robot: RobotModel, scene: Scene, g: ActionGeometry) -> None:
    """q puts the tool on the object's axis with a horizontal side approach; pre_q is
    backed off along it, post_q lifted; all three are free as the planner checks them."""
    world = CollisionWorld(robot, home_state(scene, robot))
    obj = pose_to_se3(scene.object(g.object_id).pose)
    grasp = pose_to_se3(g.grasp)
    tool = world.tool_pose(g.q)
    assert np.linalg.norm((tool * grasp).translation - obj.translation) < 1.5e-3
    assert abs(tool.rotation[2, 2]) < 0.02  # approach horizontal
    assert abs(tool.rotation[2, 1]) < 0.02  # fingers close horizontally
    radial = obj.translation[:2] - tool.translation[:2]
    assert np.linalg.norm(radial) < 1.5e-3  # the tool sits on the axis
    pre = world.tool_pose(g.pre_q)
    back = tool.translation - pre.translation
    assert np.linalg.norm(back) == pytest.approx(grasps.APPROACH_STANDOFF, abs=2e-3)
    assert np.dot(back, tool.rotation[:, 2]) == pytest.approx(grasps.APPROACH_STANDOFF, abs=2e-3)
    post = world.tool_pose(g.post_q)
    assert post.translation - tool.translation == pytest.approx(
        [0.0, 0.0, grasps.LIFT_HEIGHT], abs=2e-3
    )
    assert world.is_valid(g.pre_q)
    assert world.is_valid(g.q, ignore={g.object_id})
    held = CollisionWorld(
        robot, home_state(scene, robot, HeldObject(object_id=g.object_id, grasp=g.grasp))
    )
    assert held.is_valid(g.post_q)


# ------------------------------------------------------------------- pick


def test_pick_in_the_clutter_names_real_neighbours_as_obstructors(
    robot: RobotModel, clutter: Scene
) -> None:
    reply = run(clutter, robot, act("pick", "object_0"))
    assert reply.geometry == []
    failure = reply.failure
    assert failure is not None
    assert failure.reason == "obstructed"
    assert failure.action_index == 0 and failure.target == "object_0"
    assert failure.obstructors
    assert "object_0" not in failure.obstructors and "table" not in failure.obstructors
    target = np.array(clutter.object("object_0").pose.xyz[:2])
    for o in failure.obstructors:
        # Neighbours: within an arm's hand-and-wrist length of the target.
        assert np.linalg.norm(np.array(clutter.object(o).pose.xyz[:2]) - target) < 0.25
    assert reply.ik_calls > 40  # every one of the 40 yaws was tried
    # The obstruction is the real cause: without those objects the pick is feasible.
    freed = without(clutter, set(failure.obstructors))
    again = run(freed, robot, act("pick", "object_0"))
    assert again.failure is None
    assert_pick_geometry(robot, freed, again.geometry[0])


def test_pick_of_an_outer_cylinder_succeeds(robot: RobotModel, clutter: Scene) -> None:
    reply = run(clutter, robot, act("pick", "object_11"))
    assert reply.failure is None
    assert len(reply.geometry) == 1
    g = reply.geometry[0]
    assert g.object_id == "object_11" and g.action == act("pick", "object_11")
    assert g.placement is None
    assert g.object_pose == clutter.object("object_11").pose
    assert_pick_geometry(robot, clutter, g)


def test_unreachable_object(robot: RobotModel) -> None:
    big = Surface(id="table", pose=Pose(xyz=(1.0, 0.0, -0.03)), size=(3.0, 1.0, 0.05))
    far = MovableObject(
        id="far", geometry=Cylinder(radius=0.015, height=0.2), pose=Pose(xyz=(1.6, 0.0, 0.096))
    )
    scene = Scene(name="far", surfaces=[big], objects=[far], goal=Goal(holding="far"))
    reply = run(scene, robot, act("pick", "far"))
    assert reply.failure is not None
    assert reply.failure.reason == "unreachable"
    assert reply.failure.obstructors == []


def test_the_grasp_yaws_are_forty_evenly_spaced(robot: RobotModel) -> None:
    # With the IK cache off and the target alone, the bound grasp is one of the 40 yaws
    # drawn from the action's seeded start; different seeds draw different starts.
    scene = Scene(
        name="lone",
        surfaces=[Surface(id="table", pose=Pose(xyz=(0.3, 0.0, -0.03)), size=(1.3, 0.75, 0.05))],
        objects=[
            MovableObject(
                id="can",
                geometry=Cylinder(radius=0.015, height=0.2),
                pose=Pose(xyz=(0.6, 0.0, 0.096)),
            )
        ],
        goal=Goal(holding="can"),
    )
    starts = set()
    for seed in range(3):
        reply = run(scene, robot, act("pick", "can"), seed=seed)
        assert reply.failure is None
        rng = np.random.default_rng([seed, 0])
        start = grasps.random_yaw_start(rng)
        yaws = grasps.side_grasp_yaws(start, 40)
        assert len(set(yaws)) == 40
        tool_in_object = pose_to_se3(reply.geometry[0].grasp).inverse()
        back = -tool_in_object.rotation[:2, 2]
        bound = math.atan2(back[1], back[0]) % (2 * math.pi)
        assert min(abs(math.remainder(bound - y, 2 * math.pi)) for y in yaws) < 1e-6
        starts.add(round(start, 6))
    assert len(starts) == 3


# ------------------------------------------------------------------ place


def test_pick_then_place_in_one_request(robot: RobotModel, clutter: Scene) -> None:
    reply = run(clutter, robot, act("pick", "object_11"), act("place", "object_11"))
    assert reply.failure is None
    assert [g.action.name for g in reply.geometry] == ["pick", "place"]
    pick, place = reply.geometry
    assert place.grasp == pick.grasp  # the grasp stays fixed in the tool frame
    assert place.placement is not None
    x, y, z = place.placement.xyz
    x0, x1, y0, y1 = clutter.surface("table").placement_region or (0, 0, 0, 0)
    assert x0 <= x <= x1 and y0 <= y <= y1
    assert z == pytest.approx(clutter.surface("table").top_z() + 0.1, abs=2e-3)
    for o in clutter.objects:
        if o.id != "object_11":
            assert math.dist((x, y), o.pose.xyz[:2]) >= 2 * 0.015 + 0.02
    # The held object rests at the placement when the arm is at q.
    holding = WorldState(
        scene=clutter, q=pick.post_q, held=HeldObject(object_id="object_11", grasp=pick.grasp)
    )
    held_world = CollisionWorld(robot, holding)
    rest = held_world.tool_pose(place.q) * pose_to_se3(place.grasp)
    assert np.linalg.norm(rest.translation - np.array(place.placement.xyz)) < 1.5e-3
    assert held_world.is_valid(place.pre_q)
    assert held_world.is_valid(place.q, held_may_touch={"table"})
    assert not held_world.is_valid(place.q)  # resting on the table, as it should
    released = clutter.model_copy(deep=True)
    released.object("object_11").pose = place.placement
    released_world = CollisionWorld(robot, WorldState(scene=released, q=place.q))
    assert released_world.is_valid(place.q, ignore={"object_11"})
    assert released_world.is_valid(place.post_q)
    above = (held_world.tool_pose(place.pre_q) * pose_to_se3(place.grasp)).translation
    above -= rest.translation
    assert above == pytest.approx([0.0, 0.0, grasps.LIFT_HEIGHT], abs=2e-3)


def test_place_without_holding_and_pick_while_holding_fail_not_held(
    robot: RobotModel, clutter: Scene
) -> None:
    reply = run(clutter, robot, act("place", "object_11"))
    assert reply.failure is not None and reply.failure.reason == "not_held"
    assert reply.failure.target == "table"
    reply = run(clutter, robot, act("pick", "object_11"), act("pick", "object_7"))
    assert len(reply.geometry) == 1
    assert reply.failure is not None
    assert reply.failure.reason == "not_held" and reply.failure.action_index == 1


def test_place_with_no_room_fails_no_placement(robot: RobotModel) -> None:
    cyl = Cylinder(radius=0.015, height=0.2)
    table = Surface(
        id="table",
        pose=Pose(xyz=(0.3, 0.0, -0.03)),
        size=(1.3, 0.75, 0.05),
        placement_region=(0.5, 0.52, 0.0, 0.02),
    )
    objects = [
        MovableObject(id="can", geometry=cyl, pose=Pose(xyz=(0.45, -0.25, 0.096))),
        MovableObject(id="blocker", geometry=cyl, pose=Pose(xyz=(0.51, 0.01, 0.096))),
    ]
    scene = Scene(name="full", surfaces=[table], objects=objects, goal=Goal(holding="can"))
    reply = run(scene, robot, act("pick", "can"), act("place", "can"))
    assert len(reply.geometry) == 1
    assert reply.failure is not None
    assert reply.failure.reason == "no_placement" and reply.failure.target == "table"
    assert reply.failure.action_index == 1


def test_a_spot_ringed_by_neighbours_is_named_by_what_its_hand_touches(
    robot: RobotModel,
) -> None:
    # Every spot of the region keeps its clearance, but a ring of neighbours stands
    # where the hand goes at every yaw: the failure names them, and on an open surface
    # no IK is spent to find out (the executive learns nothing from a table's blockers).
    cyl = Cylinder(radius=0.015, height=0.2)
    centre = (0.5, 0.0)
    table = Surface(
        id="table",
        pose=Pose(xyz=(0.3, 0.0, -0.03)),
        size=(1.3, 0.75, 0.05),
        placement_region=(centre[0] - 0.005, centre[0] + 0.005, -0.005, 0.005),
    )
    ring = [
        MovableObject(
            id=f"r{k}",
            geometry=cyl,
            pose=Pose(xyz=(centre[0] + 0.06 * math.cos(k * math.pi / 4),
                           centre[1] + 0.06 * math.sin(k * math.pi / 4), 0.096)),
        )
        for k in range(8)
    ]
    can = MovableObject(id="can", geometry=cyl, pose=Pose(xyz=(0.45, -0.25, 0.096)))
    scene = Scene(name="ringed", surfaces=[table], objects=[can, *ring], goal=Goal(holding="can"))
    picked = run(scene, robot, act("pick", "can"))
    reply = run(scene, robot, act("pick", "can"), act("place", "can"))
    assert reply.failure is not None
    assert reply.failure.reason == "no_placement" and reply.failure.action_index == 1
    assert reply.failure.obstructors and set(reply.failure.obstructors) <= {o.id for o in ring}
    assert reply.ik_calls == picked.ik_calls  # the set-down asked IK nothing


# ------------------------------------------------------- horizon, cache, determinism


def test_the_reply_holds_the_feasible_prefix(robot: RobotModel, clutter: Scene) -> None:
    reply = run(
        clutter,
        robot,
        act("pick", "object_11"),
        act("place", "object_11"),
        act("pick", "object_0"),
        act("place", "object_0"),
    )
    assert reply.failure is not None
    assert reply.failure.action_index == len(reply.geometry) == 2
    assert reply.failure.action == act("pick", "object_0")
    assert reply.failure.reason == "obstructed" and reply.failure.obstructors


def test_same_seed_same_reply(robot: RobotModel, clutter: Scene) -> None:
    actions = (act("pick", "object_11"), act("place", "object_11"), act("pick", "object_0"))
    a = run(clutter, robot, *actions, seed=4)
    b = run(clutter, robot, *actions, seed=4)
    assert a.model_dump(exclude={"elapsed_s"}) == b.model_dump(exclude={"elapsed_s"})
    assert a.ik_calls > 0 and a.elapsed_s > 0


def test_hints_are_reused_while_the_object_stays_put(robot: RobotModel, clutter: Scene) -> None:
    actions = (act("pick", "object_11"), act("place", "object_11"))
    first = run(clutter, robot, *actions, seed=1)
    assert first.failure is None and first.cache_hits == 0
    cached = run(clutter, robot, *actions, seed=2, hints=first.geometry)
    assert cached.failure is None
    assert cached.cache_hits == 2
    assert cached.geometry == first.geometry
    assert cached.ik_calls == 0
    # Within 5 mm the cache still holds; 2 cm away it does not.
    nudged = run(
        moved(clutter, "object_11", 0.003, 0.0), robot, *actions, seed=2, hints=first.geometry
    )
    assert nudged.cache_hits == 2
    away = run(
        moved(clutter, "object_11", 0.02, 0.0), robot, actions[0], seed=2, hints=first.geometry
    )
    assert away.cache_hits == 0
    assert away.failure is None and away.geometry[0] != first.geometry[0]


def test_a_hint_that_now_collides_is_not_reused(robot: RobotModel, clutter: Scene) -> None:
    first = run(clutter, robot, act("pick", "object_11"), seed=1)
    g = first.geometry[0]
    # Put another object where the hand stands at the approach pose.
    world = CollisionWorld(robot, home_state(clutter, robot))
    pre = world.tool_pose(g.pre_q).translation
    crowded = clutter.model_copy(deep=True)
    crowded.objects.append(
        MovableObject(
            id="intruder",
            geometry=Cylinder(radius=0.015, height=0.2),
            pose=Pose(xyz=(pre[0], pre[1], 0.096)),
        )
    )
    reply = run(crowded, robot, act("pick", "object_11"), seed=1, hints=[g])
    assert reply.cache_hits == 0


def test_bad_requests_raise_value_errors(robot: RobotModel, clutter: Scene) -> None:
    with pytest.raises(ValueError, match=r"actions\[0\].args\[0\]"):
        run(clutter, robot, act("pick", "ghost"))
    with pytest.raises(ValueError, match=r"actions\[1\].args\[1\]"):
        run(clutter, robot, act("pick", "object_11"), act("place", "object_11", "shelf"))
    with pytest.raises(ValueError, match=r"actions\[0\].name"):
        run(clutter, robot, Action(name="juggle", args=["object_11", "table"]))
    with pytest.raises(ValueError, match=r"actions\[0\].args"):
        run(clutter, robot, Action(name="pick", args=["object_11"]))
    with pytest.raises(ValueError, match="state.q"):
        check(
            CheckRequest(
                state=WorldState(scene=clutter, q=[0.0] * 6), actions=[act("pick", "object_11")]
            )
        )


def test_unstack_and_stack_use_slots(robot: RobotModel) -> None:
    cyl = Cylinder(radius=0.015, height=0.2)
    table = Surface(
        id="table",
        pose=Pose(xyz=(0.3, 0.0, -0.03)),
        size=(1.3, 0.75, 0.05),
        slots=[
            Slot(id="s1", pose=Pose(xyz=(0.5, 0.2, -0.005))),
            Slot(id="s2", pose=Pose(xyz=(0.5, -0.2, -0.005))),
        ],
    )
    can = MovableObject(id="a", geometry=cyl, pose=Pose(xyz=(0.5, 0.2, 0.096)))
    squatter = MovableObject(id="b", geometry=cyl, pose=Pose(xyz=(0.52, -0.19, 0.096)))
    actions = (act("unstack", "a", "s1"), act("stack", "a", "s2"))
    scene = Scene(
        name="slots",
        domain="non_monotonic",
        surfaces=[table],
        objects=[can],
        goal=Goal(on={"a": "s2"}),
    )
    reply = run(scene, robot, *actions)
    assert reply.failure is None
    placement = reply.geometry[1].placement
    assert placement is not None
    assert placement.xyz[:2] == pytest.approx((0.5, -0.2))
    # An object standing on the slot blocks it, and is named.
    taken = scene.model_copy(update={"objects": [can, squatter]})
    reply = run(taken, robot, *actions)
    assert reply.failure is not None
    assert reply.failure.reason == "no_placement"
    assert reply.failure.target == "s2" and reply.failure.obstructors == ["b"]


def test_a_hand_made_ring_names_its_members_as_obstructors(robot: RobotModel) -> None:
    """A target ringed by eight cylinders 5 cm away: every side grasp hits the ring, the
    obstructors are ring members, and with them gone the pick is free."""
    table = load_scene("clutter_table/15/problem_0").surfaces[0]
    cyl = Cylinder(radius=0.015, height=0.2)
    centre = (0.6, 0.0)
    ring = [
        MovableObject(
            id=f"ring_{k}",
            geometry=cyl,
            pose=Pose(
                xyz=(
                    centre[0] + 0.05 * math.cos(k * math.pi / 4),
                    centre[1] + 0.05 * math.sin(k * math.pi / 4),
                    0.096,
                )
            ),
        )
        for k in range(8)
    ]
    target = MovableObject(id="target", geometry=cyl, pose=Pose(xyz=(*centre, 0.096)), color="red")
    scene = Scene(
        name="ring", surfaces=[table], objects=[target, *ring], goal=Goal(holding="target")
    )
    reply = run(scene, robot, act("pick", "target"))
    assert reply.failure is not None and reply.failure.reason == "obstructed"
    names = set(reply.failure.obstructors)
    assert names and names <= {o.id for o in ring}
    freed = without(scene, names)
    assert run(freed, robot, act("pick", "target")).failure is None


def test_lying_cylinder_is_grasped_from_above_clear_of_the_table(robot: RobotModel) -> None:
    """A knocked-over cylinder: its grasps around the (now level) axis include the ones
    from above; the tool stops one of the LYING_STANDOFFS short of the axis so the
    fingertips clear the table, and the place that follows stands it upright."""
    scene = load_scene("tests/e2e/scenes/knocked_over.yaml")
    lying = next(o for o in scene.objects if o.id == "object_0")
    frame = pose_to_se3(lying.pose)
    assert grasps.standoffs_for(frame.rotation) == grasps.LYING_STANDOFFS
    assert grasps.standoffs_for(pose_to_se3(Pose()).rotation) == (0.0,)

    reply = run(scene, robot, act("pick", "object_0"), act("place", "object_0"))
    assert reply.failure is None, reply.failure
    pick, place = reply.geometry
    tool = frame * pose_to_se3(pick.grasp).inverse()
    assert tool.rotation[2, 2] < -0.9  # approaching downwards
    axis = frame.rotation[:, 2]
    off = tool.translation - frame.translation
    off_axis = off - (off @ axis) * axis
    standoff = float(np.linalg.norm(off_axis))
    assert any(abs(standoff - s) < 1e-3 for s in grasps.LYING_STANDOFFS), standoff
    assert place.placement is not None
    assert max(abs(place.placement.rpy[0]), abs(place.placement.rpy[1])) < 1e-6


def test_beyond_mid_height_reach_a_higher_grasp_is_tried(robot: RobotModel, clutter: Scene) -> None:
    """0.93 m out, no side grasp at mid-height has an IK solution on the Panda (its
    reach there ends ~0.915 m); one higher up the cylinder does."""
    scene = without(clutter, {o.id for o in clutter.objects if o.id != "object_0"})
    far = scene.model_copy(deep=True)
    far.objects[0].pose = Pose(xyz=(0.93, 0.0, far.objects[0].pose.xyz[2]))
    reply = run(far, robot, act("pick", "object_0"))
    assert reply.failure is None, reply.failure
    tool_in_object = pose_to_se3(reply.geometry[0].grasp).inverse()
    height = far.objects[0].geometry.height  # type: ignore[union-attr]
    lowest_fallback = (grasps.FALLBACK_HEIGHT_FRACTIONS[0] - 0.5) * height
    assert tool_in_object.translation[2] > lowest_fallback - 1e-6


def test_a_turned_grasp_is_set_down_at_the_hinted_spot(
    robot: RobotModel, clutter: Scene
) -> None:
    """Mid-carry the object turned in the hand: the cached placement no longer fits the
    grasp, but its spot is tried first, so the hand need not go elsewhere."""
    reply = run(clutter, robot, act("pick", "object_11"), act("place", "object_11"))
    assert reply.failure is None, reply.failure
    pick, place = reply.geometry
    assert place.placement is not None
    tip = pin.SE3(pin.utils.rpyToMatrix(0.0, 0.09, 0.0), np.zeros(3))
    turned = pose_to_se3(pick.grasp) * tip
    held = HeldObject(object_id="object_11", grasp=se3_to_pose(turned))
    state = WorldState(scene=clutter, q=place.pre_q, held=held)
    again = check(CheckRequest(state=state, actions=[act("place", "object_11")], hints=[place]))
    assert again.failure is None, again.failure
    assert again.cache_hits == 0  # not reused as it was: the grasp differs
    new = again.geometry[0]
    assert new.placement is not None
    assert new.placement.xyz[:2] == pytest.approx(place.placement.xyz[:2], abs=1e-9)
    assert new.grasp == held.grasp
    # at the yaw it was bound with: the hand tilts to right the object, the arm stays
    assert new.placement.rpy[2] == pytest.approx(place.placement.rpy[2], abs=1e-9)
    assert float(np.max(np.abs(np.subtract(new.q, place.q)))) < 0.5


def test_an_object_is_set_down_near_where_it_was_picked_but_out_of_its_old_spot(
    robot: RobotModel, clutter: Scene
) -> None:
    scene = without(clutter, {o.id for o in clutter.objects} - {"object_0", "object_11"})
    src = scene.object("object_11").pose.xyz
    opts = ReasonerOptions()
    for seed in range(3):
        reply = check(
            CheckRequest(
                state=home_state(scene, robot),
                actions=[act("pick", "object_11"), act("place", "object_11")],
                seed=seed,
            ),
            opts,
        )
        assert reply.failure is None, reply.failure
        placement = reply.geometry[1].placement
        assert placement is not None
        carry = math.dist(placement.xyz[:2], src[:2])
        # The table is open all around: the nearest open spot, not a random one.
        assert opts.min_carry <= carry < opts.min_carry + 0.05


def _picks_obstructed_from(xy: tuple[float, ...], scene: Scene, placed: str, radius: float) -> int:
    """The objects whose picking a spot would be in the way of: within `radius` of them,
    on their side towards the robot (at the origin)."""
    n = 0
    for o in scene.objects:
        centre = np.array(o.pose.xyz[:2])
        rel = np.array(xy) - centre
        if o.id != placed and np.linalg.norm(rel) < radius and rel @ -centre > 0:
            n += 1
    return n


@pytest.mark.parametrize("obj", ["object_11", "object_7", "object_3"])
def test_an_object_moved_out_of_the_way_is_not_set_down_in_front_of_others(
    robot: RobotModel, clutter: Scene, obj: str
) -> None:
    def placed(opts: ReasonerOptions, seed: int) -> tuple[float, ...]:
        reply = check(
            CheckRequest(
                state=home_state(clutter, robot),
                actions=[act("pick", obj), act("place", obj)],
                seed=seed,
            ),
            opts,
        )
        assert reply.failure is None, reply.failure
        assert reply.geometry[1].placement is not None
        return reply.geometry[1].placement.xyz[:2]

    opts = ReasonerOptions()
    for seed in range(2):
        spot = placed(opts, seed)
        assert _picks_obstructed_from(spot, clutter, obj, opts.fan_radius) <= 1, spot
        # Ranked by open space and carry alone, the spot is in front of 6 to 8 others.
        alone = placed(replace(opts, fan_weight=0.0), seed)
        assert _picks_obstructed_from(alone, clutter, obj, opts.fan_radius) >= 5, alone


def test_pitched_side_grasps_reach_over_the_clutter(robot: RobotModel) -> None:
    """An option beyond the paper's level grasps: with approaches pitched down 35
    degrees as well, a target boxed in at the level is reached from above the side."""
    scene = load_scene("clutter_table/20/problem_6")
    pick = act("pick", "object_0")
    level = check(CheckRequest(state=home_state(scene, robot), actions=[pick], seed=0))
    assert level.failure is not None and level.failure.reason == "obstructed"
    opts = ReasonerOptions(grasp_pitches=(0.0, math.radians(35)))
    pitched = check(CheckRequest(state=home_state(scene, robot), actions=[pick], seed=0), opts)
    assert pitched.failure is None, pitched.failure
    g = pitched.geometry[0]
    tool = pose_to_se3(scene.object("object_0").pose) * pose_to_se3(g.grasp).inverse()
    assert tool.rotation[2, 2] == pytest.approx(-math.sin(math.radians(35)), abs=1e-6)


def test_grasps_from_above_are_asked_for_and_come_after_the_level_ones() -> None:
    """clutter_table/35/problem_0, UR5: every level side grasp of object_0 touches a
    neighbour; asked for, a grasp from above (steep, on the upper end) is free."""
    scene = load_scene("clutter_table/35/problem_0")
    scene = scene.model_copy(update={"robot": scene.robot.model_copy(update={"name": "ur5"})})
    ur5 = load_robot("ur5")
    state = home_state(scene, ur5)
    pick = [act("pick", "object_0")]
    level = check(CheckRequest(state=state, actions=pick, seed=0))
    assert level.failure is not None and level.failure.reason == "obstructed"
    above = check(CheckRequest(state=state, actions=pick, seed=0, grasps_from_above=True))
    assert above.failure is None, above.failure
    pitch, height = ReasonerOptions().grasps_from_above[0]
    obj = scene.object("object_0")
    assert isinstance(obj.geometry, Cylinder)
    tool = pose_to_se3(obj.pose) * pose_to_se3(above.geometry[0].grasp).inverse()
    assert tool.rotation[2, 2] == pytest.approx(-math.sin(pitch), abs=1e-6)
    top_offset = (height - 0.5) * obj.geometry.height
    assert tool.translation[2] == pytest.approx(obj.pose.xyz[2] + top_offset, abs=1e-6)
    # An outer cylinder with a free level grasp keeps it (the paper's grasp first).
    free = check(
        CheckRequest(state=state, actions=[act("pick", "object_3")], seed=0,
                     grasps_from_above=True)
    )
    assert free.failure is None, free.failure
    g = pose_to_se3(scene.object("object_3").pose) * pose_to_se3(free.geometry[0].grasp).inverse()
    assert g.rotation[2, 2] == pytest.approx(0.0, abs=1e-6)


def test_the_ur5_gripper_grasps_a_lying_cylinder_from_farther_back() -> None:
    """Its pads reach 0.019 m past the tool frame: the Panda's 6 mm stand-off puts
    them into the table, the next one clears it."""
    scene = load_scene("tests/e2e/scenes/knocked_over.yaml")
    scene = scene.model_copy(update={"robot": scene.robot.model_copy(update={"name": "ur5"})})
    ur5 = load_robot("ur5")
    reply = run(scene, ur5, act("pick", "object_0"))
    assert reply.failure is None, reply.failure
    frame = pose_to_se3(scene.object("object_0").pose)
    tool = frame * pose_to_se3(reply.geometry[0].grasp).inverse()
    off = tool.translation - frame.translation
    axis = frame.rotation[:, 2]
    off_axis = off - (off @ axis) * axis
    assert float(np.linalg.norm(off_axis)) == pytest.approx(grasps.LYING_STANDOFFS[1], abs=1e-3)


def test_a_set_down_out_of_reach_backtracks_to_a_higher_grasp(robot: RobotModel) -> None:
    """non_monotonic/8_cylinders' goal slot surface_11 is 0.922 m out, past where the
    Panda reaches at mid-height. Moved near the robot (as a perturbation does),
    object_3 has mid-height grasps; the stack then finds no IK solution with the grasp
    it was picked with, and the check picks it again, highest grasps first."""
    scene = load_scene("non_monotonic/8_cylinders")
    scene = moved(scene, "object_3", 0.45 - 0.9, 0.45 - 0.2)  # near the robot
    scene = moved(scene, "object_7", 0.3, -1.1)  # its red neighbour, out of the way
    actions = [act("pick", "object_3"), act("stack", "object_3", "surface_11")]
    reply = check(CheckRequest(state=home_state(scene, robot), actions=actions, seed=0))
    assert reply.failure is None, reply.failure
    obj = scene.object("object_3")
    tool = pose_to_se3(obj.pose) * pose_to_se3(reply.geometry[0].grasp).inverse()
    assert tool.translation[2] > obj.pose.xyz[2] + 0.03  # above mid-height
    # With the grasp a mid-height pick gives, the slot has no IK solution at all.
    alone = check(CheckRequest(state=home_state(scene, robot), actions=actions[:1], seed=0))
    assert alone.failure is None
    mid = pose_to_se3(obj.pose) * pose_to_se3(alone.geometry[0].grasp).inverse()
    assert mid.translation[2] == pytest.approx(obj.pose.xyz[2], abs=1e-6)


def test_at_the_edge_of_the_reach_the_yaws_between_the_samples_are_tried(
    robot: RobotModel,
) -> None:
    """non_monotonic/8_cylinders' object_0 stands 0.93 m out: the Panda reaches it only
    high up and from a few degrees of yaw, which seed 0's 40 samples all miss."""
    scene = load_scene("non_monotonic/8_cylinders")
    actions = [act("unstack", "object_0", "surface_4")]
    for seed in range(8):
        reply = check(CheckRequest(state=home_state(scene, robot), actions=actions, seed=seed))
        assert reply.failure is None or reply.failure.reason == "obstructed", reply.failure
    reply = check(CheckRequest(state=home_state(scene, robot), actions=actions, seed=0))
    assert reply.failure is None, reply.failure
    obj = scene.object("object_0")
    tool = pose_to_se3(obj.pose) * pose_to_se3(reply.geometry[0].grasp).inverse()
    top = grasps.FALLBACK_HEIGHT_FRACTIONS[-1]
    assert tool.translation[2] == pytest.approx(
        obj.pose.xyz[2] + (top - 0.5) * obj.geometry.height, abs=1e-6  # type: ignore[union-attr]
    )


def _recorded_check(name: str) -> CheckRequest:
    """A check request the executive wrote out during a run (tests/unit/data)."""
    data = Path(__file__).parent / "data" / f"{name}.json"
    return CheckRequest.model_validate_json(data.read_text())


def test_a_set_down_in_a_crowd_turns_down_yaws_whose_hand_collides_before_any_ik() -> None:
    # A check from clutter_table/40/problem_12 (Panda, h=6, 16 actions in), written out
    # by the executive: five cached actions and a new set-down of object_39 among 39
    # others, where most yaws of the best-ranked spots put a finger into a neighbour.
    request = _recorded_check("crowded_set_down")
    assert str(request.actions[-1]) == "place(object_39, table)"
    # The cached first action is not looked at again for a quicker grasp: this test is
    # about the set-down at the end.
    kept = replace(ReasonerOptions(), quick_move_s=math.inf)
    quick = check(request, kept)
    slow = check(request, replace(kept, hand_check_first=False))
    for reply in (quick, slow):
        assert reply.failure is None and len(reply.geometry) == 6
        assert reply.cache_hits == 5
    spot_quick, spot_slow = quick.geometry[5].placement, slow.geometry[5].placement
    assert spot_quick is not None and spot_slow is not None
    assert spot_quick.xyz == pytest.approx(spot_slow.xyz)  # the same spot...
    assert quick.ik_calls < slow.ik_calls / 3  # ...for a fraction of the IK (455 vs 1736)


def test_spots_as_far_out_as_one_the_arm_does_not_reach_wait_for_the_nearer_ones() -> None:
    # The same set-down of object_39 on clutter_table/40/problem_12's crowded table: the
    # best-ranked spots are behind the clutter, where no yaw that keeps the hand clear
    # has an IK solution. After the first such spot, the spots as far out are tried
    # only once the nearer ones have been: the same spot is found (0.33 m out) for 30
    # IK calls instead of 455.
    request = _recorded_check("crowded_set_down")
    kept = replace(ReasonerOptions(), quick_move_s=math.inf)
    in_rank_order = check(request, replace(kept, reach_deferral=0.0))
    deferring = check(request, kept)
    for reply in (in_rank_order, deferring):
        assert reply.failure is None and len(reply.geometry) == 6
    spot, ranked_spot = deferring.geometry[5].placement, in_rank_order.geometry[5].placement
    assert spot is not None and ranked_spot is not None
    assert spot.xyz == pytest.approx(ranked_spot.xyz)
    assert deferring.ik_calls < in_rank_order.ik_calls / 5


def test_a_set_down_on_a_slot_at_the_edge_of_the_reach_tries_the_yaws_between() -> None:
    # A check from non_monotonic/8_cylinders (Panda, h=6, seed 4), written out by the
    # executive after its fifth reset: a perturbation had knocked object_0 off its goal
    # slot surface_8 (0.93 m out) to near the robot. None of the 40 set-down yaws there
    # has an IK solution with the grasp the pick is bound with; the run had learned
    # cannotStack(object_0, surface_8), found no plan, and failed.
    request = _recorded_check("edge_of_reach_stack")
    assert [str(a) for a in request.actions[1:]] == [
        "pick(object_0, table)", "stack(object_0, surface_8)"
    ]
    coarse = check(request, replace(ReasonerOptions(), yaws_between=0))
    assert coarse.failure is not None and coarse.failure.action_index == 2
    assert coarse.failure.obstructors == []
    assert "no IK solution" in coarse.failure.message
    fine = check(request)
    assert fine.failure is None and len(fine.geometry) == 3
    placed = fine.geometry[2].placement
    assert placed is not None
    assert placed.xyz[:2] == pytest.approx((-0.25, 0.9), abs=1e-6)  # surface_8's centre


def test_one_check_redraws_its_placements_a_bounded_number_of_times() -> None:
    # A whole-plan check from clutter_table/40/problem_6 (Panda, h=inf), written out by
    # the executive: 41 actions among 40 cylinders, where later picks keep finding the
    # objects this check set down in their way. With placements blind to the later
    # picks (as when it was recorded), redrawing each of them up to `placement_retries`
    # times had cost 22 redraws and 4898 IK calls in this check.
    request = _recorded_check("whole_plan_backtracking")
    assert len(request.actions) == 41
    blind = replace(ReasonerOptions(), later_pick_weight=0.0)
    unbounded = check(request, replace(blind, redraws_per_check=1000))
    bounded = check(request, blind)
    for reply in (unbounded, bounded):
        # Either way the check ends at an obstructed pick, naming what to move.
        assert reply.failure is not None and reply.failure.reason == "obstructed"
        assert reply.failure.obstructors
    assert bounded.ik_calls < unbounded.ik_calls / 2  # 1116 against 4898


def test_placements_keep_off_the_way_to_the_objects_picked_later_in_the_check() -> None:
    # The same check, its redraws unbounded: placements that keep out of the strips
    # from the base to the objects the plan picks later block fewer of those picks,
    # so the check redraws less (1393 IK calls against 4898) and gets as far.
    request = _recorded_check("whole_plan_backtracking")
    unbounded = replace(ReasonerOptions(), redraws_per_check=1000)
    blind = check(request, replace(unbounded, later_pick_weight=0.0))
    seeing = check(request, unbounded)
    assert seeing.ik_calls < blind.ik_calls / 2
    assert seeing.failure is not None and blind.failure is not None
    assert seeing.failure.action_index >= 28


def _move_time(robot: RobotModel, a: list[float], b: list[float]) -> float:
    return segment_duration(a, b, robot.max_velocity, robot.max_acceleration)


def _far_start(robot: RobotModel, clutter: Scene) -> tuple[ActionGeometry, list[float]]:
    """A pick of object_11 bound from home, and an arm configuration from which it is
    slow to reach: the approach of another valid grasp of the same object."""
    first_valid = replace(ReasonerOptions(), move_alternatives=0)
    bound = [
        check(CheckRequest(state=home_state(clutter, robot), actions=[act("pick", "object_11")],
                           seed=seed), first_valid).geometry[0]
        for seed in range(12)
    ]
    hint = bound[1]
    far = max(bound, key=lambda g: _move_time(robot, g.pre_q, hint.pre_q))
    assert _move_time(robot, far.pre_q, hint.pre_q) > ReasonerOptions().quick_move_s
    return hint, far.pre_q


def test_the_next_action_s_hint_gives_way_to_a_grasp_the_arm_reaches_sooner(
    robot: RobotModel, clutter: Scene
) -> None:
    hint, start = _far_start(robot, clutter)
    state = WorldState(scene=clutter, q=start)
    request = CheckRequest(state=state, actions=[act("pick", "object_11")], seed=3, hints=[hint])
    rebound = check(request)
    assert rebound.failure is None and rebound.cache_hits == 0
    quick = rebound.geometry[0]
    assert _move_time(robot, start, quick.pre_q) <= ReasonerOptions().quick_move_s
    assert _move_time(robot, start, quick.pre_q) < _move_time(robot, start, hint.pre_q)
    assert_pick_geometry(robot, clutter, quick)
    # Told that no move is slow, the reasoner keeps the hint as the IK cache does.
    kept = check(request, replace(ReasonerOptions(), quick_move_s=math.inf))
    assert kept.cache_hits == 1 and kept.geometry[0] == hint and kept.ik_calls == 0


def test_a_slow_first_grasp_is_weighed_against_the_next_ones_the_hand_turns_least_to(
    robot: RobotModel, clutter: Scene
) -> None:
    _, start = _far_start(robot, clutter)
    state = WorldState(scene=clutter, q=start)
    request = CheckRequest(state=state, actions=[act("pick", "object_11")], seed=0)
    first = check(request, replace(ReasonerOptions(), move_alternatives=0)).geometry[0]
    quickest = check(request).geometry[0]
    slow = _move_time(robot, start, first.pre_q)
    assert slow > ReasonerOptions().quick_move_s  # seed 0 samples a slow one first (1.65 s)
    assert _move_time(robot, start, quickest.pre_q) < slow / 2  # 0.16 s
    assert_pick_geometry(robot, clutter, quickest)
