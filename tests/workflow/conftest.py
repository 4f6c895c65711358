"""Shared fixtures for the workflow tests: paths, the schema, synthetic runs."""
import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

SCHEMA = ROOT / "workflow" / "schemas" / "study.schema.yaml"


@pytest.fixture
def root():
    return ROOT


@pytest.fixture
def schema():
    return SCHEMA


def pytest_sessionfinish(session, exitstatus):
    """Where FINEPACK_SKIP_RETURN_CODE is set (ctest's SKIP_RETURN_CODE, tests/workflow/
    CMakeLists.txt), a pytest run whose tests were all skipped exits with that code, so that ctest
    reports the test as skipped rather than passed."""
    code = os.environ.get("FINEPACK_SKIP_RETURN_CODE")
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    if not code or exitstatus != 0 or reporter is None:
        return
    stats = reporter.stats
    if stats.get("skipped") and not stats.get("passed"):
        session.exitstatus = int(code)
