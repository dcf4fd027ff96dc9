"""What a horizon check's event says the window will touch, read for drawing: the
objects its actions name, where its places put them, how its picks hold them. Event data
is read defensively (a missing or malformed entry is skipped), never trusted to be whole.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from typing import Any

from pydantic import ValidationError

from proto.scene import Pose, Scene
from services.view3d.drawing import Targets, tool_pose

_ARGS = re.compile(r"\(([^)]*)\)")


def window_objects(window: Sequence[str], scene: Scene) -> list[str]:
    """The scene's objects named in a horizon window's actions (`pick(o3, table)`)."""
    known = {o.id for o in scene.objects}
    found: list[str] = []
    for action in window:
        m = _ARGS.search(action)
        for arg in (m.group(1).split(",") if m else []):
            name = arg.strip()
            if name in known and name not in found:
                found.append(name)
    return found


def _pose(raw: Any) -> Pose | None:
    try:
        return Pose.model_validate(raw)
    except ValidationError:
        return None


def window_targets(data: Mapping[str, Any], scene: Scene) -> Targets:
    """The placements and grasps of a `horizon_check` event's data."""
    known = {o.id for o in scene.objects}
    placements: list[tuple[str, Pose]] = []
    for entry in data.get("placements") or []:
        if isinstance(entry, dict) and entry.get("object") in known:
            pose = _pose(entry.get("pose"))
            if pose is not None:
                placements.append((str(entry["object"]), pose))
    grasps = []
    for entry in data.get("grasps") or []:
        if isinstance(entry, dict) and entry.get("object") in known:
            at, grasp = _pose(entry.get("object_pose")), _pose(entry.get("grasp"))
            if at is not None and grasp is not None:
                grasps.append((str(entry["object"]), tool_pose(at, grasp)))
    return Targets(tuple(placements), tuple(grasps))
