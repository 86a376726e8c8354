#include "referee/world.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <set>

#include "core/error.h"
#include "core/hash.h"
#include "referee/ode_world.h"
#include "referee/robot_body.h"

namespace referee {

namespace {

using agent::Body;

struct Robot {
  agent::Side side = agent::Side::kLeft;
  int unum = 0;
  std::string name;
  RobotBody body;
  agent::JointArray<double> commands{};
  Eigen::Vector3d external_force_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d previous_torso_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();
  RobotReadings readings;
  double mass_kg = 0;
};

// A foot contact recorded during collision, read back after the step (FRP).
struct FootContact {
  int robot = 0;
  int foot = 0;  // 0 left, 1 right
  bool foot_is_body1 = true;
  Eigen::Vector3d position_m;
  dJointFeedback* feedback = nullptr;
};

Eigen::Isometry3d HeadingRotation(double heading_rad) {
  // The model faces +y: heading 0 (facing +x) is a yaw of -90 deg.
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  r.linear() = Eigen::AngleAxisd(heading_rad - std::numbers::pi / 2, Eigen::Vector3d::UnitZ())
                   .toRotationMatrix();
  return r;
}

Eigen::Isometry3d TorsoPoseFrom(const RobotPose& pose) {
  Eigen::Isometry3d t = HeadingRotation(pose.heading_rad);
  t.translation() = pose.torso_position_m;
  return t;
}

std::string SideName(agent::Side s) { return s == agent::Side::kLeft ? "left" : "right"; }

}  // namespace

struct World::Impl {
  FieldModel field;
  PhysicsProfile profile;
  uint64_t seed = 0;
  OdeWorld ode;
  std::deque<GeomTag> tags;
  std::vector<Robot> robots;
  BodyId ball;
  dGeomID ball_geom = nullptr;
  int64_t steps = 0;
  bool failed = false;
  std::string failure;
  int64_t messages_at_start = 0;

  // Per step.
  std::deque<dJointFeedback> feedback;
  std::vector<FootContact> foot_contacts;
  std::set<std::pair<int, int>> touching;
  std::set<int> ball_touchers_set;
  std::vector<std::pair<RobotId, RobotId>> robot_contacts;
  std::vector<RobotId> ball_touchers;
  std::optional<BallTouch> last_touch;

  Impl(const FieldModel& f, const PhysicsProfile& p, uint64_t s)
      : field(f), profile(p), seed(s), ode(profile) {
    messages_at_start = OdeWorld::MessageCount();
    BuildField();
    BuildBall();
  }

  double time_s() const { return static_cast<double>(steps) * profile.step_s; }

  GeomTag* Tag(GeomKind kind) {
    tags.push_back(GeomTag{kind, -1, Body::kTorso, -1});
    return &tags.back();
  }

  void StaticBox(const Eigen::Vector3d& size, const Eigen::Vector3d& centre, double pitch_rad) {
    const dGeomID g = dCreateBox(ode.space(), size.x(), size.y(), size.z());
    dGeomSetPosition(g, centre.x(), centre.y(), centre.z());
    if (pitch_rad != 0) {
      dMatrix3 r;
      dRFromAxisAndAngle(r, 0, 1, 0, pitch_rad);
      dGeomSetRotation(g, r);
    }
    dGeomSetData(g, Tag(GeomKind::kStatic));
  }

  // Ground plane, boundary walls and goals (simspark-2011.md 3.1; R065 soccer.rsg, goal.rsg).
  void BuildField() {
    const dGeomID ground = dCreatePlane(ode.space(), 0, 0, 1, 0);
    dGeomSetData(ground, Tag(GeomKind::kGround));
    // Walls: 1 x 1 m cross-section centred at z 0; lengths close the rectangle.
    const double ex = field.end_wall_x_m, sy = field.side_wall_y_m;
    for (const double s : {-1.0, 1.0}) {
      StaticBox(Eigen::Vector3d(1, 2 * sy + 1, 1), Eigen::Vector3d(s * ex, 0, 0), 0);
      StaticBox(Eigen::Vector3d(2 * ex + 1, 1, 1), Eigen::Vector3d(0, s * sy, 0), 0);
    }
    // Goals: two side posts spanning the depth and a back bar tilted 30 deg about y, no
    // crossbar. The bar's top leans away from the field (the rsg's sign is not recorded in
    // the reference; this choice keeps the goal mouth open to 0.8 m).
    const double depth = field.goal_depth_m, h = field.goal_height_m,
                 t = field.goal_post_thickness_m;
    for (const double s : {-1.0, 1.0}) {
      const double cx = s * (field.half_length_m() + depth / 2);
      for (const double side : {-1.0, 1.0}) {
        StaticBox(Eigen::Vector3d(depth, t, h),
                  Eigen::Vector3d(cx, side * (field.goal_width_m / 2 + t / 2), h / 2), 0);
      }
      StaticBox(Eigen::Vector3d(t, field.goal_width_m, h), Eigen::Vector3d(cx + s * 0.06, 0, h / 2),
                s * 30.0 * std::numbers::pi / 180);
    }
  }

