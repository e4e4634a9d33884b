# Set-up lives here so a bare machine (and CI) can run everything.
# .venv      : Python 3.13 + bpy 5.3 (the newest supported Blender)
# .venv-4.2  : Python 3.11 + bpy 4.2 LTS (the oldest, blender_version_min)
PYENV_ROOT ?= $(HOME)/.pyenv
PY313 ?= $(PYENV_ROOT)/versions/3.13.0/bin/python
PY311 ?= $(PYENV_ROOT)/versions/3.11.7/bin/python
BPY_NEW ?= 5.3.0
BPY_OLD ?= 4.2.23
DEPS = numpy pillow pytest hypothesis

.PHONY: demo test test-new test-old bench build venvs clean gallery

demo: .venv/.ready
	.venv/bin/charcoal demo --out out/demo

test: test-new test-old

test-new: .venv/.ready
	.venv/bin/python -m pytest -q

test-old: .venv-4.2/.ready
	.venv-4.2/bin/python -m pytest -q

bench: .venv/.ready
	.venv/bin/python -m tests.bench.run --out out/bench.json

venvs: .venv/.ready .venv-4.2/.ready

.venv/.ready: pyproject.toml Makefile
	test -x .venv/bin/python || $(PY313) -m venv .venv
	.venv/bin/python -m pip install -q --upgrade pip
	.venv/bin/python -m pip install -q bpy==$(BPY_NEW) $(DEPS)
	.venv/bin/python -m pip install -q --no-deps -e .
	touch $@

.venv-4.2/.ready: pyproject.toml Makefile
	test -x .venv-4.2/bin/python || $(PY311) -m venv .venv-4.2
	.venv-4.2/bin/python -m pip install -q --upgrade pip
	.venv-4.2/bin/python -m pip install -q bpy==$(BPY_OLD) $(DEPS)
	.venv-4.2/bin/python -m pip install -q --no-deps -e .
	touch $@

clean:
	rm -rf .venv .venv-4.2 out build *.egg-info

gallery: .venv/.ready
	.venv/bin/charcoal gallery --out docs --models ../shared/models

build: .venv/.ready
	BLENDER_USER_RESOURCES=$$(mktemp -d) .venv/bin/charcoal build --out dist
