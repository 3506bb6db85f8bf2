"""Renders a Trestle run with ParaView (pvbatch), or saves the same view for the GUI.

    pvbatch examples/paraview/render_run.py OUT/paraview [--time T] [--warp W] [--view oblique|side]
            [--screenshot FILE.png] [--frames DIR] [--envelope] [--state FILE.pvsm] [--size 1280 720]

OUT/paraview is what `trestle run DECK --out OUT`, `trestle transient` or `trestle modal` wrote.
On a machine without a display, run it as examples/paraview/headless.sh pvbatch render_run.py ...

What it draws, by default:
- the deck surfaces (deck_*.pvd; a model without a grillage: structure.pvd, its lines as tubes),
  warped by their displacement times W and coloured by the vertical displacement with a
  diverging map: white at zero, blue down, red up, over one range for the whole run (the
  largest |uz| of any frame), unlit so that the colours read as the legend says;
- W: --warp, or chosen so that the largest deflection is drawn about 5 % of the deck's length
  (rounded to 1, 2 or 5 times a power of ten);
- the vehicles (vehicles.pvd), body green and wheels black, lifted with the warped deck, and
  the rigid approach and exit road (road.vtp), grey;
- a modal run (modes_deck_*.pvd, else modes_animation.pvd): each mode on the deck surface,
  labelled with its number and frequency;
- --envelope: the run's envelope (envelope_deck_*.vtu, else envelope.vtu), its lowest vertical
  displacement over the run, warped and coloured like a frame;
- every picture has the time (or mode) and the warp factors written on it;
- the camera looks obliquely, z up, from the -y side and a little from the start, framing the
  deck and a fifth of its length beyond each end (--view side: nearly level, from -y);
--screenshot saves one picture at --time (default: the frame of the largest deflection);
--frames saves one PNG a written step (frame_NNNN.png), printing its progress; --state saves a
ParaView state file: `paraview --state=FILE.pvsm` opens the same view in the GUI in one step.
"""
import argparse
import glob
import math
import os
import sys

from paraview.simple import (AnnotateTime, ColorBy, ExtractSurface, GetActiveViewOrCreate, GetAnimationScene,
                             GetColorTransferFunction, GetOpacityTransferFunction, GetScalarBar, OpenDataFile,
                             PythonAnnotation, Render, SaveScreenshot, SaveState, Show, Text, Tube, WarpByVector)

BODY_RGB = [0.15, 0.62, 0.25]  # green: far from every colour of the deck's map
WHEEL_RGB = [0.08, 0.08, 0.08]
ROAD_RGB = [0.55, 0.55, 0.55]
DIVERGING = "Cool to Warm"


def parse():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("folder", help="the paraview/ folder of a run")
    p.add_argument("--time", type=float, help="simulated time of the screenshot, s (default: the largest deflection)")
    p.add_argument("--warp", type=float, help="factor on the deck's displacement (default: automatic)")
    p.add_argument("--view", choices=["oblique", "side"], default="oblique")
    p.add_argument("--screenshot", help="PNG file for one picture")
    p.add_argument("--frames", help="folder for one PNG a written step")
    p.add_argument("--envelope", action="store_true", help="draw the run's envelope instead of its frames")
    p.add_argument("--state", help="ParaView state file (.pvsm) of the view, for the GUI")
    p.add_argument("--size", type=int, nargs=2, default=[1280, 720])
    return p.parse_args()


def fail(message):
    sys.exit(f"render_run.py: {message}")


def find_inputs(folder, envelope):
    """(deck files, kind): kind is 'run', 'modes' or 'envelope'."""
    def files(pattern):
        return sorted(glob.glob(os.path.join(folder, pattern)))
    if envelope:
        decks = files("envelope_deck_*.vtu") or files("envelope.vtu")
        if not decks:
            fail(f"no envelope.vtu in {folder} (written by trestle run and trestle transient)")
        return decks, "envelope"
    decks = [f for f in files("deck_*.pvd")] or files("structure.pvd")
    if decks:
        return decks, "run"
    decks = files("modes_deck_*.pvd") or files("modes_animation.pvd")
    if decks:
        return decks, "modes"
    fail(f"no deck_*.pvd, structure.pvd or modes_animation.pvd in {folder}")


def times_of(source):
    return list(getattr(source, "TimestepValues", None) or [])


