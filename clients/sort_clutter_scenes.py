"""Sort Clutter scenes: the authors' 8-cylinder instance converted, and new instances of
4, 8 or 12 cylinders sampled in its style (the paper reports 4 and 12, whose files were
never published).

Three tables (README of the reference instances): the cylinders stand on table_3, each
colour's targets are slots on table_1 (red, green) or table_2 (blue, yellow). The scenes
hold the paper's changing environment: P = 0.2 after each action that one cylinder still
on the cluttered table moves to a random free spot of it, and the base docks off its pose
by 2 cm (std dev per axis; decision 0037).
"""

from __future__ import annotations

import math
import random
from pathlib import Path

import yaml

from clients.reference_files import CYL_HEIGHT, CYL_RADIUS, entry_of, rounded, xyz_of
from proto.scene import (
    Cylinder,
    Goal,
    MovableObject,
    MoveModel,
    PerturbationModel,
    Pose,
    RobotSpec,
    Scene,
    Slot,
    Surface,
)
from services.common.scenarios import dump_scene

SC_TABLE_SIZE_Z = 0.2
SC_TABLE_TOP = 0.195
# id, centre (x, y), size (x, y), dock (x, y, yaw) -- the README's table list. The
# file poses the clutter in `surface_1`, which the README calls table_3.
SC_TABLES = (
    ("table_1", (0.0, 2.0), (1.2, 0.8), (0.0, 0.9, math.pi / 2)),
    ("table_2", (0.0, -2.0), (1.2, 0.8), (0.0, -0.9, -math.pi / 2)),
    ("table_3", (2.5, 0.0), (0.8, 1.2), (1.55, 0.0, 0.0)),
)
SC_FRAMES = {"surface_1": "table_3", "table_1": "table_1", "table_2": "table_2"}
SC_COLOURS = ("red", "green", "blue", "yellow")
# Where the reference's cylinders stand on table_3 (offsets from its centre, x0, x1,
# y0, y1), a little wider: new instances are sampled there, and perturbed cylinders
# moved there.
SC_CLUTTER = (-0.25, 0.05, -0.3, 0.3)
SC_MIN_SPACING = 0.06  # m between cylinder centres: 3 cm between their sides
# Each colour's targets, 0.14 m apart along x about their table's centre as the
# reference's two (x -0.07 and 0.07), in the colour's row at these y offsets.
SC_TARGET_ROWS = {"red": ("table_1", -0.2), "green": ("table_1", -0.05),
                  "blue": ("table_2", 0.2), "yellow": ("table_2", 0.05)}
SC_CLUTTER_WORLD = (2.5 + SC_CLUTTER[0], 2.5 + SC_CLUTTER[1], SC_CLUTTER[2], SC_CLUTTER[3])
# The paper's changing environment (section 6.4.3): P = 0.2 after each action; the
# docking error's size is ours (the paper gives none; decision 0037).
SC_PERTURBATION = PerturbationModel(
    move_prob=0.2,
    move=MoveModel(kind="uniform_region", region=SC_CLUTTER_WORLD, from_region_only=True),
    base_dock_noise=0.02,
)


