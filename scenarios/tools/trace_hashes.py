#!/usr/bin/env python3
"""Hashes of every suite trace (scenario x mode) and the main job's traces, for refactors that
must not change results: run it before and after, on the same machine, and diff.

    python3 scenarios/tools/trace_hashes.py build/scenarios/footfall > before.txt
    ... change the code, rebuild ...
    python3 scenarios/tools/trace_hashes.py build/scenarios/footfall > after.txt
    diff before.txt after.txt

Each line: SHA-256 of the trace's header and sample rows (the `# footfall-trace:` trailer is
left out: it names the build), then the file name. The first line names the CPU, because the
same binary can give other bits on another CPU (glibc's libm picks FMA code paths by CPU),
so hashes are only comparable on one machine.
"""
import hashlib
import pathlib
import subprocess
import sys
import tempfile


def cpu_model():
    for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return "unknown"


def trace_hash(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for line in f:
            if not line.startswith(b"# footfall-trace:"):
                h.update(line)
    return h.hexdigest()


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: trace_hashes.py FOOTFALL_BINARY")
    exe = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([exe, "suite", "--out", tmp + "/suite", "--traces", "--fresh",
                        "--no-progress"], check=True, stdout=subprocess.DEVNULL)
        subprocess.run([exe, "main", "--out", tmp + "/main"], check=True,
                       stdout=subprocess.DEVNULL)
        print("# cpu:", cpu_model())
        for d in ("suite", "main"):
            for p in sorted(pathlib.Path(tmp, d).glob("*.csv")):
                print(trace_hash(p), d + "/" + p.name)


if __name__ == "__main__":
    main()
