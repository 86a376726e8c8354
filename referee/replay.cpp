#include "referee/replay.h"

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>

#include <fmt/format.h>

#include "agent/nao_model.h"
#include "core/error.h"

namespace referee {

namespace {

using Json = nlohmann::ordered_json;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr int kFrameColumns = 8;
constexpr int kRobotColumns = 3 + 4 + agent::kNumJoints + 2;

int32_t Q(double value, double step) {
  const double q = std::round(value / step);
  if (!std::isfinite(q) || std::abs(q) > 2.0e9)
    throw core::RuntimeError("replay: value {} cannot be quantised with step {}", value, step);
  return static_cast<int32_t>(q);
}

const char* SideKey(agent::Side side) { return side == agent::Side::kLeft ? "left" : "right"; }

agent::Side SideFrom(const std::string& key, std::string_view source) {
  if (key == "left") return agent::Side::kLeft;
  if (key == "right") return agent::Side::kRight;
  throw core::UsageError("replay {}: side `{}` is not left or right", source, key);
}

// --- values <-> columns --------------------------------------------------------------------

void AppendSample(const ReplayRobotSample& s, std::vector<int32_t>& row) {
  for (int k = 0; k < 3; ++k) row.push_back(Q(s.torso_m[k], kReplayPositionStepM));
  Eigen::Quaterniond q = s.torso_rotation.normalized();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // one sign: fewer jumps between frames
  for (const double c : {q.w(), q.x(), q.y(), q.z()}) row.push_back(Q(c, kReplayQuaternionStep));
  for (const double a : s.joint_rad) row.push_back(Q(a * kRadToDeg, kReplayJointStepDeg));
  row.push_back(s.fallen ? 1 : 0);
  row.push_back(s.set_role);
}

std::vector<int32_t> FrameRow(const ReplayFrame& f) {
  std::vector<int32_t> row;
  row.reserve(kFrameColumns + kRobotColumns * f.robots.size());
  row.push_back(Q(f.time_s, kReplayTimeStepS));
  row.push_back(Q(f.game_time_s, kReplayGameTimeStepS));
  row.push_back(static_cast<int32_t>(f.play_mode));
  row.push_back(f.score_left);
  row.push_back(f.score_right);
  for (int k = 0; k < 3; ++k) row.push_back(Q(f.ball_m[k], kReplayPositionStepM));
  for (const auto& s : f.robots) AppendSample(s, row);
  return row;
}

ReplayRobotSample SampleFrom(const int32_t* v) {
  ReplayRobotSample s;
  for (int k = 0; k < 3; ++k) s.torso_m[k] = v[k] * kReplayPositionStepM;
  s.torso_rotation = Eigen::Quaterniond(v[3] * kReplayQuaternionStep, v[4] * kReplayQuaternionStep,
                                        v[5] * kReplayQuaternionStep, v[6] * kReplayQuaternionStep);
  for (int j = 0; j < agent::kNumJoints; ++j)
    s.joint_rad[static_cast<size_t>(j)] = v[7 + j] * kReplayJointStepDeg / kRadToDeg;
  s.fallen = v[7 + agent::kNumJoints] != 0;
  s.set_role = v[8 + agent::kNumJoints];
  return s;
}

ReplayFrame FrameFrom(const std::vector<int32_t>& row, int num_robots) {
  ReplayFrame f;
  f.time_s = row[0] * kReplayTimeStepS;
  f.game_time_s = row[1] * kReplayGameTimeStepS;
  f.play_mode = static_cast<agent::PlayMode>(row[2]);
  f.score_left = row[3];
  f.score_right = row[4];
  for (int k = 0; k < 3; ++k) f.ball_m[k] = row[5 + k] * kReplayPositionStepM;
  for (int i = 0; i < num_robots; ++i)
    f.robots.push_back(SampleFrom(row.data() + kFrameColumns + i * kRobotColumns));
  return f;
}

// --- zigzag varints ------------------------------------------------------------------------

void PutVarint(std::vector<uint8_t>& out, int32_t delta) {
  uint32_t z = (static_cast<uint32_t>(delta) << 1) ^ static_cast<uint32_t>(delta >> 31);
  while (z >= 0x80) {
    out.push_back(static_cast<uint8_t>(z | 0x80));
    z >>= 7;
  }
  out.push_back(static_cast<uint8_t>(z));
}

bool GetVarint(const std::vector<uint8_t>& in, size_t& at, int32_t& delta) {
  uint32_t z = 0;
  for (int shift = 0; shift < 35; shift += 7) {
    if (at >= in.size()) return false;
    const uint8_t b = in[at++];
    z |= static_cast<uint32_t>(b & 0x7f) << shift;
    if (!(b & 0x80)) {
      delta = static_cast<int32_t>((z >> 1) ^ (~(z & 1) + 1));
      return true;
    }
  }
  return false;
}

// --- little-endian framing -----------------------------------------------------------------

void PutU32(std::vector<uint8_t>& out, uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<uint8_t>(v >> (8 * k)));
}

uint32_t GetU32(std::span<const uint8_t> bytes, size_t at) {
  uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= static_cast<uint32_t>(bytes[at + k]) << (8 * k);
  return v;
}

uint32_t Crc32(std::span<const uint8_t> bytes) {
  return static_cast<uint32_t>(
      crc32(0L, bytes.data(), static_cast<uInt>(bytes.size())));
}

// --- header --------------------------------------------------------------------------------

Json FieldJson(const Replay& r) {
  const auto& f = r.field;
  return Json{{"length_m", f.length_m},         {"width_m", f.width_m},
              {"goal_width_m", f.goal_width_m}, {"goal_depth_m", f.goal_depth_m},
              {"goal_height_m", f.goal_height_m}, {"penalty_depth_m", f.penalty_depth_m},
              {"penalty_half_width_m", f.drawn_penalty_half_width_m},
              {"centre_circle_radius_m", f.centre_circle_radius_m},
              {"ball_radius_m", r.ball_radius_m}};
}

Json Vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

const char* ShapeName(agent::Shape shape) {
  switch (shape) {
    case agent::Shape::kBox: return "box";
    case agent::Shape::kSphere: return "sphere";
    case agent::Shape::kCapsule: return "capsule";
  }
  return "box";
}

// The Nao model the frames are drawn with (agent/nao_model.h), so that a reader needs no copy.
Json ModelJson() {
  Json bodies = Json::array();
  for (const agent::BodySpec& b : agent::NaoBodies())
    bodies.push_back({{"name", b.name}, {"parent", static_cast<int>(b.parent)},
                      {"centre", Vec(b.centre_m)}, {"shape", ShapeName(b.shape)},
                      {"size", Vec(b.size_m)}, {"mass_kg", b.mass_kg}});
  Json joints = Json::array();
  for (const agent::JointSpec& j : agent::NaoJoints())
    joints.push_back({{"name", agent::kPerceptorNames[static_cast<size_t>(agent::Index(j.joint))]},
                      {"child", static_cast<int>(j.child)}, {"parent", static_cast<int>(j.parent)},
                      {"anchor", Vec(j.anchor_m)}, {"axis", Vec(j.axis)}});
  return Json{{"name", "nao-2011"}, {"bodies", bodies}, {"joints", joints}};
}

Json PlayModesJson() {
  Json modes = Json::array();
  for (int m = 0; m <= static_cast<int>(agent::PlayMode::kFreeKickRight); ++m)
    modes.push_back(agent::PlayModeName(static_cast<agent::PlayMode>(m)));
  return modes;
}

Json EventJson(const ReplayEvent& e) {
  Json j{{"t", e.time_s}, {"game_time", e.game_time_s}, {"kind", e.kind}};
  if (e.side) j["side"] = SideKey(*e.side);
  if (e.unum) j["unum"] = e.unum;
  if (!e.detail.empty()) j["detail"] = e.detail;
  return j;
}

Json HeaderJson(const Replay& r, size_t frame_count) {
  Json robots = Json::array();
  for (const auto& rb : r.robots)
    robots.push_back({{"side", SideKey(rb.side)}, {"unum", rb.unum}, {"team", rb.team},
                      {"agent", rb.agent}});
  Json events = Json::array();
  for (const auto& e : r.events) events.push_back(EventJson(e));
  return Json{{"format", "holowalk-replay"},
              {"version", kReplayVersion},
              {"kind", r.kind},
              {"hz", r.hz},
              {"title", r.title},
              {"frame_count", frame_count},
              {"quantisation",
               {{"time_s", kReplayTimeStepS}, {"game_time_s", kReplayGameTimeStepS},
                {"position_m", kReplayPositionStepM}, {"quaternion", kReplayQuaternionStep},
                {"joint_deg", kReplayJointStepDeg}}},
              {"columns", ReplayColumns(static_cast<int>(r.robots.size()))},
              {"field", FieldJson(r)},
              {"model", ModelJson()},
              {"play_modes", PlayModesJson()},
              {"robots", robots},
              {"events", events},
              {"info", r.info}};
}

[[noreturn]] void Bad(std::string_view source, const std::string& what) {
  throw core::UsageError("replay {}: {}", source, what);
}

template <typename T>
T Get(const Json& j, const char* key, std::string_view source) {
  if (!j.contains(key)) Bad(source, fmt::format("the header has no `{}`", key));
  try {
    return j.at(key).get<T>();
  } catch (const std::exception&) {
    Bad(source, fmt::format("the header's `{}` is not {}", key, j.at(key).dump()));
  }
}

void ReadHeader(const Json& h, Replay& r, std::string_view source) {
  r.kind = Get<std::string>(h, "kind", source);
  r.hz = Get<double>(h, "hz", source);
  r.title = h.value("title", "");
  const Json& f = h.at("field");
  r.field.length_m = Get<double>(f, "length_m", source);
  r.field.width_m = Get<double>(f, "width_m", source);
  r.field.goal_width_m = Get<double>(f, "goal_width_m", source);
  r.field.goal_depth_m = Get<double>(f, "goal_depth_m", source);
  r.field.goal_height_m = Get<double>(f, "goal_height_m", source);
  r.field.penalty_depth_m = Get<double>(f, "penalty_depth_m", source);
  r.field.drawn_penalty_half_width_m = Get<double>(f, "penalty_half_width_m", source);
  r.field.centre_circle_radius_m = Get<double>(f, "centre_circle_radius_m", source);
  r.ball_radius_m = Get<double>(f, "ball_radius_m", source);
  for (const Json& rb : h.at("robots"))
    r.robots.push_back({SideFrom(Get<std::string>(rb, "side", source), source),
                        Get<int>(rb, "unum", source), Get<std::string>(rb, "team", source),
                        Get<std::string>(rb, "agent", source)});
  for (const Json& e : h.at("events")) {
    ReplayEvent ev;
    ev.time_s = Get<double>(e, "t", source);
    ev.game_time_s = Get<double>(e, "game_time", source);
    ev.kind = Get<std::string>(e, "kind", source);
    if (e.contains("side")) ev.side = SideFrom(Get<std::string>(e, "side", source), source);
    ev.unum = e.value("unum", 0);
    ev.detail = e.value("detail", "");
    r.events.push_back(ev);
  }
  r.info = h.value("info", Json::object());
}

std::vector<uint8_t> Inflate(std::span<const uint8_t> in, size_t raw_size, std::string_view source) {
  std::vector<uint8_t> out(raw_size);
  uLongf size = static_cast<uLongf>(raw_size);
  const int rc = uncompress(out.data(), &size, in.data(), static_cast<uLong>(in.size()));
  if (rc != Z_OK || size != raw_size)
    Bad(source, fmt::format("the frame payload does not inflate to its stated {} bytes (zlib {})",
                            raw_size, rc));
  return out;
}

std::vector<uint8_t> Deflate(const std::vector<uint8_t>& in) {
  uLongf size = compressBound(static_cast<uLong>(in.size()));
  std::vector<uint8_t> out(size);
  const int rc = compress2(out.data(), &size, in.data(), static_cast<uLong>(in.size()), 6);
  if (rc != Z_OK) throw core::RuntimeError("replay: zlib compress2 failed ({})", rc);
  out.resize(size);
  return out;
}

}  // namespace

