"""What the o4a diagnostic tools share: reading one map's dataset, a map_server map, a graph.h5 and an
episode log, with errors that name the file; the named boxes goals and poses are grouped by; and the kinds
of failure an episode ends in. Imported by episodes.py, coverage.py and graphs.py (Python puts tools/ on
the path of a script run from it, from any working directory)."""
import contextlib
import json
import os
import sys

import numpy as np

MAPS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "maps")
FAILURE_KINDS = ["STOP < 2 m", "STOP >= 2 m", "passed", "lost"]
NEAR_MISS_M = 0.75  # closures further apart than this are false (not near misses)
TRUE_M = 0.30  # a true closure: the audit's 0.25 m plus its tolerance
TRUE_DEG = 17.0  # ... and its 15 degrees plus its tolerance


def fail(message):
    """Exit with status 2 and one line on stderr (the o4a CLI's convention for bad input)."""
    print(message, file=sys.stderr)
    sys.exit(2)


def _h5py():
    try:
        import h5py
    except ImportError:
        fail("h5py is missing: run the tools with Debian's /usr/bin/python3 (python3-h5py)")
    return h5py


def _open_h5(path, what):
    """The HDF5 file at path, opened for reading; exits naming the file when it is missing or unreadable."""
    h5py = _h5py()
    if not os.path.isfile(path):
        fail(f"{path}: no such {what}")
    try:
        return h5py.File(path, "r")
    except OSError as error:
        fail(f"{path}: not a readable HDF5 file ({error})")


