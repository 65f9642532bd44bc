#!/usr/bin/env python3
"""The paper's Table 1 protocol on every floor plan of ../shared/datasets/floorplans, kept as a
regression (ctest label "regression"). Standard library only.

  table1_regression.py run PLAN OUT_DIR   runs scripts/table1 on PLAN (seed 1, both sensors,
                                          fixed heading, the 7 largest rooms: --room-kind any,
                                          as when the floors were measured), writes
                                          OUT_DIR/PLAN.json and checks it against the floors
                                          measured below
  table1_regression.py order OUT_DIR      checks the paper's ordering on the mean over plans:
                                          with uncertainty >= without >= minimum energy
  table1_regression.py offices PLAN OUT_DIR  (PLAN a key of MEASURED_OFFICES) the offices
                                          protocol with the realistic camera
                                          (docs/design.md "Table 1, offices protocol"): seed 1,
                                          both sensors, fixed heading, --room-kind offices,
                                          --simulator-config apps/fp-simulate/realistic.ini;
                                          writes OUT_DIR/PLAN_offices.json and checks it against
                                          MEASURED_OFFICES
  table1_regression.py offices-known-heading PLAN OUT_DIR  the same with the heading known to
                                          within 15 degrees (--heading-window 15, as the paper
                                          matched: "the orientation of the robot was
                                          approximately the same"); MEASURED_KNOWN_HEADING
  table1_regression.py offices-calibrated PLAN OUT_DIR  the same, calibrated first on a tour of
                                          the plan (--calibrate: fp-calibrate fits the
                                          uncertainty bounds, costs and tau from experience,
                                          matching within the same window);
                                          MEASURED_CALIBRATED
  table1_regression.py offices-calibrated-seed3 PLAN OUT_DIR  the same with --seed 3, whose
                                          lab_a_scan tour gives a fit that recognises fewer
                                          held-out revisits: fp-calibrate keeps the base
                                          (with the fit, 61.43 % with uncertainty);
                                          MEASURED_CALIBRATED_SEED3

The offices rows also keep global_alignment_uncertainty_colour (fp-eval's fused row,
--colour-weight 0.3: docs/design.md "Fused with colour").

The floors are the figures measured when this test was written, less a margin (5 points of
success rate, 0.25 of mean rank), so that a change that makes matching clearly worse fails
while seeds and noise do not. They are not targets: the paper's are 58.82 / 75 / 83.82 %.
"""
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PLANS_DIR = os.path.join(ROOT, "..", "shared", "datasets", "floorplans")
MATCHERS = ["min_energy", "global_alignment", "global_alignment_uncertainty"]
PLANS = ["office_a", "office_b", "office_c", "lab_intel", "lab_a_scan", "Freiburg52_scan"]

# Measured (success rate %, mean rank) per plan and matcher: scripts/table1 --seed 1
# --sensors both --room-kind any, fixed heading, empty world.
MEASURED = {
    "office_a": {"min_energy": (50.00, 2.51), "global_alignment": (50.00, 2.54),
                 "global_alignment_uncertainty": (60.00, 2.33)},
    "office_b": {"min_energy": (61.43, 2.00), "global_alignment": (67.14, 1.91),
                 "global_alignment_uncertainty": (70.00, 1.81)},
    "office_c": {"min_energy": (50.00, 2.27), "global_alignment": (48.57, 2.31),
                 "global_alignment_uncertainty": (50.00, 2.21)},
    "lab_intel": {"min_energy": (51.43, 2.09), "global_alignment": (52.86, 2.09),
                  "global_alignment_uncertainty": (55.71, 2.10)},
    "lab_a_scan": {"min_energy": (40.00, 2.79), "global_alignment": (42.86, 2.69),
                   "global_alignment_uncertainty": (47.14, 2.56)},
    "Freiburg52_scan": {"min_energy": (54.29, 2.37), "global_alignment": (48.57, 2.30),
                        "global_alignment_uncertainty": (52.86, 2.23)},
}
# Measured the same way with the offices protocol and the realistic camera: scripts/table1
# --seed 1 --sensors both --room-kind offices --simulator-config apps/fp-simulate/realistic.ini,
# fixed heading, empty world (docs/design.md "Table 1, offices protocol"). One plan only.
MEASURED_OFFICES = {
    "Freiburg52_scan": {"min_energy": (77.14, 1.86), "global_alignment": (78.57, 1.79),
                        "global_alignment_uncertainty": (74.29, 1.80),
                        "global_alignment_uncertainty_colour": (87.14, 1.41)},
}
# The same with --heading-window 15 (one plan).
MEASURED_KNOWN_HEADING = {
    "lab_intel": {"min_energy": (78.57, 1.41), "global_alignment": (80.00, 1.39),
                  "global_alignment_uncertainty": (82.86, 1.34),
                  "global_alignment_uncertainty_colour": (91.43, 1.14)},
}
# The same with --calibrate.
MEASURED_CALIBRATED = {
    "lab_intel": {"min_energy": (78.57, 1.41), "global_alignment": (85.71, 1.24),
                  "global_alignment_uncertainty": (88.57, 1.23),
                  "global_alignment_uncertainty_colour": (92.86, 1.11)},
    # Its tour's recognition fit takes tau down to the key's lower end (0.001), where it stays.
    "lab_a_scan": {"min_energy": (77.14, 1.54), "global_alignment": (91.43, 1.24),
                   "global_alignment_uncertainty": (92.86, 1.17),
                   "global_alignment_uncertainty_colour": (94.29, 1.13)},
}
# The same with --seed 3 (one plan).
MEASURED_CALIBRATED_SEED3 = {
    "lab_a_scan": {"min_energy": (80.00, 1.29), "global_alignment": (84.29, 1.24),
                   "global_alignment_uncertainty": (84.29, 1.20),
                   "global_alignment_uncertainty_colour": (88.57, 1.21)},
}
SUCCESS_MARGIN = 5.0
RANK_MARGIN = 0.25


