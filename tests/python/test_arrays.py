"""The module's arrays equal `privmap export --format json` for the same files, without copies."""

import json
import unittest

import numpy as np

from support import TINY_SCENE, PrivmapTestCase, privmap, tiny_files, work_dir


class ExportedArrays(PrivmapTestCase):
    def check_against_export(self, model):
        scene_file, roadmap_file, labels_file = tiny_files(model=model)
        exported = work_dir() / f"export_{model}.json"
        privmap("export", "--roadmap", roadmap_file, "--labels", labels_file, "--format", "json",
                "-o", exported)
        data = json.loads(exported.read_text())

        roadmap = self.privmap.Roadmap.load(roadmap_file)
        labels = self.privmap.Labels.load(labels_file, roadmap)
        self.assertEqual(roadmap.group, data["group"])
        self.assertEqual(roadmap.joints, data["joints"])
        self.assertEqual(roadmap.checksum, data["roadmap_checksum"])
        self.assertEqual(roadmap.scene_hash, data["scene_hash"])
        self.assertEqual(labels.checksum, data["labels"]["label_checksum"])
        self.assertEqual(labels.regions, data["labels"]["regions"])
        self.assertEqual(labels.model, data["labels"]["model"])

        # Exact equality: JSON holds the shortest round-trip text of every double.
        np.testing.assert_array_equal(roadmap.vertices, np.array(data["vertices"]))
        edges = np.array(data["edges"])
        self.assertGreater(len(edges), 100)
        np.testing.assert_array_equal(roadmap.edges, edges[:, :2].astype(np.uint32))
        np.testing.assert_array_equal(roadmap.lengths, edges[:, 2])
        np.testing.assert_array_equal(labels.length, edges[:, 2])

        rows = data["edge_labels"]
        np.testing.assert_array_equal(labels.violation, [r["violation"] for r in rows])
        np.testing.assert_array_equal(labels.segments, [r["segments"] for r in rows])
        np.testing.assert_array_equal(labels.blocked, [r["blocked"] for r in rows])
        if model == "rays":
            np.testing.assert_array_equal(labels.exposure, [r["exposure"] for r in rows])
        else:
            self.assertIsNone(labels.exposure)
            self.assertTrue(all(r["exposure"] is None for r in rows))
        seen = np.zeros((len(rows), len(labels.regions)))
        for e, r in enumerate(rows):
            for name, length in r["seen"].items():
                seen[e, labels.regions.index(name)] = length
        np.testing.assert_array_equal(labels.seen, seen)
        self.assertGreater(labels.violation.sum(), 0.0)  # the test scene's camera sees someone

        table = labels.table()
        np.testing.assert_array_equal(table["source"], edges[:, 0])
        np.testing.assert_array_equal(table["seen:" + labels.regions[0]], seen[:, 0])

    def test_rays_labels_equal_the_export(self):
        self.check_against_export("rays")

    def test_analytic_labels_equal_the_export(self):
        self.check_against_export("analytic")

    def test_csr_arrays_describe_the_same_edges(self):
        _, roadmap_file, _ = tiny_files()
        r = self.privmap.Roadmap.load(roadmap_file)
        n = r.vertex_count
        self.assertEqual(r.offsets.shape, (n + 1,))
        self.assertEqual(r.targets.shape, (2 * r.edge_count,))
        self.assertEqual(r.vertices.shape, (n, len(r.joints)))
        arcs = set()
        for v in range(n):
            for i in range(r.offsets[v], r.offsets[v + 1]):
                arcs.add((v, int(r.targets[i]), float(r.arc_lengths[i])))
        edges = {(int(a), int(b), float(l)) for (a, b), l in zip(r.edges, r.lengths)}
        self.assertEqual({(a, b, l) for a, b, l in arcs if a < b}, edges)
        self.assertEqual({(b, a, l) for a, b, l in arcs if a > b}, edges)

    def test_arrays_are_views_of_the_loaded_roadmap_and_labels(self):
        _, roadmap_file, labels_file = tiny_files()
        r = self.privmap.Roadmap.load(roadmap_file)
        l = self.privmap.Labels.load(labels_file, r)
        for owner, names in ((r, ["vertices", "offsets", "targets", "arc_lengths"]),
                             (l, ["segments", "violating", "exposed_rays", "region_offsets",
                                  "region_seen", "length", "violation", "exposure"])):
            for name in names:
                a = getattr(owner, name)
                self.assertFalse(a.flags.owndata, name)
                self.assertIs(a.base, owner, name)
                self.assertFalse(a.flags.writeable, name)
                # Two reads share one buffer: nothing was copied for either.
                self.assertEqual(a.__array_interface__["data"][0],
                                 getattr(owner, name).__array_interface__["data"][0], name)
        vertices = r.vertices
        del r  # the array keeps the roadmap alive
        self.assertTrue(np.isfinite(vertices).all())

    def test_pandas_takes_the_edge_table(self):
        import pandas as pd

        _, roadmap_file, labels_file = tiny_files()
        r = self.privmap.Roadmap.load(roadmap_file)
        frame = pd.DataFrame(self.privmap.Labels.load(labels_file, r).table())
        self.assertEqual(len(frame), r.edge_count)
        self.assertIn("seen:alice", frame.columns)


class NoCopyOnLoad(PrivmapTestCase):
    def test_taking_every_view_of_a_large_roadmap_costs_no_memory(self):
        from measure_load_memory import resident_bytes

        scene = self.privmap.Scene.load(TINY_SCENE)
        path = work_dir() / "large.roadmap"
        if not path.exists():
            self.privmap.build_roadmap(scene, "arm", vertices=20000).save(path)
        roadmap = self.privmap.Roadmap.load(path)
        before = resident_bytes()
        views = [roadmap.vertices, roadmap.offsets, roadmap.targets, roadmap.arc_lengths]
        size = sum(a.nbytes for a in views)
        self.assertGreater(size, 4_000_000)
        self.assertGreater(sum(float(a.sum()) for a in views), 0.0)
        grown = resident_bytes() - before
        self.assertLess(grown, size / 8)
        # The measurement sees a copy: the same arrays copied grow the process by their size.
        copies = [np.array(a) + 0 for a in views]
        self.assertGreater(resident_bytes() - before - grown, size / 2)
        del copies


class SameFilesAsTheCommandLine(PrivmapTestCase):
    def test_built_roadmap_and_labels_are_the_cli_files_bytes(self):
        scene_file, roadmap_file, labels_file = tiny_files()
        scene = self.privmap.Scene.load(scene_file)
        built = self.privmap.build_roadmap(scene, "arm", vertices=300, threads=1)
        out = work_dir() / "python.roadmap"
        built.save(out)
        self.assertEqual(out.read_bytes(), roadmap_file.read_bytes())

        labels = self.privmap.label(scene, built, threads=2)
        out_labels = work_dir() / "python.labels"
        labels.save(out_labels)
        self.assertEqual(out_labels.read_bytes(), labels_file.read_bytes())
        self.assertEqual(labels.checksum,
                         self.privmap.Labels.load(labels_file, built).checksum)


if __name__ == "__main__":
    unittest.main()
