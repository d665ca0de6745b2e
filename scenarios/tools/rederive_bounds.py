#!/usr/bin/env python3
"""Rewrites the `expect:` section of every scenario file from a suite run's JSON results.

    for r in 1.00 0.90 0.93 0.95 0.97 1.03 1.05 1.07 1.10; do
      build/scenarios/footfall suite --out /tmp/rb/s$r --fresh --no-progress \
          --set integrator.rtol=${r}e-3
    done
    dirs=$(for r in 1.00 0.90 0.93 0.95 0.97 1.03 1.05 1.07 1.10; do echo /tmp/rb/s$r; done | paste -sd,)
    python3 scenarios/tools/rederive_bounds.py $dirs scenarios/suite/*.yaml

The first directory is the nominal run (its values go into the comments); the bounds are
computed from the worst value of each metric over all the directories given, so a
round-off-level change of the integrator (the closed loop is chaotic under quantized
encoders) does not fail the suite. Nine runs, not three: with three (nominal, 0.9x, 1.1x) a
change of the mass matrix's rounding alone took step_down/timed's roll from 2.2 to 4.5 deg
(one early rear-foot contact while the front feet stepped down), past the bound, while eight
other tolerances in [0.9, 1.1] x 10^-3 gave 2.1-2.8 deg.

Run it when the code changes a measured number on purpose (the bounds lock in regressions;
the README states the gap to the paper). One rule for every file, so the margins say how much
a result may move before the suite fails, not what we hoped for:

  accuracy_min, paper_accuracy_min   measured - 0.01, floored to 0.001
  touchdown/liftoff_delay_mean_max   measured + 4 ms, rounded up to 1 ms
  touchdown/liftoff_delay_p95_max    max(1.5 x measured, measured + 5 ms), rounded up to 1 ms
                                     (the 95th percentile, metrics.hpp). The single worst delay
                                     is not bounded, only reported in the comment: it is one
                                     sample and flips under round-off-level integrator changes
                                     (see the suite section of the README)
  missed_max                         measured + 2
  false_detections_max               measured + 5 (a count of single flickers: with the
                                     integrator's rtol moved by 10 % step_down/timed went 1 -> 5)
  roll_max_deg, pitch_max_deg        max(3, 1.5 x measured + 0.5), rounded up to 1 deg
  settled_swing_rms_discrete_max_N   measured + 1 N, rounded up to 0.5 N
  settled_swing_rms_ratio_min        measured - 0.1, floored to 0.05 (paper: 2.1)
  vx_min_m_s                         90 % of the measured mean speed (moving scenarios only)
  falls                              0;  rejected_max 0
Each mode's block starts with a comment holding the measured values.
"""
import json
import math
import pathlib
import re
import sys


def floor_to(x, step):
    return math.floor(x / step + 1e-9) * step


def ceil_to(x, step):
    return math.ceil(x / step - 1e-9) * step


def fmt(x):
    return f"{x:.3f}".rstrip("0").rstrip(".") if isinstance(x, float) else str(x)


