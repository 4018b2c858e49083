// The humanoid found from the hierarchy and rest pose, in skeletons named and built as the
// tools animators use build them: Unreal's Mannequin (Z up, twist and IK bones), Unity's
// Humanoid, Character Creator (thighs below a separate pelvis bone), VRM (facing -Z),
// Mixamo (centimetres, fingers, end bones), a rig named in no known way, and a rig whose
// bones hang loose from the armature (a deform-only export).
#include <catch2/catch.hpp>
#include <functional>
#include <map>

#include "core/error.h"
#include "core/skeleton.h"
#include "datasets/synthetic.h"
#include "exporters/gltf_writer.h"
#include "retarget/rig_import.h"
#include "retarget/rig_retarget.h"
#include "retarget/skeleton_structure.h"
#include "tests/temp_dir.h"

using namespace reactgan;

namespace {
using Vec = Eigen::Vector3f;

// A standing humanoid in an A-pose (metres, +Y up, facing +Z, its left at +X), by joint.
Vec body(const std::string& joint, int side = 0) {
  const float x = side;  // +1 left, -1 right
  static const std::map<std::string, Vec> at = {{"pelvis", {0, 1.0f, 0}},
                                                {"spine1", {0, 1.12f, 0.01f}},
                                                {"spine2", {0, 1.25f, 0.01f}},
                                                {"spine3", {0, 1.38f, 0}},
                                                {"neck", {0, 1.5f, 0}},
                                                {"neck2", {0, 1.56f, 0.01f}},
                                                {"head", {0, 1.62f, 0.02f}},
                                                {"head_top", {0, 1.8f, 0.02f}},
                                                {"clavicle", {0.03f, 1.45f, 0.02f}},
                                                {"shoulder", {0.18f, 1.45f, 0}},
                                                {"elbow", {0.38f, 1.25f, -0.01f}},
                                                {"wrist", {0.56f, 1.07f, 0}},
                                                {"finger", {0.6f, 1.03f, 0.02f}},
                                                {"finger_tip", {0.66f, 0.97f, 0.02f}},
                                                {"thumb", {0.58f, 1.04f, 0.05f}},
                                                {"hip", {0.1f, 0.95f, 0}},
                                                {"knee", {0.1f, 0.52f, 0.02f}},
                                                {"ankle", {0.1f, 0.08f, 0}},
                                                {"toe", {0.1f, 0.02f, 0.12f}},
                                                {"toe_end", {0.1f, 0.02f, 0.2f}}};
  Vec p = at.at(joint);
  if (side != 0) p.x() *= x;
  return p;
}
Vec mid(const Vec& a, const Vec& b) { return 0.5f * (a + b); }

struct Builder {
  SkeletonGraph graph;
  std::function<Vec(Vec)> place = [](Vec p) { return p; };
  void add(const std::string& name, const std::string& parent, const Vec& p) {
    int parent_index = -1;
    for (int i = 0; i < graph.size(); ++i)
      if (graph.names[i] == parent) parent_index = i;
    REQUIRE((parent.empty() || parent_index >= 0));
    graph.names.push_back(name);
    graph.parents.push_back(parent_index);
    graph.positions.push_back(place(p));
  }
};

// The skeleton as a rig at rest: offsets from the positions, no rotations.
Rig rig_of(const SkeletonGraph& graph) {
  Rig rig;
  for (int i = 0; i < graph.size(); ++i) {
    const int p = graph.parents[i];
    rig.joint_names.push_back(graph.names[i]);
    rig.parents.push_back(p);
    rig.offsets.push_back(p < 0 ? Vec::Zero() : Vec(graph.positions[i] - graph.positions[p]));
    rig.end_sites.push_back(Vec::Zero());
  }
  return rig;
}

// The skeleton as a rig file (glTF, bones at rest with no rotation), read back through
// Assimp, and a real-looking interaction (a synthetic handshake's B) retargeted onto it:
// per limb and for the pelvis-to-neck line, the mean angle between the rig's direction
// and reactgan's own humanoid's, in degrees; the worst part's too.
std::pair<float, float> retarget_angles(const SkeletonGraph& graph) {
  const Rig rig = rig_of(graph);
  TempDir dir;
  const std::string path = dir.file("rig.glb");
  RigAnimation rest;
  write_gltf(path, {{"c", rig, rest, kColorB}}, true);
  const UserRig user = load_user_rig(path);
  SynthOptions options;
  const Motion motion = synthesise_interaction(options, "s01s02", 5, 0).b;
  const IkResult humanoid = fit_humanoid(motion);
  const IkResult fit = retarget_to_rig(motion, user);
  const Motion reference = motion_from_rig(humanoid);
  using namespace sbu;
  const std::vector<std::pair<int, int>> parts = {
      {kLeftShoulder, kLeftElbow}, {kLeftElbow, kLeftHand},  {kRightShoulder, kRightElbow},
      {kRightElbow, kRightHand},   {kLeftHip, kLeftKnee},    {kLeftKnee, kLeftFoot},
      {kRightHip, kRightKnee},     {kRightKnee, kRightFoot}, {-1, kNeck}};
  std::vector<float> sums(parts.size(), 0);
  for (int f = 0; f < motion.frames; ++f) {
    const std::vector<Vec> p = forward_kinematics(fit.rig, fit.animation, f);
    auto at = [&](int s) {
      return s < 0 ? Vec(0.5f * (p[user.sbu_to_rig[kLeftHip]] + p[user.sbu_to_rig[kRightHip]]))
                   : p[user.sbu_to_rig[s]];
    };
    auto ref = [&](int s) {
      return s < 0 ? Vec(0.5f * (reference.at(f, kLeftHip) + reference.at(f, kRightHip)))
                   : Vec(reference.at(f, s));
    };
    for (size_t k = 0; k < parts.size(); ++k) {
      const auto [from, to] = parts[k];
      const float cosine = (at(to) - at(from)).normalized().dot((ref(to) - ref(from)).normalized());
      sums[k] += std::acos(std::clamp(cosine, -1.0f, 1.0f)) * 57.2958f / motion.frames;
    }
  }
  float mean = 0, worst = 0;
  for (float part : sums) mean += part / sums.size(), worst = std::max(worst, part);
  return {mean, worst};
}

// "head=Head neck=Neck ...": a mismatch reads as the names that differ.
std::string text(const std::map<std::string, std::string>& map) {
  std::string out;
  for (const auto& [joint, name] : map) out += joint + "=" + name + " ";
  return out;
}

std::string mapped(const SkeletonGraph& graph) {
  const HumanoidLayout layout = find_humanoid(graph, "rig.fbx");
  std::map<std::string, std::string> out;
  for (int j = 0; j < sbu::kJointCount; ++j)
    out[sbu_skeleton().joint_names[j]] = graph.names[layout.sbu_joints[j]];
  return text(out);
}

// reactgan's joint -> the rig's name, with {s} the side's letter or word.
std::string expected(const std::map<std::string, std::string>& centre,
                     const std::map<std::string, std::string>& sided, const std::string& left,
                     const std::string& right) {
  std::map<std::string, std::string> out = centre;
  for (const auto& [joint, pattern] : sided)
    for (const auto& [side, word] :
         {std::pair<std::string, std::string>{"left_", left}, {"right_", right}}) {
      std::string name = pattern;
      name.replace(name.find("{s}"), 3, word);
      out[side + joint] = name;
    }
  return text(out);
}
}  // namespace

