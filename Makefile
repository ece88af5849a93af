# Two commands do everything on a fresh machine:
#   make demo   set up .venv (no torch: the simulator and ground tools) and run the demo on the shipped default field
#   make test   set up .venv with the training stack and OpenVINO, lint (ruff, import contracts), run every test
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(VENV)/bin/pip
# The torch / torchvision pair that installs from these machines' local disk (see README, "Torch").
TORCH_PINS ?= torch==2.14.1 torchvision==0.29.1

.PHONY: demo test venv venv-train lint bench clean-venv

$(VENV)/.base: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PIP) install --quiet --upgrade pip
	$(PIP) install --quiet -e '.[sim,ground]'
	touch $@

$(VENV)/.train: $(VENV)/.base
	$(PIP) install --quiet $(TORCH_PINS)
	$(PIP) install --quiet -e '.[sim,ground,train,dev,openvino,cluster]'
	touch $@

venv: $(VENV)/.base
venv-train: $(VENV)/.train

demo: $(VENV)/.base
	$(VENV)/bin/overfomo demo

# ruff format owns the layout (line length 110; long string literals stay as written), ruff check the rules;
# lint-imports checks the import contracts in pyproject.toml ([tool.importlinter]); --no-cache writes nothing.
# pytest-xdist runs one worker per core; --dist loadfile keeps a file's tests (and its module-scoped flights)
# on one worker, so no shared flight is flown twice. Most end-to-end tests wait on sockets and lockstep acks.
test: $(VENV)/.train
	$(VENV)/bin/ruff format --check .
	$(VENV)/bin/ruff check .
	$(VENV)/bin/lint-imports --no-cache
	$(PY) -m pytest -q -n auto --dist loadfile

lint: $(VENV)/.train
	$(VENV)/bin/ruff format --check .
	$(VENV)/bin/ruff check .
	$(VENV)/bin/lint-imports --no-cache

bench: $(VENV)/.train
	for b in benchmarks/*.py; do echo "== $$b"; $(PY) $$b || exit 1; done

clean-venv:
	rm -rf $(VENV)
