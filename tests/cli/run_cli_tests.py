#!/usr/bin/python3
"""Runs tests/cli/test_*.py against the built CLI: run_cli_tests.py BIN SOURCE_DIR [FILE].

With FILE (a test_*.py name) only that file runs: CTest has one entry per file.

Each test module reads the binary path and the source tree from the environment
(BIOAWARE_BIN, BIOAWARE_SRC) through clitest.py.
"""
import os
import sys
import unittest

if __name__ == "__main__":
    os.environ["BIOAWARE_BIN"] = os.path.abspath(sys.argv[1])
    os.environ["BIOAWARE_SRC"] = os.path.abspath(sys.argv[2])
    here = os.path.dirname(os.path.abspath(__file__))
    sys.path.insert(0, here)
    suite = unittest.defaultTestLoader.discover(here, pattern=sys.argv[3] if len(sys.argv) > 3 else "test_*.py")
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    sys.exit(0 if result.wasSuccessful() else 1)
