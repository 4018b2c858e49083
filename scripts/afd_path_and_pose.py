#!/usr/bin/env python3
"""Where a model's AFD comes from: B's path (the torso's way through the room) or B's pose
about the torso, per class, over the held-out clips of a leave-one-subject-out crossval.

For every held-out clip, B is generated as `reactgan react` would (the Python module, each
clip's recorded B as the start), and four mixtures are scored against the recording (AFD:
the mean squared joint distance, m^2):

  pose error   the generated pose about the torso moved along the recorded path, against
               B's start pose moved along the recorded path (what "still" does for the pose);
  path error   the recorded pose moved along the generated path, against the recorded pose
               kept where B started (what "still" does for the path).

Usage (from the repository, after a build and `reactgan crossval --split loso --out DIR`):

  PYTHONPATH=build/python /usr/bin/python3 scripts/afd_path_and_pose.py ../shared/data/sbu DIR
"""
import argparse
import glob
import json
import os
import sys

import numpy as np

import reactgan

TORSO = reactgan.joint_names.index("torso")


def script_parser(doc):
    """An argument parser whose help is the script's docstring."""
    return argparse.ArgumentParser(description=doc.split("\n\n")[0],
                                   formatter_class=argparse.RawDescriptionHelpFormatter)


def sbu_copy_argument(doc, help_text="an SBU copy (<set>/<class>/<take>/skeleton_pos.txt)"):
    """The arguments of a script that reads only an SBU copy; None under the docs test."""
    parser = script_parser(doc)
    parser.add_argument("data", help=help_text)
    args = parser.parse_args()
    return None if arguments_only(args, "an SBU copy") else args


def arguments_only(args, data_is="the SBU copy crossval ran on"):
    """Exits when args.data is no folder; True under the docs test, which checks arguments only."""
    if not os.path.isdir(args.data):
        sys.exit(f"{args.data}: no such folder ({data_is})")
    return os.environ.get("REACTGAN_CHECK_ARGS") == "1"


def afd(x, truth):
    return float(np.mean(np.sum((x - truth) ** 2, -1)))


def scores(b, g):
    """(generated, still, pose: generated / still, path: generated / still) for one clip."""
    still = np.repeat(b[:1], len(b), 0)
    path = lambda m: m[:, TORSO:TORSO + 1]
    return [afd(g, b), afd(still, b),
            afd(g - path(g) + path(b), b), afd(still - path(still) + path(b), b),
            afd(b - path(b) + path(g), b), afd(b - path(b) + path(still), b)]


def held_out_clips(data, subject):
    for folder in sorted(glob.glob(os.path.join(data, "s[0-9][0-9]s[0-9][0-9]"))):
        name = os.path.basename(folder)
        if subject in (int(name[1:3]), int(name[4:6])):
            yield from sorted(glob.glob(os.path.join(folder, "*", "*", "skeleton_pos.txt")))


def unit_folder(crossval, subject):
    """The model crossval trained with subject held out; exits saying so when missing."""
    unit = os.path.join(crossval, f"subject-{subject}")
    if not os.path.isdir(unit):
        sys.exit(f"{unit}: no such unit; run crossval --split loso --out {crossval}")
    return unit


def learnt_clips(data, unit, subject):
    """(label, A, B, fps) of subject's held-out clips whose class the unit's model learnt,
    read with the roles it learnt (each strike's actor as A, or the files' first skeleton),
    as eval reads them."""
    with open(os.path.join(unit, "config.json")) as config:
        learnt = json.load(config)
    classes = set(learnt["class_ids"])
    for path in held_out_clips(data, subject):
        label = path.split(os.sep)[-3]
        if int(label) in classes:
            clip = reactgan.read_motion(path, roles=learnt.get("roles", "recorded"))
            yield label, np.asarray(clip.a), np.asarray(clip.b), clip.fps


def held_out_reactions(data, crossval):
    """(model, label, A, B, fps, generated B) for every held-out clip of the seven units, B
    generated as `reactgan react` would, from the clip's recorded B as the start."""
    for subject in range(1, 8):
        unit = unit_folder(crossval, subject)
        model = reactgan.Model(unit)
        for label, a, b, fps in learnt_clips(data, unit, subject):
            yield model, label, a, b, fps, np.asarray(model.react(a, start=b))


def main():
    parser = script_parser(__doc__)
    parser.add_argument("data", help="the SBU copy crossval ran on")
    parser.add_argument("crossval", help="crossval's --out folder (--split loso)")
    args = parser.parse_args()
    if arguments_only(args):
        return
    per_class = {}
    for _model, label, _a, b, _fps, g in held_out_reactions(args.data, args.crossval):
        per_class.setdefault(label, []).append(scores(b, g))
    print("SBU class folders: 03 kicking, 04 pushing, 05 shaking hands, 07 exchanging, 08 punching")
    print("class  clips   AFD   still   pose error (generated / still)   path error (generated / still)")
    for label, rows in sorted(per_class.items()):
        m = np.mean(rows, 0)
        print(f"{label:5s} {len(rows):6d} {m[0]:.4f} {m[1]:.4f}   {m[2]:.4f} / {m[3]:.4f}"
              f"                  {m[4]:.4f} / {m[5]:.4f}")


if __name__ == "__main__":
    main()
