#pragma once
// Content and state hashing: FNV-1a 64 over bytes, with a streaming form for state hashes
// (exact bit patterns of doubles, so any difference in a trajectory shows).

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace core {

constexpr uint64_t kFnvOffset = 0xcbf29ce484222325ULL;
constexpr uint64_t kFnvPrime = 0x100000001b3ULL;

constexpr uint64_t Fnv1a64(std::string_view bytes, uint64_t h = kFnvOffset) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnvPrime;
  }
  return h;
}

/// Streaming hasher: feed doubles, integers and strings; read the 64-bit digest.
class Hasher {
 public:
  Hasher& Add(std::string_view bytes) {
    h_ = Fnv1a64(bytes, h_);
    return *this;
  }
  Hasher& Add(double value) {
    // +0.0 and -0.0 hash the same; every other bit pattern is distinct.
    if (value == 0.0) value = 0.0;
    char raw[sizeof value];
    std::memcpy(raw, &value, sizeof value);
    return Add(std::string_view(raw, sizeof raw));
  }
  Hasher& Add(uint64_t value) {
    char raw[sizeof value];
    std::memcpy(raw, &value, sizeof value);
    return Add(std::string_view(raw, sizeof raw));
  }
  uint64_t digest() const { return h_; }
  std::string hex() const;

 private:
  uint64_t h_ = kFnvOffset;
};

/// 16 lowercase hex digits.
std::string HexDigest(uint64_t digest);

/// Hash of a text's content, as 16 hex digits (parameter sets, agents, configurations).
inline std::string ContentHash(std::string_view text) { return HexDigest(Fnv1a64(text)); }

}  // namespace core
