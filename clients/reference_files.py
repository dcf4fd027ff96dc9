"""Reading the RH-TAMP authors' benchmark files (YAML): poses as number lists, entries
with a pose and a frame, values rounded to what the files can mean."""

from __future__ import annotations

# The benchmarks' cylinders (every family of the reference instances), metres.
CYL_RADIUS = 0.015
CYL_HEIGHT = 0.20


def rounded(v: float) -> float:
    return round(v, 6)


def xyz_of(value: object, field: str, n: int) -> tuple[float, ...]:
    if not isinstance(value, list) or len(value) < n:
        raise ValueError(f"{field}: expected a list of at least {n} numbers, got {value!r}")
    try:
        return tuple(float(v) for v in value[:n])
    except (TypeError, ValueError):
        raise ValueError(f"{field}: expected numbers, got {value!r}") from None


def entry_of(data: dict[str, object], key: str, frame: str | None) -> dict[str, object]:
    entry = data.get(key)
    if not isinstance(entry, dict) or "pose" not in entry:
        raise ValueError(f"{key}: missing, or without a pose")
    if frame is not None and entry.get("frame_id") != frame:
        raise ValueError(f"{key}.frame_id: expected {frame!r}, got {entry.get('frame_id')!r}")
    return entry
