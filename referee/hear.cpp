#include "referee/hear.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace referee {

std::optional<std::string> SayProblem(const HearConfig& config, std::string_view message) {
  if (message.empty()) return std::string("say message is empty; give 1 to 20 characters");
  if (static_cast<int>(message.size()) > config.max_message_chars) {
    return fmt::format("say message `{}` has {} characters; at most {} are accepted", message,
                       message.size(), config.max_message_chars);
  }
  for (const char c : message) {
    const auto code = static_cast<unsigned char>(c);
    if (c == ' ' || c == '(' || c == ')' || code < 0x21 || code > 0x7e) {
      return fmt::format(
          "say message `{}` contains character code {:#04x}; accepted: printable ASCII "
          "0x21-0x7E except '(' and ')'",
          message, code);
    }
  }
  return std::nullopt;
}

HearState InitialHearState(const HearConfig& config) {
  HearState state;
  state.mate_capacity = config.capacity_max;
  state.opponent_capacity = config.capacity_max;
  return state;
}

double HearDirectionDeg(agent::Side listener_side, const Eigen::Vector3d& listener_m,
                        const Eigen::Vector3d& speaker_m) {
  Eigen::Vector3d relative = speaker_m - listener_m;
  if (listener_side == agent::Side::kRight) {  // SoccerBase::FlipView for the right team
    relative.x() = -relative.x();
    relative.y() = -relative.y();
  }
  return std::atan2(relative.y(), relative.x()) * 180.0 / std::numbers::pi;
}

void Broadcast(const HearConfig& config, const HearBody& speaker, std::string_view message,
               const std::vector<HearBody>& robots, std::vector<HearState>& states) {
  if (SayProblem(config, message)) return;
  for (size_t i = 0; i < robots.size() && i < states.size(); ++i) {
    const HearBody& listener = robots[i];
    HearState& state = states[i];
    const bool mate = listener.side == speaker.side;
    if (mate && listener.unum == speaker.unum) {
      state.self_message = std::string(message);
      continue;
    }
    if ((listener.torso_position_m - speaker.torso_position_m).norm() > config.range_m) continue;
    int& capacity = mate ? state.mate_capacity : state.opponent_capacity;
    if (capacity < config.capacity_cost) continue;
    capacity -= config.capacity_cost;
    const double direction =
        HearDirectionDeg(listener.side, listener.torso_position_m, speaker.torso_position_m);
    if (mate) {
      state.mate_message = std::string(message);
      state.mate_direction_deg = direction;
    } else {
      state.opponent_message = std::string(message);
      state.opponent_direction_deg = direction;
    }
  }
}

std::vector<agent::HeardMessage> CollectHeard(const HearConfig& config, HearState& state,
                                              double game_time_s) {
  std::vector<agent::HeardMessage> heard;
  if (state.self_message) {
    heard.push_back({game_time_s, true, 0.0, *state.self_message});
    state.self_message.reset();
  }
  // GetMessage regains capacity before looking for a message, for mates then opponents.
  if (state.mate_capacity < config.capacity_max) state.mate_capacity += config.capacity_gain;
  if (state.mate_message) {
    heard.push_back({game_time_s, false, state.mate_direction_deg, *state.mate_message});
    state.mate_message.reset();
  }
  if (state.opponent_capacity < config.capacity_max) {
    state.opponent_capacity += config.capacity_gain;
  }
  if (state.opponent_message) {
    heard.push_back({game_time_s, false, state.opponent_direction_deg, *state.opponent_message});
    state.opponent_message.reset();
  }
  return heard;
}

}  // namespace referee
