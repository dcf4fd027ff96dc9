"""Build scenes from the paper's reference instances (or, for Clutter Table, anew).

Frames and sizes are those of the reference README (the authors' benchmark files).
Clutter Table: cylinders r 0.015 m, h 0.20 m standing on a 1.3 x 0.75 x 0.05 m table
centred at (0.3, 0, -0.03); the robot base at the origin; the target `object_0` at
(0.65, 0). Non-Monotonic: the same cylinders on slots of a 1.3 x 1.3 x 0.05 m table
centred at (0.3, 0.3, -0.03), the slots posed in the table's frame and the objects in
their slot's.
"""

from __future__ import annotations

import argparse
import random
from pathlib import Path

import yaml

from clients.reference_files import CYL_HEIGHT, CYL_RADIUS
from clients.reference_files import entry_of as _entry
from clients.reference_files import rounded as _r
from clients.reference_files import xyz_of as _xyz
from clients.sort_clutter_scenes import convert_sort_clutter, generate_sort_clutter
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

TABLE_TOP = -0.005
TABLE = Surface(
    id="table",
    pose=Pose(xyz=(0.3, 0.0, -0.03)),
    size=(1.3, 0.75, 0.05),
    # Where relocated cylinders may go: the table in front of the robot, clear of its
    # base. The clutter itself lies in x 0.40..0.90, y -0.30..0.30.
    placement_region=(0.25, 0.92, -0.35, 0.35),
)
SAMPLE_REGION = (0.40, 0.90, -0.30, 0.30)
MIN_SPACING = 0.05


def clutter_scene(name: str, centres: list[tuple[float, float]], source: str) -> Scene:
    z = TABLE_TOP + CYL_HEIGHT / 2 + 0.001
    objects = [
        MovableObject(
            id=f"object_{i}",
            geometry=Cylinder(radius=CYL_RADIUS, height=CYL_HEIGHT),
            pose=Pose(xyz=(x, y, z)),
            color="red" if i == 0 else "green",
        )
        for i, (x, y) in enumerate(centres)
    ]
    return Scene(
        name=name,
        source=source,
        domain="clutter",
        robot=RobotSpec(name="panda"),
        surfaces=[TABLE],
        objects=objects,
        goal=Goal(holding="object_0"),
        perturbation=PerturbationModel(move=MoveModel(kind="offset_from_initial")),
    )


def convert_reference(ref_dir: Path, out_dir: Path) -> int:
    """clutter_table/N/problem_K.yaml of the reference -> our scenes; returns the count."""
    count = 0
    for f in sorted(ref_dir.glob("*/problem_*.yaml")):
        data = yaml.safe_load(f.read_text())
        n = int(data["num_objects"])
        centres = [(float(data[f"object_{i}"][0]), float(data[f"object_{i}"][1])) for i in range(n)]
        rel = f.relative_to(ref_dir).with_suffix("")
        scene = clutter_scene(
            f"clutter_table/{rel.as_posix()}",
            centres,
            source=f"RH-TAMP authors' benchmark instance clutter_table/{rel.as_posix()}.yaml",
        )
        dump_scene(scene, out_dir / rel.with_suffix(".yaml"))
        count += 1
    return count


# ---------------------------------------------------------------- Non-Monotonic

NM_TABLE_POSE = Pose(xyz=(0.3, 0.3, -0.03))
NM_TABLE_SIZE = (1.3, 1.3, 0.05)
NM_SLOT_RADIUS = 0.03
# Temporary placements: where the original sampled them (world x, y), clipped to the
# table.
NM_PLACEMENT = (0.3, 0.7, -0.3, 0.7)
# Where a perturbed object goes (world x, y), as the original moved them.
NM_MOVE_REGION = (0.3, 0.6, 0.3, 0.6)


def _clip(
    region: tuple[float, float, float, float], pose: Pose, size: tuple[float, float, float]
) -> tuple[float, float, float, float]:
    """`region` (x0, x1, y0, y1) cut to the top of a box at `pose` of `size`."""
    (cx, cy, _), (sx, sy, _) = pose.xyz, size
    x0, x1, y0, y1 = region
    return (max(x0, cx - sx / 2), min(x1, cx + sx / 2), max(y0, cy - sy / 2), min(y1, cy + sy / 2))


