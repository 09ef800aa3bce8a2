#!/usr/bin/python3
"""scripts/plot_batch.py: the figures it draws in one process are the bytes the scripts draw
alone, a failing job costs only itself, the results come in job order and appear whole, and a
job list that is not one is refused with one line."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

SCRIPTS = Path(__file__).resolve().parents[2] / "scripts"
PYTHON = "/usr/bin/python3"


def write_sweep(folder: Path, shift: float) -> Path:
    """A small sweep folder as `privmap sweep` writes one (the columns the plots read)."""
    folder.mkdir(parents=True)
    rows = ["query,weight,solved,violation_fraction,length,length_ratio"]
    for query in range(6):
        for weight in (1, 5, -5):
            fraction = min(1.0, max(0.0, 0.3 + shift + 0.1 * query * (weight < 0) - 0.04 * query))
            rows.append(f"{query},{weight},1,{fraction},{2 + 0.1 * query + 0.2 * (weight != 1)},1")
    (folder / "runs.csv").write_text("\n".join(rows) + "\n")
    return folder


def run(*args: str) -> subprocess.CompletedProcess:
    # A fixed date, or matplotlib stamps each PDF with the time it was written.
    env = dict(os.environ, SOURCE_DATE_EPOCH="0")
    return subprocess.run([PYTHON, *args], capture_output=True, text=True, check=False, env=env)


class PlotBatch(unittest.TestCase):
    def setUp(self) -> None:
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = Path(self.tmp.name)

    def tearDown(self) -> None:
        self.tmp.cleanup()

    def batch(self, jobs: list, workers: int = 1) -> tuple[subprocess.CompletedProcess, list]:
        jobs_file, results_file = self.dir / "jobs.json", self.dir / "results.json"
        jobs_file.write_text(json.dumps(jobs))
        results_file.unlink(missing_ok=True)
        done = run(str(SCRIPTS / "plot_batch.py"), str(jobs_file), str(results_file),
                   "--workers", str(workers))
        results = json.loads(results_file.read_text()) if results_file.exists() else []
        return done, results

    def test_same_bytes_as_alone_and_a_failure_costs_only_itself(self) -> None:
        a, b = write_sweep(self.dir / "a", 0.0), write_sweep(self.dir / "b", 0.2)
        alone = run(str(SCRIPTS / "plot_sweep.py"), str(a), str(b), "--labels", "A", "B", "-o",
                    str(self.dir / "alone_ab"))
        self.assertEqual(alone.returncode, 0, alone.stderr)
        for workers in (1, 2):
            with self.subTest(workers=workers):
                out = self.dir / f"w{workers}"
                jobs = [
                    {"script": "plot_sweep.py", "args": [str(a), "-o", str(out / "fig_a")]},
                    {"script": "plot_sweep.py", "args": [str(self.dir / "missing"), "-o",
                                                         str(out / "fig_missing")]},
                    {"script": "plot_sweep.py", "args": [str(a), str(b), "--labels", "A", "B",
                                                         "-o", str(out / "fig_ab")]},
                    {"script": "plot_sweep.py", "args": ["--no-such-option"]},
                ]
                done, results = self.batch(jobs, workers)
                self.assertEqual(done.returncode, 0, done.stderr)
                self.assertEqual([r["status"] for r in results], [0, 1, 0, 2])
                self.assertTrue(all(r["seconds"] >= 0 for r in results))
                self.assertIn("plot_sweep.py: error:", done.stderr)
                self.assertFalse((out / "fig_missing.png").exists())
                for ext in (".png", ".pdf"):
                    self.assertEqual((out / ("fig_ab" + ext)).read_bytes(),
                                     (self.dir / ("alone_ab" + ext)).read_bytes(), ext)
        self.assertEqual(sorted(p.name for p in self.dir.glob("*.partial")), [])

    def test_a_job_list_that_is_not_one_is_refused(self) -> None:
        for jobs in ({"script": "plot_sweep.py"}, [{"script": "../setup", "args": []}],
                     [{"script": "plot_sweep.py", "args": [1]}]):
            done, results = self.batch(jobs)
            self.assertEqual(done.returncode, 1)
            self.assertEqual(results, [])
            lines = done.stderr.strip().splitlines()
            self.assertEqual(len(lines), 1, done.stderr)
            self.assertIn("jobs.json", lines[0])


if __name__ == "__main__":
    unittest.main()
