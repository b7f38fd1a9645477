"""What a chapter run's folder says about its objects, for the scripts that read runs
(scripts/figures, scripts/reproducing-tables): evaluation only, as eval.* nodes do in a graph.

Containers and non-containers are told apart with the truth an eval.WriteTruth node of the run
wrote, else with the labels of the object set the run's session used (graphs/objects/*.yaml). No
learning node reads them.
"""
import csv
import pathlib
import sys

import yaml

REPO = pathlib.Path(__file__).resolve().parent.parent


def read_csv(path):
    """(header, rows) of a CSV file."""
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def session_nodes(results):
    """The run's hal.Session nodes as its graph text has them, in file order."""
    graph = yaml.safe_load(results.get("provenance", {}).get("graph_text", "") or "{}") or {}
    return [node for node in graph.get("nodes", []) or []
            if isinstance(node, dict) and node.get("type") == "hal.Session"]


def session_params(results):
    """The params of the run's first hal.Session node (the training objects' session)."""
    sessions = session_nodes(results)
    return (sessions[0].get("params", {}) or {}) if sessions else {}


def session_node_ids(results):
    """The ids of the run's hal.Session nodes (their node time is mostly waiting for trials)."""
    return {node.get("id") for node in session_nodes(results)}


def names_a_file(ref):
    return "/" in ref or ".yaml" in ref  # as hal/session/protocol.cc decides


def object_truth(run, results, who="figures"):
    """Object name -> 'container' / 'non-container': the truth an eval.WriteTruth node of the run
    wrote (item,class), else the object set of the run's session. {} when neither can be found
    (said on stderr, naming `who`)."""
    run = pathlib.Path(run)
    for written in (run / "truth.csv", run / "data" / "truth.csv"):
        if written.exists():
            header, rows = read_csv(written)
            if header[:2] == ["item", "class"]:
                return {r[0]: r[1] for r in rows}
    prov = results.get("provenance", {})
    protocol = str(session_params(results).get("protocol", ""))
    if not protocol:
        return {}
    graph_dir = (REPO / prov.get("graph_file", "graphs/x.yaml")).parent
    ppath = graph_dir / protocol if names_a_file(protocol) else REPO / "graphs" / "protocols" / f"{protocol}.yaml"
    try:
        objects = str(yaml.safe_load(ppath.read_text()).get("objects", ""))
        opath = ppath.parent / objects if names_a_file(objects) else REPO / "graphs" / "objects" / f"{objects}.yaml"
        spec = yaml.safe_load(opath.read_text())
    except (OSError, AttributeError, yaml.YAMLError) as e:
        print(f"{who}: no object labels ({e}); objects are not grouped by class", file=sys.stderr)
        return {}
    truth = {}
    for pose in spec.get("poses", ["upright"]):
        for o in spec.get("objects", []):
            truth[o["name"] if pose == "upright" else f"{o['name']}/{pose}"] = spec["labels"][pose]
    return truth