  void BuildBall() {
    ball = ode.CreateBody("ball");
    const dBodyID b = ode.body(ball);
    dMass m;
    dMassSetSphereTotal(&m, field.ball_mass_kg, field.ball_radius_m);
    dBodySetMass(b, &m);
    dBodySetPosition(b, 0, 0, field.ball_radius_m);
    dBodySetAutoDisableFlag(b, profile.auto_disable_ball ? 1 : 0);
    ball_geom = dCreateSphere(ode.space(), field.ball_radius_m);
    dGeomSetBody(ball_geom, b);
    dGeomSetData(ball_geom, Tag(GeomKind::kBall));
  }

  Robot& R(RobotId id) {
    HOLOWALK_CHECK(id.index >= 0 && id.index < static_cast<int>(robots.size()),
                   "robot id {} out of range (world has {} robots)", id.index, robots.size());
    return robots[static_cast<size_t>(id.index)];
  }

  dBodyID TorsoBody(const Robot& r) const { return ode.body(r.body.bodies[0]); }

  // --- readings -------------------------------------------------------------------------

  void UpdateReadings(Robot& r, bool with_feet) {
    RobotReadings& out = r.readings;
    out.side = r.side;
    out.unum = r.unum;
    out.torso_pose = PartPose(ode, r.body, Body::kTorso);
    out.head_pose = PartPose(ode, r.body, Body::kHead);
    out.part_positions_m[static_cast<size_t>(agent::BodyPart::kHead)] = out.head_pose.translation();
    out.part_positions_m[static_cast<size_t>(agent::BodyPart::kRLowerArm)] =
        PartPose(ode, r.body, Body::kRLowerArm).translation();
    out.part_positions_m[static_cast<size_t>(agent::BodyPart::kLLowerArm)] =
        PartPose(ode, r.body, Body::kLLowerArm).translation();
    out.part_positions_m[static_cast<size_t>(agent::BodyPart::kRFoot)] =
        PartPose(ode, r.body, Body::kRFoot).translation();
    out.part_positions_m[static_cast<size_t>(agent::BodyPart::kLFoot)] =
        PartPose(ode, r.body, Body::kLFoot).translation();
    for (int j = 0; j < agent::kNumJoints; ++j) out.joint_rad[j] = DofAngle(r.body.dofs[j]);
    const Eigen::Matrix3d torso_r = out.torso_pose.linear();
    const Eigen::Vector3d w = ToEigen(dBodyGetAngularVel(TorsoBody(r)));
    out.gyro_deg_s = torso_r.transpose() * w * (180.0 / std::numbers::pi);
    out.accel_m_s2 = r.accel_m_s2;
    if (!with_feet) {
      out.left_foot.reset();
      out.right_foot.reset();
    }
  }

  void ResetAccel(Robot& r) {
    r.previous_torso_velocity = Eigen::Vector3d::Zero();
    const Eigen::Matrix3d torso_r = BodyPose(TorsoBody(r)).linear();
    r.accel_m_s2 = torso_r.transpose() * Eigen::Vector3d(0, 0, profile.gravity_m_s2);
  }