def subcommand_parser(doc):
    """A parser whose description and epilog are the script's docstring (first paragraph, the rest), and its
    subcommands: each sets `run`, which main calls with the parsed arguments."""
    import argparse
    parser = argparse.ArgumentParser(description=doc.split("\n\n")[0], epilog=doc.split("\n\n", 1)[1],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    return parser, parser.add_subparsers(dest="command", required=True, metavar="COMMAND")


@contextlib.contextmanager
def one_environment(path):
    """Yields the HDF5 group envs/NAME of the `o4a collect` dataset at path (read its arrays inside the
    `with`). Exits naming the file when it is not readable HDF5, not a dataset, or holds other than one map."""
    with _open_h5(path, "dataset") as f:
        if "envs" not in f:
            fail(f"{path}: not an o4a dataset (no envs group)")
        envs = list(f["envs"].values())
        if len(envs) != 1:
            fail(f"{path}: {len(envs)} environments; this tool reads a dataset of one map")
        if "gt/pose" not in envs[0]:
            fail(f"{path}: no ground-truth poses (envs/{envs[0].name.split('/')[-1]}/gt/pose)")
        yield envs[0]


def read_graph(path, *fields):
    """The named datasets of a graph.h5 (`o4a graph build`), as numpy arrays; the attrs as a dict last."""
    with _open_h5(path, "graph") as g:
        missing = [k for k in fields if k not in g]
        if missing:
            fail(f"{path}: not an o4a graph.h5 (no {', '.join(missing)})")
        return [g[k][:] for k in fields] + [dict(g.attrs)]


def check_nodes(graph_path, edges, data_path, frames):
    if len(edges) and edges.max() >= frames:
        fail(f"{graph_path}: node {edges.max()} but {data_path} has {frames} frames: not that dataset's graph")


def read_grid(yaml_path):
    """(image rows x cols uint8, resolution m, origin (x, y) m) of a map_server map (YAML + binary PGM);
    row 0 is the top of the map. yaml_path may also be a built-in map's name (maps/NAME.yaml)."""
    if not os.path.isfile(yaml_path) and os.path.isfile(os.path.join(MAPS, yaml_path + ".yaml")):
        yaml_path = os.path.join(MAPS, yaml_path + ".yaml")
    if not os.path.isfile(yaml_path):
        fail(f"{yaml_path}: no such map YAML (nor a built-in map of that name in {os.path.normpath(MAPS)})")
    keys = {}
    for line in open(yaml_path):
        if ":" in line:
            k, v = line.split(":", 1)
            keys[k.strip()] = v.strip()
    for k in ("image", "resolution", "origin"):
        if k not in keys:
            fail(f"{yaml_path}: no '{k}' key (not a map_server YAML)")
    res = float(keys["resolution"])
    origin = [float(t) for t in keys["origin"].strip("[]").split(",")[:2]]
    image_path = os.path.join(os.path.dirname(yaml_path), keys["image"])
    if not os.path.isfile(image_path):
        fail(f"{yaml_path}: its image {image_path} does not exist")
    pgm = open(image_path, "rb").read()
    magic, w, h, _maxval, pixels = pgm.split(maxsplit=4)
    if magic != b"P5":
        fail(f"{image_path}: not a binary PGM (this tool reads the built-in maps' format)")
    w, h = int(w), int(h)
    return np.frombuffer(pixels[:w * h], dtype=np.uint8).reshape(h, w), res, origin


def read_episodes(paths, method, only_bin=None, traced=False):
    """The episodes of one method (and bin) from `o4a navigate eval`'s episodes.jsonl files. With traced,
    exits unless they carry their poses (an evaluation without --no-trace)."""
    if isinstance(paths, str):
        paths = [paths]
    episodes = []
    for path in paths:
        if not os.path.isfile(path):
            fail(f"{path}: no such episode log")
        with open(path, "rb") as f:
            for number, line in enumerate(f, 1):
                try:
                    e = json.loads(line)
                    keep = e["method"] == method and only_bin in (None, e["bin"])
                except (ValueError, KeyError, TypeError):  # UnicodeDecodeError is a ValueError
                    fail(f"{path}:{number}: not an episode of an o4a episode log (episodes.jsonl)")
                if keep:
                    episodes.append(e)
    where = ", ".join(paths)
    if not episodes:
        fail(f"{where}: no episodes of method {method}" + ("" if only_bin is None else f" in bin {only_bin}"))
    if traced and (not episodes[0].get("poses") or "attractors" not in episodes[0]):
        fail(f"{where}: the {method} episodes hold no trace (run `o4a navigate eval` without --no-trace)")
    return episodes


def add_box_arguments(parser, required=False):
    parser.add_argument("--box", nargs=5, action="append", required=required, default=None if required else [],
                        metavar=("NAME", "X0", "X1", "Y0", "Y1"), help="a box in world metres (repeatable; "
                        "tried in order, the rest is 'other')")
    parser.add_argument("--facing", action="store_true",
                        help="split each box's goals or poses into those facing across it and along it")


def parse_boxes(box_args):
    boxes = []
    for b in box_args:
        try:
            boxes.append((b[0], *map(float, b[1:])))
        except ValueError:
            fail(f"--box {' '.join(b)}: X0 X1 Y0 Y1 must be numbers (world metres)")
    return boxes


def box_of(boxes, x, y):
    """The name of the first box holding (x, y); "other" when none does."""
    for name, x0, x1, y0, y1 in boxes:
        if x0 <= x <= x1 and y0 <= y <= y1:
            return name
    return "other"


def faces_across(box, theta):
    """Whether heading theta (radians; a float or an array) is within 45 degrees of the box's short side's
    direction: in a corridor, facing one of its walls."""
    _, x0, x1, y0, y1 = box
    crossed_along_y = (x1 - x0) >= (y1 - y0)  # a box long in x is crossed along y
    facing_y = np.abs(np.sin(theta)) > np.sin(np.radians(45))
    return facing_y == crossed_along_y


def failure_kind(episode):
    """One of FAILURE_KINDS for a failed episode: a STOP short of the goal, a STOP at a look-alike, the goal
    passed within 1 m without a STOP, or lost (never within 1 m)."""
    if episode["status"] == "reached":
        return "STOP < 2 m" if episode["dtg"] < 2 else "STOP >= 2 m"
    return "passed" if episode["ssr"] > 0 else "lost"


def kind_counts(failed_episodes):
    kinds = [failure_kind(e) for e in failed_episodes]
    return ", ".join(f"{k} {kinds.count(k)}" for k in FAILURE_KINDS)
