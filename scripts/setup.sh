#!/usr/bin/env bash
# Set up a virtual environment in .venv with everything pinned in requirements.txt and the
# package installed in editable mode. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3.11}
command -v "$PY" >/dev/null || PY=python3
"$PY" -c 'import sys; assert sys.version_info[:2] == (3, 11), "ROS 2 Jazzy wheels need Python 3.11"'
[ -x .venv/bin/python ] || "$PY" -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q -r requirements.txt
.venv/bin/python -m pip install -q --no-deps -e .
# Compile the core's numba kernels into their on-disk cache now, so that the first planner,
# worker or test on this clone loads them in milliseconds instead of compiling for seconds.
.venv/bin/python -c 'from spsoipf_ros.core.method.config import PlannerConfig
from spsoipf_ros.core.perception.pipeline import Perception
from spsoipf_ros.core.pilot.warm import warm_up
warm_up(PlannerConfig()); Perception.warm_up()'
