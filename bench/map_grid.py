"""A map_server map (YAML + binary PGM) read as a grid, for the analysis scripts of bench/."""
import sys

import numpy as np


def read_grid(yaml_path):
    """(image rows × cols uint8, resolution m, origin (x, y) m); row 0 is the top of the map."""
    keys = {}
    for line in open(yaml_path):
        if ":" in line:
            k, v = line.split(":", 1)
            keys[k.strip()] = v.strip()
    res = float(keys["resolution"])
    origin = [float(t) for t in keys["origin"].strip("[]").split(",")[:2]]
    pgm = open(yaml_path.rsplit("/", 1)[0] + "/" + keys["image"], "rb").read()
    magic, w, h, _maxval, pixels = pgm.split(maxsplit=4)
    if magic != b"P5":
        sys.exit(f"{yaml_path}: image is not a binary PGM")
    w, h = int(w), int(h)
    return np.frombuffer(pixels[:w * h], dtype=np.uint8).reshape(h, w), res, origin
