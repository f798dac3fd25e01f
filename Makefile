# The course's commands.  Only Python (>= 3.10) and make are needed: every
# target creates the virtual environment .venv on first use.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: help setup lab test unit notebooks lint execute bench clean

help:
	@echo "make lab        open the course in JupyterLab (sets everything up on first use)"
	@echo "make test       lint, unit tests and strict nbval over every notebook"
	@echo "make execute    re-execute the notebooks in place (refresh committed outputs)"
	@echo "make bench      run the performance comparison (benchmarks/bench.py)"
	@echo "make clean      remove the virtual environment and build products"

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[test,lab,dev]"
	# Build matplotlib's font cache now, not in the first notebook cell
	# (its one-off message would otherwise be an unexpected output).
	cd notebooks && MPLBACKEND=agg ../$(BIN)/python -c "import matplotlib.pyplot"
	touch $(STAMP)

setup: $(STAMP)

lab: setup
	$(BIN)/jupyter lab notebooks/00-start-here.ipynb

lint: setup
	$(BIN)/ruff check src tests benchmarks tools notebooks

unit: setup
	$(BIN)/python -m pytest tests

notebooks: setup
	$(BIN)/python -m pytest notebooks

test: lint
	$(BIN)/python -m pytest

execute: setup
	$(BIN)/python tools/execute_notebooks.py $(NOTEBOOKS)

bench: setup
	$(BIN)/python benchmarks/bench.py

clean:
	rm -rf $(VENV) build lecture/build lecture/node_modules
