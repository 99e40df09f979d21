#!/usr/bin/python3
"""Reads an o4a dataset with h5py and checks the documented layout (docs/FORMATS.md)."""
import sys

import h5py
import numpy as np

with h5py.File(sys.argv[1], "r") as f:
    assert f.attrs["format"] == "o4a.dataset", f.attrs["format"]
    assert int(f.attrs["format_version"]) == 1
    names = f.attrs["environments"].split(",")
    assert names == ["alpha", "beta"], names
    e = f["envs/alpha"]
    assert e["front"].shape == (8, 6, 8, 3) and e["front"].dtype == np.uint8
    assert e["back"].shape == (8, 6, 8, 3)
    assert e["action"].dtype == np.int8 and list(e["action"][:5]) == [1, 2, 3, 1, -1]
    assert list(e["traj_start"][:]) == [0, 5] and list(e["traj_length"][:]) == [5, 3]
    assert e["gt/pose"].shape == (8, 3)
    assert abs(e["gt/pose"][6, 0] - 0.25) < 1e-12
    assert int(e.attrs["image_width"]) == 8 and float(e.attrs["hfov_deg"]) == 90.0
print("h5py read ok")
