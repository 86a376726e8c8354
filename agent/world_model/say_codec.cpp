#include "agent/world_model/say_codec.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/hash.h"

namespace agent::world_model {

namespace {

constexpr std::string_view kAlphabet =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";
constexpr uint64_t kTag = 5;
constexpr int kPayloadBits = 88;
constexpr int kTotalBits = kSayMessageChars * 6;  // 108
constexpr double kPi = std::numbers::pi;

/// A bit string of up to 128 bits, most significant first.
struct Bits {
  std::array<uint8_t, 16> bytes{};
  int size = 0;

  void Put(uint64_t value, int width) {
    for (int i = width - 1; i >= 0; --i) {
      if ((value >> i) & 1u) bytes[static_cast<size_t>(size / 8)] |= uint8_t(0x80u >> (size % 8));
      ++size;
    }
  }
  uint64_t Get(int& at, int width) const {
    uint64_t v = 0;
    for (int i = 0; i < width; ++i, ++at) {
      v = (v << 1) | ((bytes[static_cast<size_t>(at / 8)] >> (7 - at % 8)) & 1u);
    }
    return v;
  }
};

uint64_t Quantise(double value, double lo, double step, int width) {
  const double max = static_cast<double>((uint64_t{1} << width) - 1);
  const double q = std::round((value - lo) / step);
  return static_cast<uint64_t>(std::clamp(std::isfinite(q) ? q : 0.0, 0.0, max));
}

double Dequantise(uint64_t q, double lo, double step) { return lo + static_cast<double>(q) * step; }

uint16_t Check(const Bits& payload, uint16_t team_key) {
  const std::string_view bytes(reinterpret_cast<const char*>(payload.bytes.data()),
                               static_cast<size_t>(kPayloadBits / 8));
  const uint64_t h = core::Fnv1a64(bytes, core::kFnvOffset ^ team_key);
  return static_cast<uint16_t>(h ^ (h >> 16) ^ (h >> 32) ^ (h >> 48));
}

constexpr double kPosLo = -20.48, kPosStep = 0.01;
constexpr double kVelLo = -6.4, kVelStep = 0.1;
constexpr double kHeadingStep = 2 * kPi / 128;
constexpr uint64_t kNoBall = 255;

}  // namespace

uint16_t SayTeamKey(std::string_view team_name) {
  const uint64_t h = core::Fnv1a64(team_name);
  return static_cast<uint16_t>(h ^ (h >> 16) ^ (h >> 32) ^ (h >> 48));
}

bool IsSayCharacter(char c) { return c > 0x20 && c <= 0x7e && c != '(' && c != ')'; }

std::string EncodeSay(const SayMessage& m, uint16_t team_key) {
  Bits bits;
  bits.Put(kTag, 3);
  bits.Put(static_cast<uint64_t>(std::clamp(m.unum, 0, 15)), 4);
  bits.Put(Quantise(m.position_m.x(), kPosLo, kPosStep, 12), 12);
  bits.Put(Quantise(m.position_m.y(), kPosLo, kPosStep, 12), 12);
  double heading = std::fmod(m.heading_rad, 2 * kPi);
  if (heading < 0) heading += 2 * kPi;
  bits.Put(static_cast<uint64_t>(std::lround(heading / kHeadingStep)) % 128, 7);
  bits.Put(Quantise(m.confidence, 0.0, 1.0 / 7.0, 3), 3);
  bits.Put(m.fallen ? 1 : 0, 1);
  bits.Put(
      m.has_ball ? std::min<uint64_t>(Quantise(m.ball_age_s, 0.0, 0.1, 8), kNoBall - 1) : kNoBall,
      8);
  bits.Put(Quantise(m.ball_position_m.x(), kPosLo, kPosStep, 12), 12);
  bits.Put(Quantise(m.ball_position_m.y(), kPosLo, kPosStep, 12), 12);
  bits.Put(Quantise(m.ball_velocity_m_s.x(), kVelLo, kVelStep, 7), 7);
  bits.Put(Quantise(m.ball_velocity_m_s.y(), kVelLo, kVelStep, 7), 7);
  bits.Put(Check(bits, team_key), 16);
  bits.Put(0, kTotalBits - bits.size);
  std::string out;
  int at = 0;
  for (int i = 0; i < kSayMessageChars; ++i) out.push_back(kAlphabet[bits.Get(at, 6)]);
  return out;
}

std::optional<SayMessage> DecodeSay(std::string_view text, uint16_t team_key) {
  if (text.size() != static_cast<size_t>(kSayMessageChars)) return std::nullopt;
  Bits bits;
  for (const char c : text) {
    const size_t index = kAlphabet.find(c);
    if (index == std::string_view::npos) return std::nullopt;
    bits.Put(index, 6);
  }
  int at = 0;
  if (bits.Get(at, 3) != kTag) return std::nullopt;
  SayMessage m;
  m.unum = static_cast<int>(bits.Get(at, 4));
  m.position_m.x() = Dequantise(bits.Get(at, 12), kPosLo, kPosStep);
  m.position_m.y() = Dequantise(bits.Get(at, 12), kPosLo, kPosStep);
  const double heading = static_cast<double>(bits.Get(at, 7)) * kHeadingStep;
  m.heading_rad = heading >= kPi ? heading - 2 * kPi : heading;
  m.confidence = Dequantise(bits.Get(at, 3), 0.0, 1.0 / 7.0);
  m.fallen = bits.Get(at, 1) != 0;
  const uint64_t age = bits.Get(at, 8);
  m.has_ball = age != kNoBall;
  m.ball_age_s = m.has_ball ? Dequantise(age, 0.0, 0.1) : 0.0;
  m.ball_position_m.x() = Dequantise(bits.Get(at, 12), kPosLo, kPosStep);
  m.ball_position_m.y() = Dequantise(bits.Get(at, 12), kPosLo, kPosStep);
  m.ball_velocity_m_s.x() = Dequantise(bits.Get(at, 7), kVelLo, kVelStep);
  m.ball_velocity_m_s.y() = Dequantise(bits.Get(at, 7), kVelLo, kVelStep);
  Bits payload;
  int copy_at = 0;
  payload.Put(bits.Get(copy_at, kPayloadBits - 64), kPayloadBits - 64);
  payload.Put(bits.Get(copy_at, 64), 64);
  const uint64_t check = bits.Get(at, 16);
  if (check != Check(payload, team_key)) return std::nullopt;
  if (bits.Get(at, kTotalBits - at) != 0) return std::nullopt;
  if (m.unum < 1 || m.unum > kMaxUnum) return std::nullopt;
  if (!m.has_ball) {
    m.ball_position_m.setZero();
    m.ball_velocity_m_s.setZero();
  }
  return m;
}

bool IsSayTurn(double time_s, int unum, int team_size) {
  if (team_size < 1 || unum < 1 || unum > team_size) return false;
  const long cycle = std::lround(time_s / 0.02);
  return cycle % 2 == 0 && (cycle / 2) % team_size == unum - 1;
}

}  // namespace agent::world_model
