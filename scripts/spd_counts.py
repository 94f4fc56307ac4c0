#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
"""The SPD's published ray counts against fxrt's.

Renders the six SPD scenes at their default sizes that ../shared/spd holds
(balls_4 gears_4 mount_6 rings_7 tetra_6 tree_11; teapot's default size is 12,
which it does not) with `build/fxrt FILE --spd --stats --threads 1` and compares
eye hit rays, reflect rays, refract rays and shadow rays with the table of the
SPD's Readme (512x512, 513x513 corner rays, depth 5).  Prints the two side by
side as a markdown table.

    spd_counts.py check   fails when a file is missing, a count is off by more
                          than its tolerance (2%), or docs/NFF.md's table (between
                          its marker lines) is not the one measured
    spd_counts.py write   puts the measured table into docs/NFF.md
    spd_counts.py print   prints it only

FXRT_BIN_DIR names the folder of fxrt (default build), FXRT_SPD_DIR the SPD files'
(default ../shared/spd).  Without any of the six files, check exits 77: skipped,
as run_tests.sh counts it.
"""
import concurrent.futures
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOC = os.path.join("docs", "NFF.md")  # the document that shows the table
BEGIN = "<!-- spd-counts:begin (scripts/spd_counts.py write) -->"
END = "<!-- spd-counts:end -->"

COUNTS = [  # column, fxrt --stats name
    ("eye hit rays", "primary_hits"),
    ("reflect rays", "reflected_rays"),
    ("refract rays", "refracted_rays"),
    ("shadow rays", "shadow_rays"),
]

# The SPD Readme's table (SPD 3.14, "Database Analysis"), in the order of COUNTS.
PUBLISHED = {
    "balls_4": (263169, 175095, 0, 954368),
    "gears_4": (245086, 304643, 207564, 2246955),
    "mount_6": (173125, 354769, 354769, 412922),
    "rings_7": (263169, 315236, 0, 1085002),
    "tetra_6": (49788, 0, 0, 46112),
    "tree_11": (169836, 0, 0, 1097419),
}

TOLERANCE = 2.0  # per cent, every count but the one below
# gears_4's refract rays: fxrt traces 3.2% fewer, all of them total internal
# reflection that the tracer behind the Readme's table did not find (docs/NFF.md,
# The SPD test procedure, gives the measurement).
EXCEPTIONS = {("gears_4", "refract rays"): 3.5}


def measure(fxrt, spd_dir, scene):
    path = os.path.join(spd_dir, scene + ".nff")
    if not os.path.isfile(path):
        sys.exit("spd_counts: %s is missing (set FXRT_SPD_DIR)" % path)
    run = subprocess.run([fxrt, path, "--spd", "--stats", "--threads", "1", "-o", os.devnull],
                         capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit("spd_counts: %s %s --spd failed (exit %d):\n%s" % (fxrt, path, run.returncode, run.stderr))
    stats = dict(re.findall(r"^(\w+): (\d+)$", run.stderr, re.M))
    missing = [name for _, name in COUNTS if name not in stats]
    if missing:
        sys.exit("spd_counts: %s printed no %s" % (scene, ", ".join(missing)))
    return [int(stats[name]) for _, name in COUNTS]


def off(measured, published):
    """Per cent above (+) or below (-) the published count; 0 for equal zeros."""
    if published == 0:
        return 0.0 if measured == 0 else float("inf")
    return 100.0 * (measured - published) / published


def table(rows):
    out = ["`scripts/spd_counts.py` (a check of `make test`): the SPD Readme's counts beside "
           "`build/fxrt FILE --spd --stats --threads 1`'s, with fxrt's difference; the check allows "
           "%g%%, and %g%% for gears_4's refract rays (below)." % (TOLERANCE, EXCEPTIONS[("gears_4", "refract rays")]),
           "",
           "| scene | " + " | ".join("%s: SPD / fxrt" % c for c, _ in COUNTS) + " |",
           "|---|" + "---:|" * len(COUNTS)]
    for scene, measured in rows:
        cells = []
        for k, (column, _) in enumerate(COUNTS):
            p, m = PUBLISHED[scene][k], measured[k]
            cell = "{:,} / {:,}".format(p, m)
            if p or m:
                cell += " (%+.2f%%)" % off(m, p)
            cells.append(cell)
        out.append("| %s | %s |" % (scene, " | ".join(cells)))
    return "\n".join(out)


def doc_table(text):
    m = re.search(re.escape(BEGIN) + r"\n(.*?)\n?" + re.escape(END), text, re.S)
    return m.group(1) if m else None


def main():
    mode = sys.argv[1] if len(sys.argv) == 2 else ""
    if mode not in ("check", "write", "print"):
        sys.exit("usage: spd_counts.py check|write|print")
    fxrt = os.path.join(os.environ.get("FXRT_BIN_DIR", os.path.join(ROOT, "build")), "fxrt")
    spd_dir = os.environ.get("FXRT_SPD_DIR", os.path.join(ROOT, "..", "shared", "spd"))
    if mode == "check" and not any(os.path.isfile(os.path.join(spd_dir, s + ".nff")) for s in PUBLISHED):
        print("spd_counts: skipped: the SPD files are not in %s (set FXRT_SPD_DIR)" % spd_dir)
        sys.exit(77)
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:  # two renders at a time
        rows = list(zip(PUBLISHED, pool.map(lambda scene: measure(fxrt, spd_dir, scene), PUBLISHED)))
    text = table(rows)
    print(text)
    bad = []
    for scene, measured in rows:
        for k, (column, _) in enumerate(COUNTS):
            limit = EXCEPTIONS.get((scene, column), TOLERANCE)
            o = off(measured[k], PUBLISHED[scene][k])
            if abs(o) > limit:
                bad.append("%s %s: %d, %+.2f%% of the SPD's %d (more than %g%%)"
                           % (scene, column, measured[k], o, PUBLISHED[scene][k], limit))
    doc_path = os.path.join(ROOT, DOC)
    with open(doc_path) as f:
        doc = f.read()
    shown = doc_table(doc)
    if shown is None:
        sys.exit("spd_counts: %s has no %s ... %s lines" % (DOC, BEGIN, END))
    if mode == "write":
        start = doc.index(BEGIN) + len(BEGIN)
        with open(doc_path, "w") as f:
            f.write(doc[:start] + "\n" + text + "\n" + doc[doc.index(END, start):])
        print("spd_counts: %s's table written" % DOC)
    elif mode == "check" and shown != text:
        bad.append("%s's table is not the one measured (scripts/spd_counts.py write puts it there)" % DOC)
    for b in bad:
        print("spd_counts: " + b, file=sys.stderr)
    if bad:
        sys.exit(1)
    if mode == "check":
        print("spd_counts: every count within its tolerance; %s shows them" % DOC)


if __name__ == "__main__":
    main()
