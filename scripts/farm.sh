#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# farm.sh - renders one image with fxrt as N bands of rows (fxrt --bands N
# --band K), run as jobs of GNU parallel on this machine or on others
# (--sshlogin, --slf), and joins them: the image's header once, then the
# bands' rows in order.  Each band streams to standard output (-o -), which
# parallel brings back to this machine into a file of the band's, so the hosts
# need fxrt and the scene, nothing else, and no shared folder.  The image is
# written to a temporary file next to OUT and renamed into place only when every
# band was rendered and joined: a failed band leaves no OUT.  With --frames N
# it renders a film's frames instead (fxrt --frames N --frame K), a job a frame,
# each into its numbered file on the host that renders it.  See docs/FARM.md.
# Exit status: 0 done, 1 a band or the join failed, 2 usage error.
set -u

program=farm.sh

usage() {
    cat <<'EOF'
usage: farm.sh [--jobs J] [--sshlogin LOGIN]... [--slf FILE] [--fxrt PATH]
               [--basefile FILE]... --bands N -o OUT -- [FXRT_ARGS...]
       farm.sh --join DIR --bands N -o OUT
       farm.sh [--jobs J] [--sshlogin LOGIN]... [--slf FILE] [--fxrt PATH]
               [--basefile FILE]... --frames N -o PATTERN -- [FXRT_ARGS...]
Renders the image of `fxrt FXRT_ARGS` as N bands of rows of about equal cost
(fxrt --bands N --band K, K = 1..N) with GNU parallel, and joins them into OUT
('-' for standard output), byte for byte the image one fxrt process writes.
With --join, renders nothing: joins DIR/band_1.ppm ... DIR/band_N.ppm, the
bands another job runner rendered (e.g. a Slurm job array).
With --frames, renders the N frames of the film of `fxrt FXRT_ARGS --frames N`
(fxrt --frame K, K = 1..N), each into PATTERN's file (one %d, the frame's
number), the bytes one fxrt process writes; on other hosts PATTERN must be in
a folder they share with this machine.

  --bands N          the number of bands (jobs), 1 to the image's rows
  --frames N         the number of frames of a film (jobs)
  -o OUT             the joined image (with --frames: the files' pattern)
  --jobs J           jobs at once on each host (parallel's --jobs; default:
                     one a CPU core)
  --sshlogin LOGIN   a host for parallel's jobs, e.g. 8/user@host (8 jobs
                     there) or ':' for this machine; may be repeated
  --slf FILE         the hosts listed in FILE (parallel's --sshloginfile)
  --basefile FILE    copy FILE (e.g. an NFF scene) to each host first, to
                     the same path relative to the remote home folder
  --fxrt PATH        the fxrt program on every host (default: fxrt on PATH)
  --join DIR         join the bands in DIR (band_K.ppm) instead of rendering
  --help, -h         this text
FXRT_ARGS are fxrt's options without -o, --rows, --bands, --band,
--print-bands, --frames and --frame, which farm.sh gives.
EOF
}

fail_usage() {
    echo "$program: $*" >&2
    echo "(try '$program --help')" >&2
    exit 2
}

jobs=""
fxrt=fxrt
out=""
mode=""
count=""
join_dir=""
parallel_args=()
while [ $# -gt 0 ]; do
    case $1 in
    --help | -h)
        usage
        exit 0
        ;;
    --) shift; break ;;
    --jobs | --sshlogin | --slf | --basefile | --fxrt | --join | --bands | -o)
        [ $# -ge 2 ] || fail_usage "$1 needs a value"
        case $1 in
        --jobs) jobs=$2 ;;
        --sshlogin) parallel_args+=(--sshlogin "$2") ;;
        --slf) parallel_args+=(--slf "$2") ;;
        --basefile) parallel_args+=(--basefile "$2") ;;
        --fxrt) fxrt=$2 ;;
        --join) join_dir=$2 ;;
        --bands) mode=bands count=$2 ;;
        -o) out=$2 ;;
        esac
        shift 2
        ;;
    --frames)
        [ $# -ge 2 ] || fail_usage "$1 needs a value"
        mode=frames count=$2
        shift 2
        ;;
    *) fail_usage "unknown option '$1' (fxrt's options follow --)" ;;
    esac
done
fxrt_args=("$@")

[ -n "$mode" ] || fail_usage "give --bands N or --frames N"
[ -n "$out" ] || fail_usage "give the joined image's file: -o OUT"
case $count in
'' | *[!0-9]* | 0*) fail_usage "--$mode needs a whole number from 1, not '$count'" ;;
esac
[ "$mode" = bands ] || [ -z "$join_dir" ] || fail_usage "--join is for --bands"
case $mode:$out in
frames:*.y4m) fail_usage "--frames writes a file a frame (-o with one %d); one .y4m stream is one process's: fxrt --frames N -o $out" ;;
esac
case $jobs in
*[!0-9]* | 0*) fail_usage "--jobs needs a whole number from 1, not '$jobs'" ;;
esac
for a in "${fxrt_args[@]}"; do
    case $a in
    -o | -o=* | --rows | --rows=* | --bands | --bands=* | --band | --band=* | --print-bands | \
        --frames | --frames=* | --frame | --frame=*)
        fail_usage "farm.sh gives fxrt $a itself: leave it out of FXRT_ARGS" ;;
    esac
