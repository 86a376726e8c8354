#include "agent/behavior/roles.h"

#include <algorithm>
#include <limits>
#include <tuple>
#include <vector>

namespace agent::behavior {

Eigen::Vector2d TeammatePosition(const FieldGeometry& field, const RoleParams& params,
                                 const BehaviorView& view, int unum) {
  if (unum == view.unum) return view.self.position_m;
  const PlayerView& mate = view.teammates[static_cast<size_t>(unum - 1)];
  if (mate.known && mate.age_s <= params.teammate_max_age_s) return mate.position_m;
  return KickOffPose(field, unum, false).position_m;
}

RoleAssignment AssignRoles(const FieldGeometry& field, const RoleParams& params,
                           const BehaviorView& view, bool was_on_ball, bool own_half_only) {
  RoleAssignment out;
  const int n = std::clamp(params.team_size, 1, kMaxTeamSize);
  for (auto& r : out.roles) r = Role::kSupporter;
  std::array<Eigen::Vector2d, kMaxTeamSize> positions{};
  for (int u = 1; u <= n; ++u) positions[static_cast<size_t>(u - 1)] = TeammatePosition(field, params, view, u);

  // The on-ball player.
  if (view.ball.known) {
    const Eigen::Vector2d ball = view.ball.position_m;
    const bool goalie_may = field.InOwnPenaltyArea(ball, params.goalie_ball_margin_m);
    double best = std::numeric_limits<double>::infinity();
    for (int u = 1; u <= n; ++u) {
      if (u == 1 && !goalie_may) continue;
      double d = (positions[static_cast<size_t>(u - 1)] - ball).norm();
      if (u == view.unum) {
        if (view.fallen) continue;
        if (was_on_ball) d -= params.on_ball_hysteresis_m;
      } else {
        const PlayerView& mate = view.teammates[static_cast<size_t>(u - 1)];
        if (!mate.known || mate.age_s > params.teammate_max_age_s) continue;
        if (mate.fallen) d += params.fallen_penalty_m;
      }
      if (d < best) {  // ties: the lower unum (visited first)
        best = d;
        out.on_ball_unum = u;
      }
    }
  }
  out.roles[0] = Role::kGoalie;
  if (out.on_ball_unum > 0) out.roles[static_cast<size_t>(out.on_ball_unum - 1)] = Role::kOnBall;

  // Supporters: the first k roles by priority, assigned greedily by distance.
  std::vector<int> players;
  for (int u = 2; u <= n; ++u)
    if (u != out.on_ball_unum) players.push_back(u);
  const size_t k = std::min(players.size(), std::size(kSupportPriority));
  const Eigen::Vector2d ball = view.ball.known ? view.ball.position_m : Eigen::Vector2d::Zero();
  std::vector<std::tuple<double, int, int>> pairs;  // distance, unum, role index
  for (int u : players) {
    for (size_t r = 0; r < k; ++r) {
      const Eigen::Vector2d spot = RoleSpot(field, kSupportPriority[r], ball, own_half_only);
      pairs.emplace_back((positions[static_cast<size_t>(u - 1)] - spot).norm(), u,
                         static_cast<int>(r));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::array<bool, kMaxTeamSize> player_done{};
  std::array<bool, std::size(kSupportPriority)> role_done{};
  for (const auto& [d, u, r] : pairs) {
    if (player_done[static_cast<size_t>(u - 1)] || role_done[static_cast<size_t>(r)]) continue;
    player_done[static_cast<size_t>(u - 1)] = true;
    role_done[static_cast<size_t>(r)] = true;
    out.roles[static_cast<size_t>(u - 1)] = kSupportPriority[r];
  }
  return out;
}

}  // namespace agent::behavior