Eigen::Isometry3d ReplayRobotSample::TorsoPose() const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = torso_rotation.normalized().toRotationMatrix();
  pose.translation() = torso_m;
  return pose;
}

std::vector<std::string> ReplayColumns(int num_robots) {
  std::vector<std::string> c = {"time", "game_time", "play_mode", "score_left", "score_right",
                                "ball_x", "ball_y", "ball_z"};
  for (int i = 0; i < num_robots; ++i) {
    for (const char* k : {"x", "y", "z", "qw", "qx", "qy", "qz"}) c.push_back(fmt::format("r{}.{}", i, k));
    for (int j = 0; j < agent::kNumJoints; ++j)
      c.push_back(fmt::format("r{}.{}", i, agent::kPerceptorNames[static_cast<size_t>(j)]));
    c.push_back(fmt::format("r{}.fallen", i));
    c.push_back(fmt::format("r{}.set", i));
  }
  return c;
}

Replay Quantised(const Replay& replay) {
  Replay q = replay;
  const int n = static_cast<int>(replay.robots.size());
  for (auto& f : q.frames) f = FrameFrom(FrameRow(f), n);
  return q;
}

std::vector<uint8_t> EncodeReplay(const Replay& replay) {
  const size_t n = replay.robots.size();
  const size_t columns = kFrameColumns + kRobotColumns * n;
  std::vector<std::vector<int32_t>> rows;
  rows.reserve(replay.frames.size());
  for (const auto& f : replay.frames) {
    HOLOWALK_CHECK(f.robots.size() == n, "replay frame at {} s has {} robots, the replay {}",
                   f.time_s, f.robots.size(), n);
    rows.push_back(FrameRow(f));
  }
  std::vector<uint8_t> payload;
  payload.reserve(rows.size() * columns * 2);
  for (size_t c = 0; c < columns; ++c) {
    int32_t previous = 0;
    for (const auto& row : rows) {
      PutVarint(payload, static_cast<int32_t>(static_cast<uint32_t>(row[c]) -
                                              static_cast<uint32_t>(previous)));
      previous = row[c];
    }
  }
  const std::string header = HeaderJson(replay, rows.size()).dump();
  const std::vector<uint8_t> deflated = Deflate(payload);
  std::vector<uint8_t> out(kReplayMagic.begin(), kReplayMagic.end());
  PutU32(out, kReplayVersion);
  PutU32(out, static_cast<uint32_t>(header.size()));
  out.insert(out.end(), header.begin(), header.end());
  PutU32(out, static_cast<uint32_t>(payload.size()));
  PutU32(out, static_cast<uint32_t>(deflated.size()));
  out.insert(out.end(), deflated.begin(), deflated.end());
  PutU32(out, Crc32(out));
  return out;
}

