#!/usr/bin/env python3
"""Injected faults (issue 17, "Faults"): topo-slam, fp-extract and fp-simulate (its gzip rawlog
included) run under the LD_PRELOAD shim of test/fault/fault_injection.c, which fails or pauses
their N-th write, fsync, close or rename. Standard library only.

  injected_faults.py BUILD_DIR [CASE...]    run the cases (all by default); exit 1 on a failure
  injected_faults.py --list                 the case names (TOOL/CASE)

Each tool's outputs first hold an old content of our own. A failed write, fsync, close or rename
must end the run with exit status 1 and one line naming the output and the reason, with no temp
file left; after a failed write, fsync or close every old output is intact (the outputs of a run
are committed together, all or none); after a failed rename each output is its old content or
the new one, never a broken file. A kill -9 while the tool sleeps inside its N-th write or rename
(the shim's pause) leaves each output old or new; the next run completes and leaves no temp file.
The counts of a complete run (the shim's FP_FAULT_COUNTS) aim the faults at the first, middle and
last call. ctest runs it as injected_faults (label "regression").
"""
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

import hostile_inputs as h

FAILED_LINE = r"^%s: .*(No space left on device|Input/output error)\)$"


def tools(shared):
    """Each tool: its arguments (outputs relative to the case's folder) and its outputs."""
    rawlog, truth = shared["rawlog"], shared["truth"]
    return {
        "topo-slam": (["-i", rawlog, "-t", truth, "-d", "D", "--map-out", "m.map", "--quiet"],
                      ["m.map", "D/trace.csv", "D/report.json", "D/report.txt", "D/map.png",
                       "D/map.3Dscene", "D/map.graph", "D/entropy.png"]),
        "fp-extract": (["-i", rawlog, "-o", "x.fp"], ["x.fp"]),
        "fp-simulate": (["-f", h.PLAN, "--rooms-image", h.ROOMS, "-w", "path", "--seed", "1", "-o",
                         "x.rawlog", "--truth-out", "x.truth"], ["x.rawlog", "x.truth"]),
    }


