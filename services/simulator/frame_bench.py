"""`python -m services.simulator.frame_bench SCENARIO...`: what world frames cost the
simulator. Each scenario's world is stepped in this process with the frame feed on
(every frame taken and turned into JSON, as the bus publisher does) and off, alternately,
and the per-step CPU times are printed side by side with the frame size
(docs/decisions/0034-viewer-console-replays.md). It lives with the simulator because
it drives the simulator's own world in-process.
"""

from __future__ import annotations

import argparse
import sys
import time

from proto.messages import CreateWorld, WorldFrame
from services.common.scenarios import load_scene
from services.simulator.frame_feed import FrameSink
from services.simulator.registry import Simulator


class JsonSink:
    """A sink that always wants frames and serializes each one, like the publisher."""

    def __init__(self) -> None:
        self.frames = 0
        self.bytes = 0

    def wanted(self) -> bool:
        return True

    def send(self, frame: WorldFrame) -> None:
        self.frames += 1
        self.bytes += len(frame.model_dump_json().encode())


def step_cost_us(scenario: str, sink: JsonSink | None, robot_s: float) -> float:
    """CPU microseconds per physics step of `scenario`'s world, with or without frames."""
    feed: FrameSink | None = sink
    sim = Simulator(frame_sink=lambda _run: feed)
    try:
        sim.create(CreateWorld(run_id="bench", scene=load_scene(scenario)))
        world = sim.world("bench")
        began = time.process_time()
        world.step_for(robot_s)
        return (time.process_time() - began) / (robot_s / sim.physics.dt) * 1e6
    finally:
        sim.close()


def main(argv: list[str]) -> int:
    prog = "python -m services.simulator.frame_bench"
    ap = argparse.ArgumentParser(prog=prog, description=__doc__)
    ap.add_argument("scenarios", nargs="+", help="scenario names, e.g. from scenarios/")
    ap.add_argument("--robot-seconds", type=float, default=20.0, help="per measurement")
    ap.add_argument("--repeats", type=int, default=2, help="the best of this many is kept")
    args = ap.parse_args(argv)
    print("| scenario | step without frames (µs) | with frames (µs) | ratio | frame (B) |")
    print("| --- | --- | --- | --- | --- |")
    for scenario in args.scenarios:
        off, on, size = [], [], 0.0
        for _ in range(args.repeats):
            off.append(step_cost_us(scenario, None, args.robot_seconds))
            sink = JsonSink()
            on.append(step_cost_us(scenario, sink, args.robot_seconds))
            size = sink.bytes / max(1, sink.frames)
        best_off, best_on = min(off), min(on)
        print(
            f"| {scenario} | {best_off:.1f} | {best_on:.1f} | {best_on / best_off:.3f} "
            f"| {size:.0f} |"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
