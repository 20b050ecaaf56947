"""Shared helpers for the validation plot scripts (CSV reading, exit codes)."""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (re-exported)
import numpy as np  # noqa: E402

DPI = 120
REFERENCE_DIR = Path(__file__).resolve().parents[1] / "reference"


def fail(msg, code=2):
    print(f"{Path(sys.argv[0]).name}: error: {msg}", file=sys.stderr)
    sys.exit(code)


def warn(msg):
    print(f"{Path(sys.argv[0]).name}: warning: {msg}", file=sys.stderr)


def data_dir(name):
    """Parse `script.py DIR`; return DIR as a Path (exit 2 on misuse)."""
    if len(sys.argv) != 2:
        print(f"usage: {Path(sys.argv[0]).name} DIR   (writes DIR/{name}.png)",
              file=sys.stderr)
        sys.exit(2)
    d = Path(sys.argv[1])
    if not d.is_dir():
        fail(f"{d} is not a directory")
    return d


def _num(s):
    try:
        return float(s)
    except ValueError:
        return np.nan


def read_table(path, required=(), optional=False, numeric=True):
    """Read a headed CSV into {column: array}.

    With `numeric`, a column whose values all parse as numbers (empty = NaN)
    becomes a float array; other columns (e.g. `label`) stay string arrays.
    A missing file returns None when `optional`, else exits with code 2, as
    does a missing required column.
    """
    path = Path(path)
    if not path.is_file():
        if optional:
            return None
        fail(f"required file {path} not found")
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and any(c.strip() for c in r)]
    if not rows:
        fail(f"{path} is empty")
    header = [h.strip() for h in rows[0]]
    cols = {h: [] for h in header if h}
    for r in rows[1:]:
        for i, h in enumerate(header):
            if h:
                cols[h].append(r[i].strip() if i < len(r) else "")
    missing = [c for c in required if c not in cols]
    if missing:
        fail(f"{path}: missing column(s) {', '.join(missing)} "
             f"(header: {', '.join(header)})")
    out = {}
    for h, v in cols.items():
        vals = [_num(s) for s in v]
        bad = any(np.isnan(x) and s.lower() not in ("", "nan") for x, s in zip(vals, v))
        out[h] = np.asarray(v, dtype=str) if (bad or not numeric) else np.asarray(vals)
    return out


def read_meta(path):
    """Read a key,value CSV (header row) into a dict; {} if absent."""
    path = Path(path)
    if not path.is_file():
        return {}
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if len(r) >= 2]
    if rows and rows[0][0].strip().lower() == "key":
        rows = rows[1:]
    return {r[0].strip(): ",".join(r[1:]).strip() for r in rows}


def save(fig, d, name):
    out = Path(d) / f"{name}.png"
    fig.savefig(out, dpi=DPI, bbox_inches="tight")
    print(out)
    return out


def drop_jump(vtp, R, h, dim=3):
    """The last output of a droplet run: positions (first `dim` coordinates), pressure and phase
    of the particles in `vtp`, the drop's (phase 0) centroid c, and the jump measured from the
    particles: mean p inside r < R − 2h minus mean p outside r > R + 2h (phase 1)."""
    try:
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy
    except ImportError:
        fail("needs python3-vtk9")
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(str(vtp))
    r.Update()
    pd = r.GetOutput()
    x = vtk_to_numpy(pd.GetPoints().GetData())[:, :dim]
    p = vtk_to_numpy(pd.GetPointData().GetArray("pressure"))
    ph = vtk_to_numpy(pd.GetPointData().GetArray("phase"))
    c = x[ph == 0].mean(0)
    rr = np.linalg.norm(x - c, axis=1)
    p_in = p[(ph == 0) & (rr < R - 2 * h)].mean()
    p_out = p[(ph == 1) & (rr > R + 2 * h)].mean()
    return x, p, c, p_in, p_out
