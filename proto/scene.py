"""The scene schema: what a scenario file holds and what every request carries.

Frames: every pose is in the world frame, metres and radians, z up. A pose is a
position and roll-pitch-yaw (fixed axes, applied x then y then z), because people
write scenario files by hand and yaw is what they think in.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, StrictFloat, model_validator

# Limits of what one scene may hold: a scene arrives from anyone who can reach the API,
# and the simulator builds every body of it. The paper's largest table has 40 objects.
MAX_OBJECTS = 200
MAX_SURFACES = 50
MAX_SLOTS = 100  # per surface
MAX_COORD = 1000.0  # metres or radians: far beyond any workcell, finite for physics
ID_PATTERN = r"^[A-Za-z][A-Za-z0-9_\-]{0,63}$"  # a PDDL object name and a key chunk
# The surface a mobile manipulator's tray is: added to the scene by the services (it is
# the robot's hardware), never written in a scene file.
TRAY_ID = "tray"

Coord = Annotated[StrictFloat, Field(ge=-MAX_COORD, le=MAX_COORD)]
Vec3 = tuple[Coord, Coord, Coord]
Id = Annotated[str, Field(pattern=ID_PATTERN)]
Extent = Annotated[StrictFloat, Field(gt=0, le=100.0)]


class _Strict(BaseModel):
    # Numbers must be numbers (no "1" for 1.0) and finite: see proto.messages.Message.
    model_config = ConfigDict(extra="forbid", frozen=False, allow_inf_nan=False)


class Pose(_Strict):
    xyz: Vec3 = (0.0, 0.0, 0.0)
    rpy: Vec3 = (0.0, 0.0, 0.0)


class Box(_Strict):
    shape: Literal["box"] = "box"
    size: Annotated[Vec3, Field(description="full extents x, y, z")]

    @model_validator(mode="after")
    def _positive(self) -> Box:
        if min(self.size) <= 0:
            raise ValueError("size: every extent must be > 0")
        return self


class Cylinder(_Strict):
    shape: Literal["cylinder"] = "cylinder"
    radius: Extent
    height: Extent


Shape = Annotated[Box | Cylinder, Field(discriminator="shape")]


class Slot(_Strict):
    """A named place on a surface (a goal or start location), a thin disc."""

    id: Id
    pose: Pose
    radius: Extent = 0.03


class Surface(_Strict):
    """A support: a table (a box whose top face holds objects) or a tray."""

    id: Id
    kind: Literal["table", "tray"] = "table"
    pose: Pose
    size: Vec3
    slots: Annotated[list[Slot], Field(max_length=MAX_SLOTS)] = []
    placement_region: (
        Annotated[tuple[Coord, Coord, Coord, Coord], Field(description="x0, x1, y0, y1 (world)")]
        | None
    ) = None
    dock: Pose | None = Field(
        default=None, description="where a mobile base stands to work at this surface"
    )

    def top_z(self) -> float:
        return self.pose.xyz[2] + self.size[2] / 2.0


class MovableObject(_Strict):
    id: Id
    geometry: Shape
    pose: Pose
    color: Annotated[str, Field(max_length=32)] = "green"
    mass: Annotated[StrictFloat, Field(gt=0, le=1000.0)] = 0.05


class RobotSpec(_Strict):
    name: Literal["panda", "ur5", "husky_ur5"] = "panda"
    # For a mobile manipulator, the base frame's pose on the floor; its tray and
    # footprint are the robot's hardware (services.common.robots), not the scene's.
    base: Pose = Pose()


class Goal(_Strict):
    """Accepted states: the object held (Clutter Table) and/or objects on supports."""

    holding: Id | None = None
    on: Annotated[
        dict[Id, Id], Field(max_length=MAX_OBJECTS, description="object id -> surface or slot id")
    ] = Field(default_factory=dict)

    @model_validator(mode="after")
    def _non_empty(self) -> Goal:
        if self.holding is None and not self.on:
            raise ValueError("goal: give 'holding' or 'on'")
        return self


class MoveModel(_Strict):
    """Where a perturbed object goes: an offset from its initial pose, or a region."""

    kind: Literal["offset_from_initial", "uniform_region"] = "offset_from_initial"
    offset: tuple[Coord, Coord] = (0.02, 0.02)
    region: tuple[Coord, Coord, Coord, Coord] | None = Field(
        default=None, description="x0, x1, y0, y1 (world)"
    )
    from_region_only: bool = Field(
        default=False, description="uniform_region: move only objects standing in the region"
    )


class PerturbationModel(_Strict):
    move_prob: Annotated[StrictFloat, Field(ge=0, le=1)] = 0.0
    move: MoveModel = MoveModel()
    grasp_fail_prob: Annotated[StrictFloat, Field(ge=0, le=1)] = 0.0
    perception_noise: Annotated[
        StrictFloat, Field(ge=0, le=0.05, description="std dev, metres")
    ] = 0.0
    base_dock_noise: Annotated[
        StrictFloat, Field(ge=0, le=0.5, description="std dev, metres")
    ] = 0.0


class Scene(_Strict):
    """A whole problem: the world, the robot, the goal and how the world changes."""

    schema_version: Literal["rhtamp.v1"] = "rhtamp.v1"
    name: Annotated[str, Field(min_length=1, max_length=200)]
    source: Annotated[str, Field(max_length=2000)] = ""
    domain: Literal["clutter", "non_monotonic", "sort_clutter"] = "clutter"
    robot: RobotSpec = RobotSpec()
    surfaces: Annotated[list[Surface], Field(max_length=MAX_SURFACES)]
    objects: Annotated[list[MovableObject], Field(max_length=MAX_OBJECTS)]
    goal: Goal
    perturbation: PerturbationModel = PerturbationModel()

    @model_validator(mode="after")
    def _consistent(self) -> Scene:
        ids = [s.id for s in self.surfaces] + [o.id for o in self.objects]
        ids += [slot.id for s in self.surfaces for slot in s.slots]
        dup = {i for i in ids if ids.count(i) > 1}
        if dup:
            raise ValueError(f"ids must be unique; repeated: {sorted(dup)}")
        trays = [s for s in self.surfaces if s.kind == "tray" or s.id == TRAY_ID]
        if trays and (len(trays) > 1 or trays[0].id != TRAY_ID or trays[0].kind != "tray"):
            raise ValueError(f"surfaces: a tray is the one surface of kind 'tray' and id "
                             f"{TRAY_ID!r} (the services place it on a mobile robot)")
        if not self.surfaces:
            raise ValueError("surfaces: at least one is needed")
        known = set(ids)
        if self.goal.holding is not None and self.goal.holding not in {o.id for o in self.objects}:
            raise ValueError(f"goal.holding: unknown object {self.goal.holding!r}")
        for obj, where in self.goal.on.items():
            if obj not in known or where not in known:
                raise ValueError(f"goal.on: unknown id in {obj!r} -> {where!r}")
        return self

    def object(self, object_id: str) -> MovableObject:
        for o in self.objects:
            if o.id == object_id:
                return o
        raise KeyError(object_id)

    def surface(self, surface_id: str) -> Surface:
        for s in self.surfaces:
            if s.id == surface_id:
                return s
        raise KeyError(surface_id)
