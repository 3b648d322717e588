#!/usr/bin/python3
"""scripts/still_water.py on the semi-implicit still tank with its block's top lowered to 0.0985 m:
the fill takes 26 hexagonal rows, whose top face is at 0.0968 m, and the pressure at the three
probes follows the weight of that water, rho g (0.0968 - y) within 0.5%, not the block's
rho g (0.0985 - y) (the top probe 7% below it): the still-water checks' level is the water the
start lattice holds (mps/lattice.hpp filled_faces). Also: --sound-speed with the semi-implicit
scheme is refused.

    /usr/bin/python3 tests/test_still_water.py SOURCE_DIR MPS_BINARY
"""
import os
import subprocess
import sys
import tempfile
import unittest

SOURCE, MPS = sys.argv.pop(1), sys.argv.pop(1)
SCRIPT = os.path.join(SOURCE, "scripts", "still_water.py")


def table(out):
    rows = [l.split("|")[1:-1] for l in out.splitlines() if l.startswith("| 0")]
    return [(float(y), float(p), float(b.strip(" %")), float(f.strip(" %"))) for y, p, b, f in rows]


class StillWaterLevel(unittest.TestCase):
    def test_pressure_follows_the_filled_rows(self):
        with tempfile.TemporaryDirectory() as d:
            r = subprocess.run(["/usr/bin/python3", SCRIPT, d, "--scheme", "semi_implicit", "--block-top", "0.0985", "--mps", MPS],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("filled rows' top face 0.09678 m", r.stdout)
            t = table(r.stdout)
            self.assertEqual(len(t), 3)
            rho_g = 1000 * 9.81
            dy = 0.004 * (2 / 3 ** 0.5) ** 0.5 * 3 ** 0.5 / 2  # the hexagonal rows at DL = 4 mm (lattice.hpp)
            top = 26 * dy
            for y, p, vs_block, vs_fill in t:
                self.assertLess(abs(vs_fill), 0.5, "y = %g m: %.1f Pa against rho g (26 dy - y)" % (y, p))
                # the printed percentages from the printed pressure (0.1 Pa: 0.05% at the top probe)
                self.assertAlmostEqual(vs_fill, 100 * (p / (rho_g * (top - y)) - 1), delta=0.05)
                self.assertAlmostEqual(vs_block, 100 * (p / (rho_g * (0.0985 - y)) - 1), delta=0.05)
            self.assertLess(t[0][2], -5, "the top probe against the block's top")

    def test_sound_speed_needs_an_equation_of_state(self):
        with tempfile.TemporaryDirectory() as d:
            r = subprocess.run(["/usr/bin/python3", SCRIPT, d, "--scheme", "semi_implicit", "--sound-speed", "45", "--mps", MPS],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 1)  # bad input (docs/design.md, "Errors")
            self.assertRegex(r.stderr, r"error: \(command line\): --sound-speed: ")


if __name__ == "__main__":
    unittest.main()
