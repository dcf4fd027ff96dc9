"""Robot description files generated from the facts in `services.common.robots`.

The example-robot-data wheel ships the UR5 without a hand, so the gripper a
`ParallelGripper` describes is written here as URDF links and joints (boxes and a
cylinder, real collision geometry) and appended to the arm's URDF text, which is
otherwise kept byte for byte. Mesh URIs (`package://...`) are resolved to absolute
paths, so Pinocchio/coal and PyBullet load the very same file; the SRDF gets the
gripper's never-colliding pairs appended the same way.

Files are written once per process into a folder under the system temp dir named
after their content, through a rename, so concurrent processes never see a stale or
half-written file.
"""

from __future__ import annotations

import functools
import hashlib
import os
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from services.common.robots import ParallelGripper, RobotFacts, Vec3, robots_share_dir

PACKAGE_PREFIX = "package://"
_ROBOT_END = "</robot>"


def resolve_packages(text: str) -> str:
    """`text` with every package:// URI made an absolute path into the wheel's share dir."""
    return text.replace(PACKAGE_PREFIX, f"{robots_share_dir()}{os.sep}")


def cached_file(stem: str, suffix: str, text: str) -> Path:
    """`text` written to `<tmp>/rhtamp-robots-<stem>-<digest>/<stem><suffix>`."""
    digest = hashlib.sha256(text.encode()).hexdigest()[:16]
    folder = Path(tempfile.gettempdir()) / f"rhtamp-robots-{stem}-{digest}"
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{stem}{suffix}"
    if not path.is_file() or path.read_text() != text:
        fd, tmp = tempfile.mkstemp(dir=folder, suffix=f"{suffix}.tmp")
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    return path


# ---------------------------------------------------------------------- gripper


@dataclass(frozen=True)
class GripperLinks:
    """The names of the links a gripper adds (the tool frame's is the facts' own, as
    are the finger joints', so every world looks them up by the same names)."""

    coupling: str
    housing: str
    left_finger: str
    right_finger: str
    tool: str

    @property
    def bodies(self) -> tuple[str, ...]:
        return (self.coupling, self.housing, self.left_finger, self.right_finger)


def gripper_links(facts: RobotFacts) -> GripperLinks:
    g = _gripper(facts)
    p = g.link_prefix
    return GripperLinks(
        coupling=f"{p}_coupling",
        housing=f"{p}_housing",
        left_finger=f"{p}_left_finger",
        right_finger=f"{p}_right_finger",
        tool=facts.tool_frame,
    )


def _gripper(facts: RobotFacts) -> ParallelGripper:
    if facts.gripper is None:
        raise ValueError(f"robot {facts.name}: has no modelled gripper")
    if len(facts.finger_joints) != 2:
        raise ValueError(f"robot {facts.name}: a parallel gripper has two finger joints")
    return facts.gripper


def _fmt(values: Iterable[float]) -> str:
    return " ".join(f"{v:.12g}" for v in values)


def _origin(parent: ET.Element, xyz: Sequence[float], rpy: Sequence[float] = (0, 0, 0)) -> None:
    ET.SubElement(parent, "origin", xyz=_fmt(xyz), rpy=_fmt(rpy))


def _box_inertia(mass: float, size: Vec3) -> Vec3:
    x, y, z = size
    return (mass * (y * y + z * z) / 12.0, mass * (x * x + z * z) / 12.0,
            mass * (x * x + y * y) / 12.0)


def _cylinder_inertia(mass: float, radius: float, length: float) -> Vec3:
    side = mass * (3.0 * radius * radius + length * length) / 12.0
    return (side, side, mass * radius * radius / 2.0)


@dataclass(frozen=True)
class _Shape:
    xyz: Vec3
    box: Vec3 | None = None
    cylinder: tuple[float, float] | None = None  # radius, length (along z)

    def geometry(self, parent: ET.Element) -> None:
        geometry = ET.SubElement(parent, "geometry")
        if self.box is not None:
            ET.SubElement(geometry, "box", size=_fmt(self.box))
        elif self.cylinder is not None:
            ET.SubElement(geometry, "cylinder", radius=f"{self.cylinder[0]:.12g}",
                          length=f"{self.cylinder[1]:.12g}")


def _link(
    name: str, mass: float, com: Vec3, inertia: Vec3, shapes: Sequence[_Shape] = ()
) -> ET.Element:
    link = ET.Element("link", name=name)
    for shape in shapes:
        # Visuals repeat the collision shapes: there is nothing finer to show.
        for tag in ("visual", "collision"):
            element = ET.SubElement(link, tag)
            _origin(element, shape.xyz)
            shape.geometry(element)
    inertial = ET.SubElement(link, "inertial")
    _origin(inertial, com)
    ET.SubElement(inertial, "mass", value=f"{mass:.12g}")
    ixx, iyy, izz = inertia
    ET.SubElement(inertial, "inertia", ixx=f"{ixx:.12g}", ixy="0", ixz="0", iyy=f"{iyy:.12g}",
                  iyz="0", izz=f"{izz:.12g}")
    return link


