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
                 limit_file_size=None, kill_after=None, timeout=TIMEOUT_S, max_rss_mb=None):
        self.name, self.tool, self.args, self.rc, self.message = name, tool, args, rc, message
        self.setup, self.check, self.stdin = setup, check, stdin
        self.limit_file_size, self.timeout = limit_file_size, timeout
        self.max_rss_mb = max_rss_mb  # the tool's peak resident memory must stay below this


class Finished:
    """What subprocess.run returns, with the child's peak resident memory (wait4's rusage)."""
    def __init__(self, returncode, stdout, stderr, max_rss_kb):
        self.returncode, self.stdout, self.stderr = returncode, stdout, stderr
        self.max_rss_kb = max_rss_kb


def run_tool(build, tool, args, work, limit_file_size=None, timeout=TIMEOUT_S):
    exe = os.path.join(build, "apps", tool, tool)

    def limits():
        # An injected write error: past this size write() fails with EFBIG (SIGXFSZ ignored).
        if limit_file_size is not None:
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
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
    return Finished(p.returncode, drained["out"], drained["err"], usage.ru_maxrss)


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
        r = run_tool(build, case.tool, case.args, work, case.limit_file_size, case.timeout)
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
    rawlog, truth = shared["rawlog"], shared["truth"]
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
    add("version", "fp-match", ["--version"], 0, r"")
    add("mistyped_option", "topo-slam", ["-i", rawlog, "-d", "D", "--map_out", "m"], 2,
        r"^topo-slam: .*map_out.*--help", check=no_file("D"))
    add("option_of_another_tool", "fp-extract", ["-i", rawlog, "-k", "3", "-o", "x.fp"], 2,
        r"^fp-extract: .*--help", check=no_file("x.fp"))
    # Letters that changed meaning (README "Option letters"): exit 2 with the new spelling,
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
    add("config_is_png", "fp-match", M + ["-c", PLAN], 1, r"small_office\.png: not an INI file \(binary content")
    add("config_is_fp", "fp-match", M + ["-c", DEMO_REFS], 1, r"references\.fp:\d+: not an INI file: key before the first \[section\]")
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


def make_shared(build, work):
    rawlog = os.path.join(work, "so.rawlog")
    truth = os.path.join(work, "so.truth")
    r = run_tool(build, "fp-simulate", ["-f", PLAN, "--rooms-image", ROOMS, "-w", "path", "--seed",
                                        "1", "-o", rawlog, "--truth-out", truth], work)
    if r.returncode != 0:
        sys.exit("hostile_inputs: cannot simulate the shared rawlog: %s" % r.stderr.decode()[-400:])
    return {"rawlog": rawlog, "truth": truth}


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
        print("\n".join(["kill_topo_slam_map", "kill_fp_extract"] +
                        [c.name for c in cases({"rawlog": "R", "truth": "T"})]))
        return 0
    build = os.path.abspath(sys.argv[1])
    wanted = set(sys.argv[2:])
    top = tempfile.mkdtemp(prefix="fp_hostile_")
    shared = make_shared(build, top)
    failures = 0
    loops = [("kill_topo_slam_map", "topo-slam",
              ["-i", shared["rawlog"], "-d", "D", "--map-out", "m.map", "--quiet"], "m.map"),
             ("kill_fp_extract", "fp-extract", ["-i", shared["rawlog"], "-o", "x.fp"], "x.fp")]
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
