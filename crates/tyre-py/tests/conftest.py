"""Shared fixtures: the `tyre` command line (to compare with) and JSON comparison."""

import json
import math
import os
import subprocess
from pathlib import Path

import pytest

#: The repository root (crates/tyre-py/tests/ → ../../..).
REPO = Path(__file__).resolve().parents[3]

#: Relative tolerance of "equal to the CLI's JSON" (issue 16): both sides run the same library
#: code, so the numbers agree to the last bit in practice; 1e-12 allows a different rounding of
#: a build at another optimisation level without hiding a real difference.
REL_TOL = 1e-12


@pytest.fixture(scope="session")
def tyre_cli():
    """A function running the `tyre` binary with the given arguments and returning
    (exit status, stdout, stderr). The binary is $TYRE_BIN (set by .ci/run), else built with
    cargo from this repository."""
    exe = os.environ.get("TYRE_BIN")
    if not exe:
        subprocess.run(["cargo", "build", "-q", "-p", "tyre-cli", "--locked"], cwd=REPO, check=True)
        meta = subprocess.run(
            ["cargo", "metadata", "--format-version", "1", "--no-deps"],
            cwd=REPO, check=True, capture_output=True, text=True,
        )
        exe = str(Path(json.loads(meta.stdout)["target_directory"]) / "debug" / "tyre")

    def run(*args):
        p = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
        return p.returncode, p.stdout, p.stderr

    return run


@pytest.fixture(scope="session")
def cli_json(tyre_cli):
    """The JSON document the CLI prints for the given arguments (which must succeed)."""

    def run(*args):
        status, out, err = tyre_cli(*args)
        assert status == 0, err
        return json.loads(out)

    return run


def assert_same(a, b, path="$"):
    """Recursive equality of two JSON-like values, floats to REL_TOL (ints and floats compare
    as numbers; NaN never appears: JSON writes it as null)."""
    if isinstance(a, bool) or isinstance(b, bool) or a is None or b is None or isinstance(a, str):
        assert a == b, f"{path}: {a!r} != {b!r}"
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)):
        assert math.isclose(a, b, rel_tol=REL_TOL, abs_tol=0.0), f"{path}: {a!r} != {b!r}"
    elif isinstance(a, dict):
        assert isinstance(b, dict), f"{path}: {type(b)}"
        assert list(a) == list(b) or sorted(a) == sorted(b), f"{path}: keys {sorted(a)} != {sorted(b)}"
        for k in a:
            assert_same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), f"{path}: lengths differ"
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same(x, y, f"{path}[{i}]")
    else:
        raise AssertionError(f"{path}: unexpected {type(a)}")