def _joint(
    name: str, kind: str, parent: str, child: str, xyz: Vec3, rpy: Vec3 = (0.0, 0.0, 0.0)
) -> ET.Element:
    joint = ET.Element("joint", name=name, type=kind)
    ET.SubElement(joint, "parent", link=parent)
    ET.SubElement(joint, "child", link=child)
    _origin(joint, xyz, rpy)
    return joint


def _finger_link(name: str, g: ParallelGripper) -> ET.Element:
    # The link frame is on the tool axis at the pads' height with the finger's joint
    # value 0; its +y points from the centre plane towards this finger. The pad's inner
    # face lies at y = joint value; the finger body backs the pad and reaches up to the
    # housing's underside (the real hand's linkage, lumped).
    pad_x, pad_t, pad_len = g.pad_size
    tip = pad_len / 2.0
    top = g.housing_size[2] - g.pad_centre  # the housing's underside, < 0
    body_len = tip - top
    body_y = pad_t + g.finger_thickness / 2.0
    shapes = [
        _Shape(xyz=(0.0, pad_t / 2.0, 0.0), box=(pad_x, pad_t, pad_len)),
        _Shape(xyz=(0.0, body_y, (tip + top) / 2.0),
               box=(g.finger_width, g.finger_thickness, body_len)),
    ]
    # The inertia of the finger's bounding box about its centre: a light part whose
    # exact distribution does not matter to a position-controlled slide.
    extent = (max(pad_x, g.finger_width), pad_t + g.finger_thickness, body_len)
    com = (0.0, extent[1] / 2.0, (tip + top) / 2.0)
    return _link(name, g.finger_mass, com, _box_inertia(g.finger_mass, extent), shapes)