TEST_CASE("Unreal's Mannequin: Z up, five spine bones, two neck bones, twist and IK bones",
          "[retarget][structure]") {
  Builder b;
  b.place = [](Vec p) { return Vec(p.x(), -p.z(), p.y()); };  // Z up, facing -Y
  b.add("root", "", Vec::Zero());
  b.add("pelvis", "root", body("pelvis"));
  const char* spines[] = {"spine_01", "spine_02", "spine_03", "spine_04", "spine_05"};
  for (int i = 0; i < 5; ++i)
    b.add(spines[i], i ? spines[i - 1] : "pelvis",
          body("pelvis") + (i + 1) / 6.0f * (body("neck") - body("pelvis")));
  b.add("neck_01", "spine_05", body("neck"));
  b.add("neck_02", "neck_01", body("neck2"));
  b.add("head", "neck_02", body("head"));
  for (const auto& [s, side] : {std::pair<std::string, int>{"l", 1}, {"r", -1}}) {
    b.add("clavicle_" + s, "spine_05", body("clavicle", side));
    b.add("upperarm_" + s, "clavicle_" + s, body("shoulder", side));
    b.add("lowerarm_" + s, "upperarm_" + s, body("elbow", side));
    b.add("upperarm_twist_01_" + s, "upperarm_" + s,
          mid(body("shoulder", side), body("elbow", side)));
    b.add("hand_" + s, "lowerarm_" + s, body("wrist", side));
    b.add("lowerarm_twist_01_" + s, "lowerarm_" + s, mid(body("elbow", side), body("wrist", side)));
    b.add("index_01_" + s, "hand_" + s, body("finger", side));
    b.add("index_02_" + s, "index_01_" + s, body("finger_tip", side));
    b.add("thumb_01_" + s, "hand_" + s, body("thumb", side));
    b.add("thigh_" + s, "pelvis", body("hip", side));
    b.add("thigh_twist_01_" + s, "thigh_" + s, mid(body("hip", side), body("knee", side)));
    b.add("calf_" + s, "thigh_" + s, body("knee", side));
    b.add("foot_" + s, "calf_" + s, body("ankle", side));
    b.add("ball_" + s, "foot_" + s, body("toe", side));
  }
  b.add("ik_foot_root", "root", Vec::Zero());
  b.add("ik_foot_l", "ik_foot_root", body("ankle", 1));
  b.add("ik_foot_r", "ik_foot_root", body("ankle", -1));
  b.add("ik_hand_root", "root", Vec::Zero());
  b.add("ik_hand_gun", "ik_hand_root", body("wrist", -1));
  b.add("ik_hand_r", "ik_hand_gun", body("wrist", -1));
  b.add("ik_hand_l", "ik_hand_gun", body("wrist", 1));
  const HumanoidLayout layout = find_humanoid(b.graph, "mannequin.fbx");
  CHECK(b.graph.names[layout.pelvis] == "pelvis");
  CHECK(layout.up.isApprox(Vec::UnitZ()));
  CHECK(layout.spine.size() == 6);  // pelvis and spine_01-05
  CHECK(layout.neck.size() == 3);   // neck_01, neck_02, head
  CHECK(mapped(b.graph) == expected({{"head", "head"}, {"neck", "neck_01"}, {"torso", "spine_03"}},
                                    {{"shoulder", "upperarm_{s}"},
                                     {"elbow", "lowerarm_{s}"},
                                     {"hand", "hand_{s}"},
                                     {"hip", "thigh_{s}"},
                                     {"knee", "calf_{s}"},
                                     {"foot", "foot_{s}"}},
                                    "l", "r"));
  {
    const auto [mean, worst] = retarget_angles(b.graph);
    CHECK(mean < 5.0f);
    CHECK(worst < 10.0f);
  }
  // Its IK bones hang from the root: the feet move with the calves (so they stay at the
  // ankles), the gun hand with the right forearm (ik_hand_l/r below it, with it); the IK
  // roots at the floor's origin drive nothing.
  const HumanoidLayout mapped_layout = map_humanoid(b.graph, "mannequin.fbx");
  std::map<std::string, std::string> ik;
  for (const HumanoidLayout::IkTarget& target : mapped_layout.ik_targets)
    ik[b.graph.names[target.node]] = sbu_skeleton().joint_names[target.moves_with_sbu_joint];
  CHECK(ik == std::map<std::string, std::string>{{"ik_foot_l", "left_knee"},
                                                 {"ik_foot_r", "right_knee"},
                                                 {"ik_hand_gun", "right_elbow"}});
  auto node = [&](const std::string& name) {
    return static_cast<int>(std::find(b.graph.names.begin(), b.graph.names.end(), name) -
                            b.graph.names.begin());
  };
  CHECK(mapped_layout.motion_parents[node("ik_foot_l")] == node("calf_l"));
  CHECK(mapped_layout.motion_parents[node("ik_foot_root")] == node("root"));
  CHECK(mapped_layout.motion_parents[node("ik_hand_l")] == node("ik_hand_gun"));
}

