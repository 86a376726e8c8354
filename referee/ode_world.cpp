#include "referee/ode_world.h"

#include <atomic>
#include <cstdarg>
#include <cstdio>
#include <mutex>

#include "core/error.h"

namespace referee {

namespace {

std::atomic<int64_t> g_message_count{0};
std::mutex g_last_message_mutex;
std::string g_last_message;

std::string Format(const char* msg, va_list ap) {
  char buffer[1024];
  std::vsnprintf(buffer, sizeof buffer, msg, ap);
  return buffer;
}

// Warnings (e.g. "LCP internal error"): counted and kept, never fatal.
void OnMessage(int errnum, const char* msg, va_list ap) {
  std::string text = Format(msg, ap);
  ++g_message_count;
  std::lock_guard<std::mutex> lock(g_last_message_mutex);
  g_last_message = "ODE message " + std::to_string(errnum) + ": " + text;
}

// ODE's error and debug handlers must not return into ODE; a physics failure ends the run.
void OnError(int errnum, const char* msg, va_list ap) {
  const std::string text = Format(msg, ap);
  throw core::Error(
      core::ErrorKind::kPhysics,
      fmt::format("ODE error {}: {} (the simulation is not recoverable)", errnum, text));
}

void InitOdeOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    dSetMessageHandler(&OnMessage);
    dSetErrorHandler(&OnError);
    dSetDebugHandler(&OnError);
    HOLOWALK_CHECK(dInitODE2(0) != 0, "dInitODE2 failed");
  });
  // Per-thread ODE data (collision caches); idempotent for a thread that already has it.
  dAllocateODEDataForThread(dAllocateMaskAll);
}

}  // namespace

OdeWorld::OdeWorld(const PhysicsProfile& profile) {
  InitOdeOnce();
  world_ = dWorldCreate();
  dWorldSetGravity(world_, 0, 0, -profile.gravity_m_s2);
  dWorldSetCFM(world_, profile.world_cfm);
  dWorldSetERP(world_, profile.world_erp);
  dWorldSetContactSurfaceLayer(world_, profile.contact_surface_layer_m);
  // ODE's default thresholds (0.01 linear, 0.01 angular, 10 steps) are what SimSpark used;
  // the flag is the default for new bodies, robots and the ball set theirs explicitly.
  dWorldSetAutoDisableFlag(world_, profile.auto_disable_robots ? 1 : 0);
  space_ = dHashSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);
}

OdeWorld::~OdeWorld() {
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(space_);  // cleanup mode: destroys the geoms and nested robot spaces
  dWorldDestroy(world_);  // destroys the bodies and joints
}

BodyId OdeWorld::CreateBody(const std::string& name) {
  bodies_.push_back(dBodyCreate(world_));
  names_.push_back(name);
  return BodyId{static_cast<int>(bodies_.size()) - 1};
}

int64_t OdeWorld::MessageCount() { return g_message_count.load(); }

std::string OdeWorld::LastMessage() {
  std::lock_guard<std::mutex> lock(g_last_message_mutex);
  return g_last_message;
}

Eigen::Isometry3d BodyPose(dBodyID body) {
  const dReal* p = dBodyGetPosition(body);
  const dReal* q = dBodyGetQuaternion(body);  // w, x, y, z
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  pose.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return pose;
}

void SetBodyPose(dBodyID body, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.rotation());
  const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
  dBodySetPosition(body, pose.translation().x(), pose.translation().y(), pose.translation().z());
  dBodySetQuaternion(body, dq);
}

}  // namespace referee
