#include "retarget/skeleton_structure.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <optional>

#include "core/error.h"
#include "core/skeleton.h"

namespace reactgan {

namespace {

using Vec = Eigen::Vector3f;
constexpr int kMaxSearchedJoints = 20'000;

// The hierarchy a search walks: children lists and the rest heights along `up`.
struct Tree {
  const SkeletonGraph& skeleton;
  std::vector<int> parents;
  std::vector<std::vector<int>> children;
  Vec up;
  std::vector<float> height;           // along up
  std::vector<float> lowest, highest;  // over each node's subtree
  std::vector<int> depth;              // from the roots

  Tree(const SkeletonGraph& graph, std::vector<int> parent_of, const Vec& up_axis)
      : skeleton(graph), parents(std::move(parent_of)), children(graph.size()), up(up_axis) {
    const int n = graph.size();
    for (int i = 0; i < n; ++i)
      if (parents[i] >= 0) children[parents[i]].push_back(i);
    for (const Vec& p : graph.positions) height.push_back(up.dot(p));
    lowest = height;
    highest = height;
    depth.assign(n, 0);
    for (int i : breadth_first(roots()))
      if (parents[i] >= 0) depth[i] = depth[parents[i]] + 1;
    for (int i : post_order()) {
      for (int c : children[i]) {
        lowest[i] = std::min(lowest[i], lowest[c]);
        highest[i] = std::max(highest[i], highest[c]);
      }
    }
  }
  const Vec& at(int node) const { return skeleton.positions[node]; }
  std::vector<int> roots() const {
    std::vector<int> out;
    for (int i = 0; i < skeleton.size(); ++i)
      if (parents[i] < 0) out.push_back(i);
    return out;
  }
  // Breadth first from the roots: shallow nodes first.
  std::vector<int> breadth_first(std::vector<int> start) const {
    for (size_t k = 0; k < start.size(); ++k)
      for (int c : children[start[k]]) start.push_back(c);
    return start;
  }
  std::vector<int> post_order() const {
    std::vector<int> order = breadth_first(roots());
    std::reverse(order.begin(), order.end());
    return order;
  }
  std::vector<int> subtree(int node) const { return breadth_first({node}); }
  // The path from just below `top` down to `node` (both ends included unless `top`).
  std::vector<int> path_below(int top, int node) const {
    std::vector<int> path;
    for (; node >= 0 && node != top; node = parents[node]) path.push_back(node);
    std::reverse(path.begin(), path.end());
    return path;
  }
  Vec horizontal(const Vec& v) const { return v - up.dot(v) * up; }
};

std::string lower(const std::string& name) {
  std::string out;
  for (char c : name) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// +1 when a name says left, -1 right, 0 neither: "LeftUpLeg", "thigh.L", "thigh_l",
// "CC_Base_L_Thigh", "J_Bip_L_UpperLeg", "l_thigh".
int side_in_name(const std::string& name) {
  const std::string n = lower(name);
  if (n.find("left") != std::string::npos) return 1;
  if (n.find("right") != std::string::npos) return -1;
  for (const auto& [mark, side] : {std::pair<const char*, int>{"l", 1}, {"r", -1}}) {
    for (const char* before : {".", "_", " ", "-"})
      for (const char* after : {".", "_", " ", "-", ""}) {
        const std::string token = std::string(before) + mark + after;
        const size_t at = n.find(token);
        if (at == std::string::npos) continue;
        // "_l" must end the name or be followed by a separator: "_leg" is no side.
        if (*after == 0 && at + token.size() != n.size()) continue;
        return side;
      }
    if (n.rfind(std::string(mark) + "_", 0) == 0 || n.rfind(std::string(mark) + ".", 0) == 0)
      return side;
  }
  return 0;
}

// A twist joint sits halfway along one straight bone (Rigify's DEF-upper_arm.L.001): the
// limb bends at the joints around it, never at it. A straight arm in a T-pose looks the
// same at its elbow, so the name breaks the tie: a twist joint says so, or is named after
// the bone it splits.
bool is_twist_joint(const Tree& tree, int before, int joint, int after) {
  const Vec in = tree.at(joint) - tree.at(before), out = tree.at(after) - tree.at(joint);
  if (in.norm() < 1e-9f || out.norm() < 1e-9f) return false;
  const float ratio = in.norm() / out.norm();
  const bool halfway =
      in.normalized().dot(out.normalized()) > std::cos(5.0f * 3.14159265f / 180.0f) &&
      ratio > 0.95f && ratio < 1.05f;
  const std::string name = lower(tree.skeleton.names[joint]);
  const std::string split = lower(tree.skeleton.names[before]);
  return halfway && (name.find("twist") != std::string::npos ||
                     (name.size() > split.size() && name.compare(0, split.size(), split) == 0));
}

// The two joints before `end` on `path` that are not twist joints: (upper, middle), as
// (hip, knee) or (shoulder, elbow). `before_path` is the joint above path.front().
std::optional<std::pair<int, int>> limb_joints(const Tree& tree, int before_path,
                                               const std::vector<int>& path) {
  if (path.size() < 3) return std::nullopt;
  std::vector<int> kept;
  const int n = static_cast<int>(path.size());
  for (int i = 0; i + 1 < n; ++i) {
    const int before = i == 0 ? before_path : path[i - 1];
    if (before < 0 || !is_twist_joint(tree, before, path[i], path[i + 1])) kept.push_back(path[i]);
  }
  // Too few left for a limb: none of them was a twist joint after all.
  if (kept.size() < 2) kept.assign(path.begin(), path.end() - 1);
  if (kept.size() < 2) return std::nullopt;
  return std::make_pair(kept[kept.size() - 2], kept.back());
}

struct Leg {
  int hip, knee, ankle;
};

// The first joints within 12% of the height above the floor; of those, the highest (the
// ankle, not the heel or toe beside it).
int find_ankle(const Tree& tree, int branch, float floor, float body_height) {
  int best = -1, best_depth = 0;
  const std::vector<int> nodes = tree.subtree(branch);
  for (int node : nodes) {
    if (tree.height[node] - floor >= 0.12f * body_height) continue;
    const int depth = tree.depth[node] - tree.depth[branch];
    if (best < 0 || depth < best_depth ||
        (depth == best_depth && tree.height[node] > tree.height[best]))
      best = node, best_depth = depth;
  }
  return best;
}

// The wrist: the far end of the last long bone on the way out to the furthest fingertip
// (upper arm and forearm are long, hand and finger bones short; a bone split by a twist
// joint counts whole).
int find_wrist(const Tree& tree, int arm_root, float body_height) {
  int tip = arm_root;
  for (int node : tree.subtree(arm_root))
    if ((tree.at(node) - tree.at(arm_root)).norm() > (tree.at(tip) - tree.at(arm_root)).norm())
      tip = node;
  std::vector<int> path = tree.path_below(tree.parents[arm_root], tip);
  int wrist = -1, bone_start = path[0];
  for (size_t i = 1; i < path.size(); ++i) {
    if (i < 2 || !is_twist_joint(tree, path[i - 2], path[i - 1], path[i])) bone_start = path[i - 1];
    if ((tree.at(path[i]) - tree.at(bone_start)).norm() >= 0.09f * body_height) wrist = path[i];
  }
  return wrist;
}

bool names_the_head(const std::string& name) {
  const std::string n = lower(name);
  for (size_t at = n.find("head"); at != std::string::npos; at = n.find("head", at + 1)) {
    const bool starts = at == 0 || !std::isalpha(static_cast<unsigned char>(n[at - 1]));
    const bool ends = at + 4 == n.size() || !std::isalpha(static_cast<unsigned char>(n[at + 4]));
    // "Head", "mixamorig:Head", "CC_Base_Head", "head_01"; not "forehead" or "HeadTop_End".
    if (starts && ends && n.find("end") == std::string::npos) return true;
  }
  return false;
}

int find_head(const Tree& tree, int neck, const std::vector<int>& above_neck) {
  const std::vector<int> head_and_face = tree.subtree(neck);
  for (int node : head_and_face)
    if (names_the_head(tree.skeleton.names[node])) return node;
  int rigify = -1;
  for (int node : head_and_face) {
    const std::string n = lower(tree.skeleton.names[node]);
    if (n.find("spine.") != std::string::npos && n.find("end") == std::string::npos) rigify = node;
  }
  if (rigify >= 0) return rigify;
  int head = above_neck.front();
  for (int node : above_neck)
    if (!tree.children[node].empty()) head = node;
  return head;
}

// The chain from `start` always to the child whose subtree reaches highest.
std::vector<int> upward_chain(const Tree& tree, int start) {
  std::vector<int> chain = {start};
  while (!tree.children[chain.back()].empty()) {
    const std::vector<int>& next = tree.children[chain.back()];
    chain.push_back(*std::max_element(
        next.begin(), next.end(), [&](int a, int b) { return tree.highest[a] < tree.highest[b]; }));
  }
  return chain;
}

struct Search {
  const Tree& tree;
  const std::string& source;
  float body_height = 0, floor = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source + ": cannot find the humanoid in the rig's hierarchy: " + what);
  }

