"""The type stubs describe the module as built: the same names, classes and members."""

import ast
import inspect
import unittest
from pathlib import Path

from support import PrivmapTestCase


class StubsMatchTheModule(PrivmapTestCase):
    def setUp(self):
        stub = Path(self.privmap.__file__).with_name("__init__.pyi")
        self.tree = ast.parse(stub.read_text())

    def public(self, names):
        return {n for n in names if not n.startswith("_")}

    def test_the_same_top_level_names(self):
        stubbed = set()
        for node in self.tree.body:
            if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
                stubbed.add(node.name)
            elif isinstance(node, ast.AnnAssign):
                stubbed.add(node.target.id)
        self.assertEqual(self.public(stubbed), set(self.privmap.__all__))

    def test_the_same_members_and_keywords(self):
        for node in self.tree.body:
            if isinstance(node, ast.ClassDef):
                members = set()
                for item in node.body:
                    if isinstance(item, ast.FunctionDef):
                        members.add(item.name)
                    elif isinstance(item, ast.AnnAssign):
                        members.add(item.target.id)
                real = self.public(dir(getattr(self.privmap, node.name)))
                real -= set(dir(Exception)) if node.name.endswith("Error") else set()
                self.assertEqual(self.public(members), real, node.name)
            elif isinstance(node, ast.FunctionDef):
                stubbed = [a.arg for a in node.args.args + node.args.kwonlyargs]
                doc = getattr(self.privmap, node.name).__doc__
                # pybind11 puts the signature on the docstring's first line.
                for keyword in stubbed:
                    self.assertIn(f"{keyword}:", doc.splitlines()[0], (node.name, keyword))
                self.assertGreater(len(doc.splitlines()), 2, node.name)


if __name__ == "__main__":
    unittest.main()
