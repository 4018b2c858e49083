// The C API over the Eigen runtime (bindings/c/reactgan_runtime.h): each entry point turns
// its arguments into the runtime's types, calls it, and turns every exception into a status
// code and the thread's last error, so no C++ exception reaches an engine's C or C# code.
#include "bindings/c/reactgan_runtime.h"

#include <cmath>
#include <filesystem>
#include <memory>
#include <new>
#include <string>

#include "core/error.h"
#include "core/skeleton.h"
#include "model/runtime/live_reactor.h"
#include "model/runtime/reaction_pipeline.h"
#include "model/runtime/runtime_generator.h"

struct reactgan_model {
  std::shared_ptr<const reactgan::runtime::RuntimeGenerator> generator;
};

struct reactgan_reactor {
  std::shared_ptr<const reactgan::runtime::RuntimeGenerator> generator;  // outlives reactor
  std::unique_ptr<reactgan::runtime::LiveReactor> reactor;
};

namespace {

using reactgan::InputError;
using reactgan::Motion;

thread_local std::string last_error;

// A caller's mistake (a null pointer, NaN, a bad count), told apart from the model's files.
class ArgumentError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Runs body, turning what it throws into a status and the last error.
template <class Body>
reactgan_status guarded(Body&& body) {
  try {
    last_error.clear();
    body();
    return REACTGAN_OK;
  } catch (const ArgumentError& error) {
    last_error = error.what();
    return REACTGAN_ERROR_ARGUMENT;
  } catch (const InputError& error) {
    last_error = error.what();
    return REACTGAN_ERROR_INPUT;
  } catch (const std::bad_alloc&) {
    last_error = "out of memory";
    return REACTGAN_ERROR_OUT_OF_MEMORY;
  } catch (const std::exception& error) {
    last_error = std::string(error.what()) + " (an internal error in reactgan)";
    return REACTGAN_ERROR_INTERNAL;
  } catch (...) {
    last_error = "an unknown internal error in reactgan";
    return REACTGAN_ERROR_INTERNAL;
  }
}

void require(bool condition, const std::string& message) {
  if (!condition) throw ArgumentError(message);
}

constexpr int kDims = reactgan::sbu::kJointCount * 3;

// count poses at values, every number finite; what names the argument in the error.
void require_poses(const float* values, long long count, const char* what) {
  require(values != nullptr, std::string(what) + " is null");
  for (long long i = 0; i < count * kDims; ++i)
    if (!std::isfinite(values[i]))
      throw ArgumentError(std::string(what) + ": pose " + std::to_string(i / kDims) + ", joint " +
                          std::to_string(i % kDims / 3) + " is not a finite number");
}

void require_finite_output(const float* values, long long count) {
  for (long long i = 0; i < count * kDims; ++i)
    if (!std::isfinite(values[i]))
      throw InputError("the model's reaction is not finite (its weights are out of range)");
}

std::string weights_path(const char* path) {
  require(path != nullptr && *path, "the model's path is null or empty");
  const std::filesystem::path given(path);
  std::error_code error;
  return std::filesystem::is_directory(given, error) ? (given / "generator.safetensors").string()
                                                     : given.string();
}

Motion one_pose(const float* pose) {
  Motion motion(1, reactgan::sbu::kJointCount, 15.0f);
  std::copy(pose, pose + kDims, motion.positions.begin());
  return motion;
}

}  // namespace