  // The shallowest joint with a branch reaching up (the spine) and two reaching down to
  // the floor (the legs), from it or from one child between (Character Creator hangs the
  // thighs from CC_Base_Pelvis below CC_Base_Hip). Returns the joint, the joint the legs
  // branch from and the two leg branches.
  struct Pelvis {
    int joint, legs_from;
    std::vector<int> legs;
  };
  Pelvis find_pelvis() const {
    const float extent = *std::max_element(tree.height.begin(), tree.height.end()) -
                         *std::min_element(tree.height.begin(), tree.height.end());
    auto down_branches = [&](int node) {
      std::vector<int> down;
      for (int c : tree.children[node])
        if (tree.height[node] - tree.lowest[c] >= 0.3f * extent) down.push_back(c);
      std::sort(down.begin(), down.end(),
                [&](int a, int b) { return tree.lowest[a] < tree.lowest[b]; });
      return down;
    };
    for (int node : tree.breadth_first(tree.roots())) {
      bool up = false;
      for (int c : tree.children[node])
        up |= tree.highest[c] - tree.height[node] >= 0.2f * extent &&
              tree.height[node] - tree.lowest[c] < 0.3f * extent;
      if (!up) continue;
      std::vector<int> down = down_branches(node);
      int legs_from = node;
      if (down.size() == 1) {
        legs_from = down[0];
        down = down_branches(legs_from);
      }
      if (down.size() < 2) continue;
      down.resize(2);
      return {node, legs_from, down};
    }
    fail("no joint where two legs and a spine branch");
  }

