# The pressure on the body at the instant of the peak shoulder moment, rendered headless with
# ParaView (Allrun's last step when pvbatch is there):
#   xvfb-run -a pvbatch pressurePeak.py [--case DIR] [--fields DIR] [--scenario waterSitting] [--output FILE]
# --case: the case (its postProcessing and constant/kinematics; default .); --fields: the case
# whose time folders are shown (default the same; Allrun gives the solver's rerun to the peak)
# - the peak: the largest |M| (ics.momentNormalised, %BW*AL) in
#   postProcessing/inverseDynamics/<scenario>/shoulder.dat within the cycles jointWork analysed
#   (postProcessing/jointWork/<scenario>/cycles.dat), as shoulderPeak.awk finds it
# - the time shown: the written time nearest to it, read through case.foam (ParaView's OpenFOAM
#   reader, which takes the moving mesh's <time>/polyMesh/points)
# - the pose check: the reader's hand patch at that time must be its patch at the written time
#   farthest from it carried by the hand's rigid motion between the two (constant/kinematics/poses.dat);
#   the script fails when they differ by more than 1 mm
# - the colours: p on the body patches (those of controlDict's hydroLoads function object) times
#   rho of constant/transportProperties, in Pa (kinematic m^2/s^2 if rho is not there), on a
#   symmetric range of the 99th percentile of |p|; two views, of the arm's upper and lower faces
# Writes FILE (default postProcessing/pressurePeak/pressure-peak.png) and prints what it chose.
import math
import os
import re
import subprocess
import sys

try:
    from paraview import simple as pv
    from paraview import servermanager
except ImportError:
    print("pressurePeak.py: this pvbatch has no Python module 'paraview' "
          "(Debian: apt-get install python3-paraview)", file=sys.stderr)
    sys.exit(3)


def fail(message):
    print("pressurePeak.py: " + message, file=sys.stderr)
    sys.exit(1)


def options(argv):
    """--case DIR --fields DIR --scenario NAME --output FILE (pvbatch turns a single dash into two)."""
    opts = {"case": ".", "fields": None, "scenario": "waterSitting", "output": None}
    k = 1
    while k < len(argv):
        name = argv[k].lstrip("-")
        if not argv[k].startswith("-") or name not in opts or k + 1 >= len(argv):
            fail("unknown argument or missing value '%s' (valid: --case DIR, --fields DIR, --scenario NAME, "
                 "--output FILE)"
                 % argv[k])
        opts[name] = argv[k + 1]
        k += 2
    return opts


def read_table(path):
    """Columns of an AquaID .dat table: the last '#' line names them ('name [unit]')."""
    if not os.path.isfile(path):
        fail("cannot read %s" % path)
    names, rows = None, []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if line.startswith("#"):
                names = [c.split(" [")[0] for c in line[1:].strip().split("\t")]
            elif line.strip():
                try:
                    rows.append([float(v) for v in line.split("\t")])
                except ValueError:
                    fail("%s line %d: not a row of numbers" % (path, n))
    if names is None or not rows:
        fail("%s: no header line or no rows" % path)
    return {name: [r[i] for r in rows] for i, name in enumerate(names)}


def column(table, name, path):
    if name not in table:
        fail("%s: no column '%s'" % (path, name))
    return table[name]


def keyword(path, name):
    """The value of 'name value;' in a dictionary file, or None."""
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        m = re.search(r"^\s*" + name + r"\s+([^;]+);", f.read(), re.M)
    return m.group(1).strip() if m else None


def peak_moment(case, scenario):
    """Time, |M| (%BW*AL) and joint centre of the peak: shoulderPeak.awk, next to this script."""
    script = os.path.join(os.path.dirname(os.path.abspath(sys.argv[0])), "shoulderPeak.awk")
    tables = [os.path.join(case, "postProcessing", app, scenario, name)
              for app, name in (("jointWork", "cycles.dat"), ("inverseDynamics", "shoulder.dat"))]
    for t in tables:
        if not os.path.isfile(t):
            fail("cannot read %s (run inverseDynamics and jointWork first)" % t)
    run = subprocess.run(["awk", "-f", script] + tables, capture_output=True, text=True)
    if run.returncode != 0:
        fail(run.stderr.strip() or "awk -f %s failed" % script)
    values = [float(v) for v in run.stdout.split()]
    return values[0], values[1], values[2:5]