def non_monotonic_scene(name: str, data: dict[str, object], source: str) -> Scene:
    """A Non-Monotonic reference file (parsed YAML) as a scene.

    With n objects and 2n slots: blue objects 0..n/2-1 start on slots n/2..n-1 and go
    to n..3n/2-1; red objects n/2..n-1 start on 3n/2..2n-1 and go to 0..n/2-1 (the
    README's rule, checked against the file).
    """
    n = int(str(data.get("num_objects")))
    m = int(str(data.get("num_surfaces")))
    if n < 2 or n % 2 or m != 2 * n:
        raise ValueError(f"num_objects/num_surfaces: expected an even n and 2n slots, got {n}/{m}")
    origin = NM_TABLE_POSE.xyz
    slots = []
    for i in range(m):
        pose = _xyz(_entry(data, f"surface_{i}", "table")["pose"], f"surface_{i}.pose", 6)
        if any(pose[3:]):
            raise ValueError(f"surface_{i}.pose: slots are level and unrotated, got {pose}")
        # Rounded to the file's precision, so the scene file reads as the source does.
        world = (_r(origin[0] + pose[0]), _r(origin[1] + pose[1]), _r(origin[2] + pose[2]))
        slots.append(Slot(id=f"surface_{i}", pose=Pose(xyz=world), radius=NM_SLOT_RADIUS))
    table = Surface(
        id="table",
        kind="table",
        pose=NM_TABLE_POSE,
        size=NM_TABLE_SIZE,
        slots=slots,
        placement_region=_clip(NM_PLACEMENT, NM_TABLE_POSE, NM_TABLE_SIZE),
    )
    top = table.top_z()
    half = n // 2
    objects, goal = [], {}
    for i in range(n):
        blue = i < half
        start = half + i if blue else 3 * half + (i - half)
        target = 2 * half + i if blue else i - half
        entry = _entry(data, f"object_{i}", f"surface_{start}")
        dx, dy, dz = _xyz(entry["pose"], f"object_{i}.pose", 3)
        if dz < 0:
            raise ValueError(f"object_{i}.pose: below its slot (z {dz})")
        sx, sy, _ = slots[start].pose.xyz
        # Standing on the table top with the file's clearance under it (the slot
        # discs are markers, not bodies), centre half a height up.
        z = _r(top + dz + CYL_HEIGHT / 2)
        objects.append(
            MovableObject(
                id=f"object_{i}",
                geometry=Cylinder(radius=CYL_RADIUS, height=CYL_HEIGHT),
                pose=Pose(xyz=(_r(sx + dx), _r(sy + dy), z)),
                color="blue" if blue else "red",
            )
        )
        goal[f"object_{i}"] = f"surface_{target}"
    return Scene(
        name=name,
        source=source,
        domain="non_monotonic",
        robot=RobotSpec(name="panda"),
        surfaces=[table],
        objects=objects,
        goal=Goal(on=goal),
        # Static by default; benchmarks pass the paper's p = 0.1 explicitly.
        perturbation=PerturbationModel(
            move_prob=0.0, move=MoveModel(kind="uniform_region", region=NM_MOVE_REGION)
        ),
    )


def convert_non_monotonic(ref_dir: Path, out_dir: Path) -> int:
    """non_monotonic/*_cylinders.yaml of the reference -> our scenes; returns the count."""
    count = 0
    for f in sorted(ref_dir.glob("*_cylinders.yaml")):
        data = yaml.safe_load(f.read_text())
        if not isinstance(data, dict):
            raise ValueError(f"{f}: not a mapping")
        scene = non_monotonic_scene(
            f"non_monotonic/{f.stem}",
            data,
            source=(
                f"RH-TAMP authors' benchmark instance non_monotonic/{f.name}; table and "
                "slot frames, sizes, goal and perturbation region from the reference README"
            ),
        )
        dump_scene(scene, out_dir / f.name)
        count += 1
    return count


# ---------------------------------------------------------------- new Clutter Table instances


