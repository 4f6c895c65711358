"""Shared fixtures for the workflow tests: paths, the schema, synthetic runs."""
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