def sort_clutter_scene(name: str, data: dict[str, object], source: str) -> Scene:
    """The Sort Clutter reference file (parsed YAML) as a scene: each colour's
    cylinders, posed on the cluttered table, go to that colour's targets (slots on
    table_1 or table_2), object i of a colour to its target i."""
    tables = {tid: centre for tid, centre, _, _ in SC_TABLES}
    slots: dict[str, list[Slot]] = {tid: [] for tid in tables}
    objects: list[MovableObject] = []
    goal: dict[str, str] = {}
    for colour in SC_COLOURS:
        n_obj = int(str(data.get(f"{colour}_objects")))
        n_tgt = int(str(data.get(f"{colour}_targets")))
        if n_obj != n_tgt:
            raise ValueError(f"{colour}_targets: {n_tgt} targets for {n_obj} objects")
        for i in range(n_obj):
            for key in (f"{colour}_{i}", f"{colour}_target_{i}"):
                entry = entry_of(data, key, None)
                frame = SC_FRAMES.get(str(entry.get("frame_id")))
                if frame is None:
                    raise ValueError(f"{key}.frame_id: unknown frame {entry.get('frame_id')!r}")
                dx, dy, _ = xyz_of(entry["pose"], f"{key}.pose", 3)
                cx, cy = tables[frame]
                x, y = rounded(cx + dx), rounded(cy + dy)
                if key.endswith(f"target_{i}"):
                    slots[frame].append(Slot(id=key, pose=Pose(xyz=(x, y, SC_TABLE_TOP))))
                else:
                    objects.append(
                        MovableObject(
                            id=key,
                            geometry=Cylinder(radius=CYL_RADIUS, height=CYL_HEIGHT),
                            pose=Pose(xyz=(x, y, rounded(SC_TABLE_TOP + 0.001 + CYL_HEIGHT / 2))),
                            color=colour,
                        )
                    )
            goal[f"{colour}_{i}"] = f"{colour}_target_{i}"
    surfaces = [
        Surface(
            id=tid,
            kind="table",
            pose=Pose(xyz=(cx, cy, rounded(SC_TABLE_TOP - SC_TABLE_SIZE_Z / 2))),
            size=(sx, sy, SC_TABLE_SIZE_Z),
            slots=slots[tid],
            dock=Pose(xyz=(dx, dy, 0.0), rpy=(0.0, 0.0, rounded(yaw))),
        )
        for tid, (cx, cy), (sx, sy), (dx, dy, yaw) in SC_TABLES
    ]
    return Scene(
        name=name,
        source=source,
        domain="sort_clutter",
        robot=RobotSpec(name="husky_ur5", base=Pose()),
        surfaces=surfaces,
        objects=objects,
        goal=Goal(on=goal),
        perturbation=SC_PERTURBATION,
    )


def convert_sort_clutter(ref_file: Path, out_file: Path) -> None:
    data = yaml.safe_load(ref_file.read_text())
    if not isinstance(data, dict):
        raise ValueError(f"{ref_file}: not a mapping")
    n = sum(int(str(data.get(f"{c}_objects"))) for c in SC_COLOURS)
    scene = sort_clutter_scene(
        f"sort_clutter/{n}_cylinders",
        data,
        source=(
            f"RH-TAMP authors' benchmark instance sort_clutter/{ref_file.name}; tables, "
            "docks and frames from the reference README"
        ),
    )
    dump_scene(scene, out_file)


def sample_sort_clutter(n: int, seed: int) -> dict[str, object]:
    """A new instance in the reference file's format: n cylinders (n / 4 of each colour)
    at random spots of table_3's clutter, each colour's targets in its row."""
    if n < 4 or n % 4 or n > 16:
        raise ValueError(f"n: {n} is not 4, 8, 12 or 16 (the same number of each colour)")
    rng = random.Random(seed)
    x0, x1, y0, y1 = SC_CLUTTER
    spots: list[tuple[float, float]] = []
    while len(spots) < n:
        spot = (rounded(rng.uniform(x0, x1)), rounded(rng.uniform(y0, y1)))
        if all(math.dist(spot, s) >= SC_MIN_SPACING for s in spots):
            spots.append(spot)
    per = n // 4
    xs = [rounded(0.14 * (k - (per - 1) / 2)) for k in range(per)]
    data: dict[str, object] = {}
    for c, colour in enumerate(SC_COLOURS):
        table, y = SC_TARGET_ROWS[colour]
        data[f"{colour}_objects"] = per
        data[f"{colour}_targets"] = per
        for i in range(per):
            dx, dy = spots[c * per + i]
            data[f"{colour}_{i}"] = {"pose": [dx, dy, 0.102, 0, 0, 0], "frame_id": "surface_1"}
            data[f"{colour}_target_{i}"] = {"pose": [xs[i], y, 0.102, 0, 0, 0], "frame_id": table}
    return data


def generate_sort_clutter(n: int, seed: int, out_file: Path) -> None:
    scene = sort_clutter_scene(
        f"sort_clutter/{n}_cylinders", sample_sort_clutter(n, seed),
        source=(f"sampled by rhtamp in the style of the authors' 8-cylinder instance "
                f"(n={n}, seed={seed}); tables and docks from the reference README"),
    )
    dump_scene(scene, out_file)
