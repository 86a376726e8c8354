#include "agent/nao_model.h"

#include <numeric>

namespace agent {

namespace {

using V = Eigen::Vector3d;

// Derived positions relative to the torso centre (simspark-2011.md 1.2). (+x) is the right side.
std::array<BodySpec, kNumBodies> MakeBodies() {
  auto side = [](double sign, std::string_view l, std::string_view r) { return sign > 0 ? r : l; };
  std::array<BodySpec, kNumBodies> b{};
  b[0] = {"torso", Body::kTorso, V(0, 0, 0), Shape::kBox, V(0.1, 0.1, 0.18), 1.2171, true};
  b[1] = {"neck", Body::kTorso, V(0, 0, 0.09), Shape::kCapsule, V(0.015, 0.08, 0), 0.050, true};
  b[2] = {"head", Body::kNeck, V(0, 0, 0.155), Shape::kSphere, V(0.065, 0, 0), 0.350, true};
  for (int s = 0; s < 2; ++s) {
    const double x = s == 0 ? -1.0 : 1.0;  // left arm first (Body order), then right
    const int base = s == 0 ? 3 : 7;
    const Body shoulder = static_cast<Body>(base), upper = static_cast<Body>(base + 1),
               elbow = static_cast<Body>(base + 2);
    b[base] = {side(x, "lshoulder", "rshoulder"), Body::kTorso, V(x * 0.098, 0, 0.075),
               Shape::kSphere, V(0.01, 0, 0), 0.070, false};
    b[base + 1] = {side(x, "lupperarm", "rupperarm"), shoulder, V(x * 0.108, 0.02, 0.075),
                   Shape::kBox, V(0.07, 0.08, 0.06), 0.150, true};
    b[base + 2] = {side(x, "lelbow", "relbow"), upper, V(x * 0.098, 0.09, 0.084), Shape::kSphere,
                   V(0.01, 0, 0), 0.035, false};
    b[base + 3] = {side(x, "llowerarm", "rlowerarm"), elbow, V(x * 0.098, 0.14, 0.084),
                   Shape::kBox, V(0.05, 0.11, 0.05), 0.200, true};
  }
  for (int s = 0; s < 2; ++s) {
    const double x = s == 0 ? -1.0 : 1.0;
    const int base = s == 0 ? 11 : 17;
    const Body hip1 = static_cast<Body>(base), hip2 = static_cast<Body>(base + 1),
               thigh = static_cast<Body>(base + 2), shank = static_cast<Body>(base + 3),
               ankle = static_cast<Body>(base + 4);
    b[base] = {side(x, "lhip1", "rhip1"), Body::kTorso, V(x * 0.055, -0.01, -0.115),
               Shape::kSphere, V(0.01, 0, 0), 0.090, false};
    b[base + 1] = {side(x, "lhip2", "rhip2"), hip1, V(x * 0.055, -0.01, -0.115), Shape::kSphere,
                   V(0.01, 0, 0), 0.125, false};
    b[base + 2] = {side(x, "lthigh", "rthigh"), hip2, V(x * 0.055, 0.0, -0.155), Shape::kBox,
                   V(0.07, 0.07, 0.14), 0.275, true};
    b[base + 3] = {side(x, "lshank", "rshank"), thigh, V(x * 0.055, 0.005, -0.28), Shape::kBox,
                   V(0.08, 0.07, 0.11), 0.225, true};
    b[base + 4] = {side(x, "lankle", "rankle"), shank, V(x * 0.055, -0.005, -0.335),
                   Shape::kSphere, V(0.01, 0, 0), 0.125, false};
    b[base + 5] = {side(x, "lfoot", "rfoot"), ankle, V(x * 0.055, 0.025, -0.37), Shape::kBox,
                   V(0.08, 0.16, 0.03), 0.200, true};
  }
  return b;
}

// Anchors and axes (simspark-2011.md 1.3), in Joint order.
std::array<JointSpec, kNumJoints> MakeJoints() {
  const double h = 0.7071;
  std::array<JointSpec, kNumJoints> j{};
  j[0] = {Joint::kHeadYaw, Body::kNeck, Body::kTorso, V(0, 0, 0.09), V(0, 0, 1)};
  j[1] = {Joint::kHeadPitch, Body::kHead, Body::kNeck, V(0, 0, 0.15), V(1, 0, 0)};
  for (int s = 0; s < 2; ++s) {
    const double x = s == 0 ? -1.0 : 1.0;
    const int jb = s == 0 ? 2 : 18;   // first arm joint index
    const int bb = s == 0 ? 3 : 7;    // shoulder body index
    auto body = [](int i) { return static_cast<Body>(i); };
    j[jb] = {static_cast<Joint>(jb), body(bb), Body::kTorso, V(x * 0.098, 0, 0.075), V(1, 0, 0)};
    j[jb + 1] = {static_cast<Joint>(jb + 1), body(bb + 1), body(bb), V(x * 0.098, 0, 0.075),
                 V(0, 0, 1)};
    j[jb + 2] = {static_cast<Joint>(jb + 2), body(bb + 2), body(bb + 1),
                 V(x * 0.098, 0.09, 0.084), V(0, 1, 0)};
    j[jb + 3] = {static_cast<Joint>(jb + 3), body(bb + 3), body(bb + 2),
                 V(x * 0.098, 0.09, 0.084), V(0, 0, 1)};
  }
  for (int s = 0; s < 2; ++s) {
    const double x = s == 0 ? -1.0 : 1.0;
    const int jb = s == 0 ? 6 : 12;
    const int bb = s == 0 ? 11 : 17;  // hip1 body index
    auto body = [](int i) { return static_cast<Body>(i); };
    // Hip yaw-pitch: right (-0.7071, 0, +0.7071), left (-0.7071, 0, -0.7071).
    j[jb] = {static_cast<Joint>(jb), body(bb), Body::kTorso, V(x * 0.055, -0.01, -0.115),
             V(-h, 0, x * h)};
    j[jb + 1] = {static_cast<Joint>(jb + 1), body(bb + 1), body(bb),
                 V(x * 0.055, -0.01, -0.115), V(0, 1, 0)};
    j[jb + 2] = {static_cast<Joint>(jb + 2), body(bb + 2), body(bb + 1),
                 V(x * 0.055, -0.01, -0.115), V(1, 0, 0)};
    j[jb + 3] = {static_cast<Joint>(jb + 3), body(bb + 3), body(bb + 2),
                 V(x * 0.055, -0.005, -0.235), V(1, 0, 0)};
    j[jb + 4] = {static_cast<Joint>(jb + 4), body(bb + 4), body(bb + 3),
                 V(x * 0.055, -0.005, -0.335), V(1, 0, 0)};
    j[jb + 5] = {static_cast<Joint>(jb + 5), body(bb + 5), body(bb + 4),
                 V(x * 0.055, -0.005, -0.335), V(0, 1, 0)};
  }
  return j;
}

}  // namespace

const std::array<BodySpec, kNumBodies>& NaoBodies() {
  static const auto bodies = MakeBodies();
  return bodies;
}

const std::array<JointSpec, kNumJoints>& NaoJoints() {
  static const auto joints = MakeJoints();
  return joints;
}

const BodySpec& Spec(Body body) { return NaoBodies()[static_cast<size_t>(body)]; }
const JointSpec& Spec(Joint joint) { return NaoJoints()[static_cast<size_t>(joint)]; }

double NaoTotalMassKg() {
  double total = 0;
  for (const auto& b : NaoBodies()) total += b.mass_kg;
  return total;
}

}  // namespace agent
