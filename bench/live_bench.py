#!/usr/bin/env python3
"""The Python module's costs, paired with the C++ ones (bench/live_bench.sh runs both): a
40-frame clip through Model.react with the shipped model, against the same reaction through
the C API (the C++ call, timed here in the same process on the same input); one
Reactor.step with the shipped streaming model (against bench/live_bench.cpp's BM_LiveFrame);
one Rig.fit of a frame (what Blender's Live pays per frame change).

    PYTHONPATH=build/python python3 bench/live_bench.py MODELS_DIR LIBREACTGAN_RUNTIME
"""
import ctypes
import statistics
import sys
import time

import numpy as np

import reactgan


def per_call(function, calls):
    """The median of 5 runs of `calls` calls, in seconds per call."""
    runs = []
    for _ in range(5):
        began = time.perf_counter()
        for i in range(calls):
            function(i)
        runs.append((time.perf_counter() - began) / calls)
    return statistics.median(runs)


def main():
    models = sys.argv[1]
    rng = np.random.default_rng(1)
    # A standing person swaying over 40 frames, B facing them 1.5 m away.
    a = np.tile(rng.normal(0, 0.3, (1, 15, 3)).astype(np.float32), (40, 1, 1))
    a[:, :, 0] += np.linspace(0, 0.3, 40)[:, None]
    start = a[0] + np.float32([0, 0, 1.5])
    model = reactgan.Model(f"{models}/sbu")
    react = per_call(lambda i: model.react(a, start=start), 200)
    library = ctypes.CDLL(sys.argv[2])
    handle, floats = ctypes.c_void_p(), ctypes.POINTER(ctypes.c_float)
    assert library.reactgan_model_load(f"{models}/sbu".encode(), ctypes.byref(handle)) == 0
    b = np.zeros_like(a)
    pointers = [array.ctypes.data_as(floats) for array in (a, start, b)]
    c_react = per_call(lambda i: library.reactgan_react(handle, pointers[0], 40, ctypes.c_float(15),
                                                        pointers[1], pointers[2]), 200)
    assert np.abs(model.react(a, start=start) - b).max() <= 1e-6, "the module and the C API differ"
    live = reactgan.Model(f"{models}/sbu-streaming").stream(start=start)

    def step(i):
        if i % 40 == 0:
            live.reset()
        live.step(a[i % 40])

    step_time = per_call(step, 4000)
    b = model.react(a, start=start)
    rig = reactgan.Rig()
    fit = per_call(lambda i: rig.fit(b[i % 40][None], start=b[0]), 4000)
    print(f"python Model.react (40 frames, models/sbu): {react * 1e3:.3f} ms "
          f"(the C API's reactgan_react on the same clip: {c_react * 1e3:.3f} ms, "
          f"{(react / c_react - 1) * 100:+.0f}%)")
    print(f"python Reactor.step (models/sbu-streaming): {step_time * 1e6:.1f} us")
    print(f"python Rig.fit (one frame, humanoid): {fit * 1e6:.1f} us")


if __name__ == "__main__":
    main()
