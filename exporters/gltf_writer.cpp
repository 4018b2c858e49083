#include "gltf_writer.h"

#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cstring>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "stickman.h"

namespace reactgan {

namespace {

// Appends bytes as a new buffer view (4-byte aligned) and an accessor over it.
class Builder {
 public:
  explicit Builder(tinygltf::Model& model) : model_(model) { model_.buffers.resize(1); }

  int accessor(const void* data, size_t bytes, int component, int type, size_t count,
               int target = 0, std::vector<double> min = {}, std::vector<double> max = {}) {
    std::vector<unsigned char>& buffer = model_.buffers[0].data;
    while (buffer.size() % 4) buffer.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    if (target) view.target = target;
    const auto* begin = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), begin, begin + bytes);
    model_.bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model_.bufferViews.size()) - 1;
    accessor.componentType = component;
    accessor.type = type;
    accessor.count = count;
    accessor.minValues = std::move(min);
    accessor.maxValues = std::move(max);
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

 private:
  tinygltf::Model& model_;
};

template <typename Vectors>
std::pair<std::vector<double>, std::vector<double>> bounds(const Vectors& values) {
  std::vector<double> low(3, 1e30), high(3, -1e30);
  for (const auto& v : values)
    for (int i = 0; i < 3; ++i)
      low[i] = std::min<double>(low[i], v[i]), high[i] = std::max<double>(high[i], v[i]);
  return {low, high};
}

