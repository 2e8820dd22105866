#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Generates Lucerna's man pages from docs/ so that they cannot drift from the docs.

One source: docs/cli.md gives lucerna(1) (its introduction and the sections that are not a
command) and one page per `## \\`lucerna CMD\\`` section (lucerna-CMD(1)); docs/scene-format.md
gives lucerna-scene(5). A command added to cli.md as such a section gets its page by
itself (add it to LC_MAN_PAGES in cmake/install.cmake to install it).

    scripts/gen-man.py --docs docs --version 0.1.0 --out build/man

The Markdown understood is what docs/ use: headings, paragraphs, indented and fenced code
blocks, tables, - and 1. lists, `code`, **bold**, *italic*, [links](...) and images.
"""
import argparse
import os
import re
import sys

DATE = "2026-12-17"  # fixed: the pages are a function of the docs only (reproducible builds)

SUMMARY = {
    "lucerna": "render scenes with Blender Internal's lamps",
    "render": "render a Lucerna scene to a PNG, EXR or PFM image",
    "falloff": "print or plot a lamp's falloff (visibility) against distance",
    "info": "summarise a Lucerna scene: objects, triangles, lamps",
    "scene": "the Lucerna scene file format (YAML or JSON, format lucerna/1)",
}


def esc_text(s):
    """Escapes roff specials in running text."""
    s = s.replace("\\", "\\e")
    return s


def inline(s):
    """Markdown inline markup to roff font changes."""
    out = []
    pos = 0
    # code spans first: their content is literal
    for m in re.finditer(r"`+([^`]|[^`].*?[^`])`+", s):
        out.append(inline_plain(s[pos:m.start()]))
        code = esc_text(m.group(1).strip() if m.group(0).startswith("``") else m.group(1))
        code = code.replace("-", "\\-")
        out.append("\\fB" + code + "\\fR")
        pos = m.end()
    out.append(inline_plain(s[pos:]))
    return "".join(out)


def inline_plain(s):
    s = re.sub(r"!\[[^\]]*\]\([^)]*\)", "", s)          # images
    s = re.sub(r"\[([^\]]+)\]\([^)]*\)", r"\1", s)       # links keep their text
    s = esc_text(s)
    s = re.sub(r"\*\*([^*]+)\*\*", r"\\fB\1\\fR", s)
    s = re.sub(r"(?<![\w*])\*([^*\s][^*]*?)\*(?![\w*])", r"\\fI\1\\fR", s)
    s = re.sub(r"(?<![\w])_([^_\s][^_]*?)_(?![\w])", r"\\fI\1\\fR", s)
    return s


def line_safe(s):
    """A roff text line must not start with . or '."""
    if s.startswith(".") or s.startswith("'"):
        return "\\&" + s
    return s


def split_row(line):
    line = line.strip()
    if line.startswith("|"):
        line = line[1:]
    if line.endswith("|"):
        line = line[:-1]
    cells, cur, in_code = [], "", False
    for ch in line:
        if ch == "`":
            in_code = not in_code
        if ch == "|" and not in_code:
            cells.append(cur.strip())
            cur = ""
        else:
            cur += ch
    cells.append(cur.strip())
    return [c.replace("\\|", "|") for c in cells]


def code_block(lines):
    out = [".PP", ".RS 4", ".nf"]
    for l in lines:
        l = esc_text(l).replace("-", "\\-")
        out.append(line_safe(l) if l else "")
    out += [".fi", ".RE"]
    return out


def body(md_lines, top_level=2):
    """Markdown lines to roff; headings of level top_level become .SH, deeper ones .SS."""
    out = []
    i = 0
    n = len(md_lines)
    para = []

    def flush():
        if para:
            out.append(".PP")
            out.append(line_safe(inline(" ".join(p.strip() for p in para))))
            para.clear()

    while i < n:
        line = md_lines[i]
        if line.startswith("```"):
            flush()
            j = i + 1
            while j < n and not md_lines[j].startswith("```"):
                j += 1
            out += code_block(md_lines[i + 1:j])
            i = j + 1
            continue
        if line.startswith("    ") and not para and not (out and out[-1].startswith(".IP")):
            flush()
            j = i
            block = []
            while j < n and (md_lines[j].startswith("    ") or md_lines[j].strip() == ""):
                block.append(md_lines[j][4:])
                j += 1
            while block and not block[-1].strip():
                block.pop()
            out += code_block(block)
            i = j
            continue
        m = re.match(r"^(#+)\s+(.*)$", line)
        if m:
            flush()
            level = len(m.group(1))
            title = re.sub(r"`", "", m.group(2))
            title = re.sub(r"\[([^\]]+)\]\([^)]*\)", r"\1", title)
            if level <= top_level:
                out.append('.SH "' + esc_text(title.upper()).replace('"', "") + '"')
            else:
                out.append('.SS "' + esc_text(title).replace('"', "") + '"')
            i += 1
            continue
        if line.startswith("|") and i + 1 < n and re.match(r"^\|?\s*:?-+", md_lines[i + 1]):
            flush()
            header = split_row(line)
            i += 2
            while i < n and md_lines[i].startswith("|"):
                cells = split_row(md_lines[i])
                out.append(".TP")
                out.append(line_safe(inline(cells[0])) if cells[0] else "\\&")
                rest = []
                for h, c in zip(header[1:], cells[1:]):
                    if c:
                        rest.append((h + ": " if len(header) > 2 and h else "") + c)
                out.append(line_safe(inline("; ".join(rest))) if rest else "\\&")
                i += 1
            continue
        m = re.match(r"^(\s*)([-*]|\d+\.)\s+(.*)$", line)
        if m and not para or (m and para and line.lstrip().startswith(("- ", "* "))):
            flush()
            mark = "\\(bu" if m.group(2) in "-*" else m.group(2)
            out.append('.IP "%s" 4' % mark)
            item = [m.group(3)]
            i += 1
            while i < n and md_lines[i].strip() and not re.match(r"^\s*([-*]|\d+\.)\s+", md_lines[i]) \
                    and md_lines[i].startswith("  "):
                item.append(md_lines[i].strip())
                i += 1
            out.append(line_safe(inline(" ".join(item))))
            continue
        if not line.strip():
            flush()
            i += 1
            continue
        para.append(line)
        i += 1
    flush()
    return out


