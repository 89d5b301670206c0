"""Make tests/data/apple-labels.png, the label image of the micrograph tests: an irregular
tissue of plantcell.irregular (30 cells, seed 4, elongation 1.3 along 30 deg, 4 % spaces), its
outlines drawn at 5 um per pixel (skimage.draw.polygon), cells numbered in a shuffled order
(labels 1-30, 0 for the spaces and the background), one cell cut by the image's right edge.

    /usr/bin/python3 tests/data/make_labels.py      (after . build/env.sh)
"""
import pathlib

import numpy as np
from skimage import draw, io

from plantcell.irregular import build_irregular

PIXEL = 5e-6


def main():
    t = build_irregular(30, seed=4, elongation=1.3, orientation=30.0, spaces=0.04, n_wall=48,
                        sph_cells=[])
    pts = np.vstack(t.outlines) / PIXEL
    lo = pts.min(axis=0) - 4
    hi = pts.max(axis=0) + 4
    shape = (int(np.ceil(hi[1] - lo[1])), int(np.ceil(hi[0] - lo[0])) - 12)   # cut on the right
    img = np.zeros(shape, dtype=np.uint8)
    labels = np.random.default_rng(7).permutation(len(t.outlines)) + 1
    for lab, o in zip(labels, t.outlines):
        p = o / PIXEL - lo
        rr, cc = draw.polygon(shape[0] - p[:, 1], p[:, 0], shape=shape)    # row 0 at the top
        img[rr, cc] = lab
    out = pathlib.Path(__file__).with_name("apple-labels.png")
    io.imsave(out, img, check_contrast=False)
    print(out, img.shape, len(np.unique(img)) - 1, "labels")


if __name__ == "__main__":
    main()
