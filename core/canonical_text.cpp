#include "core/canonical_text.h"

#include <algorithm>
#include <cmath>

namespace core {

namespace {

std::string CanonicalValue(const FieldValue& value) {
  if (const auto* d = std::get_if<double>(&value)) {
    // 7.0 reads as the integer 7; every other double as its shortest exact text.
    if (std::isfinite(*d) && std::trunc(*d) == *d && std::abs(*d) < 9.0e15)
      return fmt::format("{}", static_cast<int64_t>(*d));
    return fmt::format("{}", *d);
  }
  return FormatValue(value);  // integers, booleans, quoted strings (a list: its items joined)
}

}  // namespace

std::string CanonicalText(const Document& doc, const std::vector<std::string>& excluded) {
  std::string out;
  for (const auto& key : doc.Keys()) {  // sorted
    if (std::find(excluded.begin(), excluded.end(), key) != excluded.end()) continue;
    out += fmt::format("{} = {}\n", key, CanonicalValue(doc.Find(key)->value));
  }
  return out;
}

}  // namespace core
