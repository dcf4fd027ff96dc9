"""An arm on a wheeled base as one URDF: the base's file (pybullet_data's Husky) with
its links renamed, its wheels fixed and every body part colliding as its mesh's box,
and the arm + gripper file fixed to it. The tray is a surface of the scene that moves
with the base (services.geometry.mobile), not a link.

The wheels are fixed joints because the base is planned and driven as one rigid body in
the plane (its pose is the scene's `robot.base`), so the model has the arm's and the
fingers' joints only (docs/decisions/0035-husky-ur5.md).
"""

from __future__ import annotations

import struct
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from services.common import urdf_xml as ux
from services.common.robots import MobileBase, RobotFacts, Vec3, pybullet_data_dir

ARM_MOUNT_JOINT = "arm_mount_joint"
# Links of the base's file that carry no body (sensor frames).
_DROPPED_LINKS = frozenset({"imu_link"})
_GREY = "0.3 0.3 0.3 1"


def _base_of(facts: RobotFacts) -> MobileBase:
    if facts.mobile is None:
        raise ValueError(f"robot {facts.name}: has no mobile base")
    return facts.mobile


def mesh_bounds(path: Path) -> tuple[Vec3, Vec3]:
    """The axis-aligned bounds (min, max) of a binary STL mesh's vertices."""
    data = path.read_bytes()
    if len(data) < 84:
        raise ValueError(f"{path}: not a binary STL file")
    (count,) = struct.unpack("<I", data[80:84])
    facet = np.dtype([("normal", "<f4", (3,)), ("corners", "<f4", (9,)), ("attr", "<u2")])
    if len(data) < 84 + count * facet.itemsize:
        raise ValueError(f"{path}: a binary STL file shorter than its {count} facets")
    corners = np.frombuffer(data, dtype=facet, count=count, offset=84)["corners"].reshape(-1, 3)
    lo, hi = corners.min(axis=0).astype(float), corners.max(axis=0).astype(float)
    return (lo[0], lo[1], lo[2]), (hi[0], hi[1], hi[2])


def _mesh_box_collision(link: ET.Element, folder: Path) -> None:
    """Replace the link's collision elements with the box of its visual mesh."""
    mesh = link.find("visual/geometry/mesh")
    if mesh is None:
        return
    visual_origin = link.find("visual/origin")
    offset = np.zeros(3)
    if visual_origin is not None:
        if any(float(v) != 0.0 for v in visual_origin.attrib.get("rpy", "0 0 0").split()):
            raise ValueError(f"link {link.attrib['name']}: a rotated visual mesh is not handled")
        offset = np.array([float(v) for v in visual_origin.attrib.get("xyz", "0 0 0").split()])
    lo, hi = (np.array(b) for b in mesh_bounds(folder / mesh.attrib["filename"]))
    for old in link.findall("collision"):
        link.remove(old)
    centre = (lo + hi) / 2.0 + offset
    collision = ET.Element("collision")
    ux.origin(collision, centre.tolist())
    sx, sy, sz = (hi - lo).tolist()
    ux.Shape(xyz=(0.0, 0.0, 0.0), box=(sx, sy, sz)).geometry(collision)
    # Inertial and visual come first in the file's links; the collision follows them.
    link.append(collision)


