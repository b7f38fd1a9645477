#!/usr/bin/env python3
"""scripts/reproducing-tables rewrites only the tables it has runs for.

    reproducing_tables_test.py PATH/TO/scripts/reproducing-tables
"""
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile
import unittest

SCRIPT = sys.argv.pop(1) if len(sys.argv) > 1 else "scripts/reproducing-tables"


def write_run(folder, summary, wall_s, program="grounded"):
    folder.mkdir(parents=True, exist_ok=True)
    provenance = {"command_line": [program, "run", "x.yaml"], "params": {"trials": 1}, "seed": 0,
                  "wall_s": wall_s, "sim_s": 10.0, "host": "test", "threads": 2}
    (folder / "results.json").write_text(json.dumps({"summary": summary, "provenance": provenance}))


CH4 = {"outcome_classes": 3, "categories": 2, "misclassified": [], "information_gain": 1.0,
       "novel_correct": 19, "novel_total": 20}
CH6 = {"categories": 2, "misclassified": ["brown_bucket"], "information_gain": 0.9}


class ReproducingTables(unittest.TestCase):
    def setUp(self):
        self.dir = pathlib.Path(tempfile.mkdtemp())
        self.doc = self.dir / "doc.md"
        self.doc.write_text("# Title\n\n<!-- tables:begin -->\nold\n<!-- tables:end -->\n\nprose\n")

    def tearDown(self):
        shutil.rmtree(self.dir)

    def run_script(self, *args):
        subprocess.run([sys.executable, SCRIPT, *args, "--write", str(self.doc)], check=True)
        return self.doc.read_text()

    def test_a_chapter_without_a_run_keeps_its_table(self):
        write_run(self.dir / "ch4", CH4, 100.0)
        write_run(self.dir / "ch6", CH6, 200.0)
        both = self.run_script("--ch4", str(self.dir / "ch4"), "--ch6", str(self.dir / "ch6"))
        self.assertIn("### Chapter 4", both)
        self.assertIn("### Chapter 6", both)
        self.assertNotIn("old", both)
        self.assertLess(both.index("### Chapter 4"), both.index("### Chapter 6"))
        chapter4 = both[both.index("### Chapter 4"):both.index("### Chapter 6")]

        write_run(self.dir / "ch6-new", dict(CH6, misclassified=["plant_basket/flipped", "brown_bucket"]), 300.0)
        again = self.run_script("--ch6", str(self.dir / "ch6-new"))
        self.assertEqual(again[again.index("### Chapter 4"):again.index("### Chapter 6")], chapter4)
        self.assertIn("300 s wall", again)
        self.assertNotIn("200 s wall", again)
        self.assertIn("2 (plant_basket/flipped, brown_bucket)", again)
        self.assertTrue(again.startswith("# Title\n\n<!-- tables:begin -->\n### Chapter 4"))
        self.assertTrue(again.endswith("<!-- tables:end -->\n\nprose\n"))

    def test_a_copy_of_the_binary_is_shown_as_the_builds(self):
        write_run(self.dir / "ch6", CH6, 200.0, program="/tmp/frozen/bin/grounded")
        text = self.run_script("--ch6", str(self.dir / "ch6"))
        self.assertIn("Run: `build/bin/grounded run x.yaml`", text)
        self.assertNotIn("/tmp/frozen", text)

    def test_a_missing_marker_is_an_error_naming_the_file(self):
        write_run(self.dir / "ch6", CH6, 200.0)
        self.doc.write_text("no markers\n")
        r = subprocess.run([sys.executable, SCRIPT, "--ch6", str(self.dir / "ch6"), "--write", str(self.doc)],
                           capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn(str(self.doc), r.stderr)
        self.assertIn("<!-- tables:begin -->", r.stderr)


if __name__ == "__main__":
    unittest.main()
