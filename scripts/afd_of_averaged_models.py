#!/usr/bin/env python3
"""What averaging several trained models would give: the held-out AFD (and B's movement) of
each model of two or more leave-one-subject-out crossvals, and of the frame-by-frame mean
of their reactions, unit by unit.

Every held-out clip is generated as `reactgan react` would (the Python module, the clip's
recorded B as the start) by each crossval's model for that subject. AFD is averaged as
crossval's report does: per class within a unit, over classes, then over the seven units.
Movement is B's mean joint distance from its first frame over the clip, per class over all
units, against the recording's.

Usage (from the repository, after a build and two or more `reactgan crossval --split loso`
runs that differ only in --seed or in options):

  PYTHONPATH=build/python /usr/bin/python3 scripts/afd_of_averaged_models.py \\
      ../shared/data/sbu DIR1 DIR2 [DIR3 ...]
"""
import os
import sys

import numpy as np

import reactgan
from afd_path_and_pose import (afd, arguments_only, learnt_clips, script_parser,
                               unit_folder)


def movement(motion):
    return float(np.mean(np.linalg.norm(motion - motion[:1], axis=-1)))


def main():
    parser = script_parser(__doc__)
    parser.add_argument("data", help="the SBU copy the crossvals ran on")
    parser.add_argument("crossvals", nargs="+", help="crossval --split loso --out folders")
    args = parser.parse_args()
    if len(args.crossvals) < 2:
        sys.exit("give two or more crossval folders: one model has nothing to average with")
    if arguments_only(args):
        return
    unit_afd, moves = [], {}
    for subject in range(1, 8):
        units = [unit_folder(d, subject) for d in args.crossvals]
        models = [reactgan.Model(unit) for unit in units]
        per_class = {}
        for label, a, b, _fps in learnt_clips(args.data, units[0], subject):
            reactions = [np.asarray(model.react(a, start=b)) for model in models]
            reactions.append(np.mean(reactions, 0))
            still = np.repeat(b[:1], len(b), 0)
            per_class.setdefault(label, []).append([afd(g, b) for g in reactions] + [afd(still, b)])
            moves.setdefault(label, []).append([movement(b)] + [movement(g) for g in reactions])
        unit_afd.append(np.mean([np.mean(rows, 0) for rows in per_class.values()], 0))
    names = [os.path.basename(os.path.normpath(d)) for d in args.crossvals] + ["averaged", "still"]
    print("held-out subject  " + "  ".join(f"{n:>10s}" for n in names))
    for subject, row in enumerate(unit_afd, 1):
        print(f"{subject:16d}  " + "  ".join(f"{v:10.4f}" for v in row))
    print(f"{'mean':>16s}  " + "  ".join(f"{v:10.4f}" for v in np.mean(unit_afd, 0)))
    print("\nmovement / recorded, per class (SBU folders: 03 kick, 04 push, 05 shake, 07 exchange, 08 punch)")
    for label, rows in sorted(moves.items()):
        m = np.mean(rows, 0)
        print(f"{label:>16s}  " + "  ".join(f"{v / m[0]:10.2f}" for v in m[1:]))


if __name__ == "__main__":
    main()
