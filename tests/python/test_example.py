"""docs/examples/notebook.py runs headless and draws its figure."""

import os
import subprocess
import sys
import unittest

from support import SOURCE, work_dir


class NotebookExample(unittest.TestCase):
    def test_the_notebook_runs_and_writes_its_figure(self):
        out = work_dir() / "notebook"
        env = dict(os.environ, MPLBACKEND="Agg")
        # A smaller roadmap than the paper's keeps the test quick; the code path is the same.
        result = subprocess.run(
            [sys.executable, str(SOURCE / "docs" / "examples" / "notebook.py"), "-o", str(out),
             "--vertices", "1000", "--queries", "30"],
            capture_output=True, text=True, env=env, cwd=work_dir())
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("of the roadmap's length in view", result.stdout)
        self.assertIn("violation_fraction", result.stdout)
        figure = out / "two_weights.png"
        self.assertGreater(figure.stat().st_size, 10000)
        self.assertEqual(figure.read_bytes()[:8], b"\x89PNG\r\n\x1a\n")


if __name__ == "__main__":
    unittest.main()
