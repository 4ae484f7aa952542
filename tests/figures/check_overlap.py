"""Legends and labels never cover data: each figure is rendered twice by the plot rule with gnuplot's PNG
terminal, whole (figures/<fig>.png) and with dataonly=1 (no key, no labels; results/checks/figures/
<fig>.dataonly.png, the same layout: figures/style.gp). The pixels the whole image adds must all fall where
the data-only image is blank, and at least MARGIN + 1 pixels from its ink (a point, a line, an error bar, an
axis or a tick label): an added pixel on or next to ink is a collision. The margin also catches a label drawn
behind the data, whose glyphs show only between the data's strokes. Ink and change both mean a colour channel
more than THRESHOLD from the other image's (or from white), well above anti-aliasing's faint fringe.
    check_overlap.py WHOLE.png DATAONLY.png [WHOLE.png DATAONLY.png ...]
    check_overlap.py --figures figures --dataonly results/checks/figures     (every pair found)
One line per figure; exit 1 if any figure has a collision, 2 on bad arguments or unreadable images."""
import argparse
import glob
import os
import sys

from PIL import Image, ImageChops, ImageFilter

THRESHOLD = 96  # of 255: a fringe of anti-aliasing next to a glyph stays below it; a stroke does not
MARGIN = 2      # pixels (0.25 mm at the PNG's 200 per inch): closer than this, a label touches the data


def _any_channel(img, threshold):
    """1 (255) where some channel of an RGB image exceeds threshold, else 0."""
    r, g, b = (img.getchannel(i).point(lambda v: 255 if v > threshold else 0) for i in range(3))
    return ImageChops.lighter(ImageChops.lighter(r, g), b)


def collisions(whole_path, data_path):
    """(number of colliding pixels, their bounding box or None)."""
    whole = Image.open(whole_path).convert("RGB")
    data = Image.open(data_path).convert("RGB")
    if whole.size != data.size:
        raise ValueError(f"{whole_path} is {whole.size}, {data_path} is {data.size}")
    added = _any_channel(ImageChops.difference(whole, data), THRESHOLD)
    ink = _any_channel(ImageChops.invert(data), THRESHOLD).filter(ImageFilter.MaxFilter(2 * MARGIN + 1))
    both = ImageChops.multiply(added, ink)
    return sum(1 for v in both.getdata() if v), both.getbbox()


def pairs_in(figures, dataonly):
    out = []
    for d in sorted(glob.glob(os.path.join(dataonly, "*.dataonly.png"))):
        fig = os.path.basename(d)[: -len(".dataonly.png")]
        out.append((os.path.join(figures, fig + ".png"), d))
    return out


def main(argv):
    ap = argparse.ArgumentParser(add_help=True)
    ap.add_argument("images", nargs="*")
    ap.add_argument("--figures")
    ap.add_argument("--dataonly")
    a = ap.parse_args(argv)
    if a.figures or a.dataonly:
        if not (a.figures and a.dataonly) or a.images:
            print("granpack check_overlap: give --figures and --dataonly together, or image pairs", file=sys.stderr)
            return 2
        pairs = pairs_in(a.figures, a.dataonly)
    else:
        if not a.images or len(a.images) % 2:
            print("granpack check_overlap: give WHOLE.png DATAONLY.png pairs", file=sys.stderr)
            return 2
        pairs = list(zip(a.images[::2], a.images[1::2]))
    if not pairs:
        print("granpack check_overlap: no figures to check", file=sys.stderr)
        return 2
    bad = 0
    for whole, data in pairs:
        try:
            n, box = collisions(whole, data)
        except (OSError, ValueError) as e:
            print(f"granpack check_overlap: {e}", file=sys.stderr)
            return 2
        if n:
            bad += 1
            print(f"COLLIDES {whole}: {n} pixels of key or labels on data, within box {box}")
        else:
            print(f"ok {whole}: key and labels on blank pixels only")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
