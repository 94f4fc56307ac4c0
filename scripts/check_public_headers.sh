#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The public surface: include/ holds the API and nothing else.  Fails when
#  - a name with the internal prefix fxrt__ (or FXRT__) appears in include/: the
#    library's internals are declared in headers of src/;
#  - an fx__ (or FX__) name is declared or defined outside a block marked
#      /* ---- implementation of the inline functions below: not part of the API, may change ---- */
#      /* ---- end of the implementation ---- */
#    (the helpers the bodies of fxrt_real.h's and fxrt_vec.h's inline functions
#    call; the bodies may use them, nothing else declares them);
#  - a header of include/ includes a header that is not in include/ (a src/
#    one) or a system header beyond the C99 ones the API needs, or declares a
#    struct ahead (`struct fxrt_ray;`) instead of including its one definition;
#  - a header of src/ has the name of one of include/ (-Iinclude -Isrc would
#    pick one of them by the order of the flags);
#  - fxrt.h does not include every public header (but fxrt_builtin.h, the
#    built-in scenes, which it must not include);
#  - a public header does not compile on its own (with -Iinclude only, included
#    twice), as C99 with the project's strict warnings and as C++17, in each
#    number type and in the configurations whose branches differ.
# CC and CXX choose the compilers (gcc and g++ by default).
#   check_public_headers.sh             the checks
#   check_public_headers.sh --quick     the same, compiling the default configuration only
#   check_public_headers.sh --self-test each kind of fault above, put into a copy of
#                                       the project, must make the checks fail
set -u
cd "$(dirname "$0")/.."
cc=${CC:-gcc}
cxx=${CXX:-g++}
fail=0

if [ "${1:-}" = --self-test ]; then
    tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
    fault() { # what is wrong, the message it must give, a command run in the copy
        local what=$1 want=$2 out; shift 2
        rm -rf "$tmp/p"; mkdir "$tmp/p"
        cp -r Makefile mk include src scripts "$tmp/p/"
        (cd "$tmp/p" && "$@") || { echo "self-test: could not make the fault: $what"; fail=1; return; }
        if out=$("$tmp/p/scripts/check_public_headers.sh" --quick 2>&1); then
            echo "not caught: $what"; fail=1
        elif ! grep -q -- "$want" <<<"$out"; then
            echo "caught without '$want': $what"; echo "$out" | head -n 5; fail=1
        else
            echo "caught: $what"
        fi
    }
    add() { # file, line: appends the line before the header's closing #endif
        python3 -c 'import sys; p, l = sys.argv[1], sys.argv[2]; s = open(p).read(); i = s.rindex("#endif"); open(p, "w").write(s[:i] + l + "\n" + s[i:])' "$1" "$2"
    }
    fault "an fxrt__ declaration in include/" "internal name fxrt__oops" \
        add include/fxrt_scene.h 'int fxrt__oops(void);'
    fault "an fx__ helper outside the implementation blocks" "fx__oops declared outside" \
        add include/fxrt_vec.h 'FX_INLINE int fx__oops(void) { return 0; }'
    fault "an FX__ macro outside the implementation blocks" "FX__OOPS declared outside" \
        add include/fxrt_real.h '#define FX__OOPS 1'
    fault "a public header including a src/ header" 'includes "fx_internal.h"' \
        add include/fxrt_ray.h '#include "fx_internal.h"'
    fault "a struct declared ahead" "a declaration ahead" \
        add include/fxrt_scene.h 'struct fxrt_ray;'
    fault "fxrt.h without a public header" "does not include fxrt_nff.h" \
        sed -i '/#include "fxrt_nff.h"/d' include/fxrt.h
    fault "fxrt.h including the built-in scenes" "includes fxrt_builtin.h" \
        add include/fxrt.h '#include "fxrt_builtin.h"'
    fault "a src/ header with a public header's name" "src/fxrt_ray.h: has the name" \
        cp include/fxrt_ray.h src/fxrt_ray.h
    fault "a public header that needs another included first" "does not compile on its own as C99" \
        sed -i 's/#include "fxrt_vec.h"//' include/fxrt_ray.h
    fault "a public header that is C but not C++" "does not compile on its own as C++17" \
        add include/fxrt_ray.h 'static inline int fxrt_ray_oops(void) { int new = 0; return new; }'
    [ "$fail" -eq 0 ] && echo "self-test: every fault was caught"
    exit "$fail"
fi
quick=0
[ "${1:-}" = --quick ] && quick=1

python3 - <<'EOF' || fail=1
import glob, os, re, sys

BEGIN = '/* ---- implementation of the inline functions below: not part of the API, may change ---- */'
END = '/* ---- end of the implementation ---- */'
STD = {'stddef.h', 'stdint.h', 'float.h', 'math.h'}
bad = []
public = sorted(os.path.basename(p) for p in glob.glob('include/*.h'))

def strip_comments(text):
    """The text with every comment blanked, its newlines kept."""
    def blank(m):
        return re.sub(r'[^\n]', ' ', m.group(0))
    return re.sub(r'/\*.*?\*/|//[^\n]*', blank, text, flags=re.S)

