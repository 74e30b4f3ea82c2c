#!/usr/bin/env python3
"""Make the small Panoptic fixtures in this folder from the full-size originals.

Source: CMU Panoptic Studio, sequence 150821_dance1, frames 0 (empty dome, used as
the clean plate) and 285 (one dancer), HD cameras hd_00_XX, and the sequence's
calibration. See CREDITS.md for the credit, the terms of use and the known bad views.

What it writes next to itself:
  hd_00_XX_frame0.jpg, hd_00_XX_frame285.jpg   every HD camera present in the
      source, downscaled by 4 (1920x1080 -> 480x270, Lanczos), JPEG quality 90
  calibration_150821_dance1_hd.json             the calibration with only the
      cameras of type "hd" (all their fields, and every top-level key, kept)
  CREDITS.md                                    source, terms, changes, bad views

Usage: python3 make_fixtures.py [SOURCE_DIR]
SOURCE_DIR defaults to /work/shared/data/multiview/panoptic_dance1.
Needs Python 3 and Pillow (pip install Pillow). The SDK and its tests do not need
Python: they read the files this script wrote, which are committed.
"""

import json
import os
import re
import sys

from PIL import Image

SEQUENCE = "150821_dance1"
FRAMES = (0, 285)
SCALE = 4
QUALITY = 90
DEFAULT_SOURCE = "/work/shared/data/multiview/panoptic_dance1"
# Views known to be bad (see the data README): exposure changed between the two
# frames (and their frame-0 file is a uniform stand-in image), or calibration disagrees.
EXPOSURE_BAD = ("00_08", "00_29")
CALIBRATION_BAD = ("00_22", "00_27", "00_28")

CREDITS = """\
# Panoptic Studio fixtures (150821_dance1)

## Source

These images and the calibration come from the **CMU Panoptic Studio dataset**,
sequence **150821_dance1**, frames **0** (the empty dome, used as a clean plate) and
**285** (one dancer, lunging), HD cameras `hd_00_XX` ({n_views} views: {views}).

> Hanbyul Joo, Tomas Simon, Xulong Li, Hao Liu, Lei Tan, Lin Gui, Sean Banerjee,
> Timothy Godisart, Bart Nabbe, Iain Matthews, Takeo Kanade, Shohei Nobuhara and
> Yaser Sheikh. *Panoptic Studio: A Massively Multiview System for Social Interaction
> Capture.* IEEE Transactions on Pattern Analysis and Machine Intelligence (TPAMI),
> 2017.
>
> Hanbyul Joo, Hao Liu, Lei Tan, Lin Gui, Bart Nabbe, Iain Matthews, Takeo Kanade,
> Shohei Nobuhara and Yaser Sheikh. *Panoptic Studio: A Massively Multiview System
> for Social Motion Capture.* ICCV 2015.

Dataset home: http://domedb.perception.cs.cmu.edu/

## Terms

The CMU Panoptic Studio data is provided for **research, non-commercial use only**, under
the CMU Panoptic Studio terms of use (as recorded in the project's shared data folder,
`/work/shared/data/README.md`: "CMU Panoptic terms: research, non-commercial"). These
fixtures stay under those terms: they are not covered by the SDK's MIT / Apache-2.0
licence. Cite the papers above in any publication that uses them.

## What was changed

- Images: downscaled by {scale} from 1920x1080 to {w}x{h} pixels (Pillow, Lanczos) and
  re-encoded as JPEG, quality {quality}. Nothing else (no colour change, no crop).
- Calibration: `calibration_{seq}_hd.json` is `calibration_{seq}.json` reduced to the
  cameras of type `hd` ({n_hd} cameras, `00_00`..`00_31`, every field kept; the {n_other} VGA
  cameras dropped; top-level keys kept). It describes the **full-size** images
  (`resolution` 1920x1080, `K` in full-size pixels): scale `K` by 1/{scale} (and mind the
  half-pixel offset convention of your resize) to use it with these images. `t` is in
  centimetres, world-to-camera, `distCoef` in OpenCV order (k1 k2 p1 p2 k3).
- Made by `make_fixtures.py` in this folder.

## Known bad views

- **00_08 and 00_29**: their frame-0 file is not an image of the dome but a uniform
  stand-in image (every pixel RGB (0, 135, 0), the same file for both cameras), so the
  whole image differs from frame 285 ("exposure changed"). There is no usable clean plate for
  these two views: background subtraction marks (almost) the whole image as foreground,
  which a product-of-views visual hull treats as a view that carves nothing.
- **00_22, 00_27 and 00_28**: their silhouettes disagree with the other views when carved
  with this calibration (most likely a calibration problem). A robust PVH must survive
  them.
- Cameras 00_23, 00_30 and 00_31 are in the calibration but have no images here.
"""


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else DEFAULT_SOURCE
    dst = os.path.dirname(os.path.abspath(__file__))

    pattern = re.compile(r"^hd_(\d\d_\d\d)_frame(\d+)\.jpg$")
    found = {}
    for name in os.listdir(src):
        m = pattern.match(name)
        if m:
            found.setdefault(m.group(1), set()).add(int(m.group(2)))
    views = sorted(v for v, frames in found.items() if all(f in frames for f in FRAMES))
    if not views:
        sys.exit(f"no hd_00_XX_frame{{0,285}}.jpg pairs in {src}")
    missing = sorted(set(found) - set(views))
    if missing:
        print(f"warning: views without both frames, skipped: {missing}")

    size = None
    for view in views:
        for frame in FRAMES:
            name = f"hd_{view}_frame{frame}.jpg"
            with Image.open(os.path.join(src, name)) as im:
                im = im.convert("RGB")
                w, h = im.size
                if w % SCALE or h % SCALE:
                    sys.exit(f"{name}: {w}x{h} is not divisible by {SCALE}")
                small = im.resize((w // SCALE, h // SCALE), Image.LANCZOS)
                small.save(os.path.join(dst, name), "JPEG", quality=QUALITY)
                size = small.size

    calib_name = f"calibration_{SEQUENCE}.json"
    with open(os.path.join(src, calib_name)) as f:
        calib = json.load(f)
    out = {k: v for k, v in calib.items() if k != "cameras"}
    out["cameras"] = [c for c in calib["cameras"] if c.get("type") == "hd"]
    # Keep the top-level key order of the original.
    out = {k: out[k] for k in calib}
    with open(os.path.join(dst, f"calibration_{SEQUENCE}_hd.json"), "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")

    with open(os.path.join(dst, "CREDITS.md"), "w") as f:
        f.write(
            CREDITS.format(
                n_views=len(views),
                views=", ".join(views),
                scale=SCALE,
                w=size[0],
                h=size[1],
                quality=QUALITY,
                seq=SEQUENCE,
                n_hd=len(out["cameras"]),
                n_other=len(calib["cameras"]) - len(out["cameras"]),
            )
        )
    print(f"wrote {2 * len(views)} images ({size[0]}x{size[1]}), "
          f"{len(out['cameras'])} hd cameras, CREDITS.md into {dst}")


if __name__ == "__main__":
    main()
