"""Shared fixtures: where the repository and the airet command line are (set by CTest), and a
fresh knowledge base of the AIR-lab store."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("AIRET_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("AIRET_CLI", str(SOURCE_DIR / "build" / "bin" / "airet"))
AIRLAB = [str(SOURCE_DIR / "ontology"), str(SOURCE_DIR / "worlds" / "airlab")]


def run_cli(*args):
    """Runs `airet ARGS --json` and returns the parsed document (fails the test on exit != 0)."""
    done = subprocess.run([CLI, *args], capture_output=True, text=True, check=False)
    assert done.returncode == 0, f"airet {' '.join(args)} failed: {done.stderr}"
    return json.loads(done.stdout)


@pytest.fixture
def kb():
    import airet
    return airet.KnowledgeBase(AIRLAB)