def vertical_range(source, array, times):
    """(lowest, highest) Z of a point array over all times, and the time of the largest |Z|."""
    lo, hi, t_peak, peak = 0.0, 0.0, times[0] if times else 0.0, -1.0
    for t in times or [None]:
        if t is None:
            source.UpdatePipeline()
        else:
            source.UpdatePipeline(t)
        info = source.GetPointDataInformation().GetArray(array)
        if info is None:
            fail(f"no point array '{array}' in {source.GetXMLLabel()}")
        a, b = info.GetRange(2)
        lo, hi = min(lo, a), max(hi, b)
        if max(-a, b) > peak:
            peak, t_peak = max(-a, b), t if t is not None else 0.0
    return lo, hi, t_peak


def nice(x):
    """1, 2 or 5 times a power of ten, nearest to x in ratio."""
    if x <= 1:
        return 1.0
    e = math.floor(math.log10(x))
    return min((m * 10 ** k for k in (e, e + 1) for m in (1, 2, 5)), key=lambda c: abs(math.log(c / x)))


def bounds_of(sources):
    b = [1e300, -1e300] * 3
    for s in sources:
        s.UpdatePipeline()
        sb = s.GetDataInformation().GetBounds()
        for i in range(3):
            b[2 * i], b[2 * i + 1] = min(b[2 * i], sb[2 * i]), max(b[2 * i + 1], sb[2 * i + 1])
    return b


