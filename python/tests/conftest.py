"""Shared fixtures: the default robot, and the built CLI to compare with (its path in $SLENDER_CLI,
set by python/CMakeLists.txt)."""
import json
import os
import subprocess

import pytest

import slender


@pytest.fixture(scope="session")
def robot():
    return slender.load_robot()


class Cli:
    """Runs the built `slender` command and returns what it wrote."""

    def __init__(self, path):
        self.path = path

    def run(self, *args):
        return subprocess.run([self.path, *args], capture_output=True, text=True, check=False)

    def json(self, *args):
        done = self.run(*args, "--json")
        assert done.returncode in (0, 1), done.stderr
        return json.loads(done.stdout)

    def error(self, *args):
        """The message of a refused request: exit code 2, stderr 'slender: [error: ]MESSAGE'."""
        done = self.run(*args)
        assert done.returncode == 2, (done.returncode, done.stdout, done.stderr)
        first = done.stderr.splitlines()[0]
        for prefix in ("slender: error: ", "slender: "):
            if first.startswith(prefix):
                return first[len(prefix):]
        raise AssertionError(f"unexpected stderr: {done.stderr!r}")


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("SLENDER_CLI", "")
    if not path or not os.path.exists(path):
        pytest.fail("SLENDER_CLI must name the built slender command (ctest sets it)")
    return Cli(path)