def faults(tool, counts):
    """(name, call, at, errno, once) of each failing-call case, aimed by a complete run's counts."""
    w, f, c, r = counts["write"], counts["fsync"], counts["close"], counts["rename"]
    out = [("write_first_enospc", "write", 1, "ENOSPC", False),
           ("write_middle_eio", "write", max(1, w // 2), "EIO", False),
           ("write_last_enospc", "write", w, "ENOSPC", False),
           ("write_first_transient_eio", "write", 1, "EIO", True),
           ("write_last_transient_eio", "write", w, "EIO", True),
           ("fsync_first_eio", "fsync", 1, "EIO", True),
           ("fsync_last_eio", "fsync", f, "EIO", True),
           ("close_last_eio", "close", c, "EIO", True),
           ("rename_first_eio", "rename", 1, "EIO", True),
           ("rename_last_eio", "rename", r, "EIO", True)]
    if tool in ("fp-simulate", "topo-slam"):
        # Every write failing once (a transient EIO): fp-simulate's gzip rawlog and truth, each of
        # topo-slam's outputs (map.3Dscene and map.graph included, which MRPT's savers wrote
        # without checking).
        out += [("write_%d_transient_eio" % n, "write", n, "EIO", True) for n in range(2, w)]
    return out


def kills(counts):
    """(name, call, at) of each kill -9 inside a paused call."""
    w, r = counts["write"], counts["rename"]
    return [("kill_in_write_first", "write", 1), ("kill_in_write_middle", "write", max(1, w // 2)),
            ("kill_in_write_last", "write", w), ("kill_in_rename_last", "rename", r)]


def shim_env(build, **settings):
    env = dict(os.environ)
    env["LD_PRELOAD"] = os.path.join(build, "test", "fault", "libfp_fault_injection.so")
    env.update({"FP_FAULT_" + k.upper(): str(v) for k, v in settings.items()})
    return env


def run(build, tool, args, work, env, timeout=h.TIMEOUT_S):
    return subprocess.run([os.path.join(build, "apps", tool, tool)] + args, cwd=work, env=env,
                          stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          timeout=timeout)


def comparable(data):
    """The bytes with every number replaced: the reports carry run times."""
    return re.sub(rb"-?\d+(\.\d+)?(e-?\d+)?", b"#", data)


def plant_old(work, outputs):
    for o in outputs:
        os.makedirs(os.path.dirname(os.path.join(work, o)) or work, exist_ok=True)
        h.write(os.path.join(work, o), b"old content of " + o.encode() + b"\n")


def read(path):
    with open(path, "rb") as f:
        return f.read()


def temps(work):
    return [os.path.join(d, n) for d, _, names in os.walk(work) for n in names if ".tmp" in n]


def outputs_problem(work, outputs, new, new_allowed):
    for o in outputs:
        path = os.path.join(work, o)
        if not os.path.exists(path):
            return "%s is gone" % o
        data = read(path)
        if data == b"old content of " + o.encode() + b"\n":
            continue
        if not new_allowed:
            return "%s was replaced (the old file must stay: nothing is committed)" % o
        if comparable(data) != comparable(new[o]):
            return "%s is neither the old nor the new file (%d bytes)" % (o, len(data))
    return None


def failure_problem(tool, r):
    bad = h.one_line_problem(r.stderr)
    if bad:
        return bad
    if r.returncode != 1:
        return "exit %d, expected 1" % r.returncode
    lines = [l for l in r.stderr.decode().splitlines() if l.strip()]
    if not lines or not re.search(FAILED_LINE % tool, lines[-1]):
        return "last stderr line %r is not the write error" % (lines[-1] if lines else "")
    if sum(1 for l in lines if l.startswith(tool + ":") and "fail" in l) > 1:
        return "more than one error line"
    return None


def fault_case(build, tool, args, outputs, new, spec, work):
    name, call, at, errno_name, once = spec
    plant_old(work, outputs)
    env = shim_env(build, call=call, at=at, errno=errno_name, once=1 if once else 0)
    r = run(build, tool, args, work, env)
    return (failure_problem(tool, r) or
            outputs_problem(work, outputs, new, new_allowed=call == "rename") or
            ("temp files left: %s" % temps(work) if temps(work) else None))


def kill_case(build, tool, args, outputs, new, spec, work):
    name, call, at = spec
    plant_old(work, outputs)
    ready = os.path.join(work, "in_the_window")
    env = shim_env(build, call=call, at=at, action="pause", pause_s=120, ready=ready)
    p = subprocess.Popen([os.path.join(build, "apps", tool, tool)] + args, cwd=work, env=env,
                         stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL)
    deadline = time.time() + h.TIMEOUT_S
    while not os.path.exists(ready) and p.poll() is None and time.time() < deadline:
        time.sleep(0.02)
    if not os.path.exists(ready):
        p.kill()
        p.wait()
        return "the run never reached %s %d" % (call, at)
    p.send_signal(signal.SIGKILL)
    p.wait()
    os.unlink(ready)
    why = outputs_problem(work, outputs, new, new_allowed=True)
    if why:
        return "after the kill: " + why
    again = run(build, tool, args, work, dict(os.environ))
    if again.returncode != 0:
        return "the run after the kill failed: %r" % again.stderr[-300:]
    why = outputs_problem(work, outputs, new, new_allowed=True)
    for o in outputs:
        if not why and comparable(read(os.path.join(work, o))) != comparable(new[o]):
            why = "%s is not the new file after the next run" % o
    return why or ("temp files left after the next run: %s" % temps(work) if temps(work) else None)


def main():
    if sys.argv[1:] == ["--list"]:
        counts = {"write": 6, "fsync": 3, "close": 4, "rename": 2}
        for tool in tools({"rawlog": "R", "truth": "T"}):
            for spec in faults(tool, counts) + kills(counts):
                print("%s/%s" % (tool, spec[0]))
        return 0
    build = os.path.abspath(sys.argv[1])
    wanted = set(sys.argv[2:])
    top = tempfile.mkdtemp(prefix="fp_faults_")
    shared = h.make_shared(build, top)
    failures = 0
    for tool, (args, outputs) in tools(shared).items():
        # A complete run under the shim: the new outputs, and how many calls of each kind.
        ref = os.path.join(top, tool, "complete")
        os.makedirs(ref)
        counts_file = os.path.join(ref, "counts")
        r = run(build, tool, args, ref, shim_env(build, counts=counts_file))
        if r.returncode != 0:
            print("FAIL %s: the complete run failed: %r" % (tool, r.stderr[-300:]))
            failures += 1
            continue
        words = read(counts_file).split()
        counts = {words[i].decode(): int(words[i + 1]) for i in range(0, len(words), 2)}
        new = {o: read(os.path.join(ref, o)) for o in outputs}
        cases = [(s, fault_case) for s in faults(tool, counts)] + \
                [(s, kill_case) for s in kills(counts)]
        for spec, case in cases:
            name = "%s/%s" % (tool, spec[0])
            if wanted and name not in wanted:
                continue
            work = os.path.join(top, tool, spec[0])
            os.makedirs(work)
            t0 = time.time()
            try:
                why = case(build, tool, args, outputs, new, spec, work)
            except subprocess.TimeoutExpired:
                why = "hangs"
            print("%s %-44s %-12s %5.1fs %s" % ("ok  " if why is None else "FAIL", name,
                                                "%s %d" % (spec[1], spec[2]), time.time() - t0,
                                                why or ""), flush=True)
            failures += why is not None
    print("%d case(s) failed" % failures if failures else "all cases passed")
    h.finish(top, failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
