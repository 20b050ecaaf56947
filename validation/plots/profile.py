#!/usr/bin/env -S /usr/bin/python3
"""Generic profile comparison: reference as lines, measured as markers.

usage: profile.py DIR  -> DIR/profile.png
  DIR/profile.csv       coord,measured,reference[,label]  (required; one curve per label,
                        reference may be empty/NaN where there is none)
  DIR/profile_meta.csv  key,value with title, xlabel, ylabel  (optional)
"""
import numpy as np

from _common import data_dir, plt, read_meta, read_table, save

NAME = "profile"


def main():
    d = data_dir(NAME)
    p = read_table(d / "profile.csv", ("coord", "measured"))
    meta = read_meta(d / "profile_meta.csv")
    labels = p["label"] if "label" in p else np.full(len(p["coord"]), "")
    ref = p.get("reference")
    if ref is not None and ref.dtype.kind != "f":
        ref = None

    fig, ax = plt.subplots(figsize=(7, 5))
    for i, lab in enumerate(dict.fromkeys(labels)):  # labels in order of appearance
        m = labels == lab
        col = f"C{i % 10}"
        suffix = f" ({lab})" if lab else ""
        o = np.argsort(p["coord"][m], kind="stable")
        x = p["coord"][m][o]
        if ref is not None and np.isfinite(ref[m]).any():
            r = ref[m][o]
            ax.plot(x[np.isfinite(r)], r[np.isfinite(r)], "-", color=col, lw=1.5,
                    label="reference" + suffix)
        ax.plot(x, p["measured"][m][o], "o", color=col, ms=4, mfc="none",
                label="sphase" + suffix)
    ax.set_xlabel(meta.get("xlabel", "coordinate"))
    ax.set_ylabel(meta.get("ylabel", "value"))
    ax.set_title(meta.get("title", "profile"))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, d, NAME)


if __name__ == "__main__":
    main()
