#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
"""make bench: fxrt (fixed, float, double) against POV-Ray 3.7 on the SPD scenes.

usage: scripts/bench.py [--runs N] [--scenes NAME...] [--scaling NAME...]
                        [--threads N] [--size WxH] [--spd-dir DIR] [--out DIR] [--check]

Renders each scene (SPD_DIR/NAME.nff for fxrt, SPD_DIR/pov/NAME.pov for POV-Ray) on
one thread by the SPD procedure (fxrt --spd, POV-Ray +WT1) in RUNS rounds: every
round renders every scene with every renderer, one after the other, so that a burst
of load on a shared machine hits all renderers alike.  Every number printed is the
median over the rounds.  After the main table come the cost per ray of the fixed
build on the --scaling scenes (balls_1..balls_4), the speedup of --threads N over
one thread on the table's scenes (and whether the bytes are the same), and one line
per goal of issue 6.

The markdown goes to standard output and to OUT/bench.md; every sample to
OUT/samples.json; the images and the renderers' logs of the last round to OUT/img
and OUT/logs.  Progress goes to standard error.  The defaults' paths are the
project's (build/, ../shared/spd); paths given are from the current folder.

--check is a smoke test of this script: one round of small renders (64x64) of
tetra_1, balls_1 and balls_2; it fails when a number it parses is missing or the
threaded image differs.
"""
import argparse
import dataclasses
import datetime
import filecmp
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# The SPD's benchmark sizes (../shared/docs/NFF.md) and the goals of issue 6.
TABLE_SCENES = ["balls_4", "gears_4", "mount_6", "rings_7", "teapot_6", "tetra_6", "tree_11"]
SCALING_SCENES = ["balls_1", "balls_2", "balls_3", "balls_4"]
GOAL_VS_FLOAT = 0.8      # fixed at least 0.8x float's speed: time <= float's / 0.8
GOAL_SCALING = 3.0       # cost per ray, balls_4 / balls_1
GOAL_THREADS = 1.8       # speedup of --threads 2 on 2 cores

RENDERERS = ["fixed", "float", "double", "povray"]
POVRAY_STATS = "povray-stats"  # POV-Ray again, with its statistics (not timed)
FXRT_TOOLS = {"fixed": "fxrt", "float": "fxrt-float", "double": "fxrt-double"}
# The SPD procedure renders the teapot two-sided (NFF.md, rule 5).
FXRT_EXTRA = {"teapot": ["--two-sided"]}
# fxrt --stats keys whose sum is the rays traced.
RAY_KEYS = ["primary_rays", "shadow_rays", "reflected_rays", "refracted_rays"]


@dataclasses.dataclass(frozen=True)
class Job:
    """One render: a renderer, a scene, a number of threads."""
    renderer: str
    scene: str
    threads: int = 1

    @property
    def name(self):
        suffix = f"-t{self.threads}" if self.threads > 1 else ""
        return f"{self.scene}-{self.renderer}{suffix}"

    def image(self, config):
        extension = "png" if self.renderer in ("povray", POVRAY_STATS) else "ppm"
        return os.path.join(config.out, "img", f"{self.name}.{extension}")

    def log(self, config):
        return os.path.join(config.out, "logs", f"{self.name}.log")

    def argv(self, config):
        width, height = config.size.split("x")
        if self.renderer in ("povray", POVRAY_STATS):
            # The command, timed; and once more without -GA, which also
            # silences the statistics (its parse, bounding and trace times and
            # ray counts), for those.
            quiet = ["-GA"] if self.renderer == "povray" else []
            return ["povray", "+I" + os.path.join(config.spd_dir, "pov", self.scene + ".pov"),
                    "+O" + self.image(config), "+FN", "+W" + width, "+H" + height,
                    "-D", "-P"] + quiet + ["+WT1"]
        family = self.scene.split("_")[0]
        return ([os.path.join(config.build, FXRT_TOOLS[self.renderer]),
                 os.path.join(config.spd_dir, self.scene + ".nff"), "--spd",
                 "--size", config.size, "--stats", "--threads", str(self.threads),
                 "-o", self.image(config)] + FXRT_EXTRA.get(family, []))