TEST_CASE(
    "Unity's Humanoid and Character Creator, whose thighs hang from a pelvis bone below "
    "the hip",
    "[retarget][structure]") {
  Builder unity;
  unity.add("Hips", "", body("pelvis"));
  unity.add("Spine", "Hips", body("spine1"));
  unity.add("Chest", "Spine", body("spine2"));
  unity.add("UpperChest", "Chest", body("spine3"));
  unity.add("Neck", "UpperChest", body("neck"));
  unity.add("Head", "Neck", body("head"));
  for (const auto& [s, side] : {std::pair<std::string, int>{"Left", 1}, {"Right", -1}}) {
    unity.add(s + "Shoulder", "UpperChest", body("clavicle", side));
    unity.add(s + "UpperArm", s + "Shoulder", body("shoulder", side));
    unity.add(s + "LowerArm", s + "UpperArm", body("elbow", side));
    unity.add(s + "Hand", s + "LowerArm", body("wrist", side));
    unity.add(s + "UpperLeg", "Hips", body("hip", side));
    unity.add(s + "LowerLeg", s + "UpperLeg", body("knee", side));
    unity.add(s + "Foot", s + "LowerLeg", body("ankle", side));
    unity.add(s + "Toes", s + "Foot", body("toe", side));
  }
  CHECK(mapped(unity.graph) == expected({{"head", "Head"}, {"neck", "Neck"}, {"torso", "Chest"}},
                                        {{"shoulder", "{s}UpperArm"},
                                         {"elbow", "{s}LowerArm"},
                                         {"hand", "{s}Hand"},
                                         {"hip", "{s}UpperLeg"},
                                         {"knee", "{s}LowerLeg"},
                                         {"foot", "{s}Foot"}},
                                        "Left", "Right"));
  {
    const auto [mean, worst] = retarget_angles(unity.graph);
    CHECK(mean < 5.0f);
    CHECK(worst < 10.0f);
  }

  Builder cc;
  cc.add("CC_Base_BoneRoot", "", Vec::Zero());
  cc.add("CC_Base_Hip", "CC_Base_BoneRoot", body("pelvis"));
  cc.add("CC_Base_Pelvis", "CC_Base_Hip", body("pelvis") - Vec(0, 0.02f, 0));
  cc.add("CC_Base_Waist", "CC_Base_Hip", body("spine1"));
  cc.add("CC_Base_Spine01", "CC_Base_Waist", body("spine2"));
  cc.add("CC_Base_Spine02", "CC_Base_Spine01", body("spine3"));
  cc.add("CC_Base_NeckTwist01", "CC_Base_Spine02", body("neck"));
  cc.add("CC_Base_NeckTwist02", "CC_Base_NeckTwist01", body("neck2"));
  cc.add("CC_Base_Head", "CC_Base_NeckTwist02", body("head"));
  for (const auto& [s, side] : {std::pair<std::string, int>{"L", 1}, {"R", -1}}) {
    const std::string p = "CC_Base_" + s + "_";
    cc.add(p + "Clavicle", "CC_Base_Spine02", body("clavicle", side));
    cc.add(p + "Upperarm", p + "Clavicle", body("shoulder", side));
    cc.add(p + "UpperarmTwist01", p + "Upperarm", mid(body("shoulder", side), body("elbow", side)));
    cc.add(p + "Forearm", p + "Upperarm", body("elbow", side));
    cc.add(p + "ForearmTwist01", p + "Forearm", mid(body("elbow", side), body("wrist", side)));
    cc.add(p + "Hand", p + "Forearm", body("wrist", side));
    cc.add(p + "Mid1", p + "Hand", body("finger", side));
    cc.add(p + "Mid2", p + "Mid1", body("finger_tip", side));
    cc.add(p + "Thigh", "CC_Base_Pelvis", body("hip", side));
    cc.add(p + "Calf", p + "Thigh", body("knee", side));
    cc.add(p + "Foot", p + "Calf", body("ankle", side));
    cc.add(p + "ToeBase", p + "Foot", body("toe", side));
  }
  const HumanoidLayout layout = find_humanoid(cc.graph, "cc.fbx");
  CHECK(cc.graph.names[layout.pelvis] == "CC_Base_Hip");
  CHECK(mapped(cc.graph) == expected({{"head", "CC_Base_Head"},
                                      {"neck", "CC_Base_NeckTwist01"},
                                      {"torso", "CC_Base_Spine01"}},
                                     {{"shoulder", "CC_Base_{s}_Upperarm"},
                                      {"elbow", "CC_Base_{s}_Forearm"},
                                      {"hand", "CC_Base_{s}_Hand"},
                                      {"hip", "CC_Base_{s}_Thigh"},
                                      {"knee", "CC_Base_{s}_Calf"},
                                      {"foot", "CC_Base_{s}_Foot"}},
                                     "L", "R"));
  {
    const auto [mean, worst] = retarget_angles(cc.graph);
    CHECK(mean < 5.0f);
    CHECK(worst < 10.0f);
  }
}

