#!/usr/bin/env python3
"""Docs that cannot rot: every command a checked page shows is run, and what the page says about
it is checked.

Which pages: those listed in tests/docs/pages.txt (one path per line, relative to the repository),
which must list the README and every page of docs/.

What is a command: every line of a fenced block marked `sh`, `shell`, `console` or `bash` (but
comments), and in a block with no language (which also shows output and synopses) every line that
starts with `airet `, `build/bin/airet ` or `$ `. A backslash at the end continues a line; ` # …`
after it is a comment. Other fenced blocks (turtle, yaml, cpp, json, python) are not commands.

Where: the commands of a page run in order, through bash, in a scratch folder of their own that
holds copies of ontology/, worlds/, scenarios/ and trees/ (so a journal or a token file a command
writes lands there, never in the repository), links to the rest of the repository, and build/bin
with the built programs (also first on PATH, so `airet` is the built binary) and build/ros. Lines
that only assign variables, `export` or `source` keep their effect for the page's later commands.
The page's commands share that folder: a `kb set` is seen by the `reason` below it.

How it is checked:
  * A synopsis line (it shows placeholders: `PATH...`, `[--json]`, `a|b`, `FILE.xml`, `…`) is run
    as `airet SUBCOMMAND --help`, which must exit 0 and list every `--option` the line shows.
  * Any other command must exit with the status its comment states (`# exit 1`), else 0, and
    print (on stdout or stderr) every text its comment quotes after `prints`
    (`# prints "E=0.0259"`), in the order given with `then` (`# prints "failed" then "fault"`).
  * On a page without a directive (below) only `airet` commands run: any other (make, cmake,
    python3 ...) must be listed, with the reason it is not run here, in tests/docs/not-run.txt as
    `PAGE: COMMAND-PREFIX  # reason`; so is an `airet` command too slow for the test suite
    (checked elsewhere: the reason says where).

Pages whose commands need a running service (an HTML comment in the page, invisible when rendered;
every command of such a page runs, not only `airet`, but for those listed in not-run.txt):
  * `<!-- check_docs: airetd HOST:PORT -->`: the page starts airetd itself (its line starting
    with `build/bin/airetd `); that line runs in the background on a free loopback port, which
    replaces HOST:PORT in every command of the page, and the next command runs once
    `GET /v1/health` answers 200. At the end of the page airetd gets SIGTERM and must exit 0.
    curl fails on an HTTP status >= 400 (a .curlrc with `fail-with-body`), so an error answer is
    an exit status the page must state.
  * `<!-- check_docs: rosmaster -->`: the page's `roscore &` (or `rosmaster --core &`) starts a
    private rosmaster on a free loopback port (ROS_MASTER_URI, ROS_IP=127.0.0.1, ROS_HOME in the
    scratch folder); its line starting with `build/bin/airet_ros ` runs in the background until
    the node's `/airet/reason` service is advertised, and is stopped with SIGINT at the end (exit
    0). Such a page is checked only when the ros room is built (--rosmaster and --ros-prefix).
  A command that streams until stopped (`rostopic echo`, `curl -N`) must still be running, or
  have exited 0, after a few seconds; it is then stopped. Any other line ending in `&` runs in the
  background until the page ends.

Commands written in prose: every inline `airet …` code span of a checked page names subcommands
that `airet … --help` lists (alternatives `a|b` or `a/b` each), options that its `--help` lists
(a positional argument only where its usage has one), and repository paths (`worlds/airlab`)
that exist. Such spans are checked, not run: prose names a command or a part of one, and the
fenced blocks above show the commands that run. An inline span that names what does not exist yet
is listed in not-run.txt as `PAGE: inline PREFIX  # reason`.

Links: every Markdown link of a checked page that is not http(s) or mailto leads to a file inside
the repository, and with `#anchor` into a Markdown file, to one of its headings.

Exit status 0 when every check passed; otherwise each failure is printed as PAGE:LINE: what.
"""
import argparse
import os
import re
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
import xmlrpc.client

