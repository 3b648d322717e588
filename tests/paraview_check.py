"""ParaView's own readers on a particle run and a VOF run, held against what the runs wrote
(TRUTH_JSON, from tests/paraview_truth.py): particles.xdmf through OpenDataFile() and each XDMF
reader, particles.h5part through OpenDataFile() and the H5Part reader, the VOF case through
OpenDataFile() on its case.foam.
  pvpython tests/paraview_check.py MPS_DIR FOAM_DIR TRUTH_JSON
"""
import json
import os
import sys

from paraview import servermanager
from paraview.simple import Delete, GetSources, OpenDataFile, XDMFReader, Xdmf3ReaderS, Xdmf3ReaderT, H5PartReader

mps_dir, foam_dir, truth_file = sys.argv[1:4]
truth = json.load(open(truth_file))
failures = []


def expect(label, ok, what):
    print("%s %s: %s" % ("ok  " if ok else "FAIL", label, what))
    if not ok:
        failures.append(label)


def close(a, b, rel=1e-9):
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300)


def check_times(label, src, want):
    got = list(src.TimestepValues)
    ok = len(got) == len(want) and all(close(a, b) for a, b in zip(got, want))
    expect(label, ok, "%d times %s, wrote %d %s" % (len(got), got[-1:] if got else [], len(want), want[-1:]))
    return got


def check_particles(label, src, arrays):
    t = truth["particles"]
    times = check_times(label + " steps", src, t["times"])
    if not times:
        return
    src.UpdatePipeline(times[-1])
    info = src.GetDataInformation()
    n = t["points_last"]
    expect(label + " points (last step)", info.GetNumberOfPoints() == n, "%d, wrote %d" % (info.GetNumberOfPoints(), n))
    expect(label + " vertex cells (last step)", info.GetNumberOfCells() == n, "%d, wrote %d" % (info.GetNumberOfCells(), n))
    got = sorted(a.GetName() for a in src.PointData)
    expect(label + " point arrays", got == arrays, "%s, wrote %s" % (got, arrays))
    if "p" in got:
        r, want = src.PointData["p"].GetRange(), t["range_last"]["p"]
        expect(label + " p range (last step)", close(r[0], want[0]) and close(r[1], want[1]), "%s, wrote %s" % (list(r), want))
    b = info.GetBounds()
    want = t["range_last"]["x"] + t["range_last"]["y"]
    expect(label + " x, y bounds (last step)", all(close(a, c) for a, c in zip(b[:4], want)), "%s, wrote %s" % (list(b[:4]), want))


def opened(label, path, reader):
    src = OpenDataFile(path)
    name = src.GetXMLName() if src else None
    expect(label + " default reader", name == reader, "%s, expected %s" % (name, reader))
    return src


all_arrays = truth["particles"]["arrays"]
attributes = [a for a in all_arrays if a not in ("x", "y", "z")]  # the XDMF geometry holds x, y, z
xdmf = os.path.join(mps_dir, "particles.xdmf")
h5part = os.path.join(mps_dir, "particles.h5part")

src = opened("particles.xdmf OpenDataFile", xdmf, "Xdmf3ReaderS")
if src:
    check_particles("particles.xdmf OpenDataFile", src, attributes)
check_particles("particles.xdmf Xdmf3ReaderS", Xdmf3ReaderS(FileName=[xdmf]), attributes)
check_particles("particles.xdmf Xdmf3ReaderT", Xdmf3ReaderT(FileName=[xdmf]), attributes)
check_particles("particles.xdmf XDMFReader", XDMFReader(FileNames=[xdmf]), attributes)
src = opened("particles.h5part OpenDataFile", h5part, "H5PartReader")
if src:
    check_particles("particles.h5part OpenDataFile", src, all_arrays)
check_particles("particles.h5part H5PartReader", H5PartReader(FileName=h5part), all_arrays)

f = truth["foam"]
label = "VOF case/case.foam OpenDataFile"
src = opened(label, os.path.join(foam_dir, "case", "case.foam"), "OpenFOAMReader")
if src:
    want = [t for t in f["times"] if t > 0] if src.SkipZeroTime else f["times"]
    times = check_times(label + " times", src, want)
    if times:
        src.UpdatePipeline(times[-1])
        info = src.GetDataInformation()
        expect(label + " cells", info.GetNumberOfCells() == f["cells"], "%d, mesh has %d" % (info.GetNumberOfCells(), f["cells"]))
        got = sorted(a.GetName() for a in src.CellData)
        expect(label + " cell arrays", got == f["cell_arrays"], "%s, wrote %s" % (got, f["cell_arrays"]))
        if "alpha.water" in got:
            r, want = src.CellData["alpha.water"].GetRange(), f["alpha_range_last"]
            expect(label + " alpha.water range (last time)", close(r[0], want[0], 1e-6) and close(r[1], want[1], 1e-6),
                   "%s, wrote %s" % (list(r), want))

print("paraview_check: %s, %d failed" % (servermanager.vtkSMProxyManager.GetParaViewSourceVersion(), len(failures)))
for s in list(GetSources().values()):  # before sys.exit: the H5Part reader closes its file after HDF5 otherwise
    Delete(s)
sys.exit(1 if failures else 0)
