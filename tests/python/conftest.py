"""Shared fixtures: the repository's data files and the CLI the module is compared with."""
import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"
DATA = REPO / "tests" / "data"


def unpile_binary():
    path = os.environ.get("UNPILE_BINARY")
    if not path:
        pytest.fail("UNPILE_BINARY must name build/bin/unpile (ctest sets it)")
    return path


def run_cli(*args, cwd=None):
    """`unpile ARGS` as a user runs it: returns the finished process (text stdout, stderr)."""
    return subprocess.run([unpile_binary(), *map(str, args)], capture_output=True, text=True, cwd=cwd)


def cli_json(*args):
    """The JSON report of a CLI command that must succeed."""
    done = run_cli(*args)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def without(report, *keys):
    """The report without fields that measure wall time."""
    return {k: v for k, v in report.items() if k not in keys}
