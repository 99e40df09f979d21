"""The one environment of an `o4a collect` dataset (DATA.h5), for the bench scripts that read one map's data."""
import contextlib
import os
import sys

import h5py


@contextlib.contextmanager
def one_environment(path):
    """Yields the HDF5 group envs/NAME of the dataset at path (read its arrays inside the `with`).
    Exits naming the file when it is not readable HDF5, not a dataset, or holds other than one environment."""
    if not os.path.isfile(path):
        sys.exit(f"{path}: no such dataset")
    try:
        f = h5py.File(path, "r")
    except OSError as error:
        sys.exit(f"{path}: not a readable HDF5 file ({error})")
    with f:
        if "envs" not in f:
            sys.exit(f"{path}: not an o4a dataset (no envs group)")
        envs = list(f["envs"].values())
        if len(envs) != 1:
            sys.exit(f"{path}: {len(envs)} environments; this script reads a dataset of one map")
        yield envs[0]
