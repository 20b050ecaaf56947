#!/usr/bin/env -S /usr/bin/python3
"""Time series: each quantity vs t in its own subplot, with optional reference.

usage: timeseries.py DIR  -> DIR/timeseries.png
  DIR/series.csv            t,<quantity>...  (required)
  DIR/series_reference.csv  t,<quantity>...  (optional; same column names, any subset)
  DIR/series_meta.csv       key,value with title [, xlabel] [, log_y = 1: logarithmic y axes]  (optional)
"""
import numpy as np

from _common import data_dir, fail, plt, read_meta, read_table, save, warn

NAME = "timeseries"


def main():
    d = data_dir(NAME)
    s = read_table(d / "series.csv", ("t",))
    ref = read_table(d / "series_reference.csv", ("t",), optional=True)
    meta = read_meta(d / "series_meta.csv")
    qs = [q for q in s if q != "t" and s[q].dtype.kind == "f"]
    if not qs:
        fail(f"{d / 'series.csv'} has no numeric quantity column besides t")
    if ref is not None:
        extra = [q for q in ref if q != "t" and q not in qs]
        if extra:
            warn(f"series_reference.csv columns not in series.csv ignored: {', '.join(extra)}")

    fig, axes = plt.subplots(len(qs), 1, figsize=(7, 2.6 * len(qs) + 0.6), sharex=True,
                             squeeze=False)
    for ax, q in zip(axes[:, 0], qs):
        if ref is not None and q in ref and ref[q].dtype.kind == "f":
            m = np.isfinite(ref["t"]) & np.isfinite(ref[q])
            ax.plot(ref["t"][m], ref[q][m], "k--", lw=1.2, label="reference", zorder=3)
        m = np.isfinite(s["t"]) & np.isfinite(s[q])
        ax.plot(s["t"][m], s[q][m], "-", color="C0", lw=1.5, label="sphase")
        ax.set_ylabel(q)
        if meta.get("log_y") == "1":
            ax.set_yscale("log")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[-1, 0].set_xlabel(meta.get("xlabel", "t"))
    axes[0, 0].set_title(meta.get("title", "time series"))
    fig.tight_layout()
    save(fig, d, NAME)


if __name__ == "__main__":
    main()
