"""The stability measures of one run, for scripts/campaign's report (issue: stiff and extreme
cases), read from what the run wrote:

  scheme          mps: run.json pressure_scheme; foam: "vof maxCo C" from its scene
  failed_time     when a diverged run stopped (run.json)
  dt_mean, dt_min the time step: time reached / steps, and (mps) the smallest taken
  max_speed       the largest water speed: mps, every particle snapshot (and the probes' max_speed
                  when the scene writes it); foam, cells with alpha.water > 0.5 in the last time
  max_speed_at_rest  still water: the same from 0.4 s after the settling drag stops (the window
                  of the still-water check, tests/test_hydrostatic.cpp) to the end
  mass_error      open channels: q_out / q_in - 1 over the averaging window (run.json
                  hydraulics); closed mps tanks: the mean n/n0 - 1 of the fluid particles not on
                  the free surface in the last snapshot (particle masses are fixed, so this is
                  the volume the weakly compressible fluid lost); closed foam: none
  pressure_noise  still water (the campaign entry's still_water_level h), completed runs: the
                  standard deviation of p - rho g (h - y) over the fluid particles not on the
                  free surface in the last snapshot
  peak_pressure   the largest pressure at the scene's pressure probes (probes.csv p0, p1, ...)
  peak_pressure_10ms  the largest mean over 10 ms (PEAK_WINDOW) at those probes: what a pressure
                  sensor with that response time reads; a single sample of an impact in either
                  particle scheme swings by 50-100% from one probe interval to the next
The scene's values (gravity, density, free_surface_beta, settling, max_courant) are those of the
run's scene resolved by `mps scene` (every default filled in).
"""
import glob
import math
import os
import re

from weirlab import readers

PEAK_WINDOW = 0.01  # s, peak_pressure_10ms


def _probes(d):
    try:
        return readers.csv_dicts(os.path.join(d, "probes.csv"))
    except OSError:
        return []


def _finite(v):
    return v is not None and isinstance(v, (int, float)) and math.isfinite(v)


def _snapshots(d):
    """(time, fields) of each particle snapshot in d/particles.h5part, fields as numpy arrays."""
    path = os.path.join(d, "particles.h5part")
    if not os.path.exists(path):
        return
    import h5py
    with h5py.File(path, "r") as f:
        for name in sorted(f.keys(), key=lambda k: int(k.split("#")[1])):
            try:
                g = f[name]
                yield g.attrs["TimeValue"], {k: g[k][:] for k in ("x", "y", "u", "v", "p", "n", "kind")}
            except KeyError:  # a link whose snapshot file is gone
                continue


def _mps(d, r, still_water_level):
    out = {"scheme": r.get("pressure_scheme", "weakly_compressible")}
    ts = r.get("time_step", {})
    out["dt_min"] = ts.get("min")
    scene = readers.run_scene(d, "--method", "mps")
    n0 = r.get("n0")
    beta = scene["mps"]["free_surface_beta"]
    g = math.hypot(*scene["gravity"])
    rho = scene["fluid"]["density"]
    # no settling: at rest from 0.4 s
    at_rest = (scene["settling"]["until"] if "settling" in scene else 0.0) + 0.4 if still_water_level else None
    speed, rest, last = None, None, None
    for t, s in _snapshots(d):
        fluid = s["kind"] == 0
        if fluid.any():
            v = float(((s["u"][fluid] ** 2 + s["v"][fluid] ** 2) ** 0.5).max())
            speed = v if speed is None else max(speed, v)
            if at_rest is not None and t >= at_rest:
                rest = v if rest is None else max(rest, v)
        last = s
    probes = _probes(d)
    if probes and "max_speed" in probes[0]:
        v = max(float(p["max_speed"]) for p in probes)
        speed = v if speed is None else max(speed, v)
        late = [float(p["max_speed"]) for p in probes if at_rest is not None and float(p["t"]) >= at_rest]
        if late:
            rest = max(late) if rest is None else max(rest, max(late))
    out["max_speed"] = speed
    out["max_speed_at_rest"] = rest
    p_cols = [k for k in (probes[0].keys() if probes else []) if re.fullmatch(r"p\d+", k)]
    peaks = [float(p[k]) for p in probes for k in p_cols if math.isfinite(float(p[k]))]  # NaN: no water at the probe
    if peaks:
        out["peak_pressure"] = max(peaks)
        t = [float(p["t"]) for p in probes]
        best = None
        for k in p_cols:
            v = [float(p[k]) for p in probes]
            for i in range(len(t)):
                w, j = [], i
                while j < len(t) and t[j] < t[i] + PEAK_WINDOW - 1e-12:
                    if math.isfinite(v[j]):
                        w.append(v[j])
                    j += 1
                if len(w) >= 2:
                    m = sum(w) / len(w)
                    best = m if best is None else max(best, m)
        out["peak_pressure_10ms"] = best
    hyd = r.get("hydraulics")
    if hyd and _finite(hyd.get("q_in")) and hyd["q_in"] > 0:
        out["mass_error"], out["mass_error_kind"] = hyd["q_out"] / hyd["q_in"] - 1, "q_out/q_in - 1"
    elif last is not None and n0:
        inner = (last["kind"] == 0) & (last["n"] > beta * n0)
        if inner.any():
            out["mass_error"], out["mass_error_kind"] = float((last["n"][inner] / n0).mean() - 1), "mean n/n0 - 1"
            if still_water_level and r.get("status") == "completed":  # a diverged run's last snapshot may be its start
                dev = last["p"][inner] - rho * g * (still_water_level - last["y"][inner])
                out["pressure_noise"] = float(dev.std())
    return out


