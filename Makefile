# Two commands do all the set-up on a fresh machine: `make demo` and `make test`.
# Each creates the virtual environment in .venv when it is missing or pyproject.toml changed.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin

.PHONY: demo test bench lint browser

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip

# The demo needs only the action library and the view (the `robot` and `viewer` extras).
$(VENV)/.demo: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install -q -e '.[robot,viewer]'
	touch $@

# Lint, tests and benchmarks need every extra and the dev tools.
$(VENV)/.installed: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install -q -e '.[dev]'
	touch $@

demo: $(VENV)/.demo
	$(BIN)/masquerade demo $(ARGS)

lint: $(VENV)/.installed
	$(BIN)/ruff check src tests
	$(BIN)/ruff format --check src tests
	$(BIN)/mypy

# The browser tests drive Debian's headless Chromium (never a downloaded browser); root installs it.
browser:
	@[ -x /usr/bin/chromium ] || [ "$$(id -u)" != 0 ] || \
		(apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y chromium)

test: lint browser
	$(BIN)/pytest

bench: $(VENV)/.installed
	$(BIN)/pytest tests --benchmark-enable --benchmark-only -p no:randomly
