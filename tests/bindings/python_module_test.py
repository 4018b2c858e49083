#!/usr/bin/env python3
"""The Python module as a script writer meets it (PYTHONPATH=BUILD/python): Model.react equals
`reactgan react` on a real SBU clip (a synthetic one without the copy) to 1e-6, samples too;
the streaming Reactor equals the C API's (the same C++) frame for frame and the offline
reaction of the same causal model; read_motion and write go through the same code as the
command line (write's .glb is byte-identical to react's); bad arrays, files and models raise
InputError naming what is wrong; help() explains the classes.

    python_module_test.py BUILD_DIR SOURCE_DIR SBU_DIR
"""
import ctypes
import json
import math
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import numpy as np

import reactgan

BUILD, SOURCE, SBU = (Path(p) for p in sys.argv[1:4])
REACTGAN = BUILD / "bin" / "reactgan"
MODELS = SOURCE / "models"


def run_cli(*args):
    subprocess.run([str(REACTGAN), *map(str, args)], check=True, stdout=subprocess.DEVNULL)


def a_clip(work):
    """A real SBU handshake when the copy is there, else a synthetic one."""
    real = sorted(SBU.glob("s01s02/05/*/skeleton_pos.txt"))
    if real:
        return real[0]
    run_cli("synth", "--out", work / "synth", "--per-class", "1", "--classes", "shaking_hands")
    return sorted((work / "synth").glob("**/skeleton_pos.txt"))[0]


def cli_reaction(clip, out, *args):
    run_cli("react", "--input", clip, "--out", out, *args)
    written = json.loads(Path(out).read_text())
    return np.array(written["a"], np.float32).reshape(-1, 15, 3), np.array(written["b"], np.float32).reshape(-1, 15, 3)


class CApi:
    """The C API's streaming reactor through ctypes: the C++ reference for the module's."""

    def __init__(self, model_dir):
        self.lib = ctypes.CDLL(str(BUILD / "lib" / "libreactgan_runtime.so"))
        self.lib.reactgan_last_error.restype = ctypes.c_char_p
        self.model = ctypes.c_void_p()
        status = self.lib.reactgan_model_load(str(model_dir).encode(), ctypes.byref(self.model))
        assert status == 0, self.lib.reactgan_last_error()

    def stream(self, a, start):
        floats = ctypes.POINTER(ctypes.c_float)
        reactor = ctypes.c_void_p()
        start = np.ascontiguousarray(start, np.float32)
        assert self.lib.reactgan_reactor_create(self.model, start.ctypes.data_as(floats), ctypes.byref(reactor)) == 0
        out, b, ready = [], np.zeros(45, np.float32), ctypes.c_int()
        for frame in np.ascontiguousarray(a, np.float32):
            assert self.lib.reactgan_reactor_step(reactor, frame.ctypes.data_as(floats), b.ctypes.data_as(floats),
                                                  ctypes.byref(ready)) == 0
            if ready.value:
                out.append(b.reshape(15, 3).copy())
        rest, count = np.zeros((8, 45), np.float32), ctypes.c_int()
        assert self.lib.reactgan_reactor_finish(reactor, rest.ctypes.data_as(floats), 8, ctypes.byref(count)) == 0
        out.extend(rest[:count.value].reshape(-1, 15, 3))
        self.lib.reactgan_reactor_free(reactor)
        return np.array(out)


class ModuleTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.work = Path(cls.tmp.name)
        cls.clip_path = a_clip(cls.work)
        cls.clip = reactgan.read_motion(str(cls.clip_path))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_react_equals_the_command_line(self):
        a, expected_b = cli_reaction(self.clip_path, self.work / "cli.json")
        np.testing.assert_array_equal(self.clip.a, a)  # read_motion reads what react reads
        b = reactgan.Model().react(self.clip.a, fps=self.clip.fps, start=self.clip.b)
        self.assertEqual(b.shape, self.clip.a.shape)
        self.assertEqual(b.dtype, np.float32)
        self.assertLessEqual(np.abs(b - expected_b).max(), 1e-6)
        # B moved: this is a reaction, not the start pose held.
        self.assertGreater(np.abs(b - b[0]).max(), 0.02)

    def test_a_shipped_model_by_its_name(self):
        lively = reactgan.Model("sbu-lively")
        self.assertEqual(lively.path, reactgan.shipped_model("sbu-lively"))
        folder = reactgan.Model(str(MODELS / "sbu-lively"))
        b = lively.react(self.clip.a, fps=self.clip.fps, start=self.clip.b)
        np.testing.assert_array_equal(b, folder.react(self.clip.a, fps=self.clip.fps, start=self.clip.b))
        with self.assertRaisesRegex(reactgan.InputError, "sbu-lively"):
            reactgan.Model("sbu-livley")  # the error lists the shipped names

    def test_samples_equal_the_command_line(self):
        model = reactgan.Model(str(MODELS / "sbu-sampler"))
        run_cli("react", "--model", MODELS / "sbu-sampler", "--input", self.clip_path, "--out",
                self.work / "s.json", "--samples", "2", "--seed", "7")
        b = model.react(self.clip.a, start=self.clip.b, samples=2, seed=7)
        self.assertEqual(b.shape, (2,) + self.clip.a.shape)
        for k in (1, 2):
            expected = np.array(json.loads((self.work / f"s_{k}.json").read_text())["b"], np.float32)
            self.assertLessEqual(np.abs(b[k - 1] - expected.reshape(-1, 15, 3)).max(), 1e-6)
        self.assertGreater(np.abs(b[0] - b[1]).max(), 1e-3)

    def test_streaming_equals_the_c_api_and_the_offline_reaction(self):
        model = reactgan.Model(str(MODELS / "sbu-streaming"))
        self.assertTrue(model.can_stream)
        reactor = model.stream(start=self.clip.b)
        streamed = [b for b in map(reactor.step, self.clip.a) if b is not None]
        self.assertEqual(len(streamed), len(self.clip.a) - model.lookahead)
        streamed = np.array(streamed + list(reactor.finish()))
        c_api = CApi(MODELS / "sbu-streaming").stream(self.clip.a, self.clip.b[0])
        np.testing.assert_array_equal(streamed, c_api)
        offline = model.react(self.clip.a, start=self.clip.b)
        self.assertLessEqual(np.abs(streamed - offline).max(), 1e-4)
        reactor.reset()  # a new clip from the same start: the same B again
        again = [b for b in map(reactor.step, self.clip.a) if b is not None]
        np.testing.assert_array_equal(np.array(again), streamed[:len(again)])

    def test_streaming_at_a_games_rate_equals_the_offline_reaction_at_it(self):
        model = reactgan.Model(str(MODELS / "sbu-streaming"))
        # The clip at 60 fps, as a game ticks (linear, as reactgan resamples).
        times = np.arange(4 * (len(self.clip.a) - 1) + 1) / 4.0
        before = np.floor(times).astype(int)
        after = np.minimum(before + 1, len(self.clip.a) - 1)
        weight = (times - before)[:, None, None]
        a_60 = ((1 - weight) * self.clip.a[before] + weight * self.clip.a[after]).astype(np.float32)
        reactor = model.stream(start=self.clip.b, fps=60)
        self.assertEqual(reactor.fps, 60)
        streamed = [b for b in map(reactor.step, a_60) if b is not None]
        self.assertGreater(len(streamed), len(a_60) - 20)  # at most 20 frames (333 ms) behind
        self.assertEqual(reactor.pending, len(a_60) - len(streamed))
        streamed = np.array(streamed + list(reactor.finish()))
        self.assertEqual(streamed.shape, a_60.shape)
        offline = model.react(a_60, fps=60, start=self.clip.b)
        self.assertLessEqual(np.abs(streamed - offline).max(), 1e-4)
        with self.assertRaisesRegex(reactgan.InputError, "frame rate"):
            model.stream(fps=-1)

    def test_write_goes_through_the_command_lines_code(self):
        run_cli("react", "--input", self.clip_path, "--out", self.work / "cli.glb")
        b = reactgan.Model().react(self.clip.a, start=self.clip.b)
        written = reactgan.write(str(self.work / "py.glb"), self.clip.a, b)
        self.assertEqual(written, [str(self.work / "py.glb")])
        self.assertEqual((self.work / "py.glb").read_bytes(), (self.work / "cli.glb").read_bytes())
        bvh = reactgan.write(str(self.work / "pair.bvh"), self.clip.a, b)
        self.assertEqual([Path(p).name for p in bvh], ["pair_A.bvh", "pair_B.bvh"])
        reactgan.write(str(self.work / "py.json"), self.clip.a, b)
        back = reactgan.read_motion(str(self.work / "py.json"))
        self.assertLessEqual(np.abs(back.b - b).max(), 1e-6)

    def test_actor_first_makes_the_striker_a(self):
        # A kick whose second skeleton kicks, as in 55 of SBU's 119 strikes: actor-first reads
        # the kicker as A (as train reads SBU), recorded reads the file's order.
        run_cli("synth", "--out", self.work / "kicks", "--per-class", "1", "--classes", "kicking")
        kick_path = str(sorted((self.work / "kicks").glob("**/skeleton_pos.txt"))[0])
        kick = reactgan.read_motion(kick_path)
        self.assertFalse(reactgan.read_motion(kick_path, roles="actor-first").swapped)
        turned = self.work / "turns" / "s02s01" / "03" / "001" / "skeleton_pos.txt"
        turned.parent.mkdir(parents=True)
        reactgan.write(str(turned), kick.b, kick.a, reaction=False)
        recorded = reactgan.read_motion(str(turned))
        actor_first = reactgan.read_motion(str(turned), roles="actor-first")
        self.assertFalse(recorded.swapped)
        self.assertTrue(actor_first.swapped)
        self.assertEqual(actor_first.label, 3)
        np.testing.assert_allclose(recorded.a, kick.b, atol=1e-3)
        np.testing.assert_allclose(actor_first.a, kick.a, atol=1e-3)
        np.testing.assert_allclose(actor_first.b, kick.b, atol=1e-3)
        with self.assertRaisesRegex(reactgan.InputError, "roles: 'victim-first'"):
            reactgan.read_motion(str(turned), roles="victim-first")

    def test_bad_arrays_raise_input_error_naming_what_is_wrong(self):
        model = reactgan.Model()
        with self.assertRaisesRegex(reactgan.InputError, r"a: expected .*\(frames, 15, 3\).*\(10, 14, 3\)"):
            model.react(np.zeros((10, 14, 3)))
        bad = self.clip.a.copy()
        bad[3, 4, 1] = math.nan
        with self.assertRaisesRegex(reactgan.InputError, "a: frame 3, joint 4 is not a finite number"):
            model.react(bad)
        with self.assertRaisesRegex(reactgan.InputError, r"start: expected a pose of shape \(15, 3\)"):
            model.react(self.clip.a, start=np.zeros(7))
        with self.assertRaisesRegex(reactgan.InputError, "fps"):
            model.react(self.clip.a, fps=float("inf"))
        with self.assertRaisesRegex(reactgan.InputError, "no sampler"):
            model.react(self.clip.a, samples=3)
        with self.assertRaisesRegex(reactgan.InputError, "b: 3 frames, but a has"):
            reactgan.write(str(self.work / "x.json"), self.clip.a, self.clip.a[:3])
        self.assertTrue(issubclass(reactgan.InputError, ValueError))

    def test_bad_files_and_models_raise_input_error_naming_them(self):
        with self.assertRaisesRegex(reactgan.InputError, "no-such-file.csv"):
            reactgan.read_motion(str(self.work / "no-such-file.csv"))
        broken = self.work / "broken.csv"
        broken.write_text("1,2,3\n")
        with self.assertRaisesRegex(reactgan.InputError, r"broken.csv:1"):
            reactgan.read_motion(str(broken))
        with self.assertRaisesRegex(reactgan.InputError, "empty-model"):
            (self.work / "empty-model").mkdir()
            reactgan.Model(str(self.work / "empty-model"))
        with self.assertRaisesRegex(reactgan.InputError, "cannot stream"):
            reactgan.Model().stream()
        reactor = reactgan.Model(str(MODELS / "sbu-streaming")).stream()
        with self.assertRaisesRegex(reactgan.InputError, r"a_frame: expected one frame of shape \(15, 3\)"):
            reactor.step(np.zeros((2, 15, 3)))
        with self.assertRaisesRegex(reactgan.InputError, "unknown output format '.fbx'"):
            reactgan.write(str(self.work / "x.fbx"), self.clip.a)

    def test_rig_fits_b_as_react_writes_it(self):
        b = reactgan.Model().react(self.clip.a, start=self.clip.b)
        rig = reactgan.Rig()  # reactgan's humanoid: the pelvis, then SBU's 15 joints
        whole = rig.fit(b, start=b[0])
        self.assertEqual(whole.positions.shape, (len(b), 16, 3))
        self.assertEqual(whole.rotations.shape, (len(b), 16, 4))
        self.assertEqual(whole.joint_names[0], "pelvis")
        joints = [whole.joint_names.index(name) for name in reactgan.joint_names]
        # Within the IK's error (a few cm: the torso is rigid on a rig, B's is not quite).
        error = np.linalg.norm(whole.positions[:, joints] - b, axis=2).mean()
        self.assertLess(error, 0.03)
        self.assertLess(abs(error - whole.mean_error_m), 0.002)
        np.testing.assert_allclose(np.linalg.norm(whole.rotations, axis=2), 1, atol=1e-5)
        # One frame fitted alone (Live) lands where it does in the whole clip.
        for frame in (0, len(b) // 2, len(b) - 1):
            alone = rig.fit(b[frame:frame + 1], start=b[0])
            self.assertLessEqual(np.abs(alone.positions[0] - whole.positions[frame]).max(), 1e-4)
        # A rig file, as --rig: B's own BVH as react writes it.
        reactgan.write(str(self.work / "rig.bvh"), self.clip.a, b)
        on_file = reactgan.Rig(str(self.work / "rig_B.bvh")).fit(b, start=b[0])
        self.assertEqual(on_file.positions.shape[:2], (len(b), len(on_file.joint_names)))
        self.assertLess(on_file.mean_error_m, 0.03)
        with self.assertRaisesRegex(reactgan.InputError, "no-such-rig.fbx"):
            reactgan.Rig(str(self.work / "no-such-rig.fbx"))
        self.assertTrue(Path(reactgan.shipped_model("sbu-streaming")).is_absolute())
        with self.assertRaisesRegex(reactgan.InputError, "no shipped model 'nonesuch'"):
            reactgan.shipped_model("nonesuch")

    def test_help_explains_it(self):
        self.assertIn("exactly what `reactgan react` writes", reactgan.Model.react.__doc__)
        self.assertIn("look-ahead", reactgan.Reactor.step.__doc__)
        self.assertEqual(len(reactgan.joint_names), 15)
        self.assertTrue((BUILD / "python" / "reactgan.pyi").is_file())


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
