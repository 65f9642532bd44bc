#!/usr/bin/env python3
"""Hostile inputs against every tool (issue 17): each case runs one tool on an input that the
script writes itself (no binary file is committed), and expects its exit status and one line
on stderr matching a pattern: no backtrace, no binary bytes, no '\\r' progress in a log.
Standard library only.

  hostile_inputs.py BUILD_DIR [CASE...]     run the cases (all by default); exit 1 on a failure
  hostile_inputs.py --list                  the case names

ctest runs it as hostile_inputs (label "regression"). A case passes when the status is the one
expected, stderr's last line matches the expected pattern (for a failure: it is the only line
that names an error) and every other check of the case holds (no stale temp file, the old
output kept, a device still a device, ...).
"""
import gzip
import os
import re
import resource
import shutil
import signal
import stat
import struct
import subprocess
import sys
import tempfile
import threading
import time
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
DEMO_REFS = os.path.join(ROOT, "datasets", "demo", "references.fp")
DEMO_QUERIES = os.path.join(ROOT, "datasets", "demo", "queries.fp")
PLAN = os.path.join(ROOT, "datasets", "small_office", "small_office.png")
ROOMS = os.path.join(ROOT, "datasets", "small_office", "small_office_gt_segmentation.png")
TIMEOUT_S = 60
# Real data beside the checkout (docs/design.md, "Real data the project does not own"): cases that need it are left out without it.
SHARED = os.path.join(ROOT, "..", "shared", "datasets")
PANORAMAS = os.path.join(SHARED, "panoramas")
CARMEN_INTEL = os.path.join(SHARED, "carmen", "intel-corrected.log.gz")


# ---- inputs the script writes ---------------------------------------------------------------

def png(path, width, height, pixel=lambda x, y: 255):
    """An 8-bit greyscale PNG (zlib and struct: the format is simple enough)."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(
            ">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    raw = bytearray()
    for y in range(height):
        raw.append(0)
        raw.extend(bytes(pixel(x, y) for x in range(width)))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0,
                                                                    0, 0)) +
                chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b""))


def big_png(path, width, height):
    """A white greyscale PNG too large to build as a Python string row by row."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(
            ">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    comp = zlib.compressobj(9)
    row = b"\x00" + b"\xff" * width
    data = b"".join(comp.compress(row) for _ in range(height)) + comp.flush()
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0,
                                                                    0, 0)) +
                chunk(b"IDAT", data) + chunk(b"IEND", b""))


def jpeg(width, height):
    """A valid baseline greyscale JPEG of one flat grey: every 8x8 block has DC difference 0 and
    no AC coefficient, so one Huffman code of one bit each ('0') describes the whole scan."""
    def seg(marker, data):
        return b"\xff" + bytes([marker]) + struct.pack(">H", len(data) + 2) + data
    dqt = seg(0xDB, b"\x00" + bytes([1] * 64))
    sof = seg(0xC0, b"\x08" + struct.pack(">HH", height, width) + b"\x01" + b"\x01\x11\x00")
    # DC table 0 and AC table 0: one code of length 1 each, for symbol 0 (DC category 0; EOB).
    counts = bytes([1] + [0] * 15)
    dht = seg(0xC4, b"\x00" + counts + b"\x00") + seg(0xC4, b"\x10" + counts + b"\x00")
    sos = seg(0xDA, b"\x01\x01\x00\x00\x3f\x00")
    blocks = ((width + 7) // 8) * ((height + 7) // 8)
    bits = "00" * blocks
    bits += "1" * (-len(bits) % 8)
    scan = bytes(int(bits[i:i + 8], 2) for i in range(0, len(bits), 8))
    return b"\xff\xd8" + dqt + sof + dht + sos + scan + b"\xff\xd9"


def noise(n, seed=17):
    """n random bytes, the same in every run."""
    import random
    rng = random.Random(seed)
    return bytes(rng.randrange(256) for _ in range(n))


def write(path, data, mode="wb"):
    with open(path, mode) as f:
        f.write(data)
    return path


def fingerprint_line(n, ident="q"):
    step = 6.28 / (n + 1)
    return "id=%s symbols=%s u=%s bearing=%s\n" % (ident, "c" * n, ",".join(["0.9"] * n),
                                                  ",".join("%.6f" % (i * step) for i in range(n)))


def random_fingerprints(path, n, labels, seed=5):
    """Fingerprints of n random features each, with poses, one per label given."""
    import random
    rng = random.Random(seed)
    alphabet = "vABCDEFGHIJKLMNOPcebfn"
    lines = []
    for i, label in enumerate(labels):
        bearings = sorted(rng.uniform(0, 6.283) for _ in range(n))
        lines.append("id=%d label=%s pose=%f,%f,%f symbols=%s u=%s bearing=%s\n" % (
            i, label, rng.uniform(0, 10), rng.uniform(0, 10), rng.uniform(0, 6.28),
            "".join(rng.choice(alphabet) for _ in range(n)),
            ",".join("%.3f" % rng.uniform(0, 1) for _ in range(n)),
            ",".join("%.6f" % b for b in bearings)))
    write(path, "".join(lines), "w")


MAP_NODE = ("node id=0 type=room doors=none visits=1 pose=0,0,0 driven=0\n"
            "fingerprint symbols=cv u=0.9,0.8 bearing=0.1,1.2 value=2,35\n")


def map_text(node_line=None, edge_line=None, nodes=2):
    text = "fp-topomap 1\n" + MAP_NODE + MAP_NODE.replace("id=0", "id=1")
    if node_line:
        text = "fp-topomap 1\n" + node_line + "\nfingerprint symbols=c u=0.9 bearing=0.1\n" + \
            MAP_NODE.replace("id=0", "id=1")
    edges = 0
    if edge_line:
        text += edge_line + "\n"
        edges = 1
    return text + "end nodes=%d edges=%d\n" % (nodes, edges)


# ---- running a case ---------------------------------------------------------------------------

class Case:
    def __init__(self, name, tool, args, rc, message, setup=None, check=None, stdin=None,
                 limit_file_size=None, kill_after=None, timeout=TIMEOUT_S, max_rss_mb=None,
                 xfsz_default=False, max_cpu_s=None):
        self.name, self.tool, self.args, self.rc, self.message = name, tool, args, rc, message
        self.setup, self.check, self.stdin = setup, check, stdin
        self.limit_file_size, self.timeout = limit_file_size, timeout
        self.max_rss_mb = max_rss_mb  # the tool's peak resident memory must stay below this
        # With the file-size limit, SIGXFSZ left at its default (a shell's), not ignored.
        self.xfsz_default = xfsz_default
        # The tool's CPU time (user + system) must stay below this: a bound on work that a
        # loaded machine's wall clock would blur.
        self.max_cpu_s = max_cpu_s


class Finished:
    """What subprocess.run returns, with the child's peak resident memory (wait4's rusage)."""
    def __init__(self, returncode, stdout, stderr, max_rss_kb, cpu_s=0.0):
        self.returncode, self.stdout, self.stderr = returncode, stdout, stderr
        self.max_rss_kb = max_rss_kb
        self.cpu_s = cpu_s


def run_tool(build, tool, args, work, limit_file_size=None, timeout=TIMEOUT_S, xfsz_default=False):
    exe = os.path.join(build, "apps", tool, tool)

    def limits():
        # An injected write error: past this size write() fails with EFBIG (SIGXFSZ ignored).
        if limit_file_size is not None:
            signal.signal(signal.SIGXFSZ, signal.SIG_DFL if xfsz_default else signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit_file_size, limit_file_size))
        # 2 GB of address space on top of what the libraries map: the caps must hold below it.
        resource.setrlimit(resource.RLIMIT_AS, (6 << 30, 6 << 30))

    # The child reaped with wait4, not subprocess's wait: its rusage carries the peak resident
    # memory of this one run. stdout and stderr stay pipes (a case writes through
    # /proc/self/fd/1), drained by threads while the child runs.
    p = subprocess.Popen([exe] + args, cwd=work, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, preexec_fn=limits)
    drained = {}
    readers = [threading.Thread(target=lambda k=k, f=f: drained.__setitem__(k, f.read()))
               for k, f in (("out", p.stdout), ("err", p.stderr))]
    for t in readers:
        t.start()
    lock, state = threading.Lock(), {"reaped": False, "killed": False}

    def kill():
        with lock:
            if not state["reaped"]:
                state["killed"] = True
                p.kill()
    timer = threading.Timer(timeout, kill)
    timer.start()
    _, status, usage = os.wait4(p.pid, 0)
    with lock:
        state["reaped"] = True
    timer.cancel()
    for t in readers:
        t.join()
    p.stdout.close()
    p.stderr.close()
    p.returncode = os.waitstatus_to_exitcode(status)  # reaped: Popen must not wait again
    if state["killed"]:
        raise subprocess.TimeoutExpired(exe, timeout)
    return Finished(p.returncode, drained["out"], drained["err"], usage.ru_maxrss,
                    usage.ru_utime + usage.ru_stime)


def one_line_problem(stderr):
    """Why stderr is not one clean error line, or None."""
    if b"\r" in stderr:
        return "'\\r' in stderr (progress in a log)"
    try:
        text = stderr.decode("utf-8")
    except UnicodeDecodeError:
        return "stderr is not UTF-8 (binary bytes)"
    if any(ord(c) < 32 and c not in "\n\t" for c in text):
        return "control characters in stderr"
    if re.search(r"(?i)backtrace|==\d+==|\[CStream|terminate called|\bat line \d+", text):
        return "a backtrace or an uncaught exception in stderr"
    return None


