#!/usr/bin/python3
"""Runs the commands of README.md and docs/*.md marked runnable (the convention:
docs/runnable-docs.md).

Usage: run_doc_commands.py HIC_SIM SOURCE_DIR [FILE.md ...]

A runnable block is a fenced ```sh block whose previous non-blank line is
`<!-- runnable -->`. Every runnable block of one file runs, in order, in one bash shell, in a
fresh directory that holds the repository's scenarios/, schemas/, tests/ and models/ (read-only links)
and empty out/ and docs/figures/; `hic-sim` and `build/src/cli/hic-sim` both name the build's
executable. Each command (backslash continuations joined) must exit 0, or the status named by
a trailing `# exit N` comment.
"""
import os
import re
import subprocess
import sys
import tempfile

MARKER = "<!-- runnable -->"
EXIT_COMMENT = re.compile(r"#\s*exit\s+(\d+)\s*$")


def runnable_blocks(text):
    """The lines of every runnable block, in file order, with their first line number."""
    lines = text.splitlines()
    blocks, previous = [], ""
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("```"):  # fences at column 0 only: indented examples are text
            fence_lang = line[3:].strip()
            start = i + 1
            j = start
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            if fence_lang == "sh" and previous.rstrip() == MARKER:
                blocks.append((start + 1, lines[start:j]))
            previous = ""
            i = j + 1
            continue
        if line.strip():
            previous = line
        i += 1
    return blocks


def commands(block_lines):
    """Logical commands: continuation lines joined; (text, expected status)."""
    out, current = [], ""
    for line in block_lines:
        stripped = line.rstrip()
        if not current and (not stripped.strip() or stripped.lstrip().startswith("#")):
            continue
        if stripped.endswith("\\"):
            current += stripped[:-1] + " "
            continue
        current += stripped
        m = EXIT_COMMENT.search(current)
        out.append((current.strip(), int(m.group(1)) if m else 0))
        current = ""
    if current:
        out.append((current.strip(), 0))
    return out


def shell_quote(text):
    return "'" + text.replace("'", "'\\''") + "'"


def script_for(blocks):
    body = ["failures=0"]
    for first_line, lines in blocks:
        for command, want in commands(lines):
            body.append(command)
            body.append("rc=$?")
            body.append(
                f"if [ $rc -ne {want} ]; then echo \"FAIL (block at line {first_line}): exit $rc, "
                f"expected {want}: \"{shell_quote(command)}; failures=$((failures + 1)); fi")
    body.append("exit $failures")
    return "\n".join(body) + "\n"


def workspace(hic_sim, src):
    work = tempfile.mkdtemp(prefix="hic-docs-")
    for name in ("scenarios", "schemas", "tests", "models"):
        os.symlink(os.path.join(src, name), os.path.join(work, name))
    os.makedirs(os.path.join(work, "out"))
    os.makedirs(os.path.join(work, "docs", "figures"))
    os.makedirs(os.path.join(work, "build", "src", "cli"))
    os.makedirs(os.path.join(work, "bin"))
    for link in (os.path.join(work, "build", "src", "cli", "hic-sim"),
                 os.path.join(work, "bin", "hic-sim")):
        os.symlink(hic_sim, link)
    return work


def main():
    hic_sim, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    files = sys.argv[3:] or (["README.md"] + sorted(
        os.path.join("docs", f) for f in os.listdir(os.path.join(src, "docs")) if f.endswith(".md")))
    failures, ran = 0, 0
    for name in files:
        blocks = runnable_blocks(open(os.path.join(src, name), encoding="utf-8").read())
        if not blocks:
            continue
        n = sum(len(commands(lines)) for _, lines in blocks)
        work = workspace(hic_sim, src)
        env = dict(os.environ, PATH=os.path.join(work, "bin") + os.pathsep + os.environ["PATH"])
        result = subprocess.run(["bash", "-c", script_for(blocks)], cwd=work, env=env,
                                capture_output=True, text=True, timeout=600)
        subprocess.run(["rm", "-rf", work])
        ran += n
        print(f"{name}: {n} command(s), {'ok' if result.returncode == 0 else 'FAILED'}")
        if result.returncode != 0:
            failures += 1
            sys.stdout.write(result.stdout[-4000:])
            sys.stdout.write(result.stderr[-4000:])
    if ran == 0:
        print("no runnable command found: the marker or the files moved")
        return 1
    print(f"{ran} documented command(s) run; {failures} file(s) failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
