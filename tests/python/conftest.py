"""Shared settings of the Python API tests (run by ctest: tests/CMakeLists.txt sets the paths)."""
import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("STARLING_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


def scenario(name="intersection"):
    return str(SOURCE_DIR / "sumo_scenarios" / name)


# A small, quick intersection: 8 agents, respawning for 40 steps, cut at 150.
SMALL = dict(agents=8, horizon=40, hard_stop=150, max_agent_steps=120, seed=3)


@pytest.fixture
def tmp_db(tmp_path):
    return str(tmp_path / "py.sqlite")
