"""ParaView as a client of our outputs (make test-clients): open every XDMF descriptor that
`make xdmf` writes with ParaView's XDMF reader, step through every time step, and check what
ParaView reads against the HDF5 file, read independently with h5py:

  - the time steps are the union of the series' times (t_over_Tsw, t or alpha of each group with
    `positions`), and each series is present exactly at its own times;
  - a series' block has nv points, the z range of its row of `positions`, the array names of the
    group's vertex fields and, per component, their ranges at that row;
  - the reference mesh is its own block, present at one time only, flat (z = 0) with nv points;
  - a flow plane (fig 14) has one point per grid point and the ranges of u_x, u_z and speed.

It saves one rendered frame per file (the most curved shape, coloured by a vertex field) as
a PNG in OUTDIR for a person to look at. Run under pvbatch (tests/clients/paraview-check.sh does, with
xvfb-run); the expected values come from a second process, this script run by the system python
with --expect, so that h5py's HDF5 and ParaView's never share a process.

    usage: pvbatch tests/clients/paraview-check.py OUTDIR FILE.xmf...
Prints one line per check that failed and per file, then "paraview-check: N passed, M failed".
"""
import json
import math
import os
import subprocess
import sys

TIME_NAMES = ("t_over_Tsw", "t", "alpha")


def expect(h5path):
    """What a reader must find in h5path: the series, the reference mesh, the flow planes."""
    import h5py
    import numpy as np
    out = {"series": {}, "flow": {}, "mesh": None}
    with h5py.File(h5path, "r") as f:
        nv = f["mesh/x0"].shape[0] if "mesh/x0" in f else 0
        if nv:
            x0 = f["mesh/x0"][...]
            out["mesh"] = {"nv": nv, "z": [float(x0[:, 2].min()), float(x0[:, 2].max())]}
        for g in sorted(f.keys()):
            grp = f[g]
            if not isinstance(grp, h5py.Group) or g == "mesh":
                continue
            if nv and "positions" in grp and grp["positions"].ndim == 2 and grp["positions"].shape[1] == 3 * nv:
                P = grp["positions"][...]
                rows = P.shape[0]
                # the time: the first of TIME_NAMES that is monotonic along the rows, else the row number
                mono = lambda v: bool(np.all(np.diff(v) > 0) or np.all(np.diff(v) < 0))
                t = next((grp[n][...] for n in TIME_NAMES if n in grp and grp[n].shape == (rows,) and mono(grp[n][...])),
                         np.arange(rows, dtype=float))
                fields = {}
                for name, ds in grp.items():
                    if name == "positions" or not isinstance(ds, h5py.Dataset) or ds.ndim != 2 or ds.shape[0] != rows:
                        continue
                    if ds.shape[1] == nv or ds.shape[1] == 3 * nv:
                        v = ds[...].reshape(rows, nv, -1)
                        fields[name] = [[[float(v[k, :, c].min()), float(v[k, :, c].max())] for c in range(v.shape[2])] for k in range(rows)]
                out["series"][g] = {"t": [float(x) for x in t], "nv": nv,
                                    "z": [[float(P[k, 2::3].min()), float(P[k, 2::3].max())] for k in range(rows)], "fields": fields}
            elif all(n in grp for n in ("x", "z", "u_x", "u_z")):
                d = {n: [float(grp[n][...].min()), float(grp[n][...].max())] for n in ("x", "z", "u_x", "u_z", "speed") if n in grp}
                d["n"] = int(grp["x"].shape[0])
                out["flow"][g] = d
    return out


def close(a, b, tol=1e-9):
    return abs(a - b) <= tol * max(1.0, abs(a), abs(b))


