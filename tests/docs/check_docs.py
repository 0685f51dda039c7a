#!/usr/bin/env python3
"""Docs that cannot rot: every command a checked page shows is run, and what the page says about
it is checked.

Which pages: those listed in tests/docs/pages.txt (one path per line, relative to the repository).
A page joins by adding a line there.

What is a command: every line of a fenced block marked `sh`, `shell`, `console` or `bash` (but
comments), and in a block with no language (which also shows output and synopses) every line that
starts with `airet `, `build/bin/airet ` or `$ `. A backslash at the end continues a line; ` # …`
after it is a comment. Other fenced blocks (turtle, yaml, cpp, json, python) are not commands.

How it is checked:
  * A synopsis line (it shows placeholders: `PATH...`, `[--json]`, `a|b`, `FILE.xml`, `…`) is run
    as `airet SUBCOMMAND --help`, which must exit 0 and list every `--option` the line shows.
  * Any other `airet` line is run from the repository root with `airet` replaced by the built
    binary. It must exit with the status its comment states (`# exit 1`), else 0, and print (on
    stdout or stderr) every text its comment quotes after `prints` (`# prints "E=0.0259"`).
  * A command that is not `airet` (make, cmake, python3 ...) must be listed, with the reason it is
    not run here, in tests/docs/not-run.txt as `PAGE: COMMAND-PREFIX  # reason`; so is an `airet`
    command too slow for the test suite (checked elsewhere: the reason says where).
Exit status 0 when every check passed; otherwise each failure is printed as PAGE:LINE: what.
"""
import argparse
import os
import re
import shlex
import subprocess
import sys

FENCE = re.compile(r"^(```+|~~~+)\s*([A-Za-z0-9_+-]*)")
COMMAND_BLOCKS = {"", "sh", "shell", "console", "bash"}
PLACEHOLDER = re.compile(r"\.\.\.|…|\[|\||\b[A-Z][A-Z0-9_]{2,}\b|\bFILE\.\w+")


def commands(page_path):
    """(line number, command text, comment) for every command line in the page's command blocks."""
    with open(page_path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    out, fence, info, i = [], None, "", 0
    while i < len(lines):
        line = lines[i]
        m = FENCE.match(line)
        if fence is None and m:
            fence, info = m.group(1), m.group(2)
        elif fence is not None and line.strip().startswith(fence) and not line.strip().strip(fence[0]):
            fence = None
        elif fence is not None and info in COMMAND_BLOCKS:
            text = line.strip()
            if text.startswith("$ "):
                text = text[2:]
            # A shell block is all commands; a block with no language also holds output and
            # synopses, so only its airet lines are.
            shell = info != "" and text and not text.startswith("#")
            if shell or text.startswith(("airet ", "build/bin/airet ")) or line.lstrip().startswith("$ "):
                start = i + 1
                while text.endswith("\\") and i + 1 < len(lines):
                    i += 1
                    text = text[:-1].rstrip() + " " + lines[i].strip()
                command, _, comment = text.partition(" # ")
                out.append((start, command.strip(), comment.strip()))
        i += 1
    return out


def load_not_run(path):
    entries = []
    with open(path, encoding="utf-8") as f:
        for raw in f:
            raw = raw.rstrip("\n")
            if not raw.strip() or raw.lstrip().startswith("#"):
                continue
            entry, _, reason = raw.partition("  # ")
            page, _, prefix = entry.partition(": ")
            if not reason.strip():
                raise SystemExit(f"{path}: '{raw}' gives no reason")
            entries.append((page.strip(), prefix.strip()))
    return entries


def is_airet(command):
    return command.startswith(("airet ", "build/bin/airet "))


def run(argv, root, timeout):
    try:
        p = subprocess.run(argv, cwd=root, capture_output=True, text=True, timeout=timeout,
                           stdin=subprocess.DEVNULL)
        return p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired:
        return None, f"timed out after {timeout} s"


def check_synopsis(airet, root, command, timeout):
    words = shlex.split(command.replace("|", " "), posix=True) if "'" not in command else command.split()
    sub = []
    for w in words[1:]:
        if w.startswith(("-", "[")) or not re.fullmatch(r"[a-z][a-z0-9-]*", w):
            break
        sub.append(w)
    status, text = run([airet, *sub, "--help"], root, timeout)
    problems = []
    if status != 0:
        problems.append(f"`airet {' '.join(sub)} --help` exited {status}")
        return problems
    for option in sorted(set(re.findall(r"--[a-z][a-z0-9-]*", command))):
        if option not in text:
            problems.append(f"`airet {' '.join(sub)} --help` does not list {option}")
    return problems


def check_run(airet, root, command, comment, timeout):
    argv = shlex.split(command)
    argv[0] = airet
    expected = 0
    m = re.search(r"\bexit (\d+)\b", comment)
    if m:
        expected = int(m.group(1))
    status, text = run(argv, root, timeout)
    problems = []
    if status != expected:
        problems.append(f"exited {status}, the page says {expected}: {text.strip()[-400:]}")
    for quoted in re.findall(r'prints "([^"]+)"', comment):
        if quoted not in text:
            problems.append(f'does not print "{quoted}"')
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--airet", required=True, help="the built airet binary")
    parser.add_argument("--root", required=True, help="the repository")
    parser.add_argument("--timeout", type=float, default=120)
    args = parser.parse_args()
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "pages.txt"), encoding="utf-8") as f:
        pages = [p.strip() for p in f if p.strip() and not p.lstrip().startswith("#")]
    not_run = load_not_run(os.path.join(here, "not-run.txt"))
    failures, ran, listed = [], 0, 0
    for page in pages:
        path = os.path.join(args.root, page)
        if not os.path.exists(path):
            failures.append(f"{page}: listed in tests/docs/pages.txt but missing")
            continue
        for line, command, comment in commands(path):
            where = f"{page}:{line}"
            if any(p == page and command.startswith(prefix) for p, prefix in not_run):
                listed += 1
                continue
            if not is_airet(command):
                failures.append(f"{where}: `{command}` is not run here: list it with the reason in "
                                "tests/docs/not-run.txt")
                continue
            ran += 1
            if PLACEHOLDER.search(command.split(" ", 1)[1]):
                problems = check_synopsis(args.airet, args.root, command, args.timeout)
            else:
                problems = check_run(args.airet, args.root, command, comment, args.timeout)
            failures += [f"{where}: `{command}`: {p}" for p in problems]
    for f in failures:
        print(f, file=sys.stderr)
    print(f"{len(pages)} page(s): {ran} command(s) checked, {listed} listed as not run, "
          f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
