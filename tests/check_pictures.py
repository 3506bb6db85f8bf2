"""Looks at the pictures of examples/paraview/render_run.py: fails on a blank, flat or misplaced one.

    python3 check_pictures.py KIND PNG [PNG ...] [--csv MIDSPAN.csv]

Each picture's colour map is read from its own scalar bar (a column of the bar, bottom -range,
top +range), so a deck pixel is one whose colour is on the bar, and its value is where on the
bar. Body pixels are the vehicle's green; the rest is background, road, wheels and text.
KIND:
  oblique PNG         the peak frame from the default camera: the deck covers 5-60 % of the
                      frame around its middle, mostly blue (sagging), to the darkest blue of the
                      bar (the picture's time is the run's largest deflection); a vehicle drawn;
                      the time and warp labels written
  side PNG            a side view: the vehicle's body lies above the deck
  frames DIR CSV      every frame: the peak frame (the time of the midspan CSV's lowest value)
                      is bluer than the last one (the free vibration after the vehicle left) and
                      than the first one (the vehicle still on the approach), and its deck is
                      drawn deeper (warped) than the first frame's
  envelope PNG        the envelope: a deck, blue (downward), nowhere red
  modes PNG           a mode shape: a deck with both signs (mode 2 is antisymmetric), labelled
  same PNG PNG        two pictures of the same view (the state file's and the script's) whose
                      deck shares agree within 10 %
"""
import glob
import os
import sys

import numpy as np
from matplotlib import image

GREEN_MARGIN = 0.2     # body: green exceeds red and blue by this much
BAR_TOLERANCE = 0.035  # a deck pixel's colour is within this (each channel) of the bar's


class Picture:
    def __init__(self, path):
        rgb = image.imread(path)[:, :, :3].astype(float)
        self.path, self.rgb = path, rgb
        self.h, self.w = rgb.shape[:2]
        self.bar = self.find_bar()
        self.values = self.deck_values()
        self.deck = ~np.isnan(self.values)
        r, g, b = rgb[:, :, 0], rgb[:, :, 1], rgb[:, :, 2]
        self.body = (g > r + GREEN_MARGIN) & (g > b + GREEN_MARGIN)
        self.body[int(0.75 * self.h):, :int(0.15 * self.w)] = False  # the axes triad's green z

    def find_bar(self):
        """The scalar bar's colours from bottom (-range) to top (+range): the column, in the right
        fifth of the picture, with the longest run of pixels neither white nor dark."""
        best, best_len = None, 0
        for x in range(int(0.8 * self.w), self.w):
            col = self.rgb[:, x, :]
            colourful = (col.min(axis=1) < 0.95) & (col.max(axis=1) > 0.3)
            run, start, longest, where = 0, 0, 0, (0, 0)
            for y, c in enumerate(colourful):
                run = run + 1 if c else 0
                if run == 1:
                    start = y
                if run > longest:
                    longest, where = run, (start, y)
            if longest > best_len:
                best_len, best = longest, (x, where)
        if best is None or best_len < 0.5 * self.h:
            fail(self.path, "no colour bar found")
        x, (y0, y1) = best
        self.bar_x = x
        return self.rgb[y1:y0 - 1 if y0 > 0 else None:-1, x, :]  # bottom to top

    def deck_values(self):
        """Per pixel, the bar value (-1 to 1) of its colour, or NaN if it is not on the bar."""
        pixels = self.rgb.reshape(-1, 3)
        values = np.full(len(pixels), np.nan)
        bar = self.bar
        n = len(bar)
        for start in range(0, len(pixels), 4096):
            chunk = pixels[start:start + 4096]
            d = np.abs(chunk[:, None, :] - bar[None, :, :]).max(axis=2)
            k = d.argmin(axis=1)
            ok = d[np.arange(len(chunk)), k] < BAR_TOLERANCE
            values[start:start + 4096][ok] = -1 + 2 * k[ok] / (n - 1)
        values = values.reshape(self.h, self.w)
        values[:, self.bar_x - 4:] = np.nan  # the bar itself
        return values

    def share(self, mask):
        return mask.sum() / (self.h * self.w)

    def mean_value(self):
        return float(np.nanmean(self.values)) if self.deck.any() else 0.0

    def dark_text(self, x0, x1, y0, y1):
        region = self.rgb[int(y0 * self.h):int(y1 * self.h), int(x0 * self.w):int(x1 * self.w)]
        return int((region.max(axis=2) < 0.3).sum())


def fail(path, message):
    sys.exit(f"check_pictures.py: {os.path.basename(path)}: {message}")


def expect(ok, pic, message):
    if not ok:
        fail(pic.path, message)


def check_deck(pic, lo=0.05, hi=0.60):
    share = pic.share(pic.deck)
    expect(lo <= share <= hi, pic, f"the deck covers {100 * share:.1f} % of the frame, not {100 * lo:g}-{100 * hi:g} %")
    ys, xs = np.nonzero(pic.deck)
    cx, cy = xs.mean() / pic.w, ys.mean() / pic.h
    expect(0.2 < cx < 0.8 and 0.2 < cy < 0.8, pic, f"the deck's centre is at ({cx:.2f}, {cy:.2f}) of the frame, off its middle")
    return share


