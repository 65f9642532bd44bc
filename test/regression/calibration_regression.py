#!/usr/bin/env python3
"""Learning from experience pays (issue 16), kept as a regression (ctest label "regression").
Standard library only.

  calibration_regression.py BIN_DIR OUT_DIR

fp-simulate drives a tour of office_a (seed 1, the realistic camera) and fp-calibrate fits on it
(with its truth); then
  - every fitted bound lies in its physical range (corners' distances >= 0, hues' saturations in
    [0, 1], edges' gradients >= 0, low < high, 0 <= min < max <= 1), the new-place fit ran
    without lowering its held-out objective (on this tour it keeps the base d), and the INI
    keeps the commented defaults under a header naming the input;
  - Table 1, offices protocol, realistic camera, both sensors (scripts/table1, the same runs
    with and without -c) on the five other shared plans: global alignment with uncertainty,
    calibrated, above the default on the mean by MEAN_GAIN_FLOOR points and on no plan below
    it by more than PLAN_MARGIN;
  - topo-slam on a tour of office_b (realistic camera): at least as many true revisits
    recognised, no more false merges.
Measured when written: Table 1 mean 72.00 % -> 80.00 % (office_b 71.43 -> 82.86, office_c
64.29 -> 68.57, lab_intel 74.29 -> 78.57, lab_a_scan 75.71 -> 85.71, Freiburg52_scan 74.29 ->
84.29); topo-slam office_b recognised 84 -> 90 of 100, false merges 0 -> 0.
"""
import configparser
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PLANS_DIR = os.path.join(ROOT, "..", "shared", "datasets", "floorplans")
OTHER_PLANS = ["office_b", "office_c", "lab_intel", "lab_a_scan", "Freiburg52_scan"]
MATCHER = "global_alignment_uncertainty"
REALISTIC = os.path.join(ROOT, "apps", "fp-simulate", "realistic.ini")
MEAN_GAIN_FLOOR = 5.0  # issue 16's target; measured +8.00 points
PLAN_MARGIN = 1.5      # one query of 70; measured: every plan above its default


def tool(bin_dir, name):
    return os.path.join(bin_dir, "apps", name, name)


def simulate_tour(bin_dir, plan, stem):
    subprocess.run([tool(bin_dir, "fp-simulate"), "-f", os.path.join(PLANS_DIR, plan + ".png"),
                    "--rooms-image", os.path.join(PLANS_DIR, plan + "_gt_segmentation.png"),
                    "-c", REALISTIC, "-w", "path", "--seed", "1", "-o", stem + ".rawlog",
                    "--truth-out",
                    stem + ".truth"],
                   check=True, stderr=subprocess.DEVNULL)


def check_bounds(ini_path):
    failures = []
    with open(ini_path) as f:
        text = f.read()
    if not text.startswith("# fp-calibrate, ") or "office_a_tour.rawlog" not in text.split("\n")[0]:
        failures.append("the INI's header does not name the input: " + text.split("\n")[0])
    if "# Paper §3: u = min if value <= low_bound" not in text:
        failures.append("the INI lost the defaults' comments")
    ini = configparser.ConfigParser(comment_prefixes=("#", ";"), interpolation=None)
    ini.read_string(text)
    u = ini["uncertainty"]
    ranges = {"edge": (0.0, float("inf")), "hue": (0.0, 1.0), "corner": (0.0, float("inf"))}
    for t, (lo, hi) in ranges.items():
        low, high = float(u[t + "_low_bound"]), float(u[t + "_high_bound"])
        mn, mx = float(u[t + "_min"]), float(u[t + "_max"])
        print("%s: low %.4g high %.4g min %.3f max %.3f" % (t, low, high, mn, mx))
        if not (lo <= low < high <= hi):
            failures.append("%s bounds %g, %g outside [%g, %g] or not increasing" % (t, low, high,
                                                                                     lo, hi))
        if not (0.0 <= mn < mx <= 1.0):
            failures.append("%s min %g, max %g not 0 <= min < max <= 1" % (t, mn, mx))
    d = float(ini["mapping"]["new_node_dissimilarity"])
    print("new_node_dissimilarity %.4g" % d)
    if not d > 0:
        failures.append("new_node_dissimilarity not > 0: %g" % d)
    return failures


