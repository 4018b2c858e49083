#include "src/cli/export_options.h"

#include <CLI/CLI.hpp>

namespace reactgan::cli {

void add_export_options(CLI::App& command, pipeline::ExportOptions& exporting) {
  command.add_option("--rig", exporting.rig_path,
                     "retarget onto this rig (.glb/.gltf, .vrm, .fbx, .bvh, .dae: joints mapped by "
                     "Mixamo, Rigify, CMU, Unreal-style names) instead of reactgan's humanoid");
  command.add_option("--map", exporting.map_path,
                     "JSON joint map overriding the automatic one: {\"left_shoulder\": "
                     "\"upperarm_L\", ...} (reactgan's joint names as keys)");
  IkOptions& options = exporting.ik;
  command.add_option_function<std::string>(
      "--smooth",
      [&options](const std::string& name) { options.smoothing.method = parse_smoothing(name); },
      "temporal smoothing of the joint positions before IK: none (exact), savgol "
      "(Savitzky-Golay, offline) or one-euro (causal) [default: none]");
  command
      .add_option("--smooth-window", options.smoothing.window,
                  "Savitzky-Golay window in frames (odd)")
      ->capture_default_str();
  command.add_flag("--foot-contacts", options.foot_contacts,
                   "pin feet while they are planted (from foot speed and height) and re-solve "
                   "the legs, so feet do not slide");
  command.add_flag("--contacts", exporting.contacts,
                   "contacts between the characters: where B's hand approaches A's (within "
                   "--contact-approach), B's arm is re-solved, bowing if it must, so the hands "
                   "meet at their closest; B's feet never sink below the floor");
  command
      .add_option("--contact-reach", exporting.contact_reach_m,
                  "hands closer than this (metres) meet fully with --contacts (Kinect's hand "
                  "joints are wrists: SBU's handshakes bring them to 17 cm)")
      ->check(CLI::Range(0.0f, 2.0f))
      ->capture_default_str();
  command
      .add_option("--contact-approach", exporting.contact_approach_m,
                  "hands that come closer than this (metres) reach for each other with "
                  "--contacts, meeting at their closest")
      ->check(CLI::Range(0.0f, 2.0f))
      ->capture_default_str();
  command.add_flag("--refine", options.refine,
                   "refine the IK with Ceres: robust to capture glitches, smoother, elbows and "
                   "knees never bend backwards (slower)");
  command
      .add_option("--max-turn", options.max_turn_degrees,
                  "most a joint may turn between two frames, in degrees (0: no limit); caps "
                  "capture glitches")
      ->check(CLI::Range(0.0f, 180.0f))
      ->capture_default_str();
}

}  // namespace reactgan::cli
