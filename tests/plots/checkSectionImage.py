"""Check a drumSection.png: size on disk, distinct colours, panels, and the
grains' (viridis) and the air's (light grey) share of the picture.

Usage: checkSectionImage.py PNG --panels N [--min-bytes B]
           [--min-colours C] [--grain-air LOW HIGH]
Prints what it measured; exits 1 on any failed check.
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("png")
ap.add_argument("--panels", type=int, required=True)
ap.add_argument("--min-bytes", type=int, default=5000)
ap.add_argument("--min-colours", type=int, default=20)
ap.add_argument("--grain-air", type=float, nargs=2, default=(0.5, 2.0))
a = ap.parse_args()

bad = []


def check(ok, text):
    print("%s: %s" % ("ok" if ok else "FAILED", text))
    if not ok:
        bad.append(text)


if not os.path.isfile(a.png):
    print("FAILED: no picture %s" % a.png)
    sys.exit(1)
size = os.path.getsize(a.png)
check(size >= a.min_bytes, "%s: %d bytes (at least %d)"
      % (os.path.basename(a.png), size, a.min_bytes))
img = mpimg.imread(a.png)
rgb = np.round(img[..., :3] * 255).astype(int).reshape(-1, 3)
colours = len(np.unique(rgb[:, 0] * 65536 + rgb[:, 1] * 256 + rgb[:, 2]))
check(colours > a.min_colours, "%d distinct colours (more than %d)"
      % (colours, a.min_colours))
h, w = img.shape[:2]
# one panel with its colour bar is about as wide as high, two about twice
aspect = w / h
lo, hi = {1: (0.9, 1.6), 2: (1.8, 2.8)}.get(a.panels, (0, np.inf))
check(lo <= aspect <= hi, "%d x %d pixels, width/height %.2f (%d panel(s): "
      "%.1f .. %.1f)" % (w, h, aspect, a.panels, lo, hi))
# grains: pixels near a colour of the viridis map (the colour bar counts
# among them); air: the light grey 0.87
pix = img[..., :3].reshape(-1, 3)
air = np.all(np.abs(pix - 0.87) < 0.015, axis=1).sum()
lut = plt.get_cmap("viridis")(np.linspace(0, 1, 256))[:, :3]
chroma = pix.max(axis=1) - pix.min(axis=1)
cand = pix[chroma > 0.15]
d = np.full(len(cand), np.inf)
for k in range(0, 256, 2):
    d = np.minimum(d, np.abs(cand - lut[k]).max(axis=1))
grains = int((d < 0.03).sum())
print("pixels: grains (viridis) %d, air (grey) %d" % (grains, air))
check(air > 0.01 * w * h, "air pixels %d > 1 %% of the picture" % air)
ratio = grains / max(air, 1)
check(a.grain_air[0] <= ratio <= a.grain_air[1],
      "grains/air pixels %.2f within %g .. %g (a half-filled drum, with the "
      "colour bar's pixels among the grains')"
      % (ratio, a.grain_air[0], a.grain_air[1]))
sys.exit(1 if bad else 0)