  Leg find_leg(int pelvis, int branch) const {
    const int ankle = find_ankle(tree, branch, floor, body_height);
    const auto joints = limb_joints(tree, pelvis, tree.path_below(pelvis, ankle));
    if (ankle < 0 || !joints) fail("a leg without hip, knee and foot joints");
    return {joints->first, joints->second, ankle};
  }

  // The way the rest pose faces: from the ankles to the toes.
  std::optional<Vec> forward_from_feet(const Leg& a, const Leg& b) const {
    Vec forward = Vec::Zero();
    for (const Leg& leg : {a, b})
      for (int node : tree.subtree(leg.ankle))
        forward += tree.horizontal(tree.at(node) - tree.at(leg.ankle));
    if (forward.norm() < 0.02f * body_height) return std::nullopt;
    return forward.normalized();
  }
};

// The pelvis's child that reaches highest and is no leg: where the spine starts.
int find_up_branch(const Tree& tree, int pelvis, int legs_from, const int leg_branches[2]) {
  int up_branch = -1;
  for (int c : tree.children[pelvis])
    if (c != leg_branches[0] && c != leg_branches[1] && c != legs_from &&
        (up_branch < 0 || tree.highest[c] > tree.highest[up_branch]))
      up_branch = c;
  return up_branch;
}

// Left and right: the feet point forward; left = up x forward. Names decide only when the
// feet have no toes. Puts the left leg first and returns the left direction.
Vec order_legs_left_first(Search& search, const SkeletonGraph& skeleton, const Vec& up,
                          Leg legs[2]) {
  const Tree& tree = search.tree;
  Vec left;
  if (const auto forward = search.forward_from_feet(legs[0], legs[1])) {
    left = up.cross(*forward);
  } else {
    const int side =
        side_in_name(skeleton.names[legs[0].hip]) - side_in_name(skeleton.names[legs[1].hip]);
    if (side == 0) search.fail("the feet have no toes and the names do not say left or right");
    left = tree.horizontal(tree.at(legs[0].hip) - tree.at(legs[1].hip)) * float(side);
    left.normalize();
  }
  if (left.dot(tree.at(legs[0].ankle) - tree.at(legs[1].ankle)) < 0) std::swap(legs[0], legs[1]);
  return left;
}

// The arms: the deepest branches of the spine (chain) that reach sideways, left and right.
std::array<int, 2> find_arm_roots(Search& search, const std::vector<int>& chain, int pelvis,
                                  const Vec& left) {
  const Tree& tree = search.tree;
  std::array<int, 2> arm_root = {-1, -1};  // left, right
  float arm_depth[2] = {0, 0};
  for (size_t k = 1; k < chain.size(); ++k)
    for (int c : tree.children[chain[k]]) {
      if (k + 1 < chain.size() && c == chain[k + 1]) continue;
      float far = 0;  // along left (+) or right (-), from the pelvis
      int depth = 0;
      for (int node : tree.subtree(c)) {
        const float side = left.dot(tree.at(node) - tree.at(pelvis));
        if (std::abs(side) > std::abs(far)) far = side;
        depth = std::max(depth, tree.depth[node] - tree.depth[c] + 1);
      }
      // Sideways by a tenth of the height at least (arms hanging down in a first frame
      // used as the rest pose still do; a face reaches forward, not sideways), and three
      // joints long (not a breast or a clavicle).
      if (std::abs(far) < 0.1f * search.body_height || depth < 3) continue;
      const int s = far > 0 ? 0 : 1;
      if (arm_root[s] < 0 || depth > arm_depth[s]) arm_root[s] = c, arm_depth[s] = depth;
    }
  if (arm_root[0] < 0 || arm_root[1] < 0) search.fail("no two arms branching from the spine");
  return arm_root;
}

// The torso joint: the spine joint halfway up from the pelvis to the neck.
int find_torso(const Tree& tree, const std::vector<int>& chain, int chest_index, int neck) {
  const int pelvis = chain[0];
  const float middle = 0.5f * (tree.height[pelvis] + tree.height[neck]);
  int torso = chain[std::min(1, chest_index)];
  for (int k = 1; k <= chest_index; ++k)
    if (std::abs(tree.height[chain[k]] - middle) < std::abs(tree.height[torso] - middle))
      torso = chain[k];
  return torso;
}

// Shoulder, elbow and wrist of each arm, hip, knee and ankle of each leg (left first).
void map_limbs(Search& search, const std::array<int, 2>& arm_root, const Leg legs[2],
               HumanoidLayout& layout) {
  const Tree& tree = search.tree;
  const int shoulder_joint[2] = {sbu::kLeftShoulder, sbu::kRightShoulder};
  const int hip_joint[2] = {sbu::kLeftHip, sbu::kRightHip};
  for (int s = 0; s < 2; ++s) {
    const int wrist = find_wrist(tree, arm_root[s], search.body_height);
    const auto arm = limb_joints(tree, tree.parents[arm_root[s]],
                                 tree.path_below(tree.parents[arm_root[s]], wrist));
    if (wrist < 0 || !arm) search.fail("an arm without shoulder, elbow and wrist joints");
    layout.sbu_joints[shoulder_joint[s]] = arm->first;
    layout.sbu_joints[shoulder_joint[s] + 1] = arm->second;
    layout.sbu_joints[shoulder_joint[s] + 2] = wrist;
    layout.sbu_joints[hip_joint[s]] = legs[s].hip;
    layout.sbu_joints[hip_joint[s] + 1] = legs[s].knee;
    layout.sbu_joints[hip_joint[s] + 2] = legs[s].ankle;
  }
}

HumanoidLayout search_humanoid(const SkeletonGraph& skeleton, const std::vector<int>& parents,
                               const Vec& up, const std::string& source) {
  const Tree tree(skeleton, parents, up);
  Search search{tree, source};
  const auto [pelvis, legs_from, leg_branches] = search.find_pelvis();
  search.floor = std::min(tree.lowest[leg_branches[0]], tree.lowest[leg_branches[1]]);
  const int up_branch = find_up_branch(tree, pelvis, legs_from, leg_branches.data());
  search.body_height = tree.highest[up_branch] - search.floor;
  Leg legs[2] = {search.find_leg(legs_from, leg_branches[0]),
                 search.find_leg(legs_from, leg_branches[1])};
  const Vec left = order_legs_left_first(search, skeleton, up, legs);

  // The spine up to the head, and the arms that branch sideways from it.
  std::vector<int> chain = upward_chain(tree, up_branch);
  chain.insert(chain.begin(), pelvis);
  const std::array<int, 2> arm_root = find_arm_roots(search, chain, pelvis, left);
  auto chain_index = [&](int node) {
    return static_cast<int>(std::find(chain.begin(), chain.end(), node) - chain.begin());
  };
  const int chest_index =
      std::min(chain_index(tree.parents[arm_root[0]]), chain_index(tree.parents[arm_root[1]]));
  if (chest_index + 1 >= static_cast<int>(chain.size()))
    search.fail("no neck or head above the arms");
  const int neck = chain[chest_index + 1];
  const std::vector<int> above_neck(chain.begin() + chest_index + 2, chain.end());
  const int head = above_neck.empty() ? neck : find_head(tree, neck, above_neck);

  HumanoidLayout layout;
  layout.sbu_joints.assign(sbu::kJointCount, -1);
  layout.pelvis = pelvis;
  layout.up = up;
  layout.height = search.body_height;
  layout.motion_parents = parents;
  layout.spine.assign(chain.begin(), chain.begin() + chest_index + 1);
  layout.neck = tree.path_below(chain[chest_index], head);
  layout.sbu_joints[sbu::kHead] = head;
  layout.sbu_joints[sbu::kNeck] = neck;
  layout.sbu_joints[sbu::kTorso] = find_torso(tree, chain, chest_index, neck);
  map_limbs(search, arm_root, legs, layout);
  return layout;
}

// The distance from a point to a bone, and where along it the nearest point lies (0-1).
std::pair<float, float> distance_to_bone(const Vec& point, const Vec& from, const Vec& to) {
  const Vec bone = to - from;
  const float t = bone.squaredNorm() < 1e-12f
                      ? 0.0f
                      : std::clamp((point - from).dot(bone) / bone.squaredNorm(), 0.0f, 1.0f);
  return {(point - (from + t * bone)).norm(), t};
}

}  // namespace

