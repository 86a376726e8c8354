#include "params/content_hash.h"

#include <vector>

namespace params {

namespace {

// A vector, not an array: the table may be empty (a tree whose files never changed).
const std::vector<LegacyHash> kShippedLegacyHashes = {
#include "params/legacy_hashes.inc"
};

}  // namespace

std::string_view HashedKindName(HashedKind kind) {
  switch (kind) {
    case HashedKind::kSet:
      return "set";
    case HashedKind::kTask:
      return "task";
    case HashedKind::kCourse:
      return "course";
    case HashedKind::kAgent:
      return "agent";
  }
  return "?";
}

std::span<const LegacyHash> ShippedLegacyHashes() { return kShippedLegacyHashes; }

std::optional<std::string> MigratedHash(HashedKind kind, std::string_view recorded,
                                        const ContentHashes& now) {
  if (recorded == now.canonical || recorded == now.legacy) return now.canonical;
  for (const auto& shipped : kShippedLegacyHashes) {
    if (shipped.kind == kind && shipped.legacy == recorded && shipped.canonical == now.canonical)
      return now.canonical;
  }
  return std::nullopt;
}

std::string MigratedOrRecorded(HashedKind kind, const std::string& recorded,
                               const ContentHashes& now) {
  return MigratedHash(kind, recorded, now).value_or(recorded);
}

}  // namespace params
