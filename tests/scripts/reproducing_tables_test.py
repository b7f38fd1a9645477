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


def write_run(folder, summary, wall_s, program="grounded", graph="x.yaml", seed=0, sets=()):
    folder.mkdir(parents=True, exist_ok=True)
    seed_flag = [] if any(a.startswith("seed=") for a in sets) else ["--seed", str(seed)]  # one or the other
    command = [program, "run", graph] + seed_flag + [x for a in sets for x in ("--set", a)]
    provenance = {"command_line": command, "params": {"trials": 1}, "seed": seed, "graph_file": graph,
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

    def test_chapter_5_names_the_consensus_function_where_the_run_does(self):
        unified = {"k": 2, "misclassified": [], "information_gain": 1.0}
        write_run(self.dir / "old", {"unified": unified, "combinations": {}}, 100.0)
        self.assertNotIn("consensus function", self.run_script("--ch5", str(self.dir / "old")))
        write_run(self.dir / "new", {"unified": dict(unified, method="mcla"), "combinations": {}}, 100.0)
        self.assertIn("| unified: consensus function (the best of CSPA, HGPA, MCLA) | – | MCLA |",
                      self.run_script("--ch5", str(self.dir / "new")))

    def test_a_copy_of_the_binary_is_shown_as_the_builds(self):
        write_run(self.dir / "ch6", CH6, 200.0, program="/tmp/frozen/bin/grounded")
        text = self.run_script("--ch6", str(self.dir / "ch6"))
        self.assertIn("Run: `build/bin/grounded run x.yaml --seed 0`", text)
        self.assertNotIn("/tmp/frozen", text)

    def test_a_missing_marker_is_an_error_naming_the_file(self):
        write_run(self.dir / "ch6", CH6, 200.0)
        self.doc.write_text("no markers\n")
        r = subprocess.run([sys.executable, SCRIPT, "--ch6", str(self.dir / "ch6"), "--write", str(self.doc)],
                           capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn(str(self.doc), r.stderr)
        self.assertIn("<!-- tables:begin -->", r.stderr)

    def write_ch6_tables(self, folder, three_edge_windows):
        """dependency_edges.csv with the given count of 3-edge windows per trial (of 30 windows),
        and the objects' truth as eval.WriteTruth writes it."""
        lines = ["item,object,trial,block,behaviour,row,edges"]
        for item, n in three_edge_windows.items():
            obj = item.rsplit("/", 1)[0]
            lines += [f"{item},{obj},0,cube,trial,{k},{3 if k < n else 2}" for k in range(30)]
        (folder / "dependency_edges.csv").write_text("\n".join(lines) + "\n")
        (folder / "truth.csv").write_text("item,class\npot,container\npot/flipped,non-container\n")

    def test_runs_tables_have_a_row_per_run_with_its_settings(self):
        self.doc.write_text("# T\n\n<!-- seeds:begin -->\nold\n<!-- seeds:end -->\n\nprose\n")
        write_run(self.dir / "s0", CH6, 700.0, graph="graphs/ch6_dependency.yaml", seed=0)
        # The seed given as --set seed=1 is the seed column's, not a setting.
        write_run(self.dir / "s1", dict(CH6, misclassified=[]), 300.0, graph="graphs/ch6_dependency.yaml", seed=1,
                  sets=["seed=1", "flow=dis"])
        # Two container trials (20 and 19 windows with 3 edges: only the first counts) and a flipped one.
        self.write_ch6_tables(self.dir / "s0", {"pot/0": 20, "pot/1": 19, "pot/flipped/0": 25})
        text = self.run_script("--runs", "seeds", str(self.dir / "s0"), str(self.dir / "s1"))
        self.assertNotIn("old", text)
        self.assertTrue(text.endswith("<!-- seeds:end -->\n\nprose\n"))
        rows = [line for line in text.splitlines() if line.startswith("| `")]
        self.assertEqual(len(rows), 2)
        self.assertIn("| – | 0 | defaults | 700 s | 2 | 1 (brown_bucket) | 0.90 | 1 of 2 / 1 of 1 |", rows[0])
        self.assertIn("| – | 1 | `flow=dis` | 300 s | 2 | 0 | 0.90 | – |", rows[1])  # no dependency_edges.csv

    def test_a_run_whose_folder_is_gone_keeps_its_row(self):
        self.doc.write_text("<!-- seeds:begin -->\nold\n<!-- seeds:end -->\n<!-- t:begin -->\n<!-- t:end -->\n")
        for name, wall in (("s0", 700.0), ("s1", 300.0)):
            write_run(self.dir / name, CH6, wall, graph="graphs/ch6_dependency.yaml")
        self.run_script("--runs", "seeds", str(self.dir / "s0"), str(self.dir / "s1"),
                        "--times", "t", str(self.dir / "s0"), str(self.dir / "s1"))
        shutil.rmtree(self.dir / "s0")  # a fresh checkout: runs/ is not in git
        write_run(self.dir / "s1", dict(CH6, misclassified=[]), 200.0, graph="graphs/ch6_dependency.yaml")
        text = self.run_script("--runs", "seeds", str(self.dir / "s0"), str(self.dir / "s1"),
                               "--times", "t", str(self.dir / "s0"), str(self.dir / "s1"))
        rows = [line for line in text.splitlines() if line.startswith("| `")]
        self.assertEqual(len(rows), 4, text)
        self.assertIn("| 700 s | 2 | 1 (brown_bucket) |", rows[0])  # kept
        self.assertIn("| 200 s | 2 | 0 |", rows[1])  # rewritten from the run
        self.assertIn("| 700 s | 10 s |", rows[2])
        self.assertIn("| 200 s | 10 s |", rows[3])
        self.assertIn("Wall times on test (2 thread(s));", text)
        # Every run gone: the rows are kept, and a run left out of the command loses its row.
        shutil.rmtree(self.dir / "s1")
        text = self.run_script("--runs", "seeds", str(self.dir / "s1"), "--times", "t", str(self.dir / "s0"))
        rows = [line for line in text.splitlines() if line.startswith("| `")]
        self.assertEqual(len(rows), 2, text)
        self.assertIn("| 200 s | 2 | 0 |", rows[0])
        self.assertIn("| 700 s | 10 s |", rows[1])
        self.assertIn("Wall times on test (2 thread(s));", text)
        # A chapter's table and a sum over runs stay as they are when their runs are gone.
        write_run(self.dir / "ch6", CH6, 200.0)
        self.doc.write_text("<!-- tables:begin -->\n<!-- tables:end -->\n" + text)
        self.run_script("--ch6", str(self.dir / "ch6"))
        shutil.rmtree(self.dir / "ch6")
        before = self.doc.read_text()
        self.assertIn("### Chapter 6", before)
        self.assertEqual(self.run_script("--ch6", str(self.dir / "ch6")), before)
        # A run with neither its folder nor a row to keep is an error naming it.
        r = subprocess.run([sys.executable, SCRIPT, "--runs", "seeds", str(self.dir / "gone"), str(self.dir / "s1"),
                            "--write", str(self.doc)], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn(str(self.dir / "gone" / "results.json"), r.stderr)

    def test_blocks_tables_sum_the_runs_per_block_and_class(self):
        self.doc.write_text("- a list item:\n\n  <!-- b:begin -->\n  <!-- b:end -->\n")
        for name in ("s0", "s1"):
            write_run(self.dir / name, CH6, 700.0, graph="graphs/ch6_dependency.yaml")
            self.write_ch6_tables(self.dir / name, {"pot/0": 20, "pot/1": 19, "pot/flipped/0": 25})
            (self.dir / name / "interaction_truth.csv").write_text(
                "item,class\npot/0/trial,block_inside\npot/1/trial,block_outside\npot/flipped/0/trial,block_outside\n")
        text = self.run_script("--blocks", "b", str(self.dir / "s0"), str(self.dir / "s1"))
        # write_ch6_tables gives every trial the block "cube": 2 runs x (2 container trials, 1 flipped).
        self.assertIn("\n  | cube | 2 of 4 | 2 of 4 | 2 of 2 |\n", text)  # indented as its markers are
        self.assertTrue(text.endswith("\n  <!-- b:end -->\n"))

    def test_times_tables_name_the_busiest_nodes_but_not_the_session(self):
        self.doc.write_text("<!-- t:begin -->\n<!-- t:end -->\n")
        write_run(self.dir / "r", CH6, 700.0, graph="graphs/ch6_dependency.yaml")
        results = json.loads((self.dir / "r" / "results.json").read_text())
        results["provenance"].update({
            "cpu_s": {"workers": 250.0, "graph_process": 1000.0},
            "graph_text": "nodes:\n  - {id: robot, type: hal.Session}\n  - {id: flow_cap, type: vision.FlowCap}\n",
            "node_time": {"robot": {"calls": 1, "seconds": 690.0}, "flow_cap": {"calls": 9, "seconds": 600.4},
                          "track": {"calls": 9, "seconds": 50.0}, "write": {"calls": 1, "seconds": 0.1}}})
        (self.dir / "r" / "results.json").write_text(json.dumps(results))
        text = self.run_script("--times", "t", str(self.dir / "r"))
        self.assertIn("| ch6_dependency.yaml | 1 | 700 s | 10 s | 250 s | 1000 s | flow_cap 600 s, track 50 s |", text)

    def test_runs_of_two_chapters_in_one_table_are_an_error(self):
        write_run(self.dir / "a", CH4, 100.0, graph="graphs/ch4_push.yaml")
        write_run(self.dir / "b", CH6, 100.0, graph="graphs/ch6_dependency.yaml")
        r = subprocess.run([sys.executable, SCRIPT, "--runs", "g", str(self.dir / "a"), str(self.dir / "b")],
                           capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("one chapter a table", r.stderr)

    def test_robustness_runs_have_a_row_each_beside_no_other_chapter(self):
        self.doc.write_text("<!-- rob:begin -->\n<!-- rob:end -->\n")
        summary = {"full": {"unified": {"clusters": 7, "misclassified": []}},
                   "skewed": {"runs_by_misclassified": {"1": 1, "0": 9}},
                   "removed": {"runs_by_misclassified": {"0": 6, "1": 4}},
                   "concatenated": {"clusters": 4, "misclassified": ["pot"]}}
        write_run(self.dir / "r6", summary, 11.0, graph="graphs/ch5_robustness.yaml", sets=["data=runs/ch5-seed6"])
        text = self.run_script("--runs", "rob", str(self.dir / "r6"))
        self.assertIn("| run | code | seed | settings | wall | all the data | (a) repeats by objects wrong | "
                      "(b) repeats by objects wrong | (c) concatenated |", text)
        self.assertIn("| `data=runs/ch5-seed6` | 11 s | 7 categories, 0 wrong | 0 wrong in 9, 1 wrong in 1 | "
                      "0 wrong in 6, 1 wrong in 4 | 4 clusters, 1 wrong (pot) |", text)
        write_run(self.dir / "c5", {"combinations": {}, "unified": {}}, 10.0, graph="graphs/ch5_multimodal.yaml")
        r = subprocess.run([sys.executable, SCRIPT, "--runs", "rob", str(self.dir / "r6"), str(self.dir / "c5")],
                           capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("one chapter a table", r.stderr)

    def test_targets_count_one_run_per_seed_at_the_graphs_defaults(self):
        self.doc.write_text("<!-- targets:begin -->\n<!-- targets:end -->\n<!-- s5:begin -->\n<!-- s5:end -->\n"
                            "<!-- s6:begin -->\n<!-- s6:end -->\n")
        combination = {"information_gain": 1.0, "baseline_mean": 0.1, "baseline_sd": 0.1}
        def ch5(novel, above, wrong=()):
            combinations = {f"c{i}": dict(combination, information_gain=1.0 if i < above else 0.1) for i in range(12)}
            return {"combinations": combinations, "novel_correct": novel, "novel_total": 30,
                    "unified": {"k": 2, "misclassified": list(wrong), "information_gain": 0.8 if wrong else 1.0}}
        graph = "graphs/ch5_multimodal.yaml"
        write_run(self.dir / "a0", ch5(28, 8), 2500.0, graph=graph, seed=0)
        write_run(self.dir / "a1", ch5(30, 6, ["pot"]), 800.0, graph=graph, seed=1, sets=["seed=1"])
        write_run(self.dir / "b1", ch5(30, 9), 3000.0, graph=graph, seed=1)  # seed 1's second row: left out
        write_run(self.dir / "q0", ch5(30, 9), 60.0, graph=graph, seed=0, sets=["trials=2"])  # not the study
        write_run(self.dir / "k0", ch5(29, 7), 2000.0, graph=graph, seed=2, sets=["categories_max=4"])  # = default
        write_run(self.dir / "c6", CH6, 700.0, graph="graphs/ch6_dependency.yaml", seed=3)
        runs = [str(self.dir / n) for n in ("a0", "a1", "b1", "q0", "k0")]
        text = self.run_script("--runs", "s5", *runs, "--runs", "s6", str(self.dir / "c6"),
                               "--targets", "s5", "s6")
        table = text[text.index("<!-- targets:begin -->"):text.index("<!-- targets:end -->")]
        self.assertIn("| 5 | >= 7 of 12 combinations above their baseline | 7 of 12 | 2 of 3 (seeds 0, 2) | 6-8 |",
                      table)
        self.assertIn("| 5 | unified: <= 1 wrong | 1 wrong | 3 of 3 | 0-1 |", table)
        self.assertIn("| 5 | unified: IG >= 0.75 | about 0.75 | 3 of 3 | 0.80-1.00 |", table)
        self.assertIn("| 5 | novel objects >= 29 of 30 | 29 of 30 | 2 of 3 (seeds 1, 2) | 28-30 |", table)
        self.assertIn("| 5 | the full study in under 15 minutes on 2 cores | – | 1 of 3 (seeds 1) | 800-2500 s |",
                      table)
        self.assertIn("| 6 | <= 1 wrong | 1 wrong | 1 of 1 | 1 |", table)
        self.assertNotIn("| 4 |", table)  # no chapter-4 table named
        # Without --write there is no file to read the tables from; a group that is no seed table is refused.
        r = subprocess.run([sys.executable, SCRIPT, "--targets", "s5"], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("give --write FILE", r.stderr)
        r = subprocess.run([sys.executable, SCRIPT, "--targets", "targets", "--write", str(self.doc)],
                           capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("--targets targets: not a chapter 4, 5 or 6 seed table", r.stderr)



if __name__ == "__main__":
    unittest.main()
