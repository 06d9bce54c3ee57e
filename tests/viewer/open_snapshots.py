# SPDX-License-Identifier: MIT
# pvbatch side of test_paraview.sh: opens DIR/snapshots.xmf with each of ParaView's XDMF readers,
# checks what they read against DIR/snapshots.h5 and DIR/summary.json, and renders the last frame.
#
#   pvbatch open_snapshots.py DIR            check (no display needed)
#   pvbatch open_snapshots.py DIR PNG        render the last frame (needs an X display)
#
# Checked for every reader and every saved step: one point per particle (summary.json's flowing +
# base particles; frozen set on the base ones),
# the arrays id, velocity, spin, frozen and diameter on the points, the points' coordinates equal to
# /snapshots/<step>/position and every array equal to its dataset (doubles bit for bit, as they
# pass through no arithmetic), the reader's time steps equal to the snapshots' times.
# Rendered: spheres of diameter d (Glyph, scaled by the diameter array) coloured by |velocity|.
import json
import sys

import h5py
import numpy as np
from paraview import servermanager
from paraview.simple import (ColorBy, Glyph, GetActiveViewOrCreate, GetScalarBar, Render, SaveScreenshot,
                             Show, XDMFReader, Xdmf3ReaderS, Xdmf3ReaderT)
from vtk.numpy_interface import dataset_adapter as dsa

ARRAYS = ("id", "velocity", "spin", "frozen", "diameter")
READERS = {"XDMFReader": lambda f: XDMFReader(FileNames=[f]),
           "Xdmf3ReaderS": lambda f: Xdmf3ReaderS(FileName=[f]),
           "Xdmf3ReaderT": lambda f: Xdmf3ReaderT(FileName=[f])}


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def check_reader(name, reader, frames, n, base):
    times = list(reader.TimestepValues)
    want_times = [f["time"] for f in frames.values()]
    if len(times) != len(frames) or not np.allclose(times, want_times, rtol=1e-6, atol=0):
        fail(f"{name}: time steps {times}, snapshots.h5 has {want_times}")
    for (step, want), t in zip(frames.items(), times):
        reader.UpdatePipeline(time=t)  # not simple.UpdatePipeline: it takes time 0.0 for "no time given"
        data = dsa.WrapDataObject(servermanager.Fetch(reader))
        if data.GetNumberOfPoints() != n:
            fail(f"{name}, step {step}: {data.GetNumberOfPoints()} points, summary.json has {n} particles")
        if not np.array_equal(np.asarray(data.Points), want["position"]):
            fail(f"{name}, step {step}: point coordinates differ from /snapshots/{step}/position")
        for a in ARRAYS:
            if a not in data.PointData.keys():
                fail(f"{name}, step {step}: no point array {a!r} (has {list(data.PointData.keys())})")
            got = np.asarray(data.PointData[a])
            if got.shape != want[a].shape or not np.array_equal(got, want[a]):
                fail(f"{name}, step {step}: array {a!r} {got.dtype}{got.shape} differs from the dataset "
                     f"{want[a].dtype}{want[a].shape}")
        if int(np.count_nonzero(want["frozen"])) != base:
            fail(f"{name}, step {step}: frozen is set on {np.count_nonzero(want['frozen'])} points, "
                 f"summary.json has {base} base particles")
    print(f"{name}: {len(frames)} steps, {n} points, arrays {', '.join(ARRAYS)} and positions equal to snapshots.h5")


def render(reader, t, png):
    view = GetActiveViewOrCreate("RenderView")
    view.ViewTime = t
    view.ViewSize = [800, 800]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    spheres = Glyph(Input=reader, GlyphType="Sphere")
    spheres.OrientationArray = ["POINTS", "No orientation array"]
    spheres.ScaleArray = ["POINTS", "diameter"]
    spheres.ScaleFactor = 1.0
    spheres.GlyphMode = "All Points"
    spheres.GlyphType.ThetaResolution = 16
    spheres.GlyphType.PhiResolution = 12
    display = Show(spheres, view)
    ColorBy(display, ("POINTS", "velocity", "Magnitude"))
    display.RescaleTransferFunctionToDataRange(True, False)
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(display.LookupTable, view)
    bar.Title, bar.ComponentTitle = "speed / (g d)^1/2", ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.RangeLabelFormat = "%.0f"
    # Height up, flow (+x) to the right, seen along -z and a little from the side to show the depth.
    view.CameraFocalPoint = [5.0, 18.0, 2.5]
    view.CameraPosition = [5.0 + 30.0, 18.0 + 12.0, 2.5 + 100.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.ResetCamera(False)
    Render(view)
    SaveScreenshot(png, view, ImageResolution=[800, 800], TransparentBackground=0)


def main():
    out = sys.argv[1]
    with open(f"{out}/summary.json") as f:
        summary = json.load(f)
    n = int(summary["particles"]) + int(summary["base_particles"])
    # Read into memory and closed before ParaView opens the file: its HDF5 library is not h5py's.
    with h5py.File(f"{out}/snapshots.h5", "r") as h5:
        frames = {int(k): {"time": float(g.attrs["time"]), **{a: g[a][()] for a in ARRAYS + ("position",)}}
                  for k, g in h5["snapshots"].items()}
    frames = dict(sorted(frames.items()))
    if len(frames) < 2:
        fail(f"snapshots.h5 holds {len(frames)} snapshots; the test needs a time series of at least 2")
    if len(sys.argv) > 2:
        render(XDMFReader(FileNames=[f"{out}/snapshots.xmf"]), list(frames.values())[-1]["time"], sys.argv[2])
        print(f"rendered {sys.argv[2]}")
        return
    for name, make in READERS.items():
        check_reader(name, make(f"{out}/snapshots.xmf"), frames, n, int(summary["base_particles"]))


main()