def deck_depth(pic):
    """Rows the deck spans in its middle fifth of columns (a sagging deck spans more)."""
    ys, xs = np.nonzero(pic.deck)
    mid = (xs > np.percentile(xs, 40)) & (xs < np.percentile(xs, 60))
    return np.percentile(ys[mid], 95) - np.percentile(ys, 5)


def oblique(path):
    pic = Picture(path)
    check_deck(pic)
    mean = pic.mean_value()
    expect(mean < -0.25, pic, f"the sagging deck's mean colour is {mean:+.2f} of the bar's range, not blue (< -0.25)")
    expect(np.nanmin(pic.values) < -0.85, pic, "the peak frame never reaches the bar's darkest blue")
    expect(pic.share(pic.body) > 0.003, pic, "no vehicle body drawn")
    expect(pic.dark_text(0, 0.3, 0, 0.08) > 20, pic, "no time label in the upper left corner")
    expect(pic.dark_text(0, 0.6, 0.9, 1.0) > 20, pic, "no warp label in the lower left corner")
    print(f"{os.path.basename(path)}: deck {100 * pic.share(pic.deck):.1f} %, mean {mean:+.2f}, "
          f"body {100 * pic.share(pic.body):.2f} %")


def side(path):
    pic = Picture(path)
    check_deck(pic, 0.02, 0.6)
    cols = np.nonzero(pic.body.any(axis=0) & pic.deck.any(axis=0))[0]
    expect(len(cols) > 10, pic, "no columns with both the vehicle and the deck")
    body_rows = np.concatenate([np.nonzero(pic.body[:, c])[0] for c in cols])
    deck_rows = np.concatenate([np.nonzero(pic.deck[:, c])[0] for c in cols])
    expect(np.median(body_rows) < np.median(deck_rows) - 3, pic,
           f"the body (median row {np.median(body_rows):.0f}) is not above the deck (median row {np.median(deck_rows):.0f})")
    print(f"{os.path.basename(path)}: body median row {np.median(body_rows):.0f} above deck {np.median(deck_rows):.0f}")


def frames(folder, csv, n_expected=None):
    files = sorted(glob.glob(os.path.join(folder, "frame_*.png")))
    if len(files) < 3:
        fail(folder, f"{len(files)} frames")
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    t_peak, t_end = data[data[:, 1].argmin(), 0], data[-1, 0]
    # The frames are evenly spaced from t = 0 (every k-th step): the peak frame is the nearest.
    k = int(round(t_peak / t_end * (len(files) - 1)))
    first, peak, last = Picture(files[0]), Picture(files[k]), Picture(files[-1])
    for pic in (first, peak, last):
        check_deck(pic)
    m_first, m_peak, m_last = first.mean_value(), peak.mean_value(), last.mean_value()
    expect(m_peak < -0.25, peak, f"the peak frame's mean colour is {m_peak:+.2f}, not blue (< -0.25)")
    expect(m_peak < m_last - 0.2, peak, f"the peak frame ({m_peak:+.2f}) is not bluer than the last ({m_last:+.2f})")
    expect(abs(m_first) < 0.1, first, f"the first frame, before the vehicle arrives, has colour {m_first:+.2f}, not ~0")
    expect(deck_depth(peak) > 1.1 * deck_depth(first), peak,
           f"the peak frame's deck is no deeper ({deck_depth(peak):.0f} rows) than the first's ({deck_depth(first):.0f}): not warped")
    print(f"{len(files)} frames; mean colour first {m_first:+.2f}, peak (frame {k}) {m_peak:+.2f}, last {m_last:+.2f}")


def envelope(path):
    pic = Picture(path)
    check_deck(pic)
    mean = pic.mean_value()
    expect(mean < -0.2, pic, f"the envelope's mean colour is {mean:+.2f}, not blue")
    red = (pic.values > 0.1).sum() / pic.deck.sum()  # a few edge pixels blend to pale red
    expect(red < 0.01, pic, f"{100 * red:.1f} % of the envelope's lowest displacement is drawn red (upward)")
    print(f"{os.path.basename(path)}: deck {100 * pic.share(pic.deck):.1f} %, mean {mean:+.2f}")


def modes(path):
    pic = Picture(path)
    check_deck(pic)
    expect(np.nanmin(pic.values) < -0.5 and np.nanmax(pic.values) > 0.5, pic, "the mode shape is not drawn with both signs")
    expect(pic.dark_text(0, 0.3, 0, 0.08) > 20, pic, "no mode label in the upper left corner")
    print(f"{os.path.basename(path)}: deck {100 * pic.share(pic.deck):.1f} %, values {np.nanmin(pic.values):+.2f} to "
          f"{np.nanmax(pic.values):+.2f}")


def same(a, b):
    pa, pb = Picture(a), Picture(b)
    sa, sb = check_deck(pa), check_deck(pb)
    expect(abs(sa - sb) < 0.1 * sa, pb, f"the deck covers {100 * sb:.1f} % here and {100 * sa:.1f} % in {os.path.basename(a)}")
    print(f"{os.path.basename(a)} and {os.path.basename(b)}: deck {100 * sa:.1f} % and {100 * sb:.1f} %")


if __name__ == "__main__":
    kind, rest = sys.argv[1], sys.argv[2:]
    {"oblique": oblique, "side": side, "frames": frames, "envelope": envelope, "modes": modes, "same": same}[kind](*rest)