def run_case(build, case, work):
    if case.setup:
        case.setup(work)
    try:
        r = run_tool(build, case.tool, case.args, work, case.limit_file_size, case.timeout,
                     case.xfsz_default)
    except subprocess.TimeoutExpired:
        return "hangs (no exit within %d s)" % case.timeout
    lines = [l for l in r.stderr.decode("utf-8", "replace").splitlines() if l.strip()]
    last = lines[-1] if lines else ""
    problems = []
    if r.returncode != case.rc:
        problems.append("exit %d, expected %d" % (r.returncode, case.rc))
    bad = one_line_problem(r.stderr)
    if bad:
        problems.append(bad)
    if not re.search(case.message, last):
        problems.append("last stderr line %r does not match %r" % (last[:300], case.message))
    if case.rc != 0:
        errors = [l for l in lines if l.startswith(case.tool + ":") and re.search(
            r"(?i)error|cannot|not |invalid|must|too |unknown|missing|expected|truncated|corrupt",
            l)]
        if len(errors) > 1:
            problems.append("%d error lines" % len(errors))
    if case.max_rss_mb is not None and r.max_rss_kb > case.max_rss_mb * 1024:
        problems.append("peak resident memory %d MB, more than %d MB" %
                        (r.max_rss_kb // 1024, case.max_rss_mb))
    if case.max_cpu_s is not None and r.cpu_s > case.max_cpu_s:
        problems.append("%.1f s of CPU, more than %.1f s" % (r.cpu_s, case.max_cpu_s))
    if case.check and not problems:
        why = case.check(work, r)
        if why:
            problems.append(why)
    return "; ".join(problems) or None


def no_file(*names):
    def check(work, _r):
        for n in names:
            if os.path.exists(os.path.join(work, n)):
                return "%s was written" % n
        return None
    return check


def no_temp(work, _r):
    left = [n for n in os.listdir(work) if ".tmp" in n]
    return "temp files left: %s" % left if left else None


def all_of(*checks):
    def check(work, r):
        for c in checks:
            why = c(work, r)
            if why:
                return why
        return None
    return check


# ---- the cases ---------------------------------------------------------------------------------

def cases(shared):
    rawlog, truth, tour_fp = shared["rawlog"], shared["truth"], shared["fp"]
    intel_log, intel_rawlog = shared.get("intel_log"), shared.get("intel_rawlog")
    tour_desc = shared["desc"]
    M = ["-r", DEMO_REFS, "-q", DEMO_QUERIES]  # fp-match on the demo fingerprints
    out = []

    def add(*a, **k):
        out.append(Case(*a, **k))

    def config(text):
        return lambda w: write(os.path.join(w, "c.ini"), text, "w")

    # Command lines.
    add("help_does_nothing", "topo-slam", ["-i", rawlog, "-d", "D", "--help"], 0, r"",
        check=no_file("D"))
    add("help_alone", "topo-slam", ["--help"], 0, r"")

    # --help teaches: the required options first and marked, a default shown, the example of the
    # tool's page last (docs/tools.md "Help").
    def help_teaches(tool, required, default=None):
        def check(_w, r):
            text = r.stdout.decode()
            # A tool without a required option (fp-eval) has no Required: heading.
            if ("\nRequired:\n" in text) != bool(required) or "\nOptions:\n" not in text:
                return "Required: heading %s, or no Options: section" % (
                    "missing" if required else "without a required option")
            head, rest = text.split("\nOptions:\n", 1)
            for option in required:
                if not re.search(r"--%s\b.*\n\s+\(required" % option, head):
                    return "--%s not among the required options, marked" % option
            if default and default not in rest:
                return "%r not shown" % default
            if not re.search(r"\nExample .*:\n\n   %s -" % tool, text):
                return "no example line"
            return None
        return check
    for tool, required, default in [
            ("topo-slam", ["input", "out-dir"], "(default: 2)"),
            ("fp-simulate", ["output"], "(default: places)"),
            ("fp-extract", ["output", "input", "images"], None),
            ("fp-match", ["references", "queries"], "(default: 5)"),
            ("fp-eval", [], "(default: all)"),
            ("fp-calibrate", ["output", "input", "images"], "(default: 0.25)")]:
        add("help_teaches_" + tool.replace("-", "_"), tool, ["--help"], 0, r"",
            check=help_teaches(tool, required, default))

    # A file of another kind given to a tool's main input: one line naming what it is and what
    # the option wants, before any reader parses it (docs/tools.md "Input files").
    plain_rawlog = lambda w: write(os.path.join(w, "plain.rawlog"),
                                   b"\x8dCSensoryFrame\x02\x01\x00\x00\x00" + noise(64))
    add("kind_slam_input_fp", "topo-slam", ["-i", tour_fp, "-d", "D"], 1,
        r"^topo-slam: .*\.fp: a fingerprint file; --input wants a rawlog "
        r"\(fp-extract -i X\.rawlog -o .*\.fp made it\)$", check=no_file("D"))
    add("kind_slam_map_in_fp", "topo-slam", ["-i", rawlog, "--map-in", tour_fp, "-d", "D"], 1,
        r"^topo-slam: .*\.fp: a fingerprint file; --map-in wants a map file", check=no_file("D"))
    add("kind_extract_input_desc", "fp-extract", ["-i", tour_desc, "-o", "x.fp"], 1,
        r"^fp-extract: .*\.desc: a descriptor file; --input wants a rawlog",
        check=no_file("x.fp"))
    add("kind_extract_images_png", "fp-extract", ["--images", PLAN, "-o", "x.fp"], 1,
        r"^fp-extract: .*small_office\.png: a PNG image; --images wants a CSV photo list",
        check=no_file("x.fp"))
    add("kind_match_references_gzip_rawlog", "fp-match", ["-r", rawlog, "-q", DEMO_QUERIES], 1,
        r"^fp-match: .*\.rawlog: a gzip file \(a rawlog or a CARMEN log\); --references wants "
        r"a fingerprint file")
    add("kind_match_queries_plain_rawlog", "fp-match", ["-r", DEMO_REFS, "-q", "plain.rawlog"], 1,
        r"^fp-match: plain\.rawlog: an MRPT rawlog; --queries wants a fingerprint file "
        r"\(fp-extract -i plain\.rawlog -o X\.fp makes its fingerprints\)$", setup=plain_rawlog)
    add("kind_eval_input_desc", "fp-eval", ["-i", tour_desc], 1,
        r"^fp-eval: .*\.desc: a descriptor file; --input wants a fingerprint file")
    add("kind_calibrate_input_truth", "fp-calibrate", ["-i", truth, "-o", "x.ini"], 1,
        r"^fp-calibrate: .*\.truth: a ground truth file; --input wants a rawlog or a fingerprint "
        r"file", check=no_file("x.ini"))
    add("kind_simulate_floorplan_fp", "fp-simulate", ["-f", tour_fp, "-o", "x.rawlog"], 1,
        r"^fp-simulate: .*\.fp: a fingerprint file; --floorplan wants an image",
        check=no_file("x.rawlog"))
    add("kind_simulate_carmen_ini", "fp-simulate", ["--carmen", "c.ini", "-o", "x.rawlog"], 1,
        r"^fp-simulate: c\.ini: an INI file; --carmen wants a CARMEN log",
        setup=config("[simulated_laser]\nrays = 180\n"), check=no_file("x.rawlog"))
    add("version", "fp-match", ["--version"], 0, r"")
    add("mistyped_option", "topo-slam", ["-i", rawlog, "-d", "D", "--map_out", "m"], 2,
        r"^topo-slam: .*map_out.*--help", check=no_file("D"))
    add("option_of_another_tool", "fp-extract", ["-i", rawlog, "-k", "3", "-o", "x.fp"], 2,
        r"^fp-extract: .*--help", check=no_file("x.fp"))
    # Letters that changed meaning (docs/tools.md "Option letters"): exit 2 with the new spelling,
    # before anything is read or written; renamed long options keep working.
    add("retired_out_dir_letter", "topo-slam", ["-i", rawlog, "-o", "D"], 2,
        r"^topo-slam: -o: no longer an option of topo-slam .*-d, --out-dir", check=no_file("D"))
    add("retired_quiet_letter", "topo-slam", ["-i", rawlog, "-d", "D", "-q"], 2,
        r"^topo-slam: -q: .*--quiet", check=no_file("D"))
    add("retired_truth_output_letter", "fp-simulate",
        ["-f", PLAN, "-o", "x.rawlog", "-t", "x.truth"], 2, r"^fp-simulate: -t: .*--truth-out",
        check=no_file("x.rawlog", "x.truth"))
    add("retired_mode_letter", "fp-simulate", ["-f", PLAN, "-m", "path", "-o", "x.rawlog"], 2,
        r"^fp-simulate: -m: .*-w, --mode", check=no_file("x.rawlog"))
    add("retired_descriptors_letter", "fp-eval", ["-i", DEMO_REFS, "-d", "x.desc"], 2,
        r"^fp-eval: -d: .*--descriptors")
    add("heading_window_out_of_range", "fp-eval", ["-i", DEMO_REFS, "--heading-window", "200"], 2,
        r"^fp-eval: --heading-window 200: must be between 0 and 180 degrees")
    add("colour_weight_out_of_range", "fp-eval", ["-i", DEMO_REFS, "--colour-weight", "1.5"], 2,
        r"^fp-eval: --colour-weight 1\.5: must be between 0 and 1")
    add("heading_window_without_poses", "fp-eval",
        ["-i", "nopose.fp", "--heading-window", "15"], 1,
        r"^fp-eval: nopose\.fp: fingerprint '.*' has no pose",
        setup=lambda w: write(os.path.join(w, "nopose.fp"),
                              "symbols=cvn u=0.9,0.9,0.9 bearing=0,2,4 value=1,1,1 label=a\n"
                              "symbols=cvn u=0.9,0.9,0.9 bearing=0,2,4 value=1,1,1 label=a\n", "w"))
    add("calibrate_heading_window_out_of_range", "fp-calibrate",
        ["-i", rawlog, "-t", truth, "-o", "c.ini", "--heading-window", "-5"], 2,
        r"^fp-calibrate: --heading-window -5: must be between 0 and 180 degrees",
        check=no_file("c.ini"))
    add("colour_weight_in_config_out_of_range", "fp-eval", ["-i", DEMO_REFS, "-c", "c.ini"], 1,
        r"^fp-eval: c\.ini: \[matching\] colour_weight=1\.5: ",
        setup=config("[matching]\ncolour_weight = 1.5\n"))
    add("calibrate_images_without_a_repeated_place", "fp-calibrate",
        ["--images", "one.csv", "-o", "c.ini"], 1,
        r"^fp-calibrate: one\.csv: no place \(label\) has two entries",
        setup=lambda w: write(os.path.join(w, "one.csv"), "a.jpg,kitchen\nb.jpg,hall\n", "w"),
        check=no_file("c.ini"))
    add("calibrate_images_with_a_drive_option", "fp-calibrate",
        ["--images", "one.csv", "-o", "c.ini", "--hold-out", "0.5"], 1,
        r"^fp-calibrate: --hold-out: only for a drive's fits", check=no_file("c.ini"))
    add("match_descriptors_missing", "fp-match", M + ["--descriptors", "none.desc"], 1,
        r"^fp-match: none\.desc: ")
    add("match_fused_without_descriptors", "fp-match",
        M + ["-m", "global_alignment_uncertainty_colour"], 1,
        r"^fp-match: --matchers global_alignment_uncertainty_colour: needs the colour histograms")
    add("old_matcher_name_works", "fp-match", M + ["--matcher", "min_energy"], 0, r"")
    add("integer_overflow_argument", "fp-match", M + ["-k", "99999999999"], 2, r"^fp-match: .*-k")
    add("negative_top", "fp-match", M + ["-k", "-3"], 2, r"^fp-match: .*-k")

    # Configs.
    add("config_not_a_number", "fp-match", M + ["-c", "c.ini"], 1,
        r"c\.ini: \[uncertainty\] edge_min=abc: not a number",
        setup=config("[uncertainty]\nedge_min = abc\n"))
    add("config_number_with_unit", "fp-match", M + ["-c", "c.ini"], 1,
        r"c\.ini: \[matching\] probability_temperature=2kelvin: not a number",
        setup=config("[matching]\nprobability_temperature = 2kelvin\n"))
    add("config_not_a_bool", "topo-slam", ["-i", rawlog, "-d", "D", "-c", "c.ini"], 1,
        r"c\.ini: \[events\] on_type_change=maybe: not a boolean",
        setup=config("[events]\non_type_change = maybe\n"), check=no_file("D"))
    add("config_key_outside_section", "fp-match", M + ["-c", "c.ini"], 1,
        r"c\.ini:\d+: .*before the first \[section\]",
        setup=config("probability_temperature = 2\n[matching]\n"))
    add("config_random_bytes", "fp-match", M + ["-c", "c.ini"], 1, r"c\.ini: not an INI file \(binary content",
        setup=lambda w: write(os.path.join(w, "c.ini"), noise(16384)))
    # A file of another known kind is named for what it is (docs/tools.md "Input files").
    add("config_is_png", "fp-match", M + ["-c", PLAN], 1,
        r"small_office\.png: a PNG image; --config wants an INI config")
    add("config_is_fp", "fp-match", M + ["-c", DEMO_REFS], 1,
        r"references\.fp: a fingerprint file; --config wants an INI config")
    add("config_is_directory", "fp-match", M + ["-c", "."], 1, r"\.: .*(directory|not a regular)")
    add("config_is_fifo", "fp-match", M + ["-c", "pipe"], 1, r"pipe: .*not a regular file", timeout=20,
        setup=lambda w: os.mkfifo(os.path.join(w, "pipe")))
    add("config_integer_wraps", "fp-simulate",
        ["-f", PLAN, "-w", "path", "-o", "x.rawlog", "-c", "c.ini"], 1,
        r"c\.ini: \[simulated_laser\] rays=4294967297: out of the integer range",
        setup=config("[simulated_laser]\nrays = 4294967297\n"), check=no_file("x.rawlog"))

    # Fingerprint files.
    add("fp_not_a_number", "fp-match", ["-r", "r.fp", "-q", DEMO_QUERIES], 1,
        r"r\.fp:1: 'u': '0\.9x' is not a number",
        setup=lambda w: write(os.path.join(w, "r.fp"), "symbols=c u=0.9x bearing=0.1\n", "w"))
    add("fp_binary", "fp-match", ["-r", "r.fp", "-q", DEMO_QUERIES], 1, r"r\.fp:\d+: ",
        setup=lambda w: write(os.path.join(w, "r.fp"), noise(4096)))
    add("fp_too_long", "fp-match", ["-r", "r.fp", "-q", DEMO_QUERIES], 1,
        r"r\.fp:1: .*features.*at most",
        setup=lambda w: write(os.path.join(w, "r.fp"), fingerprint_line(400000), "w"))
    add("fp_directory", "fp-match", ["-r", ".", "-q", DEMO_QUERIES], 1, r"\.: .*")
    add("fp_fifo", "fp-match", ["-r", "pipe", "-q", DEMO_QUERIES], 1, r"pipe: .*not a regular file", timeout=20,
        setup=lambda w: os.mkfifo(os.path.join(w, "pipe")))

    # Maps.
    def map_case(name, text, message):
        add(name, "topo-slam", ["-i", rawlog, "-d", "D", "--map-in", "m.map"], 1, message,
            setup=lambda w: write(os.path.join(w, "m.map"), text, "w"))
    map_case("map_edge_from_wraps",
             map_text(edge_line="edge from=4294967296 to=1 odometry=1,0,0 distance=1 traversals=1"),
             r"m\.map:\d+: 'from': '4294967296' is out of range")
    map_case("map_visits_wraps",
             map_text(node_line="node id=0 type=room doors=none visits=4294967297 pose=0,0,0"),
             r"m\.map:2: 'visits': '4294967297' is out of range")
    map_case("map_rooms_not_integer",
             map_text(node_line="node id=0 type=room doors=none visits=1 pose=0,0,0 "
                                "truth=0,0,0 rooms=1e300"),
             r"m\.map:2: 'rooms': '1e300' is not an integer")
    map_case("map_truncated", map_text().rsplit("end", 1)[0], r"m\.map: truncated map file")
    map_case("map_binary", "fp-topomap 1\n" + "\x00\x01garbage\n", r"m\.map:2: ")

    # Truth files.
    add("truth_directory", "fp-extract", ["-i", rawlog, "--truth", ".", "-o", "x.fp"], 1,
        r"\.: .*(directory|not a regular)", check=no_file("x.fp"))
    add("truth_empty", "topo-slam", ["-i", rawlog, "-t", "t.truth", "-d", "D"], 1,
        r"t\.truth: truth file without any record", setup=lambda w: write(os.path.join(w, "t.truth"), b""))
    add("truth_other_run", "topo-slam", ["-i", rawlog, "-t", "t.truth", "-d", "D"], 1,
        r"t\.truth: .*",
        setup=lambda w: write(os.path.join(w, "t.truth"),
                              "".join([l for l in open(truth) if not l.startswith("#")][:40]),
                              "w"))
    add("truth_room_wraps", "fp-extract", ["-i", rawlog, "--truth", "t.truth", "-o", "x.fp"], 1,
        r"t\.truth:\d+: ",
        setup=lambda w: write(os.path.join(w, "t.truth"),
                              re.sub(r"(?m) (-?\d+) (-?\d+)$", r" 4294967296 \2", open(truth).read(), 1),
                              "w"))

    add("truth_vertical_tab_line", "fp-extract", ["-i", rawlog, "--truth", "t.truth", "-o", "x.fp"],
        0, r"ms per fingerprint",
        setup=lambda w: write(os.path.join(w, "t.truth"), "\v\n" + open(truth).read(), "w"))

    # Rawlogs (fp-simulate writes them gzip-compressed).
    def cut_gzip(w):
        data = open(rawlog, "rb").read()
        assert data[:2] == b"\x1f\x8b"
        write(os.path.join(w, "cut.rawlog"), data[:20])
    add("rawlog_gzip_cut_after_header", "topo-slam", ["-i", "cut.rawlog", "-d", "D", "--map-out",
                                                      "D/m.map"], 1,
        r"cut\.rawlog: truncated gzip file", setup=cut_gzip, check=no_file("D/m.map"))

    def corrupt_gzip(w):
        data = bytearray(open(rawlog, "rb").read())
        mid = len(data) // 2
        data[mid:mid + 64] = noise(64)
        write(os.path.join(w, "bad.rawlog"), bytes(data))
    # Corrupt bytes decode to lengths that MRPT allocates before it reads (a 756 MiB string
    # here): refused above kMaxRawlogAllocation (256 MiB), the peak stays near a valid run's
    # ~105 MB (it was 871 MB before the cap).
    add("rawlog_gzip_corrupt_middle", "fp-extract", ["-i", "bad.rawlog", "-o", "x.fp"], 1,
        r"bad\.rawlog: .*corrupt", setup=corrupt_gzip, check=no_file("x.fp"), max_rss_mb=512)
    add("rawlog_gzip_corrupt_middle_topo_slam", "topo-slam", ["-i", "bad.rawlog", "-d", "D"], 1,
        r"bad\.rawlog: .*corrupt", setup=corrupt_gzip, max_rss_mb=512)

    def huge_label(w):
        # A valid gzip stream (its CRC right) whose second LASER_FRONT label claims 1.5 GiB:
        # only the allocation cap stops MRPT from zero-filling that much before the short read.
        data = gzip.decompress(open(rawlog, "rb").read())
        label = struct.pack("<I", 11) + b"LASER_FRONT"
        at = data.find(label, data.find(label) + 1)
        assert at > 0
        data = data[:at] + struct.pack("<I", 0x60000000) + data[at + 4:]
        write(os.path.join(w, "label.rawlog"), gzip.compress(data, compresslevel=1))
    add("rawlog_length_field_huge", "fp-extract", ["-i", "label.rawlog", "-o", "x.fp"], 1,
        r"label\.rawlog: rawlog entry \d+: corrupt data \(an object asks for 1536 MiB in one "
        r"allocation, more than the cap of 256 MiB\)", setup=huge_label, check=no_file("x.fp"),
        max_rss_mb=512)

    def cut_middle(w):
        data = open(rawlog, "rb").read()
        write(os.path.join(w, "cut.rawlog"), data[:len(data) // 2])
    add("rawlog_gzip_cut_middle", "fp-extract", ["-i", "cut.rawlog", "-o", "x.fp"], 1,
        r"cut\.rawlog: truncated gzip file", setup=cut_middle, check=no_file("x.fp"))
    add("rawlog_is_png", "topo-slam", ["-i", PLAN, "-d", "D"], 1, r"small_office\.png: ")
    add("rawlog_is_fp", "fp-extract", ["-i", DEMO_REFS, "-o", "x.fp"], 1, r"references\.fp: ")
    add("rawlog_is_directory", "topo-slam", ["-i", ".", "-d", "D"], 1, r"\.: ")
    add("rawlog_is_fifo", "fp-extract", ["-i", "pipe", "-o", "x.fp"], 1,
        r"pipe: .*not a regular file", setup=lambda w: os.mkfifo(os.path.join(w, "pipe")))
    add("rawlog_empty", "topo-slam", ["-i", "e.rawlog", "-d", "D"], 1, r"e\.rawlog: ",
        setup=lambda w: write(os.path.join(w, "e.rawlog"), b""))

    # Image lists and images.
    def images(w, data):
        write(os.path.join(w, "p.jpg"), data)
        write(os.path.join(w, "list.csv"), "p.jpg,office\n", "w")
    add("images_directory", "fp-extract", ["--images", ".", "-o", "x.fp"], 1,
        r"\.: .*(directory|not a regular)")
    add("image_valid_jpeg", "fp-extract", ["--images", "list.csv", "-o", "x.fp"], 0, r"",
        setup=lambda w: images(w, jpeg(256, 128)))
    add("image_truncated_jpeg", "fp-extract", ["--images", "list.csv", "-o", "x.fp"], 1,
        r"p\.jpg: .*(truncated|corrupt)", setup=lambda w: images(w, jpeg(256, 128)[:-12]),
        check=no_file("x.fp"))
    add("image_corrupt_jpeg", "fp-extract", ["--images", "list.csv", "-o", "x.fp"], 1,
        r"p\.jpg: .*(truncated|corrupt)",
        setup=lambda w: images(w, jpeg(256, 128).replace(b"\x00\x00\x00\x00\xff\xd9",
                                                        b"\xff\x00\xf0\x0f\xff\xd9")),
        check=no_file("x.fp"))
    add("image_list_bad_number", "fp-extract", ["--images", "list.csv", "-o", "x.fp"], 1,
        r"list\.csv:1: x '1\.5m' is not a number",
        setup=lambda w: write(os.path.join(w, "list.csv"), "p.jpg,office,1.5m,0,0\n", "w"))
    add("image_too_large", "fp-extract", ["--images", "list.csv", "-o", "x.fp"], 1,
        r"p\.jpg: .*too large",
        setup=lambda w: images(w, jpeg(32000, 16000)))

    # CARMEN logs.
    add("carmen_count_not_integer", "fp-simulate", ["--carmen", "c.log", "-o", "x.rawlog"], 1,
        r"c\.log:1: FLASER: number of readings '1e300' is not a valid count",
        setup=lambda w: write(os.path.join(w, "c.log"), "FLASER 1e300 1 2 3\n", "w"),
        check=no_file("x.rawlog"))
    add("carmen_truncated_gzip", "fp-simulate", ["--carmen", "c.log.gz", "-o", "x.rawlog"], 1,
        r"c\.log\.gz: corrupt or truncated",
        setup=lambda w: write(os.path.join(w, "c.log.gz"),
                              gzip.compress(b"FLASER 2 1 1 0 0 0 0 0 0 1 host 1\n" * 200)[:-30]))

    # Limits.
    S = ["-f", PLAN, "--rooms-image", ROOMS, "-o", "x.rawlog"]
    add("empty_space_step_tiny", "fp-match", M + ["-c", "c.ini"], 1,
        r"\[fingerprint\] empty_space_step_deg=1e-06: must be",
        setup=config("[fingerprint]\nempty_space_step_deg = 1e-6\n"))
    add("rays_huge", "fp-simulate", S + ["-w", "path", "-c", "c.ini"], 1,
        r"\[simulated_laser\] rays=2000000000: must be",
        setup=config("[simulated_laser]\nrays = 2000000000\n"), check=no_file("x.rawlog"))
    add("places_huge", "fp-simulate", S + ["-w", "places", "--places", "2000000000"], 2,
        r"--places.*at most", check=no_file("x.rawlog"))
    add("people_huge", "fp-simulate", S + ["-w", "path", "--people", "100000000"], 2,
        r"--people.*at most", check=no_file("x.rawlog"))
    add("panorama_huge", "fp-simulate", S + ["-w", "path", "--panorama", "100000x100000"], 1,
        r"\[simulated_camera\] width=100000: must be in", check=no_file("x.rawlog"))
    add("plan_huge", "fp-simulate", ["-f", "big.png", "-o", "x.rawlog", "-w", "path"], 1,
        r"big\.png: .*too large", setup=lambda w: big_png(os.path.join(w, "big.png"), 12000, 12000),
        check=no_file("x.rawlog"))

    # Outputs. Devices are private nodes in the case's folder (as root), never /dev's: a tool
    # that renames over its output would replace them.
    def device(name, minor):
        def setup(w):
            os.mknod(os.path.join(w, name), stat.S_IFCHR | 0o666, os.makedev(1, minor))
        return setup

    def still_device(name):
        def check(w, _r):
            if not stat.S_ISCHR(os.lstat(os.path.join(w, name)).st_mode):
                return "%s was replaced by a regular file" % name
            return None
        return check
    if os.geteuid() == 0:
        add("json_to_null_device", "fp-match", M + ["--json", "null"], 0, r"",
            setup=device("null", 3), check=all_of(still_device("null"), no_temp))
        add("output_full_device", "fp-match", M + ["--json", "full"], 1,
            r"full: write failed \(No space left on device\)", setup=device("full", 7),
            check=still_device("full"))
        add("rawlog_to_full_device", "fp-simulate", S + ["-w", "path"], 1,
            r"x\.rawlog: write failed", setup=device("x.rawlog", 7),
            check=still_device("x.rawlog"))

    def stdout_check(w, r):
        if not os.path.islink(os.path.join(w, "out")):
            return "the symlink to stdout was replaced"
        if b'"rankings"' not in r.stdout:
            return "the JSON did not reach stdout"
        return None
    add("json_to_stdout", "fp-match", M + ["--json", "out"], 0, r"",
        setup=lambda w: os.symlink("/proc/self/fd/1", os.path.join(w, "out")), check=stdout_check)

    def symlink_setup(w):
        write(os.path.join(w, "real.json"), "old", "w")
        os.symlink("real.json", os.path.join(w, "link.json"))

    def symlink_check(w, _r):
        if not os.path.islink(os.path.join(w, "link.json")):
            return "the symlink was replaced by a file"
        if open(os.path.join(w, "real.json")).read().strip() == "old":
            return "the symlink's target was not written"
        return None
    add("json_through_symlink", "fp-match", M + ["--json", "link.json"], 0, r"",
        setup=symlink_setup, check=symlink_check)
    add("output_fifo", "fp-extract", ["-i", rawlog, "-o", "pipe"], 1, r"pipe: ",
        setup=lambda w: os.mkfifo(os.path.join(w, "pipe")))
    add("map_out_unwritable_first", "topo-slam", ["-i", rawlog, "-d", "D", "--map-out",
                                                  "nodir/m.map"], 1,
        r"nodir/m\.map: .*", check=no_file("D/trace.csv"))
    add("fp_out_unwritable_first", "fp-extract", ["-i", rawlog, "-o", "nodir/x.fp"], 1,
        r"nodir/x\.fp: .*", check=lambda w, r: None if len(r.stderr.splitlines()) <= 1 else
        "worked before failing: %r" % r.stderr[:200])
    add("eval_json_unwritable_first", "fp-eval", ["-i", DEMO_REFS, "--json", "nodir/e.json"], 1,
        r"nodir/e\.json: cannot write", check=lambda w, r: None if len(r.stderr.splitlines()) <= 1
        else "worked before failing: %r" % r.stderr[:200])
    add("calibrate_out_unwritable_first", "fp-calibrate",
        ["-i", rawlog, "-t", truth, "-o", "nodir/c.ini"], 1, r"nodir/c\.ini: cannot write",
        check=lambda w, r: None if len(r.stderr.splitlines()) <= 1
        else "worked before failing: %r" % r.stderr[:200])
    add("simulate_truth_unwritable", "fp-simulate", S + ["-w", "path", "--truth-out", "nodir/x.truth"], 1,
        r"nodir/x\.truth: ", check=no_file("x.rawlog"))
    add("stale_temp_removed", "fp-match", M + ["--json", "out.json"], 0, r"",
        setup=lambda w: write(os.path.join(w, "out.json.tmp.999999"), "stale", "w"),
        check=no_temp)
    add("simulate_write_error", "fp-simulate", S + ["-w", "path", "--truth-out", "x.truth"], 1,
        r"x\.rawlog: .*(write|File too large)", limit_file_size=100000,
        check=all_of(no_file("x.rawlog", "x.truth"), no_temp))
    add("extract_write_error", "fp-extract", ["-i", rawlog, "-o", "x.fp"], 1,
        r"x\.fp: .*(write|File too large)", limit_file_size=2000,
        check=all_of(no_file("x.fp"), no_temp))
    # The truth written under fp-simulate's former option name (now --truth-out).
    add("progress_not_in_logs", "fp-simulate", S + ["-w", "path", "--truth", "x.truth"], 0,
        r"wrote \d+ sensory frames",
        check=lambda w, _r: None if os.path.exists(os.path.join(w, "x.truth")) and
        os.path.getsize(os.path.join(w, "x.truth")) > 0 else "--truth (the old name of --truth-out) wrote no truth")

    # A file-size limit with SIGXFSZ at its default, as in a shell: a failed write (exit 1, one
    # line), never a death by the signal with temp files left.
    add("file_size_limit_signal_topo_slam", "topo-slam", ["-i", rawlog, "-d", "D", "--quiet"], 1,
        r"^topo-slam: D/\S+: write failed \(File too large\)", limit_file_size=5000,
        xfsz_default=True, check=lambda w, r: no_temp(os.path.join(w, "D"), r))
    add("file_size_limit_signal_calibrate", "fp-calibrate",
        ["-i", rawlog, "-t", truth, "-o", "c.ini", "--json", "c.json", "--fit", "likelihood"], 1,
        r"^fp-calibrate: c\.(ini|json): write failed \(File too large\)", limit_file_size=5000,
        xfsz_default=True, check=all_of(no_temp, no_file("c.ini", "c.json")))
    # fp-extract's fingerprints, descriptors and SIFT file are committed together: the SIFT file
    # past the limit (OpenCV's writer left its errors unchecked) commits none of them.
    def photo_list(w):
        photos = sorted(n for n in os.listdir(PANORAMAS) if n.endswith(".jpg"))[:4]
        write(os.path.join(w, "L.csv"),
              "".join("%s,p%d\n" % (os.path.join(PANORAMAS, n), i) for i, n in enumerate(photos)),
              "w")
    if os.path.isdir(PANORAMAS):
        add("extract_outputs_committed_together", "fp-extract",
            ["--images", "L.csv", "-o", "o.fp", "--descriptors", "o.desc"], 1,
            r"^fp-extract: o\.desc\.sift\.yml\.gz: write failed \(File too large\)",
            limit_file_size=200000, setup=photo_list,
            check=all_of(no_temp, no_file("o.fp", "o.desc", "o.desc.sift.yml.gz")))
    # Laser ranges that cannot be true (1e25, NaN) in a scan whose maxRange is 1e30: made
    # invalid as read and counted in the report; MRPT's ICP crashed on them (SIGSEGV in
    # CPointsMap::determineMatching2D) in topo-slam's scan verification and fp-calibrate's scan
    # odometry. The bytes patched are the 10th scan's rays 89 and 100 and its maxRange.
    def patched_ranges(w):
        data = bytearray(gzip.decompress(open(intel_rawlog, "rb").read()))
        at = data.find(struct.pack("<3f", 3.18, 3.31, 3.46))
        max_range = data.rfind(struct.pack("<f", 40.0), at - 200, at)
        assert at > 0 and max_range > 0
        data[max_range:max_range + 4] = struct.pack("<f", 1e30)
        data[at + 4 * 89:at + 4 * 90] = struct.pack("<f", 1e25)
        data[at + 4 * 100:at + 4 * 101] = struct.pack("<f", float("nan"))
        write(os.path.join(w, "huge.rawlog"), gzip.compress(bytes(data), compresslevel=1))

    def ranges_dropped(n):
        def check(w, _r):
            import json
            got = json.load(open(os.path.join(w, "D", "report.json"))).get("ranges_dropped")
            return None if got == n else "report.json ranges_dropped is %r, not %d" % (got, n)
        return check
    if intel_rawlog:
        add("rawlog_range_huge_topo_slam", "topo-slam", ["-i", "huge.rawlog", "-d", "D", "--quiet"],
            0, r"", setup=patched_ranges, check=ranges_dropped(2))
        add("rawlog_range_huge_calibrate", "fp-calibrate", ["-i", "huge.rawlog", "-o", "c.ini",
                                                            "--fit", "likelihood"], 0, r"",
            setup=patched_ranges)
        # fp-simulate wrote such ranges into the rawlog from a CARMEN log: its max_range is capped.
        add("carmen_max_range_absurd", "fp-simulate", ["--carmen", intel_log, "-o", "x.rawlog",
                                                       "-c", "c.ini"], 1,
            r"c\.ini: \[carmen\] max_range=1e\+30: must be in \(0, 1000\]",
            setup=config("[carmen]\nmax_range = 1e30\n"), check=no_file("x.rawlog"))
    # Rawlogs without a 2D laser scan or a camera image: fp-extract refuses them as topo-slam
    # does (it wrote "0 fingerprints" with exit 0).
    mrpt_datasets = "/usr/share/mrpt/datasets"
    for name in ("tests_rgbd.rawlog", "test_velodyne_VLP16.rawlog", "RO-SLAM_demo.rawlog"):
        path = os.path.join(mrpt_datasets, name)
        if os.path.isfile(path):
            add("no_sensor_extract_" + name.split(".")[0], "fp-extract", ["-i", path, "-o", "x.fp"],
                1, re.escape(path) + r": none of its \d+ frames has a 2D laser scan",
                check=no_file("x.fp"))
    add("no_sensor_extract_empty_gzip", "fp-extract", ["-i", "e.rawlog", "-o", "x.fp"], 1,
        r"^fp-extract: e\.rawlog: none of its 0 frames",
        setup=lambda w: write(os.path.join(w, "e.rawlog"), gzip.compress(b"")),
        check=no_file("x.fp"))
    add("no_sensor_calibrate_empty_gzip", "fp-calibrate", ["-i", "e.rawlog", "-o", "c.ini"], 1,
        r"^fp-calibrate: e\.rawlog: none of its 0 frames",
        setup=lambda w: write(os.path.join(w, "e.rawlog"), gzip.compress(b"")),
        check=no_file("c.ini"))
    # Numbers printed without fixed buffers: a FLASER pose of 1e300 (scan 20's x) gave a truth
    # line of 300 digits cut at 160 bytes, merged with the next (7 fields).
    def far_pose(w):
        lines, n = [], 0
        for line in open(intel_log):
            f = line.split()
            if f[0] == "FLASER":
                n += 1
                if n == 20:
                    f[2 + int(f[1])] = "1e300"
            lines.append(" ".join(f) + "\n")
        write(os.path.join(w, "far.log"), "".join(lines), "w")

    def truth_lines(frames):
        def check(w, _r):
            rows = [l.split() for l in open(os.path.join(w, "t.truth")) if not l.startswith("#")]
            if len(rows) != frames or any(len(r) != 6 for r in rows):
                return "truth has %d lines (%s fields), not %d of 6" % (
                    len(rows), sorted(set(len(r) for r in rows)), frames)
            return None
        return check
    # The first scan stamped -5 or 1e300: a rawlog's clock cannot hold them (they wrapped to
    # 1844674407365.955 or became 0).
    def stamped(t):
        def setup(w):
            lines, n = [], 0
            for line in open(intel_log):
                f = line.split()
                if f[0] == "FLASER":
                    n += 1
                    if n == 1:
                        f[2 + int(f[1]) + 6] = t
                lines.append(" ".join(f) + "\n")
            write(os.path.join(w, "t.log"), "".join(lines), "w")
        return setup
    # A laser 1e300 m off the robot put every point there: MRPT's ICP crashed (SIGSEGV).
    def far_laser(w):
        text = open(intel_log).read()
        write(os.path.join(w, "off.log"), re.sub(r"(?m)^PARAM robot_frontlaser_offset \S+",
                                                 "PARAM robot_frontlaser_offset 1e300", text), "w")
    if intel_log:
        add("carmen_pose_huge_truth_lines", "fp-simulate",
            ["--carmen", "far.log", "-o", "x.rawlog", "--truth-out", "t.truth"], 0, r"",
            setup=far_pose, check=truth_lines(148))
        def sane_stamps(w, _r):
            stamps = [float(l.split()[0]) for l in open(os.path.join(w, "t.truth"))
                      if not l.startswith("#")]
            if any(t > 1e10 or t < 0 for t in stamps):
                return "truth stamps out of the clock's range: %r" % [
                    t for t in stamps if t > 1e10 or t < 0][:3]
            if any(b <= a for a, b in zip(stamps, stamps[1:])):
                return "truth stamps not increasing"
            return None
        # A scan stamped before 0 is placed 0.1 s after the previous one (the clock wrapped it).
        add("carmen_timestamp_negative", "fp-simulate",
            ["--carmen", "t.log", "-o", "x.rawlog", "--truth-out", "t.truth"], 0,
            r"wrote 148 sensory frames",
            setup=stamped("-5"), check=sane_stamps)
        add("carmen_timestamp_huge", "fp-simulate",
            ["--carmen", "t.log", "-o", "x.rawlog", "--truth-out", "t.truth"], 1,
            r"^fp-simulate: t\.log:\d+: FLASER: timestamp '1e300' is not in \[-1e10, 1e10\] s",
            setup=stamped("1e300"), check=no_file("x.rawlog", "t.truth"))
        add("carmen_laser_offset_huge", "fp-simulate", ["--carmen", "off.log", "-o", "x.rawlog"],
            1, r"^fp-simulate: off\.log:1: PARAM robot_frontlaser_offset '1e300': the laser is "
            r"not on the robot", setup=far_laser, check=no_file("x.rawlog"))

        def patched_offset(w):
            data = bytearray(gzip.decompress(open(intel_rawlog, "rb").read()))
            # The first scan's sensorPose: the class name, a version byte, then x as a double.
            name = b"mrpt::poses::CPose3D"
            at = data.find(name)
            assert at > 0
            x = at + len(name) + 1
            data[x:x + 8] = struct.pack("<d", 1e300)
            write(os.path.join(w, "off.rawlog"), gzip.compress(bytes(data), compresslevel=1))
        add("rawlog_sensor_offset_huge", "topo-slam", ["-i", "off.rawlog", "-d", "D"], 1,
            r"^topo-slam: off\.rawlog: rawlog entry \d+: 2D scan 'LASER_FRONT' has its sensor "
            r"at \(1e\+300, 0, 0\)", setup=patched_offset)

    # A subnormal temperature made the belief NaN in 49 of 50 trace lines (and the report said
    # 100 % recognised); a low one made every probability fp-match prints 0.
    add("temperature_subnormal", "topo-slam", ["-i", rawlog, "-d", "D", "-c", "c.ini"], 1,
        r"c\.ini: \[matching\] probability_temperature=5e-324: must be 0 or a normal number",
        setup=config("[matching]\nprobability_temperature = 4.9e-324\n"), check=no_file("D"))
    add("temperature_too_low", "fp-match", M + ["-c", "c.ini"], 1,
        r"c\.ini: \[matching\] probability_temperature=1e-05: must be in \[0\.001, 1000\]",
        setup=config("[matching]\nprobability_temperature = 1e-5\n"))

    def some_probability(w, r):
        # A ranking row: rank, label, id, FILE:LINE, cost, p, heading.
        rows = [line.split()[-2] for line in r.stdout.splitlines()
                if re.match(rb"\s+\d+\s+\S+\s+\S+\s+\S+:\d+\s", line)]
        return None if rows and any(float(p) > 0 for p in rows) else "every probability is 0"
    add("temperature_low_probabilities", "fp-match", M + ["-c", "c.ini"], 0, r"",
        setup=config("[matching]\nprobability_temperature = 0.001\n"), check=some_probability)

    # A truth of ours with a line to spare, or of a rawlog cut at its start: refused (frames
    # were checked one by one, so extra lines passed).
    add("truth_extra_line", "topo-slam", ["-i", rawlog, "-t", "t.truth", "-d", "D"], 1,
        r"t\.truth: 85 lines, but .*so\.rawlog has 84 frames",
        setup=lambda w: write(os.path.join(w, "t.truth"), open(truth).read() +
                              open(truth).read().splitlines()[-1] + "\n", "w"))
    if shutil.which("rawlog-edit"):
        def cut_start(w):
            subprocess.run(["rawlog-edit", "--cut", "--from-index", "0", "--to-index", "1", "-i",
                            rawlog, "-o", os.path.join(w, "cut.rawlog"), "-w"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        add("truth_of_rawlog_cut_at_start", "fp-extract",
            ["-i", "cut.rawlog", "--truth", truth, "-o", "x.fp"], 1,
            r"so\.truth: 84 lines, but cut\.rawlog has \d+ frames", setup=cut_start,
            check=no_file("x.fp"))

    # Strictness: an integer that is a real, a NUL byte, a key or section given twice, two
    # poses at one timestamp, an edge given twice.
    add("fp_ring_real", "fp-match", ["-r", "r.fp", "-q", DEMO_QUERIES], 1,
        r"r\.fp:1: 'ring': '1\.0' is not an integer",
        setup=lambda w: write(os.path.join(w, "r.fp"),
                              "symbols=cv u=0.9,0.9 bearing=0.1,1 ring=0,1.0\n", "w"))
    add("fp_ring_exponent", "fp-match", ["-r", "r.fp", "-q", DEMO_QUERIES], 1,
        r"r\.fp:1: 'ring': '1e0' is not an integer",
        setup=lambda w: write(os.path.join(w, "r.fp"),
                              "symbols=cv u=0.9,0.9 bearing=0.1,1 ring=1e0,0\n", "w"))
    add("fp_label_nul", "fp-match", ["-r", "r.fp", "-q", DEMO_QUERIES], 1,
        r"r\.fp:1: a NUL byte in the line",
        setup=lambda w: write(os.path.join(w, "r.fp"),
                              b"label=of\x00fice symbols=c u=0.9 bearing=0.1\n"))
    add("fp_label_nul_escaped", "fp-match", ["-r", "r.fp", "-q", DEMO_QUERIES], 1,
        r"r\.fp:1: 'label' holds a NUL byte",
        setup=lambda w: write(os.path.join(w, "r.fp"),
                              "label=of%00fice symbols=c u=0.9 bearing=0.1\n", "w"))
    add("config_key_twice", "fp-match", M + ["-c", "c.ini"], 1,
        r"c\.ini:3: \[matching\] probability_temperature given again \(first on line 2\)",
        setup=config("[matching]\nprobability_temperature = 2\nprobability_temperature = 3\n"))
    add("config_section_twice", "fp-match", M + ["-c", "c.ini"], 1,
        r"c\.ini:3: section \[matching\] given again \(first on line 1\)",
        setup=config("[matching]\nprobability_temperature = 2\n[matching]\n"
                     "occlusion_cost = 1\n"))

    def trajectory(w):
        rows = [l.split() for l in open(truth) if not l.startswith("#")]
        out = ["%s %s %s %s\n" % tuple(r[:4]) for r in rows]
        t, x, y, phi = rows[10][:4]
        out.insert(11, "%s %s %f %s\n" % (t, x, float(y) + 2.0, phi))
        write(os.path.join(w, "t.txt"), "".join(out), "w")
    add("trajectory_two_poses_one_time", "topo-slam", ["-i", rawlog, "-t", "t.txt", "-d", "D"], 1,
        r"t\.txt: two different poses at timestamp", setup=trajectory)
    map_case("map_edge_twice",
             map_text(edge_line="edge from=0 to=1 odometry=1,0,0 distance=1 traversals=1\n"
                                "edge from=1 to=0 odometry=1,0,0 distance=1 traversals=1"
                      ).replace("edges=1", "edges=2"),
             r"m\.map:\d+: a second edge between nodes 1 and 0")

    # An externally stored image of 45000x22500 pixels: refused from its header under the one
    # cap of every image read (it ran 20 s at 3 GB).
    if shutil.which("rawlog-edit"):
        def huge_external(w):
            shutil.copyfile(rawlog, os.path.join(w, "in.rawlog"))
            subprocess.run(["rawlog-edit", "--externalize", "-i", os.path.join(w, "in.rawlog"),
                            "-o", os.path.join(w, "ext.rawlog"), "-w"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
            images = os.path.join(w, "ext_Images")
            first = sorted(os.listdir(images))[0]
            big_png(os.path.join(images, first), 45000, 22500)
        add("external_image_huge", "topo-slam", ["-i", "ext.rawlog", "-d", "D", "--quiet"], 1,
            r"ext\.rawlog: frame 0 image 0: .*img_CAMERA_PANO_\S+\.png: externally stored image "
            r"is too large: 45000x22500 pixels", setup=huge_external, max_rss_mb=1024)

    # A PNG with a valid header and a 10-byte IDAT: one line, the tool's, not libpng's first.
    def short_png(w, name):
        def chunk(kind, data):
            return struct.pack(">I", len(data)) + kind + data + struct.pack(
                ">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
        write(os.path.join(w, name), b"\x89PNG\r\n\x1a\n" +
              chunk(b"IHDR", struct.pack(">IIBBBBB", 64, 64, 8, 0, 0, 0, 0)) +
              chunk(b"IDAT", zlib.compress(b"\x00" * 65)[:10]) + chunk(b"IEND", b""))

    def only_line(w, r):
        lines = [l for l in r.stderr.decode("utf-8", "replace").splitlines() if l.strip()]
        return None if len(lines) == 1 else "stderr has %d lines: %r" % (len(lines), lines[:3])
    add("png_short_idat_photo", "fp-extract", ["--images", "list.csv", "-o", "x.fp"], 1,
        r"^fp-extract: list\.csv:1: p\.png: corrupt or truncated PNG",
        setup=lambda w: (short_png(w, "p.png"),
                         write(os.path.join(w, "list.csv"), "p.png,office\n", "w")),
        check=only_line)
    add("png_short_idat_plan", "fp-simulate", ["-f", "p.png", "-o", "x.rawlog", "-w", "path"], 1,
        r"^fp-simulate: p\.png: corrupt or truncated PNG", setup=lambda w: short_png(w, "p.png"),
        check=all_of(only_line, no_file("x.rawlog")))
    add("png_short_idat_underlay", "topo-slam", ["-i", rawlog, "-d", "D", "-f", "p.png"], 1,
        r"^topo-slam: p\.png: corrupt or truncated PNG", setup=lambda w: short_png(w, "p.png"),
        check=all_of(only_line, no_file("D")))

    # A long value echoed keeps the problem said after it (messages were cut at 600 bytes).
    deep = "/".join(["d" * 200] * 3) + "/x.rawlog"
    add("long_path_keeps_problem", "topo-slam", ["-i", deep, "-d", "D"], 1,
        r"^topo-slam: dd+\.\.\.d+/x\.rawlog: rawlog file not found$")
    add("long_label_keeps_problem", "topo-slam", ["-i", rawlog, "-d", "D", "-c", "c.ini"], 1,
        r"\[rawlog\] laser_labels names 'ZZ+\.\.\.Z+', but the rawlog has no 2D laser scan "
        r"labelled so",
        setup=config("[rawlog]\nlaser_labels = " + "Z" * 1000000 + "\n"))

    # Errors name their file: a descriptor of the wrong size, no pose to associate by, a NUL in
    # a CARMEN range.
    def short_colour(w):
        lines = open(tour_desc).read().splitlines(True)
        i = next(k for k, l in enumerate(lines) if l.startswith("id="))
        lines[i] = re.sub(r"colour=([^ ]*?),[^ ,]+ ", r"colour=\1 ", lines[i], count=1)
        write(os.path.join(w, "d.desc"), "".join(lines), "w")
    add("descriptor_short_colour", "fp-eval", ["-i", tour_fp, "--descriptors", "d.desc"], 1,
        r"^fp-eval: d\.desc: the colour descriptor of fingerprint '\d+' has \d+ values",
        setup=short_colour)
    add("calibrate_pose_without_poses", "fp-calibrate",
        ["-i", "n.fp", "-o", "c.ini", "--associate", "pose"], 1,
        r"^fp-calibrate: n\.fp: experience by pose: no fingerprint has a pose",
        setup=lambda w: write(os.path.join(w, "n.fp"),
                              "symbols=cv u=0.9,0.9 bearing=0.1,1 label=a\n" * 3, "w"),
        check=no_file("c.ini"))
    add("carmen_range_nul", "fp-simulate", ["--carmen", "n.log", "-o", "x.rawlog"], 1,
        r"^fp-simulate: n\.log:1: FLASER: field 3 \(range\) '\\x00\\x00' is not a number$",
        setup=lambda w: write(os.path.join(w, "n.log"),
                              b"FLASER 2 \x00\x00 1 0 0 0 0 0 0 1 host 1\n"),
        check=no_file("x.rawlog"))
    add("carmen_range_nul_inside", "fp-simulate", ["--carmen", "n.log", "-o", "x.rawlog"], 1,
        r"^fp-simulate: n\.log:1: FLASER: field 3 \(range\) '1\.5\\x00x' is not a number$",
        setup=lambda w: write(os.path.join(w, "n.log"),
                              b"FLASER 2 1.5\x00x 1 0 0 0 0 0 0 1 host 1\n"),
        check=no_file("x.rawlog"))

    # Few samples fitted: Ceres' internals warned through glog on stderr ("Logging before
    # InitGoogleLogging()"); the tool's own lines only, and none quoting Ceres' summaries.
    def no_glog(w, r):
        text = r.stderr.decode("utf-8", "replace") + r.stdout.decode("utf-8", "replace")
        bad = [l for l in r.stderr.decode("utf-8", "replace").splitlines()
               if l.strip() and not l.startswith("fp-calibrate: ")]
        bad += [l for l in text.splitlines()
                if "SOLVER_TERMINATE" in l or "Ceres Solver Report" in l or "User callback" in l]
        return "lines not the tool's own words: %r" % bad[:3] if bad else None
    add("calibrate_hold_out_most_quiet", "fp-calibrate",
        ["-i", rawlog, "-t", truth, "-o", "c.ini", "--hold-out", "0.9"], 0, r"", check=no_glog)

    # Caps for the sizes keys set: sectors of the range profile (50,000,000 ran for minutes,
    # 2,000,000,000 ended in "std::bad_alloc" naming nothing), the tour's step and length (a
    # step of 1e-6 m or a plan at 1e6 m per pixel asked for 1e8 poses), a simulated laser's reach.
    add("topology_sectors_huge", "topo-slam", ["-i", rawlog, "-d", "D", "-c", "c.ini"], 1,
        r"c\.ini: \[topology\] sectors=50000000: must be in \[8, 36000\]",
        setup=config("[topology]\nsectors = 50000000\n"), check=no_file("D"))
    add("topology_sectors_out_of_memory", "topo-slam", ["-i", rawlog, "-d", "D", "-c", "c.ini"], 1,
        r"c\.ini: \[topology\] sectors=2000000000: must be in \[8, 36000\]",
        setup=config("[topology]\nsectors = 2000000000\n"), check=no_file("D"))
    add("path_step_tiny", "fp-simulate", S + ["-w", "path", "-c", "c.ini"], 1,
        r"c\.ini: \[path\] step=1e-06: must be >= 0\.01",
        setup=config("[path]\nstep = 1e-6\n"), check=no_file("x.rawlog"))
    add("plan_resolution_huge", "fp-simulate", S + ["-w", "path", "--resolution", "1e6"], 1,
        r"\[path\] step=1: the tour of \S+ m would take \d+ frames, more than 100000",
        check=no_file("x.rawlog"), max_rss_mb=1024)
    add("simulated_laser_range_huge", "fp-simulate", S + ["-w", "path", "-c", "c.ini"], 1,
        r"c\.ini: \[simulated_laser\] max_range=1e\+30: must be in \(0, 1000\]",
        setup=config("[simulated_laser]\nmax_range = 1e30\n"), check=no_file("x.rawlog"))

    # Matching within a known heading traces alignments: two pairs of 1024 features took most of
    # a minute; at most 512 features (a pair well under a second), a clear error beyond.
    add("heading_window_features_cap", "fp-eval",
        ["-i", "big.fp", "--heading-window", "15", "-m", "global_alignment_uncertainty"], 1,
        r"^fp-eval: big\.fp: fingerprint '0' has 1024 features; --heading-window matches at "
        r"most 512", setup=lambda w: random_fingerprints(os.path.join(w, "big.fp"), 1024,
                                                           ["a", "a", "b", "b"]))
    add("heading_window_512_features", "fp-eval",
        ["-i", "big.fp", "--heading-window", "15", "-m", "global_alignment_uncertainty"], 0, r"",
        setup=lambda w: random_fingerprints(os.path.join(w, "big.fp"), 512, ["a", "a", "b", "b"]),
        max_cpu_s=4)

    # The plot fails last (past the limit): the config and the JSON are not replaced either.
    add("calibrate_outputs_committed_together", "fp-calibrate",
        ["-i", rawlog, "-t", truth, "-o", "c.ini", "--json", "c.json", "--plot", "p.png", "--fit",
         "likelihood"], 1, r"^fp-calibrate: p\.png: write failed \(File too large\)",
        limit_file_size=20000,
        setup=lambda w: [write(os.path.join(w, n), "old", "w") for n in ("c.ini", "c.json")],
        check=all_of(no_temp, lambda w, _r: None if all(
            open(os.path.join(w, n)).read() == "old" for n in ("c.ini", "c.json"))
            else "c.ini or c.json was replaced although the plot failed"))

    # An output that is also an input, or two outputs that are one file: refused before any work
    # (exit 2, both options named), by identity (a symlink, "./"), the input kept byte for byte.
    def keep(name, source):
        def setup(w):
            shutil.copyfile(source, os.path.join(w, name))
        return setup

    def unchanged(name, source):
        def check(w, _r):
            with open(os.path.join(w, name), "rb") as a, open(source, "rb") as b:
                return None if a.read() == b.read() else "%s was changed" % name
        return check
    add("same_file_extract_output_is_input", "fp-extract", ["-i", "X.rawlog", "-o", "X.rawlog"], 2,
        r"^fp-extract: --output X\.rawlog and --input X\.rawlog are one file",
        setup=keep("X.rawlog", rawlog), check=unchanged("X.rawlog", rawlog))
    add("same_file_match_json_is_references", "fp-match",
        ["--json", "R.fp", "-r", "R.fp", "-q", DEMO_QUERIES], 2,
        r"^fp-match: --json R\.fp and --references R\.fp are one file",
        setup=keep("R.fp", DEMO_REFS), check=unchanged("R.fp", DEMO_REFS))
    add("same_file_eval_json_is_input", "fp-eval", ["-i", "E.fp", "--json", "./E.fp"], 2,
        r"^fp-eval: --json \./E\.fp and --input E\.fp are one file",
        setup=keep("E.fp", tour_fp), check=unchanged("E.fp", tour_fp))
    add("same_file_calibrate_output_is_input", "fp-calibrate", ["-i", "X.fp", "-o", "X.fp"], 2,
        r"^fp-calibrate: --output X\.fp and --input X\.fp are one file",
        setup=keep("X.fp", tour_fp), check=unchanged("X.fp", tour_fp))

    def linked(name, source, link):
        def setup(w):
            shutil.copyfile(source, os.path.join(w, name))
            os.symlink(name, os.path.join(w, link))
        return setup
    add("same_file_map_out_is_input_by_symlink", "topo-slam",
        ["-i", "X.rawlog", "-d", "D", "--map-out", "m.map"], 2,
        r"^topo-slam: --map-out m\.map and --input X\.rawlog are one file",
        setup=linked("X.rawlog", rawlog, "m.map"), check=all_of(unchanged("X.rawlog", rawlog),
                                                                 no_file("D")))
    add("same_file_map_out_is_truth", "topo-slam",
        ["-i", rawlog, "-t", "T.truth", "-d", "D", "--map-out", "T.truth"], 2,
        r"^topo-slam: --map-out T\.truth and --truth T\.truth are one file",
        setup=keep("T.truth", truth), check=unchanged("T.truth", truth))

    def trace_in_dir(w):
        os.mkdir(os.path.join(w, "D"))
        shutil.copyfile(truth, os.path.join(w, "D", "trace.csv"))
    add("same_file_truth_in_out_dir", "topo-slam", ["-i", rawlog, "-t", "D/trace.csv", "-d", "D"],
        2, r"^topo-slam: --out-dir D/trace\.csv and --truth D/trace\.csv are one file",
        setup=trace_in_dir, check=lambda w, r: unchanged("D/trace.csv", truth)(w, r))
    add("same_file_extract_descriptors_is_output", "fp-extract",
        ["-i", rawlog, "-o", "X", "--descriptors", "X"], 2,
        r"^fp-extract: --descriptors X and --output X are one file", check=no_file("X"))
    add("same_file_calibrate_json_is_output", "fp-calibrate",
        ["-i", tour_fp, "-o", "X", "--json", "X"], 2,
        r"^fp-calibrate: --json X and --output X are one file", check=no_file("X"))
    add("same_file_calibrate_plot_is_json", "fp-calibrate",
        ["-i", tour_fp, "-o", "c.ini", "--json", "P", "--plot", "P"], 2,
        r"^fp-calibrate: --plot P and --json P are one file", check=no_file("P", "c.ini"))
    # The rawlog and its truth named alike over an existing rawlog: refused, the old file kept.
    add("same_file_simulate_truth_is_output", "fp-simulate",
        ["-f", PLAN, "--rooms-image", ROOMS, "-w", "path", "-o", "y.rawlog", "--truth-out",
         "y.rawlog"], 2,
        r"^fp-simulate: --truth-out y\.rawlog and --output y\.rawlog are one file",
        setup=keep("y.rawlog", rawlog), check=all_of(unchanged("y.rawlog", rawlog), no_temp))
    # The one update in place that is allowed: --map-out on --map-in continues that map.
    add("same_file_map_in_map_out_allowed", "topo-slam",
        ["-i", rawlog, "-d", "D", "--map-in", "m.map", "--map-out", "m.map", "--quiet"], 0,
        r"", setup=lambda w: write(os.path.join(w, "m.map"), map_text(), "w"))

    # A symlink output whose target is missing is made through the link; a link loop is an error.
    def dangling(w):
        os.symlink("target.json", os.path.join(w, "link.json"))

    def dangling_check(w, _r):
        if not os.path.islink(os.path.join(w, "link.json")):
            return "the symlink was replaced by a regular file"
        if not os.path.isfile(os.path.join(w, "target.json")):
            return "the symlink's target was not made"
        return None
    add("json_through_dangling_symlink", "fp-match", M + ["--json", "link.json"], 0, r"",
        setup=dangling, check=dangling_check)
    add("json_to_symlink_loop", "fp-match", M + ["--json", "self.json"], 1,
        r"^fp-match: self\.json: cannot write: too many levels of symbolic links",
        setup=lambda w: os.symlink("self.json", os.path.join(w, "self.json")),
        check=lambda w, _r: None if os.path.islink(os.path.join(w, "self.json"))
        else "the symlink loop was replaced by a regular file")

    # Every option's value checked before any work: a malformed command line is exit 2.
    add("radius_negative", "topo-slam", ["-i", rawlog, "-d", "D", "--radius", "-1"], 2,
        r"^topo-slam: --radius -1: must be > 0", check=no_file("D"))
    add("floorplan_resolution_zero", "topo-slam",
        ["-i", rawlog, "-d", "D", "-f", PLAN, "--floorplan-resolution", "0"], 2,
        r"^topo-slam: --floorplan-resolution 0: must be > 0", check=no_file("D"))
    add("calibrate_iterations_negative", "fp-calibrate",
        ["-i", rawlog, "-t", truth, "-o", "c.ini", "--iterations", "-1"], 2,
        r"^fp-calibrate: --iterations -1: must be >= 1", check=no_file("c.ini"))
    add("calibrate_radius_negative", "fp-calibrate",
        ["-i", rawlog, "-t", truth, "-o", "c.ini", "--radius", "-1"], 2,
        r"^fp-calibrate: --radius -1: must be > 0",
        check=all_of(no_file("c.ini"), lambda w, r: None if len(r.stderr.splitlines()) <= 1
                     else "worked before failing: %r" % r.stderr[:200]))
    add("extract_output_empty", "fp-extract", ["-i", rawlog, "-o", ""], 2,
        r"^fp-extract: --output: an empty path",
        check=lambda w, r: None if len(r.stderr.splitlines()) <= 1
        else "worked before failing: %r" % r.stderr[:200])

    # A required option left out is named.
    add("missing_out_dir", "topo-slam", ["-i", rawlog], 2,
        r"^topo-slam: missing required option --out-dir \(-d\)")
    add("missing_input_or_images", "fp-extract", ["-o", "x.fp"], 2,
        r"^fp-extract: missing required option --input \(-i\) or --images")
    add("missing_queries", "fp-match", ["-r", DEMO_REFS], 2,
        r"^fp-match: missing required option --queries \(-q\)")
    add("missing_output_calibrate", "fp-calibrate", ["-i", DEMO_REFS], 2,
        r"^fp-calibrate: missing required option --output \(-o\)")
    add("missing_output_simulate", "fp-simulate", ["-f", PLAN], 2,
        r"^fp-simulate: missing required option --output \(-o\)")
    return out


def kill_loop(build, tool, args, output, work, kills=6):
    """kill -9 at random moments of runs that write `output` (issue 17, "Faults"): after each kill
    the output is the previous complete one (or the new one: equal bytes, the runs being
    deterministic), never a broken file; the next complete run leaves no temp file behind."""
    import random
    exe = os.path.join(build, "apps", tool, tool)
    path = os.path.join(work, output)
    first = run_tool(build, tool, args, work)
    if first.returncode != 0:
        return "the reference run failed: %r" % first.stderr[-300:]
    reference = open(path, "rb").read()
    t0 = time.time()
    run_tool(build, tool, args, work)
    duration = time.time() - t0
    rng = random.Random(17)
    for i in range(kills):
        p = subprocess.Popen([exe] + args, cwd=work, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
        # Most kills near the end, where the outputs are written.
        time.sleep(duration * (0.6 + 0.45 * rng.random()) if i % 2 else duration * rng.random())
        p.send_signal(signal.SIGKILL)
        p.wait()
        if open(path, "rb").read() != reference:
            return "after kill %d the output is neither the old nor the new file" % (i + 1)
    last = run_tool(build, tool, args, work)
    if last.returncode != 0:
        return "the run after the kills failed"
    left = [n for n in os.listdir(work) if ".tmp" in n]
    for sub in os.listdir(work):
        if os.path.isdir(os.path.join(work, sub)):
            left += [n for n in os.listdir(os.path.join(work, sub)) if ".tmp" in n]
    return "temp files left after the next run: %s" % left if left else None


def signal_loop(build, tool, args, work, signals=(signal.SIGINT, signal.SIGTERM)):
    """SIGINT and SIGTERM while the tool writes its outputs: it dies by that signal (as before),
    its temp files removed and no output made."""
    exe = os.path.join(build, "apps", tool, tool)
    for sig in signals:
        p = subprocess.Popen([exe] + args, cwd=work, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, restore_signals=True,
                             preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
        deadline = time.time() + TIMEOUT_S
        while time.time() < deadline and p.poll() is None and not any(
                ".tmp." in n for n in os.listdir(work)):
            time.sleep(0.01)
        if p.poll() is not None:
            return "%s ended before it wrote a temp file" % tool
        time.sleep(0.2)  # well inside the run: the temp files grow
        p.send_signal(sig)
        p.wait()
        if p.returncode != -sig:
            return "after %s the exit status is %d, not death by the signal" % (
                signal.Signals(sig).name, p.returncode)
        left = [n for n in os.listdir(work) if ".tmp" in n]
        if left:
            return "temp files left after %s: %s" % (signal.Signals(sig).name, left)
        if os.listdir(work):
            return "outputs made after %s: %s" % (signal.Signals(sig).name, os.listdir(work))
    return None


def make_shared(build, work):
    rawlog = os.path.join(work, "so.rawlog")
    truth = os.path.join(work, "so.truth")
    r = run_tool(build, "fp-simulate", ["-f", PLAN, "--rooms-image", ROOMS, "-w", "path", "--seed",
                                        "1", "-o", rawlog, "--truth-out", truth], work)
    if r.returncode != 0:
        sys.exit("hostile_inputs: cannot simulate the shared rawlog: %s" % r.stderr.decode()[-400:])
    # The tour's fingerprints, labelled by room: experience with revisits for fp-calibrate.
    fps = os.path.join(work, "so.fp")
    r = run_tool(build, "fp-extract", ["-i", rawlog, "--truth", truth, "-o", fps, "--descriptors",
                                       os.path.join(work, "so.desc")], work)
    if r.returncode != 0:
        sys.exit("hostile_inputs: cannot extract the shared fingerprints: %s" %
                 r.stderr.decode()[-400:])
    shared = {"rawlog": rawlog, "truth": truth, "fp": fps, "desc": os.path.join(work, "so.desc")}
    # The first 150 lines of the Intel lab's CARMEN log (PARAM and FLASER), replayed.
    if os.path.isfile(CARMEN_INTEL):
        with gzip.open(CARMEN_INTEL, "rt") as f:
            lines = [l for l in f if l.startswith(("PARAM", "FLASER"))][:150]
        shared["intel_log"] = write(os.path.join(work, "intel150.log"), "".join(lines), "w")
        shared["intel_rawlog"] = os.path.join(work, "intel150.rawlog")
        r = run_tool(build, "fp-simulate", ["--carmen", shared["intel_log"], "-o",
                                            shared["intel_rawlog"]], work)
        if r.returncode != 0:
            sys.exit("hostile_inputs: cannot replay the Intel log: %s" % r.stderr.decode()[-400:])
    return shared


def finish(top, failures):
    """Removes the work folder when every case passed (a ctest run leaves nothing in /tmp);
    keeps it for a look when one failed. Some cases leave files or folders without permissions."""
    if failures:
        print("work files kept in %s" % top)
        return

    def writable_again(function, path, _):
        os.chmod(os.path.dirname(path), 0o700)
        if os.path.isdir(path):
            os.chmod(path, 0o700)
        function(path)

    shutil.rmtree(top, onerror=writable_again)


def main():
    if sys.argv[1:] == ["--list"]:
        print("\n".join(["signal_fp_simulate", "kill_topo_slam_map", "kill_fp_extract"] +
                        [c.name for c in cases({"rawlog": "R", "truth": "T", "fp": "F",
                                                "desc": "D", "intel_log": "L",
                                                "intel_rawlog": "I"})]))
        return 0
    build = os.path.abspath(sys.argv[1])
    wanted = set(sys.argv[2:])
    top = tempfile.mkdtemp(prefix="fp_hostile_")
    shared = make_shared(build, top)
    failures = 0
    loops = [("kill_topo_slam_map", "topo-slam",
              ["-i", shared["rawlog"], "-d", "D", "--map-out", "m.map", "--quiet"], "m.map"),
             ("kill_fp_extract", "fp-extract", ["-i", shared["rawlog"], "-o", "x.fp"], "x.fp")]
    signals = [("signal_fp_simulate", "fp-simulate",
                ["-f", PLAN, "--rooms-image", ROOMS, "-w", "path", "-o", "x.rawlog",
                 "--truth-out", "x.truth"])]
    for name, tool, args in signals:
        if wanted and name not in wanted:
            continue
        work = os.path.join(top, name)
        os.mkdir(work)
        t0 = time.time()
        why = signal_loop(build, tool, args, work)
        print("%s %-32s %5.1fs %s" % ("ok  " if why is None else "FAIL", name, time.time() - t0,
                                       why or ""), flush=True)
        failures += why is not None
    for name, tool, args, output in loops:
        if wanted and name not in wanted:
            continue
        work = os.path.join(top, name)
        os.mkdir(work)
        t0 = time.time()
        why = kill_loop(build, tool, args, output, work)
        print("%s %-32s %5.1fs %s" % ("ok  " if why is None else "FAIL", name, time.time() - t0,
                                       why or ""), flush=True)
        failures += why is not None
    for case in cases(shared):
        if wanted and case.name not in wanted:
            continue
        work = os.path.join(top, case.name)
        os.mkdir(work)
        t0 = time.time()
        why = run_case(build, case, work)
        status = "ok  " if why is None else "FAIL"
        print("%s %-32s %5.1fs %s" % (status, case.name, time.time() - t0, why or ""), flush=True)
        failures += why is not None
    print("%d case(s) failed" % failures if failures else "all cases passed")
    finish(top, failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
