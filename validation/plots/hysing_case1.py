#!/usr/bin/env python3
"""Hysing et al. (2009) test case 1: circularity, centroid height and rise velocity of the bubble
against the MooNMD reference. Usage: hysing_case1.py DIR [BUBBLE_PHASE]; reads DIR/diagnostics.csv,
writes DIR/hysing_case1.png.
"""
import sys

from _common import DPI, REFERENCE_DIR, fail, np, plt
from pathlib import Path

if len(sys.argv) not in (2, 3):
    fail("usage: hysing_case1.py DIR [BUBBLE_PHASE]")
d = Path(sys.argv[1])
gas = sys.argv[2] if len(sys.argv) == 3 else "gas"
try:
    s = np.genfromtxt(d / "diagnostics.csv", delimiter=",", names=True)
    ref = np.loadtxt(REFERENCE_DIR / "hysing2009_case1_moonmd_l4.txt")
except OSError as e:
    fail(str(e))
fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
for a, col, k, label in ((ax[0], "circularity", 2, "circularity"), (ax[1], "centroid_y_" + gas, 3, "centroid y"),
                         (ax[2], "velocity_y_" + gas, 4, "rise velocity")):
    a.plot(ref[:, 0], ref[:, k], "k-", lw=1.2, label="Hysing et al. 2009 (MooNMD)")
    a.plot(s["time"], s[col], "-", label="sphase")
    a.set_xlabel("t")
    a.set_ylabel(label)
    a.legend()
fig.suptitle("Hysing test case 1 (%s)" % d.name)
fig.tight_layout()
fig.savefig(d / "hysing_case1.png", dpi=DPI)