TEST_CASE(
    "VRM faces -Z and Mixamo is in centimetres with fingers and end bones: left is told "
    "from the feet",
    "[retarget][structure]") {
  Builder vrm;
  vrm.place = [](Vec p) { return Vec(-p.x(), p.y(), -p.z()); };  // turned to face -Z
  vrm.add("Root", "", Vec::Zero());
  vrm.add("J_Bip_C_Hips", "Root", body("pelvis"));
  vrm.add("J_Bip_C_Spine", "J_Bip_C_Hips", body("spine1"));
  vrm.add("J_Bip_C_Chest", "J_Bip_C_Spine", body("spine2"));
  vrm.add("J_Bip_C_UpperChest", "J_Bip_C_Chest", body("spine3"));
  vrm.add("J_Bip_C_Neck", "J_Bip_C_UpperChest", body("neck"));
  vrm.add("J_Bip_C_Head", "J_Bip_C_Neck", body("head"));
  vrm.add("J_Adj_L_FaceEye", "J_Bip_C_Head", body("head") + Vec(0.03f, 0.05f, 0.08f));
  for (const auto& [s, side] : {std::pair<std::string, int>{"L", 1}, {"R", -1}}) {
    const std::string p = "J_Bip_" + s + "_";
    vrm.add(p + "Shoulder", "J_Bip_C_UpperChest", body("clavicle", side));
    vrm.add(p + "UpperArm", p + "Shoulder", body("shoulder", side));
    vrm.add(p + "LowerArm", p + "UpperArm", body("elbow", side));
    vrm.add(p + "Hand", p + "LowerArm", body("wrist", side));
    vrm.add(p + "Index1", p + "Hand", body("finger", side));
    vrm.add(p + "Thumb1", p + "Hand", body("thumb", side));
    vrm.add(p + "UpperLeg", "J_Bip_C_Hips", body("hip", side));
    vrm.add(p + "LowerLeg", p + "UpperLeg", body("knee", side));
    vrm.add(p + "Foot", p + "LowerLeg", body("ankle", side));
    vrm.add(p + "ToeBase", p + "Foot", body("toe", side));
  }
  CHECK(mapped(vrm.graph) ==
        expected({{"head", "J_Bip_C_Head"}, {"neck", "J_Bip_C_Neck"}, {"torso", "J_Bip_C_Chest"}},
                 {{"shoulder", "J_Bip_{s}_UpperArm"},
                  {"elbow", "J_Bip_{s}_LowerArm"},
                  {"hand", "J_Bip_{s}_Hand"},
                  {"hip", "J_Bip_{s}_UpperLeg"},
                  {"knee", "J_Bip_{s}_LowerLeg"},
                  {"foot", "J_Bip_{s}_Foot"}},
                 "L", "R"));
  {
    const auto [mean, worst] = retarget_angles(vrm.graph);
    CHECK(mean < 5.0f);
    CHECK(worst < 10.0f);
  }

  Builder mixamo;
  mixamo.place = [](Vec p) { return Vec(100 * p); };
  const std::string m = "mixamorig:";
  mixamo.add(m + "Hips", "", body("pelvis"));
  mixamo.add(m + "Spine", m + "Hips", body("spine1"));
  mixamo.add(m + "Spine1", m + "Spine", body("spine2"));
  mixamo.add(m + "Spine2", m + "Spine1", body("spine3"));
  mixamo.add(m + "Neck", m + "Spine2", body("neck"));
  mixamo.add(m + "Head", m + "Neck", body("head"));
  mixamo.add(m + "HeadTop_End", m + "Head", body("head_top"));
  for (const auto& [s, side] : {std::pair<std::string, int>{"Left", 1}, {"Right", -1}}) {
    mixamo.add(m + s + "Shoulder", m + "Spine2", body("clavicle", side));
    mixamo.add(m + s + "Arm", m + s + "Shoulder", body("shoulder", side));
    mixamo.add(m + s + "ForeArm", m + s + "Arm", body("elbow", side));
    mixamo.add(m + s + "Hand", m + s + "ForeArm", body("wrist", side));
    mixamo.add(m + s + "HandIndex1", m + s + "Hand", body("finger", side));
    mixamo.add(m + s + "HandIndex4", m + s + "HandIndex1", body("finger_tip", side));
    mixamo.add(m + s + "HandThumb1", m + s + "Hand", body("thumb", side));
    mixamo.add(m + s + "UpLeg", m + "Hips", body("hip", side));
    mixamo.add(m + s + "Leg", m + s + "UpLeg", body("knee", side));
    mixamo.add(m + s + "Foot", m + s + "Leg", body("ankle", side));
    mixamo.add(m + s + "ToeBase", m + s + "Foot", body("toe", side));
    mixamo.add(m + s + "Toe_End", m + s + "ToeBase", body("toe_end", side));
  }
  CHECK(mapped(mixamo.graph) ==
        expected({{"head", m + "Head"}, {"neck", m + "Neck"}, {"torso", m + "Spine1"}},
                 {{"shoulder", m + "{s}Arm"},
                  {"elbow", m + "{s}ForeArm"},
                  {"hand", m + "{s}Hand"},
                  {"hip", m + "{s}UpLeg"},
                  {"knee", m + "{s}Leg"},
                  {"foot", m + "{s}Foot"}},
                 "Left", "Right"));
  {
    const auto [mean, worst] = retarget_angles(mixamo.graph);
    CHECK(mean < 5.0f);
    CHECK(worst < 10.0f);
  }
}

