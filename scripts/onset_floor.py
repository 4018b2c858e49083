#!/usr/bin/env python3
"""How well can B's onset be told from A? The held-out onset error of predictors that see
what a generator sees (A's whole clip), per class of an SBU copy, leave-one-subject-out.

Onset is `eval`'s: the first frame whose mean joint distance from the first frame reaches
half its peak (core/reaction_metrics.h). For each subject held out in turn, each predictor
is fitted per class on the clips of the other subjects and scored on the held-out
subject's clips, as `crossval --split loso` scores a model's onset error:

  clock        B's onset at the class's median fraction of the clip's length: when B reacts
               is told by when the clip ends, as SBU's clips are cut around the interaction;
  A + lag      A's own onset plus the class's median lag of B behind A: B reacts when A
               strikes;
  A's curve    a ridge regression from A's movement curve (11 points over the clip, scaled
               to its peak), its peak, its onset and the clip's length.

A model whose onset error is near these has learnt what A says of when B moves; the
recording's B varies around any such prediction by the rest.

Usage (from the repository, after a build):

  PYTHONPATH=build/python /usr/bin/python3 scripts/onset_floor.py ../shared/data/sbu
"""
import numpy as np

from afd_path_and_pose import sbu_copy_argument
from another_take import clips_of

CLASSES = {"03": "kicking", "04": "pushing", "05": "shaking hands", "07": "exchanging",
           "08": "punching"}
POINTS = np.linspace(0.0, 1.0, 11)
RIDGE = 1.0  # the regression's penalty; 0.1-10 give the same errors within 0.3 frames


def displacement(m):
    return np.linalg.norm(m - m[:1], axis=2).mean(1)


def onset(curve):
    return int(np.argmax(curve >= 0.5 * curve.max())) if curve.max() > 0 else 0


def clip_facts(people, label, a, b):
    """(people, class, A's features, A's onset, B's onset, frames) of one clip."""
    moved = displacement(a)
    peak = max(moved.max(), 1e-6)
    frames = len(a)
    curve = np.interp(POINTS, np.linspace(0.0, 1.0, frames), moved / peak)
    features = np.concatenate([curve, [frames / 24.0, onset(moved) / 24.0, peak * 10.0, 1.0]])
    return people, label, features, onset(moved), onset(displacement(b)), frames


def predictions(train, test):
    """Each predictor's onsets for the test clips, fitted on the train clips."""
    fraction = np.median([c[4] / c[5] for c in train])
    lag = np.median([c[4] - c[3] for c in train])
    x = np.array([c[2] for c in train])
    y = np.array([c[4] for c in train], float)
    weights = np.linalg.solve(x.T @ x + RIDGE * np.eye(x.shape[1]), x.T @ y)
    return {"clock": [fraction * c[5] for c in test], "A + lag": [c[3] + lag for c in test],
            "A's curve": [c[2] @ weights for c in test]}


def main():
    args = sbu_copy_argument(__doc__)
    if args is None:
        return
    clips = [clip_facts(*clip) for clip in clips_of(args.data) if clip[1] in CLASSES]
    errors = {}  # (class, predictor) -> |error| per held-out clip
    for subject in range(1, 8):
        for label in CLASSES:
            train = [c for c in clips if c[1] == label and subject not in c[0]]
            test = [c for c in clips if c[1] == label and subject in c[0]]
            if not train or not test:
                continue
            for name, guesses in predictions(train, test).items():
                errors.setdefault((label, name), []).extend(
                    abs(c[4] - guess) for c, guess in zip(test, guesses))
    names = ["clock", "A + lag", "A's curve"]
    print("held-out onset error (frames), mean over the class's clips")
    print(f"{'class':15s}" + "".join(f"{n:>12s}" for n in names))
    for label, name in CLASSES.items():
        print(f"{name:15s}" + "".join(f"{np.mean(errors[(label, n)]):12.2f}" for n in names))
    means = [np.mean([np.mean(errors[(label, n)]) for label in CLASSES]) for n in names]
    print(f"{'mean':15s}" + "".join(f"{m:12.2f}" for m in means))


if __name__ == "__main__":
    main()
