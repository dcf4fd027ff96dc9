"""One run's world drawn into a viser scene (a server's, for a replay, or one browser
client's, live): the floor, the tables, the objects in their colours, the robot on its
base, and the objects the horizon window will touch ringed. `apply(frame)` moves the
robot and the objects to a `WorldFrame`; nothing here reads the bus or the clock."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin

from proto.messages import WorldFrame
from proto.scene import TRAY_ID, Box, MovableObject, Pose, Scene
from services.geometry.mobile import placed_base
from services.geometry.transforms import pose_to_se3
from services.view3d.robot_mesh import joint_configuration, robot_urdf

if TYPE_CHECKING:
    import viser
    from viser.extras import ViserUrdf

Rgb = tuple[int, int, int]

# The scenes' colour names (scenarios/ and the paper's instances); anything else grey.
COLOURS: dict[str, Rgb] = {
    "red": (214, 55, 46),
    "green": (60, 170, 80),
    "blue": (45, 110, 210),
    "yellow": (235, 200, 40),
    "orange": (240, 140, 30),
    "purple": (140, 80, 190),
    "white": (235, 235, 235),
    "black": (40, 40, 40),
    "grey": (150, 150, 150),
    "gray": (150, 150, 150),
    "brown": (140, 95, 60),
    "cyan": (40, 190, 200),
    "pink": (235, 130, 180),
}
UNKNOWN_COLOUR: Rgb = (150, 150, 150)


def colour(name: str) -> Rgb:
    """The RGB of a colour name or of `#rrggbb`."""
    name = name.strip().lower()
    if len(name) == 7 and name.startswith("#"):
        try:
            return (int(name[1:3], 16), int(name[3:5], 16), int(name[5:7], 16))
        except ValueError:
            return UNKNOWN_COLOUR
    return COLOURS.get(name, UNKNOWN_COLOUR)


def wxyz_of(rotation: np.ndarray) -> np.ndarray:
    """w, x, y, z of a rotation matrix (viser's quaternion order)."""
    q = pin.Quaternion(rotation)
    return np.array([q.w, q.x, q.y, q.z])


def wxyz(pose: Pose) -> np.ndarray:
    """The pose's orientation as a w, x, y, z quaternion."""
    return wxyz_of(pose_to_se3(pose).rotation)


def tool_pose(object_pose: Pose, grasp: Pose) -> pin.SE3:
    """The hand's pose (world) that holds an object at `object_pose` by `grasp` (the
    object's pose in the tool frame): T_world_tool = T_world_object * T_tool_object^-1."""
    return pose_to_se3(object_pose) * pose_to_se3(grasp).inverse()


@dataclass(frozen=True)
class Targets:
    """What the window's bindings will do: objects placed at poses, hands at grasps."""

    placements: tuple[tuple[str, Pose], ...] = ()
    grasps: tuple[tuple[str, pin.SE3], ...] = ()


@dataclass(frozen=True)
class DrawOptions:
    table_colour: Rgb = (176, 140, 100)
    # The ring around an object the horizon window will touch: this much wider than
    # the object, drawn as a wireframe so the object stays visible inside it.
    window_colour: Rgb = (255, 120, 0)
    window_margin_m: float = 0.015
    # A placement to come is the object's ghost; a grasp to come, the hand's axes.
    ghost_opacity: float = 0.35
    grasp_axes_m: float = 0.08
    floor_size_m: float = 6.0
    # The first camera: in front of and above the robot's base, looking at its table.
    camera_from: tuple[float, float, float] = (1.9, -1.3, 1.3)
    camera_look: tuple[float, float, float] = (0.5, 0.0, 0.3)


DEFAULT_DRAW = DrawOptions()


def _object_node(object_id: str) -> str:
    return f"/objects/{object_id}"


class SceneDrawing:
    """A scene in one viser target; `apply` and `mark_window` update it in place."""

    def __init__(
        self,
        target: viser.ViserServer | viser.ClientHandle,
        scene: Scene,
        options: DrawOptions = DEFAULT_DRAW,
    ) -> None:
        from viser.extras import ViserUrdf

        self.scene, self.options = scene, options
        self._api = target.scene
        self._marked: dict[str, object] = {}
        self._targets: list[object] = []
        self._shown_targets: Targets = Targets()
        o = options
        self._api.add_grid("/floor", width=o.floor_size_m, height=o.floor_size_m)
        self._surfaces: dict[str, object] = {}
        for s in scene.surfaces:
            self._surfaces[s.id] = self._api.add_box(
                f"/surfaces/{s.id}",
                color=o.table_colour,
                dimensions=np.array(s.size),
                position=np.array(s.pose.xyz),
                wxyz=wxyz(s.pose),
            )
        self._objects = {
            obj.id: self._add_object(_object_node(obj.id), obj, obj.pose) for obj in scene.objects
        }
        base = scene.robot.base
        self._root = self._api.add_frame(
            "/robot", show_axes=False, position=np.array(base.xyz), wxyz=wxyz(base)
        )
        self._tray = next((s for s in scene.surfaces if s.id == TRAY_ID), None)
        self._urdf: ViserUrdf = ViserUrdf(
            target, robot_urdf(scene.robot.name), root_node_name="/robot"
        )
        self._actuated = tuple(self._urdf.get_actuated_joint_names())
        self.look_at = np.array(base.xyz) + np.array(options.camera_look)
        self.camera = np.array(base.xyz) + np.array(options.camera_from)

    def _add_object(self, name: str, obj: MovableObject, pose: Pose, **style: Any) -> object:
        """`obj`'s shape in its colour at `pose` (with viser's `style` options)."""
        g, rgb = obj.geometry, colour(obj.color)
        at, turn = np.array(pose.xyz), wxyz(pose)
        if isinstance(g, Box):
            return self._api.add_box(
                name, color=rgb, dimensions=np.array(g.size), position=at, wxyz=turn, **style
            )
        return self._api.add_cylinder(
            name, radius=g.radius, height=g.height, color=rgb, position=at, wxyz=turn, **style
        )

    def apply(self, frame: WorldFrame) -> None:
        """Robot and objects where `frame` has them; objects it omits stay put."""
        if frame.base is not None:
            # A mobile base: the robot and its tray where the base stands.
            self._root.position = np.array(frame.base.xyz)
            self._root.wxyz = wxyz(frame.base)
            if self._tray is not None:
                moved = placed_base(self.scene, frame.base).surface(TRAY_ID)
                tray = self._surfaces[TRAY_ID]
                tray.position = np.array(moved.pose.xyz)  # type: ignore[attr-defined]
                tray.wxyz = wxyz(moved.pose)  # type: ignore[attr-defined]
        self._urdf.update_cfg(
            joint_configuration(self.scene.robot.name, self._actuated, frame.q, frame.fingers)
        )
        for object_id, pose in frame.objects.items():
            handle = self._objects.get(object_id)
            if handle is None:
                continue  # not an object of this scene: drawn nowhere
            handle.position = np.array(pose.xyz)  # type: ignore[attr-defined]
            handle.wxyz = wxyz(pose)  # type: ignore[attr-defined]
            ring = self._marked.get(object_id)
            if ring is not None:
                ring.position = np.array(pose.xyz)  # type: ignore[attr-defined]

    def mark_window(self, object_ids: Iterable[str]) -> None:
        """Ring exactly the objects of `object_ids` (the horizon window's)."""
        wanted = [i for i in dict.fromkeys(object_ids) if i in self._objects]
        for object_id in list(self._marked):
            if object_id not in wanted:
                self._marked.pop(object_id).remove()  # type: ignore[attr-defined]
        for object_id in wanted:
            if object_id in self._marked:
                continue
            handle = self._objects[object_id]
            obj = self.scene.object(object_id)
            g, m = obj.geometry, self.options.window_margin_m
            if isinstance(g, Box):
                radius, height = max(g.size[0], g.size[1]) / 2.0 + m, g.size[2] + m
            else:
                radius, height = g.radius + m, g.height + m
            self._marked[object_id] = self._api.add_cylinder(
                f"/window/{object_id}", radius=radius, height=height,
                color=self.options.window_colour, wireframe=True,
                position=handle.position,  # type: ignore[attr-defined]
            )

    def mark_targets(self, targets: Targets) -> None:
        """Draw exactly `targets`: a ghost of each object where a place will put it, the
        hand's axes where a pick will hold it."""
        if targets is self._shown_targets:  # the same event's (SE3s do not compare)
            return
        for handle in self._targets:
            handle.remove()  # type: ignore[attr-defined]
        self._targets, self._shown_targets = [], targets
        o = self.options
        for i, (object_id, pose) in enumerate(targets.placements):
            if object_id in self._objects:
                ghost = self._add_object(
                    f"/next/place_{i}_{object_id}", self.scene.object(object_id), pose,
                    opacity=o.ghost_opacity, cast_shadow=False,
                )
                self._targets.append(ghost)
        for i, (object_id, tool) in enumerate(targets.grasps):
            self._targets.append(
                self._api.add_frame(
                    f"/next/grasp_{i}_{object_id}", axes_length=o.grasp_axes_m,
                    axes_radius=o.grasp_axes_m / 12.0, position=tool.translation,
                    wxyz=wxyz_of(tool.rotation),
                )
            )