def _foam(d, r):
    co = readers.run_scene(d)["foam"]["max_courant"]
    out = {"scheme": "vof maxCo %g" % co}
    hyd = r.get("hydraulics")
    if hyd and _finite(hyd.get("q_in")) and hyd["q_in"] > 0:
        out["mass_error"], out["mass_error_kind"] = hyd["q_out"] / hyd["q_in"] - 1, "q_out/q_in - 1"
    times = []
    for t in glob.glob(os.path.join(d, "case", "[0-9]*")):
        try:
            times.append((float(os.path.basename(t)), t))
        except ValueError:
            pass
    times = [t for t in sorted(times) if os.path.exists(os.path.join(t[1], "U")) and os.path.exists(os.path.join(t[1], "alpha.water"))]
    if times and times[-1][0] > 0:
        U = readers.foam_internal_field(os.path.join(times[-1][1], "U"))
        a = readers.foam_internal_field(os.path.join(times[-1][1], "alpha.water"))
        if isinstance(U, list) and isinstance(a, list) and len(U) == len(a):
            wet = [math.sqrt(u[0] ** 2 + u[1] ** 2) for u, al in zip(U, a) if al > 0.5]
            out["max_speed"] = max(wet) if wet else None
    return out


def measures(d, r, method, still_water_level):
    """The stability measures of the run in d whose run.json is r (None for what does not apply)."""
    out = {k: None for k in ("scheme", "failed_time", "dt_mean", "dt_min", "max_speed", "max_speed_at_rest", "mass_error", "mass_error_kind",
                             "pressure_noise", "peak_pressure", "peak_pressure_10ms")}
    if not r or r.get("status") in (None, "not run"):
        return out
    out["failed_time"] = r.get("failed_time")
    if r.get("steps") and _finite(r.get("time_reached")):
        out["dt_mean"] = r["time_reached"] / r["steps"]
    out.update(_mps(d, r, still_water_level) if method == "mps" else _foam(d, r))
    return out


def _g(v, fmt="%.3g"):
    return "" if v is None else (fmt % v if isinstance(v, float) else str(v))


def markdown_table(name, rows):
    """The runs as a markdown table: where each scheme holds and where, why and when it failed."""
    lines = ["# %s" % name, "",
             "| run | scheme | DL or cell (m) | status | mass error | largest speed (m/s) | pressure noise (Pa) "
             "| peak pressure, 10 ms mean (Pa) | dt mean (min) (s) | wall (s) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        status = r["status"] or ""
        if status == "diverged":
            status = "diverged at t = %s s: %s" % (_g(r["failed_time"]), (r["reason"] or "").replace("|", "/"))
        mass = "" if r["mass_error"] is None else "%.2e (%s)" % (r["mass_error"], r["mass_error_kind"])
        dt = _g(r["dt_mean"]) + ("" if r["dt_min"] is None else " (%s)" % _g(r["dt_min"]))
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["id"], _g(r["scheme"]), _g(r["resolution"], "%g"), status, mass,
            _g(r["max_speed"]) + ("" if r.get("max_speed_at_rest") is None else " (%s at rest)" % _g(r["max_speed_at_rest"])),
            _g(r["pressure_noise"]),
            "" if r["peak_pressure"] is None else "%.0f, %s" % (r["peak_pressure"], _g(r["peak_pressure_10ms"], "%.0f")), dt, _g(r["wall_seconds"], "%.1f")))
    return "\n".join(lines) + "\n"