namespace {

// The loose bones attached, nearest first (so that fingers find the hand before the hand
// finds the chest), to the tree that starts as `main`'s subtree.
std::vector<int> attach_to(const SkeletonGraph& skeleton, const std::vector<int>& loose_all,
                           int main) {
  std::vector<int> parents = skeleton.parents;
  const int n = skeleton.size();
  std::vector<std::vector<int>> children(n);
  for (int i = 0; i < n; ++i)
    if (parents[i] >= 0) children[parents[i]].push_back(i);
  // Bones are the file's: a joint to each child it has there (not to a loose bone attached).
  const std::vector<std::vector<int>> bones_to = children;
  std::vector<char> attached(n, 0);
  auto attach_subtree = [&](int top) {
    std::vector<int> stack = {top};
    while (!stack.empty()) {
      const int node = stack.back();
      stack.pop_back();
      attached[node] = 1;
      for (int c : children[node]) stack.push_back(c);
    }
  };
  attach_subtree(main);
  std::vector<int> loose;
  for (int c : loose_all)
    if (c != main) loose.push_back(c);
  while (!loose.empty()) {
    float best = std::numeric_limits<float>::infinity();
    int best_loose = 0, best_parent = main;
    for (size_t k = 0; k < loose.size(); ++k) {
      const Vec& point = skeleton.positions[loose[k]];
      for (int m = 0; m < n; ++m) {
        // Only bones with a length (a child in the file) hold others: not a breast's point.
        if (!attached[m] || bones_to[m].empty()) continue;
        float d = std::numeric_limits<float>::infinity(), along = 0;
        for (int c : bones_to[m]) {
          const auto [distance, t] =
              distance_to_bone(point, skeleton.positions[m], skeleton.positions[c]);
          if (distance < d) d = distance, along = t;
        }
        // Nearest to where a bone starts (pelvis.R at pelvis.L's head): a sibling of it.
        const int holder = along <= 0 && parents[m] >= 0 && attached[parents[m]] ? parents[m] : m;
        if (d < best) best = d, best_loose = static_cast<int>(k), best_parent = holder;
      }
    }
    const int bone = loose[best_loose];
    parents[bone] = best_parent;
    children[best_parent].push_back(bone);
    attach_subtree(bone);
    loose.erase(loose.begin() + best_loose);
  }
  return parents;
}

}  // namespace

