// reactgan.Rig: B's joint positions fitted onto a character's rig by the IK `react --rig`
// uses (pipeline/character_files.h), returned as each rig joint's world position and
// rotation, so that a host (the Blender add-on's Live mode) can pose its own copy of the rig.
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "bindings/python/internal/arrays.h"
#include "bindings/python/internal/bindings.h"
#include "core/error.h"
#include "pipeline/character_files.h"
#include "retarget/humanoid_fit.h"

namespace reactgan::python {

namespace {

// One fit: per frame and rig joint, world positions (metres, +Y up) and rotations
// (w, x, y, z); the rig's bind pose as the same (its root at the origin).
struct RigFit {
  py::tuple joint_names;
  py::list parents;
  FloatArray positions, rotations, rest_positions, rest_rotations;
  double mean_error_m = 0, max_error_m = 0;
};

void put_quaternion(float* out, const Eigen::Quaternionf& q) {
  out[0] = q.w(), out[1] = q.x(), out[2] = q.y(), out[3] = q.z();
}

void put_position(float* out, const Eigen::Vector3f& p) {
  out[0] = p.x(), out[1] = p.y(), out[2] = p.z();
}

// The fit's frames from `first` on, as world positions and rotations, and its rest pose.
RigFit world_transforms(const IkResult& fit, int first) {
  const int joints = fit.rig.joint_count(), frames = fit.animation.frames - first;
  RigFit out;
  py::list names;
  for (int j = 0; j < joints; ++j)
    names.append(fit.rig.joint_names[j]), out.parents.append(fit.rig.parents[j]);
  out.joint_names = py::tuple(names);
  out.positions = FloatArray({frames, joints, 3});
  out.rotations = FloatArray({frames, joints, 4});
  for (int f = 0; f < frames; ++f) {
    std::vector<Eigen::Quaternionf> rotations;
    const std::vector<Eigen::Vector3f> positions =
        forward_kinematics(fit.rig, fit.animation, first + f, nullptr, &rotations);
    for (int j = 0; j < joints; ++j) {
      put_position(out.positions.mutable_data(f, j, 0), positions[j]);
      put_quaternion(out.rotations.mutable_data(f, j, 0), rotations[j]);
    }
  }
  const RestPose rest = rest_pose(fit.rig);
  out.rest_positions = FloatArray({joints, 3});
  out.rest_rotations = FloatArray({joints, 4});
  for (int j = 0; j < joints; ++j) {
    put_position(out.rest_positions.mutable_data(j, 0), rest.positions[j]);
    put_quaternion(out.rest_rotations.mutable_data(j, 0), rest.rotations[j]);
  }
  out.mean_error_m = fit.mean_error_m, out.max_error_m = fit.max_error_m;
  return out;
}

class Rig {
 public:
  Rig(const std::optional<std::string>& path, const std::optional<std::string>& map) {
    options_.rig_path = path.value_or("");
    options_.map_path = map.value_or("");
    py::gil_scoped_release release;
    pipeline::load_export_rig(options_);
  }

  // start: B's start pose; the rig's proportions then come from it, as a reaction's do when
  // `react` writes a whole clip (whose first frame is that pose), so that one frame fitted
  // alone lands as it would in the whole clip.
  RigFit fit(const FloatArray& b, float fps, const std::optional<FloatArray>& start) const {
    if (!plausible_frame_rate(fps)) throw InputError("fps: expected 0.1 to 10000 frames a second");
    Motion motion = motion_from_array(b, fps, "b");
    pipeline::ExportOptions options = options_;
    int first = 0;
    if (start) {
      const Motion pose = pose_from_array(*start, "start");
      motion.positions.insert(motion.positions.begin(), pose.positions.begin(),
                              pose.positions.end());
      ++motion.frames;
      options.generated_b = true, first = 1;
    }
    IkResult result;
    {
      py::gil_scoped_release release;
      result = pipeline::fit_character(motion, options, "B");
    }
    return world_transforms(result, first);
  }

  std::string source() const { return options_.rig ? options_.rig->source : "reactgan's humanoid"; }

 private:
  pipeline::ExportOptions options_;
};

}  // namespace

void bind_rig(py::module_& module) {
  py::class_<RigFit>(module, "RigFit",
                     "B fitted onto a rig: per frame, each rig joint's world transform.")
      .def_readonly("joint_names", &RigFit::joint_names, "The rig's joints, parents first.")
      .def_readonly("parents", &RigFit::parents, "Each joint's parent index (-1: the root).")
      .def_readonly("positions", &RigFit::positions,
                    "(frames, joints, 3): world positions, metres, +Y up.")
      .def_readonly("rotations", &RigFit::rotations,
                    "(frames, joints, 4): world rotations as quaternions (w, x, y, z).")
      .def_readonly("rest_positions", &RigFit::rest_positions,
                    "(joints, 3): the bind pose's world positions (root at the origin).")
      .def_readonly("rest_rotations", &RigFit::rest_rotations,
                    "(joints, 4): the bind pose's world rotations; a joint turns from its rest "
                    "by rotations[f, j] * conjugate(rest_rotations[j]).")
      .def_readonly(
          "mean_error_m", &RigFit::mean_error_m,
          "The fit's mean joint error, metres (with the start pose, when given, as a frame).")
      .def_readonly("max_error_m", &RigFit::max_error_m, "Its largest joint error, metres.");
  py::class_<Rig>(module, "Rig",
                  R"(A character's rig to fit B onto, as `react --rig FILE [--map MAP]`.

Rig() is reactgan's humanoid; Rig(path) a .glb, .gltf, .vrm, .fbx, .dae or .bvh rig, mapped onto
the 15 joints as the file declares them (VRM), else from its structure (or map: a JSON map file). Raises InputError naming the file.)")
      .def(py::init<const std::optional<std::string>&, const std::optional<std::string>&>(),
           py::arg("path") = py::none(), py::arg("map") = py::none())
      .def("fit", &Rig::fit, py::arg("b"), py::arg("fps") = 15.0f, py::arg("start") = py::none(),
           R"(B's frames (frames, 15, 3) fitted onto the rig by IK; returns a RigFit.

start: B's start pose (15, 3). Given, the rig takes its proportions from it, as a reaction
written by `react` does, so a frame fitted alone (Live) lands as in the whole clip.)")
      .def_property_readonly("source", &Rig::source, "The rig file, or reactgan's humanoid.");
}

}  // namespace reactgan::python