def gripper_elements(facts: RobotFacts, mount: str) -> list[ET.Element]:
    """The gripper's links and joints, fixed to link `mount` (z out of the flange)."""
    g = _gripper(facts)
    names = gripper_links(facts)
    left_joint, right_joint = facts.finger_joints
    c_len = g.coupling_length
    hx, hy, hz = g.housing_size
    elements = [
        _joint(f"{names.coupling}_joint", "fixed", mount, names.coupling, (0.0, 0.0, 0.0)),
        _link(
            names.coupling, g.coupling_mass, (0.0, 0.0, c_len / 2.0),
            _cylinder_inertia(g.coupling_mass, g.coupling_radius, c_len),
            [_Shape(xyz=(0.0, 0.0, c_len / 2.0), cylinder=(g.coupling_radius, c_len))],
        ),
        # The housing's frame is the hand's base face (the coupling's far side).
        _joint(f"{names.housing}_joint", "fixed", names.coupling, names.housing,
               (0.0, 0.0, c_len)),
        _link(
            names.housing, g.housing_mass, (0.0, 0.0, hz / 2.0),
            _box_inertia(g.housing_mass, (hx, hy, hz)),
            [_Shape(xyz=(0.0, 0.0, hz / 2.0), box=(hx, hy, hz))],
        ),
        _joint(f"{names.tool}_joint", "fixed", names.housing, names.tool,
               (0.0, 0.0, g.pad_centre)),
        _link(names.tool, 0.0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
    ]
    # Both fingers are the same part, the right one turned half a turn about the tool
    # axis, so each closes towards the centre plane with a decreasing joint value.
    for joint_name, link_name, yaw in (
        (left_joint, names.left_finger, 0.0),
        (right_joint, names.right_finger, 3.141592653589793),
    ):
        joint = _joint(joint_name, "prismatic", names.housing, link_name,
                       (0.0, 0.0, g.pad_centre), (0.0, 0.0, yaw))
        ET.SubElement(joint, "axis", xyz="0 1 0")
        ET.SubElement(joint, "limit", lower="0", upper=f"{g.stroke:.12g}",
                      effort=f"{g.max_force:.12g}", velocity=f"{g.max_speed:.12g}")
        if joint_name == right_joint:
            # One motor drives both fingers. Pinocchio (by default) and PyBullet read
            # the joint as independent; the worlds set both fingers alike.
            ET.SubElement(joint, "mimic", joint=left_joint)
        elements += [joint, _finger_link(link_name, g)]
    return elements


def _rigid_group(urdf: ET.Element, link: str) -> tuple[str, list[str]]:
    """The first link at or above `link` whose parent joint moves, and every link fixed
    to that one (itself included): what moves as one body with `link`."""
    joints = urdf.findall("joint")
    parent_of: dict[str, tuple[str, str]] = {}
    for j in joints:
        up, down = j.find("parent"), j.find("child")
        if up is not None and down is not None:
            parent_of[down.attrib["link"]] = (up.attrib["link"], j.attrib["type"])
    body = link
    while body in parent_of and parent_of[body][1] == "fixed":
        body = parent_of[body][0]
    group = [body]
    grew = True
    while grew:
        grew = False
        for child, (parent, kind) in parent_of.items():
            if kind == "fixed" and parent in group and child not in group:
                group.append(child)
                grew = True
    return body, group


def _indented(elements: Sequence[ET.Element]) -> str:
    lines = []
    for e in elements:
        ET.indent(e, space="  ", level=1)
        lines.append("  " + ET.tostring(e, encoding="unicode").rstrip())
    return "\n".join(lines) + "\n"


def _append_before_end(text: str, addition: str, what: str) -> str:
    end = text.rfind(_ROBOT_END)
    if end < 0 or text.count(_ROBOT_END) != 1:
        raise ValueError(f"{what}: expected exactly one {_ROBOT_END}")
    return text[:end] + addition + text[end:]


def combined_urdf_text(facts: RobotFacts) -> str:
    """The arm's URDF (from the wheel) with the gripper appended, meshes resolved."""
    g = _gripper(facts)
    arm_path = robots_share_dir() / facts.urdf
    arm_text = arm_path.read_text()
    arm = ET.fromstring(arm_text)
    if arm.find(f"link[@name='{g.mount_link}']") is None:
        raise ValueError(f"robot {facts.name}: mount link {g.mount_link!r} is not in {arm_path}")
    comment = (
        f"  <!-- Gripper added by rhtamp from services/common/robots.py: tool frame "
        f"{facts.tool_frame} is {g.tcp_offset:.3f} m out of {g.mount_link}. -->\n"
    )
    addition = comment + _indented(gripper_elements(facts, g.mount_link))
    return resolve_packages(_append_before_end(arm_text, addition, str(arm_path)))


def combined_srdf_text(facts: RobotFacts) -> str:
    """The arm's SRDF with the pairs the gripper's own parts cannot collide in: each
    finger against the hand it slides on, the other finger and the wrist body it is
    mounted on (the hand's fixed parts share the wrist's joint, so Pinocchio never
    pairs them with it)."""
    g = _gripper(facts)
    names = gripper_links(facts)
    arm = ET.fromstring((robots_share_dir() / facts.urdf).read_text())
    _body, wrist = _rigid_group(arm, g.mount_link)
    pairs: list[tuple[str, str, str]] = []
    fingers = (names.left_finger, names.right_finger)
    for finger in fingers:
        pairs.append((finger, names.housing, "Adjacent"))
        for other in (names.coupling, *wrist):
            pairs.append((finger, other, "Never"))
    # Closed on nothing, the pads meet by design.
    pairs.append((*fingers, "Default"))
    elements = [
        ET.Element("disable_collisions", link1=a, link2=b, reason=reason)
        for a, b, reason in pairs
    ]
    srdf_path = robots_share_dir() / facts.srdf
    return _append_before_end(srdf_path.read_text(), _indented(elements), str(srdf_path))


@functools.cache
def combined_urdf(facts: RobotFacts) -> Path:
    """The combined URDF's path (written at the first call of this process)."""
    return cached_file(facts.name, ".urdf", combined_urdf_text(facts))


@functools.cache
def combined_srdf(facts: RobotFacts) -> Path:
    return cached_file(facts.name, ".srdf", combined_srdf_text(facts))


def urdf_path(facts: RobotFacts) -> Path:
    """The URDF every world loads: the wheel's own file, or the generated arm +
    gripper file (absolute mesh paths) for a robot with a modelled gripper."""
    if facts.gripper is None:
        return robots_share_dir() / facts.urdf
    return combined_urdf(facts)


def srdf_path(facts: RobotFacts) -> Path:
    if facts.gripper is None:
        return robots_share_dir() / facts.srdf
    return combined_srdf(facts)


@functools.cache
def resolved_urdf(facts: RobotFacts) -> Path:
    """A URDF of `facts` with absolute mesh paths (what PyBullet needs): the combined
    file itself for a robot with a modelled gripper, else a patched copy of the wheel's."""
    if facts.gripper is not None:
        return combined_urdf(facts)
    return cached_file(facts.name, ".urdf", resolve_packages(urdf_path(facts).read_text()))
