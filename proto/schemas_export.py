"""Export the JSON Schema of every registered message to proto/schemas/.

Run `python -m proto.schemas_export` after changing a model; a test fails while the
committed files differ from the models.
"""

from __future__ import annotations

import json
from pathlib import Path

from proto.keys import EVENT_TYPE, FRAME_TYPE, METHODS, schema_name
from proto.messages import Message
from proto.runs import RunRecord, RunRequest, RunResult
from proto.scene import Scene

SCHEMA_DIR = Path(__file__).with_name("schemas")


def exported_models() -> list[type[Message] | type[Scene]]:
    models: dict[str, type[Message] | type[Scene]] = {"Scene": Scene}
    for methods in METHODS.values():
        for m in methods.values():
            models[m.request.__name__] = m.request
            models[m.reply.__name__] = m.reply
    for extra in (EVENT_TYPE, FRAME_TYPE, RunRequest, RunResult, RunRecord):
        models[extra.__name__] = extra
    return [models[k] for k in sorted(models)]


def render() -> dict[str, str]:
    out = {}
    for model in exported_models():
        schema = model.model_json_schema()
        schema["$id"] = schema_name(model)
        out[f"{model.__name__}.json"] = json.dumps(schema, indent=2, sort_keys=True) + "\n"
    return out


def main() -> None:
    SCHEMA_DIR.mkdir(exist_ok=True)
    for old in SCHEMA_DIR.glob("*.json"):
        old.unlink()
    for name, text in render().items():
        (SCHEMA_DIR / name).write_text(text)
    print(f"wrote {len(list(SCHEMA_DIR.glob('*.json')))} schemas to {SCHEMA_DIR}")


if __name__ == "__main__":
    main()
