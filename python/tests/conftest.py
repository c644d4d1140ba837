"""Shared fixtures: the repository root and the `ecodrive` CLI, whose
results the package must reproduce."""

import json
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def _cli_path():
    env = os.environ.get("ECODRIVE_BIN")
    if env:
        p = Path(env)
        if not p.is_file():
            raise RuntimeError(f"ECODRIVE_BIN={env} does not exist")
        return p
    p = REPO / "target" / "release" / "ecodrive"
    return p if p.is_file() else None


class Cli:
    """Runs the `ecodrive` binary of this repository."""

    def __init__(self, path):
        self.path = path

    def run(self, *args, check=True):
        r = subprocess.run(
            [str(self.path), *map(str, args)],
            capture_output=True,
            text=True,
            cwd=REPO,
        )
        # 0 ok, 1 checks failed, 3-6 a solve's outcome (`ocp solve`: infeasible,
        # iteration limit, time limit, numerical failure); 2 is a usage or
        # input error.
        if check and r.returncode not in (0, 1, 3, 4, 5, 6):
            raise AssertionError(f"ecodrive {' '.join(map(str, args))} failed: {r.stderr}")
        return r

    def error(self, *args):
        """The message the CLI prints for a failing command (after `error: `)."""
        r = self.run(*args, check=False)
        assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
        i = r.stderr.rfind("error: ")
        assert i >= 0, r.stderr
        msg = r.stderr[i + len("error: "):]
        return msg[:-1] if msg.endswith("\n") else msg

    def json(self, *args):
        return json.loads(self.run(*args).stdout)


@pytest.fixture(scope="session")
def cli():
    p = _cli_path()
    if p is None:
        pytest.skip("the ecodrive CLI is not built (cargo build --release, or set ECODRIVE_BIN)")
    return Cli(p)


@pytest.fixture(scope="session")
def repo():
    return REPO
