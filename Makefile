# One command runs the demo, one runs the tests. Both set up .venv first.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin

.PHONY: setup demo test lint unit serve schemas clean images up secrets results browser

$(BIN)/rhtamp: pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e '.[dev]'
	@touch $@

setup: $(BIN)/rhtamp

demo: setup
	$(BIN)/rhtamp solve clutter_table/15/problem_0 --horizon 4

serve: setup
	$(BIN)/rhtamp serve

lint: setup
	$(BIN)/ruff check .
	$(BIN)/mypy proto services clients
	$(BIN)/pytest -q -p no:cacheprovider tests/unit/test_layering.py

test: lint browser
	$(BIN)/pytest

# Debian's chromium, for the browser tests (Playwright drives it; no browser download).
browser:
	@command -v chromium >/dev/null || { apt-get update -qq && apt-get install -y -qq chromium >/dev/null; }

# A result set of docs/results/plan.yaml (all of them without SET), resumable.
results: setup
	$(BIN)/rhtamp bench plan docs/results/plan.yaml $(if $(SET),--set $(SET))

schemas: setup
	$(BIN)/python -m proto.schemas_export

clean:
	rm -rf $(VENV) .cache .pytest_cache .mypy_cache .ruff_cache

images:
	PY=$(PY) bash docker/build-images.sh

# The bus's CA, router certificate and per-service passwords, made here and never
# committed; re-running keeps what exists. HOSTS="a b" adds names the router is dialled by.
secrets: setup
	$(BIN)/python -m services.common.bus_secrets --out .secrets $(foreach h,$(HOSTS),--host $(h))

up: images secrets
	docker-compose up -d
