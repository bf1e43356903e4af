#!/usr/bin/env python3
"""Seeds made from large shared data files (scripts/fuzz runs it):
  make_seeds.py sysid OUT_DIR LOG.json...  each SysId log with every test cut to its first 12 rows
  make_seeds.py cdr OUT_DIR BAG.db3...     the CDR bytes of the first 20 messages of each sqlite3 bag file"""
import json
import pathlib
import sqlite3
import sys

SYSID_TESTS = ("slow-forward", "slow-backward", "fast-forward", "fast-backward")


def sysid(out, names):
    for name in names:
        log = json.loads(pathlib.Path(name).read_text())
        for test in SYSID_TESTS:
            if isinstance(log.get(test), list):
                log[test] = log[test][:12]
        (out / pathlib.Path(name).name).write_text(json.dumps(log))


def cdr(out, names):
    for name in names:
        with sqlite3.connect(f"file:{name}?mode=ro", uri=True) as db:
            for i, (data,) in enumerate(db.execute("SELECT data FROM messages LIMIT 20")):
                (out / f"{pathlib.Path(name).stem}_cdr_{i}").write_bytes(data)


if __name__ == "__main__":
    kind, out = sys.argv[1], pathlib.Path(sys.argv[2])
    {"sysid": sysid, "cdr": cdr}[kind](out, sys.argv[3:])
