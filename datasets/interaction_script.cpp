#include "datasets/internal/interaction_script.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace reactgan {

namespace {

constexpr float kTwoPi = 6.2831853f;

float smoothstep(float edge0, float edge1, float t) {
  const float x = std::clamp((t - edge0) / std::max(edge1 - edge0, 1e-4f), 0.0f, 1.0f);
  return x * x * (3.0f - 2.0f * x);
}
// Rises over [a, b], holds, falls over [c, d].
float pulse(float t, float a, float b, float c, float d) {
  return smoothstep(a, b, t) * (1.0f - smoothstep(c, d, t));
}

// What all classes share: the timing of the action and the reaction.
struct Timing {
  float speed;     // > 1: faster than average
  float reach;     // amplitude of the action
  float onset;     // A starts its action
  float impact;    // the action lands / the contact begins
  float reaction;  // B responds (impact plus a human reaction delay)
  float end;       // sequence length, seconds
};

Timing draw_timing(int frames, float fps, Random& rng) {
  Timing timing;
  timing.end = frames / fps;
  timing.speed = rng.uniform(0.8f, 1.25f);
  timing.reach = rng.uniform(0.85f, 1.1f);
  timing.onset = rng.uniform(0.12f, 0.3f) * timing.end;
  timing.impact = timing.onset + std::min(0.45f / timing.speed, 0.35f * timing.end);
  timing.reaction = timing.impact + rng.uniform(0.05f, 0.2f);
  return timing;
}

// Idle sway and breathing, so that nobody stands perfectly still.
struct Idle {
  float phase, rate, amplitude;
  void apply(BodyPose& pose, float t) const {
    const float s = std::sin(kTwoPi * rate * t + phase);
    pose.lean += amplitude * s;
    pose.side_lean += 0.5f * amplitude * std::cos(kTwoPi * rate * 0.7f * t + phase);
    pose.left_arm.raise += 0.6f * amplitude * s;
    pose.right_arm.raise -= 0.6f * amplitude * s;
  }
};

Idle draw_idle(Random& rng) {
  return {rng.uniform(0.0f, kTwoPi), rng.uniform(0.2f, 0.5f), rng.uniform(0.01f, 0.04f)};
}

BodyPose relaxed_pose(Random& rng) {
  BodyPose pose;
  pose.left_arm = {rng.uniform(0.0f, 0.15f), rng.uniform(0.08f, 0.2f), rng.uniform(0.1f, 0.4f),
                   0.0f};
  pose.right_arm = {rng.uniform(0.0f, 0.15f), rng.uniform(0.08f, 0.2f), rng.uniform(0.1f, 0.4f),
                    0.0f};
  pose.left_leg.abduct = rng.uniform(0.0f, 0.08f);
  pose.right_leg.abduct = rng.uniform(0.0f, 0.08f);
  return pose;
}

void guard(ArmAngles& arm, float amount) {
  arm.raise += amount * (0.6f - arm.raise);
  arm.elbow += amount * (2.0f - arm.elbow);
  arm.abduct += amount * (0.25f - arm.abduct);
}

// A backward step: the legs swing while the root moves back.
void step_back(BodyPose& pose, float distance, float progress) {
  pose.forward -= distance * progress;
  const float swing = std::sin(3.14159265f * progress);
  pose.left_leg.hip_flex -= 0.35f * swing;
  pose.left_leg.knee_flex += 0.4f * swing;
}

void step_forward(BodyPose& pose, float distance, float progress) {
  pose.forward += distance * progress;
  const float swing = std::sin(3.14159265f * progress);
  pose.right_leg.hip_flex += 0.35f * swing;
  pose.right_leg.knee_flex += 0.5f * swing;
}

struct Actors {
  BodyPose a, b;
};

// Each class fills in the two poses for time t; base poses come in relaxed.
using Choreography = void (*)(Actors&, float t, const Timing&, const float* extra);

void kick(Actors& p, float t, const Timing& k, const float* x) {
  const float windup = k.impact - k.onset;
  const float chamber =
      pulse(t, k.onset, k.onset + 0.6f * windup, k.impact + 0.1f, k.impact + 0.5f / k.speed);
  const float extend =
      pulse(t, k.onset + 0.6f * windup, k.impact, k.impact + 0.05f, k.impact + 0.3f / k.speed);
  step_forward(p.a, x[0], smoothstep(k.onset - 0.3f, k.onset + 0.1f, t));
  p.a.right_leg.hip_flex += k.reach * (0.9f * chamber + 0.5f * extend);
  p.a.right_leg.knee_flex += 1.5f * chamber * (1.0f - extend);
  p.a.lean -= 0.25f * chamber;
  p.a.left_arm.abduct += 0.35f * chamber;
  p.a.right_arm.abduct += 0.35f * chamber;
  // B folds around the kick and steps back from it.
  const float h = k.reaction;
  const float hunch = pulse(t, h, h + 0.15f, h + 0.4f, h + 0.9f);
  p.b.lean += 0.4f * hunch;
  p.b.drop += 0.06f * hunch;
  p.b.head_pitch += 0.2f * hunch;
  step_back(p.b, x[1], smoothstep(h, h + 0.5f, t));
  guard(p.b.left_arm, 0.8f * hunch);
  guard(p.b.right_arm, 0.8f * hunch);
  p.b.left_arm.raise += 0.3f * hunch;
  p.b.right_arm.raise += 0.3f * hunch;
}

void push(Actors& p, float t, const Timing& k, const float* x) {
  const float arms = pulse(t, k.onset, k.impact - 0.05f, k.impact + 0.3f, k.impact + 0.8f);
  const float extension = smoothstep(k.impact - 0.25f, k.impact, t);
  step_forward(p.a, x[0], smoothstep(k.onset, k.impact, t));
  for (ArmAngles* arm : {&p.a.left_arm, &p.a.right_arm}) {
    arm->raise += arms * (1.35f * k.reach - arm->raise);
    arm->elbow += arms * (1.3f - 1.15f * extension - arm->elbow);
    arm->abduct += arms * (0.12f - arm->abduct);
  }
  p.a.lean += 0.2f * arms;
  // B is shoved back: a stagger with the trunk thrown back and the arms flung out.
  const float h = k.reaction;
  const float thrown = pulse(t, h, h + 0.15f, h + 0.35f, h + 0.9f);
  p.b.lean -= 0.3f * thrown;
  step_back(p.b, x[1], smoothstep(h, h + 0.6f, t));
  p.b.left_arm.raise += 0.6f * thrown;
  p.b.right_arm.raise += 0.6f * thrown;
  p.b.left_arm.abduct += 0.45f * thrown;
  p.b.right_arm.abduct += 0.45f * thrown;
}

void punch(Actors& p, float t, const Timing& k, const float* x) {
  const float ready = smoothstep(k.onset - 0.4f, k.onset, t);
  guard(p.a.left_arm, ready);
  guard(p.a.right_arm, ready);
  const float strike =
      pulse(t, k.impact - 0.15f / k.speed, k.impact, k.impact + 0.1f, k.impact + 0.45f / k.speed);
  p.a.right_arm.raise += strike * (1.45f * k.reach - p.a.right_arm.raise);
  p.a.right_arm.elbow += strike * (0.1f - p.a.right_arm.elbow);
  p.a.right_arm.abduct += strike * (0.05f - p.a.right_arm.abduct);
  p.a.lean += 0.15f * strike;
  step_forward(p.a, x[0], smoothstep(k.onset, k.impact, t));
  // B's head and trunk snap back, B steps away and covers up.
  const float h = k.reaction;
  const float snap = pulse(t, h, h + 0.12f, h + 0.3f, h + 0.8f);
  p.b.lean -= 0.35f * snap;
  p.b.head_pitch -= 0.3f * snap;
  step_back(p.b, x[1], smoothstep(h, h + 0.5f, t));
  const float cover = pulse(t, h - 0.1f, h + 0.15f, h + 0.6f, h + 1.2f);
  guard(p.b.left_arm, cover);
  guard(p.b.right_arm, cover);
}

void hug(Actors& p, float t, const Timing& k, const float* x) {
  // x[0], x[1]: how far each walks in; the contact closes the gap.
  step_forward(p.a, x[0], smoothstep(k.onset - 0.3f, k.impact, t));
  step_forward(p.b, x[1], smoothstep(k.reaction - 0.3f, k.reaction + 0.2f, t));
  const float wrap_a = smoothstep(k.onset, k.impact, t);
  const float wrap_b = smoothstep(k.reaction - 0.2f, k.reaction + 0.35f, t);
  for (ArmAngles* arm : {&p.a.left_arm, &p.a.right_arm})
    *arm = {arm->raise + wrap_a * (1.3f * k.reach - arm->raise), arm->abduct + wrap_a * 0.5f,
            arm->elbow + wrap_a * (1.0f - arm->elbow), 1.2f * wrap_a};
  // B's arms go a little lower, under A's.
  for (ArmAngles* arm : {&p.b.left_arm, &p.b.right_arm})
    *arm = {arm->raise + wrap_b * (1.05f - arm->raise), arm->abduct + wrap_b * 0.45f,
            arm->elbow + wrap_b * (1.1f - arm->elbow), 1.2f * wrap_b};
  p.a.lean += 0.12f * wrap_a;
  p.b.lean += 0.1f * wrap_b;
}

void shake_hands(Actors& p, float t, const Timing& k, const float* x) {
  step_forward(p.a, x[0], smoothstep(k.onset - 0.3f, k.impact - 0.1f, t));
  step_forward(p.b, x[1], smoothstep(k.reaction - 0.5f, k.reaction, t));
  const float offer_a = pulse(t, k.onset, k.impact, k.impact + 0.9f, k.impact + 1.4f);
  const float offer_b = pulse(t, k.reaction - 0.35f, k.reaction, k.impact + 0.9f, k.impact + 1.4f);
  // Coupled hands shake in phase.
  const float shake = 0.12f * std::sin(kTwoPi * 2.5f * (t - k.impact)) *
                      pulse(t, k.impact, k.impact + 0.1f, k.impact + 0.8f, k.impact + 1.0f);
  p.a.right_arm.raise += offer_a * (0.9f * k.reach - p.a.right_arm.raise) + shake;
  p.a.right_arm.elbow += offer_a * (0.6f - p.a.right_arm.elbow);
  // Right hands face each other across the midline: both reach inward.
  p.a.right_arm.abduct += offer_a * (-0.35f - p.a.right_arm.abduct);
  p.b.right_arm.abduct += offer_b * (-0.35f - p.b.right_arm.abduct);
  p.b.right_arm.raise += offer_b * (0.9f - p.b.right_arm.raise) + shake;
  p.b.right_arm.elbow += offer_b * (0.6f - p.b.right_arm.elbow);
  p.a.lean += 0.06f * offer_a;
  p.b.lean += 0.06f * offer_b;
}

void exchange_object(Actors& p, float t, const Timing& k, const float* x) {
  step_forward(p.a, x[0], smoothstep(k.onset - 0.3f, k.impact - 0.1f, t));
  const float hand_over = k.reaction + 0.3f;  // both hands hold the object until then
  const float give = pulse(t, k.onset, k.impact, hand_over, hand_over + 0.5f / k.speed);
  p.a.right_arm.raise += give * (1.1f * k.reach - p.a.right_arm.raise);
  p.a.right_arm.elbow += give * (0.35f - p.a.right_arm.elbow);
  p.a.right_arm.abduct += give * (-0.45f - p.a.right_arm.abduct);
  // B reaches for it, takes it and keeps it close.
  const float reach = pulse(t, k.reaction - 0.3f, k.reaction + 0.05f, hand_over, hand_over + 0.4f);
  const float keep = smoothstep(hand_over, hand_over + 0.4f, t);
  ArmAngles& arm = p.b.right_arm;
  arm.raise += reach * (1.05f - arm.raise) + keep * (0.5f - arm.raise);
  arm.elbow += reach * (0.4f - arm.elbow) + keep * (1.3f - arm.elbow);
  arm.abduct += reach * (-0.45f - arm.abduct);
  p.b.lean += 0.08f * reach;
  step_forward(p.b, x[1], smoothstep(k.reaction - 0.4f, k.reaction, t));
}

// The class's choreography, with the standing distance and the class-specific step lengths
// it draws (in this order: the same seed gives the same files).
Choreography choose_choreography(int label, Random& rng, ScriptedInteraction& script,
                                 float extra[2]) {
  Choreography choreography = nullptr;
  switch (label) {
    case 3:
      choreography = kick;
      script.standing_distance = rng.uniform(1.0f, 1.35f);
      extra[0] = rng.uniform(0.0f, 0.15f);
      extra[1] = rng.uniform(0.15f, 0.35f);
      break;
    case 4:
      choreography = push;
      script.standing_distance = rng.uniform(0.9f, 1.2f);
      extra[0] = rng.uniform(0.15f, 0.3f);
      extra[1] = rng.uniform(0.3f, 0.55f);
      break;
    case 8:
      choreography = punch;
      script.standing_distance = rng.uniform(0.85f, 1.1f);
      extra[0] = rng.uniform(0.05f, 0.15f);
      extra[1] = rng.uniform(0.1f, 0.25f);
      break;
    case 6: {
      choreography = hug;
      script.standing_distance = rng.uniform(1.0f, 1.4f);
      const float gap = script.standing_distance - rng.uniform(0.3f, 0.4f);
      const float share = rng.uniform(0.55f, 0.8f);
      extra[0] = gap * share;
      extra[1] = gap * (1.0f - share);
      break;
    }
    case 5: {
      choreography = shake_hands;
      script.standing_distance = rng.uniform(1.1f, 1.5f);
      const float gap = std::max(0.0f, script.standing_distance - rng.uniform(0.72f, 0.82f));
      extra[0] = 0.6f * gap;
      extra[1] = 0.4f * gap;
      break;
    }
    case 7: {
      choreography = exchange_object;
      script.standing_distance = rng.uniform(1.05f, 1.35f);
      const float gap = std::max(0.0f, script.standing_distance - rng.uniform(0.75f, 0.85f));
      extra[0] = 0.6f * gap;
      extra[1] = 0.4f * gap;
      break;
    }
    default:
      throw std::invalid_argument("the synthetic generator has no choreography for class " +
                                  std::to_string(label) + " (it makes 3, 4, 5, 6, 7, 8)");
  }
  return choreography;
}

}  // namespace

ScriptedInteraction script_interaction(int label, int frames, float fps, Random& rng) {
  ScriptedInteraction script;
  float extra[2] = {0.0f, 0.0f};  // class-specific step lengths
  const Choreography choreography = choose_choreography(label, rng, script, extra);
  const Timing timing = draw_timing(frames, fps, rng);
  script.impact_time = timing.impact;
  const BodyPose relaxed_a = relaxed_pose(rng), relaxed_b = relaxed_pose(rng);
  const Idle idle_a = draw_idle(rng), idle_b = draw_idle(rng);
  for (int f = 0; f < frames; ++f) {
    const float t = f / fps;
    Actors actors{relaxed_a, relaxed_b};
    idle_a.apply(actors.a, t);
    idle_b.apply(actors.b, t);
    choreography(actors, t, timing, extra);
    script.a.push_back(actors.a);
    script.b.push_back(actors.b);
  }
  return script;
}

}  // namespace reactgan
