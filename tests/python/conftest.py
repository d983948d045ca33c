"""Shared fixtures of the Python module's tests: the CLI next to the module, data files."""
import os
import pathlib
import subprocess

import pytest

CLI = os.environ.get("FBA_CLI", "")
SOURCE_DIR = pathlib.Path(os.environ.get("FBA_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SHARED_DIR = pathlib.Path(os.environ.get("FBA_SHARED_DIR", SOURCE_DIR.parent / "shared"))


def run_cli(*args, stdin=None):
    """Runs the fba CLI; returns its stdout bytes, failing the test on a non-zero exit."""
    if not CLI:
        pytest.skip("FBA_CLI is not set (ctest sets it)")
    done = subprocess.run([CLI, *map(str, args)], input=stdin, capture_output=True, check=False)
    assert done.returncode == 0, done.stderr.decode(errors="replace")
    return done.stdout


@pytest.fixture(scope="session")
def mixed_fap(tmp_path_factory):
    """The built-in mixed timeline as `fba synth --mixed` writes it (200 frames, 19 FAPs)."""
    path = tmp_path_factory.mktemp("mixed") / "mixed.fap"
    run_cli("synth", "--mixed", "-o", path)
    return path


def corpus_faps():
    folder = SHARED_DIR / "corpus" / "fap" / "xface"
    return sorted(folder.glob("*.fap"))[:2] if folder.is_dir() else []
