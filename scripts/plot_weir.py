#!/usr/bin/python3
"""Weir runs: water-surface profile and the u(y), p(y) sections, averaged over the steady window.

    plot_weir.py RUN_DIR [RUN_DIR...] [--reference REF.json] [--out PNG]

Each RUN_DIR is a particle run (mps run) or a VOF run (scripts/foam_run); both write
scene.json, probes.csv, surface.csv and sections.csv (docs/outputs.md). Several runs of the same
scene are drawn on the same axes. Every curve is the time average over the last steady window of
its run (the resolved scene's steady_state.window, 5 s; weir_report.py's window), the surface with
a band of one temporal standard deviation. Pressure
is drawn against the hydrostatic rho g (eta - y) of the averaged local surface; a section's
profile is drawn where its averaged fluid fraction is at least 0.5. Writes PNG (default
RUN_DIR/weir_profile.png) and, beside it, the upstream depth against time.
"""
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from weir_report import hydraulics, reference_depth  # noqa: E402
from weirlab import files, readers  # noqa: E402
from weirlab.cli import Parser  # noqa: E402


def averaged(run_dir, window):
    """Time averages over the run's last `window` seconds of the surface and the sections."""
    surface = readers.csv_rows(os.path.join(run_dir, "surface.csv"))
    t_end = max(r["t"] for r in surface)
    acc = defaultdict(list)
    for r in surface:
        if r["t"] >= t_end - window - 1e-9 and not math.isnan(r["eta"]):
            acc[round(r["x"], 6)].append(r["eta"])
    xs = sorted(acc)
    eta = [sum(acc[x]) / len(acc[x]) for x in xs]
    std = [math.sqrt(sum((v - m) ** 2 for v in acc[x]) / len(acc[x])) for x, m in zip(xs, eta)]
    sec = defaultdict(lambda: defaultdict(list))
    for r in readers.csv_rows(os.path.join(run_dir, "sections.csv")):
        if r["t"] >= t_end - window - 1e-9:
            sec[round(r["x"], 6)][round(r["y"], 6)].append((r["alpha"], r["u"], r["p"]))
    sections = {}
    for x, col in sec.items():
        ys = sorted(col)
        mean = [tuple(sum(v[k] for v in col[y]) / len(col[y]) for k in range(3)) for y in ys]
        sections[x] = [(y, a, u, p) for y, (a, u, p) in zip(ys, mean) if a >= 0.5]
    return xs, eta, std, sections, (max(0.0, t_end - window), t_end)


