"""A parallel gripper written as URDF links and joints (boxes and a cylinder, real
collision geometry) from the `ParallelGripper` facts in `services.common.robots`, and
the SRDF pairs its own parts never collide in."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

from services.common import urdf_xml as ux
from services.common.robots import ParallelGripper, RobotFacts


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
    g = gripper_of(facts)
    p = g.link_prefix
    return GripperLinks(
        coupling=f"{p}_coupling",
        housing=f"{p}_housing",
        left_finger=f"{p}_left_finger",
        right_finger=f"{p}_right_finger",
        tool=facts.tool_frame,
    )


def gripper_of(facts: RobotFacts) -> ParallelGripper:
    if facts.gripper is None:
        raise ValueError(f"robot {facts.name}: has no modelled gripper")
    if len(facts.finger_joints) != 2:
        raise ValueError(f"robot {facts.name}: a parallel gripper has two finger joints")
    return facts.gripper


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
        ux.Shape(xyz=(0.0, pad_t / 2.0, 0.0), box=(pad_x, pad_t, pad_len)),
        ux.Shape(xyz=(0.0, body_y, (tip + top) / 2.0),
               box=(g.finger_width, g.finger_thickness, body_len)),
    ]
    # The inertia of the finger's bounding box about its centre: a light part whose
    # exact distribution does not matter to a position-controlled slide.
    extent = (max(pad_x, g.finger_width), pad_t + g.finger_thickness, body_len)
    com = (0.0, extent[1] / 2.0, (tip + top) / 2.0)
    return ux.link(name, g.finger_mass, com, ux.box_inertia(g.finger_mass, extent), shapes)


def gripper_elements(facts: RobotFacts, mount: str) -> list[ET.Element]:
    """The gripper's links and joints, fixed to link `mount` (z out of the flange)."""
    g = gripper_of(facts)
    names = gripper_links(facts)
    left_joint, right_joint = facts.finger_joints
    c_len = g.coupling_length
    hx, hy, hz = g.housing_size
    elements = [
        ux.joint(f"{names.coupling}_joint", "fixed", mount, names.coupling, (0.0, 0.0, 0.0)),
        ux.link(
            names.coupling, g.coupling_mass, (0.0, 0.0, c_len / 2.0),
            ux.cylinder_inertia(g.coupling_mass, g.coupling_radius, c_len),
            [ux.Shape(xyz=(0.0, 0.0, c_len / 2.0), cylinder=(g.coupling_radius, c_len))],
        ),
        # The housing's frame is the hand's base face (the coupling's far side).
        ux.joint(f"{names.housing}_joint", "fixed", names.coupling, names.housing,
               (0.0, 0.0, c_len)),
        ux.link(
            names.housing, g.housing_mass, (0.0, 0.0, hz / 2.0),
            ux.box_inertia(g.housing_mass, (hx, hy, hz)),
            [ux.Shape(xyz=(0.0, 0.0, hz / 2.0), box=(hx, hy, hz))],
        ),
        ux.joint(f"{names.tool}_joint", "fixed", names.housing, names.tool,
               (0.0, 0.0, g.pad_centre)),
        ux.link(names.tool, 0.0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
    ]
    # Both fingers are the same part, the right one turned half a turn about the tool
    # axis, so each closes towards the centre plane with a decreasing joint value.
    for joint_name, link_name, yaw in (
        (left_joint, names.left_finger, 0.0),
        (right_joint, names.right_finger, 3.141592653589793),
    ):
        joint = ux.joint(joint_name, "prismatic", names.housing, link_name,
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


def gripper_srdf_pairs(facts: RobotFacts, arm: ET.Element) -> list[ET.Element]:
    """The pairs the gripper's own parts cannot collide in, for the arm URDF `arm`:
    each finger against the hand it slides on, the other finger and the wrist body it
    is mounted on (the hand's fixed parts share the wrist's joint, so Pinocchio never
    pairs them with it)."""
    g = gripper_of(facts)
    names = gripper_links(facts)
    _body, wrist = ux.rigid_group(arm, g.mount_link)
    pairs: list[tuple[str, str, str]] = []
    fingers = (names.left_finger, names.right_finger)
    for finger in fingers:
        pairs.append((finger, names.housing, "Adjacent"))
        for other in (names.coupling, *wrist):
            pairs.append((finger, other, "Never"))
    # Closed on nothing, the pads meet by design.
    pairs.append((*fingers, "Default"))
    return [
        ET.Element("disable_collisions", link1=a, link2=b, reason=reason)
        for a, b, reason in pairs
    ]
