// reactgan.Model and reactgan.Reactor: B's reaction to a whole clip of A, exactly as
// `reactgan react` makes it (pipeline/reaction_files.h), and frame by frame from a streaming
// model (model/runtime/live_reactor.h). The GIL is released while the model computes.
#include <dlfcn.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "bindings/python/internal/arrays.h"
#include "bindings/python/internal/bindings.h"
#include "core/error.h"
#include "model/runtime/live_reactor.h"
#include "model/runtime/runtime_generator.h"
#include "pipeline/model_location.h"
#include "pipeline/reaction_files.h"

namespace reactgan::python {

namespace {

using Generator = std::shared_ptr<const runtime::RuntimeGenerator>;

// An installed module lies in PREFIX/lib/python3/dist-packages and its models in
// PREFIX/share/reactgan/models.
std::string installed_models_dir() {
  Dl_info info;
  if (!dladdr(reinterpret_cast<void*>(&installed_models_dir), &info) || !info.dli_fname) return "";
  const std::filesystem::path module(info.dli_fname);
  return (module.parent_path() / ".." / ".." / ".." / "share" / "reactgan" / "models").string();
}

class Reactor {
 public:
  Reactor(Generator generator, const std::optional<FloatArray>& start, std::optional<float> fps)
      : generator_(std::move(generator)) {
    const Motion pose = start ? pose_from_array(*start, "start") : Motion();
    reactor_ = std::make_unique<runtime::LiveReactor>(
        *generator_, pose.empty() ? nullptr : pose.positions.data(), /*start_as_posed=*/false,
        fps.value_or(0.0f));
  }

  py::object step(const FloatArray& a_frame) {
    const std::vector<float> a = frame_from_array(a_frame, "a_frame");
    std::optional<std::vector<float>> b;
    {
      py::gil_scoped_release release;
      b = reactor_->step(a.data());
    }
    if (!b) return py::none();
    return array_from_pose(*b, generator_->shape().joints);
  }

  FloatArray finish() {
    std::vector<std::vector<float>> rest;
    {
      py::gil_scoped_release release;
      rest = reactor_->finish();
    }
    return array_from_poses(rest, generator_->shape().joints);
  }

  void reset() { reactor_->reset(); }
  int frames() const { return reactor_->frames_pushed(); }
  int pending() const { return reactor_->frames_pending(); }
  int lookahead() const { return generator_->shape().lookahead; }
  float fps() const { return reactor_->fps(); }

 private:
  Generator generator_;  // outlives reactor_, which refers to it
  std::unique_ptr<runtime::LiveReactor> reactor_;
};

class Model {
 public:
  explicit Model(const std::optional<std::string>& path)
      : dir_(path ? pipeline::model_dir_named(*path, {installed_models_dir()})
                  : pipeline::default_model_dir({installed_models_dir()})) {
    const std::filesystem::path given(dir_);
    const std::string weights =
        given.extension() == ".safetensors" ? dir_ : pipeline::generator_weights(dir_);
    generator_ =
        std::make_shared<const runtime::RuntimeGenerator>(runtime::RuntimeGenerator::load(weights));
  }

  py::object react(const FloatArray& a, float fps, const std::optional<FloatArray>& start,
                   int samples, uint64_t seed) const {
    if (!plausible_frame_rate(fps))
      throw InputError("fps: expected 0.1 to 10000 frames a second; got " + std::to_string(fps));
    if (samples < 0 || samples > 1000) throw InputError("samples: expected 0 to 1000");
    Interaction input;
    input.a = motion_from_array(a, fps, "a");
    input.source_path = "a";                                // errors name the array
    if (start) input.b = pose_from_array(*start, "start");  // react starts B at the input's B
    pipeline::ReactOptions options;
    options.fps = fps, options.samples = samples, options.seed = seed;
    const std::vector<pipeline::SampleRun> runs =
        pipeline::sample_runs(generator_->shape(), options, {});
    std::vector<Motion> reactions;
    {
      py::gil_scoped_release release;
      for (const pipeline::SampleRun& run : runs)
        reactions.push_back(
            pipeline::react_to_interaction(*generator_, input, run.options).interaction.b);
    }
    if (samples == 0) return array_from_motion(reactions[0]);
    return array_from_motions(reactions);
  }

  Reactor stream(const std::optional<FloatArray>& start, std::optional<float> fps) const {
    return Reactor(generator_, start, fps);
  }

  const std::string& path() const { return dir_; }
  const runtime::GeneratorShape& shape() const { return generator_->shape(); }

