"""A map_server map (YAML + binary PGM) read as a grid, for the analysis scripts of bench/."""
import os
import sys

import numpy as np

MAPS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "maps")


def read_grid(yaml_path):
    """(image rows × cols uint8, resolution m, origin (x, y) m); row 0 is the top of the map.
    yaml_path may also be a built-in map's name (maps/NAME.yaml)."""
    if not os.path.isfile(yaml_path) and os.path.isfile(os.path.join(MAPS, yaml_path + ".yaml")):
        yaml_path = os.path.join(MAPS, yaml_path + ".yaml")
    if not os.path.isfile(yaml_path):
        sys.exit(f"{yaml_path}: no such map YAML (nor a built-in map of that name in {os.path.normpath(MAPS)})")
    keys = {}
    for line in open(yaml_path):
        if ":" in line:
            k, v = line.split(":", 1)
            keys[k.strip()] = v.strip()
    res = float(keys["resolution"])
    origin = [float(t) for t in keys["origin"].strip("[]").split(",")[:2]]
    pgm = open(os.path.join(os.path.dirname(yaml_path), keys["image"]), "rb").read()
    magic, w, h, _maxval, pixels = pgm.split(maxsplit=4)
    if magic != b"P5":
        sys.exit(f"{yaml_path}: image is not a binary PGM")
    w, h = int(w), int(h)
    return np.frombuffer(pixels[:w * h], dtype=np.uint8).reshape(h, w), res, origin
