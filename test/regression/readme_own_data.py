#!/usr/bin/env python3
"""Runs the "Your own data" example of README.md as written (ctest readme_own_data, label
"regression"), so that the README cannot drift from the tools. Standard library only.

  readme_own_data.py BUILD_DIR

The lines between the README's "own-data example" markers run under bash in a fresh folder in
which `build` points at BUILD_DIR (the example calls ./build/apps/...). Then the outputs the
README promises are checked. Exit 77 (skipped) when the example's MRPT dataset is not installed.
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
SIM = "/usr/share/mrpt/datasets/graphslam-engine-demos/action_observations_map"


def example_lines(readme):
    m = re.search(r"<!-- own-data example: begin -->\s*```\n(.*?)```\s*<!-- own-data example: end -->",
                  readme, re.S)
    if not m:
        sys.exit("README.md: no own-data example between its markers")
    return m.group(1)


def main():
    build = os.path.abspath(sys.argv[1])
    if not os.path.exists(os.path.join(SIM, "simul.rawlog")):
        print("skipped: %s/simul.rawlog not installed (Debian package mrpt-common)" % SIM)
        return 77
    with open(os.path.join(ROOT, "README.md"), encoding="utf-8") as f:
        script = example_lines(f.read())
    work = tempfile.mkdtemp(prefix="fp_readme_")
    os.symlink(build, os.path.join(work, "build"))
    run = subprocess.run(["bash", "-euo", "pipefail", "-c", script], cwd=work,
                         capture_output=True, text=True)
    print(run.stdout[-3000:])
    if run.returncode != 0:
        print(run.stderr[-3000:])
        sys.exit("the README's own-data example failed (exit %d)" % run.returncode)
    out = os.path.join(work, "out", "own")
    failures = []
    if "LASER_SIM" not in run.stdout:
        failures.append("rawlog-edit did not list the LASER_SIM label")
    if "no camera image" not in run.stderr:
        failures.append("no warning that the rawlog has no camera")
    for name in ["simul.map", "trace.csv", "report.json", "report.txt", "map.png", "map.3Dscene",
                 "map.graph", "entropy.png"]:
        path = os.path.join(out, name)
        if not os.path.exists(path) or os.path.getsize(path) == 0:
            failures.append("out/own/%s missing or empty" % name)
    with open(os.path.join(out, "report.json"), encoding="utf-8") as f:
        report = json.load(f)
    if report["frames_with_scans"] != report["frames"] or report["frames_with_images"] != 0:
        failures.append("frames: %s" % {k: report[k] for k in
                                         ("frames", "frames_with_scans", "frames_with_images")})
    # The simulator's .GT.txt was read: the truth figures exist and the map is not degenerate.
    lc = report.get("loop_closure")
    if not lc or lc["true_revisits"] == 0:
        failures.append("no loop-closure figures from the ground truth: %s" % lc)
    elif lc["recognised"] == 0:
        failures.append("no revisit recognised: %s" % lc)
    if report["nodes"] < 10 or report["nodes"] >= report["events"]:
        failures.append("nodes %d for %d events" % (report["nodes"], report["events"]))
    for f in failures:
        print("FAIL:", f)
    if failures:
        print("work files kept in %s" % work)
    else:
        shutil.rmtree(work)  # a ctest run leaves nothing in /tmp
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
