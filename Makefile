PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: install test lint bench serve migrate static static-check clean

install: $(STAMP)

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --upgrade pip
	$(BIN)/pip install -e '.[service,test,plots,docs,client,cluster,postgres]'
	touch $(STAMP)

lint: install
	$(BIN)/ruff check vhks service alembic tests benchmarks

# the documentation site: --strict fails on a broken link or docstring reference
docs: install
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict --site-dir build/site

test: install lint docs
	$(BIN)/pytest -q

bench: install
	$(BIN)/python benchmarks/bench_core.py
	$(BIN)/python benchmarks/bench_isometry.py
	$(BIN)/python benchmarks/bench_solids.py
	$(BIN)/python benchmarks/bench_service.py
	$(BIN)/python benchmarks/bench_hostile.py

migrate: install
	$(BIN)/alembic upgrade head

# the service on 127.0.0.1:8000, SQLite at ./var/vhks.db, meshes under ./var/blobs
serve: migrate
	$(BIN)/vhks serve

# the search page's script: web/src + three.js bundled into service/static/app.js
static:
	cd web && npm ci --no-audit --no-fund && npm run build

# CI: the committed bundle is what `make static` builds from web/src
static-check: static
	git diff --exit-code --stat -- service/static

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache .ruff_cache