def check_new_place(report_path):
    """The new-place fit ran and, fitted or not, did not lower its held-out objective."""
    with open(report_path) as f:
        n = json.load(f)["new_place"]
    print("new place: " + n["message"])
    before = n["held_out"]["before"]["mean_log_probability"]
    after = n["held_out"]["after"]["mean_log_probability"]
    if after < before:
        return ["new-place fit lowered the held-out objective: %g -> %g" % (before, after)]
    return []


def table1(plan, config, out):
    cmd = ["bash", os.path.join(ROOT, "scripts", "table1"),
           "--floorplan", os.path.join(PLANS_DIR, plan + ".png"),
           "--rooms-image", os.path.join(PLANS_DIR, plan + "_gt_segmentation.png"),
           "--room-kind", "offices", "--simulator-config", REALISTIC,
           "--seed", "1", "--sensors", "both", "--work", out + ".work",
           "--json", out + ".json"] + (["-c", config] if config else [])
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(out + ".json") as f:
        return 100.0 * json.load(f)["matchers"][MATCHER]["success_rate"]


def topo_slam(bin_dir, stem, config, out_dir):
    cmd = [tool(bin_dir, "topo-slam"), "-i", stem + ".rawlog", "-t", stem + ".truth", "-d",
           out_dir, "--quiet"] + (["-c", config] if config else [])
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out_dir, "report.json")) as f:
        return json.load(f)["loop_closure"]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    bin_dir, out = sys.argv[1:]
    os.makedirs(out, exist_ok=True)
    failures = []
    tour = os.path.join(out, "office_a_tour")
    simulate_tour(bin_dir, "office_a", tour)
    cal = os.path.join(out, "calibrated.ini")
    subprocess.run([tool(bin_dir, "fp-calibrate"), "-i", tour + ".rawlog", "-t", tour + ".truth",
                    "-o", cal, "--json", os.path.join(out, "calibration.json")], check=True,
                   stdout=subprocess.DEVNULL)
    failures += check_bounds(cal)
    failures += check_new_place(os.path.join(out, "calibration.json"))

    default_sum = calibrated_sum = 0.0
    for plan in OTHER_PLANS:
        default = table1(plan, None, os.path.join(out, "table1_default_" + plan))
        calibrated = table1(plan, cal, os.path.join(out, "table1_calibrated_" + plan))
        print("%-16s %s: default %6.2f %%  calibrated %6.2f %%" % (plan, MATCHER, default,
                                                                 calibrated))
        default_sum += default
        calibrated_sum += calibrated
        if calibrated < default - PLAN_MARGIN:
            failures.append("%s: calibrated %.2f %% below the default's %.2f %% less %.1f" %
                            (plan, calibrated, default, PLAN_MARGIN))
    n = len(OTHER_PLANS)
    print("mean over %d plans: default %.2f %%  calibrated %.2f %%" % (n, default_sum / n,
                                                                    calibrated_sum / n))
    if calibrated_sum / n < default_sum / n + MEAN_GAIN_FLOOR:
        failures.append("mean: calibrated %.2f %% not %.1f points above the default's %.2f %%" %
                        (calibrated_sum / n, MEAN_GAIN_FLOOR, default_sum / n))

    b_tour = os.path.join(out, "office_b_tour")
    simulate_tour(bin_dir, "office_b", b_tour)
    before = topo_slam(bin_dir, b_tour, None, os.path.join(out, "slam_default"))
    after = topo_slam(bin_dir, b_tour, cal, os.path.join(out, "slam_calibrated"))
    print("topo-slam office_b: recognised %d -> %d of %d true revisits, false merges %d -> %d" %
          (before["recognised"], after["recognised"], after["true_revisits"],
           before["false_merges"], after["false_merges"]))
    if after["recognised"] < before["recognised"]:
        failures.append("topo-slam: fewer revisits recognised calibrated")
    if after["false_merges"] > before["false_merges"]:
        failures.append("topo-slam: more false merges calibrated")
    for f in failures:
        print("FAIL: " + f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
