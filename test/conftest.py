import pathlib
import signal

import pytest

SCENARIOS = pathlib.Path(__file__).resolve().parents[1] / 'scenarios'

if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    # Started in the background by a non-interactive shell (as CI or nohup may start the
    # suite), SIGINT is ignored, and every process the tests start inherits that through
    # exec: the tests of what Ctrl-C does would then pass or fail by how pytest was
    # started. Restored here, before any test starts a process, as a terminal has it.
    signal.signal(signal.SIGINT, signal.default_int_handler)


@pytest.fixture
def scenario_dir():
    return SCENARIOS
