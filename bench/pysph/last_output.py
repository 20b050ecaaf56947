#!/usr/bin/env python3
"""Prints the path of the last output file PySPH wrote into a folder.

PySPH writes NAME_ITERATION.npz, or NAME_ITERATION.hdf5 when h5py is installed; the last one
is the one with the highest iteration number (a plain sort would put _99 after _10100).
Usage: last_output.py FOLDER
"""
import os
import re
import sys

PATTERN = re.compile(r"_([0-9]+)\.(npz|hdf5)$")


def last_output(folder):
    found = []
    for name in os.listdir(folder):
        m = PATTERN.search(name)
        if m:
            found.append((int(m.group(1)), name))
    if not found:
        sys.exit(f"no PySPH output (NAME_N.npz or NAME_N.hdf5) in {folder}")
    return os.path.join(folder, max(found)[1])


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: last_output.py FOLDER")
    print(last_output(sys.argv[1]))