  void ComputeFootForces() {
    struct Sum {
      Eigen::Vector3d force = Eigen::Vector3d::Zero();
      Eigen::Vector3d weighted_point = Eigen::Vector3d::Zero();
      double weight = 0;
      bool any = false;
    };
    std::vector<std::array<Sum, 2>> sums(robots.size());
    for (const FootContact& c : foot_contacts) {
      const dReal* f = c.foot_is_body1 ? c.feedback->f1 : c.feedback->f2;
      const Eigen::Vector3d force(f[0], f[1], f[2]);
      Sum& s = sums[static_cast<size_t>(c.robot)][static_cast<size_t>(c.foot)];
      s.force += force;
      s.weighted_point += force.norm() * c.position_m;
      s.weight += force.norm();
      s.any = true;
    }
    for (size_t i = 0; i < robots.size(); ++i) {
      Robot& r = robots[i];
      for (int foot = 0; foot < 2; ++foot) {
        const Sum& s = sums[i][static_cast<size_t>(foot)];
        std::optional<agent::FootForce>& slot =
            foot == 0 ? r.readings.left_foot : r.readings.right_foot;
        // SimSpark's ForceResistancePerceptor: force-magnitude-weighted centre; no percept
        // without a contact or when the summed force magnitude is 0 (a disabled body).
        if (!s.any || s.weight <= 0) {
          slot.reset();
          continue;
        }
        const Eigen::Isometry3d foot_pose =
            PartPose(ode, r.body, foot == 0 ? Body::kLFoot : Body::kRFoot);
        const Eigen::Vector3d centre_world = s.weighted_point / s.weight;
        agent::FootForce ff;
        ff.force_n = foot_pose.linear().transpose() * s.force;
        ff.centre_m = foot_pose.inverse() * centre_world;
        slot = ff;
      }
    }
  }

  // --- collision --------------------------------------------------------------------------

  static void NearCallback(void* data, dGeomID o1, dGeomID o2) {
    auto* self = static_cast<Impl*>(data);
    if (dGeomIsSpace(o1) || dGeomIsSpace(o2)) {
      // A robot space against another geom or robot space; never a space with itself, so a
      // robot never collides with itself (SimSpark: inner collision disabled).
      dSpaceCollide2(o1, o2, data, &NearCallback);
      return;
    }
    self->Collide(o1, o2);
  }

  const ContactSurface& SurfaceFor(const GeomTag& a, const GeomTag& b) const {
    auto is = [&](GeomKind k) { return a.kind == k || b.kind == k; };
    if (is(GeomKind::kBall)) {
      if (is(GeomKind::kGround)) return profile.ball_ground;
      if (is(GeomKind::kStatic)) return profile.ball_static;
      return profile.ball_robot;
    }
    if (a.kind == GeomKind::kRobotPart && b.kind == GeomKind::kRobotPart)
      return profile.robot_robot;
    if (is(GeomKind::kGround)) {
      const GeomTag& robot = a.kind == GeomKind::kRobotPart ? a : b;
      return robot.foot >= 0 ? profile.foot_ground : profile.robot_ground;
    }
    return profile.robot_static;
  }

