"""The code base passes the linter (ruff, configured in ruff.toml)."""
import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]


def test_ruff_clean():
    ruff = shutil.which('ruff') or str(pathlib.Path(sys.executable).parent / 'ruff')
    if not pathlib.Path(ruff).exists():
        pytest.fail('ruff is not installed (it is in requirements.txt)')
    result = subprocess.run([ruff, 'check', str(ROOT)], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