def block(m, w, moving, n_runs):
    acc, win = m["accuracy"], m.get("paper_accuracy")
    td, td_max, lo = m["touchdown_delay_mean"], m["touchdown_delay"], m["liftoff_delay_mean"]
    td95, lo95 = m["touchdown_delay_p95"], m["liftoff_delay_p95"]
    roll, pitch = m["roll"], m["pitch"]
    sd, ratio, vx = m["settled_swing_rms_discrete"], m["settled_swing_rms_ratio"], m["vx"]
    comment = (f"    # measured: accuracy {acc:.4f}" + (f", paper window {win:.4f}" if win is not None else "")
               + f"; touchdown delay mean {td:.1f} ms, p95 {td95:.0f} ms, max {td_max:.0f} ms;\n"
               f"    # lift-off delay mean {lo:.1f} ms, p95 {lo95:.0f} ms; "
               f"missed {m['missed']:.0f}, false {m['false_detections']:.0f}, bounces {m['bounces']:.0f}; "
               f"roll {roll:.2f} deg, pitch {pitch:.2f} deg;\n"
               f"    # settled-swing RMS continuous/discrete {m['settled_swing_rms_continuous']:.2f}/{sd:.2f} N "
               f"(ratio {ratio:.2f}; paper 8.7 / 4.1 = 2.1); mean vx {vx:.3f} m/s\n")
    if n_runs > 1:
        comment += (f"    # bounds from the worst of {n_runs} runs (nominal and the integrator's rtol "
                    "moved by up to +-10 %)\n")
    m = w
    acc, win = m["accuracy"], m.get("paper_accuracy")
    td, lo = m["touchdown_delay_mean"], m["liftoff_delay_mean"]
    td95, lo95 = m["touchdown_delay_p95"], m["liftoff_delay_p95"]
    roll, pitch = m["roll"], m["pitch"]
    sd, ratio, vx = m["settled_swing_rms_discrete"], m["settled_swing_rms_ratio"], m["vx"]
    lines = [comment + "    falls: 0",
             f"    accuracy_min: {fmt(floor_to(acc - 0.01, 0.001))}"]
    if win is not None:
        lines.append(f"    paper_accuracy_min: {fmt(floor_to(win - 0.01, 0.001))}")
    lines += [f"    touchdown_delay_mean_max_ms: {ceil_to(td + 4, 1):.0f}",
              f"    touchdown_delay_p95_max_ms: {ceil_to(max(1.5 * td95, td95 + 5), 1):.0f}",
              f"    liftoff_delay_mean_max_ms: {ceil_to(lo + 4, 1):.0f}",
              f"    liftoff_delay_p95_max_ms: {ceil_to(max(1.5 * lo95, lo95 + 5), 1):.0f}",
              f"    missed_max: {m['missed'] + 2:.0f}",
              f"    false_detections_max: {m['false_detections'] + 5:.0f}",
              f"    roll_max_deg: {max(3, ceil_to(1.5 * roll + 0.5, 1)):.0f}",
              f"    pitch_max_deg: {max(3, ceil_to(1.5 * pitch + 0.5, 1)):.0f}",
              f"    settled_swing_rms_discrete_max_N: {fmt(ceil_to(sd + 1, 0.5))}",
              f"    settled_swing_rms_ratio_min: {fmt(floor_to(ratio - 0.1, 0.05))}"]
    if moving:
        lines.append(f"    vx_min_m_s: {fmt(floor_to(0.9 * vx, 0.01))}   # 90 % of the measured mean speed")
    return "\n".join(lines) + "\n"


# Metrics where a lower value is worse (the bound is a minimum); every other one is bounded
# from above.
LOWER_IS_WORSE = {"accuracy", "paper_accuracy", "settled_swing_rms_ratio", "vx"}


def worst(runs):
    out = dict(runs[0])
    for m in runs[1:]:
        for k, v in m.items():
            if v is None or out.get(k) is None or not isinstance(v, (int, float)):
                continue
            out[k] = min(out[k], v) if k in LOWER_IS_WORSE else max(out[k], v)
    return out


def main():
    dirs = [pathlib.Path(d) for d in sys.argv[1].split(",")]
    out_dir, files = dirs[0], sys.argv[2:]
    for f in files:
        path = pathlib.Path(f)
        text = path.read_text()
        name_match = re.search(r"^name:\s*(\S+)", text, re.M)
        name = name_match.group(1) if name_match else path.stem
        moving = re.search(r"v_forward:\s*([-0-9.e]+)", text)
        moving = moving is not None and abs(float(moving.group(1))) > 0
        head = text[: text.index("\nexpect:") + 1] if "\nexpect:" in text else text.rstrip("\n") + "\n"
        modes = [m for m in ("timed", "event") if (out_dir / f"{name}.{m}.json").exists()]
        body = "expect:\n  rejected_max: 0\n"
        for mode in modes:
            runs = [json.loads((d / f"{name}.{mode}.json").read_text())["metrics"] for d in dirs]
            body += f"  {mode}:\n" + block(runs[0], worst(runs), moving, len(dirs))
        path.write_text(head + body)
        print(f"{path}: {', '.join(modes)}")


if __name__ == "__main__":
    main()
