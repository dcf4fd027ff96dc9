"""Scenario conversions: the Non-Monotonic and Sort Clutter reference instances."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml

from clients.scenario_tools import (
    convert_non_monotonic,
    convert_sort_clutter,
    generate_set,
    main,
    non_monotonic_scene,
)
from clients.sort_clutter_scenes import generate_sort_clutter
from proto.messages import Action, CheckRequest, Failure, WorldState
from proto.scene import Scene
from services.common.robots import PANDA
from services.common.scenarios import load_scene
from services.executive.state import support_of
from services.reasoner.core import check
from services.simulator import SimWorld

# The authors' non_monotonic/6_cylinders.yaml, as data: slots in the table frame,
# objects in their slot's frame.
REFERENCE_6 = """
num_objects: 6
object_0: {pose: [0.0, 0.0, 0.001], frame_id: surface_3}
object_1: {pose: [0.0, 0.0, 0.001], frame_id: surface_4}
object_2: {pose: [0.0, 0.0, 0.001], frame_id: surface_5}
object_3: {pose: [0.0, 0.0, 0.001], frame_id: surface_9}
object_4: {pose: [0.0, 0.0, 0.001], frame_id: surface_10}
object_5: {pose: [0.0, 0.0, 0.001], frame_id: surface_11}
num_surfaces: 12
surface_0: {pose: [0.50, -0.45, 0.026, 0, 0, 0], frame_id: table}
surface_1: {pose: [0.50, -0.3, 0.026, 0, 0, 0], frame_id: table}
surface_2: {pose: [0.50, -0.15, 0.026, 0, 0, 0], frame_id: table}
surface_3: {pose: [0.60, -0.45, 0.026, 0, 0, 0], frame_id: table}
surface_4: {pose: [0.60, -0.3, 0.026, 0, 0, 0], frame_id: table}
surface_5: {pose: [0.60, -0.15, 0.026, 0, 0, 0], frame_id: table}
surface_6: {pose: [-0.45, 0.6, 0.026, 0, 0, 0], frame_id: table}
surface_7: {pose: [-0.3, 0.6, 0.026, 0, 0, 0], frame_id: table}
surface_8: {pose: [-0.15, 0.6, 0.026, 0, 0, 0], frame_id: table}
surface_9: {pose: [-0.45, 0.5, 0.026, 0, 0, 0], frame_id: table}
surface_10: {pose: [-0.30, 0.5, 0.026, 0, 0, 0], frame_id: table}
surface_11: {pose: [-0.15, 0.5, 0.026, 0, 0, 0], frame_id: table}
"""

# Beside the repository, as the workspace and CI lay it out.
REFERENCE_DIR = Path(__file__).resolve().parents[3] / "shared" / "reference" / "rh-tamp-instances"


def reference_6() -> dict[str, object]:
    data = yaml.safe_load(REFERENCE_6)
    assert isinstance(data, dict)
    return data


def slot_xy(scene: Scene, slot_id: str) -> tuple[float, float]:
    for slot in scene.surface("table").slots:
        if slot.id == slot_id:
            return slot.pose.xyz[0], slot.pose.xyz[1]
    raise KeyError(slot_id)


def test_committed_6_cylinder_scene_is_the_conversion_of_the_reference() -> None:
    converted = non_monotonic_scene("non_monotonic/6_cylinders", reference_6(), source="x")
    committed = load_scene("non_monotonic/6_cylinders")
    assert "non_monotonic/6_cylinders.yaml" in committed.source
    assert converted.model_copy(update={"source": committed.source}) == committed


@pytest.mark.parametrize("n", [6, 8])
def test_non_monotonic_counts_goal_and_colours(n: int) -> None:
    scene = load_scene(f"non_monotonic/{n}_cylinders")
    k = n // 2
    table = scene.surface("table")
    assert scene.domain == "non_monotonic" and scene.robot.name == "panda"
    assert len(scene.objects) == n and len(table.slots) == 2 * n
    assert [o.color for o in scene.objects] == ["blue"] * k + ["red"] * k
    # Blue i from slot k+i to 2k+i; red k+i from slot 3k+i to i.
    expected = {f"object_{i}": f"surface_{2 * k + i}" for i in range(k)}
    expected |= {f"object_{k + i}": f"surface_{i}" for i in range(k)}
    assert scene.goal.on == expected and scene.goal.holding is None
    for i, o in enumerate(scene.objects):
        start = f"surface_{k + i}" if i < k else f"surface_{3 * k + i - k}"
        assert support_of(scene, o.pose) == start, o.id
        assert o.pose.xyz[:2] == pytest.approx(slot_xy(scene, start), abs=1e-9)
        assert o.pose.xyz[2] == pytest.approx(table.top_z() + 0.001 + 0.1)
    # Static by default; moved objects would land in the original's region.
    assert scene.perturbation.move_prob == 0.0
    assert scene.perturbation.move.kind == "uniform_region"
    assert scene.perturbation.move.region == (0.3, 0.6, 0.3, 0.6)


def test_non_monotonic_frames_and_slots() -> None:
    scene = load_scene("non_monotonic/6_cylinders")
    table = scene.surface("table")
    assert table.pose.xyz == (0.3, 0.3, -0.03) and table.size == (1.3, 1.3, 0.05)
    assert table.placement_region == (0.3, 0.7, -0.3, 0.7)
    # Table frame (0.50, -0.45, 0.026) is the world (0.80, -0.15, -0.004).
    assert slot_xy(scene, "surface_0") == pytest.approx((0.8, -0.15))
    assert slot_xy(scene, "surface_5") == pytest.approx((0.9, 0.15))
    assert slot_xy(scene, "surface_6") == pytest.approx((-0.15, 0.9))
    assert slot_xy(scene, "surface_11") == pytest.approx((0.15, 0.8))
    slots = table.slots
    assert all(s.radius == 0.03 and s.pose.xyz[2] == pytest.approx(-0.004) for s in slots)
    for i, a in enumerate(slots):
        for b in slots[i + 1 :]:
            assert math.dist(a.pose.xyz[:2], b.pose.xyz[:2]) > a.radius + b.radius, (a.id, b.id)
    # The temporary-placement region holds no slot, so a place on the table never
    # lands on one.
    x0, x1, y0, y1 = table.placement_region
    for s in slots:
        x, y, _ = s.pose.xyz
        assert not (x0 - s.radius <= x <= x1 + s.radius and y0 - s.radius <= y <= y1 + s.radius)


def test_non_monotonic_objects_settle_on_their_slots_in_physics() -> None:
    scene = load_scene("non_monotonic/6_cylinders")
    world = SimWorld(scene)
    try:
        for oid, pose in world.object_poses().items():
            assert support_of(scene, pose) == support_of(scene, scene.object(oid).pose), oid
            assert max(abs(pose.rpy[0]), abs(pose.rpy[1])) < 0.01, oid
    finally:
        world.close()


def test_reasoner_binds_slot_actions_and_sees_the_non_monotonic_blockage() -> None:
    scene = load_scene("non_monotonic/6_cylinders")
    state = WorldState(scene=scene, q=list(PANDA.home))

    def run(*actions: tuple[str, str, str]) -> tuple[list[str], Failure | None]:
        reply = check(
            CheckRequest(state=state, actions=[Action(name=n, args=[a, s]) for n, a, s in actions])
        )
        return [str(g.action) for g in reply.geometry], reply.failure

    # At the start a blue object can be unstacked, but its goal slot is blocked by the
    # red one standing in front of it.
    bound, failure = run(("unstack", "object_0", "surface_3"), ("stack", "object_0", "surface_6"))
    assert bound == ["unstack(object_0, surface_3)"]
    assert failure is not None and failure.obstructors == ["object_3"]
    # A red object goes to its goal slot; there it blocks the blue pick behind it.
    bound, failure = run(
        ("unstack", "object_3", "surface_9"),
        ("stack", "object_3", "surface_0"),
        ("unstack", "object_0", "surface_3"),
    )
    assert bound == ["unstack(object_3, surface_9)", "stack(object_3, surface_0)"]
    assert failure is not None
    assert failure.reason == "obstructed" and failure.obstructors == ["object_3"]


def test_conversion_rejects_bad_files_naming_the_field() -> None:
    data = reference_6()
    data["object_2"] = {"pose": [0.0, 0.0, 0.001], "frame_id": "surface_7"}
    with pytest.raises(ValueError, match=r"object_2\.frame_id"):
        non_monotonic_scene("x", data, source="")
    data = reference_6()
    data["num_objects"] = 5
    with pytest.raises(ValueError, match="num_objects"):
        non_monotonic_scene("x", data, source="")
    data = reference_6()
    data["surface_4"] = {"pose": [0.6, -0.3], "frame_id": "table"}
    with pytest.raises(ValueError, match=r"surface_4\.pose"):
        non_monotonic_scene("x", data, source="")


def test_cli_converts_a_reference_folder(tmp_path: Path) -> None:
    ref = tmp_path / "non_monotonic"
    ref.mkdir()
    (ref / "6_cylinders.yaml").write_text(REFERENCE_6)
    out = tmp_path / "out"
    main(["convert-non-monotonic", str(ref), "--out", str(out)])
    assert load_scene(str(out / "6_cylinders.yaml")) == load_scene("non_monotonic/6_cylinders")


@pytest.mark.skipif(not REFERENCE_DIR.is_dir(), reason="reference instances not beside the repo")
def test_committed_scenes_match_the_reference_files(tmp_path: Path) -> None:
    assert convert_non_monotonic(REFERENCE_DIR / "non_monotonic", tmp_path) == 2
    for n in (6, 8):
        got = load_scene(str(tmp_path / f"{n}_cylinders.yaml"))
        assert got == load_scene(f"non_monotonic/{n}_cylinders")


def test_sort_clutter_scene_tables_docks_and_goal() -> None:
    scene = load_scene("sort_clutter/8_cylinders")
    assert scene.domain == "sort_clutter" and scene.robot.name == "husky_ur5"
    tables = {s.id: s for s in scene.surfaces}
    assert sorted(tables) == ["table_1", "table_2", "table_3"]
    for s in tables.values():
        assert s.top_z() == pytest.approx(0.195) and s.size[2] == pytest.approx(0.2)
    assert tables["table_1"].pose.xyz[:2] == (0.0, 2.0) and tables["table_1"].size[:2] == (1.2, 0.8)
    assert tables["table_3"].pose.xyz[:2] == (2.5, 0.0) and tables["table_3"].size[:2] == (0.8, 1.2)
    docks = {tid: s.dock for tid, s in tables.items()}
    assert docks["table_1"] is not None and docks["table_1"].xyz[:2] == (0.0, 0.9)
    assert docks["table_1"].rpy[2] == pytest.approx(math.pi / 2, abs=1e-6)
    assert docks["table_2"] is not None and docks["table_2"].rpy[2] == pytest.approx(
        -math.pi / 2, abs=1e-6
    )
    assert docks["table_3"] is not None and docks["table_3"].xyz[:2] == (1.55, 0.0)
    # Two cylinders of each colour, all in the clutter on table_3, each bound for its
    # colour's target: red and green on table_1, blue and yellow on table_2.
    assert len(scene.objects) == 8
    assert sorted(o.color for o in scene.objects) == sorted(["red", "green", "blue", "yellow"] * 2)
    for o in scene.objects:
        assert support_of(scene, o.pose) == "table_3", o.id
        target = scene.goal.on[o.id]
        assert target.startswith(f"{o.color}_target_")
        home = "table_1" if o.color in ("red", "green") else "table_2"
        assert target in {slot.id for slot in tables[home].slots}
    # red_0 is at (-0.2, -0.2) in the clutter table's frame; blue_target_1 at
    # (-0.07, 0.2) in table_2's.
    assert scene.object("red_0").pose.xyz[:2] == pytest.approx((2.3, -0.2))
    (blue_1,) = [sl for sl in tables["table_2"].slots if sl.id == "blue_target_1"]
    assert blue_1.pose.xyz[:2] == pytest.approx((-0.07, -1.8))
    poses = [o.pose.xyz[:2] for o in scene.objects]
    assert min(math.dist(a, b) for i, a in enumerate(poses) for b in poses[i + 1 :]) > 0.03


@pytest.mark.skipif(not REFERENCE_DIR.is_dir(), reason="reference instances not beside the repo")
def test_committed_sort_clutter_scene_matches_the_reference_file(tmp_path: Path) -> None:
    out = tmp_path / "8_cylinders.yaml"
    convert_sort_clutter(REFERENCE_DIR / "sort_clutter" / "final.yaml", out)
    assert load_scene(str(out)) == load_scene("sort_clutter/8_cylinders")


def test_the_committed_validation_set_is_what_generate_set_makes(tmp_path: Path) -> None:
    """scenarios/validation/ is drawn once from fixed seeds (docs/decisions/0023): made
    again, every file is the same, so no instance was edited after it was drawn."""
    out = tmp_path / "validation"
    assert generate_set([20, 25, 30, 35, 40, 45, 50], 5, 20261220, out) == 35
    committed = Path(__file__).resolve().parents[2] / "scenarios" / "validation"
    made = sorted(p.relative_to(out) for p in out.rglob("*.yaml"))
    assert made == sorted(p.relative_to(committed) for p in committed.rglob("*.yaml"))
    for rel in made:
        assert (out / rel).read_text() == (committed / rel).read_text(), rel


@pytest.mark.parametrize("n", [4, 12])
def test_generated_sort_clutter_scenes_are_what_their_seed_gives(n: int, tmp_path: Path) -> None:
    out = tmp_path / f"{n}.yaml"
    generate_sort_clutter(n, n, out)
    scene = load_scene(str(out))
    assert scene == load_scene(f"sort_clutter/{n}_cylinders")
    assert len(scene.objects) == n and scene.robot.name == "husky_ur5"
    spots = [o.pose.xyz[:2] for o in scene.objects]
    assert all(math.dist(a, b) >= 0.06 - 1e-9 for i, a in enumerate(spots) for b in spots[:i])
    x0, x1, y0, y1 = scene.perturbation.move.region or (0.0, 0.0, 0.0, 0.0)
    assert all(x0 <= x <= x1 and y0 <= y <= y1 for x, y in spots)  # in table_3's clutter
    for obj, target in scene.goal.on.items():
        colour = obj.split("_")[0]
        table = "table_1" if colour in ("red", "green") else "table_2"
        assert target in {s.id for s in scene.surface(table).slots}
    assert scene.perturbation.move_prob == 0.2 and scene.perturbation.base_dock_noise == 0.02
