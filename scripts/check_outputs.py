#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
"""The desktop programs' output files under signals, links and memory limits.

- fxrt and nff2c caught while writing (stopped with SIGSTOP once the temporary
  file exists, so that the signal surely arrives while it does), then sent
  SIGINT, SIGTERM or SIGHUP: each dies of that signal, and neither the
  temporary file nor the output file is left.  The programs are started with
  those signals at their default action (a background job of a non-interactive
  shell would have SIGINT ignored, and the case would test nothing).
- fxrt started with SIGINT ignored keeps it ignored: sent SIGINT while
  writing, it writes the whole image and exits 0.
- -o naming a link into another folder: the temporary file is made in the
  folder of the link's target, and the link stays a link.
- a size the memory limit cannot hold (ulimit -v, ulimit -d) fails at once with
  exit 1, a message that says how much is needed, and nothing written; the same
  for a 70-byte NFF file asking for it.
- --ray-tree-svg holds no second copy of the image: the peak memory stays
  below one and a half images.

FXRT_BIN_DIR names the folder of fxrt and nff2c (default build).  With
--no-memory only the signals and the link (for the sanitized programs of make
asan-tools: ASan's shadow memory cannot be set up under a memory limit, and it
makes the peak memory larger).
"""
import os
import random
import re
import resource
import signal
import subprocess
import sys
import tempfile
import time

BIN = os.environ.get("FXRT_BIN_DIR", "build")
CAUGHT = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
failures = []


def fail(message):
    failures.append(message)
    print("FAIL " + message)


def starter(ignored=(), limits=()):
    """A preexec_fn: the caught signals at their default action except those
    in `ignored`, and the resource limits asked for."""
    def start():
        for s in CAUGHT:
            signal.signal(s, signal.SIG_IGN if s in ignored else signal.SIG_DFL)
        for kind, value in limits:
            resource.setrlimit(kind, (value, value))
    return start


