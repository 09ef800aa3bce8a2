"""A sweep (and fronts) from Python equal `privmap sweep` (`privmap front`) on the same files."""

import io
import json
import math
import unittest

import numpy as np

from support import PrivmapTestCase, privmap, tiny_files, work_dir

WEIGHTS = [1, 2, 5, 10, -2, -5, -10]


class SweepLikeTheCommandLine(PrivmapTestCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        scene_file, roadmap_file, labels_file = tiny_files()
        cls.cli_folder = work_dir() / "sweep"
        if not cls.cli_folder.exists():
            privmap("sweep", "--scene", scene_file, "--roadmap", roadmap_file, "--labels",
                    labels_file, "--queries", 20, "--seed", 3, "-o", cls.cli_folder)
        p = cls.privmap
        cls.scene = p.Scene.load(scene_file)
        cls.roadmap = p.Roadmap.load(roadmap_file)
        cls.labels = p.Labels.load(labels_file, cls.roadmap)
        cls.sweep = p.sweep(cls.scene, cls.roadmap, cls.labels, weights=WEIGHTS, queries=20,
                            seed=3, threads=1)

    def test_runs_csv_is_the_same_bytes(self):
        cli = (self.cli_folder / "runs.csv").read_text()
        self.assertEqual(self.sweep.runs_csv(), cli)
        self.assertEqual(cli.count("\n"), 1 + 20 * len(WEIGHTS))

    def test_runs_columns_equal_the_csv_values(self):
        import pandas as pd

        frame = pd.DataFrame(self.sweep.runs)
        cli = pd.read_csv(self.cli_folder / "runs.csv")
        self.assertEqual(list(frame.columns), list(cli.columns))
        frame["solved"] = frame["solved"].astype(int)
        pd.testing.assert_frame_equal(frame, cli, check_dtype=False)
        self.assertGreater(frame["solved"].sum(), 0)
        self.assertEqual(self.sweep.solved, frame["solved"].sum())

    def test_summary_equals_summary_json(self):
        cli = json.loads((self.cli_folder / "summary.json").read_text())
        self.assertEqual(self.sweep.summary, cli)

    def test_paths_start_and_end_at_their_query(self):
        queries = self.sweep.queries
        drawn = self.privmap.draw_queries(self.scene, self.roadmap, self.labels, queries=20,
                                          seed=3)
        np.testing.assert_array_equal(drawn["start"], queries["start"])
        np.testing.assert_array_equal(drawn["goal"], queries["goal"])
        runs = self.sweep.runs
        row = int(np.flatnonzero(runs["solved"])[0])
        q, w = int(runs["query"][row]), float(runs["weight"][row])
        path = self.sweep.path(q, w)
        np.testing.assert_array_equal(path[0], queries["start"][q])
        np.testing.assert_array_equal(path[-1], queries["goal"][q])
        self.assertEqual(len(path), runs["path_vertices"][row] + 2)
        length = np.linalg.norm(np.diff(path, axis=0), axis=1).sum()
        self.assertTrue(math.isclose(length, runs["length"][row], rel_tol=1e-9))


class FrontsLikeTheCommandLine(PrivmapTestCase):
    def test_fronts_csv_and_summary_equal_privmap_front(self):
        scene_file, roadmap_file, labels_file = tiny_files()
        folder = work_dir() / "front"
        privmap("front", "--scene", scene_file, "--roadmap", roadmap_file, "--labels",
                labels_file, "--queries", 10, "--full", "--budgets", "1.1,1.5", "-o", folder)
        p = self.privmap
        roadmap = p.Roadmap.load(roadmap_file)
        fronts = p.fronts(p.Scene.load(scene_file), roadmap, p.Labels.load(labels_file, roadmap),
                          queries=10, full=True, budgets=[1.1, 1.5])
        self.assertEqual(fronts.fronts_csv(), (folder / "fronts.csv").read_text())
        self.assertEqual(fronts.budgets_csv(), (folder / "budgets.csv").read_text())
        self.assertEqual(fronts.summary, json.loads((folder / "summary.json").read_text()))
        self.assertGreater(fronts.solved, 0)


if __name__ == "__main__":
    unittest.main()
