#!/usr/bin/env python3
"""What a person's reaction scores: the AFD of a real B that reacts as a person does, but not
the way the recording's B did, beside B standing still, per class of an SBU copy.

Each strike's actor is A, as train reads SBU (--roles actor-first): in 55 of SBU's 119
kicks, pushes and punches the file's second skeleton strikes. For each clip, every other
clip of the same class lends its B's reaction:

  same pair     the other takes of the same two people in the same roles (SBU recorded most
                classes two or three times per pair, the two taking turns to strike;
                shaking hands once, so it has none);
  other people  the clips of the class whose two people are neither of this clip's, the
                people a leave-one-subject-out crossval holds out.

The lent B's movement from its first frame, in its A's frame (the torso of A's first frame,
facing across A's hips), is timed to this clip's A by dynamic time warping of the two A's
movements, and placed at this clip's B's first frame in this A's frame. So the reaction
starts where this B stands and moves when this A does; only how it moves is another
person's. The table gives its AFD (m^2) against the recording, the AFD of B standing still,
their ratio, the lent B's movement over the recording's, and the AFD of its pose about the
torso alone (along the recorded path) and of its path alone (the recorded pose along it),
each beside the same for "still" (scripts/afd_path_and_pose.py's split).

A B that moves as much as a person but not as the recorded one did scores this: the bar
against which a model's movement and its AFD are read together.

Usage (from the repository, after a build):

  PYTHONPATH=build/python /usr/bin/python3 scripts/another_take.py ../shared/data/sbu
"""
import glob
import os
import sys

import numpy as np

import reactgan
from afd_path_and_pose import afd, sbu_copy_argument, scores

JOINTS = reactgan.joint_names
TORSO, LEFT_HIP, RIGHT_HIP = (JOINTS.index(n) for n in ("torso", "left_hip", "right_hip"))


def clips_of(data):
    """(people (A, B), class label, A, B) of every clip in an SBU copy, each strike's actor as
    A (train's --roles actor-first)."""
    for folder in sorted(glob.glob(os.path.join(data, "s[0-9][0-9]s[0-9][0-9]"))):
        name = os.path.basename(folder)
        people = (int(name[1:3]), int(name[4:6]))
        for path in sorted(glob.glob(os.path.join(folder, "*", "*", "skeleton_pos.txt"))):
            clip = reactgan.read_motion(path, roles="actor-first")
            yield (people[::-1] if clip.swapped else people, path.split(os.sep)[-3],
                   np.asarray(clip.a), np.asarray(clip.b))


def a_frame(a):
    """(origin, rows of the axes) of A's first frame: the torso, facing across the hips."""
    across = a[0, RIGHT_HIP] - a[0, LEFT_HIP]
    across[1] = 0.0
    across /= max(np.linalg.norm(across), 1e-9)
    up = np.array([0.0, 1.0, 0.0])
    return a[0, TORSO], np.stack([across, up, np.cross(across, up)])


def warp(x, y):
    """For each frame of x, the frame of y that dynamic time warping matches it to."""
    cost = np.linalg.norm(x[:, None] - y[None], axis=2)
    total = np.full((len(x) + 1, len(y) + 1), np.inf)
    total[0, 0] = 0.0
    for i in range(1, len(x) + 1):
        for j in range(1, len(y) + 1):
            total[i, j] = cost[i - 1, j - 1] + min(total[i - 1, j - 1], total[i - 1, j],
                                                   total[i, j - 1])
    matched = [[] for _ in x]
    i, j = len(x), len(y)
    while i > 0 and j > 0:
        matched[i - 1].append(j - 1)
        step = np.argmin([total[i - 1, j - 1], total[i - 1, j], total[i, j - 1]])
        i, j = (i - 1, j - 1) if step == 0 else (i - 1, j) if step == 1 else (i, j - 1)
    return [int(round(np.mean(m))) for m in matched]


def lent(clip, other):
    """other's B reacting to clip's A: timed by clip's A, from clip's B's first frame."""
    (_, _, a, b), (_, _, other_a, other_b) = clip, other
    origin, axes = a_frame(a)
    other_origin, other_axes = a_frame(other_a)
    here = lambda m: (m - origin) @ axes.T
    there = lambda m: (m - other_origin) @ other_axes.T
    moved = lambda m: (m - m[:1]).reshape(len(m), -1)
    frames = warp(moved(here(a)), moved(there(other_a)))
    other_b_moved = there(other_b) - there(other_b)[:1]
    return (here(b)[:1] + other_b_moved[frames]) @ axes + origin


def movement(m):
    return np.linalg.norm(m - m[:1], axis=2).mean()


def main():
    args = sbu_copy_argument(__doc__)
    if args is None:
        return
    clips = list(clips_of(args.data))
    if not clips:
        sys.exit(f"{args.data}: no <set>/<class>/<take>/skeleton_pos.txt in it")
    lenders = {
        "same pair": lambda c, o: o[0] == c[0],
        "other people": lambda c, o: not set(o[0]) & set(c[0]),
    }
    print("SBU class folders: 01 approaching, 02 departing, 03 kicking, 04 pushing, "
          "05 shaking hands, 06 hugging, 07 exchanging, 08 punching")
    print("lent B      class  clips  AFD     still   ratio  movement  pose / still     "
          "path / still")
    for lender, lends in lenders.items():
        rows = {}
        for i, clip in enumerate(clips):
            b = clip[3]
            for j, other in enumerate(clips):
                if i == j or other[1] != clip[1] or not lends(clip, other):
                    continue
                g = lent(clip, other)
                s = scores(b, g)
                rows.setdefault(clip[1], []).append(
                    [afd(g, b), afd(np.repeat(b[:1], len(b), 0), b),
                     movement(g) / max(movement(b), 1e-9)] + s[2:])
        for label, r in sorted(rows.items()):
            m = np.mean(r, 0)
            print(f"{lender:12s} {label:5s} {len(r):6d}  {m[0]:.4f}  {m[1]:.4f}  {m[0] / m[1]:5.2f}"
                  f"  {np.median(np.array(r)[:, 2]):8.2f}  {m[3]:.4f} / {m[4]:.4f}"
                  f"  {m[5]:.4f} / {m[6]:.4f}")


if __name__ == "__main__":
    try:
        main()
    except reactgan.InputError as error:  # a clip that cannot be read: say which, no trace
        sys.exit(str(error))
