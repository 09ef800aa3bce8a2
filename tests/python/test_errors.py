"""Bad input raises privmap.InputError carrying the command line's one-line message."""

import unittest

from support import PrivmapTestCase, TINY_SCENE, cli_error, privmap, tiny_files, work_dir


class SameMessagesAsTheCommandLine(PrivmapTestCase):
    def assertRaisesLine(self, line, call, *args, **kwargs):
        with self.assertRaises(self.privmap.InputError) as caught:
            call(*args, **kwargs)
        self.assertEqual(str(caught.exception), line)
        self.assertIsInstance(caught.exception, ValueError)
        self.assertIsInstance(caught.exception, self.privmap.Error)

    def test_a_truncated_roadmap(self):
        _, roadmap_file, _ = tiny_files()
        bad = work_dir() / "truncated.roadmap"
        bad.write_bytes(roadmap_file.read_bytes()[:500])
        line = cli_error("export", "--roadmap", bad, "--format", "json", "-o",
                         work_dir() / "never.json")
        self.assertIn("truncated.roadmap", line)
        self.assertRaisesLine(line, self.privmap.Roadmap.load, bad)

    def test_a_missing_roadmap(self):
        missing = work_dir() / "missing.roadmap"
        line = cli_error("export", "--roadmap", missing, "--format", "json", "-o",
                         work_dir() / "never.json")
        self.assertRaisesLine(line, self.privmap.Roadmap.load, missing)

    def test_a_scene_with_an_unknown_obstacle_type(self):
        bad = work_dir() / "bad_scene.yaml"
        text = TINY_SCENE.read_text().replace("type: sphere", "type: cone")
        text = text.replace("robot: two_link.yaml", f"robot: {TINY_SCENE.parent}/two_link.yaml")
        bad.write_text(text)
        line = cli_error("inspect", "scene", "--scene", bad)
        self.assertIn("unknown obstacle type 'cone'", line)
        self.assertRaisesLine(line, self.privmap.Scene.load, bad)

    def test_labels_of_another_roadmap(self):
        _, _, labels_file = tiny_files()
        _, other_roadmap, _ = tiny_files(vertices=200)
        line = cli_error("export", "--roadmap", other_roadmap, "--labels", labels_file,
                         "--format", "json", "-o", work_dir() / "never.json")
        other = self.privmap.Roadmap.load(other_roadmap)
        self.assertRaisesLine(line, self.privmap.Labels.load, labels_file, other)

    def test_a_roadmap_of_another_scene(self):
        scene_file, roadmap_file, labels_file = tiny_files()
        moved = work_dir() / "moved_block.yaml"
        text = TINY_SCENE.read_text().replace("xyz: [0.0, 0.8, 0.5]", "xyz: [0.0, 0.9, 0.5]")
        moved.write_text(text.replace("robot: two_link.yaml",
                                      f"robot: {TINY_SCENE.parent}/two_link.yaml"))
        line = cli_error("sweep", "--scene", moved, "--roadmap", roadmap_file, "--labels",
                         labels_file, "-o", work_dir() / "never")
        self.assertIn("moved_block.yaml", line)
        p = self.privmap
        roadmap = p.Roadmap.load(roadmap_file)
        self.assertRaisesLine(line, p.sweep, p.Scene.load(moved), roadmap,
                              p.Labels.load(labels_file, roadmap))

    def test_a_weight_below_one(self):
        scene_file, roadmap_file, labels_file = tiny_files()
        p = self.privmap
        roadmap = p.Roadmap.load(roadmap_file)
        with self.assertRaisesRegex(p.InputError, r"^--weights: privacy weight 0.5 "):
            p.sweep(p.Scene.load(scene_file), roadmap, p.Labels.load(labels_file, roadmap),
                    weights=[1, 0.5])

    def test_a_group_the_scene_does_not_set_up(self):
        line = cli_error("roadmap", "--scene", TINY_SCENE, "--group", "legs", "-o",
                         work_dir() / "never.roadmap")
        self.assertRaisesLine(line, self.privmap.build_roadmap,
                              self.privmap.Scene.load(TINY_SCENE), "legs")

    def test_keyword_settings_are_named_as_keywords(self):
        p = self.privmap
        scene = p.Scene.load(TINY_SCENE)
        with self.assertRaisesRegex(p.InputError, r"^vertices: .*allow_large=True"):
            p.build_roadmap(scene, "arm", vertices=1e9)
        _, roadmap_file, _ = tiny_files()
        with self.assertRaisesRegex(p.InputError, r"^resolution: "):
            p.label(scene, p.Roadmap.load(roadmap_file), resolution=-1)


if __name__ == "__main__":
    unittest.main()