  void Collide(dGeomID o1, dGeomID o2) {
    const dBodyID b1 = dGeomGetBody(o1), b2 = dGeomGetBody(o2);
    if (!b1 && !b2) return;  // static against static
    if (b1 && b2 && dAreConnectedExcluding(b1, b2, dJointTypeContact)) return;
    const auto* t1 = static_cast<const GeomTag*>(dGeomGetData(o1));
    const auto* t2 = static_cast<const GeomTag*>(dGeomGetData(o2));
    HOLOWALK_CHECK(t1 && t2, "untagged geom in the collision callback");
    if (t1->kind == GeomKind::kRobotPart && t2->kind == GeomKind::kRobotPart &&
        t1->robot == t2->robot) {
      return;  // never reached (separate spaces); kept as a guard
    }
    const ContactSurface& surface = SurfaceFor(*t1, *t2);
    constexpr int kMaxPoints = 4;
    dContact contact[kMaxPoints];
    const int found = dCollide(o1, o2, kMaxPoints, &contact[0].geom, sizeof(dContact));
    if (found <= 0) return;
    int n = found;
    if (surface.max_contacts < n) {
      // Keep the deepest points (stable order for equal depths: deterministic).
      std::stable_sort(contact, contact + n, [](const dContact& x, const dContact& y) {
        return x.geom.depth > y.geom.depth;
      });
      n = surface.max_contacts;
    }

    const bool robot_robot = t1->kind == GeomKind::kRobotPart && t2->kind == GeomKind::kRobotPart;
    if (robot_robot) touching.insert(std::minmax(t1->robot, t2->robot));
    if (t1->kind == GeomKind::kBall && t2->kind == GeomKind::kRobotPart)
      ball_touchers_set.insert(t2->robot);
    if (t2->kind == GeomKind::kBall && t1->kind == GeomKind::kRobotPart)
      ball_touchers_set.insert(t1->robot);

    for (int i = 0; i < n; ++i) {
      dContact& c = contact[i];
      c.surface.mode = dContactSoftERP;
      c.surface.mu = dInfinity;
      c.surface.soft_erp = surface.soft_erp;
      if (surface.soft_cfm > 0) {
        c.surface.mode |= dContactSoftCFM;
        c.surface.soft_cfm = surface.soft_cfm;
      }
      if (surface.slip > 0) {
        c.surface.mode |= dContactSlip1 | dContactSlip2;
        c.surface.slip1 = c.surface.slip2 = surface.slip;
      }
      if (surface.bounce > 0) {
        c.surface.mode |= dContactBounce;
        c.surface.bounce = surface.bounce;
        c.surface.bounce_vel = surface.bounce_min_vel_m_s;
      }
      const Eigen::Vector3d pos = ToEigen(c.geom.pos);
      if (robot_robot && profile.split_robot_robot_contacts) {
        // One contact per body against the static world; the second gets the negated normal
        // (ODE's normal points into geom 1's body).
        AddContact(c, b1, t1, pos);
        dContact c2 = c;
        for (int k = 0; k < 3; ++k) c2.geom.normal[k] = -c.geom.normal[k];
        AddContact(c2, b2, t2, pos);
        continue;
      }
      const dJointID j = dJointCreateContact(ode.world(), ode.contact_group(), &c);
      dJointAttach(j, b1, b2);
      RecordFoot(j, t1, true, pos);
      RecordFoot(j, t2, false, pos);
    }
  }

  // A split contact: `body` against the static world (the other robot held still this step).
  void AddContact(const dContact& c, dBodyID body, const GeomTag* tag, const Eigen::Vector3d& pos) {
    const dJointID j = dJointCreateContact(ode.world(), ode.contact_group(), &c);
    dJointAttach(j, body, nullptr);
    RecordFoot(j, tag, true, pos);
  }

  void RecordFoot(dJointID j, const GeomTag* tag, bool is_body1, const Eigen::Vector3d& pos) {
    if (tag->kind != GeomKind::kRobotPart || tag->foot < 0) return;
    dJointFeedback* fb = dJointGetFeedback(j);
    if (!fb) {
      feedback.emplace_back();
      fb = &feedback.back();
      dJointSetFeedback(j, fb);
    }
    foot_contacts.push_back(FootContact{tag->robot, tag->foot, is_body1, pos, fb});
  }

  // --- stepping ---------------------------------------------------------------------------

  void ApplyForces() {
    auto drag = [](dBodyID b, double lin, double ang) {
      if (!dBodyIsEnabled(b)) return;
      const dReal* v = dBodyGetLinearVel(b);
      const dReal* w = dBodyGetAngularVel(b);
      dBodyAddForce(b, -lin * v[0], -lin * v[1], -lin * v[2]);
      dBodyAddTorque(b, -ang * w[0], -ang * w[1], -ang * w[2]);
    };
    for (Robot& r : robots) {
      for (const BodyId id : r.body.bodies) {
        drag(ode.body(id), profile.robot_linear_drag, profile.robot_angular_drag);
      }
      if (r.external_force_n.squaredNorm() > 0) {
        const dBodyID torso = TorsoBody(r);
        dBodyEnable(torso);
        dBodyAddForce(torso, r.external_force_n.x(), r.external_force_n.y(),
                      r.external_force_n.z());
      }
    }
    drag(ode.body(ball), field.ball_linear_drag, field.ball_angular_drag);
  }

