// reactgan.read_motion and reactgan.write: every input `reactgan react` takes and every
// format it writes, through the same pipeline code (pipeline/read_input.h,
// pipeline/reaction_files.h), so a script's files equal the command line's.
#include <pybind11/stl.h>

#include <optional>

#include "bindings/python/internal/arrays.h"
#include "bindings/python/internal/bindings.h"
#include "core/error.h"
#include "core/file_names.h"
#include "core/skeleton.h"
#include "datasets/actor_roles.h"
#include "pipeline/reaction_files.h"
#include "pipeline/read_input.h"

namespace reactgan::python {

namespace {

// One file's motion: A (the active person, or the only character), B when it has one.
struct Clip {
  FloatArray a;
  py::object b;
  float fps = 15.0f;
  std::string path;
  int label = 0;         // SBU's class number (1-8) for an SBU clip, else 0
  bool swapped = false;  // roles="actor-first" made the file's second skeleton A
};

Clip read_motion(const std::string& path, float fps, const std::string& roles) {
  if (fps != 0 && !plausible_frame_rate(fps))
    throw InputError("fps: expected 0.1 to 10000 frames a second (or 0: the file's own)");
  const Roles reading = roles_from_name(roles, "roles");
  Interaction interaction;
  bool swapped = false;
  {
    py::gil_scoped_release release;
    interaction = pipeline::read_any_input(path, fps);
    if (reading == Roles::actor_first) swapped = put_actor_first(interaction);
  }
  Clip clip;
  clip.a = array_from_motion(interaction.a);
  clip.b = interaction.b.empty() ? py::none() : py::object(array_from_motion(interaction.b));
  clip.fps = interaction.a.fps;
  clip.path = path;
  clip.label = interaction.label;
  clip.swapped = swapped;
  return clip;
}

Interaction interaction_of(const FloatArray& a, const std::optional<FloatArray>& b, float fps) {
  if (!plausible_frame_rate(fps))
    throw InputError("fps: expected 0.1 to 10000 frames a second; got " + std::to_string(fps));
  Interaction interaction;
  interaction.a = motion_from_array(a, fps, "a");
  if (b) {
    interaction.b = motion_from_array(*b, fps, "b");
    if (interaction.b.frames != interaction.a.frames)
      throw InputError("b: " + std::to_string(interaction.b.frames) + " frames, but a has " +
                       std::to_string(interaction.a.frames));
  }
  return interaction;
}

std::vector<std::string> write(const std::string& path, const FloatArray& a,
                               const std::optional<FloatArray>& b, float fps,
                               const std::optional<std::string>& rig,
                               const std::optional<std::string>& map, bool contacts,
                               bool reaction) {
  if (!pipeline::is_reaction_format(path))
    throw InputError(path + ": unknown output format '" + lowercase_extension(path) +
                     "'; use .txt (SBU), .json, .glb, .gltf, .bvh or .exr");
  const Interaction interaction = interaction_of(a, b, fps);
  pipeline::ExportOptions exporting;
  exporting.rig_path = rig.value_or("");
  exporting.map_path = map.value_or("");
  exporting.contacts = contacts;
  exporting.generated_b = reaction && b.has_value();
  std::vector<std::string> paths;
  {
    py::gil_scoped_release release;
    pipeline::load_export_rig(exporting);
    for (const pipeline::WrittenCharacter& file :
         pipeline::write_interaction_files(interaction, {path}, exporting))
      if (paths.empty() || paths.back() != file.path) paths.push_back(file.path);
  }
  return paths;
}

}  // namespace

void bind_files(py::module_& module) {
  py::class_<Clip>(module, "Clip", "One file's motion, as read_motion reads it.")
      .def_readonly("a", &Clip::a, "A: (frames, 15, 3) float32, metres, world space.")
      .def_readonly("b", &Clip::b,
                    "B as recorded, (frames, 15, 3), or None when the file has none.")
      .def_readonly("fps", &Clip::fps, "The frame rate.")
      .def_readonly("path", &Clip::path, "The file read.")
      .def_readonly("label", &Clip::label,
                    "SBU's class number (1 approaching ... 8 punching) for an SBU clip, else 0.")
      .def_readonly("swapped", &Clip::swapped,
                    "True when roles='actor-first' made the file's second skeleton A.")
      .def("__repr__", [](const Clip& clip) {
        return "reactgan.Clip('" + clip.path + "', " + std::to_string(clip.a.shape(0)) +
               " frames at " + std::to_string(clip.fps) + " fps" +
               (clip.b.is_none() ? "" : ", with B") + ")";
      });
  module.def("read_motion", &read_motion, py::arg("path"), py::arg("fps") = 15.0f,
             py::arg("roles") = "recorded",
             R"(A motion from any file `reactgan react` takes: an SBU skeleton_pos.txt (A and B),
a .csv or .json of the 15 joints, a .bvh of any skeleton or a named-joint .json (mapped onto
the 15 joints by name). fps: the rate of files that state none. roles: "recorded" (A is the
file's first skeleton) or "actor-first" (in an SBU kick, push or punch, whoever strikes is
A, as train reads SBU; the second skeleton strikes in 55 of SBU's 119). Returns a Clip;
raises InputError naming the file and the line for anything wrong with it.)");
  module.def("write", &write, py::arg("path"), py::arg("a"), py::arg("b") = py::none(),
             py::arg("fps") = 15.0f, py::arg("rig") = py::none(), py::arg("map") = py::none(),
             py::arg("contacts") = false, py::arg("reaction") = true,
             R"(Writes A (and B) by path's extension, as `reactgan react` does: .txt (SBU layout),
.json, .glb/.gltf (both characters rigged by IK), .bvh (PATH_A.bvh and PATH_B.bvh) or .exr
(joint textures). a, b: (frames, 15, 3) in metres at fps. rig (and map): the character to
retarget onto (.glb, .vrm, .fbx, .dae, .bvh), as --rig and --map. contacts: as --contacts.
reaction: B is a reaction from Model.react (its rig takes its proportions from its first
frame, as react writes it); False fits B as recorded motion, as `export` does.
Returns the files written. Every file is written whole or not at all.)");
}

}  // namespace reactgan::python
