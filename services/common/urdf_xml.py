"""Writing URDF and SRDF text: the element builders and the file cache every
generated robot description uses (`services.common.robot_models`).

Files are written once per process into a folder under the system temp dir named
after their content, through a rename, so concurrent processes never see a stale or
half-written file.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from services.common.robots import Vec3, robots_share_dir

PACKAGE_PREFIX = "package://"
ROBOT_END = "</robot>"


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


def fmt(values: Iterable[float]) -> str:
    return " ".join(f"{v:.12g}" for v in values)


def origin(parent: ET.Element, xyz: Sequence[float], rpy: Sequence[float] = (0, 0, 0)) -> None:
    ET.SubElement(parent, "origin", xyz=fmt(xyz), rpy=fmt(rpy))


def box_inertia(mass: float, size: Vec3) -> Vec3:
    x, y, z = size
    return (mass * (y * y + z * z) / 12.0, mass * (x * x + z * z) / 12.0,
            mass * (x * x + y * y) / 12.0)


def cylinder_inertia(mass: float, radius: float, length: float) -> Vec3:
    side = mass * (3.0 * radius * radius + length * length) / 12.0
    return (side, side, mass * radius * radius / 2.0)


@dataclass(frozen=True)
class Shape:
    xyz: Vec3
    box: Vec3 | None = None
    cylinder: tuple[float, float] | None = None  # radius, length (along z)

    def geometry(self, parent: ET.Element) -> None:
        geometry = ET.SubElement(parent, "geometry")
        if self.box is not None:
            ET.SubElement(geometry, "box", size=fmt(self.box))
        elif self.cylinder is not None:
            ET.SubElement(geometry, "cylinder", radius=f"{self.cylinder[0]:.12g}",
                          length=f"{self.cylinder[1]:.12g}")


def link(
    name: str, mass: float, com: Vec3, inertia: Vec3, shapes: Sequence[Shape] = ()
) -> ET.Element:
    link = ET.Element("link", name=name)
    for shape in shapes:
        # Visuals repeat the collision shapes: there is nothing finer to show.
        for tag in ("visual", "collision"):
            element = ET.SubElement(link, tag)
            origin(element, shape.xyz)
            shape.geometry(element)
    inertial = ET.SubElement(link, "inertial")
    origin(inertial, com)
    ET.SubElement(inertial, "mass", value=f"{mass:.12g}")
    ixx, iyy, izz = inertia
    ET.SubElement(inertial, "inertia", ixx=f"{ixx:.12g}", ixy="0", ixz="0", iyy=f"{iyy:.12g}",
                  iyz="0", izz=f"{izz:.12g}")
    return link


def joint(
    name: str, kind: str, parent: str, child: str, xyz: Vec3, rpy: Vec3 = (0.0, 0.0, 0.0)
) -> ET.Element:
    joint = ET.Element("joint", name=name, type=kind)
    ET.SubElement(joint, "parent", link=parent)
    ET.SubElement(joint, "child", link=child)
    origin(joint, xyz, rpy)
    return joint


def rigid_group(urdf: ET.Element, link: str) -> tuple[str, list[str]]:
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


def indented(elements: Sequence[ET.Element]) -> str:
    lines = []
    for e in elements:
        ET.indent(e, space="  ", level=1)
        lines.append("  " + ET.tostring(e, encoding="unicode").rstrip())
    return "\n".join(lines) + "\n"


def append_before_end(text: str, addition: str, what: str) -> str:
    end = text.rfind(ROBOT_END)
    if end < 0 or text.count(ROBOT_END) != 1:
        raise ValueError(f"{what}: expected exactly one {ROBOT_END}")
    return text[:end] + addition + text[end:]
