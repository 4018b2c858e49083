"""reactgan: the reactive half of a two-person interaction (type stubs of the C++ module).

Motions are NumPy arrays of shape (frames, 15, 3): metres, +Y up, SBU's joint order
(joint_names). Any array-like of numbers is accepted and converted to float32.
"""
from typing import Optional, Sequence, Tuple, overload

import numpy as np
import numpy.typing as npt

__version__: str
joint_names: Tuple[str, ...]

ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float32]

class InputError(ValueError):
    """Bad input: the message names the file (or argument) and the place, as the CLI prints it."""

class Reactor:
    """B's reaction frame by frame, from a streaming model (Model.stream)."""
    def step(self, a_frame: ArrayLike) -> Optional[FloatArray]:
        """A's next frame, (15, 3); B's next frame (15, 3), or None while the look-ahead fills."""
    def finish(self) -> FloatArray:
        """B's remaining frames once A has ended, (n, 15, 3)."""
    def reset(self) -> None:
        """Start over from the same start pose."""
    @property
    def frames(self) -> int: ...
    @property
    def pending(self) -> int: ...
    @property
    def fps(self) -> float: ...
    @property
    def lookahead(self) -> int: ...

class Model:
    """A trained model. Model() loads the default one, as `reactgan react` finds it."""
    def __init__(self, path: Optional[str] = None) -> None: ...
    def react(
        self,
        a: ArrayLike,
        fps: float = 15.0,
        start: Optional[ArrayLike] = None,
        samples: int = 0,
        seed: int = 1,
    ) -> FloatArray:
        """B's reaction to A: (frames, 15, 3), or (samples, frames, 15, 3) when samples > 0."""
    def stream(self, start: Optional[ArrayLike] = None, fps: Optional[float] = None) -> Reactor:
        """A Reactor for a streaming model (causal attention); fps: A's and B's rate (None: the model's)."""
    @property
    def path(self) -> str: ...
    @property
    def fps(self) -> float: ...
    @property
    def can_stream(self) -> bool: ...
    @property
    def lookahead(self) -> int: ...
    @property
    def conditioned(self) -> bool: ...
    @property
    def noise_dims(self) -> int: ...

class Clip:
    """One file's motion, as read_motion reads it."""
    @property
    def a(self) -> FloatArray: ...
    @property
    def b(self) -> Optional[FloatArray]: ...
    @property
    def fps(self) -> float: ...
    @property
    def path(self) -> str: ...
    @property
    def label(self) -> int: ...
    @property
    def swapped(self) -> bool: ...

def read_motion(path: str, fps: float = 15.0, roles: str = "recorded") -> Clip:
    """Any input `reactgan react` takes: SBU .txt, 15-joint .csv/.json, .bvh, named-joint .json.
    roles="actor-first": in an SBU strike, whoever strikes is A (as train reads SBU)."""

def write(
    path: str,
    a: ArrayLike,
    b: Optional[ArrayLike] = None,
    fps: float = 15.0,
    rig: Optional[str] = None,
    map: Optional[str] = None,
    contacts: bool = False,
    reaction: bool = True,
) -> list[str]:
    """Writes A (and B) by extension: .txt, .json, .glb, .gltf, .bvh, .exr; returns the files."""
