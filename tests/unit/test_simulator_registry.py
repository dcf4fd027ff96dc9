"""The simulator's registry of worlds: its limits, abandoned worlds, late destroys."""

from __future__ import annotations

import threading

import pytest

from proto.messages import CreateWorld, RunRef
from services.common.bus import ServiceError
from services.common.scenarios import load_scene
from services.simulator import RegistryLimits, Simulator

SCENE = load_scene("clutter_table/15/problem_0")


class Clock:
    def __init__(self) -> None:
        self.t = 0.0

    def __call__(self) -> float:
        return self.t


def test_worlds_beyond_the_limits_are_refused_before_building() -> None:
    held: list[str] = []
    sim = Simulator(limits=RegistryLimits(max_worlds=2, max_bodies=10), on_hold=held.append)
    try:
        with pytest.raises(ServiceError) as info:
            sim.create(CreateWorld(run_id="big", scene=SCENE))  # 16 bodies
        assert info.value.code == "invalid_request" and info.value.field == "scene"
        small = SCENE.model_copy(update={"objects": SCENE.objects[:3]})
        sim.create(CreateWorld(run_id="a", scene=small))
        sim.create(CreateWorld(run_id="b", scene=small))
        with pytest.raises(ServiceError, match="simulator full"):
            sim.create(CreateWorld(run_id="c", scene=small))
        sim.create(CreateWorld(run_id="a", scene=small))  # a retried create replaces
        assert sim.held() == ["a", "b"] and held == ["a", "b"]
    finally:
        sim.close()


def test_an_abandoned_world_is_destroyed_after_its_ttl() -> None:
    clock = Clock()
    released: list[str] = []
    sim = Simulator(
        limits=RegistryLimits(idle_ttl_s=60.0), on_release=released.append, clock=clock
    )
    try:
        small = SCENE.model_copy(update={"objects": SCENE.objects[:2]})
        sim.create(CreateWorld(run_id="idle", scene=small))
        sim.create(CreateWorld(run_id="busy", scene=small))
        clock.t = 50.0
        sim.observe(RunRef(run_id="busy"))
        clock.t = 70.0
        assert sim.reap() == ["idle"]
        assert sim.held() == ["busy"] and released == ["idle"]
        with pytest.raises(KeyError, match="no world"):
            sim.observe(RunRef(run_id="idle"))
    finally:
        sim.close()


def test_a_destroy_during_the_build_drops_the_world_once_built() -> None:
    sim = Simulator()
    errors: list[BaseException] = []

    def build() -> None:
        try:
            sim.create(CreateWorld(run_id="late", scene=SCENE))
        except ServiceError as exc:
            errors.append(exc)

    t = threading.Thread(target=build)
    t.start()
    while "late" not in sim._building and t.is_alive():
        pass
    sim.destroy(RunRef(run_id="late"))
    t.join()
    try:
        assert sim.held() == []
        assert errors and "destroyed" in str(errors[0])
    finally:
        sim.close()