def _base_elements(base: MobileBase) -> tuple[list[ET.Element], str]:
    """The base file's links and joints, renamed and fixed, and its root link's name."""
    path = pybullet_data_dir() / base.urdf
    root = ET.parse(path).getroot()
    folder = path.parent
    colours = {m.attrib["name"]: c.attrib["rgba"] for m in root.findall("material")
               if (c := m.find("color")) is not None}

    def renamed(name: str) -> str:
        return f"{base.link_prefix}_{name}"

    links = [e for e in root.findall("link") if e.attrib["name"] not in _DROPPED_LINKS]
    joints = [e for e in root.findall("joint")
              if e.find("child").attrib["link"] not in _DROPPED_LINKS]  # type: ignore[union-attr]
    children = {j.find("child").attrib["link"] for j in joints}  # type: ignore[union-attr]
    roots = [e.attrib["name"] for e in links if e.attrib["name"] not in children]
    if len(roots) != 1:
        raise ValueError(f"{path}: expected one root link, found {roots}")
    for link in links:
        for mesh in link.iter("mesh"):
            mesh.attrib["filename"] = str(folder / mesh.attrib["filename"])
        for material in link.iter("material"):
            # The file defines its named colours once at its top level; inline them,
            # under a prefixed name that cannot clash with the arm file's.
            if material.find("color") is None:
                rgba = colours.get(material.attrib.get("name", ""), _GREY)
                ET.SubElement(material, "color", rgba=rgba)
            material.attrib["name"] = renamed(material.attrib.get("name", "grey"))
        if link.find("visual/geometry/mesh") is not None and "wheel" not in link.attrib["name"]:
            _mesh_box_collision(link, folder)
        link.attrib["name"] = renamed(link.attrib["name"])
    for j in joints:
        j.attrib["name"] = renamed(j.attrib["name"])
        for end in ("parent", "child"):
            ends = j.find(end)
            if ends is None:
                raise ValueError(f"{path}: joint {j.attrib['name']} has no {end}")
            ends.attrib["link"] = renamed(ends.attrib["link"])
        if j.attrib["type"] != "fixed":
            j.attrib["type"] = "fixed"
            for tag in ("axis", "limit", "dynamics", "safety_controller"):
                for e in j.findall(tag):
                    j.remove(e)
    return [*links, *joints], renamed(roots[0])


def _mount_height(base: MobileBase, elements: list[ET.Element]) -> float:
    """The height of the mount link's origin above the base's root link."""
    joints = {j.find("child").attrib["link"]: j  # type: ignore[union-attr]
              for j in elements if j.tag == "joint"}
    z, link = 0.0, f"{base.link_prefix}_{base.mount_link}"
    while link in joints:
        j = joints[link]
        o = j.find("origin")
        if o is not None:
            z += float(o.attrib.get("xyz", "0 0 0").split()[2])
        link = j.find("parent").attrib["link"]  # type: ignore[union-attr]
    return z


def mobile_urdf_text(facts: RobotFacts, arm_text: str) -> str:
    """The arm's URDF text (arm + gripper, meshes resolved) set on the base of `facts`."""
    base = _base_of(facts)
    arm = ET.fromstring(arm_text)
    # The arm file's own fixed root (`world`) gives way to the mount on the base.
    arm_root = [j for j in arm.findall("joint") if j.find("parent").attrib["link"] == "world"]  # type: ignore[union-attr]
    for j in arm_root:
        arm.remove(j)
    for link in arm.findall("link[@name='world']"):
        arm.remove(link)
    if len(arm_root) != 1:
        raise ValueError(f"robot {facts.name}: the arm file has no single joint from 'world'")
    arm_base = arm_root[0].find("child").attrib["link"]  # type: ignore[union-attr]
    elements, base_root = _base_elements(base)
    mount = f"{base.link_prefix}_{base.mount_link}"
    mount_z = _mount_height(base, elements)
    mx, my, mz = base.arm_mount
    robot = ET.Element("robot", name=facts.name)
    robot.append(ET.Comment(
        f" Generated by rhtamp (services/common/mobile_model.py) from pybullet_data's "
        f"{base.urdf} and the {facts.name} arm; root link {base_root}. "))
    for e in elements:
        robot.append(e)
    robot.append(ux.joint(ARM_MOUNT_JOINT, "fixed", mount, arm_base, (mx, my, mz - mount_z)))
    for e in arm:
        robot.append(e)
    ET.indent(robot, space="  ")
    return ET.tostring(robot, encoding="unicode") + "\n"


def mobile_srdf_text(facts: RobotFacts, arm_srdf: str, urdf_text: str) -> str:
    """The arm's SRDF with the arm's root standing on the base: its root link and the
    base's links touch by design."""
    base = _base_of(facts)
    urdf = ET.fromstring(urdf_text)
    base_links = [e.attrib["name"] for e in urdf.findall("link")
                  if e.attrib["name"].startswith(f"{base.link_prefix}_")]
    mount = [j for j in urdf.findall("joint") if j.attrib["name"] == ARM_MOUNT_JOINT][0]
    arm_base = mount.find("child").attrib["link"]  # type: ignore[union-attr]
    elements = [
        ET.Element("disable_collisions", link1=arm_base, link2=other, reason="Adjacent")
        for other in base_links
    ]
    return ux.append_before_end(arm_srdf, ux.indented(elements), f"{facts.name} srdf")