def run_child(argv, log_path):
    """Runs argv with its output in log_path.  Returns its exit code, wall
    seconds, CPU seconds (user + system) and peak resident memory (KiB).

    The peak comes from GNU time, not from this script's own wait4: Linux keeps
    in a process the peak memory it had before exec, so a child of this script
    would start from Python's (about 10 MB; all of it under posix_spawn's vfork),
    while a child of GNU time starts from that small program's (about 1 MB)."""
    peak_path = log_path + ".peak"
    timed = ["time", "--quiet", "-o", peak_path, "-f", "%M"] + argv
    actions = [(os.POSIX_SPAWN_OPEN, 0, os.devnull, os.O_RDONLY, 0),
               (os.POSIX_SPAWN_OPEN, 1, log_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644),
               (os.POSIX_SPAWN_DUP2, 1, 2)]
    start = time.perf_counter()
    pid = os.posix_spawnp(timed[0], timed, os.environ, file_actions=actions)
    _, status, usage = os.wait4(pid, 0)  # the CPU time includes time's child
    wall = time.perf_counter() - start
    with open(peak_path) as f:
        words = f.read().split()
    peak = int(words[-1]) if words and words[-1].isdigit() else None
    return (os.waitstatus_to_exitcode(status), wall, usage.ru_utime + usage.ru_stime, peak)


def fxrt_stats(text):
    """The numeric `key: value` lines of fxrt --stats, by key.  Keys this script
    does not know are kept too; other lines (notes about the file) are skipped."""
    stats = {}
    for line in text.splitlines():
        key, colon, value = line.partition(":")
        if colon and re.fullmatch(r"[a-z0-9_]+", key):
            try:
                stats[key] = float(value)
            except ValueError:
                pass
    return stats


def povray_stats(text):
    """Setup seconds (parse + bounding), trace seconds and rays (eye, reflected
    and refracted rays: its "Rays", plus "Shadow Ray Tests") from POV-Ray's
    statistics; None for what is not there."""
    text = text.replace("\r", "\n")  # the progress line rewrites itself with \r

    def number(pattern):
        match = re.search(pattern, text, re.MULTILINE)
        return float(match.group(1)) if match else None

    # "Parse Time:  0 hours  0 minutes  0 seconds (0.028 seconds)": the total
    # is in the parentheses.
    parse = number(r"Parse Time:.*\(([\d.]+) seconds\)")
    bounding = number(r"Bounding Time:.*\(([\d.]+) seconds\)")
    trace = number(r"Trace Time:.*\(([\d.]+) seconds\)")
    rays = number(r"^Rays:\s+(\d+)")
    shadow = number(r"Shadow Ray Tests:\s+(\d+)")
    version = re.search(r"Ray Tracer Version (\S+)", text)
    return {"setup": None if parse is None or bounding is None else parse + bounding,
            "trace": trace,
            "rays": None if rays is None or shadow is None else rays + shadow,
            "version": version.group(1) if version else None}


def measure(job, config):
    """Renders once; returns the sample: wall, cpu, rss_kib, setup, trace, rays."""
    argv = job.argv(config)
    code, wall, cpu, rss = run_child(argv, job.log(config))
    with open(job.log(config), errors="replace") as f:
        log = f.read()
    if code in (126, 127):  # GNU time's: found but not run, not found
        sys.exit(f"bench: cannot run {argv[0]}")
    if code != 0:
        tail = "\n".join(log.replace("\r", "\n").splitlines()[-15:])
        sys.exit(f"bench: {' '.join(argv)} failed with status {code}:\n{tail}")
    sample = {"wall": wall, "cpu": cpu, "rss_kib": rss}
    if job.renderer == POVRAY_STATS:
        sample.update(povray_stats(log))
    elif job.renderer == "povray":
        pass  # -GA: no statistics; setup, trace and rays come from POVRAY_STATS
    else:
        stats = fxrt_stats(log)
        sample["setup"] = stats.get("setup_seconds")
        sample["trace"] = stats.get("trace_seconds")
        counts = [stats.get(key) for key in RAY_KEYS]
        sample["rays"] = None if None in counts else sum(counts)
        sample["stats"] = stats
    return sample


