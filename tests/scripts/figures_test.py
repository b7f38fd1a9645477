#!/usr/bin/python3
"""scripts/figures draws every figure of each chapter graph's run (issue 7: PNG figures).

    figures_test.py GROUNDED SCRIPTS_DIR GRAPHS_DIR WORK_DIR

Runs each chapter graph at the smallest size that still reaches its summary (an object and its
flipped twin, one or two trials; chapter 5's follow-ups on the chapter-5 run), then
scripts/figures on each run folder, and checks that every figure the chapter has is a PNG of a
readable size and that summary.csv holds the summary's figures. A run that stopped gets the
figures its files allow and its error on stderr.
"""
import csv
import pathlib
import shutil
import struct
import subprocess
import sys

GROUNDED, SCRIPTS, GRAPHS, WORK = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3]), pathlib.Path(sys.argv[4])
FIGURES = SCRIPTS / "figures"


def run_graph(name, out, *sets):
    args = [GROUNDED, "run", str(GRAPHS / f"{name}.yaml"), "--out", str(out), "--quiet", "--threads", "2"]
    for s in sets:
        args += ["--set", s]
    done = subprocess.run(args, capture_output=True, text=True)
    return done.returncode, done.stderr


def figures(run):
    # By its own #! line: the Debian python3 that has matplotlib.
    done = subprocess.run([str(FIGURES), str(run)], capture_output=True, text=True)
    assert done.returncode == 0, f"scripts/figures {run}: {done.stdout}{done.stderr}"
    return done


def png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    width, height = struct.unpack(">II", data[16:24])  # IHDR, the first chunk
    return width, height


def check_figures(run, expected, summary_keys):
    out = figures(run)
    for name in expected:
        path = run / "figures" / name
        assert path.exists(), f"{run}: {name} missing; the script said: {out.stdout}{out.stderr}"
        width, height = png_size(path)
        assert width >= 400 and height >= 200, f"{path}: {width} x {height} px"
        assert name in out.stdout, f"{run}: {name} not reported: {out.stdout}"
    rows = list(csv.reader(open(run / "summary.csv")))
    keys = {r[0] for r in rows[1:]}
    for k in summary_keys:
        assert any(key == k or key.startswith(k + ".") or key.startswith(k + "/") for key in keys), \
            f"{run}/summary.csv lacks {k}: {sorted(keys)[:20]}"


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    WORK.mkdir(parents=True)

    ch4 = WORK / "ch4"
    rc, err = run_graph("ch4_push", ch4, "trials=2", "objects=[small_red_bucket, small_red_bucket/flipped]")
    assert rc == 0, err
    check_figures(ch4, ["outcomes.png", "categories.png"], ["outcome_classes", "categories", "novel_correct"])

    ch5 = WORK / "ch5"
    # three objects: check (b) of the robustness study removes one of each class and needs one left
    rc, err = run_graph("ch5_multimodal", ch5, "trials=1", "objects=[red_bucket, red_bucket/flipped, flower_pot]")
    assert rc == 0, err
    check_figures(ch5, ["information_gain.png", "categorisations.png", "unified.png"], ["novel_correct", "unified"])

    experience = WORK / "ch5-experience"
    rc, err = run_graph("ch5_experience", experience, f"data={ch5}", "per_object=[1]", "repeats=2", "order_repeats=3")
    assert rc == 0, err
    check_figures(experience, ["experience_audio.png", "experience_vision.png", "order_dependence.png"], [])

    robustness = WORK / "ch5-robustness"
    rc, err = run_graph("ch5_robustness", robustness, f"data={ch5}", "repeats=2", "skewed_keep=1")
    assert rc == 0, err
    check_figures(robustness, ["robustness.png"], [])

    ch6 = WORK / "ch6"
    rc, err = run_graph("ch6_dependency", ch6, "objects=[red_bucket, red_bucket/flipped]", "blocks=[purple_block]",
                        "flow=dis")
    assert rc == 0, err
    check_figures(ch6, ["outcomes.png", "categories.png", "dependency_edges.png"], ["categories", "misclassified"])

    # A run that stopped (check a cannot keep 2 of the data's 1 non-container): no figure to draw,
    # and the reason on stderr rather than a traceback.
    stopped = WORK / "ch5-robustness-stopped"
    rc, _ = run_graph("ch5_robustness", stopped, f"data={ch5}", "repeats=2", "skewed_keep=2")
    assert rc != 0
    out = figures(stopped)
    assert "figures: none" in out.stdout, out.stdout
    assert "the run stopped before its end: " in out.stderr and "skewed_keep" in out.stderr, out.stderr
    print("figures ok: ch4, ch5, its follow-ups and ch6")


if __name__ == "__main__":
    main()