TEST_CASE("names say nothing, or the bones hang loose from the armature: still found",
          "[retarget][structure]") {
  // Joint names a tool made up: only the shape tells.
  Builder anon;
  int next = 0;
  auto name = [&] { return "bone" + std::to_string(next++); };
  std::map<std::string, std::string> known;  // reactgan joint -> bone
  const std::string pelvis = name();
  anon.add(pelvis, "", body("pelvis"));
  const std::string s1 = name(), s2 = name(), neck = name(), head = name();
  anon.add(s1, pelvis, body("spine2"));
  anon.add(s2, s1, body("spine3"));
  anon.add(neck, s2, body("neck"));
  anon.add(head, neck, body("head"));
  known = {{"head", head}, {"neck", neck}, {"torso", s1}};
  for (const auto& [word, side] : {std::pair<std::string, int>{"left_", 1}, {"right_", -1}}) {
    std::string parent = s2;
    for (const char* joint : {"shoulder", "elbow", "wrist"}) {
      const std::string bone = name();
      anon.add(bone, parent, body(joint, side));
      known[word + (std::string(joint) == "wrist" ? "hand" : joint)] = bone;
      parent = bone;
    }
    parent = pelvis;
    for (const char* joint : {"hip", "knee", "ankle", "toe"}) {
      const std::string bone = name();
      anon.add(bone, parent, body(joint, side));
      if (std::string(joint) != "toe")
        known[word + (std::string(joint) == "ankle" ? "foot" : joint)] = bone;
      parent = bone;
    }
  }
  CHECK(mapped(anon.graph) == text(known));

  // The torso (bone1) to the neck through bone2, which the mapping does not name: the
  // stretch bends evenly (bone2 turns from the torso as much as the torso turns from the
  // pelvis), instead of bone2 keeping its rest pose and the bend all at the torso.
  {
    const Rig rig = rig_of(anon.graph);
    TempDir dir;
    RigAnimation rest;
    write_gltf(dir.file("anon.glb"), {{"c", rig, rest, kColorB}}, true);
    const UserRig user = load_user_rig(dir.file("anon.glb"));
    SynthOptions options;
    const Motion motion = synthesise_interaction(options, "s01s02", 4, 0).b;  // a push
    const IkResult fit = retarget_to_rig(motion, user);
    const int pelvis_joint = user.pelvis, torso = user.sbu_to_rig[sbu::kTorso];
    const int between = user.rig.find("c_" + s2);
    REQUIRE(between >= 0);
    float torso_turn = 0, between_turn = 0;
    for (int f = 0; f < motion.frames; ++f) {
      std::vector<Eigen::Quaternionf> world;
      forward_kinematics(fit.rig, fit.animation, f, nullptr, &world);
      const RestPose rest_pose_now = rest_pose(fit.rig);
      auto delta = [&](int j) { return world[j] * rest_pose_now.rotations[j].conjugate(); };
      torso_turn += delta(pelvis_joint).angularDistance(delta(torso));
      between_turn += delta(torso).angularDistance(delta(between));
    }
    INFO("torso turns " << torso_turn / motion.frames << " rad from the pelvis, bone2 "
                        << between_turn / motion.frames << " from the torso");
    CHECK(between_turn > 0.5f * torso_turn);
    CHECK(between_turn < 2.0f * torso_turn);
  }

  // The same body with every chain hung from the armature, as an engine export of deform
  // bones only writes it: the loose chains are attached where they sit.
  Builder loose;
  loose.add("Armature", "", Vec::Zero());
  for (int i = 0; i < anon.graph.size(); ++i) {
    const int parent = anon.graph.parents[i];
    const bool chain_start =
        parent >= 0 && (anon.graph.names[parent] == pelvis || anon.graph.names[parent] == s2) &&
        anon.graph.names[i] != s1 && anon.graph.names[i] != neck;
    loose.add(anon.graph.names[i],
              parent < 0 || chain_start ? "Armature" : anon.graph.names[parent],
              anon.graph.positions[i]);
  }
  const HumanoidLayout layout = find_humanoid(loose.graph, "deform.glb");
  CHECK(mapped(loose.graph) == text(known));
  {
    const auto [mean, worst] = retarget_angles(loose.graph);
    CHECK(mean < 5.0f);
    CHECK(worst < 10.0f);
  }
  CHECK(loose.graph.names[layout.pelvis] == pelvis);
  const int left_hip = layout.sbu_joints[sbu::kLeftHip];
  CHECK(loose.graph.parents[left_hip] == 0);                            // in the file
  CHECK(loose.graph.names[layout.motion_parents[left_hip]] == pelvis);  // as it moves

  // A skeleton that is no humanoid: the error says what is missing.
  Builder snake;
  snake.add("a", "", Vec::Zero());
  snake.add("b", "a", Vec(0, 0, 1));
  snake.add("c", "b", Vec(0, 0, 2));
  CHECK_THROWS_WITH(find_humanoid(snake.graph, "snake.glb"),
                    Catch::Contains("snake.glb") && Catch::Contains("no joint where two legs"));
}