def check(xmf, outdir, counts):
    from paraview import simple as pv

    nfail = [0]

    def ok(cond, what):
        counts[0 if cond else 1] += 1
        if not cond:
            nfail[0] += 1
            if nfail[0] <= 10:
                print("paraview-check: FAIL %s: %s" % (os.path.basename(xmf), what))
        return cond

    h5 = xmf[:-4] + ".h5"
    exp = json.loads(subprocess.run(["/usr/bin/python3", __file__, "--expect", h5], check=True, capture_output=True, text=True).stdout)
    r = pv.XDMFReader(FileNames=[xmf])
    r.UpdatePipelineInformation()
    steps = list(r.TimestepValues or [])
    want = sorted(set(t for s in exp["series"].values() for t in s["t"]))
    bad = [(a, b) for a, b in zip(steps, want) if not close(a, b)]
    ok(len(steps) == len(want) and not bad, "%d time steps, the series have %d distinct times; first differing pair %s" %
       (len(steps), len(want), bad[:1]))
    ref_seen = 0
    for t in steps or [0.0]:
        r.UpdatePipeline(t)
        d = pv.servermanager.Fetch(r)
        blocks = {}
        if d.IsA("vtkMultiBlockDataSet"):
            for i in range(d.GetNumberOfBlocks()):
                blocks[d.GetMetaData(i).Get(d.NAME())] = d.GetBlock(i)
        else:
            blocks[None] = d
        for g, s in exp["series"].items():
            rows = [k for k, tk in enumerate(s["t"]) if close(tk, t)]
            b = blocks.get(g)
            if not rows:
                ok(b is None or b.GetNumberOfPoints() == 0, "%s drawn at t = %g, not one of its times" % (g, t))
                continue
            k = rows[0]
            if not ok(b is not None and b.GetNumberOfPoints() == s["nv"], "%s at t = %g: %s points, want %d" %
                      (g, t, b.GetNumberOfPoints() if b else "no", s["nv"])):
                continue
            z = b.GetPoints().GetData().GetRange(2)
            ok(close(z[0], s["z"][k][0]) and close(z[1], s["z"][k][1]), "%s row %d: z range %s, the file's %s" % (g, k, z, s["z"][k]))
            pd = b.GetPointData()
            names = sorted(pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays()))
            ok(names == sorted(s["fields"]), "%s row %d: arrays %s, the file's %s" % (g, k, names, sorted(s["fields"])))
            for name, rng in s["fields"].items():
                a = pd.GetArray(name)
                if a is None:
                    continue
                ok(a.GetNumberOfComponents() == len(rng[k]), "%s/%s: %d components, want %d" % (g, name, a.GetNumberOfComponents(), len(rng[k])))
                for c in range(min(a.GetNumberOfComponents(), len(rng[k]))):
                    got = a.GetRange(c)
                    ok(close(got[0], rng[k][c][0]) and close(got[1], rng[k][c][1]),
                       "%s/%s row %d component %d: range %s, the file's %s" % (g, name, k, c, got, rng[k][c]))
        m = exp["mesh"]
        if m is not None:
            name = "reference" if exp["series"] else "mesh"
            b = blocks.get(name)
            if b is not None and b.GetNumberOfPoints() > 0:
                ref_seen += 1
                z = b.GetPoints().GetData().GetRange(2)
                ok(b.GetNumberOfPoints() == m["nv"] and close(z[0], m["z"][0]) and close(z[1], m["z"][1]),
                   "reference mesh at t = %g: %d points, z %s" % (t, b.GetNumberOfPoints(), z))
        for g, fl in exp["flow"].items():
            b = blocks.get(g)
            if not ok(b is not None and b.GetNumberOfPoints() == fl["n"], "flow plane %s: %s points, want %d" %
                      (g, b.GetNumberOfPoints() if b else "no", fl["n"])):
                continue
            pts = b.GetPoints().GetData()
            for c, n in ((0, "x"), (2, "z")):
                got = pts.GetRange(c)
                ok(close(got[0], fl[n][0]) and close(got[1], fl[n][1]), "flow plane %s: %s range %s, the file's %s" % (g, n, got, fl[n]))
            v = b.GetPointData().GetArray("velocity")
            if ok(v is not None and v.GetNumberOfComponents() == 3, "flow plane %s: no 3-component velocity" % g):
                for c, n in ((0, "u_x"), (2, "u_z")):
                    got = v.GetRange(c)
                    ok(close(got[0], fl[n][0]) and close(got[1], fl[n][1]), "flow plane %s: %s range %s, the file's %s" % (g, n, got, fl[n]))
            if "speed" in fl:
                sp = b.GetPointData().GetArray("speed")
                ok(sp is not None and close(sp.GetRange()[0], fl["speed"][0]) and close(sp.GetRange()[1], fl["speed"][1]),
                   "flow plane %s: speed range" % g)
    if exp["mesh"] is not None:
        ok(ref_seen == (1 if exp["series"] else max(1, len(steps))),
           "the reference mesh was drawn at %d of %d time steps" % (ref_seen, max(1, len(steps))))
    # one frame for a person: the most curved shape of the series (at a time that no other series
    # has, so that one shape is drawn), coloured by its first vertex field; a flow plane as points
    # coloured by speed, seen along y
    view = pv.CreateRenderView()
    view.ViewSize = [800, 600]
    best, tbest = -1.0, steps[-1] if steps else 0.0
    for g, s in exp["series"].items():
        others = [t for h, o in exp["series"].items() if h != g for t in o["t"]]
        for k, tk in enumerate(s["t"]):
            dz = s["z"][k][1] - s["z"][k][0]
            if dz > best and not any(close(tk, u) for u in others):
                best, tbest, fields = dz, tk, sorted(s["fields"])
    view.ViewTime = tbest
    disp = pv.Show(r, view)
    if exp["flow"]:
        fields = ["speed"]
        disp.SetRepresentationType("Points")
        disp.PointSize = 4
    if best >= 0 or exp["flow"]:
        if fields:
            pv.ColorBy(disp, ("POINTS", fields[0]))
            disp.RescaleTransferFunctionToDataRange(True, False)
    view.CameraPosition = [0, -6, 0] if exp["flow"] else [2.2, -2.6, 1.6]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    png = os.path.join(outdir, os.path.basename(xmf)[:-4] + ".png")
    pv.SaveScreenshot(png, view, ImageResolution=[800, 600])
    ok(os.path.getsize(png) > 2000, "the rendered frame %s is empty" % png)
    pv.Delete(disp)
    pv.Delete(view)
    pv.Delete(r)
    print("paraview-check: %s: %d time steps, %d series, %d flow planes, reference mesh at %d step(s), %d failed%s, frame %s" %
          (os.path.basename(xmf), len(steps), len(exp["series"]), len(exp["flow"]), ref_seen, nfail[0],
           " (10 shown)" if nfail[0] > 10 else "", png))


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--expect":
        json.dump(expect(sys.argv[2]), sys.stdout)
        return 0
    if len(sys.argv) < 3:
        sys.stderr.write("usage: pvbatch tests/clients/paraview-check.py OUTDIR FILE.xmf...\n")
        return 2
    counts = [0, 0]
    for x in sys.argv[2:]:
        check(os.path.abspath(x), sys.argv[1], counts)
    print("paraview-check: %d passed, %d failed" % tuple(counts))
    return 1 if counts[1] else 0


if __name__ == "__main__":
    sys.exit(main())
