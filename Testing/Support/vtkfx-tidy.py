#!/usr/bin/env python3
"""The checks of .clang-tidy on every C++ file built here (ctest build.tidy), skipping the
translation units that passed before exactly as they are now.

A translation unit's key is the SHA-256 of what clang-tidy reads: its preprocessed text (the
file with every header it includes, from its own compile command with -E), that command's
flags, .clang-tidy and clang-tidy's version. Testing/Tidy/passed.txt lists the keys that passed
(committed, so a fresh clone's CI skips them too); a unit whose key is not there is checked,
and any warning fails the run. A change to a file, a header it includes, a flag, the checks
or clang-tidy changes the key, so a changed unit is always checked. The keys that pass are
written to BUILD/Testing/tidy-passed.txt; `./vtkfx tidy` runs this and copies them into
Testing/Tidy/passed.txt (commit it with the change).

usage: vtkfx-tidy.py CLANG_TIDY BUILD_DIR SOURCE_DIR REGEX [--all]
"""
import hashlib
import json
import os
import re
import shlex
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor


def preprocess_command(entry):
    args = entry["arguments"] if "arguments" in entry else shlex.split(entry["command"])
    out, skip = [], False
    for a in args:
        if skip:
            skip = False
            continue
        if a in ("-o", "-MF", "-MT", "-MQ"):
            skip = True
            continue
        if a in ("-c", "-MD", "-MMD") or a.startswith("-o"):
            continue
        out.append(a)
    return out + ["-E", "-P"], [a for a in out if a.startswith("-")]


def key(entry, salt, places):
    """The unit's key, with the checkout's and the build's paths (in __FILE__, in -I flags)
    replaced by names, so that a clone elsewhere (CI's) has the same keys."""
    command, flags = preprocess_command(entry)
    run = subprocess.run(command, cwd=entry["directory"], capture_output=True)
    if run.returncode != 0:
        return None  # clang-tidy will say why
    text = run.stdout
    flat = "\0".join(flags)
    for path, name in places:
        text = text.replace(path.encode(), name.encode())
        flat = flat.replace(path, name)
    h = hashlib.sha256(salt)
    h.update(flat.encode())
    h.update(b"\0")
    h.update(text)
    return h.hexdigest()


def main():
    if len(sys.argv) < 5:
        print(__doc__, file=sys.stderr)
        return 2
    tidy, build, source, pattern = sys.argv[1:5]
    everything = "--all" in sys.argv[5:]
    jobs = max(1, int(os.environ.get("VTKFX_JOBS", "2")))
    with open(os.path.join(build, "compile_commands.json")) as f:
        entries = [e for e in json.load(f) if re.search(pattern, e["file"])]
    with open(os.path.join(source, ".clang-tidy"), "rb") as f:
        config = f.read()
    version = subprocess.run([tidy, "--version"], capture_output=True).stdout
    salt = config + b"\0" + version + b"\0"
    passed_file = os.path.join(source, "Testing", "Tidy", "passed.txt")
    known = set()
    if os.path.exists(passed_file) and not everything:
        with open(passed_file) as f:
            known = {line.split()[0] for line in f if line.strip() and not line.startswith("#")}
    # the longer path first: the build folder may lie inside the checkout
    places = sorted([(os.path.realpath(build), "@BUILD@"), (os.path.realpath(source), "@SOURCE@")],
                    key=lambda p: -len(p[0]))
    with ThreadPoolExecutor(jobs) as pool:
        keys = list(pool.map(lambda e: key(e, salt, places), entries))
    todo = [(e, k) for e, k in zip(entries, keys) if k is None or k not in known]
    print(f"vtkfx-tidy: {len(entries)} translation units, {len(entries) - len(todo)} passed "
          f"before as they are now, {len(todo)} to check", flush=True)

    def check(item):
        e, k = item
        run = subprocess.run([tidy, "-quiet", "-p", build, e["file"]], capture_output=True,
                             text=True)
        warned = run.returncode != 0 or re.search(r"(warning|error): ", run.stdout)
        return e["file"], k, run.returncode == 0 and not warned, run.stdout + run.stderr

    failed = 0
    new = {}
    with ThreadPoolExecutor(jobs) as pool:
        for file, k, ok, text in pool.map(check, todo):
            name = os.path.relpath(file, source)
            if ok:
                if k:
                    new[k] = name
                continue
            failed += 1
            print(f"vtkfx-tidy: {name}:\n{text}", flush=True)
    lines = {k: os.path.relpath(e["file"], source) for e, k in zip(entries, keys) if k in known}
    lines.update(new)
    os.makedirs(os.path.join(build, "Testing"), exist_ok=True)
    with open(os.path.join(build, "Testing", "tidy-passed.txt"), "w") as f:
        f.write("# the translation units that passed .clang-tidy: key (SHA-256 of what clang-tidy "
                "reads), file (Testing/Support/vtkfx-tidy.py)\n")
        for k, name in sorted(lines.items(), key=lambda kv: kv[1]):
            f.write(f"{k} {name}\n")
    if failed:
        print(f"vtkfx-tidy: {failed} of {len(todo)} checked have warnings", file=sys.stderr)
        return 1
    print(f"vtkfx-tidy: all {len(todo)} checked pass")
    return 0


if __name__ == "__main__":
    sys.exit(main())