FENCE = re.compile(r"^(```+|~~~+)\s*([A-Za-z0-9_+-]*)")
COMMAND_BLOCKS = {"", "sh", "shell", "console", "bash"}
PLACEHOLDER = re.compile(r"\.\.\.|…|\[|\||\b[A-Z][A-Z0-9_]{2,}\b|\bFILE\.\w+")
DIRECTIVE = re.compile(r"<!--\s*check_docs:\s*(.*?)\s*-->")
ASSIGN = r"[A-Za-z_][A-Za-z0-9_]*=(?:\"[^\"]*\"|'[^']*'|[^\s;'\"]*)"
STATE_LINE = re.compile(rf"^(?:(?:source|\.|export)\s.*|{ASSIGN}(?:\s*;\s*{ASSIGN})*\s*;?)$")
STREAMS = re.compile(r"^(?:rostopic echo\b|curl\b.*\s(?:-[A-Za-z]*N\b|--no-buffer\b))")
SUBCOMMAND = re.compile(r"[a-z][a-z0-9-]*")
# What a page with a directive may name, and the programs that stand for its daemons.
DAEMONS = {"airetd": "build/bin/airetd ", "rosmaster": "build/bin/airet_ros "}
MASTER_LINES = ("roscore &", "rosmaster --core &")
COPIED = ("ontology", "worlds", "scenarios", "trees")
STREAM_SECONDS = 3.0
READY_SECONDS = 30.0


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


