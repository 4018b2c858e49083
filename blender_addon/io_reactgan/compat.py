# Work-arounds for Debian's Blender 3.4.1 with Debian's Python 3.11 and NumPy 1.24, applied
# around the calls that need them, never by editing Blender's own files.
import contextlib

import numpy


@contextlib.contextmanager
def numpy_bool_alias():
    """Blender 3.4's glTF importer uses np.bool, which NumPy 1.24 removed."""
    added = "bool" not in numpy.__dict__
    if added:
        numpy.bool = bool
    try:
        yield
    finally:
        if added:
            del numpy.bool


@contextlib.contextmanager
def bvh_open_mode():
    """Blender 3.4's BVH importer opens files with mode 'rU', which Python 3.11 rejects."""
    from io_anim_bvh import import_bvh

    builtin_open = open

    def tolerant_open(file, mode="r", *args, **kwargs):
        return builtin_open(file, mode.replace("U", ""), *args, **kwargs)

    had_own = "open" in import_bvh.__dict__
    previous = import_bvh.__dict__.get("open")
    import_bvh.open = tolerant_open
    try:
        yield
    finally:
        if had_own:
            import_bvh.open = previous
        else:
            del import_bvh.open
