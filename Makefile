PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: install test lint bench clean

install: $(STAMP)

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --upgrade pip
	$(BIN)/pip install -e '.[test]'
	touch $(STAMP)

lint: install
	$(BIN)/ruff check vhks tests benchmarks

test: install lint
	$(BIN)/pytest -q

bench: install
	$(BIN)/python benchmarks/bench_core.py
	$(BIN)/python benchmarks/bench_isometry.py

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache .ruff_cache