def main(argv):
    ap = Parser(__doc__)
    ap.add_argument("dirs", nargs="+", metavar="RUN_DIR", help="particle or VOF run directories of one scene")
    ap.add_argument("--reference", metavar="REF.json", help="the paper's depths (scenes/reference/weir_xiao_jin_2016.json)")
    ap.add_argument("--out", metavar="PNG", help="the profile figure (default RUN_DIR/weir_profile.png)")
    a = ap.parse(argv)
    ref, dirs = readers.read_json(a.reference) if a.reference else None, a.dirs
    out = a.out or os.path.join(dirs[0], "weir_profile.png")
    scene = readers.run_scene(dirs[0])
    window = readers.steady_window(scene, os.path.join(dirs[0], "scene.json"))[0]
    ch = scene["channel"]
    rho, g = scene["fluid"]["density"], -scene["gravity"][1]
    xs_sec = scene["sampling"]["sections"]

    fig = plt.figure(figsize=(13, 8.5))
    ax = fig.add_subplot(3, 1, 1)
    ax.fill_between([ch["x_in"], ch["x_out"]], -0.01, 0, color="0.6")
    if "weir_height" in ch:
        ax.fill_between([0, ch["crest_length"]], 0, ch["weir_height"], color="0.6")
    for x in xs_sec:
        ax.axvline(x, color="0.85", lw=0.8)
    axes_u = [fig.add_subplot(3, len(xs_sec), len(xs_sec) + k + 1) for k in range(len(xs_sec))]
    axes_p = [fig.add_subplot(3, len(xs_sec), 2 * len(xs_sec) + k + 1) for k in range(len(xs_sec))]
    titles = []
    for n, d in enumerate(dirs):
        h = hydraulics(d)
        xs, eta, std, sections, span = averaged(d, window)
        label = "%s %g m (%d %s)" % (h["method"], h["resolution"], h["size"], h["size_kind"])
        colour = "C%d" % n
        ax.plot(xs, eta, "-", color=colour, label="%s: upstream %.4f m, downstream %.4f m" % (label, h["upstream_depth"], h["downstream_depth"]))
        ax.fill_between(xs, [e - s for e, s in zip(eta, std)], [e + s for e, s in zip(eta, std)], color=colour, alpha=0.25, lw=0)
        titles.append("%s %.0f-%.0f s" % (h["method"], *span))

        def eta_at(x):  # linear between stations (a section need not sit on one)
            for (xa, ea), (xb, eb) in zip(zip(xs, eta), zip(xs[1:], eta[1:])):
                if xa <= x <= xb:
                    return ea + (eb - ea) * (x - xa) / (xb - xa)
            return None
        for k, x in enumerate(xs_sec):
            s = sections.get(round(x, 6), [])
            axes_u[k].plot([r[2] for r in s], [r[0] for r in s], "-", color=colour)
            axes_p[k].plot([r[3] for r in s], [r[0] for r in s], "-", color=colour, label=h["method"])
            e = eta_at(x)
            if e is not None and s:
                y0 = s[0][0]
                axes_p[k].plot([rho * g * (e - y0), 0], [y0, e], "--", color=colour, lw=0.8, label="rho g (eta - y), %s" % h["method"])
    c = reference_depth(ref, hydraulics(dirs[0])) if ref else None
    if c:
        if "upstream_depth_m" in c:
            ax.plot([scene["sampling"]["upstream_station"]], [c["upstream_depth_m"]], "ko", mfc="none", label="Xiao & Jin (2016): upstream depth")
        ax.plot([ch["x_out"] - 0.02], [c["tailwater_depth_m"]], "ks", mfc="none",
                label="Xiao & Jin (2016): %s depth" % ("downstream" if scene["outflow"]["type"] == "free" else "tailwater"))
    ax.set(xlabel="x (m)", ylabel="y (m)", xlim=(ch["x_in"], ch["x_out"]), ylim=(-0.01, ch["height"]),
           title="%s: water surface (fluid fraction 0.5), mean and one std over %s" % (scene["name"], ", ".join(titles)))
    ax.legend(loc="upper right", fontsize=8)
    for k, x in enumerate(xs_sec):
        axes_u[k].set(title="x = %g m" % x, xlabel="u (m/s)", ylabel="y (m)" if k == 0 else None, ylim=(0, ch["height"] * 0.75))
        axes_p[k].set(xlabel="p (Pa)", ylabel="y (m)" if k == 0 else None, ylim=(0, ch["height"] * 0.75))
        axes_u[k].grid(alpha=0.3)
        axes_p[k].grid(alpha=0.3)
    axes_p[0].legend(fontsize=6)
    fig.tight_layout()
    files.save_figure(fig, out, dpi=110)

    fig, ax = plt.subplots(figsize=(7, 3))
    for n, d in enumerate(dirs):
        p = readers.csv_rows(os.path.join(d, "probes.csv"))
        ax.plot([r["t"] for r in p], [r["upstream_depth"] for r in p], "-", color="C%d" % n, lw=0.8, label=d)
    if c and "upstream_depth_m" in c:
        ax.axhline(c["upstream_depth_m"], color="k", ls=":", lw=1, label="Xiao & Jin (2016)")
    ax.set(xlabel="t (s)", ylabel="upstream depth (m)", title="depth at x = %g m" % scene["sampling"]["upstream_station"])
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    png2 = os.path.join(os.path.dirname(out) or ".", os.path.splitext(os.path.basename(out))[0] + "_upstream_depth.png")
    files.save_figure(fig, png2, dpi=110)
    print("plots:", out, png2)


if __name__ == "__main__":
    try:
        main(sys.argv[1:])
    except readers.InputError as e:
        sys.exit(str(e))
