"""gamma, the paper's prediction: the world after an action, as its geometry says.

Plain Python: the executive predicts with it and loads no robotics library."""

from __future__ import annotations

from proto.messages import NAVIGATE, PICK_ACTIONS, ActionGeometry, HeldObject, WorldState
from services.geometry.mobile import with_base


def predicted_world(world: WorldState, g: ActionGeometry) -> WorldState:
    """gamma: the world after executing one action as its geometry says."""
    if g.action.name == NAVIGATE and g.base is not None:
        scene = with_base(world.scene, g.base)
        return WorldState(scene=scene, q=list(g.post_q), held=world.held)
    objects = list(world.scene.objects)
    if g.action.name in PICK_ACTIONS:
        held: HeldObject | None = HeldObject(object_id=g.object_id, grasp=g.grasp)
    else:
        held = None
        objects = [
            o.model_copy(update={"pose": g.placement}) if o.id == g.object_id and g.placement else o
            for o in objects
        ]
    return WorldState(
        scene=world.scene.model_copy(update={"objects": objects}), q=list(g.post_q), held=held
    )