for name in public:
    path = 'include/' + name
    raw = open(path).read()
    for m in re.finditer(r'fxrt__\w*', raw, re.I):
        line = raw.count('\n', 0, m.start()) + 1
        bad.append('%s:%d: internal name %s in a public header' % (path, line, m.group(0)))
    lines = raw.split('\n')
    inside = [False] * len(lines)
    state = False
    for i, l in enumerate(lines):
        s = l.strip()
        if s == BEGIN:
            if state:
                bad.append('%s:%d: implementation block opened twice' % (path, i + 1))
            state = True
        elif s == END:
            if not state:
                bad.append('%s:%d: implementation block closed but not open' % (path, i + 1))
            state = False
        elif 'implementation' in s and s.startswith('/* ----'):
            bad.append('%s:%d: a marker unlike the two of the rule: %s' % (path, i + 1, s))
        inside[i] = state
    if state:
        bad.append('%s: implementation block not closed' % path)
    code = strip_comments(raw).split('\n')
    for i, l in enumerate(code):
        if not l.strip():
            continue
        m = re.match(r'\s*#\s*include\s*(["<])([^">]+)[">]', l)
        if m:
            inc = m.group(2)
            if m.group(1) == '"' and inc not in public:
                bad.append('%s:%d: includes "%s", which is not a public header' % (path, i + 1, inc))
            if m.group(1) == '<' and inc not in STD:
                bad.append('%s:%d: includes <%s>, beyond the C99 headers of the API' % (path, i + 1, inc))
        if re.match(r'\s*(typedef\s+)?(struct|union|enum)\s+\w+\s*;', l):
            bad.append('%s:%d: a declaration ahead; include the header of the type: %s' % (path, i + 1, l.strip()))
        if inside[i]:
            continue
        declared = None
        m = re.match(r'\s*#\s*define\s+(\w+)', l)
        if m:
            declared = m.group(1)
        elif not l[0].isspace() and not l.startswith('#'):
            # a declaration or definition starts at the margin: its name is the
            # identifier before its first '(' (or the last one of a line without)
            head = l.split('(', 1)[0]
            ids = re.findall(r'[A-Za-z_]\w*', head)
            declared = ids[-1] if ids else None
        if declared and re.match(r'(fx|FX)__', declared):
            bad.append('%s:%d: %s declared outside the implementation blocks' % (path, i + 1, declared))

for p in sorted(glob.glob('src/**/*.h', recursive=True)):
    if os.path.basename(p) in public:
        bad.append('%s: has the name of a public header' % p)

umbrella = re.findall(r'#\s*include\s*"([^"]+)"', strip_comments(open('include/fxrt.h').read()))
for name in public:
    if name in ('fxrt.h', 'fxrt_builtin.h'):
        continue
    if name not in umbrella:
        bad.append('include/fxrt.h: does not include %s' % name)
    if ('  ' + name) not in open('include/fxrt.h').read():
        bad.append('include/fxrt.h: its index does not name %s' % name)
if 'fxrt_builtin.h' in umbrella:
    bad.append('include/fxrt.h: includes fxrt_builtin.h, the built-in scenes, not the library')

for b in bad:
    print(b)
print('%d public headers, %d faults of the text' % (len(public), len(bad)))
sys.exit(1 if bad else 0)
EOF

warnings=$(make --no-print-directory -s print-warnings)
cxx_warnings="-std=c++17 -pedantic -Wall -Wextra -Werror -Wshadow -Wundef"
# the number types, and the options whose branches in the headers differ
configs=("-DFXRT_NUMBER=0"
    "-DFXRT_NUMBER=1"
    "-DFXRT_NUMBER=2"
    "-DFXRT_NUMBER=0 -DFXRT_MUL_SPLIT=1 -DFXRT_FORCE_INLINE=0 -DFXRT_DIV_WIDE=0"
    "-DFXRT_NUMBER=0 -DFXRT_MUL_SPLIT=1 -DFXRT_FORCE_INLINE=1"
    "-DFXRT_NUMBER=1 -DFXRT_MUL_SPLIT=1 -DFXRT_FORCE_INLINE=0"
    "-DFXRT_NUMBER=0 -DFXRT_DISPERSION=0 -DFXRT_RAY_TREE=0 -DFXRT_STATS=0")
[ "$quick" -eq 1 ] && configs=("${configs[0]}")
n=0
for h in include/*.h; do
    name=$(basename "$h")
    src=$(printf '#include "%s"\n#include "%s"\n' "$name" "$name")
    for cfg in "${configs[@]}"; do
        # shellcheck disable=SC2086 # the flags are words
        if ! out=$($cc $warnings $cfg -Iinclude -fsyntax-only -x c - <<<"$src" 2>&1); then
            echo "$name does not compile on its own as C99 ($cc $cfg):"; echo "$out" | head -n 5; fail=1
        fi
        # shellcheck disable=SC2086
        if ! out=$($cxx $cxx_warnings $cfg -Iinclude -fsyntax-only -x c++ - <<<"$src" 2>&1); then
            echo "$name does not compile on its own as C++17 ($cxx $cfg):"; echo "$out" | head -n 5; fail=1
        fi
        n=$((n + 2))
    done
done
echo "$n compilations of a public header on its own"
[ "$fail" -eq 0 ] && echo "the public headers keep the rules"
exit "$fail"
