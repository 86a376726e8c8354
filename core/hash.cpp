#include "core/hash.h"

#include <fmt/format.h>

namespace core {

std::string HexDigest(uint64_t digest) { return fmt::format("{:016x}", digest); }

std::string Hasher::hex() const { return HexDigest(h_); }

}  // namespace core
