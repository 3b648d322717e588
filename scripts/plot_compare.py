#!/usr/bin/python3
"""Pictures and a report of a comparison (build/bin/compare's output directory).

    plot_compare.py OUT_DIR

Reads OUT_DIR/metrics.json, surface.csv and sections.csv (written by compare) and writes
  OUT_DIR/surface.png    water surface of each method (time mean and one temporal std) with the
                         weir and the reference depths
  OUT_DIR/sections.png   u(y) and p(y) on each section, each method and its hydrostatic line
  OUT_DIR/snapshot.png   the particles coloured by speed (snapshot.h5, the time compare picked)
                         beside the VOF alpha.water field at that time (when both runs are given)
  OUT_DIR/report.md      the scene, the runs (resolution, size, wall time, windows), the
                         hydraulics, the metrics table and the pictures
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from weirlab import files, readers  # noqa: E402
from weirlab.cli import Parser  # noqa: E402

COLOURS = {"mps": "C0", "foam": "C1"}


def save(fig, path):
    files.save_figure(fig, path, dpi=110)
    plt.close(fig)


def weir_outline(ax, ch):
    ax.fill_between([ch["x_in"], ch["x_out"]], -0.01, 0, color="0.6", lw=0)
    if ch.get("weir_height", 0) > 0:
        ax.fill_between([0, ch["crest_length"]], 0, ch["weir_height"], color="0.6", lw=0)


def plot_surface(out, scene, metrics):
    ch = scene["channel"]
    s = readers.csv_rows(os.path.join(out, "surface.csv"))
    fig, ax = plt.subplots(figsize=(12, 4))
    weir_outline(ax, ch)
    for m, r in metrics["runs"].items():
        x = [p["x"] for p in s]
        e = [p["eta_" + m] for p in s]
        sd = [p["eta_%s_std" % m] for p in s]
        label = "%s, %g m (%s), mean %.1f-%.1f s" % (m, r["resolution"], size_text(r), *r["window_s"])
        ax.plot(x, e, "-", color=COLOURS.get(m), label=label)
        ax.fill_between(x, [a - b for a, b in zip(e, sd)], [a + b for a, b in zip(e, sd)], color=COLOURS.get(m), alpha=0.25, lw=0)
    ref = metrics.get("reference")
    if ref:
        ax.plot([p["x"] for p in ref["surface"]], [p["eta"] for p in ref["surface"]], "ks", mfc="none",
                label="%s: %s" % (ref["source"].split(",")[0], ", ".join(p["what"] for p in ref["surface"])))
    for x in scene["sampling"]["sections"]:
        ax.axvline(x, color="0.85", lw=0.8)
    ax.set(xlabel="x (m)", ylabel="y (m)", xlim=(ch["x_in"], ch["x_out"]), ylim=(-0.01, ch["height"]),
           title="%s: water surface (0.5 crossing of the fluid fraction), time mean and one std" % scene["name"])
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    save(fig, os.path.join(out, "surface.png"))


def plot_sections(out, scene, metrics):
    ch = scene["channel"]
    sec = readers.csv_rows(os.path.join(out, "sections.csv"))
    xs = scene["sampling"]["sections"]
    fig, axes = plt.subplots(2, len(xs), figsize=(3 * len(xs), 7), squeeze=False)
    for k, x in enumerate(xs):
        pts = [p for p in sec if abs(p["x"] - x) < 1e-9]
        y = [p["y"] for p in pts]
        for m in metrics["runs"]:
            c = COLOURS.get(m)
            axes[0][k].plot([p["u_" + m] for p in pts], y, "-", color=c, label=m)
            axes[0][k].fill_betweenx(y, [p["u_" + m] - p["u_%s_std" % m] for p in pts], [p["u_" + m] + p["u_%s_std" % m] for p in pts],
                                     color=c, alpha=0.2, lw=0)
            axes[1][k].plot([p["p_" + m] for p in pts], y, "-", color=c, label=m)
            axes[1][k].plot([p["p_hydrostatic_" + m] for p in pts], y, "--", color=c, lw=0.8, label="rho g (eta - y), " + m)
        axes[0][k].set(title="x = %g m" % x, xlabel="u (m/s)", ylim=(0, ch["height"] * 0.7))
        axes[1][k].set(xlabel="p (Pa)", ylim=(0, ch["height"] * 0.7))
        for a in (axes[0][k], axes[1][k]):
            a.grid(alpha=0.3)
    axes[0][0].set_ylabel("y (m)")
    axes[1][0].set_ylabel("y (m)")
    axes[1][0].legend(fontsize=7)
    fig.suptitle("%s: u(y) and p(y), time means (band: one std), on the water column both methods find wet" % scene["name"])
    fig.tight_layout()
    save(fig, os.path.join(out, "sections.png"))


def plot_snapshot(out, scene, metrics):
    """The particles compare picked (snapshot.h5) beside the VOF alpha.water at the same time."""
    runs, snap = metrics["runs"], metrics.get("snapshot")
    if "mps" not in runs or "foam" not in runs:
        return None
    if not snap or not snap.get("foam_time"):
        return "no particle snapshot inside the averaging window at a time the VOF also wrote"
    import h5py
    case = os.path.join(runs["foam"]["dir"], "case")
    centres = None
    for t0 in ("0", "constant"):
        if os.path.exists(os.path.join(case, t0, "C")):
            centres = readers.foam_internal_field(os.path.join(case, t0, "C"))
    if centres is None:
        return "no cell centres (%s/0/C: foam_run writes them with postProcess -func writeCellCentres)" % case
    with h5py.File(os.path.join(out, snap["file"]), "r") as f:
        g = f["particles"]
        x, y, speed, kind = (g[n][()] for n in ("x", "y", "speed", "kind"))
    alpha = readers.foam_internal_field(os.path.join(case, snap["foam_time"], "alpha.water"))
    ch = scene["channel"]
    fig, axes = plt.subplots(2, 1, figsize=(12, 6.5), sharex=True)
    fluid = [i for i in range(len(x)) if kind[i] in (0, 3, 4)]
    solid = [i for i in range(len(x)) if kind[i] in (1, 2)]
    sp = [speed[i] for i in fluid]
    sc = axes[0].scatter([x[i] for i in fluid], [y[i] for i in fluid], c=sp, s=1.2, cmap="viridis", vmin=0, vmax=max(sp) if sp else 1)
    axes[0].scatter([x[i] for i in solid], [y[i] for i in solid], c="0.5", s=0.8)
    fig.colorbar(sc, ax=axes[0], label="|u| (m/s)")
    axes[0].set(ylabel="y (m)", title="particles (mps), t = %.2f s, coloured by speed" % snap["t"], ylim=(-0.02, ch["height"]))
    tri = axes[1].tripcolor([c[0] for c in centres], [c[1] for c in centres], alpha, cmap="Blues", vmin=0, vmax=1, shading="gouraud")
    weir_outline(axes[1], ch)
    fig.colorbar(tri, ax=axes[1], label="alpha.water")
    axes[1].set(xlabel="x (m)", ylabel="y (m)", title="VOF (interFoam), t = %s s, alpha.water" % snap["foam_time"], ylim=(-0.02, ch["height"]),
                xlim=(ch["x_in"], ch["x_out"]))
    fig.tight_layout()
    save(fig, os.path.join(out, "snapshot.png"))
    return None


def size_text(r):
    return "%d %s" % (r["cells"], "cells") if "cells" in r else "%d particles" % r["particles"]


def report(out, scene, metrics, snapshot_note):
    description = json.load(open(metrics["scene_file"])).get("description", "")
    lines = ["# %s: particles against VOF" % scene["name"], "", description, "",
             "Scene: `%s`. Every figure is a time mean over the run's window (from 5 s before the run became steady to its end, "
             "or the scene's averaging window) with the temporal standard deviation beside it." % metrics["scene_file"], "",
             "## Runs", "", "| method | resolution (m) | size | threads/ranks | wall time (s) | simulated (s) | steady at (s) | window (s) |",
             "|---|---|---|---|---|---|---|---|"]
    for m, r in metrics["runs"].items():
        lines.append("| %s | %g | %s | %s | %.0f | %.2f | %s | %.1f-%.1f |" % (
            m, r["resolution"], size_text(r), r.get("threads", r.get("ranks")), r["wall_seconds"], r["time_reached"],
            "%.1f" % r["steady_at"] if r["steady_at"] is not None else "-", *r["window_s"]))
    ref = metrics.get("reference")
    lines += ["", "## Hydraulics", "", "| method | upstream depth (m) | its std (m) | depth at the last station (m) |", "|---|---|---|---|"]
    for m, r in metrics["runs"].items():
        lines.append("| %s | %.4f | %.4f | %.4f |" % (m, r["upstream_depth"], r["upstream_depth_std"], r["downstream_depth"]))
    if ref:
        lines += ["", "Reference (%s, condition `%s`): %s." % (ref["source"], ref["condition"],
                                                             ", ".join("%s: eta = %.4f m at x = %g m" % (p["what"], p["eta"], p["x"]) for p in ref["surface"]))]
    lines += ["", "## Agreement", "", "| quantity | pair | RMSE | max abs error | relative L2 | points | units |", "|---|---|---|---|---|---|---|"]

    def g(v):
        return "-" if v is None else "%.4g" % v
    for e in metrics["metrics"]:
        lines.append("| %s | %s | %s | %s | %s | %d | %s |" % (e["quantity"], e["pair"], g(e["rmse"]), g(e["max_abs_error"]), g(e["relative_l2"]),
                                                            e["points"], e["units"]))
    lines += ["", "## Pictures", "", "![surface](surface.png)", "", "![sections](sections.png)", ""]
    if os.path.exists(os.path.join(out, "snapshot.png")) and not snapshot_note:
        lines += ["![snapshot](snapshot.png)", ""]
    elif snapshot_note:
        lines += ["(no snapshot picture: %s)" % snapshot_note, ""]
    files.write_text(os.path.join(out, "report.md"), "\n".join(lines) + "\n")


def main(out):
    metrics = json.load(open(os.path.join(out, "metrics.json")))
    scene = readers.resolve_scene(metrics["scene_file"])
    plot_surface(out, scene, metrics)
    plot_sections(out, scene, metrics)
    note = plot_snapshot(out, scene, metrics)
    report(out, scene, metrics, note)
    print("report:", os.path.join(out, "report.md"))


if __name__ == "__main__":
    ap = Parser(__doc__)
    ap.add_argument("out", metavar="OUT_DIR", help="build/bin/compare's output directory")
    try:
        main(ap.parse().out)
    except readers.InputError as e:
        sys.exit(str(e))
