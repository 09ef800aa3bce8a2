"""audit() equals `privmap audit --json`; run_experiment() runs an experiment as `privmap run`."""

import json
import shutil
import unittest

import numpy as np

from support import TINY_SCENE, PrivmapTestCase, privmap, tiny_files, work_dir


class AuditLikeTheCommandLine(PrivmapTestCase):
    def test_a_sweep_path_audited_against_its_roadmap(self):
        p = self.privmap
        scene_file, roadmap_file, labels_file = tiny_files()
        scene = p.Scene.load(scene_file)
        roadmap = p.Roadmap.load(roadmap_file)
        labels = p.Labels.load(labels_file, roadmap)
        s = p.sweep(scene, roadmap, labels, weights=[-5], queries=5, seed=2)
        runs = s.runs
        q = int(np.flatnonzero(runs["solved"])[0])
        path = s.path(q, -5)

        trajectory = work_dir() / "trajectory.csv"
        rows = [",".join(roadmap.joints)] + [",".join(repr(float(x)) for x in row) for row in path]
        trajectory.write_text("\n".join(rows) + "\n")
        cli = json.loads(privmap("audit", "--scene", scene_file, "--roadmap", roadmap_file,
                                 "--labels", labels_file, "--trajectory", trajectory,
                                 "--json").stdout)

        result = p.audit(scene, path, roadmap=roadmap, labels=labels, name=str(trajectory))
        summary = result.pop("summary")
        self.assertEqual(result, cli)
        self.assertIn("waypoints", summary)
        # The path along roadmap edges is measured as the sweep measured it.
        self.assertAlmostEqual(result["length"], runs["length"][q], places=9)

    def test_out_of_bounds_waypoints_name_the_joint(self):
        p = self.privmap
        scene = p.Scene.load(TINY_SCENE)
        with self.assertRaisesRegex(p.InputError, r"^t: waypoint 1: joint '.*': the value "):
            p.audit(scene, [[0.0, 0.0], [100.0, 0.0]], group="arm", name="t")
        with self.assertRaisesRegex(p.InputError, r"at least 2 waypoints"):
            p.audit(scene, [[0.0, 0.0]], group="arm")


class ExperimentLikeTheCommandLine(PrivmapTestCase):
    def test_a_miniature_experiment_runs_and_then_is_cached(self):
        folder = work_dir() / "experiment"
        folder.mkdir()
        for name in ("two_link.yaml", "two_link.urdf"):
            shutil.copy(TINY_SCENE.parent / name, folder / name)
        shutil.copy(TINY_SCENE, folder / "tiny.yaml")
        experiment = folder / "mini.yaml"
        experiment.write_text("name: mini\n"
                              "defaults: {queries: 5, roadmap: {vertices: 60}}\n"
                              "studies:\n"
                              "  - {name: arm_cone, scene: tiny.yaml, group: arm,\n"
                              "     weights: [1, 2, -2], labels: {model: analytic}}\n")
        first = self.privmap.run_experiment(experiment, output=folder / "out", plots=False)
        self.assertEqual(first["studies"], 1)
        self.assertEqual(first["stages_cached"], 0)
        self.assertGreater(first["stages_run"], 0)
        self.assertEqual(first["run"]["experiment_name"], "mini")
        self.assertTrue((folder / "out" / "studies" / "arm_cone" / "runs.csv").exists())
        again = self.privmap.run_experiment(experiment, output=folder / "out", plots=False)
        self.assertEqual(again["stages_run"], 0)
        self.assertEqual(again["stages_cached"], first["stages_run"])

    def test_a_bad_experiment_file(self):
        bad = work_dir() / "bad.yaml"
        bad.write_text("name: bad\nstudies: 3\n")
        with self.assertRaises(self.privmap.InputError) as caught:
            self.privmap.run_experiment(bad, output=work_dir() / "bad_out")
        line = privmap("run", bad, "-o", work_dir() / "bad_out", check=False).stderr.strip()
        self.assertEqual("privmap: error: " + str(caught.exception), line)


if __name__ == "__main__":
    unittest.main()
