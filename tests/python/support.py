"""What the module's tests share: the privmap executable, the tiny test scene, and a roadmap
with its labels built by the command line once per test process."""

import atexit
import functools
import os
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

SOURCE = Path(os.environ.get("PRIVMAP_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("PRIVMAP_CLI", str(SOURCE / "build" / "privmap"))
TINY_SCENE = SOURCE / "tests" / "data" / "tiny_scene.yaml"
TINY_GROUP = "arm"


def privmap(*args, check=True):
    """Runs the privmap command; returns the completed process (text output)."""
    result = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and result.returncode != 0:
        raise AssertionError(f"privmap {' '.join(map(str, args))} failed: {result.stderr}")
    return result


def cli_error(*args):
    """The one-line message of a refused command, without its 'privmap: error: ' prefix."""
    result = privmap(*args, check=False)
    assert result.returncode != 0, "the command succeeded"
    line = result.stderr.strip()
    prefix = "privmap: error: "
    assert line.startswith(prefix) and "\n" not in line, line
    return line[len(prefix):]


@functools.lru_cache(maxsize=None)
def work_dir():
    """A temporary folder for the whole test process, removed when it exits."""
    folder = Path(tempfile.mkdtemp(prefix="privmap-python-"))
    atexit.register(shutil.rmtree, folder, ignore_errors=True)
    return folder


@functools.lru_cache(maxsize=None)
def tiny_files(vertices=300, model="rays"):
    """(scene, roadmap file, label file) of the tiny scene, built by the command line."""
    folder = work_dir()
    roadmap = folder / f"tiny_{vertices}.roadmap"
    labels = folder / f"tiny_{vertices}_{model}.labels"
    if not roadmap.exists():
        privmap("roadmap", "--scene", TINY_SCENE, "--group", TINY_GROUP, "--vertices", vertices,
                "--quiet", "-o", roadmap)
    if not labels.exists():
        privmap("label", "--scene", TINY_SCENE, "--roadmap", roadmap, "--model", model,
                "--quiet", "-o", labels)
    return TINY_SCENE, roadmap, labels


class PrivmapTestCase(unittest.TestCase):
    """Loads the module the way a user does."""

    @classmethod
    def setUpClass(cls):
        import privmap  # noqa: the build's python/ folder, from PYTHONPATH

        cls.privmap = privmap
