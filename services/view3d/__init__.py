"""Drawing a run's world in viser: the scene, the robot, the frames that move them, and
standalone HTML replays. Shared by the viewer (live) and the gateway (replays)."""