def pose(poses, segment, time, path):
    """Rotation (rows) and origin of a segment at the kinematic frame at 'time'."""
    times = column(poses, "time", path)
    k = min(range(len(times)), key=lambda i: abs(times[i] - time))
    if abs(times[k] - time) > 1e-6:
        fail("%s: no kinematic frame at t = %g s (nearest %g s)" % (path, time, times[k]))
    R = [[column(poses, "%s.R%d%d" % (segment, i, j), path)[k] for j in (1, 2, 3)] for i in (1, 2, 3)]
    o = [column(poses, "%s.%s" % (segment, c), path)[k] for c in "xyz"]
    return R, o


def patch_points(reader, patch, time):
    """The points of one patch as the reader gives them at 'time'."""
    reader.MeshRegions = ["patch/" + patch]
    merged = pv.MergeBlocks(Input=reader)
    merged.UpdatePipeline(time)
    data = servermanager.Fetch(merged)
    pv.Delete(merged)
    points = data.GetPoints()
    return [points.GetPoint(i) for i in range(data.GetNumberOfPoints())]


def mean(points):
    n = float(len(points))
    return [sum(p[i] for p in points) / n for i in range(3)]


def check_pose(case, reader, shown, times):
    """The hand patch at 'shown' against its patch at another written time moved by the hand's motion."""
    path = os.path.join(case, "constant/kinematics/poses.dat")
    poses = read_table(path)
    frames = column(poses, "time", path)
    isFrame = lambda t: min(abs(f - t) for f in frames) <= 1e-6
    others = [t for t in times if abs(t - shown) > 1e-9]
    if not others:
        fail("only one written time: cannot check the moving mesh's pose")
    other = max((t for t in others if isFrame(t)), key=lambda t: abs(t - shown), default=None)
    if other is None:
        # e.g. a rerun from a switch between meshes, which falls between kinematic frames
        print("Pose check skipped: no other written time (%s s) is a kinematic frame"
              % " ".join("%g" % t for t in others))
        return mean(patch_points(reader, "hand", shown))
    Ra, oa = pose(poses, "hand", other, path)
    Rb, ob = pose(poses, "hand", shown, path)
    a, b = mean(patch_points(reader, "hand", other)), mean(patch_points(reader, "hand", shown))
    s = [sum(Ra[j][i] * (a[j] - oa[j]) for j in range(3)) for i in range(3)]     # Ra^T (a - oa)
    expected = [sum(Rb[i][j] * s[j] for j in range(3)) + ob[i] for i in range(3)]
    error = math.dist(expected, b)
    moved = math.dist(a, b)
    print("Pose check: the hand patch's centre moved %.4f m from t = %g s to %g s; the kinematics "
          "put it within %.2e m of where the reader has it" % (moved, other, shown, error))
    if error > 1e-3:
        fail("the mesh read through case.foam at t = %g s is not at the kinematics' pose "
             "(hand patch %.4f m off): are <time>/polyMesh/points there?" % (shown, error))
    return b