def sample_clutter(n: int, seed: int) -> list[tuple[float, float]]:
    """n centres (target first at (0.65, 0)) by rejection sampling, as the reference did."""
    rng = random.Random(seed)
    centres = [(0.65, 0.0)]
    x0, x1, y0, y1 = SAMPLE_REGION
    tries = 0
    while len(centres) < n:
        tries += 1
        if tries > 200000:
            raise ValueError(f"n: cannot place {n} cylinders {MIN_SPACING} m apart")
        c = (rng.uniform(x0, x1), rng.uniform(y0, y1))
        if all((c[0] - a) ** 2 + (c[1] - b) ** 2 >= MIN_SPACING**2 for a, b in centres):
            centres.append(c)
    return centres


def generate_set(sizes: list[int], per_size: int, seed: int, out: Path) -> int:
    """Instances drawn as the paper's were, `per_size` of each size, named after `out`'s
    folder (`<out.name>/<n>/problem_<k>`); instance (n, k) is sampled with seed
    `seed + 100 n + k`, so the set is the same wherever it is made again."""
    count = 0
    for n in sizes:
        for k in range(per_size):
            s = seed + 100 * n + k
            name = f"{out.name}/{n}/problem_{k}"
            scene = clutter_scene(
                name, sample_clutter(n, s), source=f"sampled by rhtamp (n={n}, seed={s})"
            )
            dump_scene(scene, out / str(n) / f"problem_{k}.yaml")
            count += 1
    return count


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("convert", help="convert the reference Clutter Table instances")
    c.add_argument("reference", type=Path, help="…/rh-tamp-instances/clutter_table")
    c.add_argument("--out", type=Path, default=Path("scenarios/clutter_table"))
    nm = sub.add_parser("convert-non-monotonic", help="convert the Non-Monotonic instances")
    nm.add_argument("reference", type=Path, help="…/rh-tamp-instances/non_monotonic")
    nm.add_argument("--out", type=Path, default=Path("scenarios/non_monotonic"))
    sc = sub.add_parser("convert-sort-clutter", help="convert the Sort Clutter instance")
    sc.add_argument("reference", type=Path, help="…/rh-tamp-instances/sort_clutter/final.yaml")
    sc.add_argument("--out", type=Path, default=Path("scenarios/sort_clutter/8_cylinders.yaml"))
    gsc = sub.add_parser("generate-sort-clutter", help="sample a new Sort Clutter instance")
    gsc.add_argument("n", type=int, help="cylinders: 4, 8, 12 or 16")
    gsc.add_argument("--seed", type=int, default=0)
    gsc.add_argument("--out", type=Path, required=True)
    g = sub.add_parser("generate", help="sample a new Clutter Table instance")
    g.add_argument("n", type=int)
    g.add_argument("--seed", type=int, default=0)
    g.add_argument("--out", type=Path, required=True)
    gs = sub.add_parser(
        "generate-set", help="sample a named set of instances: OUT/<n>/problem_<k>.yaml"
    )
    gs.add_argument("--sizes", required=True, help="e.g. 20,25,30")
    gs.add_argument("--per-size", type=int, required=True)
    gs.add_argument("--seed", type=int, required=True, help="instance (n, k) uses seed+100n+k")
    gs.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    if args.cmd == "convert":
        print(f"converted {convert_reference(args.reference, args.out)} instances")
    elif args.cmd == "convert-non-monotonic":
        print(f"converted {convert_non_monotonic(args.reference, args.out)} instances")
    elif args.cmd == "convert-sort-clutter":
        convert_sort_clutter(args.reference, args.out)
        print(f"wrote {args.out}")
    elif args.cmd == "generate-sort-clutter":
        generate_sort_clutter(args.n, args.seed, args.out)
        print(f"wrote {args.out}")
    elif args.cmd == "generate-set":
        sizes = [int(v) for v in args.sizes.split(",") if v.strip()]
        print(f"wrote {generate_set(sizes, args.per_size, args.seed, args.out)} instances")
    else:
        scene = clutter_scene(
            f"clutter_table/generated/{args.n}_seed{args.seed}",
            sample_clutter(args.n, args.seed),
            source=f"sampled by rhtamp (n={args.n}, seed={args.seed})",
        )
        dump_scene(scene, args.out)
        print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
