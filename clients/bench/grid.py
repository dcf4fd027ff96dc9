"""What a benchmark runs: scenarios x robots x modes x trials, each trial with its seed.

A trial is fully described by its `Trial` value; its `key` identifies it in a results
file, so a run can be resumed. Seeds are deterministic: trial t of a cell uses seed
`base_seed + t`, the same for every mode and robot, so modes are compared on the same
random draws of the simulator.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from proto.messages import GraspsFromAbove
from proto.runs import Horizon, RunRequest
from proto.scene import Scene
from services.common.scenarios import ScenarioError, load_scene, resolve, scenario_root

ROBOTS = ("panda", "ur5", "husky_ur5")
DEFAULT_MODES = ("h=2", "h=4", "h=6", "h=8", "h=inf", "baseline")
PAPER_TIME_LIMIT_S = 600.0  # Table 1: max planning time


def parse_mode(text: str) -> str:
    """A mode label from `2`, `h=2`, `inf`, `h=inf` or `baseline`."""
    t = text.strip().lower().removeprefix("h=")
    if t in ("baseline", "base", "b"):
        return "baseline"
    if t in ("inf", "infinity", "all"):
        return "h=inf"
    try:
        h = int(t)
    except ValueError:
        raise ValueError(f"modes: {text!r} is not a horizon (1.., inf) or 'baseline'") from None
    if h < 1:
        raise ValueError(f"modes: horizon {h} must be >= 1")
    return f"h={h}"


def mode_sort_key(mode: str) -> tuple[int, int]:
    """baseline first, then horizons ascending, inf last (the paper's column order)."""
    if mode == "baseline":
        return (0, 0)
    h = mode.removeprefix("h=")
    return (2, 0) if h == "inf" else (1, int(h))


def mode_request(mode: str) -> tuple[Horizon, bool]:
    """(horizon, baseline) of a mode label."""
    if mode == "baseline":
        return "inf", True
    h = mode.removeprefix("h=")
    return ("inf" if h == "inf" else int(h)), False


@dataclass(frozen=True)
class Overrides:
    """Perturbation overrides applied to every trial (None keeps the scene's value)."""

    move_prob: float | None = None
    grasp_fail_prob: float | None = None
    perception_noise: float | None = None
    # Not a perturbation but kept with them: when grasps beyond the paper's are used
    # (RunRequest.grasps_from_above; None keeps the request's default).
    grasps_from_above: GraspsFromAbove | None = None
    # Execution paced at the robot's speed (RunRequest.realtime): the same decisions,
    # honest wall and idle times.
    realtime: bool = False
    # The next window worked out while the robot moves (RunRequest.speculate).
    speculate: bool = False
    dock_noise: float | None = None  # a mobile base's docking error (m, std dev)

    def __post_init__(self) -> None:
        for name in ("move_prob", "grasp_fail_prob"):
            v = getattr(self, name)
            if v is not None and not 0.0 <= v <= 1.0:
                raise ValueError(f"{name}: {v} is not a probability in [0, 1]")
        if self.perception_noise is not None and not 0.0 <= self.perception_noise <= 0.05:
            raise ValueError(f"perception_noise: {self.perception_noise} is not in [0, 0.05] m")


@dataclass(frozen=True)
class Trial:
    scenario: str  # a name under the scenario root, e.g. clutter_table/15/problem_0
    family: str  # clutter_table, non_monotonic, sort_clutter
    size: int  # movable objects in the scene (the target included)
    static: bool  # no perturbation at all once overrides are applied
    robot: str
    mode: str
    trial: int
    seed: int
    overrides: Overrides = Overrides()
    time_limit_s: float = PAPER_TIME_LIMIT_S

    @property
    def benchmark(self) -> str:
        return benchmark_of(self.family, self.static)

    @property
    def key(self) -> str:
        return trial_key(
            self.scenario,
            self.robot,
            self.mode,
            self.seed,
            self.overrides.move_prob,
            self.overrides.grasp_fail_prob,
            self.overrides.perception_noise,
            self.overrides.grasps_from_above,
            self.overrides.realtime,
            self.overrides.speculate,
            self.overrides.dock_noise,
        )

    def request(self) -> RunRequest:
        horizon, baseline = mode_request(self.mode)
        return RunRequest(
            scenario=self.scenario,
            robot=self.robot,
            horizon=horizon,
            baseline=baseline,
            seed=self.seed,
            time_limit_s=self.time_limit_s,
            move_prob=self.overrides.move_prob,
            grasp_fail_prob=self.overrides.grasp_fail_prob,
            perception_noise=self.overrides.perception_noise,
            dock_noise=self.overrides.dock_noise,
            realtime=self.overrides.realtime,
            speculate=self.overrides.speculate,
            **(
                {"grasps_from_above": self.overrides.grasps_from_above}
                if self.overrides.grasps_from_above is not None
                else {}
            ),
        )


def benchmark_of(family: str, static: bool) -> str:
    return f"{family}/{'static' if static else 'changing'}"


def trial_key(
    scenario: str,
    robot: str,
    mode: str,
    seed: int,
    move_prob: float | None,
    grasp_fail_prob: float | None,
    perception_noise: float | None,
    grasps_from_above: str | None = None,
    realtime: bool = False,
    speculate: bool = False,
    dock_noise: float | None = None,
) -> str:
    def f(v: float | None) -> str:
        return "-" if v is None else repr(float(v))

    parts = [scenario, robot, mode, str(seed)]
    parts += [f(move_prob), f(grasp_fail_prob), f(perception_noise)]
    # Appended only when set, so the keys of earlier trials stay as they were.
    above = [] if grasps_from_above is None else [f"grasps_from_above={grasps_from_above}"]
    paced = ["realtime"] if realtime else []
    ahead = ["speculate"] if speculate else []
    dock = [] if dock_noise is None else [f"dock_noise={float(dock_noise)!r}"]
    return "|".join(parts + above + paced + ahead + dock)


def natural_key(name: str) -> list[object]:
    """problem_2 before problem_10."""
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", name)]


def _name_of(path: Path) -> str:
    root = scenario_root().resolve()
    p = path.resolve()
    try:
        return str(p.relative_to(root).with_suffix(""))
    except ValueError:
        return str(path)


def expand_scenarios(patterns: Sequence[str], sizes: Sequence[int] = ()) -> list[str]:
    """Scenario names from names, files, globs (`clutter_table/*/problem_*`) and sizes.

    A size N stands for `clutter_table/N/problem_*`. Order: as given, each glob sorted
    naturally; repeats are dropped.
    """
    root = scenario_root()
    wanted = list(patterns) + [f"clutter_table/{n}/problem_*" for n in sizes]
    if not wanted:
        raise ValueError("scenarios: give at least one scenario, glob or --sizes")
    out: list[str] = []
    for pat in wanted:
        if any(c in pat for c in "*?["):
            if Path(pat).is_absolute() or ".." in Path(pat).parts:
                raise ValueError(f"scenarios: glob {pat!r} must be relative to {root}")
            glob = pat if pat.endswith((".yaml", ".yml")) else f"{pat}.yaml"
            found = sorted((_name_of(p) for p in root.glob(glob)), key=natural_key)
            if not found:
                raise ValueError(f"scenarios: {pat!r} matches nothing under {root}")
            out.extend(found)
        else:
            try:
                out.append(_name_of(resolve(pat)))
            except ScenarioError as exc:
                raise ValueError(str(exc)) from None
    return list(dict.fromkeys(out))


def parse_instances(text: str) -> set[int]:
    """Instance indices from `0-4,7`: the K of problem_K to keep."""
    out: set[int] = set()
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        try:
            if "-" in part:
                a, b = part.split("-", 1)
                out.update(range(int(a), int(b) + 1))
            else:
                out.add(int(part))
        except ValueError:
            raise ValueError(f"instances: {part!r} is not an index or a range a-b") from None
    if not out:
        raise ValueError("instances: no index given")
    return out


def instance_index(scenario: str) -> int | None:
    m = re.search(r"problem_(\d+)$", scenario)
    return int(m.group(1)) if m else None


def is_static(scene: Scene, overrides: Overrides) -> bool:
    p = scene.perturbation
    move = p.move_prob if overrides.move_prob is None else overrides.move_prob
    grasp = p.grasp_fail_prob if overrides.grasp_fail_prob is None else overrides.grasp_fail_prob
    noise = p.perception_noise if overrides.perception_noise is None else overrides.perception_noise
    dock = p.base_dock_noise if overrides.dock_noise is None else overrides.dock_noise
    return move == 0 and grasp == 0 and noise == 0 and dock == 0


def expand(
    scenarios: Iterable[str],
    robots: Sequence[str] = ("panda",),
    modes: Sequence[str] = DEFAULT_MODES,
    trials: int = 1,
    base_seed: int = 0,
    overrides: Overrides = Overrides(),
    time_limit_s: float = PAPER_TIME_LIMIT_S,
) -> list[Trial]:
    """Every trial of the grid, largest scenes first.

    A static scene is deterministic given its seed, so it gets one trial per instance;
    a changing one gets `trials` seeds per (scenario, robot, mode). Largest first keeps
    the workers busy to the end (the long trials do not start last).
    """
    if trials < 1:
        raise ValueError(f"trials: {trials} must be >= 1")
    if not 0 < time_limit_s <= 7200:
        raise ValueError(f"time_limit_s: {time_limit_s} is not in (0, 7200]")
    bad = [r for r in robots if r not in ROBOTS]
    if bad or not robots:
        raise ValueError(f"robots: {bad or 'none'} not among {', '.join(ROBOTS)}")
    labels = [parse_mode(m) for m in modes]
    if not labels:
        raise ValueError("modes: give at least one mode")
    labels = sorted(dict.fromkeys(labels), key=mode_sort_key)
    out: list[Trial] = []
    for name in dict.fromkeys(scenarios):
        scene = load_scene(name)
        static = is_static(scene, overrides)
        family = name.split("/", 1)[0] if "/" in name else scene.domain
        for robot in robots:
            for mode in labels:
                for t in range(1 if static else trials):
                    out.append(
                        Trial(
                            scenario=name,
                            family=family,
                            size=len(scene.objects),
                            static=static,
                            robot=robot,
                            mode=mode,
                            trial=t,
                            seed=base_seed + t,
                            overrides=overrides,
                            time_limit_s=time_limit_s,
                        )
                    )
    order = {name: i for i, name in enumerate(dict.fromkeys(t.scenario for t in out))}
    out.sort(key=lambda t: (-t.size, order[t.scenario], t.robot, mode_sort_key(t.mode), t.trial))
    return out
