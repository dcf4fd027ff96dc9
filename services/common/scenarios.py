"""Finding and loading scenario files (YAML scenes under `scenarios/`)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from proto.runs import RunRequest
from proto.scene import Scene
from services.common.robots import ROBOTS

_DEFAULT_ROOT = Path(__file__).resolve().parents[2] / "scenarios"


class ScenarioError(ValueError):
    """A scenario that cannot be found or does not match the schema."""


def scenario_root() -> Path:
    return Path(os.environ.get("RHTAMP_SCENARIOS", _DEFAULT_ROOT))


def resolve(name_or_path: str) -> Path:
    """A path as given, or a name such as `clutter_table/15/problem_0` under the root."""
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml") and p.is_file():
        return p
    if ".." in p.parts or p.is_absolute():
        raise ScenarioError(f"scenario: {name_or_path!r} is not a file")
    candidate = scenario_root() / (name_or_path if p.suffix else f"{name_or_path}.yaml")
    if not candidate.is_file():
        # The message names what was asked for, never the server's folders.
        raise ScenarioError(f"scenario: no scenario named {name_or_path!r}")
    return candidate


def load_scene(name_or_path: str) -> Scene:
    path = resolve(name_or_path)
    try:
        data = yaml.safe_load(path.read_text())
    except (yaml.YAMLError, OSError, UnicodeDecodeError):
        raise ScenarioError(f"scenario: {name_or_path!r} is not a readable YAML scene") from None
    try:
        return Scene.model_validate(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        loc = ".".join(str(x) for x in first["loc"])
        raise ScenarioError(f"scenario {name_or_path!r}: {loc}: {first['msg']}") from None


def read_scene_text(text: str) -> dict[str, Any]:
    """The mapping of a scene file's text (YAML, or JSON, which is YAML too) given by a
    client. Anchors and aliases are refused: a few lines of them can stand for a tree
    too large to check (the "billion laughs")."""
    try:
        for event in yaml.parse(text, Loader=yaml.SafeLoader):
            if isinstance(event, yaml.AliasEvent) or getattr(event, "anchor", None):
                raise ScenarioError("scene: YAML anchors and aliases are not accepted")
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        problem = str(getattr(exc, "problem", "") or "syntax error")
        raise ScenarioError(f"scene: not YAML or JSON ({problem[:100]})") from None
    except RecursionError:
        raise ScenarioError("scene: nested too deeply") from None
    if not isinstance(data, dict):
        raise ScenarioError("scene: the file must hold a mapping (a scene)")
    return data


def dump_scene(scene: Scene, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    data = scene.model_dump(mode="json", exclude_defaults=False)
    path.write_text(yaml.safe_dump(data, sort_keys=False, default_flow_style=None))


def scene_for(request: RunRequest) -> Scene:
    """The scene a run request names (exactly one of scenario and scene), with the
    request's robot and perturbation overrides applied."""
    if (request.scenario is None) == (request.scene is None):
        raise ScenarioError("scenario: give exactly one of 'scenario' (a name) and 'scene'")
    scene = request.scene if request.scene is not None else load_scene(str(request.scenario))
    if request.robot is not None and request.robot != scene.robot.name:
        robot = scene.robot.model_copy(update={"name": request.robot})
        scene = scene.model_copy(update={"robot": robot})
    _check_robot_fits(scene)
    overrides = {
        k: v
        for k in ("move_prob", "grasp_fail_prob", "perception_noise")
        if (v := getattr(request, k)) is not None
    }
    if request.dock_noise is not None:
        overrides["base_dock_noise"] = request.dock_noise
    if overrides:
        perturbation = scene.perturbation.model_copy(update=overrides)
        scene = scene.model_copy(update={"perturbation": perturbation})
    return scene


# The domains whose tables are driven between; every other domain is one fixed arm's.
DRIVING_DOMAINS = frozenset({"sort_clutter"})


def _check_robot_fits(scene: Scene) -> None:
    """Refuse a robot that cannot act in the scene's domain: a fixed arm cannot drive,
    and a mobile base has no pose of its own in a fixed-arm scene."""
    facts = ROBOTS.get(scene.robot.name)
    if facts is None:
        return  # the request's and the scene's schemas name the robots
    mobile = facts.mobile is not None
    drives = scene.domain in DRIVING_DOMAINS
    if drives and not mobile:
        raise ScenarioError(
            f"robot: {scene.robot.name} is a fixed arm, and the {scene.domain} domain "
            "drives between tables (use husky_ur5)"
        )
    if mobile and not drives:
        fixed = ", ".join(n for n, f in ROBOTS.items() if f.mobile is None)
        raise ScenarioError(
            f"robot: {scene.robot.name} drives between tables, and the {scene.domain} "
            f"domain has no drives (use a fixed arm: {fixed})"
        )


def scenario_names() -> list[str]:
    """Every scenario's name under the root (`<family>/<size>/problem_<k>`), sorted."""
    root = scenario_root()
    names = (p.relative_to(root).with_suffix("").as_posix() for p in root.rglob("*.yaml"))
    return sorted(n for n in names if not n.startswith("."))
