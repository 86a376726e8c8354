#pragma once
// Canonical text of a document's values, for content hashes (params/content_hash.h): what a
// file says, not how it is written.

#include <string>
#include <vector>

#include "core/fields.h"

namespace core {

/// One `key = value` line per key of `doc` in sorted order, numbers normalised (7, 7.0 and 7e0
/// read the same), strings quoted, lists as their items; comments, layout, table order and the
/// keys in `excluded` (documentation such as a description) leave no trace.
std::string CanonicalText(const Document& doc, const std::vector<std::string>& excluded = {});

/// The same for a struct's fields: `key = value` lines in field-list order, exact doubles.
template <typename T>
std::string CanonicalText(const T& value, FieldList<T> fields) {
  std::string out;
  for (const auto& field : fields) {
    std::visit(
        [&](auto member) {
          using M = std::remove_reference_t<decltype(value.*member)>;
          if constexpr (std::is_same_v<M, int>) {
            out += fmt::format("{} = {}\n", field.key, static_cast<int64_t>(value.*member));
          } else {
            out += fmt::format("{} = {}\n", field.key, FormatValue(FieldValue(value.*member)));
          }
        },
        field.member);
  }
  return out;
}

}  // namespace core
