#!/usr/bin/env python3
"""Runs every ```sh block of README.md and docs/*.md as a user would, from a scratch folder laid
out like the repository's (build/, models/, examples/ and ../shared/data/sbu link to the real
ones, so outputs stay in the scratch folder).

A block may be preceded by one marker comment:
  <!-- docs-test: check -->        a long run (training, crossval): every command line runs with
                                   REACTGAN_CHECK_ARGS=1, which parses and validates its options
                                   and inputs and then stops before the work
  <!-- docs-test: skip REASON -->  not run here (REASON says why: another machine, the quick
                                   start that CI itself runs); REASON is required
Blocks that need the SBU copy are skipped, with a message, when it is absent.

usage: run_docs_blocks.py REPOSITORY BUILD_DIR SCRATCH
"""
import os
import pathlib
import re
import subprocess
import sys

MARKER = re.compile(r"<!--\s*docs-test:\s*(check|skip)\s*(.*?)\s*-->")


def blocks(path):
    """(line number, mode, reason, text) of each ```sh block in a Markdown file."""
    lines = path.read_text().split("\n")
    found, i = [], 0
    while i < len(lines):
        if lines[i].strip() == "```sh":
            start, body = i + 1, []
            i += 1
            while i < len(lines) and lines[i].strip() != "```":
                body.append(lines[i].lstrip() if lines[i].startswith("  ") else lines[i])
                i += 1
            before = next((l for l in reversed(lines[:start - 1]) if l.strip()), "")
            marker = MARKER.search(before)
            mode, reason = (marker.group(1), marker.group(2)) if marker else ("run", "")
            found.append((start, mode, reason, "\n".join(body)))
        i += 1
    return found


def lay_out(repository, build, scratch):
    work = scratch / "work"
    work.mkdir(parents=True, exist_ok=True)
    (work / "build").symlink_to(build)
    for name in ("models", "examples", "scripts"):
        (work / name).symlink_to(repository / name)
    shared = scratch / "shared"
    sbu = pathlib.Path(os.environ.get("REACTGAN_SBU_DIR", repository.parent / "shared/data/sbu"))
    if not shared.exists() and sbu.is_dir():
        (shared / "data").mkdir(parents=True)
        (shared / "data/sbu").symlink_to(sbu.resolve())
    return work, (shared / "data/sbu").is_dir()


def run_block(work, mode, text):
    env = dict(os.environ, REACTGAN_MODEL=str(work / "models/sbu"))
    if mode == "check":
        env["REACTGAN_CHECK_ARGS"] = "1"
    script = "set -euo pipefail\n" + text + "\n"
    return subprocess.run(["bash", "-c", script], cwd=work, env=env, capture_output=True, text=True)


def main():
    repository, build = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
    work, have_sbu = lay_out(repository, build, pathlib.Path(sys.argv[3]))
    pages = [repository / "README.md"] + sorted((repository / "docs").glob("*.md"))
    ran = checked = skipped = failed = 0
    for page in pages:
        for line, mode, reason, text in blocks(page):
            where = f"{page.relative_to(repository)}:{line}"
            if mode == "skip":
                if not reason:
                    print(f"{where}: a skipped block must say why", file=sys.stderr)
                    failed += 1
                skipped += 1
                continue
            if "../shared/data/sbu" in text and not have_sbu:
                print(f"{where}: skipped, no SBU copy")
                skipped += 1
                continue
            result = run_block(work, mode, text)
            if result.returncode != 0:
                print(f"{where}: the block failed (exit {result.returncode}):\n{text}\n"
                      f"--- output ---\n{result.stdout[-3000:]}{result.stderr[-3000:]}",
                      file=sys.stderr)
                failed += 1
            elif mode == "check":
                checked += 1
            else:
                ran += 1
    print(f"docs blocks: {ran} run, {checked} checked, {skipped} skipped, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
