#include "retarget/ceres_refine.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <array>

namespace reactgan {

namespace {

// Parameters of one frame: the root translation, then an angle-axis change per joint
// applied after the frame's starting local rotation.
struct FramePose {
  const Rig& rig;
  const std::vector<Eigen::Quaterniond>& start;  // local rotations before refinement

  // World positions of all joints for parameters p (3 + 3 * joints values).
  template <typename T>
  void positions(const T* p, std::vector<std::array<T, 3>>& out,
                 std::vector<std::array<T, 4>>& world) const {
    const int n = rig.joint_count();
    out.resize(n);
    world.resize(n);
    for (int j = 0; j < n; ++j) {
      T change[4],
          start_q[4] = {T(start[j].w()), T(start[j].x()), T(start[j].y()), T(start[j].z())};
      ceres::AngleAxisToQuaternion(p + 3 + 3 * j, change);
      T local[4];
      ceres::QuaternionProduct(start_q, change, local);
      const Eigen::Vector3f& o = rig.offsets[j];
      const T offset[3] = {T(o.x()), T(o.y()), T(o.z())};
      const int parent = rig.parents[j];
      if (parent < 0) {
        for (int k = 0; k < 3; ++k) out[j][k] = p[k] + offset[k];
        for (int k = 0; k < 4; ++k) world[j][k] = local[k];
      } else {
        T moved[3];
        ceres::UnitQuaternionRotatePoint(world[parent].data(), offset, moved);
        for (int k = 0; k < 3; ++k) out[j][k] = out[parent][k] + moved[k];
        ceres::QuaternionProduct(world[parent].data(), local, world[j].data());
      }
    }
  }
};

struct JointResidual {
  const FramePose* pose;
  int joint;
  Eigen::Vector3d target;
  template <typename T>
  bool operator()(T const* const* blocks, T* residual) const {
    const T* p = blocks[0];  // one block: the whole frame
    std::vector<std::array<T, 3>> positions;
    std::vector<std::array<T, 4>> world;
    pose->positions(p, positions, world);
    for (int k = 0; k < 3; ++k) residual[k] = positions[joint][k] - T(target[k]);
    return true;
  }
};

// The rotation change of every joint against the previous frame's refined pose.
struct SmoothnessResidual {
  const std::vector<Eigen::Quaterniond>* start;
  const std::vector<Eigen::Quaterniond>* previous;
  double weight;
  template <typename T>
  bool operator()(T const* const* blocks, T* residual) const {
    const T* p = blocks[0];  // one block: the whole frame
    for (size_t j = 0; j < start->size(); ++j) {
      const Eigen::Quaterniond& s = (*start)[j];
      const Eigen::Quaterniond inverse_previous = (*previous)[j].conjugate();
      T change[4], local[4], relative[4];
      const T start_q[4] = {T(s.w()), T(s.x()), T(s.y()), T(s.z())};
      const T previous_q[4] = {T(inverse_previous.w()), T(inverse_previous.x()),
                               T(inverse_previous.y()), T(inverse_previous.z())};
      ceres::AngleAxisToQuaternion(p + 3 + 3 * j, change);
      ceres::QuaternionProduct(start_q, change, local);
      ceres::QuaternionProduct(previous_q, local, relative);
      // Small-angle: the vector part is half the rotation; w's sign picks the short way.
      const T sign = relative[0] < T(0) ? T(-1) : T(1);
      for (int k = 0; k < 3; ++k) residual[3 * j + k] = T(2 * weight) * sign * relative[k + 1];
    }
    return true;
  }
};

// A limb's bend (the child bone in the hinge joint's parent frame) must point to +Z (or -Z).
struct HingeResidual {
  const std::vector<Eigen::Quaterniond>* start;
  Hinge hinge;
  Eigen::Vector3d child_offset;
  double weight;
  template <typename T>
  bool operator()(T const* const* blocks, T* residual) const {
    const T* p = blocks[0];  // one block: the whole frame
    const Eigen::Quaterniond& s = (*start)[hinge.joint];
    T change[4], local[4], bone[3];
    const T start_q[4] = {T(s.w()), T(s.x()), T(s.y()), T(s.z())};
    ceres::AngleAxisToQuaternion(p + 3 + 3 * hinge.joint, change);
    ceres::QuaternionProduct(start_q, change, local);
    const T offset[3] = {T(child_offset.x()), T(child_offset.y()), T(child_offset.z())};
    ceres::UnitQuaternionRotatePoint(local, offset, bone);
    const T bend = T(hinge.direction) * bone[2] / T(child_offset.norm());
    residual[0] = bend < T(0) ? T(weight) * bend : T(0);
    return true;
  }
};

}  // namespace

void refine_fit(const Rig& rig, RigAnimation& animation, const std::vector<int>& rig_to_motion,
                const Motion& targets, const std::vector<Hinge>& hinges,
                const RefineOptions& options) {
  const int n = rig.joint_count();
  std::vector<Eigen::Quaterniond> previous;
  for (int f = 0; f < animation.frames; ++f) {
    std::vector<Eigen::Quaterniond> start(n);
    for (int j = 0; j < n; ++j) start[j] = animation.rotations[f][j].cast<double>();
    std::vector<double> p(3 + 3 * n, 0.0);
    for (int k = 0; k < 3; ++k) p[k] = animation.root_translation[f][k];
    const FramePose pose{rig, start};
    ceres::Problem problem;
    // Dynamic parameter count (the rig's), fixed residual sizes.
    auto add = [&](auto* functor, int residuals, ceres::LossFunction* loss) {
      using Functor = std::remove_pointer_t<decltype(functor)>;
      auto* cost = new ceres::DynamicAutoDiffCostFunction<Functor, 8>(functor);
      cost->AddParameterBlock(static_cast<int>(p.size()));
      cost->SetNumResiduals(residuals);
      problem.AddResidualBlock(cost, loss, p.data());
    };
    for (int j = 0; j < n; ++j)
      if (rig_to_motion[j] >= 0)
        add(new JointResidual{&pose, j, targets.at(f, rig_to_motion[j]).cast<double>()}, 3,
            new ceres::HuberLoss(options.robust_scale_m));
    if (!previous.empty())
      add(new SmoothnessResidual{&start, &previous, options.smoothness}, 3 * n, nullptr);
    for (const Hinge& hinge : hinges)
      add(new HingeResidual{&start, hinge, rig.offsets[hinge.child].cast<double>(),
                            options.hinge_weight},
          1, nullptr);
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::DENSE_QR;
    solver.max_num_iterations = options.max_iterations;
    solver.logging_type = ceres::SILENT;
    solver.num_threads = 1;  // frames are small; convert runs characters on all cores
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);

    previous.assign(n, Eigen::Quaterniond::Identity());
    for (int j = 0; j < n; ++j) {
      double change[4];
      ceres::AngleAxisToQuaternion(p.data() + 3 + 3 * j, change);
      const Eigen::Quaterniond local =
          (start[j] * Eigen::Quaterniond(change[0], change[1], change[2], change[3])).normalized();
      previous[j] = local;
      animation.rotations[f][j] = local.cast<float>();
    }
    animation.root_translation[f] = Eigen::Vector3d(p[0], p[1], p[2]).cast<float>();
  }
}

}  // namespace reactgan
