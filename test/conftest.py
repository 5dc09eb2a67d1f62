import pathlib

import pytest

SCENARIOS = pathlib.Path(__file__).resolve().parents[1] / 'scenarios'


@pytest.fixture
def scenario_dir():
    return SCENARIOS