  // SimSpark samples the accelerometer in PrePhysicsUpdate: (v - v_prev)/dt - g, torso frame.
  void SampleAccelerometers() {
    for (Robot& r : robots) {
      const dBodyID torso = TorsoBody(r);
      const Eigen::Vector3d v = ToEigen(dBodyGetLinearVel(torso));
      const Eigen::Vector3d a = (v - r.previous_torso_velocity) / profile.step_s -
                                Eigen::Vector3d(0, 0, -profile.gravity_m_s2);
      r.accel_m_s2 = BodyPose(torso).linear().transpose() * a;
      r.previous_torso_velocity = v;
    }
  }

  // Every body finite and within the explosion limits; `with_forces` also checks the force
  // accumulators (before a step: a NaN force or velocity would trip ODE's own assertions).
  void CheckBodies(bool with_forces) {
    for (int i = 0; i < ode.num_bodies(); ++i) {
      const dBodyID b = ode.body(BodyId{i});
      const Eigen::Vector3d p = ToEigen(dBodyGetPosition(b));
      const Eigen::Vector3d v = ToEigen(dBodyGetLinearVel(b));
      const Eigen::Vector3d w = ToEigen(dBodyGetAngularVel(b));
      const Eigen::Vector3d f = ToEigen(dBodyGetForce(b));
      const Eigen::Vector3d tq = ToEigen(dBodyGetTorque(b));
      const dReal* q = dBodyGetQuaternion(b);
      const bool finite = p.allFinite() && v.allFinite() && w.allFinite() && std::isfinite(q[0]) &&
                          std::isfinite(q[1]) && std::isfinite(q[2]) && std::isfinite(q[3]) &&
                          (!with_forces || (f.allFinite() && tq.allFinite()));
      std::string what;
      if (!finite) {
        what = fmt::format(
            "is not finite (position ({}, {}, {}), velocity ({}, {}, {}), angular "
            "velocity ({}, {}, {}), force ({}, {}, {}))",
            p.x(), p.y(), p.z(), v.x(), v.y(), v.z(), w.x(), w.y(), w.z(), f.x(), f.y(), f.z());
      } else if (p.cwiseAbs().maxCoeff() > profile.max_abs_position_m) {
        what = fmt::format("is at ({:.4g}, {:.4g}, {:.4g}) m, beyond {} m", p.x(), p.y(), p.z(),
                           profile.max_abs_position_m);
      } else if (v.norm() > profile.max_linear_speed_m_s) {
        what = fmt::format("moves at {:.4g} m/s, above {} m/s", v.norm(),
                           profile.max_linear_speed_m_s);
      } else if (w.norm() > profile.max_angular_speed_rad_s) {
        what = fmt::format("spins at {:.4g} rad/s, above {} rad/s", w.norm(),
                           profile.max_angular_speed_rad_s);
      } else {
        continue;
      }
      failed = true;
      failure = fmt::format(
          "physics failure at t = {:.2f} s (step {}, profile {}, seed {}): body `{}` {}; the "
          "simulation exploded and the run ends here",
          time_s(), steps, ProfileName(profile.kind), seed, ode.name(BodyId{i}), what);
      throw core::Error(core::ErrorKind::kPhysics, failure);
    }
  }

  void Step() {
    if (failed) throw core::Error(core::ErrorKind::kPhysics, failure);
    SampleAccelerometers();
    ApplyForces();
    feedback.clear();
    foot_contacts.clear();
    touching.clear();
    ball_touchers_set.clear();
    try {
      CheckBodies(true);
      dSpaceCollide(ode.space(), this, &NearCallback);
      dWorldStep(ode.world(), profile.step_s);
    } catch (const core::Error& e) {
      dJointGroupEmpty(ode.contact_group());
      if (failed) throw;   // named by CheckBodies
      CheckBodies(false);  // ODE itself gave up: name a broken body if there is one
      failed = true;
      failure = fmt::format("physics failure at t = {:.2f} s (step {}, profile {}, seed {}): {}",
                            time_s(), steps, ProfileName(profile.kind), seed, e.what());
      throw core::Error(core::ErrorKind::kPhysics, failure);
    }
    ++steps;
    CheckBodies(false);
    ComputeFootForces();
    dJointGroupEmpty(ode.contact_group());

    robot_contacts.clear();
    for (const auto& [a, b] : touching) robot_contacts.emplace_back(RobotId{a}, RobotId{b});
    ball_touchers.clear();
    for (const int r : ball_touchers_set) ball_touchers.push_back(RobotId{r});
    if (!ball_touchers.empty()) {
      // Several in one step: the lowest index is recorded (deterministic).
      last_touch = BallTouch{ball_touchers.front(), time_s()};
    }
    for (Robot& r : robots) UpdateReadings(r, true);
  }

