#pragma once
// B's own frame, for a decoder that works in it (ModelConfig::decoder_frame "b"). The
// encoder sees A in A's normalised frame (A faces +Z at its first pelvis), where B stands
// at many headings: B's heading against A's has an sd of 45 degrees over SBU's clips, so
// the same flinch arrives rotated. A decoder in B's frame (B's first pelvis on the vertical
// axis, B facing +Z) learns one flinch for every heading; its input then also carries
// where A stands and faces as B sees it (placement), which B's frame has taken out of the
// pose. Shared by the LibTorch generator, the Eigen runtime and the streaming reactor.
#include <array>

namespace reactgan::runtime {

struct DecoderFrame {
  static constexpr int kPlacementDims = 4;

  // B's frame from its start pose (joints x 3, A's normalised frame, SBU's joint order):
  // the hips' centre and the facing of the hip and shoulder lines. A body with no
  // left-right extent (the paper's zero start) gives the unrotated frame at the origin.
  // path_in_a ("b-pose"): only B's pose about its torso is in B's frame; the torso's way
  // over the floor since the start stays in A's axes (see from_frame).
  static DecoderFrame of_start(const float* start, int joints, bool path_in_a = false);

  // In place, for joints x 3 values: A's normalised frame -> B's, and back. With path_in_a,
  // from_frame turns the pose about the torso by the frame's yaw but adds the torso's
  // horizontal displacement from its start unturned: a push moves B along A's line
  // whichever way B faces, while B's flinch about its torso is B's own.
  void to_frame(float* pose, int joints) const;
  void from_frame(float* pose, int joints) const;
  // What the decoder's input adds: A's first pelvis (x, z) and A's facing (x, z), in B's
  // frame.
  std::array<float, kPlacementDims> placement() const;

  // B's frame -> A's: p_a = R(yaw) p_b + (x, 0, z), R about +Y with R (0, 0, 1) =
  // (sin, 0, cos).
  float sin_yaw = 0.0f, cos_yaw = 1.0f;
  float x = 0.0f, z = 0.0f;
  bool path_in_a = false;
  float torso_x = 0.0f, torso_z = 0.0f;  // the start's torso in B's frame
};

}  // namespace reactgan::runtime