def header(name, section, version):
    return ['.\\" -*- coding: UTF-8 -*-',
            '.\\" SPDX-License-Identifier: MIT',
            '.\\" Generated by scripts/gen-man.py from docs/; edit the docs, not this page.',
            '.TH "%s" "%s" "%s" "Lucerna %s" "Lucerna Manual"' % (name.upper(), section, DATE, version),
            ".SH NAME",
            "%s \\- %s" % (name.replace("-", "\\-"), esc_text(SUMMARY[name.split("-")[-1]]))]


def sections(md):
    """Splits Markdown text into (title, lines) at level-2 headings; the first has title None."""
    parts = [(None, [])]
    for line in md.split("\n"):
        m = re.match(r"^##\s+(.*)$", line)
        if m:
            parts.append((m.group(1).strip(), []))
        else:
            parts[-1][1].append(line)
    return parts


def synopsis(lines):
    """The first indented code block of a section: its synopsis; the remaining lines."""
    i = 0
    while i < len(lines) and not lines[i].startswith("    "):
        if lines[i].strip():
            return None, lines
        i += 1
    block = []
    while i < len(lines) and lines[i].startswith("    "):
        block.append(lines[i][4:])
        i += 1
    return block, lines[i:]


def synopsis_roff(block):
    out = [".SH SYNOPSIS", ".nf"]
    for l in block:
        out.append(line_safe(esc_text(l).replace("-", "\\-")))
    out.append(".fi")
    return out


def see_also(names):
    return [".SH SEE ALSO", ",\n".join("\\fB%s\\fR(%s)" % (n.replace("-", "\\-"), s) for n, s in names)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--docs", required=True)
    ap.add_argument("--version", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    cli = open(os.path.join(a.docs, "cli.md"), encoding="utf-8").read()
    parts = sections(cli)
    commands = []
    general = []
    for title, lines in parts[1:]:
        m = re.match(r"^`lucerna (\w+)`$", title)
        if m:
            commands.append((m.group(1), lines))
        else:
            general.append((title, lines))
    pages = {}
    all_pages = [("lucerna", 1)] + [("lucerna-" + c, 1) for c, _ in commands] + [("lucerna-scene", 5)]

    intro = parts[0][1]
    intro = [l for l in intro if not l.startswith("# ")]
    syn, rest = synopsis(intro)
    page = header("lucerna", 1, a.version) + synopsis_roff(syn) + [".SH DESCRIPTION"] + body(rest)
    page.append(".SH COMMANDS")
    for c, _ in commands:
        page += [".TP", "\\fBlucerna\\-%s\\fR(1)" % c, esc_text(SUMMARY.get(c, c))]
    for title, lines in general:
        page += body(["## " + title] + lines)
    page += see_also([n for n in all_pages if n[0] != "lucerna"])
    pages["lucerna.1"] = page

    for c, lines in commands:
        name = "lucerna-" + c
        if c not in SUMMARY:
            SUMMARY[c] = "the lucerna %s command" % c
        syn, rest = synopsis(lines)
        page = header(name, 1, a.version)
        if syn:
            page += synopsis_roff(syn)
        page += [".SH DESCRIPTION"] + body(rest)
        exit_status = [l for t, l in general if t == "Exit status"]
        if exit_status:
            page += body(["## Exit status"] + exit_status[0])
        page += see_also([n for n in all_pages if n[0] != name])
        pages[name + ".1"] = page

    scene = open(os.path.join(a.docs, "scene-format.md"), encoding="utf-8").read().split("\n")
    scene = [l for l in scene if not l.startswith("# ")]
    page = header("lucerna-scene", 5, a.version) + [".SH DESCRIPTION"] + body(scene)
    page += see_also([n for n in all_pages if n[0] != "lucerna-scene"])
    pages["lucerna-scene.5"] = page

    for fname, lines in pages.items():
        text = "\n".join(l for l in lines if l is not None) + "\n"
        text = re.sub(r"\n{2,}", "\n", text)
        with open(os.path.join(a.out, fname), "w", encoding="utf-8") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
