#!/usr/bin/env python3
"""Would B score better moving more? The held-out AFD of a leave-one-subject-out crossval's
reactions with B's motion from its first frame scaled by each gain: the whole of it, only
B's path (the torso's way through the room) or only B's pose about the torso.

Every held-out clip is generated as `reactgan react` would (the Python module, the clip's
recorded B as the start), then B's displacement from its first frame is multiplied by each
gain and scored against the recording (AFD, m^2: per class over the seven units' clips, and
the mean over the classes). A gain above 1 that lowers the AFD says B moves too little in
the right direction; one below 1 that lowers it says B's motion errs more than it helps.

Usage (from the repository, after a build and `reactgan crossval --split loso --out DIR`):

  PYTHONPATH=build/python /usr/bin/python3 scripts/afd_of_scaled_reactions.py \\
      ../shared/data/sbu DIR [--gains 0.8,1,1.2]
"""
import numpy as np

from afd_path_and_pose import TORSO, afd, arguments_only, held_out_reactions, script_parser

CLASS_NAMES = {"03": "kicking", "04": "pushing", "05": "shaking hands", "07": "exchanging",
               "08": "punching"}


def scaled(g, gain):
    """(whole, path only, pose only): g's motion from its first frame scaled by gain."""
    first = g[:1]
    path = g[:, TORSO:TORSO + 1] - first[:, TORSO:TORSO + 1]
    pose = g - g[:, TORSO:TORSO + 1] - (first - first[:, TORSO:TORSO + 1])
    return first + gain * (g - first), g + (gain - 1) * path, g + (gain - 1) * pose


def main():
    parser = script_parser(__doc__)
    parser.add_argument("data", help="the SBU copy crossval ran on")
    parser.add_argument("crossval", help="crossval's --out folder (--split loso)")
    parser.add_argument("--gains", default="0.8,1,1.1,1.2,1.3",
                        help="comma-separated gains on B's motion (default 0.8,1,1.1,1.2,1.3)")
    args = parser.parse_args()
    gains = [float(gain) for gain in args.gains.split(",")]
    if arguments_only(args):
        return
    per_class = {}
    for _model, label, _a, b, _fps, g in held_out_reactions(args.data, args.crossval):
        per_class.setdefault(label, []).append(
            [[afd(m, b) for m in scaled(g, gain)] for gain in gains])
    print("AFD (m^2) with B's motion scaled by each gain: whole / path only / pose only")
    print(f"{'class':14s}" + "".join(f"{gain:>24g}" for gain in gains))
    means = {label: np.mean(rows, 0) for label, rows in sorted(per_class.items())}
    for label, m in means.items():
        print(f"{CLASS_NAMES.get(label, label):14s}" +
              "".join(f"  {w:.4f} / {p:.4f} / {q:.4f}" for w, p, q in m))
    overall = np.mean(list(means.values()), 0)
    print(f"{'mean':14s}" + "".join(f"  {w:.4f} / {p:.4f} / {q:.4f}" for w, p, q in overall))


if __name__ == "__main__":
    main()