def ignored_signals(pid):
    """The signals the process ignores, from /proc (None where there is none)."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("SigIgn:"):
                    mask = int(line.split()[1], 16)
                    return {s for s in CAUGHT if mask >> (s - 1) & 1}
    except OSError:
        pass
    return None


def temporaries(folder, name):
    return [n for n in os.listdir(folder) if n.startswith(name + ".tmp.")]


def caught_writing(argv, look, ignored=()):
    """Starts the program, waits until look() finds a temporary file, and
    stops the program there.  The process, or None when it finished first."""
    p = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, preexec_fn=starter(ignored))
    deadline = time.monotonic() + 60
    while not look():
        if p.poll() is not None or time.monotonic() > deadline:
            if p.poll() is None:
                p.kill()
            p.wait()
            return None
        time.sleep(0.001)
    os.kill(p.pid, signal.SIGSTOP)
    if not look():  # renamed between the look and the stop
        os.kill(p.pid, signal.SIGCONT)
        p.wait()
        return None
    return p


def stopped_while_writing(argv, folder, look, ignored=()):
    """The program stopped while its temporary file exists, tried up to five
    times in a folder emptied each time (a slow machine may let it finish
    first); None after a failure."""
    for _ in range(5):
        for n in os.listdir(folder):
            os.unlink(os.path.join(folder, n))
        p = caught_writing(argv, look, ignored)
        if p:
            return p
    fail(f"{' '.join(argv)}: never caught with its temporary file (5 tries)")
    return None


def new_folder(tmp, name):
    folder = os.path.join(tmp, name)
    os.mkdir(folder)
    return folder


def check_signals(tmp, program, make_argv, name):
    """make_argv(output path) gives the command line."""
    for s in CAUGHT:
        folder = new_folder(tmp, f"{program}-{s.name}")
        p = stopped_while_writing(make_argv(os.path.join(folder, name)), folder, lambda: temporaries(folder, name))
        if not p:
            continue
        ignored = ignored_signals(p.pid)
        if ignored:
            fail(f"{program}: started with {sorted(ignored)} ignored: the case would test nothing")
        size = sum(os.path.getsize(os.path.join(folder, n)) for n in temporaries(folder, name))
        os.kill(p.pid, s)
        os.kill(p.pid, signal.SIGCONT)
        p.wait(timeout=60)
        err = p.stderr.read().decode(errors="replace")
        left = sorted(os.listdir(folder))
        if p.returncode != -s:
            shell = 128 - p.returncode if p.returncode < 0 else p.returncode
            fail(f"{program} {s.name} while writing: a shell's status {shell}, not {128 + s} (death by the "
                 f"signal): {err}")
        elif left:
            fail(f"{program} {s.name} while writing ({size} bytes written): left {left}")
        else:
            print(f"ok   {program}: {s.name} with {size} bytes in the temporary file: died of it "
                  f"(a shell's {128 + s}), nothing left")


def check_ignored_sigint(tmp, make_argv, width, height):
    folder = new_folder(tmp, "ignored")
    output = os.path.join(folder, "w.ppm")
    p = stopped_while_writing(make_argv(output), folder, lambda: temporaries(folder, "w.ppm"),
                              ignored=(signal.SIGINT,))
    if not p:
        return
    if ignored_signals(p.pid) not in (None, {signal.SIGINT}):
        fail(f"fxrt started with SIGINT ignored ignores {ignored_signals(p.pid)}")
    os.kill(p.pid, signal.SIGINT)
    os.kill(p.pid, signal.SIGCONT)
    p.wait(timeout=60)
    err = p.stderr.read().decode(errors="replace")
    if p.returncode != 0 or sorted(os.listdir(folder)) != ["w.ppm"]:
        fail(f"fxrt with SIGINT ignored, sent SIGINT: status {p.returncode}, files {sorted(os.listdir(folder))}: {err}")
        return
    with open(output, "rb") as f:
        head = f.read(32)
    m = re.match(rb"P3\n(\d+) (\d+)\n255\n", head)
    if not m or (int(m.group(1)), int(m.group(2))) != (width, height):
        fail(f"fxrt with SIGINT ignored wrote {head!r}, not a {width}x{height} P3 image")
        return
    print("ok   fxrt: SIGINT ignored at the start stays ignored: the whole image written, exit 0")


def check_link_into_another_folder(tmp, make_argv):
    here, there = new_folder(tmp, "link-here"), new_folder(tmp, "link-there")
    link, target = os.path.join(here, "image.ppm"), os.path.join(there, "target.ppm")
    beside_link = lambda: [n for n in os.listdir(here) if n != "image.ppm"]
    for _ in range(5):
        for n in os.listdir(there):
            os.unlink(os.path.join(there, n))
        for n in os.listdir(here):
            os.unlink(os.path.join(here, n))
        with open(target, "w") as f:
            f.write("old\n")
        os.symlink("../link-there/target.ppm", link)
        p = caught_writing(make_argv(link), lambda: temporaries(there, "target.ppm") + beside_link())
        if p:
            break
    else:
        fail("-o LINK: never caught with a temporary file (5 tries)")
        return
    wrong = beside_link()
    os.kill(p.pid, signal.SIGCONT)
    p.wait(timeout=60)
    err = p.stderr.read().decode(errors="replace")
    if wrong:
        fail(f"-o LINK: a temporary file beside the link, not beside its target: {wrong}")
    elif p.returncode != 0:
        fail(f"-o LINK: status {p.returncode}: {err}")
    elif not os.path.islink(link) or os.readlink(link) != "../link-there/target.ppm":
        fail("-o LINK: the link was replaced")
    elif sorted(os.listdir(there)) != ["target.ppm"] or os.path.getsize(target) < 2048 * 2048 * 6:
        fail(f"-o LINK: the target's folder holds {sorted(os.listdir(there))}, the target {os.path.getsize(target)} "
             "bytes")
    else:
        print("ok   fxrt -o LINK: the temporary file in the target's folder, the link kept, the target written")


def run_limited(argv, limits):
    start = time.monotonic()
    p = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, preexec_fn=starter(limits=limits),
                       timeout=120)
    return p.returncode, p.stderr.decode(errors="replace"), time.monotonic() - start


def check_memory(tmp):
    huge = os.path.join(tmp, "huge.nff")
    with open(huge, "w") as f:
        f.write("v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 40\nresolution 16384 16384\ns 0 0 0 1\n")
    out = os.path.join(tmp, "huge.ppm")
    limit = 256 << 20
    cases = [("--size 16384x16384, ulimit -v", [f"{BIN}/fxrt", "--size", "16384x16384", "-o", out],
              resource.RLIMIT_AS, "the address space limit \\(ulimit -v\\)"),
             (f"a {os.path.getsize(huge)}-byte NFF file, ulimit -d", [f"{BIN}/fxrt", huge, "-o", out],
              resource.RLIMIT_DATA, "the data size limit \\(ulimit -d\\)")]
    for what, argv, kind, says in cases:
        status, err, seconds = run_limited(argv, [(kind, limit)])
        m = re.search(r"a 16384x16384 image needs (\d+) MiB of memory, more than " + says + r" of (\d+) MiB", err)
        if status != 1 or not m:
            fail(f"{what}: status {status}, not 1 with the memory needed: {err}")
        elif int(m.group(1)) < 768 or int(m.group(2)) != limit >> 20:
            fail(f"{what}: says {m.group(0)}: the image alone is 768 MiB, the limit {limit >> 20} MiB")
        elif seconds > 5 or os.path.exists(out) or temporaries(tmp, "huge.ppm"):
            fail(f"{what}: {seconds:.1f} s, files left: {os.path.exists(out)} {temporaries(tmp, 'huge.ppm')}")
        else:
            print(f"ok   {what} {limit >> 20} MiB: exit 1 in {seconds:.2f} s, '{m.group(0)}', nothing written")


def check_svg_memory(tmp, nff):
    """The SVG of the ray tree holds the image; encoded as it is written, it
    needs no second copy: peak memory below 1.5 images (a copy would make it 2)."""
    w = h = 2048
    out, svg = os.path.join(tmp, "svg.ppm"), os.path.join(tmp, "svg.svg")
    p = subprocess.Popen([f"{BIN}/fxrt", nff, "--size", f"{w}x{h}", "--ray-tree", "1,1", "--ray-tree-svg", svg,
                          "-o", out], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    peak = usage.ru_maxrss * 1024  # kilobytes on Linux
    image = 3 * w * h
    if p.returncode != 0:
        fail(f"--ray-tree-svg at {w}x{h}: status {p.returncode}: {p.stderr.read().decode(errors='replace')}")
    elif peak >= image * 3 // 2:
        fail(f"--ray-tree-svg at {w}x{h}: peak memory {peak >> 20} MiB for a {image >> 20} MiB image")
    else:
        print(f"ok   --ray-tree-svg at {w}x{h}: peak memory {peak / 2**20:.1f} MiB for a {image / 2**20:.0f} MiB image")
    for f in (out, svg):
        if os.path.exists(f):
            os.unlink(f)


def main():
    for program in ("fxrt", "nff2c"):
        if not os.access(f"{BIN}/{program}", os.X_OK):
            print(f"check_outputs: no {BIN}/{program} (make tools)")
            return 1
    with tempfile.TemporaryDirectory(prefix="fxrt-outputs-") as tmp:
        # a background and a sphere behind the camera: fast to render, large to write
        nff = os.path.join(tmp, "background.nff")
        with open(nff, "w") as f:
            f.write("v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 40\nb 0.2 0.3 0.4\ns 0 0 50 1\n")
        # many spheres: nff2c writes their tables and tree for a while
        spheres = os.path.join(tmp, "spheres.nff")
        r = random.Random(1)
        with open(spheres, "w") as f:
            f.write("v\nfrom 0 0 50\nat 0 0 0\nup 0 1 0\nangle 40\nl 10 10 10\nf 1 0.5 0.2 0.8 0.2 20 0 1\n")
            for _ in range(60000):
                f.write(f"s {r.uniform(-20, 20):.3f} {r.uniform(-20, 20):.3f} {r.uniform(-20, 20):.3f} 0.1\n")
        fxrt = lambda out: [f"{BIN}/fxrt", nff, "--size", "2048x2048", "--format", "p3", "--threads", "2", "-o", out]
        check_signals(tmp, "fxrt", fxrt, "w.ppm")
        check_signals(tmp, "nff2c", lambda out: [f"{BIN}/nff2c", spheres, "-o", out], "spheres.c")
        check_ignored_sigint(tmp, fxrt, 2048, 2048)
        check_link_into_another_folder(tmp, fxrt)
        if "--no-memory" not in sys.argv[1:]:
            check_memory(tmp)
            check_svg_memory(tmp, nff)
    if failures:
        print(f"check_outputs: {len(failures)} failed")
        return 1
    print(f"check_outputs: {BIN}: signals while writing, ignored SIGINT, -o through a link"
          f"{'' if '--no-memory' in sys.argv[1:] else ', memory limits'}: all as they should be")
    return 0


if __name__ == "__main__":
    sys.exit(main())
