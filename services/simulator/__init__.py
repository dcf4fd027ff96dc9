"""The simulator service: the world of each run in PyBullet physics."""

from services.simulator.physics import DEFAULT_PHYSICS, PhysicsParams
from services.simulator.registry import RegistryLimits, Simulator
from services.simulator.world import SimWorld

__all__ = ["DEFAULT_PHYSICS", "PhysicsParams", "RegistryLimits", "SimWorld", "Simulator"]