std::vector<std::vector<int>> attach_loose_bones(const SkeletonGraph& skeleton) {
  const int n = skeleton.size();
  std::vector<std::vector<int>> children(n);
  for (int i = 0; i < n; ++i)
    if (skeleton.parents[i] >= 0) children[skeleton.parents[i]].push_back(i);
  // The loose bones: the roots when there are several, else the children of the node with
  // the most children (the armature they hang from).
  std::vector<int> loose;
  for (int i = 0; i < n; ++i)
    if (skeleton.parents[i] < 0) loose.push_back(i);
  if (loose.size() < 3) {
    int root = 0;
    for (int i = 0; i < n; ++i)
      if (children[i].size() > children[root].size()) root = i;
    loose = children[root];
  }
  // Attaching is quadratic in the loose bones times the skeleton: deform exports have a few
  // hundred bones, so larger skeletons are not tried.
  if (loose.size() < 3 || loose.size() > 400 || n > 3000) return {};
  // The body's trunk is one of the chains among them: a long one up the middle (legs are
  // as long but beside it, a tongue as central but short). The vertical is the skeleton's
  // longest extent.
  Vec low = skeleton.positions[0], high = low, centre = Vec::Zero();
  for (const Vec& p : skeleton.positions) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
    centre += p / static_cast<float>(n);
  }
  int up_axis = 0;
  const float extent = (high - low).maxCoeff(&up_axis);
  std::vector<std::pair<float, int>> chains;  // (-score, chain)
  for (int c : loose) {
    if (children[c].empty()) continue;
    float spread = 0, bottom = skeleton.positions[c][up_axis], top = bottom;
    int count = 0;
    for (int node = c; node >= 0; node = children[node].empty() ? -1 : children[node][0]) {
      Vec off = skeleton.positions[node] - centre;
      off[up_axis] = 0;
      spread += off.norm();
      ++count;
      bottom = std::min(bottom, skeleton.positions[node][up_axis]);
      top = std::max(top, skeleton.positions[node][up_axis]);
    }
    chains.emplace_back(-(top - bottom) / (spread / count + 0.02f * extent), c);
  }
  std::vector<std::vector<int>> out;
  for (size_t k = 0; k < chains.size() && k < 4; ++k)
    out.push_back(attach_to(skeleton, loose, chains[k].second));
  return out;
}

