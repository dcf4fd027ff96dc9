"""Markdown tables shaped like the paper's Tables 2-7, and Figure 5's stacked time bars.

Rows are (robot, problem) and columns are modes (baseline, h=2 .. h=inf). Rates count
every trial of a cell; times are over its successful trials only (a failed trial's
time is mostly the time bound). "Planning" is task planning + geometric reasoning +
motion planning (wall time of those calls); "total" is planning + execution (the
simulated robot's time), which is what the paper calls total time.
"""

from __future__ import annotations

import statistics
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path

from clients.bench.grid import mode_sort_key, natural_key
from clients.bench.paper import PaperTable, row_label, tables_for
from clients.bench.runner import TrialRecord, latest, load_records

COMPONENTS = (
    ("task_planning_s", "task planning"),
    ("reasoning_s", "geometric reasoning"),
    ("motion_planning_s", "motion planning"),
    ("execution_s", "execution (robot time)"),
)
ENVIRONMENT = {"static": "static environment", "changing": "changing environment"}
FAMILY = {
    "clutter_table": "Clutter Table",
    "non_monotonic": "Non-Monotonic",
    "sort_clutter": "Sort Clutter",
    "validation": "Clutter Table validation set (generated, never tuned on)",
}


@dataclass(frozen=True)
class Cell:
    """The statistics of one (benchmark, robot, problem, mode) cell."""

    trials: int
    successes: int
    median_planning_s: float | None
    mean_planning_s: float | None
    mean_total_s: float | None
    mean_actions: float | None
    mean_replans: float | None
    components: dict[str, float]  # mean of each COMPONENTS field, successful trials

    @property
    def rate(self) -> float:
        return 100.0 * self.successes / self.trials if self.trials else 0.0


def cell_of(records: Sequence[TrialRecord]) -> Cell:
    ok = [r for r in records if r.succeeded]

    def mean(xs: list[float]) -> float | None:
        return statistics.fmean(xs) if xs else None

    return Cell(
        trials=len(records),
        successes=len(ok),
        median_planning_s=statistics.median([r.planning_s for r in ok]) if ok else None,
        mean_planning_s=mean([r.planning_s for r in ok]),
        mean_total_s=mean([r.total_s for r in ok]),
        mean_actions=mean([float(r.actions) for r in ok]),
        mean_replans=mean([float(r.replans) for r in ok]),
        components={f: statistics.fmean(getattr(r, f) for r in ok) for f, _ in COMPONENTS}
        if ok
        else {},
    )


RowKey = tuple[str, str, int]  # robot, family, size


@dataclass(frozen=True)
class Benchmark:
    name: str  # e.g. clutter_table/static
    rows: dict[RowKey, dict[str, Cell]]
    modes: list[str]

    @property
    def family(self) -> str:
        return self.name.split("/", 1)[0]

    @property
    def title(self) -> str:
        fam, _, env = self.name.partition("/")
        return f"{FAMILY.get(fam, fam)}, {ENVIRONMENT.get(env, env)}"


def benchmarks(records: Iterable[TrialRecord]) -> list[Benchmark]:
    """Records grouped by benchmark, then (robot, problem) row and mode column."""
    grouped: dict[str, dict[RowKey, dict[str, list[TrialRecord]]]] = defaultdict(
        lambda: defaultdict(lambda: defaultdict(list))
    )
    for r in records:
        grouped[r.benchmark][(r.robot, r.family, r.size)][r.mode].append(r)
    out = []
    for name in sorted(grouped):
        rows = {
            key: {m: cell_of(rs) for m, rs in cols.items()}
            for key, cols in sorted(grouped[name].items())
        }
        modes = sorted({m for cols in rows.values() for m in cols}, key=mode_sort_key)
        out.append(Benchmark(name, rows, modes))
    return out


# ---------------------------------------------------------------- Markdown


def _f(v: float | None, digits: int = 1) -> str:
    return "–" if v is None else f"{v:.{digits}f}"