TEST_CASE("a T-pose with straight limbs of equal halves: the elbow and knee are no twist joints",
          "[retarget][structure]") {
  Builder t;
  t.add("Hips", "", body("pelvis"));
  t.add("Spine", "Hips", body("spine2"));
  t.add("Chest", "Spine", body("spine3"));
  t.add("Neck", "Chest", body("neck"));
  t.add("Head", "Neck", body("head"));
  for (const auto& [s, side] : {std::pair<std::string, int>{"Left", 1}, {"Right", -1}}) {
    const float x = static_cast<float>(side);
    t.add(s + "Shoulder", "Chest", Vec(0.05f * x, 1.45f, 0));
    t.add(s + "Arm", s + "Shoulder", Vec(0.18f * x, 1.45f, 0));
    t.add(s + "ForeArm", s + "Arm", Vec(0.45f * x, 1.45f, 0));
    t.add(s + "Hand", s + "ForeArm", Vec(0.72f * x, 1.45f, 0));
    t.add(s + "HandMiddle1", s + "Hand", Vec(0.8f * x, 1.45f, 0));
    t.add(s + "UpLeg", "Hips", Vec(0.1f * x, 0.95f, 0));
    t.add(s + "Leg", s + "UpLeg", Vec(0.1f * x, 0.515f, 0));
    t.add(s + "Foot", s + "Leg", Vec(0.1f * x, 0.08f, 0));
    t.add(s + "ToeBase", s + "Foot", Vec(0.1f * x, 0.02f, 0.12f));
  }
  CHECK(mapped(t.graph) == expected({{"head", "Head"}, {"neck", "Neck"}, {"torso", "Spine"}},
                                    {{"shoulder", "{s}Arm"},
                                     {"elbow", "{s}ForeArm"},
                                     {"hand", "{s}Hand"},
                                     {"hip", "{s}UpLeg"},
                                     {"knee", "{s}Leg"},
                                     {"foot", "{s}Foot"}},
                                    "Left", "Right"));
}