def plan(config):
    """The renders of one round, in order: per scene every renderer, then the
    threaded render (right after the one-thread render it is compared with);
    then the scaling scenes not rendered already.  The table's fixed renders
    serve the scaling and the threads test too."""
    jobs = []
    for scene in config.scenes:
        jobs += [Job(renderer, scene) for renderer in RENDERERS + [POVRAY_STATS]]
        if config.threads > 1:
            jobs.append(Job("fixed", scene, config.threads))
    jobs += [Job("fixed", scene) for scene in config.scaling if scene not in config.scenes]
    return jobs


def run_rounds(config):
    """Renders every job RUNS times, round by round.  Returns the samples by
    job and, per threaded job, whether every round gave the one-thread bytes."""
    jobs = plan(config)
    samples = {job: [] for job in jobs}
    same_bytes = {}
    started = time.perf_counter()
    live = sys.stderr.isatty()  # a line that rewrites itself, or one line a round
    for run in range(config.runs):
        round_start = time.perf_counter()
        for job in jobs:
            if live:
                print(f"\rbench: run {run + 1} of {config.runs}: {job.name:<24}", end="",
                      file=sys.stderr, flush=True)
            samples[job].append(measure(job, config))
            if job.threads > 1:
                alone = Job(job.renderer, job.scene)
                same = filecmp.cmp(alone.image(config), job.image(config), shallow=False)
                same_bytes[job] = same_bytes.get(job, True) and same
        took = time.perf_counter() - round_start
        left = config.runs - run - 1
        print(("\r" if live else "") + f"bench: run {run + 1} of {config.runs} took {took:.0f} s"
              + (f"; about {took * left / 60:.1f} min to go" if left else
                 f"; {(time.perf_counter() - started) / 60:.1f} min in all")
              + (" " * 12 if live else ""), file=sys.stderr, flush=True)
    return samples, same_bytes


def median(samples, key):
    """The median of one number over the runs; None when a run lacks it."""
    values = [sample[key] for sample in samples]
    return None if not values or None in values else statistics.median(values)


def fmt(value, digits=2, suffix=""):
    return "-" if value is None else f"{value:.{digits}f}{suffix}"


def fmt_count(value):
    return "-" if value is None else f"{value:,.0f}"


def ratio(a, b):
    return None if a is None or not b else a / b


def machine():
    """CPUs this process may use and the CPU's model name."""
    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return len(os.sched_getaffinity(0)), model


