"""The paper's published numbers, as data, each table with where it comes from.

Source: Castaman et al., "Receding Horizon Task and Motion Planning in Changing
Environments" (the text is `paper/rh-tamp-paper.txt` in the shared folder; line numbers
below refer to it). Values are transcribed as printed, typos included (Table 2 prints
93.9 twice, which no 15-instance count gives; 93.3 was probably meant).

Rows are keyed by (robot, row label) with the paper's labels ("Clutter 15",
"Non-Monotonic", "4 Cylinders"); columns by mode label (`baseline`, `h=2` .. `h=inf`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

PAPER = (
    "N. Castaman, E. Pagello, E. Menegatti, A. Pretto, 'Receding Horizon Task and Motion "
    "Planning in Changing Environments', Robotics and Autonomous Systems, 2021"
)
PAPER_FILE = "paper/rh-tamp-paper.txt"

Metric = Literal["success_pct", "mean_total_s"]
RowKey = tuple[str, str]

HORIZONS = ("h=2", "h=4", "h=6", "h=8", "h=inf")
WITH_BASELINE = ("baseline", *HORIZONS)


@dataclass(frozen=True)
class PaperTable:
    number: int
    caption: str
    benchmark: str  # family/environment, as `grid.benchmark_of` names it
    metric: Metric
    lines: tuple[int, int]  # first and last line of the table in PAPER_FILE
    columns: tuple[str, ...]
    rows: dict[RowKey, dict[str, float]]
    # Other methods' published numbers on the same rows (Table 2 only).
    others: dict[RowKey, dict[str, float]] = field(default_factory=dict)
    note: str = ""

    @property
    def source(self) -> str:
        return f"{PAPER_FILE}, Table {self.number} (lines {self.lines[0]}-{self.lines[1]})"

    def value(self, robot: str, row: str, column: str) -> float | None:
        return self.rows.get((robot, row), {}).get(column)


def _rows(robot: str, columns: tuple[str, ...], table: str) -> dict[RowKey, dict[str, float]]:
    """Parse rows as printed in the paper: a label, then one number per column."""
    out: dict[RowKey, dict[str, float]] = {}
    for line in table.strip().splitlines():
        words = line.split()
        values = [float(w) for w in words[-len(columns) :]]
        label = " ".join(words[: -len(columns)])
        out[(robot, label)] = dict(zip(columns, values, strict=True))
    return out


TABLE_2 = PaperTable(
    number=2,
    caption=(
        "Success rate (%) of RH-TAMP vs Srivastava [1] and Akbari [5] on Clutter Table, "
        "static environment, Panda"
    ),
    benchmark="clutter_table/static",
    metric="success_pct",
    lines=(782, 796),
    columns=HORIZONS,
    rows=_rows(
        "panda",
        HORIZONS,
        """
        Clutter 15 100.0 100.0 100.0 100.0 100.0
        Clutter 20 100.0 93.9 100.0 100.0 100.0
        Clutter 25 100.0 100.0 100.0 100.0 100.0
        Clutter 30 93.3 86.7 86.7 100.0 93.3
        Clutter 35 100.0 93.9 100.0 100.0 100.0
        Clutter 40 86.7 86.7 86.7 93.3 86.7
        """,
    ),
    others=_rows(
        "panda",
        ("Srivastava [1]", "Akbari [5]"),
        """
        Clutter 15 100 100
        Clutter 20 94 100
        Clutter 25 90 100
        Clutter 30 84 100
        Clutter 35 67 95
        Clutter 40 63 95
        """,
    ),
    note="Srivastava's and Akbari's numbers are theirs, quoted by the paper from [1] and [5].",
)

TABLE_3 = PaperTable(
    number=3,
    caption=(
        "Success rate (%) on Clutter Table in non-static environments (an object moves or "
        "a grasp fails after each action with probability 20%), Panda and UR5"
    ),
    benchmark="clutter_table/changing",
    metric="success_pct",
    lines=(830, 862),
    columns=WITH_BASELINE,
    rows={
        **_rows(
            "panda",
            WITH_BASELINE,
            """
            Clutter 15 100.0 100.0 100.0 100.0 100.0 100.0
            Clutter 20 86.7 100.0 93.3 100.0 100.0 100.0
            Clutter 25 100.0 93.3 100.0 100.0 100.0 100.0
            Clutter 30 86.7 86.7 86.7 100.0 93.3 93.3
            Clutter 35 73.3 93.3 93.3 100.0 93.3 100.0
            Clutter 40 66.7 86.7 86.7 93.3 80.0 80.0
            """,
        ),
        **_rows(
            "ur5",
            WITH_BASELINE,
            """
            Clutter 15 100.0 100.0 100.0 100.0 93.3 100.0
            Clutter 20 100.0 100.0 93.3 100.0 93.3 93.3
            Clutter 25 93.3 93.3 80.0 93.3 100.0 86.7
            Clutter 30 53.3 93.3 73.3 73.3 80.0 80.0
            Clutter 35 73.3 73.3 80.0 73.3 73.3 86.7
            Clutter 40 53.3 66.7 80.0 66.7 66.7 66.7
            """,
        ),
    },
)

TABLE_4 = PaperTable(
    number=4,
    caption=(
        "Average total time (s; planning + execution) on Clutter Table in non-static "
        "environments, Panda and UR5"
    ),
    benchmark="clutter_table/changing",
    metric="mean_total_s",
    lines=(885, 918),
    columns=WITH_BASELINE,
    rows={
        **_rows(
            "panda",
            WITH_BASELINE,
            """
            Clutter 15 29.190 27.007 21.198 25.903 22.004 22.271
            Clutter 20 47.512 59.616 35.737 48.605 57.413 67.869
            Clutter 25 104.083 53.199 61.770 65.884 65.035 54.595
            Clutter 30 187.603 86.077 74.340 98.477 109.446 93.694
            Clutter 35 174.468 104.25 113.864 118.759 106.435 109.092
            Clutter 40 276.404 177.801 180.925 200.975 154.914 156.065
            """,
        ),
        **_rows(
            "ur5",
            WITH_BASELINE,
            """
            Clutter 15 46.079 34.886 26.546 27.768 34.877 28.680
            Clutter 20 159.615 72.459 61.804 69.311 53.024 54.810
            Clutter 25 149.179 74.153 62.608 85.358 75.176 72.284
            Clutter 30 374.763 159.354 135.334 166.528 134.598 168.655
            Clutter 35 344.123 121.393 140.312 174.337 193.314 145.660
            Clutter 40 306.647 209.676 199.910 266.231 184.038 287.590
            """,
        ),
    },
)

TABLE_5 = PaperTable(
    number=5,
    caption=(
        "Average total time (s; planning + execution) on Non-Monotonic in non-static "
        "environments (an object moves after each action with probability 10%)"
    ),
    benchmark="non_monotonic/changing",
    metric="mean_total_s",
    lines=(961, 985),
    columns=WITH_BASELINE,
    rows={
        **_rows("panda", WITH_BASELINE, "Non-Monotonic 177.472 82.412 79.063 70.890 69.608 75.402"),
        **_rows(
            "ur5", WITH_BASELINE, "Non-Monotonic 256.987 144.111 142.960 138.133 140.344 147.358"
        ),
    },
    note="The text (section 6.4.2) adds that RH-TAMP reached 100% success in every run.",
)

TABLE_6 = PaperTable(
    number=6,
    caption="Average total time (s) on Sort Clutter in non-static environments (Husky + UR5)",
    benchmark="sort_clutter/changing",
    metric="mean_total_s",
    lines=(1001, 1009),
    columns=WITH_BASELINE,
    rows=_rows(
        "husky_ur5",
        WITH_BASELINE,
        """
        4 Cylinders 315.275 173.738 166.241 154.194 161.905 171.113
        8 Cylinders 715.598 386.109 399.549 357.371 363.137 372.583
        12 Cylinders 1129.959 817.346 800.315 804.701 787.913 798.108
        """,
    ),
)

TABLE_7 = PaperTable(
    number=7,
    caption="Success rate (%) on Sort Clutter in non-static environments (Husky + UR5)",
    benchmark="sort_clutter/changing",
    metric="success_pct",
    lines=(1026, 1033),
    columns=WITH_BASELINE,
    rows=_rows(
        "husky_ur5",
        WITH_BASELINE,
        """
        4 Cylinders 100.0 100.0 100.0 100.0 100.0 100.0
        8 Cylinders 93.3 100.0 93.3 100.0 100.0 100.0
        12 Cylinders 66.7 86.7 93.3 100.0 93.3 100.0
        """,
    ),
)

TABLES = (TABLE_2, TABLE_3, TABLE_4, TABLE_5, TABLE_6, TABLE_7)


def tables_for(benchmark: str, metric: Metric | None = None) -> list[PaperTable]:
    return [t for t in TABLES if t.benchmark == benchmark and metric in (None, t.metric)]


def row_label(family: str, size: int) -> str:
    """The paper's row label for a scene family and its number of objects."""
    if family in ("clutter_table", "validation"):
        return f"Clutter {size}"
    if family == "non_monotonic":
        return "Non-Monotonic"
    if family == "sort_clutter":
        return f"{size} Cylinders"
    return f"{family} {size}"
