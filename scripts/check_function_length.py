#!/usr/bin/env python3
"""Lists every C++ function body longer than a limit (default 60 lines) in the given folders.

A function body is a brace block whose opening line closes a parameter list: `) {`,
`) const {`, `) override {`, `-> T {`, or a lambda's `](...) {`; lambdas inside a function
count towards it. Strings, characters and comments are blanked before braces are counted.
Exits 1 when one is found, naming file, line and length (run by ctest -R function_length).
"""
import argparse
import pathlib
import re
import sys

SIGNATURE_END = re.compile(r"\)\s*(const\s*)?(noexcept\s*)?(override\s*)?(final\s*)?(->\s*[\w:<>,\s&*]+)?\s*\{\s*$")
CONTROL = re.compile(r"^\s*(\}\s*)?(if|for|while|switch|catch|else if|do)\b")


def blank(text):
    """The text with string, character literals and comments replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join("\n" if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = ')' + (m.group(1) if m else '') + '"'
            j = text.find(end, i)
            j = n if j < 0 else j + len(end)
            out.append("".join("\n" if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (j - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def long_functions(path, limit):
    lines = blank(path.read_text()).split("\n")
    found = []
    depth = 0
    open_function = None  # (start line, depth at which its body opened)
    for number, line in enumerate(lines, 1):
        if open_function is None and SIGNATURE_END.search(line) and not CONTROL.match(line):
            open_function = (number, depth)
        depth += line.count("{") - line.count("}")
        if open_function and depth <= open_function[1]:
            length = number - open_function[0] + 1
            if length > limit:
                found.append((open_function[0], length))
            open_function = None
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+")
    parser.add_argument("--limit", type=int, default=60)
    args = parser.parse_args()
    status = 0
    for folder in args.folders:
        for path in sorted(pathlib.Path(folder).rglob("*")):
            if path.suffix not in (".cpp", ".hpp"):
                continue
            for start, length in long_functions(path, args.limit):
                print(f"{path}:{start}: function of {length} lines (limit {args.limit})")
                status = 1
    if status == 0:
        print(f"function length: none over {args.limit} lines")
    return status


if __name__ == "__main__":
    sys.exit(main())
