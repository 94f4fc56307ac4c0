#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
# The documentation keeps its promises:
# - README.md is at most 250 lines;
# - every relative link and picture in README.md, docs/*.md, scenes/README.md and
#   any ports/**/*.md leads to a file that exists, and a #section to a heading of it;
# - no commit hash in README.md, scenes/README.md or ports/, and in docs/ only in the
#   "measured at" line of a table in BENCHMARKS.md or BOARDS.md (a line with a date
#   and "commit HASH", as make bench, bench-boards and bench-kernels print it);
# - every option of include/fxrt_options.h (an FXRT_* macro defined there under
#   #if !defined or #ifndef) appears in docs/OPTIONS.md;
# - every long option that `fxrt --help` and `nff2c --help` list appears in docs/CLI.md.
# FXRT_BIN_DIR names the programs' folder (default build).
set -eu
cd "$(dirname "$0")/.."
bin=${FXRT_BIN_DIR:-build}
for p in fxrt nff2c; do
    [ -x "$bin/$p" ] || { echo "no $bin/$p (make tools)" >&2; exit 1; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin/fxrt" --help >"$tmp/fxrt.help"
"$bin/nff2c" --help >"$tmp/nff2c.help"
python3 - "$tmp/fxrt.help" "$tmp/nff2c.help" <<'EOF'
import glob
import os
import re
import sys

bad = []

def text_of(path):
    with open(path, encoding="utf-8") as f:
        return f.read()

def prose(text):
    """The lines of a markdown text outside ``` blocks, with `code spans` blanked."""
    out, fenced = [], False
    for line in text.split("\n"):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            out.append("")
            continue
        out.append("" if fenced else re.sub(r"`[^`]*`", "``", line))
    return out

def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, blanks to -."""
    h = re.sub(r"`", "", heading.strip().lower())
    h = re.sub(r"[^\w\- ]", "", h)
    return h.replace(" ", "-")

def anchors(path):
    return {slug(m.group(1)) for line in prose(text_of(path))
            for m in [re.match(r"#{1,6}\s+(.*)", line)] if m}

readme_lines = text_of("README.md").count("\n")
if readme_lines > 250:
    bad.append("README.md has %d lines, more than 250" % readme_lines)

docs = sorted(glob.glob("docs/*.md"))
others = ["README.md", "scenes/README.md"] + sorted(glob.glob("ports/**/*.md", recursive=True))
checked = [p for p in others if os.path.exists(p)] + docs

# links: [text](target), <img src="target">, <a href="target">
link = re.compile(r"\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)|(?:src|href)=\"([^\"]+)\"")
for path in checked:
    for number, line in enumerate(prose(text_of(path)), 1):
        for m in link.finditer(line):
            target = m.group(1) or m.group(2)
            if re.match(r"[a-z]+:", target):  # http:, https:, mailto:
                continue
            file_part, _, anchor = target.partition("#")
            where = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
            if not os.path.isfile(where):
                bad.append("%s:%d: the link %s leads to no file" % (path, number, target))
            elif anchor and where.endswith(".md") and anchor not in anchors(where):
                bad.append("%s:%d: the link %s: %s has no heading #%s" % (path, number, target, where, anchor))

# commit hashes: 7 to 40 hex digits with at least one digit and one letter
hash_re = re.compile(r"(?<![0-9A-Za-z_])(?=[0-9a-f]*[a-f])(?=[0-9a-f]*[0-9])[0-9a-f]{7,40}(?![0-9A-Za-z_])")
measured = re.compile(r"\b\d{4}-\d{2}-\d{2}\b.*\bcommit [0-9a-f]{7,40}(-dirty)?\b")
for path in checked:
    allowed = path in ("docs/BENCHMARKS.md", "docs/BOARDS.md")
    for number, line in enumerate(text_of(path).split("\n"), 1):
        found = hash_re.findall(line)
        if found and not (allowed and measured.search(line)):
            bad.append("%s:%d: a commit hash (%s) outside a table's 'measured at' line"
                       % (path, number, ", ".join(found)))

options_doc = text_of("docs/OPTIONS.md")
options = re.findall(r"^\s*#\s*(?:if\s+!\s*defined\s*\(\s*|ifndef\s+)(FXRT_\w+)",
                     text_of("include/fxrt_options.h"), re.M)
options = [o for o in options if o != "FXRT_OPTIONS_H"]
if not options:
    bad.append("include/fxrt_options.h: no option found")
for o in options:
    if not re.search(r"(?<!\w)%s(?!\w)" % o, options_doc):
        bad.append("docs/OPTIONS.md does not name the option %s of include/fxrt_options.h" % o)

cli_doc = text_of("docs/CLI.md")
for help_path in sys.argv[1:]:
    program = os.path.basename(help_path).split(".")[0]
    flags = sorted(set(re.findall(r"(?<![\w-])--[a-z][a-z0-9-]*", text_of(help_path))))
    if not flags:
        bad.append("%s --help lists no long option" % program)
    for flag in flags:
        if not re.search(r"(?<![\w-])%s(?![\w-])" % re.escape(flag), cli_doc):
            bad.append("docs/CLI.md does not describe %s's option %s" % (program, flag))

for b in bad:
    print("check_docs: " + b, file=sys.stderr)
if bad:
    sys.exit(1)
print("check_docs: README.md %d lines; links of %d files lead somewhere; no stray commit hash; "
      "%d options in docs/OPTIONS.md; every --help option in docs/CLI.md"
      % (readme_lines, len(checked), len(options)))
EOF
