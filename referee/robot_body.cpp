#include "referee/robot_body.h"

#include <numbers>

#include "core/error.h"

namespace referee {

namespace {

using agent::Body;
using agent::Joint;

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Which ODE body carries each model body. Faithful: one each. Merged: the mass-only joint
// spheres go with their neighbour on the far side of a universal joint (neck -> head,
// shoulder -> upper arm, elbow -> lower arm, hip1 -> hip2, ankle -> foot).
Body CarrierOf(Body b, bool merged) {
  if (!merged) return b;
  switch (b) {
    case Body::kNeck:
      return Body::kHead;
    case Body::kLShoulder:
      return Body::kLUpperArm;
    case Body::kRShoulder:
      return Body::kRUpperArm;
    case Body::kLElbow:
      return Body::kLLowerArm;
    case Body::kRElbow:
      return Body::kRLowerArm;
    case Body::kLHip1:
      return Body::kLHip2;
    case Body::kRHip1:
      return Body::kRHip2;
    case Body::kLAnkle:
      return Body::kLFoot;
    case Body::kRAnkle:
      return Body::kRFoot;
    default:
      return b;
  }
}

// Merged model: hinge pairs that become one universal joint (first joint's axis is fixed in
// the parent, the second's in the child; the axes are perpendicular in every pose because the
// second axis is fixed in the intermediate body, which only turns about the first).
struct UniversalPair {
  Joint first;
  Joint second;
};
constexpr std::array<UniversalPair, 9> kUniversalPairs = {{
    {Joint::kHeadYaw, Joint::kHeadPitch},
    {Joint::kLShoulderPitch, Joint::kLShoulderYaw},
    {Joint::kLArmRoll, Joint::kLArmYaw},
    {Joint::kLHipYawPitch, Joint::kLHipRoll},
    {Joint::kLFootPitch, Joint::kLFootRoll},
    {Joint::kRShoulderPitch, Joint::kRShoulderYaw},
    {Joint::kRArmRoll, Joint::kRArmYaw},
    {Joint::kRHipYawPitch, Joint::kRHipRoll},
    {Joint::kRFootPitch, Joint::kRFootRoll},
}};

// ODE's universal angles are the negative of "child turns positively about the axis" for both
// axes, and its motor velocities share the angle's sign (ode-notes part 2, pitfall 2); the
// world test `joint angles agree between profiles` checks this.
constexpr double kUniversalSign = -1.0;

void AddMemberMass(dMass& total, const agent::BodySpec& spec, const Eigen::Vector3d& offset) {
  dMass m;
  switch (spec.shape) {
    case agent::Shape::kBox:
      dMassSetBoxTotal(&m, spec.mass_kg, spec.size_m.x(), spec.size_m.y(), spec.size_m.z());
      break;
    case agent::Shape::kSphere:
      dMassSetSphereTotal(&m, spec.mass_kg, spec.size_m.x());
      break;
    case agent::Shape::kCapsule:
      dMassSetCapsuleTotal(&m, spec.mass_kg, 3, spec.size_m.x(), spec.size_m.y());
      break;
  }
  dMassTranslate(&m, offset.x(), offset.y(), offset.z());
  dMassAdd(&total, &m);
}

dGeomID CreateGeom(dSpaceID space, const agent::BodySpec& spec) {
  switch (spec.shape) {
    case agent::Shape::kBox:
      return dCreateBox(space, spec.size_m.x(), spec.size_m.y(), spec.size_m.z());
    case agent::Shape::kSphere:
      return dCreateSphere(space, spec.size_m.x());
    case agent::Shape::kCapsule:
      return dCreateCapsule(space, spec.size_m.x(), spec.size_m.y());
  }
  return nullptr;
}

int FootIndex(Body b) {
  if (b == Body::kLFoot) return 0;
  if (b == Body::kRFoot) return 1;
  return -1;
}

struct Range {
  double lo;
  double hi;
};

Range OdeRange(Joint j, double sign) {
  const auto& r = agent::kJointRangeDeg[static_cast<size_t>(agent::Index(j))];
  const double a = sign * r.lo_deg * kDegToRad, b = sign * r.hi_deg * kDegToRad;
  return {std::min(a, b), std::max(a, b)};
}

void SetHingeParams(dJointID j, const PhysicsProfile& p, Range range) {
  dJointSetHingeParam(j, dParamLoStop, range.lo);
  dJointSetHingeParam(j, dParamHiStop, range.hi);
  dJointSetHingeParam(j, dParamFMax, p.motor_fmax_nm);
  dJointSetHingeParam(j, dParamVel, 0.0);
  dJointSetHingeParam(j, dParamCFM, p.joint_cfm);
  dJointSetHingeParam(j, dParamStopERP, p.stop_erp);
  dJointSetHingeParam(j, dParamStopCFM, p.stop_cfm);
  dJointSetHingeParam(j, dParamFudgeFactor, p.fudge_factor);
  dJointSetHingeParam(j, dParamBounce, p.stop_bounce);
}

void SetUniversalParams(dJointID j, const PhysicsProfile& p, Range r1, Range r2) {
  dJointSetUniversalParam(j, dParamLoStop, r1.lo);
  dJointSetUniversalParam(j, dParamHiStop, r1.hi);
  dJointSetUniversalParam(j, dParamLoStop2, r2.lo);
  dJointSetUniversalParam(j, dParamHiStop2, r2.hi);
  for (const int group : {0, static_cast<int>(dParamGroup)}) {
    dJointSetUniversalParam(j, dParamFMax + group, p.motor_fmax_nm);
    dJointSetUniversalParam(j, dParamVel + group, 0.0);
    dJointSetUniversalParam(j, dParamCFM + group, p.joint_cfm);
    dJointSetUniversalParam(j, dParamStopERP + group, p.stop_erp);
    dJointSetUniversalParam(j, dParamStopCFM + group, p.stop_cfm);
    dJointSetUniversalParam(j, dParamFudgeFactor + group, p.fudge_factor);
    dJointSetUniversalParam(j, dParamBounce + group, p.stop_bounce);
  }
}

}  // namespace

RobotBody BuildRobot(OdeWorld& ode, const PhysicsProfile& profile, int robot_index,
                     const std::string& robot_name, const Eigen::Isometry3d& torso_pose,
                     std::deque<GeomTag>& tag_storage) {
  const bool merged = profile.merged_model;
  const auto& specs = agent::NaoBodies();
  RobotBody robot;
  robot.space = dSimpleSpaceCreate(ode.space());

  // ODE body index of each carrier (in Body order of the carrier).
  std::array<int, agent::kNumBodies> body_of_carrier{};
  body_of_carrier.fill(-1);
  std::array<Eigen::Vector3d, agent::kNumBodies> com_of_carrier{};

  for (int i = 0; i < agent::kNumBodies; ++i) {
    const Body carrier = static_cast<Body>(i);
    if (CarrierOf(carrier, merged) != carrier) continue;
    // Members carried by this body, their mass-weighted centre and the combined mass.
    std::vector<int> members;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    double mass = 0;
    for (int k = 0; k < agent::kNumBodies; ++k) {
      if (CarrierOf(static_cast<Body>(k), merged) != carrier) continue;
      members.push_back(k);
      com += specs[k].mass_kg * specs[k].centre_m;
      mass += specs[k].mass_kg;
    }
    com /= mass;
    dMass total;
    dMassSetZero(&total);
    for (const int k : members) AddMemberMass(total, specs[k], specs[k].centre_m - com);
    dMassTranslate(&total, -total.c[0], -total.c[1], -total.c[2]);  // exactly 0 (rounding)

    const BodyId id = ode.CreateBody(robot_name + "/" + std::string(specs[i].name));
    const dBodyID body = ode.body(id);
    Eigen::Isometry3d pose = torso_pose;
    pose.translation() = torso_pose * com;
    SetBodyPose(body, pose);
    dBodySetMass(body, &total);
    dBodySetAutoDisableFlag(body, profile.auto_disable_robots ? 1 : 0);
    body_of_carrier[i] = static_cast<int>(robot.bodies.size());
    com_of_carrier[i] = com;
    robot.bodies.push_back(id);

    for (const int k : members) {
      if (!specs[k].collides) continue;
      const dGeomID geom = CreateGeom(robot.space, specs[k]);
      dGeomSetBody(geom, body);
      const Eigen::Vector3d offset = specs[k].centre_m - com;
      if (offset.squaredNorm() > 0)
        dGeomSetOffsetPosition(geom, offset.x(), offset.y(), offset.z());
      tag_storage.push_back(GeomTag{GeomKind::kRobotPart, robot_index, static_cast<Body>(k),
                                    FootIndex(static_cast<Body>(k))});
      dGeomSetData(geom, &tag_storage.back());
      robot.tags.push_back(&tag_storage.back());
    }
  }
  for (int k = 0; k < agent::kNumBodies; ++k) {
    const Body carrier = CarrierOf(static_cast<Body>(k), merged);
    const int c = static_cast<int>(carrier);
    robot.parts[k].body = body_of_carrier[c];
    robot.parts[k].in_body =
        Eigen::Isometry3d(Eigen::Translation3d(specs[k].centre_m - com_of_carrier[c]));
  }

  auto ode_body = [&](Body b) {
    return ode.body(
        robot.bodies[static_cast<size_t>(body_of_carrier[static_cast<int>(CarrierOf(b, merged))])]);
  };
  auto world_point = [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(torso_pose * p); };
  auto world_axis = [&](const Eigen::Vector3d& a) {
    return Eigen::Vector3d(torso_pose.linear() * a);
  };

  std::array<bool, agent::kNumJoints> done{};
  if (merged) {
    for (const auto& pair : kUniversalPairs) {
      const auto& first = agent::Spec(pair.first);
      const auto& second = agent::Spec(pair.second);
      const dJointID j = dJointCreateUniversal(ode.world(), nullptr);
      dJointAttach(j, ode_body(first.parent), ode_body(second.child));
      const Eigen::Vector3d anchor = world_point(second.anchor_m);
      const Eigen::Vector3d a1 = world_axis(first.axis), a2 = world_axis(second.axis);
      dJointSetUniversalAnchor(j, anchor.x(), anchor.y(), anchor.z());
      dJointSetUniversalAxis1(j, a1.x(), a1.y(), a1.z());
      dJointSetUniversalAxis2(j, a2.x(), a2.y(), a2.z());
      SetUniversalParams(j, profile, OdeRange(pair.first, kUniversalSign),
                         OdeRange(pair.second, kUniversalSign));
      robot.dofs[agent::Index(pair.first)] = JointDof{j, true, 1, kUniversalSign};
      robot.dofs[agent::Index(pair.second)] = JointDof{j, true, 2, kUniversalSign};
      done[agent::Index(pair.first)] = done[agent::Index(pair.second)] = true;
    }
  }
  for (const auto& spec : agent::NaoJoints()) {
    if (done[agent::Index(spec.joint)]) continue;
    const dJointID j = dJointCreateHinge(ode.world(), nullptr);
    dJointAttach(j, ode_body(spec.child), ode_body(spec.parent));  // body1 child, body2 parent
    const Eigen::Vector3d anchor = world_point(spec.anchor_m), axis = world_axis(spec.axis);
    dJointSetHingeAnchor(j, anchor.x(), anchor.y(), anchor.z());
    dJointSetHingeAxis(j, axis.x(), axis.y(), axis.z());
    SetHingeParams(j, profile, OdeRange(spec.joint, 1.0));
    robot.dofs[agent::Index(spec.joint)] = JointDof{j, false, 1, 1.0};
  }
  return robot;
}

double DofAngle(const JointDof& dof) {
  if (!dof.universal) return dof.sign * dJointGetHingeAngle(dof.joint);
  return dof.sign * (dof.axis == 1 ? dJointGetUniversalAngle1(dof.joint)
                                   : dJointGetUniversalAngle2(dof.joint));
}

void SetDofVelocity(const JointDof& dof, double velocity_rad_s) {
  if (!dof.universal) {
    dJointSetHingeParam(dof.joint, dParamVel, dof.sign * velocity_rad_s);
  } else {
    dJointSetUniversalParam(dof.joint, dof.axis == 1 ? dParamVel : dParamVel2,
                            dof.sign * velocity_rad_s);
  }
}

Eigen::Isometry3d PartPose(const OdeWorld& ode, const RobotBody& robot, agent::Body part) {
  const PartFrame& f = robot.parts[static_cast<size_t>(part)];
  return BodyPose(ode.body(robot.bodies[static_cast<size_t>(f.body)])) * f.in_body;
}

}  // namespace referee
