// The Python module `reactgan` (pybind11): reactions, files and live streaming from Python,
// through the same C++ as the command line, without LibTorch.
#include <pybind11/pybind11.h>

#include "bindings/python/internal/bindings.h"
#include "core/error.h"
#include "core/skeleton.h"

PYBIND11_MODULE(reactgan, module) {
  namespace py = pybind11;
  module.doc() = R"(reactgan: the reactive half of a two-person interaction.

Given the 3D motion of character A (frames x 15 joints x 3, metres, +Y up, SBU's joint order:
joint_names), a trained model synthesises how character B responds.

    import reactgan
    clip = reactgan.read_motion("s01s02/02/001/skeleton_pos.txt")
    model = reactgan.Model()                      # the shipped models/sbu
    b = model.react(clip.a, fps=clip.fps, start=clip.b)
    reactgan.write("reaction.glb", clip.a, b)     # both characters, rigged

    live = reactgan.Model("models/sbu-streaming").stream(start=clip.b)
    for a_frame in clip.a:
        b_frame = live.step(a_frame)              # None while the look-ahead fills
)";
  module.attr("__version__") = REACTGAN_VERSION;
  py::list names;
  for (const std::string& name : reactgan::sbu_skeleton().joint_names) names.append(name);
  module.attr("joint_names") = py::tuple(names);
  // The message names the file and the place, as the command line prints it.
  py::register_exception<reactgan::InputError>(module, "InputError", PyExc_ValueError);
  reactgan::python::bind_model(module);
  reactgan::python::bind_files(module);
  reactgan::python::bind_rig(module);
}
