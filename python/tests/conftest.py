"""Shared fixtures of the binding tests: the source tree, the CLI (for C++-result comparisons)."""
import json
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("BIOAWARE_SOURCE_DIR",
                            os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
CLI = os.environ.get("BIOAWARE_CLI", os.path.join(SOURCE_DIR, "build", "bin", "bioaware"))
HAND = os.path.join(SOURCE_DIR, "models", "hands", "the_first_hand.yaml")


def model_path(*parts):
    return os.path.join(SOURCE_DIR, "models", *parts)


def run_cli(*args, stdin=None):
    """`bioaware ARGS... --json`: its one JSON object (the C++ result the bindings must match)."""
    if not os.path.exists(CLI):
        pytest.skip("bioaware CLI not built")
    p = subprocess.run([CLI, *map(str, args)], input=stdin, capture_output=True, text=True, cwd=SOURCE_DIR,
                       timeout=300)
    assert p.returncode == 0, p.stderr
    return json.loads(p.stdout)


@pytest.fixture(scope="session")
def hand():
    import bioaware.kinematics as kin
    return kin.load_hand_model(HAND)
