#!/usr/bin/env python3
"""Runs the examples of the six tool pages as written, and checks that docs/outputs.md names
every key and column the tools write (ctest tool_page_examples, label "regression"), so that
the pages cannot drift from the tools. Standard library only.

  tool_page_examples.py BUILD_DIR

Each apps/<tool>/README.md holds one example between `<!-- example: begin -->` and
`<!-- example: end -->` markers, a fenced block of shell lines run from the repository's root
(they call ./build/apps/..., read datasets/ and apps/, write out/). Every block runs under
bash -euo pipefail in one fresh folder in which `build` points at BUILD_DIR and `datasets`,
`apps` at the source tree's; the blocks run in a fixed order, each must exit 0. Then every key
of every JSON report the examples wrote (topo-slam's report.json, fp-match's, fp-eval's and
fp-calibrate's --json) and every column of topo-slam's trace.csv must appear in
docs/outputs.md as a word.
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
TOOLS = ["fp-simulate", "fp-extract", "fp-match", "fp-eval", "fp-calibrate", "topo-slam"]
EXAMPLE = re.compile(r"<!-- example: begin -->\s*```[a-z]*\n(.*?)```\s*<!-- example: end -->", re.S)


def examples(tool):
    with open(os.path.join(ROOT, "apps", tool, "README.md"), encoding="utf-8") as f:
        return EXAMPLE.findall(f.read())


def json_keys(value, keys):
    if isinstance(value, dict):
        for k, v in value.items():
            keys.add(k)
            json_keys(v, keys)
    elif isinstance(value, list):
        for v in value:
            json_keys(v, keys)
    return keys


def main():
    build = os.path.abspath(sys.argv[1])
    work = tempfile.mkdtemp(prefix="fp_tool_pages_")
    os.symlink(build, os.path.join(work, "build"))
    for name in ("datasets", "apps"):
        os.symlink(os.path.join(ROOT, name), os.path.join(work, name))
    failures = []
    for tool in TOOLS:
        blocks = examples(tool)
        if not blocks:
            failures.append("apps/%s/README.md: no example between the markers" % tool)
        for script in blocks:
            run = subprocess.run(["bash", "-euo", "pipefail", "-c", script], cwd=work,
                                 capture_output=True, text=True)
            print("== apps/%s/README.md example: exit %d" % (tool, run.returncode))
            print(run.stdout[-1500:])
            if run.returncode != 0:
                print(run.stderr[-3000:])
                failures.append("apps/%s/README.md: the example failed (exit %d)"
                                % (tool, run.returncode))

    with open(os.path.join(ROOT, "docs", "outputs.md"), encoding="utf-8") as f:
        words = set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", f.read()))
    out = os.path.join(work, "out")
    reports = []
    for dirpath, _, names in os.walk(out):
        reports += [os.path.join(dirpath, n) for n in names if n.endswith(".json")]
    kinds = {os.path.basename(r) for r in reports}
    for needed in ("report.json", "match.json", "eval.json", "calibration.json"):
        if needed not in kinds:
            failures.append("the examples wrote no %s" % needed)
    for report in sorted(reports):
        with open(report, encoding="utf-8") as f:
            keys = json_keys(json.load(f), set())
        missing = sorted(k for k in keys if k not in words)
        if missing:
            failures.append("%s: keys not named in docs/outputs.md: %s"
                            % (os.path.relpath(report, work), ", ".join(missing)))
    traces = [os.path.join(d, "trace.csv") for d, _, n in os.walk(out) if "trace.csv" in n]
    if not traces:
        failures.append("the examples wrote no trace.csv")
    for trace in traces:
        with open(trace, encoding="utf-8") as f:
            columns = f.readline().strip().split(",")
        missing = [c for c in columns if c not in words]
        if missing:
            failures.append("%s: columns not named in docs/outputs.md: %s"
                            % (os.path.relpath(trace, work), ", ".join(missing)))

    for f in failures:
        print("FAIL:", f)
    if failures:
        print("work files kept in %s" % work)
    else:
        shutil.rmtree(work)  # a ctest run leaves nothing in /tmp
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