namespace {

bool is_deform_name(const std::string& name) {
  const std::string n = lower(name);
  return n.rfind("def-", 0) == 0 || n.rfind("def_", 0) == 0;
}

// Rigify's deforming bones (DEF-) without the control and mechanism bones (ORG-, MCH-) an
// FBX export keeps as their parents: each hangs from its nearest DEF- ancestor, or loose.
// `full_index` maps them back. Empty when the skeleton has fewer than ten.
SkeletonGraph deform_bones(const SkeletonGraph& skeleton, std::vector<int>& full_index) {
  SkeletonGraph out;
  std::vector<int> index(skeleton.size(), -1);
  for (int i = 0; i < skeleton.size(); ++i) {
    if (!is_deform_name(skeleton.names[i])) continue;
    int parent = skeleton.parents[i];
    while (parent >= 0 && index[parent] < 0) parent = skeleton.parents[parent];
    index[i] = out.size();
    full_index.push_back(i);
    out.names.push_back(skeleton.names[i]);
    out.parents.push_back(parent < 0 ? -1 : index[parent]);
    out.positions.push_back(skeleton.positions[i]);
  }
  if (out.size() < 10) return {};
  return out;
}

HumanoidLayout search_hierarchies(const SkeletonGraph& skeleton, const std::string& source) {
  std::optional<InputError> first_error;
  std::vector<std::vector<int>> hierarchies = {skeleton.parents};
  for (std::vector<int>& attached : attach_loose_bones(skeleton))
    hierarchies.push_back(std::move(attached));
  for (const std::vector<int>& parents : hierarchies)
    for (const Vec& up : {Vec(Vec::UnitY()), Vec(Vec::UnitZ())}) {
      try {
        return search_humanoid(skeleton, parents, up, source);
      } catch (const InputError& error) {
        if (!first_error) first_error = error;
      }
    }
  throw *first_error;
}

}  // namespace

HumanoidLayout find_humanoid(const SkeletonGraph& skeleton, const std::string& source) {
  // Real rigs have tens to a thousand bones; the search walks subtrees per chain joint, so
  // a skeleton of 100,000 nodes is left to the names rather than searched for minutes.
  if (skeleton.size() > kMaxSearchedJoints)
    throw InputError(source + ": cannot find the humanoid in the rig's hierarchy: " +
                     std::to_string(skeleton.size()) + " nodes, more than the " +
                     std::to_string(kMaxSearchedJoints) + " searched");
  std::vector<int> full;
  const SkeletonGraph deform = deform_bones(skeleton, full);
  if (deform.size() == 0) return search_hierarchies(skeleton, source);
  HumanoidLayout layout = search_hierarchies(deform, source);
  // Back to the whole skeleton: the other bones move with their own parents.
  auto back = [&](std::vector<int>& nodes) {
    for (int& node : nodes) node = full[node];
  };
  back(layout.sbu_joints);
  back(layout.spine);
  back(layout.neck);
  layout.pelvis = full[layout.pelvis];
  std::vector<int> parents = skeleton.parents;
  for (int k = 0; k < deform.size(); ++k)
    if (layout.motion_parents[k] >= 0) parents[full[k]] = full[layout.motion_parents[k]];
  layout.motion_parents = std::move(parents);
  return layout;
}

int common_ancestor(const std::vector<int>& parents, int a, int b) {
  std::vector<int> above_a;
  for (int node = a; node >= 0; node = parents[node]) above_a.push_back(node);
  for (int node = b; node >= 0; node = parents[node])
    if (std::find(above_a.begin(), above_a.end(), node) != above_a.end()) return node;
  return -1;
}