done
if [ -z "$join_dir" ] && ! parallel --version 2>/dev/null | grep -q 'GNU parallel'; then
    echo "$program: needs GNU parallel (Debian's package parallel)" >&2
    exit 1
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/farm.XXXXXX") || exit 1
partial=""
band_dir=${join_dir:-$tmp} # where band K's image is, as band_K.ppm
trap 'rm -rf "$tmp"; [ -z "$partial" ] || rm -f "$partial"' EXIT
trap 'exit 1' HUP INT TERM

# ---- rendering: a job a band ----

# The failed jobs of the job log, with what they wrote on standard error.
report_failures() {
    local seq host exitval signal
    # the job log's columns: Seq Host Starttime JobRuntime Send Receive Exitval Signal Command
    while IFS=$'\t' read -r seq host _ _ _ _ exitval signal _; do
        [ "$seq" = Seq ] && continue
        [ "$host" != : ] || host="this machine"
        if [ "$exitval" != 0 ] || [ "$signal" != 0 ]; then
            if [ "$signal" != 0 ]; then
                echo "$program: ${mode%s} $seq of $count stopped by signal $signal on $host" >&2
            else
                echo "$program: ${mode%s} $seq of $count failed (exit status $exitval) on $host" >&2
            fi
            if [ -s "$tmp/band_$seq.ppm.err" ]; then
                sed 's/^/    /' "$tmp/band_$seq.ppm.err" >&2
            fi
        fi
    done <"$tmp/jobs"
}

# A job for each of 1..count: fxrt FXRT_ARGS with the job's own options (the
# arguments, {} standing for the job's number); what a job writes on standard
# output goes to $tmp/band_K.ppm.  The message if one fails, then 1.
run_jobs() {
    local failure=$1
    local -a numbers
    shift
    mapfile -t numbers < <(seq 1 "$count")
    [ -z "$jobs" ] || parallel_args+=(--jobs "$jobs")
    # -q: FXRT_ARGS reach fxrt as given, spaces and all, on remote hosts too
    if ! parallel --will-cite --halt now,fail=1 "${parallel_args[@]}" --joblog "$tmp/jobs" \
        --results "$tmp/band_{}.ppm" -q "$fxrt" "${fxrt_args[@]}" --no-progress "$@" ::: "${numbers[@]}"; then
        [ -f "$tmp/jobs" ] && report_failures
        echo "$program: $failure" >&2
        return 1
    fi
}

# A band a job, each to standard output; a frame a job, each into its own file.
render_bands() { run_jobs "not every band was rendered: $out not written" --bands "$count" --band '{}' -o -; }
render_frames() { run_jobs "not every frame was rendered" --frames "$count" --frame '{}' -o "$out"; }

# ---- joining ----

# The header of a band's file: its magic number, width, height and the number
# of bytes of the header (P4, the 1-bit PBM, has no maximum value line).
read_header() {
    local file=$1 lines=3 magic size maxval
    {
        read -r magic
        read -r size
    } <"$file" || return 1
    case $magic in
    P1 | P4) lines=2 ;;
    P2 | P3 | P5 | P6) ;;
    *) return 1 ;;
    esac
    if [ $lines = 3 ]; then maxval=$(sed -n 3p "$file"); else maxval=""; fi
    band_magic=$magic
    band_width=${size% *}
    band_height=${size#* }
    band_maxval=$maxval
    band_header_bytes=$(head -n $lines "$file" | wc -c)
}

# The header of the whole image, then every band's rows.
write_joined() {
    local k
    printf '%s\n%s %s\n' "$1" "$2" "$3" || return 1
    [ -z "$4" ] || printf '%s\n' "$4" || return 1
    for k in $(seq 1 "$count"); do
        read_header "$band_dir/band_$k.ppm" && tail -c +$((band_header_bytes + 1)) "$band_dir/band_$k.ppm" || return 1
    done
}

join_bands() {
    local k file magic="" width="" maxval="" height=0 target
    for k in $(seq 1 "$count"); do
        file="$band_dir/band_$k.ppm"
        if [ ! -f "$file" ]; then
            echo "$program: band $k's image $file is missing: $out not written" >&2
            return 1
        fi
        if ! read_header "$file"; then
            echo "$program: band $k's output is not a PPM/PGM/PBM image: $out not written" >&2
            return 1
        fi
        if [ "$k" = 1 ]; then
            magic=$band_magic width=$band_width maxval=$band_maxval
        elif [ "$band_magic $band_width $band_maxval" != "$magic $width $maxval" ]; then
            echo "$program: band $k is a $band_magic ${band_width} wide, band 1 a $magic $width wide: $out not written" >&2
            return 1
        fi
        height=$((height + band_height))
    done
    if [ "$out" = - ]; then
        target=/dev/stdout
    else
        partial=$(mktemp "$(dirname -- "$out")/.farm.XXXXXX") || return 1
        target=$partial
    fi
    write_joined "$magic" "$width" "$height" "$maxval" >"$target" || {
        echo "$program: cannot write $out" >&2
        return 1
    }
    if [ -n "$partial" ]; then
        # the permissions a new file gets (mktemp's are the owner's only)
        if ! chmod "$(printf '%o' $((0666 & ~$(umask))))" "$partial" || ! mv -f -- "$partial" "$out"; then
            echo "$program: cannot write $out" >&2
            return 1
        fi
        partial=""
    fi
}

case $mode in
bands)
    [ -n "$join_dir" ] || render_bands || exit 1
    join_bands || exit 1
    ;;
frames)
    render_frames || exit 1
    ;;
esac
exit 0