 private:
  std::string dir_;
  Generator generator_;
};

}  // namespace

void bind_model(py::module_& module) {
  py::class_<Reactor>(module, "Reactor",
                      R"(B's reaction frame by frame, from a streaming model (Model.stream).

Give A's frames in order, at the reactor's frame rate (Reactor.fps: the model's, or the one
Model.stream was given), each a (15, 3) array in metres in A's world space. B's frame for
A's frame t comes back a few steps later (the look-ahead's, at the model's rate);
finish() returns the rest once A has ended.)")
      .def("step", &Reactor::step, py::arg("a_frame"),
           R"(A's next frame, (15, 3) or (45,). Returns B's next frame as a (15, 3) float32 array
in world space, or None while the model's look-ahead is filling.)")
      .def("finish", &Reactor::finish,
           "B's remaining frames once A has ended, as (n, 15, 3) (n: pending).")
      .def("reset", &Reactor::reset, "Start over, from the same start pose, as for a new clip.")
      .def_property_readonly("frames", &Reactor::frames, "A's frames given since the start.")
      .def_property_readonly("pending", &Reactor::pending, "B's frames finish() would return now.")
      .def_property_readonly("lookahead", &Reactor::lookahead,
                             "How many frames of A the model waits for before B's frame.")
      .def_property_readonly("fps", &Reactor::fps, "The rate A's frames come and B's go at.");

  py::class_<Model>(module, "Model", R"(A trained reactgan model: B's reaction to A's motion.

Model() loads the default model, where `reactgan react` finds it ($REACTGAN_MODEL, else the
shipped models/sbu); Model(path) a model folder or its generator.safetensors, or a shipped
model's name: Model("sbu-lively") moves further and faster, nearer a person.
No LibTorch: the generator runs in Eigen, as the command line's `react` does.)")
      .def(py::init<const std::optional<std::string>&>(), py::arg("path") = py::none())
      .def("react", &Model::react, py::arg("a"), py::arg("fps") = 15.0f,
           py::arg("start") = py::none(), py::arg("samples") = 0, py::arg("seed") = 1,
           R"(B's reaction to A, exactly what `reactgan react` writes.

a: A's motion, (frames, 15, 3) in metres (+Y up, SBU's joint order: joint_names), at fps.
start: B's pose at the start, (15, 3), or a motion whose first frame is used; None: the
  model places B where it learned B usually stands.
samples: K > 0 gives K different reactions (a model trained with --noise), as
  (K, frames, 15, 3); seed picks which. 0 gives the one typical reaction.
Returns B as (frames, 15, 3) float32 in A's world space. Raises InputError for a wrong shape,
a value that is not finite, or samples from a model without a sampler.)")
      .def("stream", &Model::stream, py::arg("start") = py::none(), py::arg("fps") = py::none(),
           R"(A Reactor giving B frame by frame (a model trained with --preset sbu_streaming, such
as models/sbu-streaming). start as for react. fps: the rate A's frames come at and B's go
out at (a game's 60, say; None: the model's). A is resampled to the model's rate as it
comes and B back, as react resamples a clip at fps. Raises InputError when the model
cannot stream or fps is no frame rate.)")
      .def_property_readonly("path", &Model::path, "The model folder (or weights) loaded.")
      .def_property_readonly(
          "fps", [](const Model& m) { return m.shape().fps; },
          "The frame rate the model was trained at.")
      .def_property_readonly(
          "can_stream",
          [](const Model& m) {
            return m.shape().causal && m.shape().generator == "part_attentive";
          },
          "Whether stream() works: the attention is causal.")
      .def_property_readonly(
          "lookahead", [](const Model& m) { return m.shape().lookahead; },
          "Frames of A a streaming model waits for.")
      .def_property_readonly(
          "conditioned", [](const Model& m) { return m.shape().conditioned; },
          "Whether B starts from the start pose given.")
      .def_property_readonly(
          "noise_dims", [](const Model& m) { return m.shape().noise_dims; },
          "z's size for a model with a sampler (0: none; react(samples=K)).")
      .def("__repr__", [](const Model& m) { return "reactgan.Model('" + m.path() + "')"; });
  module.def(
      "shipped_model",
      [](const std::string& name) {
        return pipeline::shipped_model_dir(name, {installed_models_dir()});
      },
      py::arg("name"),
      R"(The folder of a model reactgan ships: "sbu" (the default: the closest to the recorded
person), "sbu-lively" (moves further and faster, nearer a person), "sbu-sampler" (variations),
"sbu-streaming" and "sbu-streaming-lively" (Live, Model.stream), "sbu-fold1-paper" (the
paper's). Raises InputError when it is not installed.)");
}

}  // namespace reactgan::python
