# Two commands on a fresh machine: `make demo` and `make test`.
PYTHON ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-stamp
# Headless rendering through EGL (Mesa); override with MUJOCO_GL=osmesa or glfw.
export MUJOCO_GL ?= egl

.PHONY: demo test lint clean

$(STAMP): pyproject.toml Makefile
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	# CPU wheel first: a plain `torch` would pull a multi-GB CUDA build.
	$(BIN)/python -m pip install -q torch==2.13.0
	$(BIN)/python -m pip install -q -e ".[franka,ray,dev]"
	# The browser test of bisail app runs Debian's chromium through Playwright (no browser download).
	test -x /usr/bin/chromium || (apt-get update && apt-get install -y chromium)
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/bisail robot info aloha
	$(BIN)/bisail robot render aloha --out out/aloha.png
	$(BIN)/bisail robot render dual_panda --out out/dual_panda.png
	$(BIN)/bisail prior sample --checkpoint models/aloha-prior --n 32
	$(BIN)/bisail task list
	$(BIN)/bisail task show bowl_shelve --variation vase_in_path --out out/bowl_shelve.png
	$(BIN)/bisail task show bowl_shelve --robot dual_panda --variation vase_in_path --out out/bowl_shelve-dual_panda.png
	$(BIN)/bisail adapt --task bowl_shelve --variation lamp_above --feedback "watch out for the lamp, keep the bowl low" --out out/adapt

# One worker per core, a test file's tests on one worker (its module fixtures built once), one torch
# thread each (tests/conftest.py): about 3 minutes here on 2 cores (README, Development).
test: $(STAMP)
	$(BIN)/python -m pytest -q -n auto --dist loadfile --no-loadscope-reorder

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/mypy

clean:
	rm -rf $(VENV) out
