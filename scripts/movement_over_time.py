#!/usr/bin/env python3
"""When B moves: the recorded and the generated B's movement over each clip's time, beside
A's, per class, over the held-out clips of a leave-one-subject-out crossval.

Movement at a frame is the mean joint distance from the character's first frame, split in
two: B's pose about the torso (each joint's offset from the torso, against the first
frame's) and B's path (the torso's way over the floor). Each clip's curve is sampled at 11
points from its first frame (0) to its last (1), so that clips of any length average
together, and the curves are averaged over the class's clips (cm). A B that reacts follows
A's curve, rising as A strikes and easing after; a B that ignores A's timing rises at an
even rate from the first frame to the last. The last column, "half", is the point of the
clip by which the mean curve reaches half its peak.

With --idle SECONDS, each clip's A also stands still for that long before the clip and
after it (its first and last frames held), as a mocap take opens and ends with idle, and
the script says how far B moves before A does and after A has stopped (from where B stood
when A stopped), and the AFD of B's reaction during the clip against the recording, beside
the AFD without the idle.

Usage (from the repository, after a build and `reactgan crossval --split loso --out DIR`):

  PYTHONPATH=build/python /usr/bin/python3 scripts/movement_over_time.py ../shared/data/sbu DIR
  PYTHONPATH=build/python /usr/bin/python3 scripts/movement_over_time.py --idle 1 ../shared/data/sbu DIR
"""
import sys

import numpy as np

import reactgan
from afd_path_and_pose import afd, arguments_only, held_out_reactions, script_parser

TORSO = reactgan.joint_names.index("torso")
POINTS = np.linspace(0.0, 1.0, 11)


def pose_movement(m):
    about_torso = m - m[:, TORSO:TORSO + 1]
    return np.linalg.norm(about_torso - about_torso[:1], axis=2).mean(1)


def path_movement(m):
    return np.linalg.norm((m[:, TORSO] - m[:1, TORSO])[:, [0, 2]], axis=1)


def sampled(curve):
    return np.interp(POINTS, np.linspace(0.0, 1.0, len(curve)), curve)


def half_point(curve):
    """The first sampled point of the clip where the curve reaches half its peak."""
    return float(POINTS[np.argmax(curve >= 0.5 * curve.max())]) if curve.max() > 0 else 0.0


def main():
    parser = script_parser(__doc__)
    parser.add_argument("data", help="the SBU copy crossval ran on")
    parser.add_argument("crossval", help="crossval's --out folder (--split loso)")
    parser.add_argument("--idle", type=float, default=0.0,
                        help="also react to A standing still this many seconds before and after")
    args = parser.parse_args()
    if not 0.0 <= args.idle <= 10.0:
        sys.exit(f"--idle {args.idle}: give 0-10 seconds")
    if arguments_only(args):
        return
    curves = {}  # label -> [[pose, path] x (recorded, generated, A)] per clip
    idles = {}  # label -> [B moves before A (m), after A (m), AFD during the clip, without]
    for model, label, a, b, fps, g in held_out_reactions(args.data, args.crossval):
        curves.setdefault(label, []).append(
            [[sampled(part(m)) for part in (pose_movement, path_movement)] for m in (b, g, a)])
        if args.idle > 0:
            pad = int(round(args.idle * fps))
            held = np.concatenate([np.repeat(a[:1], pad, 0), a, np.repeat(a[-1:], pad, 0)])
            idle = np.asarray(model.react(held, start=b))
            stop = pad + len(a) - 1  # A's last moving frame
            moved = lambda m, at: np.linalg.norm(m - m[at:at + 1], axis=2).mean(1).max()
            idles.setdefault(label, []).append(
                [moved(idle[:pad + 1], 0), moved(idle[stop:], 0),
                 afd(idle[pad:pad + len(a)], b), afd(g, b)])
    print("SBU class folders: 03 kicking, 04 pushing, 05 shaking hands, 07 exchanging, 08 punching")
    print("movement (cm) at 0, 0.1, ..., 1 of the clip; half: where the curve reaches half its peak")
    for label, clips in sorted(curves.items()):
        mean = np.mean(clips, 0) * 100.0
        for part, part_name in enumerate(("pose", "path")):
            for who, who_name in enumerate(("recorded B", "generated B", "A")):
                curve = mean[who, part]
                values = " ".join(f"{v:5.1f}" for v in curve)
                print(f"{label} {part_name} {who_name:11s} {values}   half {half_point(curve):.1f}")
    if idles:
        print(f"with A standing still for {args.idle:g} s before and after:")
        print("class  B moves before A (cm)  after A stops (cm)  AFD during the clip  without idle")
        for label, rows in sorted(idles.items()):
            m = np.mean(rows, 0)
            print(f"{label:5s} {m[0] * 100:21.1f} {m[1] * 100:19.1f} {m[2]:20.4f} {m[3]:13.4f}")


if __name__ == "__main__":
    main()
