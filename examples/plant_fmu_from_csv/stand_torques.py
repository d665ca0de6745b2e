#!/usr/bin/env python3
"""Joint torques of a `footfall stand` trace as an input CSV for the plant FMU.

Usage: stand_torques.py TRACE.csv OUT.csv [--fmi2]

TRACE.csv is `footfall stand --out TRACE.csv`: its tau_* columns are the torques commanded at
each sample t and held over (t, t + h]. OUT.csv has `time` and the plant FMU's input tau_joint:
one cell of 12 space-separated values (FMI 3, fmusim's array format), or the 12 scalars
tau_joint[0] .. tau_joint[11] (--fmi2). The numbers are copied as written (17 significant
digits), so the FMU gets exactly the torques the stand applied.
"""
import csv
import sys


def main(argv):
    if len(argv) not in (3, 4) or (len(argv) == 4 and argv[3] != "--fmi2"):
        sys.stderr.write(__doc__)
        return 2
    fmi2 = len(argv) == 4
    with open(argv[1], newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    if not rows or rows[0][0] != "t[s]":
        sys.stderr.write(f"{argv[1]}: not a footfall stand trace (no t[s] column)\n")
        return 2
    tau = [i for i, name in enumerate(rows[0]) if name.startswith("tau_")][:12]
    if len(tau) != 12:
        sys.stderr.write(f"{argv[1]}: {len(tau)} tau_* columns, the plant FMU takes 12\n")
        return 2
    with open(argv[2], "w", newline="") as f:
        if fmi2:
            f.write("time," + ",".join(f"tau_joint[{j}]" for j in range(12)) + "\n")
            for r in rows[1:]:
                f.write(r[0] + "," + ",".join(r[i] for i in tau) + "\n")
        else:
            f.write('"time","tau_joint"\n')
            for r in rows[1:]:
                f.write(r[0] + "," + " ".join(r[i] for i in tau) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