def main():
    opts = options(sys.argv)
    case = os.path.abspath(opts["case"])
    scenario = opts["scenario"]
    output = opts["output"] or os.path.join(case, "postProcessing/pressurePeak/pressure-peak.png")
    foam = os.path.join(os.path.abspath(opts["fields"] or case), "case.foam")
    if not os.path.isfile(foam):
        fail("no %s (Allrun writes it)" % foam)

    tPeak, mPeak, shoulder = peak_moment(case, scenario)
    reader = pv.OpenFOAMReader(FileName=foam)
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues)
    if not times:
        fail("%s: no written times" % foam)
    shown = min(times, key=lambda t: abs(t - tPeak))
    print("Peak shoulder |M| (%s, analysed cycles): %.3f %%BW*AL at t = %g s; nearest written time %g s"
          % (scenario, mPeak, tPeak, shown))
    hand = check_pose(case, reader, shown, times)

    controlDict = os.path.join(case, "system/controlDict")
    with open(controlDict) as f:
        m = re.search(r"hydroLoads\s*\{[^}]*?patches\s*\(([^)]*)\)", f.read(), re.S)
    if not m:
        fail("%s: no hydroLoads function object with 'patches (...)': which patches are the body?" % controlDict)
    body = m.group(1).split()
    available = reader.GetProperty("MeshRegions").Available
    missing = [b for b in body if "patch/" + b not in available]
    if missing:
        fail("%s: no patch %s (patches: %s)" % (foam, " ".join(missing),
             " ".join(a[6:] for a in available if a.startswith("patch/"))))
    reader.MeshRegions = ["patch/" + b for b in body]
    reader.CellArrays = ["p"]

    rhoText = keyword(os.path.join(case, "constant/transportProperties"), "rho")
    rho = float(rhoText.split()[-1]) if rhoText else None
    source = pv.MergeBlocks(Input=reader)
    if rho:
        source = pv.Calculator(Input=source, AttributeType="Cell Data", ResultArrayName="pressure",
                               Function="p*%.10g" % rho)
        title = "p (Pa)"
    else:
        source = pv.Calculator(Input=source, AttributeType="Cell Data", ResultArrayName="pressure",
                               Function="p")
        title = "p / rho (m^2/s^2)"
    source.UpdatePipeline(shown)
    data = servermanager.Fetch(source)
    values = data.GetCellData().GetArray("pressure")
    magnitudes = sorted(abs(values.GetValue(i)) for i in range(values.GetNumberOfTuples()))
    limit = magnitudes[int(0.99 * (len(magnitudes) - 1))] or 1.0
    pmin, pmax = values.GetRange()
    print("p on the body at t = %g s: %.4g to %.4g %s; colour range +-%.4g (99th percentile of |p|)"
          % (shown, pmin, pmax, title.split()[-1][1:-1], limit))

    bounds = data.GetBounds()
    bodyCentre = [(bounds[2 * i] + bounds[2 * i + 1]) / 2 for i in range(3)]
    speed = keyword(os.path.join(case, "system/runSettings"), "speed")
    lut = pv.GetColorTransferFunction("pressure")
    lut.ApplyPreset("Cool to Warm", True)

    # The camera looks at the arm's plane (vertical, through the shoulder and the hand) from the
    # side away from the trunk, raised or lowered 40 degrees to see the arm's upper or lower face.
    arm = [hand[i] - shoulder[i] for i in range(3)]
    normal = [-arm[2], 0.0, arm[0]]                        # horizontal, perpendicular to the arm
    if math.hypot(normal[0], normal[2]) < 1e-6:
        fail("the arm is vertical at t = %g s: no plane to look at" % shown)
    outward = [shoulder[0] - bodyCentre[0], 0.0, shoulder[2] - bodyCentre[2]]
    if normal[0] * outward[0] + normal[2] * outward[2] < 0:
        normal = [-normal[0], 0.0, -normal[2]]
    length = math.hypot(normal[0], normal[2])
    normal = [normal[0] / length, 0.0, normal[2] / length]
    layout = pv.CreateLayout("pressure")
    layout.SplitHorizontal(0, 0.5)
    for k, (label, elevation) in enumerate((("upper face", 40.0), ("lower face", -40.0))):
        view = pv.CreateView("RenderView")
        pv.AssignViewToLayout(view=view, layout=layout, hint=k + 1)
        view.ViewSize = [800, 700]
        try:
            view.UseColorPaletteForBackground = 0
        except AttributeError:
            pass
        view.Background = [1, 1, 1]
        view.OrientationAxesVisibility = 1
        view.ViewTime = shown
        display = pv.Show(source, view)
        pv.ColorBy(display, ("CELLS", "pressure"))
        display.LookupTable = lut
        lut.AutomaticRescaleRangeMode = "Never"        # after ColorBy, which rescales to the data
        lut.RescaleTransferFunction(-limit, limit)
        display.SetScalarBarVisibility(view, k == 1)
        if k == 1:
            bar = pv.GetScalarBar(lut, view)
            bar.Title = title
            bar.ComponentTitle = ""
            bar.TitleColor = bar.LabelColor = [0, 0, 0]
            bar.AddRangeLabels = 0
            bar.WindowLocation = "Any Location"
            bar.Position = [0.86, 0.1]
            bar.ScalarBarLength = 0.8
        words = "%s, t = %g s%s\npeak shoulder moment %.3g %%BW*AL at %g s (%s)" % (
            label, shown, (", %s deg/s" % speed) if speed else "", mPeak, tPeak, scenario)
        text = pv.Show(pv.Text(Text=words), view)
        text.Color = [0, 0, 0]
        text.WindowLocation = "Upper Left Corner"
        text.FontSize = 14
        text.Justification = "Left"
        el = math.radians(elevation)
        direction = [math.cos(el) * normal[0], math.sin(el), math.cos(el) * normal[2]]
        focus = [(shoulder[i] + hand[i]) / 2 for i in range(3)]
        camera = view.GetActiveCamera()
        camera.SetFocalPoint(*focus)
        camera.SetPosition(*[focus[i] + 4.0 * direction[i] for i in range(3)])
        camera.SetViewUp(0, 1, 0)
        view.ResetCamera(False)
    os.makedirs(os.path.dirname(os.path.abspath(output)), exist_ok=True)
    pv.SaveScreenshot(output, layout, ImageResolution=[1600, 700], TransparentBackground=0)
    print("Wrote %s (peak |M| %.3f %%BW*AL at t = %g s, %s; shown: t = %g s)"
          % (output, mPeak, tPeak, scenario, shown))


main()