void add_character(tinygltf::Model& model, Builder& builder, const GltfCharacter& character,
                   int animation_index) {
  const Rig& rig = character.rig;
  const RigAnimation& anim = character.animation;
  const int joints = rig.joint_count();

  // Material and stickman mesh.
  tinygltf::Material material;
  material.name = character.name;
  material.pbrMetallicRoughness.baseColorFactor = {character.color[0], character.color[1],
                                                   character.color[2], character.color[3]};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.8;
  model.materials.push_back(material);

  const SkinnedMesh mesh = make_stickman(rig);
  std::vector<float> positions, normals;
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    for (int k = 0; k < 3; ++k)
      positions.push_back(mesh.positions[i][k]), normals.push_back(mesh.normals[i][k]);
  const auto [low, high] = bounds(mesh.positions);
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.material = static_cast<int>(model.materials.size()) - 1;
  primitive.attributes["POSITION"] = builder.accessor(
      positions.data(), positions.size() * 4, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
      mesh.positions.size(), TINYGLTF_TARGET_ARRAY_BUFFER, low, high);
  primitive.attributes["NORMAL"] =
      builder.accessor(normals.data(), normals.size() * 4, TINYGLTF_COMPONENT_TYPE_FLOAT,
                       TINYGLTF_TYPE_VEC3, mesh.normals.size(), TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.attributes["JOINTS_0"] = builder.accessor(
      mesh.joints.data(), mesh.joints.size() * 2, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
      TINYGLTF_TYPE_VEC4, mesh.positions.size(), TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.attributes["WEIGHTS_0"] =
      builder.accessor(mesh.weights.data(), mesh.weights.size() * 4, TINYGLTF_COMPONENT_TYPE_FLOAT,
                       TINYGLTF_TYPE_VEC4, mesh.positions.size(), TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.indices = builder.accessor(mesh.indices.data(), mesh.indices.size() * 4,
                                       TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                       mesh.indices.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = character.name + "_stickman";
  gltf_mesh.primitives.push_back(primitive);
  model.meshes.push_back(gltf_mesh);

  // Joint nodes in the rest pose (the bind pose: a T-pose for reactgan's humanoid, the
  // user's own for an imported rig).
  const int first_joint = static_cast<int>(model.nodes.size());
  for (int j = 0; j < joints; ++j) {
    tinygltf::Node node;
    node.name = character.name + "_" + rig.joint_names[j];
    const Eigen::Vector3f t = rig.parents[j] < 0 ? Eigen::Vector3f(anim.root_translation.empty()
                                                                       ? Eigen::Vector3f::Zero()
                                                                       : anim.root_translation[0])
                                                 : rig.offsets[j];
    node.translation = {t.x(), t.y(), t.z()};
    const Eigen::Quaternionf r = rig.rest_rotation(j).normalized();
    if (!r.isApprox(Eigen::Quaternionf::Identity(), 1e-7f))
      node.rotation = {r.x(), r.y(), r.z(), r.w()};
    model.nodes.push_back(node);
  }
  int root_joint = first_joint;
  for (int j = 0; j < joints; ++j) {
    if (rig.parents[j] >= 0)
      model.nodes[first_joint + rig.parents[j]].children.push_back(first_joint + j);
    else
      root_joint = first_joint + j;
  }

  // Skin: inverse bind matrices invert each joint's rest (world) transform.
  const RestPose rest = rest_pose(rig);
  std::vector<float> inverse_bind;
  tinygltf::Skin skin;
  skin.name = character.name;
  for (int j = 0; j < joints; ++j) {
    const Eigen::Matrix3f inverse_rotation =
        rest.rotations[j].normalized().toRotationMatrix().transpose();
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.block<3, 3>(0, 0) = inverse_rotation;
    m.block<3, 1>(0, 3) = -inverse_rotation * rest.positions[j];
    inverse_bind.insert(inverse_bind.end(), m.data(),
                        m.data() + 16);  // column-major, as glTF wants
    skin.joints.push_back(first_joint + j);
  }
  skin.inverseBindMatrices =
      builder.accessor(inverse_bind.data(), inverse_bind.size() * 4, TINYGLTF_COMPONENT_TYPE_FLOAT,
                       TINYGLTF_TYPE_MAT4, joints);
  skin.skeleton = root_joint;
  model.skins.push_back(skin);

  tinygltf::Node mesh_node;
  mesh_node.name = character.name + "_stickman";
  mesh_node.mesh = static_cast<int>(model.meshes.size()) - 1;
  mesh_node.skin = static_cast<int>(model.skins.size()) - 1;
  model.nodes.push_back(mesh_node);
  tinygltf::Node character_root;
  character_root.name = character.name;
  character_root.children = {root_joint, static_cast<int>(model.nodes.size()) - 1};
  model.nodes.push_back(character_root);
  model.scenes[0].nodes.push_back(static_cast<int>(model.nodes.size()) - 1);

  // Animation channels: a rotation per joint, the root's translation.
  if (anim.frames == 0) return;
  std::vector<float> times;
  for (int f = 0; f < anim.frames; ++f) times.push_back(f / anim.fps);
  const int input =
      builder.accessor(times.data(), times.size() * 4, TINYGLTF_COMPONENT_TYPE_FLOAT,
                       TINYGLTF_TYPE_SCALAR, times.size(), 0, {times.front()}, {times.back()});
  tinygltf::Animation& animation = model.animations[animation_index];
  auto add_channel = [&](int node, const char* path, const std::vector<float>& values, int type,
                         size_t count) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = builder.accessor(values.data(), values.size() * 4,
                                      TINYGLTF_COMPONENT_TYPE_FLOAT, type, count);
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
    channel.target_node = node;
    channel.target_path = path;
    animation.channels.push_back(channel);
  };
  for (int j = 0; j < joints; ++j) {
    std::vector<float> rotations;
    for (int f = 0; f < anim.frames; ++f) {
      const Eigen::Quaternionf q = anim.rotations[f][j].normalized();
      rotations.insert(rotations.end(), {q.x(), q.y(), q.z(), q.w()});
    }
    add_channel(first_joint + j, "rotation", rotations, TINYGLTF_TYPE_VEC4, anim.frames);
  }
  std::vector<float> translations;
  for (int f = 0; f < anim.frames; ++f) {
    const int root = root_joint - first_joint;
    const Eigen::Vector3f t = anim.root_translation[f] + rig.offsets[root];
    translations.insert(translations.end(), {t.x(), t.y(), t.z()});
  }
  add_channel(root_joint, "translation", translations, TINYGLTF_TYPE_VEC3, anim.frames);
  // Bones that move apart from their parent (a deform-only rig's loose bones).
  for (int j = 0; j < joints; ++j) {
    if (!anim.moves_apart(rig, j)) continue;
    std::vector<float> offsets;
    for (int f = 0; f < anim.frames; ++f) {
      const Eigen::Vector3f& t = anim.translations[f][j];
      offsets.insert(offsets.end(), {t.x(), t.y(), t.z()});
    }
    add_channel(first_joint + j, "translation", offsets, TINYGLTF_TYPE_VEC3, anim.frames);
  }
}

}  // namespace

void write_gltf(const std::string& path, const std::vector<GltfCharacter>& characters,
                bool binary) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "reactgan";
  // The frame rate and characters, for importers (the Blender add-on sets the scene's fps
  // from it before importing: glTF itself stores seconds only).
  if (!characters.empty()) {
    tinygltf::Value::Array names;
    for (const GltfCharacter& character : characters) names.emplace_back(character.name);
    tinygltf::Value::Object info;
    info["fps"] = tinygltf::Value(static_cast<double>(characters[0].animation.fps));
    info["frames"] = tinygltf::Value(characters[0].animation.frames);
    info["characters"] = tinygltf::Value(names);
    tinygltf::Value::Object extras;
    extras["reactgan"] = tinygltf::Value(info);
    model.asset.extras = tinygltf::Value(extras);
  }
  model.scenes.resize(1);
  model.scenes[0].name = "interaction";
  model.defaultScene = 0;
  model.animations.resize(1);
  model.animations[0].name = "interaction";
  Builder builder(model);
  for (const GltfCharacter& character : characters) add_character(model, builder, character, 0);
  if (model.animations[0].channels.empty()) model.animations.clear();
  tinygltf::TinyGLTF writer;
  std::ostringstream bytes;
  if (!writer.WriteGltfSceneToStream(&model, bytes, !binary, binary))
    throw InputError(at_place(path, 0, "glTF serialisation failed"));
  write_file_atomically(path, bytes.str());
}

}  // namespace reactgan
