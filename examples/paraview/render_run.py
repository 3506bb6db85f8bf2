"""Renders a Trestle run with ParaView, headless.

    pvbatch examples/paraview/render_run.py OUT/paraview [--time T] [--warp W]
            [--screenshot FILE.png] [--frames DIR] [--size 1280 720]

OUT/paraview is what `trestle run DECK --out OUT` (or `trestle transient`, or `trestle modal`,
whose animation plays mode k at times k to k + 1) wrote. The deck
surfaces (deck_*.pvd, else structure.pvd) are warped by their displacement times W and
coloured by vertical displacement; the vehicles (vehicles.pvd) are drawn as written, on the
displaced deck and lifted with it by (W - 1) times the deck deflection under them, so that
they stay on the exaggerated deck. --screenshot saves one image at time T (default: the
middle written time); --frames saves one PNG a written step.
On a machine without a display, run it under xvfb-run: xvfb-run -a pvbatch render_run.py ...
"""
import argparse
import glob
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction,
                             GetScalarBar, OpenDataFile, Render, SaveAnimation, SaveScreenshot, Show, WarpByVector)

DISPLAY_NAMES = []  # the warped decks' displays, whose colour range follows the shown time


def parse():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("folder", help="the paraview/ folder of a run")
    p.add_argument("--time", type=float, help="simulated time of the screenshot, s")
    p.add_argument("--warp", type=float, default=1.0, help="factor on the deck's displacement")
    p.add_argument("--screenshot", help="PNG file for one image")
    p.add_argument("--frames", help="folder for one PNG a written step")
    p.add_argument("--size", type=int, nargs=2, default=[1280, 720])
    return p.parse_args()


def main():
    args = parse()
    decks = sorted(glob.glob(os.path.join(args.folder, "deck_*.pvd")))
    for fallback in ("structure.pvd", "modes_animation.pvd"):  # a frame, or a modal run
        if not decks and os.path.exists(os.path.join(args.folder, fallback)):
            decks = [os.path.join(args.folder, fallback)]
    if not decks:
        sys.exit(f"render_run.py: no deck_*.pvd, structure.pvd or modes_animation.pvd in {args.folder}")
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = args.size
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass

    for path in decks:
        deck = OpenDataFile(path)
        warped = WarpByVector(Input=deck, Vectors=["POINTS", "displacement"], ScaleFactor=args.warp)
        shown = Show(warped, view)
        ColorBy(shown, ("POINTS", "displacement", "Z"))
        shown.SetScalarBarVisibility(view, True)
        lut = GetColorTransferFunction("displacement")
        lut.ApplyPreset("Cool to Warm", True)
        lut.AutomaticRescaleRangeMode = "Grow and update every timestep"
        bar = GetScalarBar(lut, view)
        bar.Title = "vertical displacement (m)"
        bar.ComponentTitle = ""
        bar.TitleColor = [0, 0, 0]
        bar.LabelColor = [0, 0, 0]
        DISPLAY_NAMES.append(shown)

    vehicles_path = os.path.join(args.folder, "vehicles.pvd")
    if os.path.exists(vehicles_path):
        lifted = WarpByVector(Input=OpenDataFile(vehicles_path), Vectors=["POINTS", "deck_deflection"],
                              ScaleFactor=args.warp - 1)
        vehicles = Show(lifted, view)
        ColorBy(vehicles, ("CELLS", "part"))
        vehicles.SetScalarBarVisibility(view, False)
        part = GetColorTransferFunction("part")
        part.RGBPoints = [0, 0.75, 0.75, 0.78, 1, 0.1, 0.1, 0.1]  # body grey, wheels black

    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    view.ResetCamera()
    camera = view.GetActiveCamera()
    camera.Elevation(35)
    camera.Azimuth(-30)
    view.ResetCamera()
    camera.Zoom(1.3)

    if args.frames:
        os.makedirs(args.frames, exist_ok=True)
        SaveAnimation(os.path.join(args.frames, "frame.png"), view, ImageResolution=args.size)
    if args.screenshot or not args.frames:
        times = scene.TimeKeeper.TimestepValues
        t = args.time if args.time is not None else (times[len(times) // 2] if times else 0.0)
        scene.AnimationTime = t
        for shown in DISPLAY_NAMES:
            shown.RescaleTransferFunctionToDataRange(False, True)
        Render(view)
        out = args.screenshot or os.path.join(args.folder, "screenshot.png")
        SaveScreenshot(out, view, ImageResolution=args.size)
        print(f"render_run.py: wrote {out} at t = {t:g} s")


if __name__ == "__main__":
    main()
