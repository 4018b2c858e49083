// reactgan rig: how a user's rig maps onto reactgan's 15 joints, its chains, height and
// units, and a JSON map to edit and pass back with --map.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/skeleton.h"
#include "retarget/rig_import.h"
#include "src/cli/commands.h"

namespace reactgan::cli {

namespace {

struct RigOptions {
  std::string rig_path, map_path, write_map_path;
  bool json = false;
};

// The rest-pose length of a chain of rig joints.
float chain_length(const UserRig& user, const std::vector<int>& joints) {
  const RestPose rest = rest_pose(user.rig);
  float length = 0;
  for (size_t k = 1; k < joints.size(); ++k)
    length += (rest.positions[joints[k]] - rest.positions[joints[k - 1]]).norm();
  return length;
}

struct Chain {
  const char* name;
  std::vector<int> joints;
};
std::vector<Chain> chains_of(const UserRig& user) {
  auto at = [&](int sbu_joint) { return user.sbu_to_rig[sbu_joint]; };
  using namespace sbu;
  std::vector<Chain> chains = {{"left arm", {at(kLeftShoulder), at(kLeftElbow), at(kLeftHand)}},
                               {"right arm", {at(kRightShoulder), at(kRightElbow), at(kRightHand)}},
                               {"left leg", {at(kLeftHip), at(kLeftKnee), at(kLeftFoot)}},
                               {"right leg", {at(kRightHip), at(kRightKnee), at(kRightFoot)}}};
  if (!user.spine.empty()) chains.push_back({"spine", user.spine});
  if (!user.neck.empty()) chains.push_back({"neck", user.neck});
  return chains;
}

nlohmann::json joint_map(const UserRig& user) {
  nlohmann::json map = nlohmann::json::object();
  const Skeleton& skeleton = sbu_skeleton();
  for (int j = 0; j < skeleton.joint_count(); ++j)
    map[skeleton.joint_names[j]] = user.rig.joint_names[user.sbu_to_rig[j]];
  return map;
}

nlohmann::json report(const UserRig& user) {
  nlohmann::json out;
  out["rig"] = user.source;
  out["joints"] = user.rig.joint_count();
  out["mapped_by"] = user.mapped_by;
  out["unit_scale"] = user.unit_scale;
  out["height_m"] = user.height_m;
  out["pelvis"] = user.rig.joint_names[user.pelvis];
  out["loose_bones"] = user.loose_bones;
  out["map"] = joint_map(user);
  out["ik_targets"] = nlohmann::json::object();
  for (const UserRig::IkTarget& target : user.ik_targets)
    out["ik_targets"][user.rig.joint_names[target.joint]] =
        sbu_skeleton().joint_names[target.moves_with_sbu_joint];
  const Skeleton& skeleton = sbu_skeleton();
  for (int j = 0; j < skeleton.joint_count(); ++j)
    out["sources"][skeleton.joint_names[j]] = user.joint_sources[j];
  for (const Chain& chain : chains_of(user)) {
    nlohmann::json names = nlohmann::json::array();
    for (int j : chain.joints) names.push_back(user.rig.joint_names[j]);
    out["chains"][chain.name] = {{"joints", names}, {"length_m", chain_length(user, chain.joints)}};
  }
  return out;
}

void print_report(const UserRig& user) {
  std::printf("rig: %s (%d joints, %s, %.2f m tall)\n", user.source.c_str(), user.rig.joint_count(),
              user.unit_scale == 1.0f ? "metres" : "centimetres, scaled by 0.01", user.height_m);
  std::printf("mapped by: %s; pelvis: %s\n", user.mapped_by.c_str(),
              user.rig.joint_names[user.pelvis].c_str());
  if (user.loose_bones > 0)
    std::printf("%d loose bones (a deform-only export) move with the body part they sit on\n",
                user.loose_bones);
  const Skeleton& skeleton = sbu_skeleton();
  for (const UserRig::IkTarget& target : user.ik_targets)
    std::printf("%s (an IK bone outside the body) moves with %s\n",
                user.rig.joint_names[target.joint].c_str(),
                skeleton.joint_names[target.moves_with_sbu_joint].c_str());
  std::printf("\n%-16s %-10s %s\n", "reactgan joint", "from", "rig joint");
  for (int j = 0; j < skeleton.joint_count(); ++j)
    std::printf("%-16s %-10s %s\n", skeleton.joint_names[j].c_str(), user.joint_sources[j].c_str(),
                user.rig.joint_names[user.sbu_to_rig[j]].c_str());
  std::printf("\n%-10s %8s  %s\n", "chain", "length", "joints");
  for (const Chain& chain : chains_of(user)) {
    std::string names;
    for (int j : chain.joints) names += (names.empty() ? "" : " > ") + user.rig.joint_names[j];
    std::printf("%-10s %6.2f m  %s\n", chain.name, chain_length(user, chain.joints), names.c_str());
  }
}

}  // namespace

void add_rig_command(CLI::App& app) {
  auto options = std::make_shared<RigOptions>();
  CLI::App* command = app.add_subcommand(
      "rig",
      "Show how a rig (.glb, .gltf, .vrm, .fbx, .bvh, .dae) maps onto reactgan's joints: what "
      "plays what and what decided it (declared by the file, its structure, names or your "
      "map), its chains, height and units; --write-map writes the map for --map to edit");
  command->add_option("rig", options->rig_path, "the rig file")->required();
  command->add_option("--map", options->map_path,
                      "a JSON map {\"head\": \"spine.006\", ...} that overrides joints");
  command->add_option("--write-map", options->write_map_path,
                      "write the mapping as a JSON map here, to edit and pass to --map");
  command->add_flag("--json", options->json, "print the report as JSON");
  command->callback([options] {
    const JointMapOverride map =
        options->map_path.empty() ? JointMapOverride{} : read_joint_map(options->map_path);
    const UserRig user = load_user_rig(options->rig_path, map);
    if (options->json)
      std::printf("%s\n", report(user).dump(2).c_str());
    else
      print_report(user);
    if (!options->write_map_path.empty()) {
      write_file_atomically(options->write_map_path, joint_map(user).dump(2) + "\n");
      std::fprintf(stderr, "map: %s (edit it, then pass --map %s)\n",
                   options->write_map_path.c_str(), options->write_map_path.c_str());
    }
  });
}

}  // namespace reactgan::cli