def run(plan, out_dir, offices=False, known_heading=False, calibrated=False, seed=1):
    os.makedirs(out_dir, exist_ok=True)
    stem = (plan + ("_offices" if offices else "") + ("_known_heading" if known_heading else "")
            + ("_calibrated" if calibrated else "") + ("_seed%d" % seed if seed != 1 else ""))
    out = os.path.join(out_dir, stem + ".json")
    work = os.path.join(out_dir, stem)
    cmd = ["bash", os.path.join(ROOT, "scripts", "table1"),
           "--floorplan", os.path.join(PLANS_DIR, plan + ".png"),
           "--rooms-image", os.path.join(PLANS_DIR, plan + "_gt_segmentation.png"),
           "--seed", str(seed), "--sensors", "both", "--work", work, "--json", out]
    if offices:
        cmd += ["--room-kind", "offices", "--simulator-config",
                os.path.join(ROOT, "apps", "fp-simulate", "realistic.ini")]
    else:
        cmd += ["--room-kind", "any"]
    if known_heading:
        cmd += ["--heading-window", "15"]
    if calibrated:
        cmd += ["--calibrate"]
    subprocess.run(cmd, check=True)
    with open(out) as f:
        report = json.load(f)
    measured = (MEASURED_CALIBRATED_SEED3 if calibrated and seed == 3
                else MEASURED_CALIBRATED if calibrated
                else MEASURED_KNOWN_HEADING if known_heading
                else MEASURED_OFFICES if offices else MEASURED)
    failures = []
    for m in measured[plan]:  # the three matchers, and the fused row where it was measured
        got = report["matchers"][m]
        success, rank = 100.0 * got["success_rate"], got["mean_rank"]
        floor_success, ceil_rank = measured[plan][m]
        print("%s %-30s success %6.2f %% (floor %6.2f)  mean rank %.2f (ceiling %.2f)" %
              (plan, m, success, floor_success - SUCCESS_MARGIN, rank, ceil_rank + RANK_MARGIN))
        if success < floor_success - SUCCESS_MARGIN:
            failures.append("%s: success %.2f %% below %.2f %%" % (m, success,
                                                                   floor_success - SUCCESS_MARGIN))
        if rank > ceil_rank + RANK_MARGIN:
            failures.append("%s: mean rank %.2f above %.2f" % (m, rank, ceil_rank + RANK_MARGIN))
    return failures


def order(out_dir):
    means = {m: [0.0, 0.0] for m in MATCHERS}
    for plan in PLANS:
        with open(os.path.join(out_dir, plan + ".json")) as f:
            report = json.load(f)
        for m in MATCHERS:
            means[m][0] += 100.0 * report["matchers"][m]["success_rate"] / len(PLANS)
            means[m][1] += report["matchers"][m]["mean_rank"] / len(PLANS)
    for m in MATCHERS:
        print("mean over %d plans: %-30s success %6.2f %%  mean rank %.2f" %
              (len(PLANS), m, means[m][0], means[m][1]))
    me, ga, gau = (means[m][0] for m in MATCHERS)
    failures = []
    if not gau >= ga:
        failures.append("with uncertainty (%.2f %%) below without (%.2f %%)" % (gau, ga))
    if not ga >= me:
        failures.append("global alignment (%.2f %%) below minimum energy (%.2f %%)" % (ga, me))
    return failures


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "run":
        failures = run(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 4 and sys.argv[1] == "offices" and sys.argv[2] in MEASURED_OFFICES:
        failures = run(sys.argv[2], sys.argv[3], offices=True)
    elif (len(sys.argv) == 4 and sys.argv[1] == "offices-known-heading"
          and sys.argv[2] in MEASURED_KNOWN_HEADING):
        failures = run(sys.argv[2], sys.argv[3], offices=True, known_heading=True)
    elif (len(sys.argv) == 4 and sys.argv[1] == "offices-calibrated"
          and sys.argv[2] in MEASURED_CALIBRATED):
        failures = run(sys.argv[2], sys.argv[3], offices=True, known_heading=True,
                       calibrated=True)
    elif (len(sys.argv) == 4 and sys.argv[1] == "offices-calibrated-seed3"
          and sys.argv[2] in MEASURED_CALIBRATED_SEED3):
        failures = run(sys.argv[2], sys.argv[3], offices=True, known_heading=True,
                       calibrated=True, seed=3)
    elif len(sys.argv) == 3 and sys.argv[1] == "order":
        failures = order(sys.argv[2])
    else:
        sys.exit(__doc__)
    for f in failures:
        print("FAIL: " + f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
