# The two commands of the README: `make demo` and `make test`.
# Both install from the lock (constraints/lock.txt: exact versions that pass); `make lock` refreshes it.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
LOCK   := constraints/lock.txt
ALT    := constraints/pyopengl-3.1.txt

.PHONY: demo test bench install lock clean

$(PY):
	$(PYTHON) -m venv $(VENV)

$(STAMP): $(PY) pyproject.toml $(LOCK) $(ALT)
	$(PY) -m pip install --quiet --disable-pip-version-check -c $(LOCK) pip
	$(PY) -m pip install --quiet -c $(LOCK) -e '.[test]'
	rm -rf $(VENV)/pyopengl-3.1
	$(PY) -m pip install --quiet --no-deps --target $(VENV)/pyopengl-3.1 -r $(ALT)
	touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(PY) examples/solar_system.py
	$(PY) examples/solar_system_animated.py

test: $(STAMP)
	$(PY) -m pytest -q

bench: $(STAMP)
	$(PY) benchmarks/bench_core.py
	$(PY) benchmarks/bench_render.py
	$(PY) benchmarks/bench_geometry.py
	$(PY) benchmarks/bench_lighting.py
	$(PY) benchmarks/bench_mesh_cache.py
	$(PY) benchmarks/bench_behaviors.py
	$(PY) benchmarks/bench_loaders.py
	$(PY) benchmarks/bench_compile.py

# Re-resolve the newest releases pyproject.toml allows, run the suite on them, and write the lock only if it passes.
lock:
	tools/refresh_lock.sh

clean:
	rm -rf $(VENV) .venv-newest build *.egg-info
