#include "league/schedule.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/random.h"

namespace league {

std::vector<Pairing> MakePairings(const LeagueConfig& config) {
  std::vector<Pairing> pairings;
  const int pairs = config.games_per_pairing / 2;
  const auto add = [&](const std::string& a, const std::string& b, int count) {
    pairings.push_back(Pairing{static_cast<int>(pairings.size()), a, b, count});
  };
  const auto& agents = config.agents;
  if (config.format == kFormatGauntlet) {
    for (const auto& other : agents) {
      if (other != config.challenger) add(config.challenger, other, pairs);
    }
  } else {
    for (std::size_t i = 0; i < agents.size(); ++i) {
      for (std::size_t j = i + 1; j < agents.size(); ++j) add(agents[i], agents[j], pairs);
    }
  }
  if (config.self_play) {
    // Both games of a self-play pair with one seed would be identical, so self-play plays
    // games_per_pairing single games on distinct seeds, two per round like the other pairings.
    for (const auto& agent : agents) add(agent, agent, pairs);
  }
  return pairings;
}

std::uint64_t PairSeed(std::uint64_t league_seed, const std::string& a, const std::string& b,
                       int pair_index) {
  const auto& first = std::min(a, b);
  const auto& second = std::max(a, b);
  const std::uint64_t pairing_seed =
      core::DeriveSeed(league_seed, fmt::format("league/pairing/{}/{}", first, second));
  return core::DeriveSeed(pairing_seed, static_cast<std::uint64_t>(pair_index)) & kSeedMask;
}

std::vector<ScheduledGame> MakeSchedule(const LeagueConfig& config) {
  const std::vector<Pairing> pairings = MakePairings(config);
  int max_pairs = 0;
  for (const auto& p : pairings) max_pairs = std::max(max_pairs, p.pairs);
  std::vector<ScheduledGame> games;
  for (int k = 0; k < max_pairs; ++k) {
    for (const auto& p : pairings) {
      if (k >= p.pairs) continue;
      for (int g = 0; g < 2; ++g) {
        ScheduledGame game;
        game.game_id = static_cast<std::int64_t>(games.size());
        game.pairing = p.index;
        if (p.self_play()) {
          // Two single games on seeds of their own: pair indices 2k and 2k + 1.
          game.pair_index = 2 * k + g;
          game.game_in_pair = 0;
        } else {
          game.pair_index = k;
          game.game_in_pair = g;
        }
        game.left = g == 0 ? p.a : p.b;
        game.right = g == 0 ? p.b : p.a;
        game.seed = PairSeed(config.seed, p.a, p.b, game.pair_index);
        games.push_back(std::move(game));
      }
    }
  }
  return games;
}

}  // namespace league
