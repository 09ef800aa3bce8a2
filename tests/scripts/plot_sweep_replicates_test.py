#!/usr/bin/python3
"""scripts/plot_sweep.py on a pooled runs.csv of replicates (`privmap run` with `replicates:`):
each roadmap's mean is what the rows of that roadmap seed average to, one diamond per roadmap
is drawn beside each violin, and a sweep without replicate columns draws none."""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

SCRIPTS = Path(__file__).resolve().parents[2] / "scripts"
sys.path.insert(0, str(SCRIPTS))

import matplotlib  # noqa: E402

matplotlib.use("Agg")

from plotting.sweep_data import load_study, roadmap_count, roadmap_means  # noqa: E402
from plotting.sweep_figure import build_figure, solved_text  # noqa: E402

WEIGHTS = (1, 5, -2)


def write_pooled(folder: Path, roadmaps: int, replicate_columns: bool = True) -> dict:
    """A pooled runs.csv: roadmap r shifts every violation fraction by 0.1 r; returns the
    expected per-roadmap means of w = -2."""
    folder.mkdir(parents=True)
    head = "roadmap_seed,query_seed," if replicate_columns else ""
    rows = [head + "query,weight,solved,violation_fraction,length,length_ratio"]
    expected: dict[int, list[float]] = {}
    for roadmap in range(1, roadmaps + 1):
        for query_seed in (1, 2):
            for query in range(5):
                for weight in WEIGHTS:
                    fraction = 0.1 * roadmap + 0.02 * query + 0.3 * (weight < 0)
                    seeds = f"{roadmap},{query_seed}," if replicate_columns else ""
                    rows.append(f"{seeds}{query},{weight},1,{fraction},{2 + 0.1 * query},1")
                    if weight == -2:
                        expected.setdefault(roadmap, []).append(fraction)
    (folder / "runs.csv").write_text("\n".join(rows) + "\n")
    return {r: sum(v) / len(v) for r, v in expected.items()}


def diamonds(fig) -> int:
    """How many per-roadmap dots the figure's axes hold."""
    return sum(len(collection.get_offsets()) for ax in fig.axes for collection in ax.collections
               if collection.get_paths() and hasattr(collection, "get_offsets")
               and type(collection).__name__ == "PathCollection")


class PlotSweepReplicates(unittest.TestCase):
    def setUp(self) -> None:
        self.tmp = tempfile.TemporaryDirectory()
        self.root = Path(self.tmp.name)

    def tearDown(self) -> None:
        self.tmp.cleanup()

    def test_per_roadmap_means_are_the_roadmaps_own(self) -> None:
        expected = write_pooled(self.root / "pool", 4)
        study = load_study(str(self.root / "pool"), "pool", False)
        self.assertEqual(roadmap_count(study.runs), 4)
        means = roadmap_means(study.runs, -2.0, "violation_fraction")
        self.assertEqual(len(means), 4)
        for got, want in zip(means, [expected[r] for r in sorted(expected)]):
            self.assertAlmostEqual(got, want, places=12)

    def test_figure_draws_one_diamond_per_roadmap_and_weight(self) -> None:
        write_pooled(self.root / "pool", 3)
        fig = build_figure([load_study(str(self.root / "pool"), "pool", False)], None)
        # 3 roadmaps x 3 weights x 2 panels.
        self.assertEqual(diamonds(fig), 18)
        labels = [t.get_text() for legend in fig.legends for t in legend.get_texts()]
        self.assertIn("mean of one roadmap (3 seeds)", labels)

    def test_a_plain_sweep_draws_none(self) -> None:
        write_pooled(self.root / "plain", 2, replicate_columns=False)
        study = load_study(str(self.root / "plain"), "plain", False)
        self.assertEqual(roadmap_count(study.runs), 1)
        self.assertEqual(diamonds(build_figure([study], None)), 0)

    def test_solved_counts_of_pooled_replicates_fit_their_tick(self) -> None:
        self.assertEqual(solved_text(97, 100), "97/100")
        self.assertEqual(solved_text(1499, 1500), "99.9%")  # never rounds up to 100%
        self.assertEqual(solved_text(1200, 1500), "80.0%")

    def test_the_command_line_writes_the_figure(self) -> None:
        write_pooled(self.root / "pool", 2)
        out = self.root / "figure"
        result = subprocess.run(["/usr/bin/python3", str(SCRIPTS / "plot_sweep.py"),
                                 str(self.root / "pool"), "-o", str(out)],
                                capture_output=True, text=True, check=False,
                                env=dict(os.environ, SOURCE_DATE_EPOCH="0"))
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue((self.root / "figure.png").stat().st_size > 0)


if __name__ == "__main__":
    unittest.main()
