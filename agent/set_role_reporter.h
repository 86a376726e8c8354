#pragma once
// An agent that can say which walk parameter set it uses now (replays record it per frame).
// Separate from agent::Agent so that agents without sets need not know of it:
//   if (auto* r = dynamic_cast<const agent::SetRoleReporter*>(mind)) role = r->SetRoleInUse();

namespace agent {

class SetRoleReporter {
 public:
  virtual ~SetRoleReporter() = default;
  /// The behavior::SetRole of the set in use, as an int; -1 when none.
  virtual int SetRoleInUse() const = 0;
};

}  // namespace agent
