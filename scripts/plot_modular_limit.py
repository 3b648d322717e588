#!/usr/bin/python3
"""Upstream depth against the tailwater held at the outlet: where the weir stops being modular.

    /usr/bin/python3 scripts/plot_modular_limit.py DIR [DIR ...] [--reference REF.json] [--out PNG]

Each DIR is a campaign output (scenes/campaigns/modular_limit.json for the VOF,
modular_limit_mps.json for the particles): every run in DIR/runs/ with a run.json whose
hydraulics hold a steady upstream depth; its free-outfall run (outflow "free") is the zero of
its curve. The modular limit is the tailwater at which the upstream level has risen 1 mm above
the free flow's (the reference file's definition, after Hager & Schwalt 1994); it is read off
the measured curve by linear interpolation between the two runs that bracket the rise. Prints
one line per run and the limit of each DIR, and plots the curves (one per DIR, on one figure)
with the paper's point (REF's modular_limit condition). Default PNG: the first DIR's
modular_limit.png.
"""
import glob
import json
import os
import sys


def load(d):
    r = json.load(open(os.path.join(d, "run.json")))
    s = json.load(open(os.path.join(d, "scene.json")))
    h = r.get("hydraulics") or {}
    if r.get("status") != "completed" or not h.get("steady"):
        return None
    out = s.get("outflow") or {}
    return {"id": os.path.basename(d), "method": r["method"], "resolution": r["resolution"],
            "tailwater": out.get("depth") if out.get("type") == "tailwater" else None, "upstream": h["upstream_depth"]}


def crossing(points, level):
    """The first x where the piecewise-linear curve through points (x, y), x increasing, reaches level."""
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        if y0 < level <= y1:
            return x0 + (level - y0) / (y1 - y0) * (x1 - x0)
    return None


def curve(d):
    """(label, free-outfall depth, tailwater runs by tailwater, limit) of one campaign output."""
    runs = [r for r in (load(p) for p in sorted(glob.glob(os.path.join(d, "runs", "*")))) if r]
    free = [r for r in runs if r["tailwater"] is None]
    tw = sorted((r for r in runs if r["tailwater"] is not None), key=lambda r: r["tailwater"])
    if len(free) != 1 or len(tw) < 2:
        sys.exit("error: %s: runs: one steady free-outfall run and at least two steady tailwater runs, got %d and %d"
                 % (d, len(free), len(tw)))
    h_free = free[0]["upstream"]
    limit = crossing([(r["tailwater"], r["upstream"]) for r in tw], h_free + 0.001)
    return "%s %g m" % (tw[0]["method"], tw[0]["resolution"]), h_free, tw, limit


def main(argv):
    if not argv:
        sys.exit(__doc__)
    dirs, ref, png = [], None, None
    it = iter(argv)
    for a in it:
        if a == "--reference":
            ref = json.load(open(next(it)))
        elif a == "--out":
            png = next(it)
        elif a.startswith("--"):
            sys.exit("error: (command line): %s: DIR, --reference FILE or --out PNG" % a)
        else:
            dirs.append(a)
    if not dirs:
        sys.exit(__doc__)
    curves = [curve(d) for d in dirs]
    for d, (label, h_free, tw, limit) in zip(dirs, curves):
        print("%s (%s)" % (d, label))
        print("free outfall: upstream %.4f m" % h_free)
        for r in tw:
            print("tailwater %.4f m: upstream %.4f m (%+.1f mm)" % (r["tailwater"], r["upstream"], 1000 * (r["upstream"] - h_free)))
        print("modular limit (upstream 1 mm above free flow): tailwater %s" % ("%.4f m" % limit if limit else "not bracketed"))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for k, (label, h_free, tw, limit) in enumerate(curves):
        c = "C%d" % k
        ax.plot([r["tailwater"] for r in tw], [r["upstream"] for r in tw], "o-", color=c, label=label + ", tailwater runs")
        ax.axhline(h_free, color=c, lw=0.8, label="%s, free outfall %.4f m" % (label, h_free))
        ax.axhline(h_free + 0.001, color=c, lw=0.8, ls="--", label="%s, free + 1 mm" % label)
        if limit:
            ax.axvline(limit, color=c, lw=0.8, ls=":", label="%s, modular limit %.4f m" % (label, limit))
    if ref:
        c = ref["conditions"]["modular_limit"]
        ax.plot([c["tailwater_depth_m"]], [c["upstream_depth_m"]], "r*", ms=10,
                label="paper's modular limit (%.4f, %.4f m)" % (c["tailwater_depth_m"], c["upstream_depth_m"]))
        ax.axhline(ref["conditions"]["free"]["upstream_depth_m"], color="r", lw=0.8, ls="-.",
                   label="paper's free flow %.4f m" % ref["conditions"]["free"]["upstream_depth_m"])
    ax.set(xlabel="tailwater held at the outlet (m)", ylabel="steady upstream depth at x = -0.5 m (m)",
           title="Where the weir stops being modular")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    png = png or os.path.join(dirs[0], "modular_limit.png")
    tmp = png + ".tmp.png"
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, png)
    print("figure: %s" % png)


if __name__ == "__main__":
    main(sys.argv[1:])