  void PlaceRigidly(Robot& r, const Eigen::Isometry3d& new_torso) {
    const Eigen::Isometry3d old_torso_inv = BodyPose(TorsoBody(r)).inverse();
    for (const BodyId id : r.body.bodies) {
      const dBodyID b = ode.body(id);
      SetBodyPose(b, new_torso * (old_torso_inv * BodyPose(b)));
      dBodySetLinearVel(b, 0, 0, 0);
      dBodySetAngularVel(b, 0, 0, 0);
      dBodyEnable(b);
    }
    ResetAccel(r);
    UpdateReadings(r, false);
  }
};

World::World(const FieldModel& field, PhysicsProfileKind profile, uint64_t seed)
    : impl_(std::make_unique<Impl>(field, Profile(profile), seed)) {}

World::World(const FieldModel& field, const PhysicsProfile& profile, uint64_t seed)
    : impl_(std::make_unique<Impl>(field, profile, seed)) {}

World::~World() = default;

const FieldModel& World::field() const { return impl_->field; }
const PhysicsProfile& World::profile() const { return impl_->profile; }
uint64_t World::seed() const { return impl_->seed; }
double World::time_s() const { return impl_->time_s(); }
int64_t World::steps() const { return impl_->steps; }

RobotId World::AddRobot(agent::Side side, int unum, const RobotPose& pose) {
  for (const Robot& r : impl_->robots) {
    if (r.side == side && r.unum == unum) {
      throw core::UsageError(
          "robot {} #{} is already in the world; each (side, uniform number) "
          "is added once",
          SideName(side), unum);
    }
  }
  if (!pose.torso_position_m.allFinite() || !std::isfinite(pose.heading_rad)) {
    throw core::UsageError("robot {} #{}: pose is not finite", SideName(side), unum);
  }
  const int index = static_cast<int>(impl_->robots.size());
  Robot r;
  r.side = side;
  r.unum = unum;
  r.name = fmt::format("{}#{}", SideName(side), unum);
  r.body = BuildRobot(impl_->ode, impl_->profile, index, r.name, TorsoPoseFrom(pose), impl_->tags);
  for (const BodyId id : r.body.bodies) {
    dMass m;
    dBodyGetMass(impl_->ode.body(id), &m);
    r.mass_kg += m.mass;
  }
  impl_->robots.push_back(std::move(r));
  Robot& added = impl_->robots.back();
  impl_->ResetAccel(added);
  impl_->UpdateReadings(added, false);
  return RobotId{index};
}

int World::num_robots() const { return static_cast<int>(impl_->robots.size()); }

std::optional<RobotId> World::FindRobot(agent::Side side, int unum) const {
  for (size_t i = 0; i < impl_->robots.size(); ++i) {
    if (impl_->robots[i].side == side && impl_->robots[i].unum == unum)
      return RobotId{static_cast<int>(i)};
  }
  return std::nullopt;
}
agent::Side World::side(RobotId robot) const { return impl_->R(robot).side; }
int World::unum(RobotId robot) const { return impl_->R(robot).unum; }

void World::SetJointVelocity(RobotId robot, agent::Joint joint, double velocity_rad_s) {
  Robot& r = impl_->R(robot);
  const double v =
      std::isfinite(velocity_rad_s)
          ? std::clamp(velocity_rad_s, -agent::kMaxJointSpeedRadS, agent::kMaxJointSpeedRadS)
          : 0.0;
  const int j = agent::Index(joint);
  r.commands[j] = v;
  const JointDof& dof = r.body.dofs[j];
  SetDofVelocity(dof, v);
  // SimSpark's HingeEffector: a nonzero command re-enables body1 (the child).
  if (v != 0.0) dBodyEnable(dJointGetBody(dof.joint, dof.universal ? 1 : 0));
}

void World::SetJointVelocities(RobotId robot, const agent::JointArray<double>& velocity_rad_s) {
  for (int j = 0; j < agent::kNumJoints; ++j) {
    SetJointVelocity(robot, static_cast<agent::Joint>(j), velocity_rad_s[j]);
  }
}

const agent::JointArray<double>& World::JointVelocityCommands(RobotId robot) const {
  return impl_->R(robot).commands;
}

const RobotReadings& World::Readings(RobotId robot) const { return impl_->R(robot).readings; }

void World::Beam(RobotId robot, double x_m, double y_m, double heading_rad) {
  MoveRobot(robot, RobotPose{Eigen::Vector3d(x_m, y_m, RobotPose::kBeamTorsoHeightM), heading_rad});
}

void World::MoveRobot(RobotId robot, const RobotPose& pose) {
  Robot& r = impl_->R(robot);
  impl_->PlaceRigidly(r, TorsoPoseFrom(pose));
}

void World::TranslateRobot(RobotId robot, const Eigen::Vector3d& translation_m) {
  Robot& r = impl_->R(robot);
  Eigen::Isometry3d torso = BodyPose(impl_->TorsoBody(r));
  torso.translation() += translation_m;
  impl_->PlaceRigidly(r, torso);
}

void World::SetExternalForce(RobotId robot, const Eigen::Vector3d& force_n) {
  impl_->R(robot).external_force_n = force_n;
}

double World::RobotMassKg(RobotId robot) const { return impl_->R(robot).mass_kg; }

BallState World::Ball() const {
  const dBodyID b = impl_->ode.body(impl_->ball);
  return BallState{ToEigen(dBodyGetPosition(b)), ToEigen(dBodyGetLinearVel(b)),
                   ToEigen(dBodyGetAngularVel(b))};
}

void World::SetBall(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_s) {
  const dBodyID b = impl_->ode.body(impl_->ball);
  dBodySetPosition(b, position_m.x(), position_m.y(), position_m.z());
  dBodySetLinearVel(b, velocity_m_s.x(), velocity_m_s.y(), velocity_m_s.z());
  dBodySetAngularVel(b, 0, 0, 0);
  dBodyEnable(b);
}

void World::AddBallImpulse(const Eigen::Vector3d& impulse_n_s) {
  const dBodyID b = impl_->ode.body(impl_->ball);
  const Eigen::Vector3d v = ToEigen(dBodyGetLinearVel(b)) + impulse_n_s / impl_->field.ball_mass_kg;
  dBodySetLinearVel(b, v.x(), v.y(), v.z());
  dBodyEnable(b);
}

std::optional<BallTouch> World::LastBallTouch() const { return impl_->last_touch; }
const std::vector<RobotId>& World::BallTouchers() const { return impl_->ball_touchers; }

const std::vector<std::pair<RobotId, RobotId>>& World::RobotContacts() const {
  return impl_->robot_contacts;
}

void World::Step() { impl_->Step(); }

uint64_t World::StateHash() const {
  core::Hasher h;
  h.Add(static_cast<uint64_t>(impl_->steps));
  for (int i = 0; i < impl_->ode.num_bodies(); ++i) {
    const dBodyID b = impl_->ode.body(BodyId{i});
    for (const dReal* v : {dBodyGetPosition(b), dBodyGetLinearVel(b), dBodyGetAngularVel(b)}) {
      for (int k = 0; k < 3; ++k) h.Add(static_cast<double>(v[k]));
    }
    const dReal* q = dBodyGetQuaternion(b);
    for (int k = 0; k < 4; ++k) h.Add(static_cast<double>(q[k]));
  }
  for (const Robot& r : impl_->robots) {
    for (const double c : r.commands) h.Add(c);
  }
  return h.digest();
}

int64_t World::ode_message_count() const {
  return OdeWorld::MessageCount() - impl_->messages_at_start;
}

double TorsoUprightness(const RobotReadings& readings) {
  return readings.torso_pose.linear()(2, 2);
}

bool IsFallen(double torso_height_m, double uprightness) {
  return torso_height_m < kFallenTorsoHeightM || uprightness < kFallenUprightness;
}

bool IsFallen(const RobotReadings& readings) {
  return IsFallen(readings.torso_pose.translation().z(), TorsoUprightness(readings));
}

}  // namespace referee
