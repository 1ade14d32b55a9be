"""Every examples/python/*_example.py runs to the end (one per module)."""
import glob
import os
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

EXAMPLES = sorted(glob.glob(os.path.join(SOURCE_DIR, "examples", "python", "*_example.py")))


def test_one_example_per_module():
    names = {os.path.basename(p)[:-len("_example.py")] for p in EXAMPLES}
    assert names == {"kinematics", "grasp", "impedance", "ftsense", "softness", "psychophysics", "runtime"}


@pytest.mark.parametrize("path", EXAMPLES, ids=os.path.basename)
def test_example_runs(path):
    p = subprocess.run([sys.executable, path], capture_output=True, text=True, timeout=120, cwd=SOURCE_DIR)
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip()
