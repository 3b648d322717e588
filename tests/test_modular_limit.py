#!/usr/bin/python3
"""The modular limit read off a tailwater sweep (scripts/plot_modular_limit.py): the tailwater at
which the upstream level has risen 1 mm above free flow, by linear interpolation between the two
runs that bracket the rise, on curves whose crossing is known exactly; and the campaign report's
verdict on the rise at the paper's tailwater, on run directories whose depths and temporal
standard deviations are known exactly.

    /usr/bin/python3 tests/test_modular_limit.py SOURCE_DIR
"""
import json
import math
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(sys.argv.pop(1) if len(sys.argv) > 1 else ".", "scripts"))
from plot_modular_limit import crossing, report  # noqa: E402

REFERENCE = {"conditions": {"free": {"upstream_depth_m": 0.171},
                            "modular_limit": {"upstream_depth_m": 0.1757, "tailwater_depth_m": 0.1445}}}
TOLERANCES = {"rise_tolerance": 0.0015, "upstream_depth_tolerance": 0.003}


def fake_run(root, rid, method, tailwater, mean, amplitude):
    """A steady run whose upstream depth over its (5, 10] s window is mean + amplitude sin(2 pi t):
    its temporal standard deviation is amplitude / sqrt 2 (whole periods sampled evenly)."""
    d = os.path.join(root, "runs", rid)
    os.makedirs(d)
    outflow = {"type": "tailwater", "depth": tailwater} if tailwater else {"type": "free"}
    json.dump({"outflow": outflow}, open(os.path.join(d, "scene.json"), "w"))
    json.dump({"method": method, "resolution": 0.01, "status": "completed",
               "hydraulics": {"steady": True, "upstream_depth": mean, "averaging_window_s": [5.005, 10.0]}},
              open(os.path.join(d, "run.json"), "w"))
    with open(os.path.join(d, "probes.csv"), "w") as f:
        f.write("t,upstream_depth\n")
        for k in range(1000):  # t = 0.01 .. 10.0 s; the window holds 500 samples, 5 whole periods
            t = 0.01 * (k + 1)
            f.write("%.2f,%.9f\n" % (t, mean + amplitude * math.sin(2 * math.pi * t) + (0.05 if t < 5 else 0)))


class ModularLimit(unittest.TestCase):
    def test_a_linear_rise_crosses_where_the_line_does(self):
        # h = 0.170 + 0.2 (t - 0.12) for t >= 0.12: 1 mm above 0.170 at t = 0.125
        pts = [(0.10, 0.170), (0.12, 0.170), (0.13, 0.172), (0.15, 0.176)]
        self.assertAlmostEqual(crossing(pts, 0.171), 0.125, places=12)

    def test_the_first_crossing_of_a_curve_that_dips_again(self):
        pts = [(0.10, 0.170), (0.11, 0.1715), (0.12, 0.1705), (0.13, 0.173)]
        self.assertAlmostEqual(crossing(pts, 0.171), 0.10 + 0.01 * (1.0 / 1.5), places=12)

    def test_a_rise_that_never_reaches_the_level_is_not_bracketed(self):
        self.assertIsNone(crossing([(0.10, 0.170), (0.15, 0.1705)], 0.171))
        self.assertIsNone(crossing([(0.10, 0.172), (0.15, 0.175)], 0.171))  # above it from the first run


class ModularLimitReport(unittest.TestCase):
    def sweep(self, rise_at_paper):
        tmp = tempfile.TemporaryDirectory()
        self.addCleanup(tmp.cleanup)
        root = tmp.name
        fake_run(root, "free", "mps", None, 0.1710, 0.0010)
        fake_run(root, "tw0125", "mps", 0.125, 0.1714, 0.0008)
        fake_run(root, "tw0135", "mps", 0.135, 0.1730, 0.0008)
        fake_run(root, "tw01445", "mps", 0.1445, 0.1710 + rise_at_paper, 0.0006)
        return report([root], root, REFERENCE, TOLERANCES)[("mps", 0.01)], root

    def test_the_rise_and_its_std_are_the_runs_and_pass_within_the_tolerance(self):
        r, root = self.sweep(0.0040)
        self.assertAlmostEqual(r["rise_at_paper_tailwater"], 0.0040, places=9)
        self.assertAlmostEqual(r["free_std"], 0.0010 / math.sqrt(2), places=6)  # the window's samples only
        self.assertTrue(r["rise_pass"])      # 4.0 mm against 4.7 +- 1.5 mm
        self.assertTrue(r["upstream_pass"])  # 0.1750 m against 0.1757 +- 3 mm
        # +1 mm at 0.125 + 0.6/1.6 of the way to 0.135 m
        self.assertAlmostEqual(r["modular_limit_tailwater"], 0.125 + 0.01 * 0.6 / 1.6, places=9)
        self.assertTrue(os.path.exists(os.path.join(root, "modular_limit.png")))
        self.assertIn("4.0 pass", open(os.path.join(root, "modular_limit.md")).read())

    def test_a_rise_outside_the_tolerance_fails(self):
        r, root = self.sweep(0.0030)  # 1.7 mm short of the paper's 4.7 mm
        self.assertFalse(r["rise_pass"])
        self.assertTrue(r["upstream_pass"])  # 0.1740 m is within 3 mm of 0.1757 m
        self.assertIn("3.0 FAIL", open(os.path.join(root, "modular_limit.md")).read())


if __name__ == "__main__":
    unittest.main()
