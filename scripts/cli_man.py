#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 the fxrt authors
"""The man page fxrt(1), in troff (the man macros), from docs/CLI.md's section
"## fxrt": its "### NAME", "### SYNOPSIS" ... become the page's sections, so the
page says what the document says.  The document's markdown is a small part of
the language: paragraphs, "- " lists (an item's further lines indented), ```
blocks, `code` (bold on the page) and [text](link) (the text only).

    scripts/cli_man.py VERSION [docs/CLI.md] >fxrt.1
"""
import re
import sys


def section(text, title):
    """the lines of the '## title' section, up to the next '## ' heading"""
    lines = text.splitlines()
    start = lines.index("## " + title) + 1
    end = next((i for i in range(start, len(lines)) if lines[i].startswith("## ")), len(lines))
    return lines[start:end]


def escape(text):
    """plain text as troff text: backslashes, and a line's leading . or '"""
    text = text.replace("\\", "\\e")
    return "\\&" + text if text[:1] in (".", "'") else text


def inline(text):
    """one paragraph's markdown as troff text: code bold, links as their text"""
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    parts = re.split(r"(`[^`]*`)", text)
    out = []
    for part in parts:
        if part.startswith("`") and part.endswith("`") and len(part) > 1:
            out.append("\\fB" + escape(part[1:-1]).replace("-", "\\-") + "\\fR")
        else:
            out.append(escape(part))
    return "".join(out)


def name_line(paragraph):
    """NAME's one line: the names plain, then \\- and what the program does"""
    names, _, what = paragraph.partition(" - ")
    return names.replace("`", "").replace("-", "\\-") + " \\- " + inline(what)


def page(lines, version):
    out = ['.TH FXRT 1 "" "fxrt %s" "User Commands"' % version]
    heading, block, code = None, [], None

    def flush():
        if not block:
            return
        text = " ".join(line.strip() for line in block)
        if heading == "NAME":
            out.append(name_line(text))
        elif block[0].startswith("- "):
            out.extend([".IP \\(bu 2", inline(text[2:])])
        else:
            out.extend([".PP", inline(text)])
        block.clear()

    for line in lines:
        if code is not None:
            if line.startswith("```"):
                out.extend([".PP", ".nf", ".RS 4"] + code + [".RE", ".fi"])
                code = None
            else:
                code.append(escape(line).replace("-", "\\-"))
        elif line.startswith("```"):
            flush()
            code = []
        elif line.startswith("### "):
            flush()
            heading = line[4:].strip()
            out.append(".SH " + heading)
        elif not line.strip():
            flush()
        elif line.startswith("- "):
            flush()
            block.append(line)
        elif heading is not None:
            block.append(line)
    flush()
    return "\n".join(out) + "\n"


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit("usage: cli_man.py VERSION [docs/CLI.md]")
    path = sys.argv[2] if len(sys.argv) == 3 else "docs/CLI.md"
    with open(path, encoding="utf-8") as f:
        sys.stdout.write(page(section(f.read(), "fxrt"), sys.argv[1]))


main()