namespace {

// The skeleton's extent along +Y (0 for none): the height of a layout not found by the
// structure, which knows its up axis.
float height_along_y(const SkeletonGraph& skeleton) {
  float low = std::numeric_limits<float>::infinity(), high = -low;
  for (const Vec& p : skeleton.positions) low = std::min(low, p.y()), high = std::max(high, p.y());
  return skeleton.size() > 0 ? high - low : 0;
}

int index_of(const SkeletonGraph& skeleton, const std::string& name) {
  if (name.empty()) return -1;
  const auto at = std::find(skeleton.names.begin(), skeleton.names.end(), name);
  return at == skeleton.names.end() ? -1 : static_cast<int>(at - skeleton.names.begin());
}

// Whether the file declares the bones a humanoid cannot do without (VRM's required ones):
// the hips, the head and every limb joint, each a node of the skeleton.
bool declares_whole_body(const SkeletonGraph& skeleton, const DeclaredJoints& declared) {
  if (declared.empty() || index_of(skeleton, declared.pelvis) < 0) return false;
  for (int j = 0; j < sbu::kJointCount; ++j)
    if (j != sbu::kNeck && j != sbu::kTorso && index_of(skeleton, declared.sbu_joints[j]) < 0)
      return false;
  return true;
}

// The layout exactly as the file declares it. The neck, when not declared, is the head's
// parent; the torso is the declared spine bone halfway up from the hips to the neck.
HumanoidLayout declared_layout(const SkeletonGraph& skeleton, const DeclaredJoints& declared,
                               const std::string& source) {
  HumanoidLayout layout;
  layout.sbu_joints.assign(sbu::kJointCount, -1);
  for (int j = 0; j < sbu::kJointCount; ++j)
    layout.sbu_joints[j] = index_of(skeleton, declared.sbu_joints[j]);
  layout.joint_sources.assign(sbu::kJointCount, "declared");
  layout.pelvis = index_of(skeleton, declared.pelvis);
  const int head = layout.sbu_joints[sbu::kHead];
  int& neck = layout.sbu_joints[sbu::kNeck];
  if (neck < 0) neck = skeleton.parents[head], layout.joint_sources[sbu::kNeck] = "structure";
  const int chest = common_ancestor(skeleton.parents, layout.sbu_joints[sbu::kLeftShoulder],
                                    layout.sbu_joints[sbu::kRightShoulder]);
  if (neck < 0 || chest < 0 ||
      common_ancestor(skeleton.parents, layout.pelvis, chest) != layout.pelvis ||
      common_ancestor(skeleton.parents, chest, head) != chest)
    throw InputError(source +
                     ": the file declares a humanoid whose arms do not hang from a chest "
                     "between its hips and its head");
  for (int node = chest; node >= 0 && node != skeleton.parents[layout.pelvis];
       node = skeleton.parents[node])
    layout.spine.insert(layout.spine.begin(), node);
  for (int node = head; node >= 0 && node != chest; node = skeleton.parents[node])
    layout.neck.insert(layout.neck.begin(), node);
  const float middle =
      0.5f * (skeleton.positions[layout.pelvis].y() + skeleton.positions[neck].y());
  int& torso = layout.sbu_joints[sbu::kTorso];
  for (const std::string& name : declared.spine) {
    const int bone = index_of(skeleton, name);
    if (bone >= 0 && (torso < 0 || std::abs(skeleton.positions[bone].y() - middle) <
                                       std::abs(skeleton.positions[torso].y() - middle)))
      torso = bone;
  }
  if (torso < 0)
    torso = layout.spine[layout.spine.size() / 2], layout.joint_sources[sbu::kTorso] = "structure";
  layout.motion_parents = skeleton.parents;
  layout.height = height_along_y(skeleton);  // glTF, the only format that declares, is +Y up
  layout.mapped_by = "declared by the file (" + declared.format + ")";
  return layout;
}

// The layout by the name tables, the pelvis being the deepest joint both hips hang from.
HumanoidLayout named_layout(const SkeletonGraph& skeleton, const std::string& source,
                            std::vector<int> joints) {
  HumanoidLayout layout;
  layout.sbu_joints = std::move(joints);
  layout.joint_sources.assign(sbu::kJointCount, "names");
  layout.mapped_by = "names";
  layout.motion_parents = skeleton.parents;
  layout.height = height_along_y(skeleton);
  const int left = layout.sbu_joints[sbu::kLeftHip], right = layout.sbu_joints[sbu::kRightHip];
  layout.pelvis = common_ancestor(skeleton.parents, left, right);
  if (layout.pelvis < 0 || layout.pelvis == left || layout.pelvis == right)
    throw InputError(source + ": the hips (" + skeleton.names[left] + ", " + skeleton.names[right] +
                     ") do not hang from a common pelvis joint");
  return layout;
}

// From the hierarchy and rest pose, else by names; joints the file declares replace either's.
// The user's map fills in what the names alone cannot find.
HumanoidLayout found_layout(const SkeletonGraph& skeleton, const std::string& source,
                            const DeclaredJoints& declared, const JointMapOverride& overrides) {
  HumanoidLayout layout;
  try {
    layout = find_humanoid(skeleton, source);
    layout.mapped_by = "hierarchy and rest pose";
    layout.joint_sources.assign(sbu::kJointCount, "structure");
  } catch (const InputError& structural) {
    try {
      layout = named_layout(skeleton, source, map_to_sbu_joints(skeleton.names, source, overrides));
    } catch (const InputError& by_name) {
      throw InputError(std::string(by_name.what()) + "; " + structural.what());
    }
  }
  if (declared.empty()) return layout;
  for (int j = 0; j < sbu::kJointCount; ++j) {
    const int node = index_of(skeleton, declared.sbu_joints[j]);
    if (node >= 0) layout.sbu_joints[j] = node, layout.joint_sources[j] = "declared";
  }
  layout.mapped_by += ", with joints declared by the file (" + declared.format + ")";
  return layout;
}

}  // namespace

