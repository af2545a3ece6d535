#!/usr/bin/env python3
"""The guides' copies of their example code (docs/adding-a-*.md), checked against the files.

A guide quotes a step of an example program as

    <!-- snippet: docs/examples/FILE.cpp step N -->
    ```cpp
    ...
    ```

where step N is the file's lines from its comment "// Step N:" up to the next "// Step" comment
(or the end of the file), trailing blank lines dropped; step 0 is everything before "// Step 1:".

Usage: guide_snippets.py --check SOURCE_DIR   exit 1 naming each copy that differs
       guide_snippets.py --write SOURCE_DIR   rewrite the copies from the files
"""
import re
import sys
from pathlib import Path

SNIPPET = re.compile(r"<!-- snippet: (\S+) step (\d+) -->\n```cpp\n(.*?)```", re.S)
STEP = re.compile(r"^// Step (\d+):")


def steps(path: Path) -> dict[int, str]:
    out: dict[int, list[str]] = {0: []}
    current = 0
    for line in path.read_text().splitlines():
        m = STEP.match(line)
        if m:
            current = int(m.group(1))
            out[current] = []
        out[current].append(line)
    text = {}
    for n, lines in out.items():
        while lines and not lines[-1].strip():
            lines.pop()
        text[n] = "\n".join(lines) + "\n"
    return text


def main() -> int:
    if len(sys.argv) != 3 or sys.argv[1] not in ("--check", "--write"):
        print(__doc__, file=sys.stderr)
        return 2
    mode, source = sys.argv[1], Path(sys.argv[2])
    guides = sorted((source / "docs").glob("adding-a-*.md"))
    if not guides:
        print(f"guide_snippets: no docs/adding-a-*.md under {source}", file=sys.stderr)
        return 1
    bad = 0
    for guide in guides:
        text = guide.read_text()
        count = 0

        def replace(m: re.Match) -> str:
            nonlocal bad, count
            count += 1
            path, n = source / m.group(1), int(m.group(2))
            if not path.is_file():
                print(f"guide_snippets: {guide.name}: no file {m.group(1)}", file=sys.stderr)
                bad += 1
                return m.group(0)
            want = steps(path).get(n)
            if want is None:
                print(f"guide_snippets: {guide.name}: {m.group(1)} has no step {n}",
                      file=sys.stderr)
                bad += 1
                return m.group(0)
            if m.group(3) != want:
                if mode == "--check":
                    print(f"guide_snippets: {guide.name}: the copy of {m.group(1)} step {n} "
                          "differs from the file; regenerate with tests/docs/guide_snippets.py "
                          "--write .", file=sys.stderr)
                    bad += 1
                return m.group(0)[: m.start(3) - m.start(0)] + want + "```"
            return m.group(0)

        new = SNIPPET.sub(replace, text)
        if count == 0:
            print(f"guide_snippets: {guide.name} quotes no example", file=sys.stderr)
            bad += 1
        if mode == "--write" and new != text:
            guide.write_text(new)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
