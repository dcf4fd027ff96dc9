"""The layering rule: a service imports only `proto`, the library packages and
itself; the library packages import no service; clients use the bus, not a service's
code. Run by `make lint` too, so a violation fails the lint step."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
LIBRARIES = frozenset({"common", "geometry", "view3d"})  # services.<library>: shared


def _service_imports(path: Path) -> set[str]:
    """The `services.<name>` packages a file imports."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        names: list[str] = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [node.module]
        for name in names:
            parts = name.split(".")
            if parts[0] == "services" and len(parts) > 1:
                found.add(parts[1])
    return found


def violations(root: Path = ROOT) -> list[str]:
    out = []
    for package in sorted(p for p in (root / "services").iterdir() if p.is_dir()):
        # A library may use the other libraries; a service, the libraries and itself.
        allowed = set(LIBRARIES) | ({package.name} if package.name not in LIBRARIES else set())
        for path in sorted(package.rglob("*.py")):
            for other in sorted(_service_imports(path) - allowed):
                out.append(f"{path.relative_to(root)} imports services.{other}")
    for path in sorted((root / "clients").rglob("*.py")):
        for other in sorted(_service_imports(path) - LIBRARIES):
            out.append(f"{path.relative_to(root)} imports services.{other}")
    return out


def test_no_service_imports_another_service() -> None:
    assert violations() == []


def test_the_rule_catches_a_service_importing_another(tmp_path: Path) -> None:
    for name in ("reasoner", "motion_planner", "common"):
        (tmp_path / "services" / name).mkdir(parents=True)
        (tmp_path / "services" / name / "__init__.py").write_text("")
    (tmp_path / "clients").mkdir()
    (tmp_path / "services" / "reasoner" / "a.py").write_text(
        "from services.motion_planner.core import x\nimport services.common.bus\n"
    )
    (tmp_path / "services" / "common" / "b.py").write_text("import services.reasoner.a\n")
    assert violations(tmp_path) == [
        "services/common/b.py imports services.reasoner",
        "services/reasoner/a.py imports services.motion_planner",
    ]


def test_the_executive_loads_no_robotics_library() -> None:
    """The executive compares poses and calls the others: it needs numpy, not
    Pinocchio, coal, OMPL or PyBullet (each costs memory and start time)."""
    code = (
        "import sys, services.executive.service, services.executive.loop; "
        "print(sorted(m for m in ('pinocchio', 'coal', 'ompl', 'pybullet') if m in sys.modules))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT
    )
    assert out.stdout.strip() == "[]"
