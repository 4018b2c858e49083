#!/usr/bin/env python3
"""Would B score better if its hands met A's? The held-out AFD and the network's own closest
hand approach of a leave-one-subject-out crossval's reactions, with a second, stronger hand
reach applied after the model's, per class.

Every held-out clip is generated as `reactgan react` would (the Python module, the clip's
recorded B as the start, no contact solver), then each of B's hands closes its gap to A's
nearer hand as the model's own hand reach does (runtime/hand_reach.h), at full strength:

  share = max(0, 1 - contact / d) / (1 + exp((d - radius) / softness)),

the elbow following by half the hand's step. Each --reach is radius,softness,contact in
metres; the shipped model's hand reach learns about 0.37,0.066,0.05. A reach that brings
the hands to the recording's closest approach and lowers the AFD says the model holds its
hands back; one that raises the AFD says meeting A's hands where the model puts them costs
more than it gains.

Usage (from the repository, after a build and `reactgan crossval --split loso --out DIR`):

  PYTHONPATH=build/python /usr/bin/python3 scripts/afd_of_stronger_hand_reach.py \\
      ../shared/data/sbu DIR [--reach 0.45,0.06,0.05 --reach 0.6,0.08,0.05]
"""
import numpy as np

import reactgan
from afd_of_scaled_reactions import CLASS_NAMES
from afd_path_and_pose import afd, arguments_only, held_out_reactions, script_parser

HANDS = [reactgan.joint_names.index(name) for name in ("left_hand", "right_hand")]
ELBOWS = [reactgan.joint_names.index(name) for name in ("left_elbow", "right_elbow")]
NEARNESS = 0.05  # metres: the soft minimum's temperature, as HandReach::kNearness
ELBOW_SHARE = 0.5  # as HandReach::kElbowShare


def closest_approach_cm(a, b):
    """The closest any of B's hands comes to any of A's over the clip (cm)."""
    gaps = np.linalg.norm(a[:, HANDS][:, :, None] - b[:, HANDS][:, None, :], axis=-1)
    return 100.0 * float(gaps.min())


def reached(a, b, radius, softness, contact):
    """b with each hand closed on A's nearer hand by the hand reach's share, at full strength."""
    b = b.copy()
    a_hands = a[:, HANDS]  # [T, 2, 3]
    for hand, elbow in zip(HANDS, ELBOWS):
        to_each = np.linalg.norm(a_hands - b[:, hand][:, None], axis=-1)  # [T, 2]
        weights = np.exp(-(to_each - to_each.min(1, keepdims=True)) / NEARNESS)
        target = (weights[..., None] * a_hands).sum(1) / weights.sum(1, keepdims=True)
        gap = target - b[:, hand]
        distance = np.maximum(np.linalg.norm(gap, axis=-1), 1e-9)
        share = np.clip(1 - contact / distance, 0, None) / (1 + np.exp((distance - radius) / softness))
        step = share[:, None] * gap
        b[:, hand] += step
        b[:, elbow] += ELBOW_SHARE * step
    return b


def reach_setting(text):
    values = [float(value) for value in text.split(",")]
    if len(values) != 3 or min(values) <= 0:
        raise ValueError(f"--reach {text}: give radius,softness,contact in metres, all above 0")
    return tuple(values)


def main():
    parser = script_parser(__doc__)
    parser.add_argument("data", help="the SBU copy crossval ran on")
    parser.add_argument("crossval", help="crossval's --out folder (--split loso)")
    parser.add_argument("--reach", action="append", type=reach_setting,
                        help="radius,softness,contact (m) of the stronger reach; repeat for more "
                             "(default 0.45,0.06,0.05 and 0.6,0.08,0.05)")
    args = parser.parse_args()
    settings = args.reach or [(0.45, 0.06, 0.05), (0.6, 0.08, 0.05)]
    if arguments_only(args):
        return
    per_class = {}
    for _model, label, a, b, _fps, g in held_out_reactions(args.data, args.crossval):
        row = [afd(g, b), closest_approach_cm(a, g), closest_approach_cm(a, b)]
        for setting in settings:
            moved = reached(a, g, *setting)
            row += [afd(moved, b), closest_approach_cm(a, moved)]
        per_class.setdefault(label, []).append(row)
    print("AFD (m^2) / the network's own closest hand approach (cm), class means over clips")
    print(f"{'class':14s}{'recorded':>10s}{'model':>16s}" +
          "".join(f"{'reach ' + ','.join(f'{v:g}' for v in s):>22s}" for s in settings))
    for label, rows in sorted(per_class.items()):
        m = np.mean(rows, 0)
        print(f"{CLASS_NAMES.get(label, label):14s}{m[2]:8.1f}cm{m[0]:9.4f} /{m[1]:5.1f}" +
              "".join(f"{m[3 + 2 * i]:15.4f} /{m[4 + 2 * i]:5.1f}" for i in range(len(settings))))


if __name__ == "__main__":
    main()
