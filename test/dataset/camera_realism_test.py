#!/usr/bin/python3
"""scripts/camera-realism on a few panoramas (ctest label "dataset"): four simulated ones of the
small office (fp-simulate, exported from the rawlog) against three real photos of
../shared/datasets/panoramas; its printed table, JSON and montage must be well formed. Not a
timed test and no figure is checked: the figures are for the reader.

  camera_realism_test.py BUILD_DIR
Exit 77 (skipped) without the photos or without python3-opencv / python3-numpy.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PHOTOS = os.path.join(ROOT, "..", "shared", "datasets", "panoramas")
METRICS = ["wall S", "wall V", "wall S>0.5", "vertical edges", "hue patches"]


def main():
    build = sys.argv[1]
    try:
        import cv2  # noqa: F401 (only whether it is there)
        import numpy  # noqa: F401
    except ImportError:
        print("python3-opencv / python3-numpy absent: skipped")
        sys.exit(77)
    real = [os.path.join(PHOTOS, n + ".jpg")
            for n in ("ferndale_studio_01", "studio_small_01", "lebombo")]
    if not all(os.path.exists(p) for p in real):
        print("%s absent: skipped" % PHOTOS)
        sys.exit(77)
    work = tempfile.mkdtemp(prefix="camera_realism_test-")
    office = os.path.join(ROOT, "datasets", "small_office")
    rawlog = os.path.join(work, "office.rawlog")
    subprocess.run([os.path.join(build, "apps", "fp-simulate", "fp-simulate"),
                    "-f", os.path.join(office, "small_office.png"),
                    "--rooms-image", os.path.join(office, "small_office_gt_segmentation.png"),
                    "--rooms", "2", "--places", "2", "--seed", "1", "-o", rawlog], check=True)
    out_json, out_png = os.path.join(work, "r.json"), os.path.join(work, "r.png")
    r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "camera-realism"),
                        "--rawlog", rawlog, "--real"] + real +
                       ["--fp-extract", os.path.join(build, "apps", "fp-extract", "fp-extract"),
                        "--json", out_json, "--montage", out_png, "--work",
                        os.path.join(work, "w")],
                       stdout=subprocess.PIPE, text=True, check=True)
    print(r.stdout)
    failures = []
    number = r"(\d+\.\d\d)"
    triple = number + " / " + number + " / " + number
    for m in METRICS:
        if not re.search("^" + re.escape(m) + r"\s+" + triple + r"\s+" + triple + r"\s*$",
                         r.stdout, re.M):
            failures.append("no table line for %r" % m)
    if not re.search(r"simulated \(4\)\s+real \(3\)", r.stdout):
        failures.append("the header does not count 4 simulated and 3 real panoramas")
    with open(out_json) as f:
        figures = json.load(f)
    for side in ("simulated", "real"):
        for m in METRICS:
            q = figures[side][m]
            if len(q) != 3 or not q[0] <= q[1] <= q[2]:
                failures.append("%s %s: not three ordered quartiles: %r" % (side, m, q))
    picture = cv2.imread(out_png)
    if picture is None or picture.shape[1] != 2 * 512 + 4:
        failures.append("the montage is not two 512-pixel columns")
    for f in failures:
        print("FAIL: " + f)
    if not failures:
        shutil.rmtree(work)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
