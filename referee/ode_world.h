#pragma once
// The one owner of ODE handles (internal to referee/: nothing outside this folder sees ODE).
// Initialises ODE once per process (dInitODE2), installs message/error/debug handlers so ODE
// never aborts the process, and owns one dynamics world, its top collision space and the
// contact joint group. Bodies are registered with a name and addressed by a typed BodyId.

#include <ode/ode.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "referee/physics_profile.h"

namespace referee {

struct BodyId {
  int index = -1;
  friend bool operator==(BodyId, BodyId) = default;
};

class OdeWorld {
 public:
  explicit OdeWorld(const PhysicsProfile& profile);
  ~OdeWorld();
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;

  dWorldID world() const { return world_; }
  dSpaceID space() const { return space_; }
  dJointGroupID contact_group() const { return contacts_; }

  /// Creates a body registered under `name` (for failure messages and hashing order).
  BodyId CreateBody(const std::string& name);
  dBodyID body(BodyId id) const { return bodies_[static_cast<size_t>(id.index)]; }
  const std::string& name(BodyId id) const { return names_[static_cast<size_t>(id.index)]; }
  int num_bodies() const { return static_cast<int>(bodies_.size()); }

  /// Number of ODE messages seen by this process so far (warnings, never fatal).
  static int64_t MessageCount();
  /// The last ODE message text (empty if none).
  static std::string LastMessage();

 private:
  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  std::vector<dBodyID> bodies_;
  std::vector<std::string> names_;
};

// Small conversions between ODE arrays and Eigen.
inline Eigen::Vector3d ToEigen(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
Eigen::Isometry3d BodyPose(dBodyID body);
void SetBodyPose(dBodyID body, const Eigen::Isometry3d& pose);

}  // namespace referee