extern "C" {

const char* reactgan_version(void) { return REACTGAN_VERSION; }

const char* reactgan_last_error(void) { return last_error.c_str(); }

int reactgan_joint_count(void) { return reactgan::sbu::kJointCount; }

const char* reactgan_joint_name(int joint) {
  const reactgan::Skeleton& skeleton = reactgan::sbu_skeleton();
  if (joint < 0 || joint >= skeleton.joint_count()) return nullptr;
  return skeleton.joint_names[joint].c_str();
}

reactgan_status reactgan_model_load(const char* path, reactgan_model** model) {
  return guarded([&] {
    require(model != nullptr, "the model's out-pointer is null");
    *model = nullptr;
    auto generator = std::make_shared<const reactgan::runtime::RuntimeGenerator>(
        reactgan::runtime::RuntimeGenerator::load(weights_path(path)));
    if (generator->shape().joints != reactgan::sbu::kJointCount)
      throw InputError(std::string(path) + ": the model has " +
                       std::to_string(generator->shape().joints) + " joints, not 15");
    *model = new reactgan_model{std::move(generator)};
  });
}

void reactgan_model_free(reactgan_model* model) { delete model; }

float reactgan_model_fps(const reactgan_model* model) {
  return model ? model->generator->shape().fps : 0.0f;
}

int reactgan_model_can_stream(const reactgan_model* model) {
  return model && model->generator->shape().causal &&
         model->generator->shape().generator == "part_attentive";
}

int reactgan_model_lookahead(const reactgan_model* model) {
  return reactgan_model_can_stream(model) ? model->generator->shape().lookahead : 0;
}

reactgan_status reactgan_react(const reactgan_model* model, const float* a, int frames, float fps,
                               const float* b_start, float* b) {
  return guarded([&] {
    require(model != nullptr, "the model is null");
    require(frames > 0, "frames must be at least 1 (it is " + std::to_string(frames) + ")");
    require(reactgan::plausible_frame_rate(fps),
            "fps must be 0.1 to 10000 (it is " + std::to_string(fps) + ")");
    require_poses(a, frames, "a");
    if (b_start) require_poses(b_start, 1, "b_start");
    require(b != nullptr, "b is null");
    Motion a_world(frames, reactgan::sbu::kJointCount, fps);
    std::copy(a, a + static_cast<long long>(frames) * kDims, a_world.positions.begin());
    const Motion start = b_start ? one_pose(b_start) : Motion();
    const reactgan::runtime::WorldReaction reaction =
        reactgan::runtime::react_in_world(*model->generator, a_world, b_start ? &start : nullptr);
    require_finite_output(reaction.b.positions.data(), frames);
    std::copy(reaction.b.positions.begin(), reaction.b.positions.end(), b);
  });
}

reactgan_status reactgan_reactor_create(const reactgan_model* model, const float* b_start,
                                        reactgan_reactor** reactor) {
  return reactgan_reactor_create_at_rate(model, b_start, 0.0f, reactor);
}

reactgan_status reactgan_reactor_create_at_rate(const reactgan_model* model, const float* b_start,
                                                float fps, reactgan_reactor** reactor) {
  return guarded([&] {
    require(reactor != nullptr, "the reactor's out-pointer is null");
    *reactor = nullptr;
    require(model != nullptr, "the model is null");
    require(fps == 0 || reactgan::plausible_frame_rate(fps),
            "fps must be 0 (the model's) or 0.1 to 10000 (it is " + std::to_string(fps) + ")");
    if (b_start) require_poses(b_start, 1, "b_start");
    auto handle = std::make_unique<reactgan_reactor>();
    handle->generator = model->generator;
    handle->reactor =
        std::make_unique<reactgan::runtime::LiveReactor>(*handle->generator, b_start,
                                                         /*start_as_posed=*/false, fps);
    *reactor = handle.release();
  });
}

reactgan_status reactgan_reactor_step(reactgan_reactor* reactor, const float* a, float* b,
                                      int* b_ready) {
  return guarded([&] {
    require(reactor != nullptr, "the reactor is null");
    require(b != nullptr && b_ready != nullptr, "b or b_ready is null");
    *b_ready = 0;
    require_poses(a, 1, "a");
    const std::optional<std::vector<float>> pose = reactor->reactor->step(a);
    if (!pose) return;
    require_finite_output(pose->data(), 1);
    std::copy(pose->begin(), pose->end(), b);
    *b_ready = 1;
  });
}

reactgan_status reactgan_reactor_finish(reactgan_reactor* reactor, float* b, int capacity,
                                        int* b_count) {
  return guarded([&] {
    require(reactor != nullptr, "the reactor is null");
    require(b_count != nullptr, "b_count is null");
    *b_count = 0;
    const int remaining = reactor->reactor->frames_pending();
    require(capacity >= remaining, "capacity " + std::to_string(capacity) +
                                       " has no room for the " + std::to_string(remaining) +
                                       " poses left");
    require(b != nullptr || capacity == 0, "b is null");
    const std::vector<std::vector<float>> poses = reactor->reactor->finish();
    for (const std::vector<float>& pose : poses) {
      require_finite_output(pose.data(), 1);
      std::copy(pose.begin(), pose.end(), b + static_cast<long long>(*b_count) * kDims);
      ++*b_count;
    }
  });
}

reactgan_status reactgan_reactor_reset(reactgan_reactor* reactor) {
  return guarded([&] {
    require(reactor != nullptr, "the reactor is null");
    reactor->reactor->reset();
  });
}

int reactgan_reactor_frames(const reactgan_reactor* reactor) {
  return reactor ? reactor->reactor->frames_pushed() : 0;
}

int reactgan_reactor_pending(const reactgan_reactor* reactor) {
  return reactor ? reactor->reactor->frames_pending() : 0;
}

void reactgan_reactor_free(reactgan_reactor* reactor) { delete reactor; }

}  // extern "C"