namespace {

// What an IK bone at `at` drives: the limb end it sits on (within 3% of the height), else the
// knee or elbow it stands off at that joint's height (a pole, within 60% of the height and
// nearer that joint than any other). -1: neither.
struct LimbEnds {
  int end, middle, upper;  // SBU joints: ankle, knee, hip (or wrist, elbow, shoulder)
};
constexpr LimbEnds kLimbs[] = {{sbu::kLeftFoot, sbu::kLeftKnee, sbu::kLeftHip},
                               {sbu::kRightFoot, sbu::kRightKnee, sbu::kRightHip},
                               {sbu::kLeftHand, sbu::kLeftElbow, sbu::kLeftShoulder},
                               {sbu::kRightHand, sbu::kRightElbow, sbu::kRightShoulder}};

int driven_joint(const SkeletonGraph& skeleton, const HumanoidLayout& layout, const Vec& at) {
  auto position = [&](int sbu_joint) { return skeleton.positions[layout.sbu_joints[sbu_joint]]; };
  const float height = layout.height;
  for (const LimbEnds& limb : kLimbs)
    if ((at - position(limb.end)).norm() < 0.03f * height) return limb.middle;
  int nearest = -1;
  for (int j = 0; j < sbu::kJointCount; ++j)
    if (nearest < 0 || (at - position(j)).norm() < (at - position(nearest)).norm()) nearest = j;
  for (const LimbEnds& limb : kLimbs) {
    if (nearest != limb.middle) continue;
    const Vec off = at - position(limb.middle);
    const float along_up = std::abs(layout.up.dot(off));
    if (off.norm() > 0.05f * height && off.norm() < 0.6f * height && along_up < 0.15f * height)
      return limb.upper;
  }
  return -1;
}

}  // namespace

void attach_ik_targets(const SkeletonGraph& skeleton, HumanoidLayout& layout) {
  const int n = skeleton.size();
  // The body: the pelvis's subtree as the bones move (a deform-only export's loose bones
  // attached where they sit), and the pelvis's ancestors (the armature, a root bone).
  std::vector<char> body(n, 0), attached(n, 0);
  std::vector<signed char> known(n, -1);  // per node: 1 below the pelvis, 0 not, -1 unknown
  known[layout.pelvis] = 1;
  for (int i = 0; i < n; ++i) {
    std::vector<int> path;  // walked up until a node whose answer is known (or a root)
    int node = i;
    while (node >= 0 && known[node] < 0 && path.size() <= static_cast<size_t>(n))
      path.push_back(node), node = layout.motion_parents[node];
    const signed char answer = node >= 0 && known[node] == 1 ? 1 : 0;
    for (int walked : path) known[walked] = answer;
    body[i] = known[i] == 1;
  }
  for (int node = layout.pelvis; node >= 0; node = skeleton.parents[node]) body[node] = 1;
  for (int i = 0; i < n; ++i) {
    const int parent = skeleton.parents[i];
    // Outside the body and not below a bone already attached (it moves with that one).
    if (body[i] || parent < 0 || attached[parent]) {
      if (parent >= 0 && attached[parent]) attached[i] = 1;
      continue;
    }
    const int drives = driven_joint(skeleton, layout, skeleton.positions[i]);
    if (drives < 0) continue;
    layout.motion_parents[i] = layout.sbu_joints[drives];
    layout.ik_targets.push_back({i, drives});
    attached[i] = 1;
  }
}

HumanoidLayout map_humanoid(const SkeletonGraph& skeleton, const std::string& source,
                            const JointMapOverride& overrides, const DeclaredJoints& declared) {
  HumanoidLayout layout = declares_whole_body(skeleton, declared)
                              ? declared_layout(skeleton, declared, source)
                              : found_layout(skeleton, source, declared, overrides);
  if (!overrides.empty()) {
    apply_joint_map(skeleton.names, source, overrides, layout.sbu_joints);
    const std::vector<std::string>& names = sbu_skeleton().joint_names;
    for (const auto& [joint, _] : overrides) {
      const auto at = std::find(names.begin(), names.end(), joint);
      if (at != names.end()) layout.joint_sources[at - names.begin()] = "your map";
    }
    layout.mapped_by += " and your map";
  }
  attach_ik_targets(skeleton, layout);
  return layout;
}

}  // namespace reactgan
