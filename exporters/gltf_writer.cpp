#include "exporters/gltf_writer.h"

#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "exporters/stickman.h"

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

// The character's material and its stickman mesh, skinned to the rig. Returns the mesh.
int add_stickman(tinygltf::Model& model, Builder& builder, const GltfCharacter& character) {
  tinygltf::Material material;
  material.name = character.name;
  material.pbrMetallicRoughness.baseColorFactor = {character.color[0], character.color[1],
                                                   character.color[2], character.color[3]};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.8;
  model.materials.push_back(material);

  const SkinnedMesh mesh = make_stickman(character.rig);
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
  return static_cast<int>(model.meshes.size()) - 1;
}

// Where a character's joints are among the model's nodes.
struct JointNodes {
  int first = 0;  // node of joint 0; joint j is node first + j
  int root = 0;   // node of the root joint
};

// Joint nodes in the rest pose (the bind pose: a T-pose for reactgan's humanoid, the
// user's own for an imported rig), parented as the rig is.
JointNodes add_joint_nodes(tinygltf::Model& model, const GltfCharacter& character) {
  const Rig& rig = character.rig;
  const RigAnimation& anim = character.animation;
  JointNodes nodes{static_cast<int>(model.nodes.size()), static_cast<int>(model.nodes.size())};
  for (int j = 0; j < rig.joint_count(); ++j) {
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
  for (int j = 0; j < rig.joint_count(); ++j) {
    if (rig.parents[j] >= 0)
      model.nodes[nodes.first + rig.parents[j]].children.push_back(nodes.first + j);
    else
      nodes.root = nodes.first + j;
  }
  return nodes;
}

// The skin: inverse bind matrices invert each joint's rest (world) transform. Returns it.
int add_skin(tinygltf::Model& model, Builder& builder, const GltfCharacter& character,
             const JointNodes& nodes) {
  const RestPose rest = rest_pose(character.rig);
  std::vector<float> inverse_bind;
  tinygltf::Skin skin;
  skin.name = character.name;
  for (int j = 0; j < character.rig.joint_count(); ++j) {
    const Eigen::Matrix3f inverse_rotation =
        rest.rotations[j].normalized().toRotationMatrix().transpose();
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.block<3, 3>(0, 0) = inverse_rotation;
    m.block<3, 1>(0, 3) = -inverse_rotation * rest.positions[j];
    inverse_bind.insert(inverse_bind.end(), m.data(),
                        m.data() + 16);  // column-major, as glTF wants
    skin.joints.push_back(nodes.first + j);
  }
  skin.inverseBindMatrices =
      builder.accessor(inverse_bind.data(), inverse_bind.size() * 4, TINYGLTF_COMPONENT_TYPE_FLOAT,
                       TINYGLTF_TYPE_MAT4, character.rig.joint_count());
  skin.skeleton = nodes.root;
  model.skins.push_back(skin);
  return static_cast<int>(model.skins.size()) - 1;
}

// The character's node in the scene: its skeleton and its skinned stickman.
void add_character_node(tinygltf::Model& model, const GltfCharacter& character, int mesh, int skin,
                        const JointNodes& nodes) {
  tinygltf::Node mesh_node;
  mesh_node.name = character.name + "_stickman";
  mesh_node.mesh = mesh;
  mesh_node.skin = skin;
  model.nodes.push_back(mesh_node);
  tinygltf::Node character_root;
  character_root.name = character.name;
  character_root.children = {nodes.root, static_cast<int>(model.nodes.size()) - 1};
  model.nodes.push_back(character_root);
  model.scenes[0].nodes.push_back(static_cast<int>(model.nodes.size()) - 1);
}

// Animation channels: a rotation per joint, the root's translation, and a translation for
// each bone that moves apart from its parent (a deform-only rig's loose bones).
void add_channels(Builder& builder, tinygltf::Animation& animation, const GltfCharacter& character,
                  const JointNodes& nodes) {
  const Rig& rig = character.rig;
  const RigAnimation& anim = character.animation;
  if (anim.frames == 0) return;
  std::vector<float> times;
  for (int f = 0; f < anim.frames; ++f) times.push_back(f / anim.fps);
  const int input =
      builder.accessor(times.data(), times.size() * 4, TINYGLTF_COMPONENT_TYPE_FLOAT,
                       TINYGLTF_TYPE_SCALAR, times.size(), 0, {times.front()}, {times.back()});
  auto add_channel = [&](int node, const char* path, const std::vector<float>& values, int type) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = builder.accessor(values.data(), values.size() * 4,
                                      TINYGLTF_COMPONENT_TYPE_FLOAT, type, anim.frames);
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
    channel.target_node = node;
    channel.target_path = path;
    animation.channels.push_back(channel);
  };
  for (int j = 0; j < rig.joint_count(); ++j) {
    std::vector<float> rotations;
    for (int f = 0; f < anim.frames; ++f) {
      const Eigen::Quaternionf q = anim.rotations[f][j].normalized();
      rotations.insert(rotations.end(), {q.x(), q.y(), q.z(), q.w()});
    }
    add_channel(nodes.first + j, "rotation", rotations, TINYGLTF_TYPE_VEC4);
  }
  std::vector<float> translations;
  for (int f = 0; f < anim.frames; ++f) {
    const Eigen::Vector3f t = anim.root_translation[f] + rig.offsets[nodes.root - nodes.first];
    translations.insert(translations.end(), {t.x(), t.y(), t.z()});
  }
  add_channel(nodes.root, "translation", translations, TINYGLTF_TYPE_VEC3);
  for (int j = 0; j < rig.joint_count(); ++j) {
    if (!anim.moves_apart(rig, j)) continue;
    std::vector<float> offsets;
    for (int f = 0; f < anim.frames; ++f) {
      const Eigen::Vector3f& t = anim.translations[f][j];
      offsets.insert(offsets.end(), {t.x(), t.y(), t.z()});
    }
    add_channel(nodes.first + j, "translation", offsets, TINYGLTF_TYPE_VEC3);
  }
}

// One character: mesh, skeleton, skin, scene node, then its channels in the animation.
void add_character(tinygltf::Model& model, Builder& builder, const GltfCharacter& character,
                   int animation_index) {
  const int mesh = add_stickman(model, builder, character);
  const JointNodes nodes = add_joint_nodes(model, character);
  const int skin = add_skin(model, builder, character, nodes);
  add_character_node(model, character, mesh, skin, nodes);
  add_channels(builder, model.animations[animation_index], character, nodes);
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
  const std::string file = bytes.str();
  // A GLB states its own length (bytes 8-11); a file that came out otherwise (past 4 GB, or
  // cut short by the serialiser) is an error, never "wrote".
  if (binary) {
    uint32_t declared = 0;
    if (file.size() >= 12) std::memcpy(&declared, file.data() + 8, 4);
    if (file.size() < 12 || file.size() > UINT32_MAX || declared != file.size())
      throw InputError(at_place(path, 0, "the GLB came out " + std::to_string(file.size()) +
                                             " bytes but says " + std::to_string(declared) +
                                             "; nothing was written"));
  }
  write_file_atomically(path, file);
}

}  // namespace reactgan