def _table(header: list[str], rows: list[list[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return lines


def _paper_value(tables: list[PaperTable], robot: str, label: str, mode: str) -> float | None:
    for t in tables:
        v = t.value(robot, label, mode)
        if v is not None:
            return v
    return None


def _sources(tables: list[PaperTable]) -> str:
    return "; ".join(t.source for t in tables)


def _success_section(b: Benchmark) -> list[str]:
    tables = tables_for(b.name, "success_pct")
    others = list(dict.fromkeys(o for t in tables for row in t.others.values() for o in row))
    header = ["robot", "problem", *b.modes, *others]
    rows = []
    for (robot, family, size), cols in b.rows.items():
        label = row_label(family, size)
        cells = []
        for m in b.modes:
            c = cols.get(m)
            if c is None:
                cells.append("–")
                continue
            text = f"{c.rate:.1f} ({c.successes}/{c.trials})"
            paper = _paper_value(tables, robot, label, m)
            cells.append(text + (f" vs {paper:.1f}" if paper is not None else ""))
        for o in others:
            v = next((t.others.get((robot, label), {}).get(o) for t in tables), None)
            cells.append(_f(v, 0) if v is not None else "–")
        rows.append([robot, label, *cells])
    intro = "Each cell: ours (successes/trials)"
    if tables:
        intro += f" vs the paper's ({_sources(tables)})"
        if others:
            intro += f"; {', '.join(others)} as the paper quotes them"
    lines = ["### Success rate (%)", "", intro + ".", "", *_table(header, rows)]
    notes = [t.note for t in tables if t.note]
    if tables and tables[0].number == 2:
        notes.append("The paper prints 93.9 for two cells of Table 2; 15 trials cannot give it.")
    return lines + ([""] + [f"*{n}*" for n in notes] if notes else [])


def _time_sections(b: Benchmark) -> list[str]:
    header = ["robot", "problem", *b.modes]
    plan_rows, total_rows, count_rows = [], [], []
    paper = tables_for(b.name, "mean_total_s")
    for (robot, family, size), cols in b.rows.items():
        label = row_label(family, size)
        plan, total, count = [], [], []
        for m in b.modes:
            c = cols.get(m)
            if c is None or not c.successes:
                plan.append("–")
                total.append("–")
                count.append("–")
                continue
            plan.append(f"{_f(c.median_planning_s, 2)} / {_f(c.mean_planning_s, 2)}")
            p = _paper_value(paper, robot, label, m)
            total.append(_f(c.mean_total_s) + (f" vs {p:.1f}" if p is not None else ""))
            count.append(f"{_f(c.mean_actions)} / {_f(c.mean_replans)}")
        plan_rows.append([robot, label, *plan])
        total_rows.append([robot, label, *total])
        count_rows.append([robot, label, *count])
    total_intro = "Mean over successful trials"
    total_intro += f", vs the paper's ({_sources(paper)})." if paper else "."
    return [
        "### Planning time (s): median / mean",
        "",
        "Over successful trials; task planning + geometric reasoning + motion planning.",
        "",
        *_table(header, plan_rows),
        "",
        "### Total time (s): planning + execution",
        "",
        total_intro,
        "",
        *_table(header, total_rows),
        "",
        "### Actions executed / replans: means over successful trials",
        "",
        *_table(header, count_rows),
    ]


def _failures(records: Sequence[TrialRecord]) -> list[str]:
    failed = [r for r in records if not r.succeeded]
    if not failed:
        return ["## Failing trials", "", "None."]
    rows = [
        [r.scenario, r.robot, r.mode, str(r.seed), r.status, r.message.replace("|", "\\|")]
        for r in sorted(
            failed, key=lambda r: (natural_key(r.scenario), r.robot, mode_sort_key(r.mode), r.seed)
        )
    ]
    return [
        "## Failing trials",
        "",
        *_table(["scenario", "robot", "mode", "seed", "status", "message"], rows),
    ]


def _per_scenario(b: Benchmark, records: Sequence[TrialRecord]) -> list[str]:
    """Which scenario succeeded in which mode: where the failures sit."""
    cells: dict[tuple[str, str], dict[str, list[bool]]] = defaultdict(lambda: defaultdict(list))
    for r in records:
        if r.benchmark == b.name:
            cells[(r.scenario, r.robot)][r.mode].append(r.succeeded)
    rows = []
    for scenario, robot in sorted(cells, key=lambda k: (k[1], natural_key(k[0]))):
        row = [scenario, robot]
        for m in b.modes:
            got = cells[(scenario, robot)].get(m, [])
            n = sum(got)
            row.append(
                ""
                if not got
                else "ok"
                if n == len(got)
                else "FAIL"
                if n == 0
                else f"{n}/{len(got)}"
            )
        rows.append(row)
    return [
        "### Per scenario",
        "",
        "ok: every trial succeeded; FAIL: none did; k/n otherwise.",
        "",
        *_table(["scenario", "robot", *b.modes], rows),
    ]


def _span(records: Sequence[TrialRecord]) -> str:
    starts = [r.started_at for r in records if r.started_at]
    ends = [r.finished_at for r in records if r.finished_at]
    if not starts or not ends:
        return ""
    a, z = min(starts), max(ends)

    def iso(t: float) -> str:
        return datetime.fromtimestamp(t, UTC).strftime("%Y-%m-%d %H:%M:%S UTC")

    busy = sum(r.bench_s for r in records)
    versions = sorted({r.code_version for r in records if r.code_version})
    return (
        f"Trials ran from {iso(a)} to {iso(z)} ({z - a:.0f} s from first start to last end; "
        f"{busy:.0f} s of trial wall time summed over trials)."
        + (f" Code: {', '.join(f'`{v}`' for v in versions)}." if versions else "")
    )


def render(
    records: Sequence[TrialRecord],
    source: str = "",
    charts: dict[str, list[Path]] | None = None,
    relative_to: Path | None = None,
) -> str:
    """The whole report as Markdown: per benchmark its tables, then the failing trials."""
    recs = list(latest(records).values())
    ok = sum(r.succeeded for r in recs)
    bounds = ", ".join(sorted({f"{r.time_limit_s:.0f} s" for r in recs}))
    lines = [
        f"# Benchmark results{f': {source}' if source else ''}",
        "",
        f"{len(recs)} trials, {ok} succeeded."
        + (f" Per-trial time bound: {bounds} (of planning time since docs/decisions/0025; "
           "of wall time before)." if recs else ""),
        _span(recs),
        "",
        "Rates count every trial of a cell. Times are over its successful trials only. "
        "Planning = task planning + geometric reasoning + motion planning, the wall time of "
        "those calls; total = planning + execution (simulated robot time), the paper's "
        '"total time".',
    ]
    for b in benchmarks(recs):
        perturb = sorted(
            {
                (r.move_prob, r.grasp_fail_prob, r.perception_noise, r.dock_noise)
                for r in recs
                if r.benchmark == b.name
            },
            key=str,
        )
        over = "; ".join(
            "overrides: "
            + ", ".join(
                f"{n}={v}"
                for n, v in zip(
                    ("move_prob", "grasp_fail_prob", "perception_noise", "dock_noise"), p,
                    strict=True,
                )
                if v is not None
            )
            for p in perturb
            if any(v is not None for v in p)
        )
        policies = sorted(
            {r.grasps_from_above for r in recs if r.benchmark == b.name and r.grasps_from_above}
        )
        used = sum(r.used_grasps_from_above for r in recs if r.benchmark == b.name)
        if policies or used:
            above = (f"grasps from above: {', '.join(map(str, policies)) or 'last_resort'}, "
                     f"in use at the end of {used} trials (beyond the paper; README)")
            over = "; ".join(x for x in (over, above) if x)
        lines += ["", f"## {b.title} (`{b.name}`)", ""]
        if over:
            lines += [over, ""]
        lines += _success_section(b)
        lines += [""] + _time_sections(b)
        lines += [""] + _per_scenario(b, recs)
        pngs = (charts or {}).get(b.name, [])
        if pngs:
            lines += ["", "### Time per component (cf. the paper's Figure 5)", ""]
            for png in pngs:
                rel = png.relative_to(relative_to) if relative_to else png
                lines.append(f"![{png.stem}]({rel.as_posix()})")
    lines += ["", *_failures(recs), ""]
    return "\n".join(lines)


# ---------------------------------------------------------------- Figure 5


def chart(b: Benchmark, robot: str, path: Path) -> Path:
    """Mean time per component and mode, one subplot per problem size: Figure 5's shape."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = [(key, cols) for key, cols in b.rows.items() if key[0] == robot]
    if not rows:
        raise ValueError(f"robot: no rows for {robot!r} in {b.name}")
    width = max(6.5, 3.2 * len(rows) + 1.0)  # room for the legend over one subplot
    fig, axes = plt.subplots(1, len(rows), figsize=(width, 3.8), squeeze=False)
    colours = ("#4c72b0", "#dd8452", "#55a868", "#c44e52")
    for ax, ((_, family, size), cols) in zip(axes[0], rows, strict=True):
        modes = [m for m in b.modes if m in cols and cols[m].successes]
        bottom = [0.0] * len(modes)
        for (field, name), colour in zip(COMPONENTS, colours, strict=True):
            heights = [cols[m].components[field] for m in modes]
            ax.bar(modes, heights, bottom=bottom, label=name, color=colour)
            bottom = [a + h for a, h in zip(bottom, heights, strict=True)]
        ax.set_title(row_label(family, size))
        ax.set_ylabel("mean time (s)")
        ax.tick_params(axis="x", labelrotation=45 if len(modes) > 6 else 0)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", ncol=4, fontsize="small")
    fig.suptitle(f"{b.title}, {robot}", y=0.02, va="bottom", fontsize="medium")
    fig.tight_layout(rect=(0, 0.06, 1, 0.92))
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_report(jsonl: Path, md: Path | None = None, with_charts: bool = True) -> Path:
    """Read a results file; write its Markdown report (and charts beside it)."""
    records = load_records(jsonl)
    if not records:
        raise ValueError(f"file: {jsonl} holds no trial records")
    md = md or jsonl.with_suffix(".md")
    charts: dict[str, list[Path]] = {}
    if with_charts:
        for b in benchmarks(latest(records).values()):
            for robot in sorted({k[0] for k in b.rows}):
                name = f"{jsonl.stem}-{b.name.replace('/', '-')}-{robot}.png"
                charts.setdefault(b.name, []).append(chart(b, robot, md.parent / name))
    md.parent.mkdir(parents=True, exist_ok=True)
    md.write_text(render(records, source=jsonl.name, charts=charts, relative_to=md.parent))
    return md