def place_camera(view, b, kind):
    """z up, framing the deck's bounds b with a fifth of its length more at each end (where a
    run draws the approach and exit road)."""
    length = max(b[1] - b[0], 1e-9)
    b = [b[0] - 0.2 * length, b[1] + 0.2 * length] + list(b[2:])
    # Aimed a little right of the middle, so that the deck sits a little left, clear of the legend.
    centre = [(b[0] + b[1]) / 2 + 0.06 * (b[1] - b[0]), (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    if kind == "side":
        direction = [0.0, -1.0, 0.21]  # about 12 degrees above level
    else:
        direction = [-0.35, -1.0, 0.85]  # about 40 degrees above level, a little from the start
    n = math.sqrt(sum(c * c for c in direction))
    direction = [c / n for c in direction]
    radius = 0.5 * math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
    view.CameraParallelProjection = 0
    view.CameraViewAngle = 30  # vertical; the frame is wider than high, so the deck's length fits across
    aspect = view.ViewSize[0] / max(view.ViewSize[1], 1)
    across = math.atan(math.tan(math.radians(view.CameraViewAngle / 2)) * min(aspect, 2.0))
    distance = 1.1 * radius / math.tan(across)
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[i] + distance * direction[i] for i in range(3)]
    view.CameraViewUp = [0, 0, 1]
    view.CenterOfRotation = centre


def label(view, text, corner, size=16):
    shown = Show(Text(Text=text), view)
    shown.WindowLocation = corner
    shown.FontSize = size
    shown.Color = [0, 0, 0]
    return shown


def main():
    args = parse()
    decks, kind = find_inputs(args.folder, args.envelope)
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = args.size
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 1
    view.OrientationAxesLabelColor = [0, 0, 0]

    array = "displacement_min" if kind == "envelope" else "displacement"
    readers = [OpenDataFile(path) for path in decks]
    times = times_of(readers[0])
    lo, hi, t_peak = 0.0, 0.0, 0.0
    for r in readers:
        a, b, t = vertical_range(r, array, times)
        if max(-a, b) > max(-lo, hi):
            t_peak = t
        lo, hi = min(lo, a), max(hi, b)
    largest = max(-lo, hi)
    b = bounds_of(readers)
    length = max(b[1] - b[0], b[3] - b[2], 1e-9)
    if args.warp is not None:
        warp = args.warp
    elif kind == "modes":
        warp = 1.0  # the animation is scaled already: 5 % of the model's size
    else:
        warp = nice(0.05 * length / largest) if largest > 0 else 1.0

    lut = GetColorTransferFunction(array)
    lut.ApplyPreset(DIVERGING, True)
    lut.AutomaticRescaleRangeMode = "Never"
    for r in readers:
        warped = WarpByVector(Input=r, Vectors=["POINTS", array], ScaleFactor=warp)
        surface = ExtractSurface(Input=warped)
        # Deck surfaces are quads; the structure and its mode animation are lines: tubes.
        has_faces = os.path.basename(r.FileName if isinstance(r.FileName, str) else r.FileName[0]).startswith(
            ("deck_", "modes_deck_", "envelope_deck_"))
        drawn = surface if has_faces else Tube(Input=surface, Radius=0.006 * length, NumberofSides=12)
        shown = Show(drawn, view)
        ColorBy(shown, ("POINTS", array, "Z"))
        shown.Ambient, shown.Diffuse = 1.0, 0.0  # unlit: the colour is the legend's
        shown.SetScalarBarVisibility(view, True)
    span = largest if largest > 0 else 1e-12
    lut.RescaleTransferFunction(-span, span)  # white at zero, one range for the whole run
    GetOpacityTransferFunction(array).RescaleTransferFunction(-span, span)
    bar = GetScalarBar(lut, view)
    bar.Title = {"envelope": "lowest vertical displacement over the run (m)",
                 "modes": "vertical displacement (scaled shape)"}.get(kind, "vertical displacement (m)")
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.WindowLocation = "Any Location"
    bar.Orientation = "Vertical"
    bar.Position = [0.82, 0.12]
    bar.ScalarBarLength = 0.76
    bar.RangeLabelFormat = "%-#.2e"
    bar.AutomaticLabelFormat = 1

    road = None
    vehicles_path = os.path.join(args.folder, "vehicles.pvd")
    body_exaggeration = None
    if kind == "run" and os.path.exists(vehicles_path):
        vehicles = OpenDataFile(vehicles_path)
        vehicles.UpdatePipeline(times[0] if times else 0.0)
        field = vehicles.GetFieldDataInformation().GetArray("body_exaggeration")
        body_exaggeration = field.GetRange(0)[0] if field else 1.0
        lifted = WarpByVector(Input=vehicles, Vectors=["POINTS", "deck_deflection"], ScaleFactor=warp - 1)
        shown = Show(lifted, view)
        ColorBy(shown, ("CELLS", "part"))
        shown.SetScalarBarVisibility(view, False)
        part = GetColorTransferFunction("part")
        part.AutomaticRescaleRangeMode = "Never"
        part.RGBPoints = [0] + BODY_RGB + [1] + WHEEL_RGB
        part.ColorSpace = "RGB"
    road_path = os.path.join(args.folder, "road.vtp")
    if kind == "run" and os.path.exists(road_path):
        road = OpenDataFile(road_path)
        road.UpdatePipeline()
        shown = Show(road, view)
        shown.ColorArrayName = [None, ""]
        shown.AmbientColor = shown.DiffuseColor = ROAD_RGB
        shown.Ambient, shown.Diffuse = 1.0, 0.0

    if kind == "modes":
        mode_label = PythonAnnotation(Input=readers[0], ArrayAssociation="Field Data",
                                      Expression="'mode %d: %.4g Hz' % (mode[0], frequency_hz[0])")
        shown = Show(mode_label, view)
        shown.WindowLocation = "Upper Left Corner"
        shown.FontSize = 18
        shown.Color = [0, 0, 0]
    elif kind == "run":
        clock = Show(AnnotateTime(Format="t = {time:.3f} s"), view)
        clock.WindowLocation = "Upper Left Corner"
        clock.FontSize = 18
        clock.Color = [0, 0, 0]
    factors = f"deck displacement x{warp:g}"
    if kind == "modes":
        factors = f"each shape scaled to 5 % of the model's size" + (f", then x{warp:g}" if warp != 1 else "")
    if body_exaggeration is not None:
        factors += f", vehicle body motion relative to the deck x{body_exaggeration:g}"
    if kind == "envelope":
        factors = "envelope over every step: " + factors
    label(view, factors, "Lower Left Corner", 14)

    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.PlayMode = "Snap To TimeSteps"
    Render(view)  # the first render resets the camera: place it afterwards
    place_camera(view, b, args.view)
    Render(view)

    if args.frames:
        os.makedirs(args.frames, exist_ok=True)
        for i, t in enumerate(times):
            scene.AnimationTime = t
            SaveScreenshot(os.path.join(args.frames, f"frame_{i:04d}.png"), view, ImageResolution=args.size)
            print(f"render_run.py: frame {i + 1}/{len(times)}, t = {t:g}", flush=True)
        print(f"render_run.py: wrote {len(times)} frames to {args.frames}")
    if args.screenshot or not (args.frames or args.state):
        t = args.time if args.time is not None else t_peak
        if times:
            scene.AnimationTime = t
        Render(view)
        out = args.screenshot or os.path.join(args.folder, "screenshot.png")
        SaveScreenshot(out, view, ImageResolution=args.size)
        print(f"render_run.py: wrote {out} at t = {t:g}, warp {warp:g}")
    if args.state:
        if times:
            scene.AnimationTime = args.time if args.time is not None else t_peak
        SaveState(args.state)
        print(f"render_run.py: wrote {args.state}; open it with paraview --state={args.state}")


if __name__ == "__main__":
    main()
