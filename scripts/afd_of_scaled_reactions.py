#!/usr/bin/env python3
"""Would B score better moving more? The held-out AFD of a leave-one-subject-out crossval's
reactions with B's motion from its first frame scaled by each gain: the whole of it, only
B's path (the torso's way through the room) or only B's pose about the torso.

Every held-out clip is generated as `reactgan react` would (the Python module, the clip's
recorded B as the start), then B's displacement from its first frame is multiplied by each
gain and scored against the recording (AFD, m^2: per class over the seven units' clips, and
the mean over the classes). A gain above 1 that lowers the AFD says B moves too little in
the right direction; one below 1 that lowers it says B's motion errs more than it helps.

A second table scales each clip by a gain of its own, read off the recording (oracles, not
something a model could do): the gain that makes B move exactly as far as the recorded B
(its mean joint distance from the first frame), and the gain with the lowest AFD for that
clip. The first says what knowing how much the person moved is worth while B moves the
model's way; the second what the model's way is worth at the best amount.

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


def movement(x):
    """The mean distance of x's joints from its first frame (m)."""
    return float(np.mean(np.linalg.norm(x - x[:1], axis=-1)))


def oracle_gains(g, b):
    """(the gain that makes g move as far as b, the gain with g's lowest AFD against b)."""
    motion, wanted = g - g[:1], b - g[:1]
    matching = movement(b) / max(movement(g), 1e-9)
    best = max(0.0, float(np.sum(motion * wanted) / max(np.sum(motion * motion), 1e-12)))
    return matching, best


def print_oracles(per_clip):
    print("\nEach clip's B scaled by a gain of its own, read off the recording: AFD (m^2), median gain")
    print(f"{'class':14s}{'model':>8s}{'as far as recorded':>24s}{'AFD-best gain':>20s}{'still':>8s}")
    means = []
    for label, rows in sorted(per_clip.items()):
        m, gains = np.mean(rows, 0), np.median(np.asarray(rows)[:, 4:], 0)
        means.append(m)
        print(f"{CLASS_NAMES.get(label, label):14s}{m[0]:8.4f}{m[1]:14.4f} (x{gains[0]:.2f})"
              f"{m[2]:12.4f} (x{gains[1]:.2f}){m[3]:8.4f}")
    m = np.mean(means, 0)
    print(f"{'mean':14s}{m[0]:8.4f}{m[1]:24.4f}{m[2]:20.4f}{m[3]:8.4f}")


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
    per_class, per_clip = {}, {}
    for _model, label, _a, b, _fps, g in held_out_reactions(args.data, args.crossval):
        per_class.setdefault(label, []).append(
            [[afd(m, b) for m in scaled(g, gain)] for gain in gains])
        matching, best = oracle_gains(g, b)
        still = np.repeat(b[:1], len(b), 0)
        per_clip.setdefault(label, []).append(
            [afd(g, b), afd(scaled(g, matching)[0], b), afd(scaled(g, best)[0], b), afd(still, b),
             matching, best])
    print("AFD (m^2) with B's motion scaled by each gain: whole / path only / pose only")
    print(f"{'class':14s}" + "".join(f"{gain:>24g}" for gain in gains))
    means = {label: np.mean(rows, 0) for label, rows in sorted(per_class.items())}
    for label, m in means.items():
        print(f"{CLASS_NAMES.get(label, label):14s}" +
              "".join(f"  {w:.4f} / {p:.4f} / {q:.4f}" for w, p, q in m))
    overall = np.mean(list(means.values()), 0)
    print(f"{'mean':14s}" + "".join(f"  {w:.4f} / {p:.4f} / {q:.4f}" for w, p, q in overall))
    print_oracles(per_clip)


if __name__ == "__main__":
    main()