def commit():
    try:
        return subprocess.run(["git", "describe", "--always", "--dirty"], cwd=ROOT,
                              capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def count_spheres(path):
    """Spheres of an NFF file: its lines that start with the keyword s."""
    with open(path) as f:
        return sum(1 for line in f if line.split()[:1] == ["s"])


def main_table(config, samples):
    lines = ["| scene | renderer | setup s | trace s | whole s | CPU s | rays | Mrays/s "
             "| peak MiB | whole / POV-Ray | fixed / float |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for scene in config.scenes:
        whole = {r: median(samples[Job(r, scene)], "wall") for r in RENDERERS}
        for renderer in RENDERERS:
            runs = samples[Job(renderer, scene)]
            counted = samples[Job(POVRAY_STATS, scene)] if renderer == "povray" else runs
            trace, rays = median(counted, "trace"), median(counted, "rays")
            mrays = ratio(rays, trace and trace * 1e6)
            rss = median(runs, "rss_kib")
            vs_float = ratio(whole["fixed"], whole["float"]) if renderer == "fixed" else None
            lines.append(
                f"| {scene} | {renderer} | {fmt(median(counted, 'setup'), 3)} | {fmt(trace, 3)} "
                f"| {fmt(whole[renderer])} | {fmt(median(runs, 'cpu'))} | {fmt_count(rays)} "
                f"| {fmt(mrays)} "
                f"| {fmt(None if rss is None else rss / 1024, 1)} "
                f"| {fmt(ratio(whole[renderer], whole['povray']), 2, 'x')} "
                f"| {'' if renderer != 'fixed' else fmt(vs_float, 2, 'x')} |")
    return lines


# The SPD's statistics (NFF.md) and the BVH's work, from fxrt --stats: the same
# in every run and on every machine (one thread), so from the first run.
STATS_COLUMNS = [("eye rays", "primary_rays"), ("eye hits", "primary_hits"),
                 ("shadow rays", "shadow_rays"), ("shadow hits", "shadow_hits"),
                 ("reflected", "reflected_rays"), ("refracted", "refracted_rays"),
                 ("secondary hits", "secondary_hits"), ("sphere tests", "sphere_tests"),
                 ("polygon tests", "polygon_tests"), ("patch tests", "patch_tests"),
                 ("cone tests", "cone_tests"), ("plane tests", "plane_tests"),
                 ("box tests", "box_tests"), ("node visits", "node_visits")]


def stats_table(config, samples):
    names = [name for name, _ in STATS_COLUMNS]
    lines = ["| scene (fixed) | " + " | ".join(names) + " | box tests per ray | nodes |",
             "|---|" + "---:|" * (len(names) + 2)]
    for scene in config.scenes:
        stats = samples[Job("fixed", scene)][0].get("stats", {})
        cells = [fmt_count(stats.get(key)) for _, key in STATS_COLUMNS]
        lines.append(f"| {scene} | " + " | ".join(cells)
                     + f" | {fmt(stats.get('box_tests_per_ray'))} | {fmt_count(stats.get('bvh_nodes'))} |")
    return lines


def cost_per_ray(samples, scene):
    runs = samples[Job("fixed", scene)]
    return ratio(median(runs, "trace"), median(runs, "rays"))


def scaling_table(config, samples):
    if not config.scaling:
        return []
    base = cost_per_ray(samples, config.scaling[0])
    lines = ["| scene (fixed) | spheres | rays | trace s | ns per ray | "
             f"per ray / {config.scaling[0]} |", "|---|---:|---:|---:|---:|---:|"]
    for scene in config.scaling:
        runs = samples[Job("fixed", scene)]
        cost = cost_per_ray(samples, scene)
        spheres = count_spheres(os.path.join(config.spd_dir, scene + ".nff"))
        nanoseconds = None if cost is None else cost * 1e9
        lines.append(f"| {scene} | {spheres:,} | {fmt_count(median(runs, 'rays'))} "
                     f"| {fmt(median(runs, 'trace'), 3)} | {fmt(nanoseconds, 0)} "
                     f"| {fmt(ratio(cost, base), 2, 'x')} |")
    return lines


def threads_table(config, samples, same_bytes):
    if config.threads < 2:
        return []
    n = config.threads
    lines = [f"| scene (fixed) | trace s, 1 thread | trace s, {n} threads | speedup "
             f"| whole s, 1 | whole s, {n} | speedup | same bytes |",
             "|---|---:|---:|---:|---:|---:|---:|---|"]
    for scene in config.scenes:
        one, many = samples[Job("fixed", scene)], samples[Job("fixed", scene, n)]
        t1, tn = median(one, "trace"), median(many, "trace")
        w1, wn = median(one, "wall"), median(many, "wall")
        same = "yes" if same_bytes[Job("fixed", scene, n)] else "**no**"
        lines.append(f"| {scene} | {fmt(t1, 3)} | {fmt(tn, 3)} | {fmt(ratio(t1, tn), 2, 'x')} "
                     f"| {fmt(w1)} | {fmt(wn)} | {fmt(ratio(w1, wn), 2, 'x')} | {same} |")
    return lines


def verdict(ok, measured):
    """met / missed, with a note when not all seven scenes were measured."""
    status = "**met**" if ok else "**missed**"
    seven = len([s for s in TABLE_SCENES if s in measured])
    return status + (f" (only {seven} of the 7 measured)" if seven < len(TABLE_SCENES) else "")


def spread(ratios):
    """"A to B" of a dict scene -> ratio, naming the scenes at both ends."""
    ratios = {scene: r for scene, r in ratios.items() if r is not None}
    if not ratios:
        return "-"
    low, high = min(ratios, key=ratios.get), max(ratios, key=ratios.get)
    if low == high:
        return f"{ratios[low]:.2f}x ({low})"
    return f"{ratios[low]:.2f}x ({low}) to {ratios[high]:.2f}x ({high})"


def all_within(ratios, limit):
    """Every ratio measured and at most limit."""
    return all(r is not None and r <= limit for r in ratios.values())


def goals(config, samples, same_bytes):
    whole = {(r, s): median(samples[Job(r, s)], "wall") for s in config.scenes for r in RENDERERS}
    lines = []

    vs_pov = {s: ratio(whole["fixed", s], whole["povray", s]) for s in config.scenes}
    faster = all(r is not None and r < 1 for r in vs_pov.values())
    lines.append("- fixed faster than POV-Ray (whole process) on all 7 scenes: "
                 f"{verdict(faster, config.scenes)}; "
                 f"fixed takes {spread(vs_pov)} POV-Ray's time")
    # POV-Ray's process idles for most of a second (its front end): CPU time too
    cpu = {(r, s): median(samples[Job(r, s)], "cpu") for s in config.scenes for r in ("fixed", "povray")}
    vs_pov_cpu = {s: ratio(cpu["fixed", s], cpu["povray", s]) for s in config.scenes}
    lines.append("  - on CPU time (user + system), which leaves out POV-Ray's idle start: fixed "
                 f"faster on {sum(1 for r in vs_pov_cpu.values() if r is not None and r < 1)} of "
                 f"{len(config.scenes)}; fixed takes {spread(vs_pov_cpu)} POV-Ray's CPU time")

    limit = 1 / GOAL_VS_FLOAT
    vs_float = {s: ratio(whole["fixed", s], whole["float", s]) for s in config.scenes}
    lines.append(f"- fixed within {GOAL_VS_FLOAT}x of float's speed (fixed whole time <= "
                 f"{limit:.2f}x float's) on all 7: "
                 f"{verdict(all_within(vs_float, limit), config.scenes)}; "
                 f"fixed takes {spread(vs_float)} float's time")

    if "balls_1" in config.scaling and "balls_4" in config.scaling:
        growth = ratio(cost_per_ray(samples, "balls_4"), cost_per_ray(samples, "balls_1"))
        status = "**met**" if growth is not None and growth <= GOAL_SCALING else "**missed**"
        lines.append(f"- cost per ray balls_4 / balls_1 <= {GOAL_SCALING:g}x: {status}; "
                     f"{fmt(growth, 2, 'x')}")
    else:
        lines.append(f"- cost per ray balls_4 / balls_1 <= {GOAL_SCALING:g}x: not measured")

    if config.threads > 1:
        n = config.threads
        speedups = {s: ratio(median(samples[Job("fixed", s)], "trace"),
                             median(samples[Job("fixed", s, n)], "trace")) for s in config.scenes}
        same = all(same_bytes.values())
        ok = same and all(v is not None and v >= GOAL_THREADS for v in speedups.values())
        lines.append(f"- `--threads {n}` at least {GOAL_THREADS}x faster than 1 (trace time), "
                     f"same bytes: {verdict(ok, config.scenes)}; {spread(speedups)}; bytes "
                     + ("the same on every scene" if same else "**differ**"))
    return lines


def report(config, samples, same_bytes, started_at, loads):
    cpus, model = machine()
    when = started_at.strftime("%Y-%m-%d %H:%M")
    width, height = config.size.split("x")
    povray = samples[Job(POVRAY_STATS, config.scenes[0])][0].get("version") or "?"
    lines = [f"`make bench`, {when} UTC, commit {commit()}; {cpus} CPUs ({model}), load "
             f"average {loads[0]:.2f} at the start, {loads[1]:.2f} at the end; {config.size} "
             f"`--spd`, one thread (POV-Ray {povray} with `+WT1 -GA`), median of {config.runs} "
             + ("runs." if config.runs > 1 else "run."), ""]
    lines += main_table(config, samples)
    lines += ["",
              "Setup: fxrt's `setup_seconds` (reading the file, the fits, the BVH), POV-Ray's "
              "parse and bounding times; trace: `trace_seconds`, POV-Ray's trace time (POV-Ray's "
              "setup, trace and rays from a second, untimed run without `-GA`, which silences its "
              "statistics); whole: "
              "the wall time of the process; CPU: its user and system time; rays: fxrt's eye "
              f"({int(width) + 1}x{int(height) + 1}), shadow, reflected and refracted rays, "
              f"POV-Ray's rays ({width}x{height} eye rays, reflected, refracted) and shadow rays; "
              "Mrays/s: rays per trace second; peak: the most resident memory; the ratios are "
              "of the whole times."]
    lines += ["", "The SPD statistics of the fixed build (one thread; the same on every run):", ""]
    lines += stats_table(config, samples)
    if config.scaling:
        lines += [""] + scaling_table(config, samples)
    if config.threads > 1:
        lines += [""] + threads_table(config, samples, same_bytes)
    lines += ["", "Goals:", ""] + goals(config, samples, same_bytes)
    return lines


def parse_args(argv):
    parser = argparse.ArgumentParser(description="fxrt against POV-Ray on the SPD scenes "
                                     "(see the top of this file)")
    parser.add_argument("--runs", type=int, default=5, help="rounds; the median is shown")
    parser.add_argument("--scenes", nargs="+", default=TABLE_SCENES, metavar="NAME")
    parser.add_argument("--scaling", nargs="*", default=SCALING_SCENES, metavar="NAME",
                        help="scenes of the cost-per-ray table (none: no table)")
    parser.add_argument("--threads", type=int, default=2,
                        help="threads of the threads test (1: no test)")
    parser.add_argument("--size", default="512x512", help="WxH")
    parser.add_argument("--spd-dir", default=os.path.normpath(os.path.join(ROOT, "../shared/spd")))
    parser.add_argument("--build", default=os.path.join(ROOT, "build"),
                        help="where fxrt, fxrt-float and fxrt-double are")
    parser.add_argument("--out", default=os.path.join(ROOT, "build", "bench"))
    parser.add_argument("--check", action="store_true",
                        help="smoke test: one round of small renders")
    config = parser.parse_args(argv)
    if config.check:
        config.runs, config.scenes, config.scaling = 1, ["tetra_1"], ["balls_1", "balls_2"]
        config.size, config.threads = "64x64", 2
        config.out = os.path.join(config.out, "check")
    if config.runs < 1:
        parser.error("--runs must be at least 1")
    if not re.fullmatch(r"[1-9]\d*x[1-9]\d*", config.size):
        parser.error("--size must be WxH")
    # The table's scenes need both files, the scaling scenes only the NFF file.
    needed = [os.path.join(config.spd_dir, s + ".nff") for s in config.scenes + config.scaling]
    needed += [os.path.join(config.spd_dir, "pov", s + ".pov") for s in config.scenes]
    for path in needed:
        if not os.path.isfile(path):
            parser.error(f"{path} is missing")
    return config


def check(config, samples, same_bytes):
    """The smoke test's verdict: every number parsed, the same bytes."""
    def keys(job):  # the timed POV-Ray run is silent (-GA): its numbers come from the other
        return ("rss_kib",) if job.renderer == "povray" else ("setup", "trace", "rays", "rss_kib")
    problems = [f"{job.name}: no {key}" for job, runs in samples.items()
                for key in keys(job) if median(runs, key) is None]
    problems += [f"{job.name}: not the bytes of one thread" for job, same in same_bytes.items()
                 if not same]
    for problem in problems:
        print("bench check: " + problem, file=sys.stderr)
    print(f"bench check: {'FAILED' if problems else 'ok'} ({len(samples)} renders; "
          f"{os.path.join(config.out, 'bench.md')})", file=sys.stderr)
    return 1 if problems else 0


def main(argv):
    config = parse_args(argv)
    for program in ("time", "povray"):
        if shutil.which(program) is None:
            sys.exit(f"bench: needs {program}; scripts/install_deps.sh bench installs it")
    for sub in ("img", "logs"):
        os.makedirs(os.path.join(config.out, sub), exist_ok=True)
    started_at = datetime.datetime.now(datetime.timezone.utc)
    load_before = os.getloadavg()[0]  # the machine is shared: how busy it was
    samples, same_bytes = run_rounds(config)
    loads = (load_before, os.getloadavg()[0])

    markdown = "\n".join(report(config, samples, same_bytes, started_at, loads)) + "\n"
    with open(os.path.join(config.out, "bench.md"), "w") as f:
        f.write(markdown)
    with open(os.path.join(config.out, "samples.json"), "w") as f:
        json.dump({"started_utc": started_at.isoformat(), "size": config.size,
                   "samples": {job.name: runs for job, runs in samples.items()},
                   "same_bytes": {job.name: same for job, same in same_bytes.items()}},
                  f, indent=1)
    if config.check:
        return check(config, samples, same_bytes)
    sys.stdout.write(markdown)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
