#!/usr/bin/python3
"""Where a stopped VOF run continues from (scripts/foam_run --restart):

    resume.py CASE_DIR

The latest time directory written completely in every part of the case (the case itself when
serial, each processor* when decomposed): a time whose fields U, p_rgh and alpha.water all end
with OpenFOAM's closing banner. Later time directories (a write cut off by the kill, or a time
one processor reached and another did not) are removed, so interFoam's `startFrom latestTime`
picks this one. Prints the time and the number of processors (0 when serial); exits 1 with a
message when no time after 0 was written completely.
"""
import os
import re
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts"))
from weirlab.cli import Parser  # noqa: E402

FIELDS = ("U", "p_rgh", "alpha.water")
BANNER = "// ************************************************************************* //"


def written_times(d):
    return sorted((float(n), n) for n in os.listdir(d) if re.fullmatch(r"[0-9.eE+-]+", n) and os.path.isdir(os.path.join(d, n)))


def complete(time_dir):
    for f in FIELDS:
        p = os.path.join(time_dir, f)
        try:
            with open(p, "rb") as fh:
                fh.seek(max(0, os.path.getsize(p) - 200))
                if BANNER.encode() not in fh.read():
                    return False
        except OSError:
            return False
    return True


def latest_complete(case):
    """(the latest time after 0 written completely in every part, the parts' directories), or
    (None, parts) when there is none."""
    parts = sorted(os.path.join(case, d) for d in os.listdir(case) if re.fullmatch(r"processor\d+", d)) if os.path.isdir(case) else []
    roots = parts or [case]
    good = None  # the times complete in every part
    for r in roots:
        times = {t for t, n in written_times(r) if t > 0 and complete(os.path.join(r, n))} if os.path.isdir(r) else set()
        good = times if good is None else good & times
    return (max(good) if good else None), parts


def main(case):
    t, parts = latest_complete(case)
    roots = parts or [case]
    if t is None:
        sys.exit("error: %s: time directories: one after 0 written completely (U, p_rgh, alpha.water) in %s, got none: "
                 "nothing to continue from; run afresh" % (case, "every processor* directory" if parts else "the case"))
    for r in roots:
        for tt, n in written_times(r):
            if tt > t:
                shutil.rmtree(os.path.join(r, n))
    print("%.10g %d" % (t, len(parts)))


if __name__ == "__main__":
    ap = Parser(__doc__)
    ap.add_argument("case", metavar="CASE_DIR")
    main(ap.parse().case)
