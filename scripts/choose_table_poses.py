#!/usr/bin/env python3
# Chooses head poses for lookup tables: greedily, the pose (and its mirror, pan negated, for the
# other front paw) that adds the most to the smaller paw's usable reach zone, as
# `pawprint reach-zone --config C --head ...` computes it from those poses alone. A maintainer's
# tool (python3, not run by CI): it printed the poses of configs/reach_mark_lut.yaml's tables
# (docs/reach_mark.md, "The lookup tables"). About 80 s per pose on 2 cores.
#
#   python3 scripts/choose_table_poses.py --pawprint build/pawprint \
#       --config configs/reach_mark.yaml --poses 10
#
# The config only gives the robot, the posture and the reach instances: use one whose mapper maps
# from any pose (calibration), or its tables' poses would be used in place of --head.
import argparse
import itertools
import json
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor


def usable_cm2(args, poses):
    """The smaller front paw's usable area (cm2) seen from `poses` and their mirrors."""
    cmd = [args.pawprint, "reach-zone", "--config", args.config, "--json"]
    for tilt, pan, nod in poses:
        cmd += [f"--head={tilt:.2f},{pan:.2f},{nod:.2f}", f"--head={tilt:.2f},{-pan:.2f},{nod:.2f}"]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode not in (0, 1):  # 1: a paw has no usable area (0 cm2)
        sys.exit(f"reach-zone failed ({run.returncode}): {run.stderr.strip()}")
    return min(p["usable_cm2"] for p in json.loads(run.stdout)["paws"])


def grid(text):
    lo, hi, step = (float(v) for v in text.split(":"))
    n = int(round((hi - lo) / step)) + 1
    return [round(lo + i * step, 3) for i in range(n)]


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--pawprint", default="build/pawprint")
    ap.add_argument("--config", required=True)
    ap.add_argument("--poses", type=int, default=10, help="poses per front paw")
    ap.add_argument("--tilts", default="-1.45:-0.65:0.05", help="LO:HI:STEP (rad)")
    ap.add_argument("--pans", default="0:1.5:0.1", help="LO:HI:STEP (rad), the left paw's side")
    ap.add_argument("--nods", default="-0.26:-0.26:1", help="LO:HI:STEP (rad)")
    args = ap.parse_args()
    candidates = list(itertools.product(grid(args.tilts), grid(args.pans), grid(args.nods)))
    chosen, best = [], 0.0
    with ThreadPoolExecutor(2) as pool:
        for n in range(1, args.poses + 1):
            scored = list(pool.map(lambda c: (usable_cm2(args, chosen + [c]), c), candidates))
            area, pose = max(scored)
            if area <= best:
                break  # no pose adds anything
            chosen.append(pose)
            best = area
            print(f"{n}: tilt {pose[0]:.2f}, pan ±{pose[1]:.2f}, nod {pose[2]:.2f} rad: "
                  f"{area:.1f} cm2 per paw", flush=True)


if __name__ == "__main__":
    main()