Replay DecodeReplay(std::span<const uint8_t> bytes, std::string_view source) {
  const size_t magic = kReplayMagic.size();
  if (bytes.size() < magic || std::memcmp(bytes.data(), kReplayMagic.data(), magic) != 0)
    Bad(source, "not a holowalk replay (it does not start with HWREPLAY)");
  auto need = [&](size_t end, const char* what) {
    if (bytes.size() < end)
      Bad(source, fmt::format("truncated: {} bytes, {} needs {}", bytes.size(), what, end));
  };
  need(magic + 8, "the version and header length");
  const uint32_t version = GetU32(bytes, magic);
  if (version != kReplayVersion)
    Bad(source, fmt::format("format version {}; this build reads version {}", version,
                            kReplayVersion));
  const size_t header_size = GetU32(bytes, magic + 4);
  const size_t header_at = magic + 8;
  need(header_at + header_size + 8, "the header");
  const size_t payload_at = header_at + header_size + 8;
  const size_t raw_size = GetU32(bytes, header_at + header_size);
  const size_t deflated_size = GetU32(bytes, header_at + header_size + 4);
  need(payload_at + deflated_size + 4, "the frames");
  const size_t end = payload_at + deflated_size;
  if (bytes.size() != end + 4)
    Bad(source, fmt::format("{} bytes after the checksum", bytes.size() - end - 4));
  if (Crc32(bytes.first(end)) != GetU32(bytes, end))
    Bad(source, "checksum mismatch: the file is damaged");

  Json h;
  try {
    h = Json::parse(bytes.begin() + static_cast<ptrdiff_t>(header_at),
                    bytes.begin() + static_cast<ptrdiff_t>(header_at + header_size));
  } catch (const std::exception& e) {
    Bad(source, fmt::format("the header is not JSON: {}", e.what()));
  }
  if (h.value("format", "") != "holowalk-replay") Bad(source, "the header's format is not holowalk-replay");
  Replay r;
  ReadHeader(h, r, source);
  const auto frames = Get<size_t>(h, "frame_count", source);
  const size_t n = r.robots.size();
  const size_t columns = kFrameColumns + kRobotColumns * n;
  if (Get<std::vector<std::string>>(h, "columns", source) != ReplayColumns(static_cast<int>(n)))
    Bad(source, "the header's columns are not those of version 1 for its robots");

  const std::vector<uint8_t> payload = Inflate(bytes.subspan(payload_at, deflated_size), raw_size, source);
  std::vector<std::vector<int32_t>> rows(frames, std::vector<int32_t>(columns));
  size_t at = 0;
  for (size_t c = 0; c < columns; ++c) {
    int32_t value = 0;
    for (size_t f = 0; f < frames; ++f) {
      int32_t delta = 0;
      if (!GetVarint(payload, at, delta))
        Bad(source, fmt::format("the frame payload ends inside column {} (frame {})", c, f));
      value = static_cast<int32_t>(static_cast<uint32_t>(value) + static_cast<uint32_t>(delta));
      rows[f][c] = value;
    }
  }
  if (at != payload.size()) Bad(source, fmt::format("{} stray bytes after the last column", payload.size() - at));
  r.frames.reserve(frames);
  for (const auto& row : rows) r.frames.push_back(FrameFrom(row, static_cast<int>(n)));
  return r;
}

void WriteReplayFile(const std::filesystem::path& path, const Replay& replay) {
  const std::vector<uint8_t> bytes = EncodeReplay(replay);
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw core::UsageError("replay {}: cannot be written", path.string());
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw core::RuntimeError("replay {}: writing failed", tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

std::vector<uint8_t> ReadReplayBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::UsageError("replay {}: cannot be read (no such file?)", path.string());
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

Replay ReadReplayFile(const std::filesystem::path& path) {
  return DecodeReplay(ReadReplayBytes(path), path.string());
}

}  // namespace referee