def prose(page_path):
    """The page's text outside fenced blocks and HTML comments (same line numbers, blanks there)."""
    with open(page_path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    kept, fence = [], None
    for line in lines:
        m = FENCE.match(line)
        if fence is None and m:
            fence = m.group(1)
            kept.append("")
        elif fence is not None:
            if line.strip().startswith(fence) and not line.strip().strip(fence[0]):
                fence = None
            kept.append("")
        else:
            kept.append(line)
    text = "\n".join(kept)
    return re.sub(r"<!--.*?-->", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)


def inline_commands(page_path):
    """(line number, span) for every inline code span in prose that is an `airet` command."""
    text = prose(page_path)
    out = []
    # A code span may wrap onto the next line of its paragraph, never across a blank line.
    for m in re.finditer(r"(?<!`)`((?:[^`\n]|\n(?![ \t]*\n))+)`(?!`)", text):
        span = " ".join(m.group(1).replace("\\|", "|").split())
        if re.match(r"(build/bin/)?airet\s", span):
            out.append((text.count("\n", 0, m.start()) + 1, span))
    return out


def slug(heading):
    """GitHub's anchor of a Markdown heading."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower().replace("`", ""))
    return text.replace(" ", "-")


def check_links(root, page, page_path):
    """Every link in prose leads to a file in the repository (and to a heading there, with #)."""
    text = prose(page_path)
    problems = []
    targets = [(m.start(), m.group(1)) for m in re.finditer(r"\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)", text)]
    targets += [(m.start(), m.group(1)) for m in re.finditer(r"^\s*\[[^\]]+\]:\s*(\S+)", text, re.M)]
    real_root = os.path.realpath(root)
    for at, target in targets:
        where = f"{page}:{text.count(chr(10), 0, at) + 1}"
        if re.match(r"^(https?|mailto):", target):
            continue
        file, _, anchor = target.partition("#")
        path = os.path.realpath(os.path.join(os.path.dirname(page_path), file)) if file else page_path
        if not (path == real_root or path.startswith(real_root + os.sep)):
            problems.append(f"{where}: the link {target} leads out of the repository")
        elif not os.path.exists(path):
            problems.append(f"{where}: the link {target} leads to no file")
        elif anchor and path.endswith(".md"):
            headings = [slug(h) for h in re.findall(r"^#+\s+(.*)$", prose(path), re.M)]
            if anchor not in headings:
                problems.append(f"{where}: the link {target}: {file or page} has no heading #{anchor}")
    return problems


def directives(page_path):
    """{name: argument} of the page's `<!-- check_docs: NAME ARG -->` comments."""
    with open(page_path, encoding="utf-8") as f:
        found = {}
        for m in DIRECTIVE.finditer(f.read()):
            name, _, arg = m.group(1).partition(" ")
            found[name] = arg.strip()
    return found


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


def run(argv, root, timeout, env=None):
    try:
        p = subprocess.run(argv, cwd=root, capture_output=True, text=True, timeout=timeout,
                           stdin=subprocess.DEVNULL, env=env)
        return p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired:
        return None, f"timed out after {timeout} s"


class Help:
    """`airet … --help` of every subcommand path asked for, asked once."""

    def __init__(self, airet, root, timeout):
        self.airet, self.root, self.timeout, self.cache = airet, root, timeout, {}

    def text(self, path):
        key = tuple(path)
        if key not in self.cache:
            self.cache[key] = run([self.airet, *path, "--help"], self.root, self.timeout)
        return self.cache[key]

    def subcommands(self, path):
        """The names listed under `Subcommands:` in the path's --help (CLI11's layout)."""
        status, text = self.text(path)
        names, inside = [], False
        for line in text.split("\n"):
            if re.match(r"^subcommands:\s*$", line, re.I):
                inside = True
            elif inside and re.match(r"^\s+[a-z]", line):
                names.append(line.split()[0])
            elif inside and line.strip():
                inside = False
        return names


def lists_option(help_text, option):
    return re.search(re.escape(option) + r"(?![A-Za-z0-9-])", help_text) is not None


def name(path):
    return " ".join(["airet", *path])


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
        if not lists_option(text, option):
            problems.append(f"`{name(sub)} --help` does not list {option}")
    return problems


def check_inline(helps, root, span):
    """Subcommands, options and repository paths of an inline `airet …` span."""
    words = span.split()[1:]
    paths, problems, i = [[]], [], 0
    while i < len(words):
        parts = re.split(r"[|/]", words[i])
        if not all(SUBCOMMAND.fullmatch(p) for p in parts):
            break
        levels = [(path, helps.subcommands(path)) for path in paths]
        if not any(subs for _, subs in levels):
            break
        extended = []
        for path, subs in levels:
            for part in parts:
                if part in subs:
                    extended.append(path + [part])
                else:
                    problems.append(f"`{name(path + [part])}`: `{name(path)} --help` lists no "
                                    f"subcommand {part} (it lists: {', '.join(subs)})")
        if problems:
            return problems
        paths, i = extended, i + 1
    for path in paths:
        status, text = helps.text(path)
        if status != 0:
            problems.append(f"`{name(path)} --help` exited {status}")
            continue
        for option in sorted(set(re.findall(r"--[a-z][a-z0-9-]*", span))):
            if not lists_option(text, option):
                problems.append(f"`{name(path)} --help` does not list {option}")
        # A word right after the subcommand is a positional argument: it needs one in the usage.
        usage = re.search(r"^Usage: .*$", text, re.M)
        if (i < len(words) and not words[i].startswith(("-", "[", "…")) and usage
                and re.fullmatch(r"Usage: [^\[]*\[OPTIONS\]\s*", usage.group(0))):
            problems.append(f"`{name(path)}` takes no positional argument ({usage.group(0)}), "
                            f"the page gives it {words[i]}")
    for w in words[i:]:
        top = w.split("/", 1)[0]
        if ("/" in w and not PLACEHOLDER.search(w) and os.path.isdir(os.path.join(root, top))
                and not os.path.exists(os.path.join(root, w))):
            problems.append(f"names {w}, which the repository does not hold")
    return problems


def expectations(status, text, comment):
    """What the command's comment states (`exit N`, `prints "…"`) against what it did."""
    expected = 0
    m = re.search(r"\bexit (\d+)\b", comment)
    if m:
        expected = int(m.group(1))
    problems = []
    if status != expected:
        problems.append(f"exited {status}, the page says {expected}: {text.strip()[-400:]}")
    # `prints "A" then "B"`: both, B after A (the order of a narration).
    for chain in re.findall(r'prints ("[^"]+"(?:\s+then\s+"[^"]+")*)', comment):
        at = 0
        for quoted in re.findall(r'"([^"]+)"', chain):
            found = text.find(quoted, at)
            if found < 0:
                problems.append(f'does not print "{quoted}"' +
                                (" after what comes before it" if quoted in text else ""))
                break
            at = found + len(quoted)
    return problems


def free_loopback_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Background:
    """A process started for a page (a daemon, a master, a stream), its output in a log file."""

    def __init__(self, argv, cwd, env, log, stop_signal):
        self.log, self.stop_signal = log, stop_signal
        with open(log, "wb") as out:
            self.p = subprocess.Popen(argv, cwd=cwd, env=env, stdout=out, stderr=subprocess.STDOUT,
                                      stdin=subprocess.DEVNULL, start_new_session=True)

    def output(self):
        with open(self.log, encoding="utf-8", errors="replace") as f:
            return f.read().strip()[-600:]

    def stop(self, timeout=15):
        """Stops it (its signal, then SIGKILL); its exit status, None when it had to be killed."""
        if self.p.poll() is None:
            os.killpg(self.p.pid, self.stop_signal)
            try:
                self.p.wait(timeout)
            except subprocess.TimeoutExpired:
                os.killpg(self.p.pid, signal.SIGKILL)
                self.p.wait()
                return None
        return self.p.returncode


def wait_until(ready, process, seconds=READY_SECONDS):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if process is not None and process.p.poll() is not None:
            return False
        try:
            if ready():
                return True
        except (OSError, xmlrpc.client.Error):
            pass
        time.sleep(0.05)
    return False


class ScratchPage:
    """Runs the commands of a page in a scratch folder (see the module's comment)."""

    def __init__(self, page, args, found, failures):
        self.page, self.args, self.found, self.failures = page, args, found, failures
        self.dir = tempfile.mkdtemp(prefix="airet-docs-")
        self.prelude, self.background, self.daemons = [], [], []
        self.port = free_loopback_port()
        self.ros_port = free_loopback_port() if "rosmaster" in found else None
        root = args.root
        for entry in sorted(os.listdir(root)):
            if entry in (".git", "build") or entry.startswith("build"):
                continue
            source, target = os.path.join(root, entry), os.path.join(self.dir, entry)
            if entry in COPIED:
                shutil.copytree(source, target, ignore=shutil.ignore_patterns("*.journal"))
            else:
                os.symlink(source, target)
        os.makedirs(os.path.join(self.dir, "build", "bin"))
        for program in (args.airet, args.airetd, args.airet_ros):
            if program:
                os.symlink(program, os.path.join(self.dir, "build", "bin", os.path.basename(program)))
        if args.ros_prefix:
            os.symlink(args.ros_prefix, os.path.join(self.dir, "build", "ros"))
        with open(os.path.join(self.dir, ".curlrc"), "w", encoding="utf-8") as f:
            f.write("fail-with-body\n")
        self.env = dict(os.environ)
        self.env["PATH"] = os.path.join(self.dir, "build", "bin") + os.pathsep + self.env["PATH"]
        self.env["CURL_HOME"] = self.dir
        if self.ros_port:
            ros_home = os.path.join(self.dir, "ros-home")
            os.makedirs(ros_home)
            self.env.update({"ROS_MASTER_URI": f"http://127.0.0.1:{self.ros_port}",
                             "ROS_IP": "127.0.0.1", "ROS_HOME": ros_home, "ROS_LOG_DIR": ros_home})
            self.env.pop("ROS_HOSTNAME", None)

    def substitute(self, command):
        where = self.found.get("airetd")
        if where:
            command = command.replace(where, f"127.0.0.1:{self.port}")
        return command

    def script(self, command):
        return "\n".join(self.prelude + [command])

    def start(self, argv, name, stop_signal):
        process = Background(argv, self.dir, self.env, os.path.join(self.dir, f"{name}.log"),
                             stop_signal)
        self.background.append(process)
        return process

    def step(self, where, command, comment):
        """Runs one command; False when the rest of the page cannot run."""
        command = self.substitute(command)
        if "rosmaster" in self.found and command in MASTER_LINES:
            master = self.start([self.args.rosmaster, "--core", "-p", str(self.ros_port)],
                                "rosmaster", signal.SIGINT)
            uri = self.env["ROS_MASTER_URI"]
            if not wait_until(lambda: xmlrpc.client.ServerProxy(uri).getPid("/check_docs")[0] == 1,
                              master):
                self.failures.append(f"{where}: `{command}`: no rosmaster on {uri}: {master.output()}")
                return False
            return True
        for name, prefix in DAEMONS.items():
            if name in self.found and command.startswith(prefix):
                return self.start_daemon(where, name, command)
        if STREAMS.match(command):
            process = self.start(["bash", "-c", self.script(command)], "stream", signal.SIGTERM)
            try:
                process.p.wait(STREAM_SECONDS)
            except subprocess.TimeoutExpired:
                pass
            status = process.p.poll()
            if status not in (None, 0):
                self.failures.append(f"{where}: `{command}`: exited {status}: {process.output()}")
            process.stop()
            return True
        if command.endswith("&"):
            self.start(["bash", "-c", self.script(command[:-1])], "background", signal.SIGINT)
            return True
        if is_airet(command) and PLACEHOLDER.search(command.split(" ", 1)[1]):
            problems = check_synopsis(self.args.airet, self.dir, command, self.args.timeout)
        else:
            status, text = run(["bash", "-c", self.script(command)], self.dir, self.args.timeout,
                               self.env)
            problems = expectations(status, text, comment)
            if STATE_LINE.match(command):
                self.prelude.append(command)
        self.failures += [f"{where}: `{command}`: {p}" for p in problems]
        return True

    def start_daemon(self, where, name, command):
        stop_signal = signal.SIGTERM if name == "airetd" else signal.SIGINT
        daemon = self.start(["bash", "-c", self.script("exec " + command)], name, stop_signal)
        self.daemons.append((where, command, daemon))
        if name == "airetd":
            url = f"http://127.0.0.1:{self.port}/v1/health"
            ready = lambda: urllib.request.urlopen(url, timeout=2).status == 200
        else:
            master = xmlrpc.client.ServerProxy(self.env["ROS_MASTER_URI"])
            ready = lambda: master.lookupService("/check_docs", "/airet/reason")[0] == 1
        if not wait_until(ready, daemon):
            status = daemon.p.poll()
            what = (f"exited {status} before it was ready" if status is not None else
                    f"not ready within {READY_SECONDS:.0f} s")
            self.failures.append(f"{where}: `{command}`: {what}: {daemon.output()}")
            self.daemons.pop()
            return False
        return True

    def finish(self):
        for where, command, daemon in self.daemons:
            status = daemon.stop()
            if status != 0:
                self.failures.append(f"{where}: `{command}`: exited {status} when stopped, not 0: "
                                     f"{daemon.output()}")
        for process in reversed(self.background):
            process.stop()
        shutil.rmtree(self.dir, ignore_errors=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--airet", required=True, help="the built airet binary")
    parser.add_argument("--root", required=True, help="the repository")
    parser.add_argument("--timeout", type=float, default=120)
    parser.add_argument("--airetd", help="the built airetd (pages with `check_docs: airetd`)")
    parser.add_argument("--airet-ros", help="the built airet_ros (pages with `check_docs: rosmaster`)")
    parser.add_argument("--rosmaster", help="the rosmaster program (pages with `check_docs: rosmaster`)")
    parser.add_argument("--ros-prefix", help="the build's ROS folder, build/ros (setup.bash)")
    parser.add_argument("--verbose", action="store_true", help="print every command checked")
    parser.add_argument("--needs", choices=["none", *DAEMONS], action="append",
                        help="check only the pages that need this (none: no service); repeatable")
    args = parser.parse_args()
    args.airet = os.path.abspath(args.airet)
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "pages.txt"), encoding="utf-8") as f:
        pages = [p.strip() for p in f if p.strip() and not p.lstrip().startswith("#")]
    not_run = load_not_run(os.path.join(here, "not-run.txt"))
    failures = []
    # Every page of the README and docs/ is checked: a new page cannot be left out by mistake.
    shown = ["README.md"] + sorted(f"docs/{f}" for f in os.listdir(os.path.join(args.root, "docs"))
                                   if f.endswith(".md"))
    if not args.needs or "none" in args.needs:
        failures += [f"{page}: not listed in tests/docs/pages.txt" for page in shown
                     if page not in pages]
    available = {"airetd": bool(args.airetd),
                 "rosmaster": bool(args.rosmaster and args.airet_ros and args.ros_prefix)}
    helps = Help(args.airet, args.root, args.timeout)
    ran, listed, inline, checked, skipped = 0, 0, 0, 0, []
    for page in pages:
        path = os.path.join(args.root, page)
        if not os.path.exists(path):
            failures.append(f"{page}: listed in tests/docs/pages.txt but missing")
            continue
        found = directives(path)
        unknown = [name for name in found if name not in DAEMONS]
        if unknown:
            failures.append(f"{page}: unknown check_docs directive {unknown[0]} "
                            f"(known: {', '.join(DAEMONS)})")
            continue
        needs = sorted(found) or ["none"]
        if args.needs and not set(needs) & set(args.needs):
            continue
        missing = [name for name in found if not available[name]]
        if missing:
            skipped.append(f"{page} (needs {', '.join(missing)})")
            continue
        checked += 1
        scratch = ScratchPage(page, args, found, failures)
        try:
            for line, command, comment in commands(path):
                where = f"{page}:{line}"
                if any(p == page and command.startswith(prefix) for p, prefix in not_run):
                    listed += 1
                    continue
                if not found and not is_airet(command):
                    failures.append(f"{where}: `{command}` is not run here: list it with the reason "
                                    "in tests/docs/not-run.txt")
                    continue
                if args.verbose:
                    print(f"{where}: {command}", file=sys.stderr)
                ran += 1
                if not scratch.step(where, command, comment):
                    break
        finally:
            scratch.finish()
        failures += check_links(args.root, page, path)
        for line, span in inline_commands(path):
            if any(p == page and prefix.startswith("inline ") and span.startswith(prefix[7:])
                   for p, prefix in not_run):
                listed += 1
                continue
            inline += 1
            if args.verbose:
                print(f"{page}:{line}: (in prose) {span}", file=sys.stderr)
            failures += [f"{page}:{line}: `{span}` (in prose): {p}"
                         for p in check_inline(helps, args.root, span)]
    for f in failures:
        print(f, file=sys.stderr)
    print(f"{checked} page(s): {ran} command(s) run or checked, {inline} inline command(s) "
          f"checked, {listed} listed as not run, {len(failures)} failure(s)")
    for s in skipped:
        print(f"skipped: {s}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
