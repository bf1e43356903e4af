#!/usr/bin/env python3
"""Seeds from the test sources: every run of adjacent C++ string literals ("a" "b" joined, escapes decoded) that
matches a pattern, one file each. Usage: extract_test_strings.py OUT_DIR REGEX FILE.cpp... (scripts/fuzz runs it)."""
import hashlib
import pathlib
import re
import sys

LITERAL = re.compile(r'"((?:[^"\\\n]|\\.)*)"')
BETWEEN = re.compile(r'\s*')  # what may separate the literals of one run
ESCAPES = {'n': '\n', 't': '\t', 'r': '\r', '0': '\0', '\\': '\\', '"': '"', "'": "'", 'a': '\a', 'b': '\b',
           'f': '\f', 'v': '\v', '?': '?'}


def decode(body):
    out, i = [], 0
    while i < len(body):
        c = body[i]
        if c != '\\':
            out.append(c)
            i += 1
            continue
        e = body[i + 1]
        if e == 'x':
            j = i + 2
            while j < len(body) and body[j] in '0123456789abcdefABCDEF':
                j += 1
            out.append(chr(int(body[i + 2:j], 16) & 0xFF))
            i = j
        elif e in '01234567':
            j = i + 1
            while j < len(body) and j < i + 4 and body[j] in '01234567':
                j += 1
            out.append(chr(int(body[i + 1:j], 8) & 0xFF))
            i = j
        else:
            out.append(ESCAPES.get(e, e))
            i += 2
    return ''.join(out)


def runs(source):
    """The joined text of every run of adjacent literals in `source`."""
    pos = 0
    while True:
        m = LITERAL.search(source, pos)
        if not m:
            return
        parts, end = [decode(m.group(1))], m.end()
        while True:
            gap = BETWEEN.match(source, end)
            nxt = LITERAL.match(source, gap.end())
            if not nxt:
                break
            parts.append(decode(nxt.group(1)))
            end = nxt.end()
        yield ''.join(parts)
        pos = end


def main():
    out, pattern, files = pathlib.Path(sys.argv[1]), re.compile(sys.argv[2], re.S), sys.argv[3:]
    out.mkdir(parents=True, exist_ok=True)
    count = 0
    for name in files:
        for text in runs(pathlib.Path(name).read_text(encoding='utf-8', errors='replace')):
            if pattern.search(text):
                data = text.encode('latin-1', errors='replace')
                (out / ('test_' + hashlib.sha1(data).hexdigest()[:16])).write_bytes(data)
                count += 1
    print(f'{count} strings from {len(files)} test files')


if __name__ == '__main__':
    main()
