#!/usr/bin/python3
"""The VOF side's water surface (foam_cases/collect.py): the 0.5 crossing of alpha.water on a
sampled vertical line, on a synthetic step in fluid fraction.

The step is water below y = h on a column of cells of size dz: each cell holds its volume
fraction alpha_k of water, and the line samples it the way interFoam's `cellPoint` scheme does
on a uniform column (linear between cell centres, since a face's point value is the mean of the
two cells beside it), at the spacing foam_cases/render.py plans (about dz/2, not aligned with the
cells). The particles' definition is tested on the same step in tests/test_fluid_fraction.cpp.

Linear interpolation between cell centres puts the crossing of a cell holding a fraction f of
water at c + (f - 1/2)/f dz instead of h = c + (f - 1/2) dz (f >= 1/2, and symmetrically below):
at most (3/2 - sqrt 2) dz = 0.0858 dz off, at f = 1/sqrt 2, and exact when h is on a cell face
or halves a cell. A sharper or blunter definition fails these bounds.

    /usr/bin/python3 tests/test_collect.py SOURCE_DIR
"""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(sys.argv.pop(1) if len(sys.argv) > 1 else ".", "foam_cases"))
import collect  # noqa: E402

DZ = 0.004
BOUND = (1.5 - math.sqrt(2)) * DZ


def alpha_cell(k, h):
    """Volume fraction of water in cell k (k dz to (k + 1) dz) under a step at h."""
    return min(1.0, max(0.0, (h - k * DZ) / DZ))


def cell_point(y, h):
    """alpha at height y, linear between the cell centres (k + 1/2) dz."""
    c = y / DZ - 0.5
    k = math.floor(c)
    s = c - k
    a0, a1 = alpha_cell(max(k, 0), h), alpha_cell(k + 1, h)
    return a0 + s * (a1 - a0)


def line(h, offset, top=0.14):
    """Rows x, y, z, alpha as collect.py reads them, bed to top every 0.49 dz, shifted by offset."""
    rows, y = [], 1e-6 + offset * DZ
    while y < top:
        rows.append((0.0, y, 0.0, cell_point(y, h)))
        y += 0.49 * DZ
    return rows


class StepSurface(unittest.TestCase):
    def test_on_a_cell_face_or_halving_a_cell_it_is_exact(self):
        for h in (15 * DZ, 15.5 * DZ, 21 * DZ):
            for offset in (0.0, 0.13, 0.37):
                self.assertAlmostEqual(collect.vertical_surface(line(h, offset)), h, delta=1e-9 * DZ,
                                       msg="h = %g, offset %g" % (h, offset))

    def test_anywhere_within_the_bound_of_linear_interpolation(self):
        worst = 0.0
        for i in range(201):
            h = 0.06 + i * DZ / 200
            for offset in (0.0, 0.13, 0.37):
                e = abs(collect.vertical_surface(line(h, offset)) - h)
                self.assertLessEqual(e, BOUND + 1e-12, "h = %g, offset %g" % (h, offset))
                worst = max(worst, e)
        # the bound is reached (f = 1/sqrt 2 lies on the sweep): the test sees the definition
        self.assertGreater(worst, 0.95 * BOUND)

    def test_a_smeared_interface_crosses_at_its_middle(self):
        # alpha falling linearly from 1 to 0 over three cells about h, as an interface smeared by
        # the scheme does: the crossing is h (linear data is interpolated exactly)
        h = 0.0613
        rows = [(0.0, y, 0.0, min(1.0, max(0.0, 0.5 - (y - h) / (3 * DZ)))) for y in
                (1e-6 + k * 0.49 * DZ for k in range(70))]
        self.assertAlmostEqual(collect.vertical_surface(rows), h, delta=1e-12)

    def test_dry_and_full_lines(self):
        # no water: the wet end (bed); water to the top: the top sample
        dry = line(-1.0, 0.0)
        full = line(1.0, 0.0)
        self.assertEqual(collect.vertical_surface(dry), dry[0][1])
        self.assertEqual(collect.vertical_surface(full), full[-1][1])


if __name__ == "__main__":
    unittest.main()
