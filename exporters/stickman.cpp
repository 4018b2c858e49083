#include "exporters/stickman.h"

#include <Eigen/Geometry>
#include <cmath>

namespace reactgan {

namespace {
constexpr float kPi = 3.14159265f;

void add_vertex(SkinnedMesh& mesh, const Eigen::Vector3f& p, const Eigen::Vector3f& n, int joint) {
  mesh.positions.push_back(p);
  mesh.normals.push_back(n.normalized());
  mesh.joints.insert(mesh.joints.end(), {static_cast<uint16_t>(joint), 0, 0, 0});
  mesh.weights.insert(mesh.weights.end(), {1.0f, 0.0f, 0.0f, 0.0f});
}

void add_cylinder(SkinnedMesh& mesh, const Eigen::Vector3f& from, const Eigen::Vector3f& to,
                  float radius, int joint) {
  constexpr int sides = 8;
  const Eigen::Vector3f axis = (to - from).normalized();
  const Eigen::Vector3f any =
      std::abs(axis.y()) < 0.9f ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitX();
  const Eigen::Vector3f u = axis.cross(any).normalized(), v = axis.cross(u);
  const uint32_t base = static_cast<uint32_t>(mesh.positions.size());
  for (int i = 0; i < sides; ++i) {
    const float a = 2 * kPi * i / sides;
    const Eigen::Vector3f n = std::cos(a) * u + std::sin(a) * v;
    add_vertex(mesh, from + radius * n, n, joint);
    add_vertex(mesh, to + radius * n, n, joint);
  }
  for (int i = 0; i < sides; ++i) {
    const uint32_t a = base + 2 * i, b = base + 2 * ((i + 1) % sides);
    mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
  }
}

void add_sphere(SkinnedMesh& mesh, const Eigen::Vector3f& centre, float radius, int joint) {
  constexpr int rings = 6, segments = 8;
  const uint32_t base = static_cast<uint32_t>(mesh.positions.size());
  for (int r = 0; r <= rings; ++r) {
    const float theta = kPi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const float phi = 2 * kPi * s / segments;
      const Eigen::Vector3f n(std::sin(theta) * std::cos(phi), std::cos(theta),
                              std::sin(theta) * std::sin(phi));
      add_vertex(mesh, centre + radius * n, n, joint);
    }
  }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = base + r * segments + s, b = base + r * segments + (s + 1) % segments;
      const uint32_t c = a + segments, d = b + segments;
      // Counter-clockwise seen from outside (glTF's front faces), like the cylinders.
      mesh.indices.insert(mesh.indices.end(), {a, b, c, b, d, c});
    }
}
}  // namespace

SkinnedMesh make_stickman(const Rig& rig, float bone_radius, float joint_radius) {
  SkinnedMesh mesh;
  const std::vector<Eigen::Vector3f> rest = rest_pose(rig).positions;
  for (int j = 0; j < rig.joint_count(); ++j) {
    add_sphere(mesh, rest[j], joint_radius, j);
    if (rig.parents[j] >= 0 && rig.offsets[j].norm() > 1e-4f)
      add_cylinder(mesh, rest[rig.parents[j]], rest[j], bone_radius, rig.parents[j]);
  }
  return mesh;
}

}  // namespace reactgan
