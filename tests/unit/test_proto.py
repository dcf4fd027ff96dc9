"""The contracts: committed JSON Schemas match the models; the registry is coherent."""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from proto.keys import METHODS, alive_key, events_key, method, parse_alive_key
from proto.runs import RunRequest
from proto.scene import Scene
from proto.schemas_export import SCHEMA_DIR, render
from services.common.scenarios import ScenarioError, load_scene, scene_for


def test_committed_schemas_match_models() -> None:
    rendered = render()
    committed = {p.name: p.read_text() for p in SCHEMA_DIR.glob("*.json")}
    assert set(committed) == set(rendered), "run `python -m proto.schemas_export`"
    for name, text in rendered.items():
        assert committed[name] == text, f"{name} drifted: run `python -m proto.schemas_export`"


def test_every_method_has_distinct_key() -> None:
    keys = [m.key("ns", "i") for ms in METHODS.values() for m in ms.values()]
    assert len(keys) == len(set(keys))
    assert method("reasoner", "check").key("ns", "a") == "ns/svc/reasoner/a/check"
    assert parse_alive_key(alive_key("ns", "reasoner", "a")) == ("reasoner", "a")
    assert events_key("ns", "r1") == "ns/run/r1/events"
    with pytest.raises(KeyError, match="no method"):
        method("reasoner", "nope")


def test_reference_instances_converted() -> None:
    scene = load_scene("clutter_table/40/problem_14")
    assert len(scene.objects) == 40
    assert scene.objects[0].id == "object_0" and scene.objects[0].pose.xyz[:2] == (0.65, 0.0)
    assert scene.goal.holding == "object_0"


def test_scene_rejects_unknown_goal_object() -> None:
    data = load_scene("clutter_table/15/problem_0").model_dump()
    data["goal"] = {"holding": "ghost"}
    with pytest.raises(ValidationError, match="goal.holding"):
        Scene.model_validate(data)


def test_scene_for_names_the_field() -> None:
    with pytest.raises(ScenarioError, match="scenario"):
        scene_for(RunRequest(scenario="clutter_table/15/nope"))
    with pytest.raises(ScenarioError, match="exactly one"):
        scene_for(RunRequest())
    with pytest.raises(ValidationError, match="horizon"):
        RunRequest(scenario="x", horizon=0)


def test_run_request_overrides_reach_the_scene() -> None:
    scene = scene_for(RunRequest(scenario="clutter_table/15/problem_4", robot="ur5",
                                 move_prob=0.2, grasp_fail_prob=0.5, perception_noise=0.003))
    assert scene.robot.name == "ur5"
    p = scene.perturbation
    assert (p.move_prob, p.grasp_fail_prob, p.perception_noise) == (0.2, 0.5, 0.003)
    assert p.move.offset == (0.02, 0.02)  # the scene's own move model is kept
