#pragma once
// Field lists: each parameter or configuration struct lists its fields once (key, member, unit,
// loose sanity range, meaning), and that list drives loading, saving, validation and the
// vector an optimiser works on. Files are TOML; nested tables flatten to dotted keys.
//
//   constexpr core::Field<WalkParams> kWalkFields[] = {
//       {"max_step_x_mm", &WalkParams::max_step_x_mm, "mm", 0, 200, "largest forward step"}, ...};
//   auto params = core::LoadStruct<WalkParams>(doc, kWalkFields, "walk");

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"
#include "core/text.h"

namespace core {

using FieldValue = std::variant<double, int64_t, bool, std::string>;

/// One entry of a loaded document: its value and where it came from.
struct DocumentEntry {
  FieldValue value;
  std::string origin;  ///< "params/initial.toml:12" or "--seed"
  bool consumed = false;
};

/// A flat, ordered key -> value view of a file, with origins for error messages. Loaders consume
/// keys; whatever is left over is an unknown key.
class Document {
 public:
  Document() = default;
  explicit Document(std::string source) : source_(std::move(source)) {}

  /// Parses TOML text; `source` names it in errors.
  static Document ParseToml(std::string_view text, const std::string& source);
  /// Reads and parses a TOML file; a missing or unreadable file is a usage error naming it.
  static Document LoadToml(const std::filesystem::path& path);

  const std::string& source() const { return source_; }
  bool Has(const std::string& key) const { return entries_.count(key) != 0; }
  const DocumentEntry* Find(const std::string& key) const;
  DocumentEntry* FindMutable(const std::string& key);
  /// Overrides or adds a key (used for command-line flags that override a file's setting).
  void Set(const std::string& key, FieldValue value, std::string origin);
  std::vector<std::string> Keys() const;
  /// Keys under "prefix." (without the prefix).
  std::vector<std::string> KeysUnder(std::string_view prefix) const;

  /// Reads one value of a given type, marking it consumed; errors name key, value and origin.
  double GetDouble(const std::string& key) const;
  int64_t GetInt(const std::string& key) const;
  bool GetBool(const std::string& key) const;
  std::string GetString(const std::string& key) const;
  std::vector<std::string> GetStringList(const std::string& key) const;
  std::optional<std::string> GetOptionalString(const std::string& key) const;

  /// Throws a usage error listing every key nobody consumed, with did-you-mean suggestions
  /// from `known_keys`.
  void RejectUnconsumed(const std::vector<std::string>& known_keys) const;

  void MarkConsumed(const std::string& key) const;

 private:
  friend class DocumentBuilder;
  std::string source_;
  std::map<std::string, DocumentEntry> entries_;
  std::map<std::string, std::vector<std::string>> lists_;  // string arrays
};

template <typename T>
using FieldMember = std::variant<double T::*, int T::*, bool T::*, std::string T::*>;

template <typename T>
struct Field {
  std::string_view key;
  FieldMember<T> member;
  std::string_view unit;  ///< "mm", "s", "deg", "" for dimensionless
  double sanity_lo = -INFINITY;  ///< loose range a file is checked against (numbers only)
  double sanity_hi = INFINITY;
  std::string_view doc;
};

template <typename T>
using FieldList = std::span<const Field<T>>;

std::string FormatValue(const FieldValue& value);
std::string TypeName(const FieldValue& value);

namespace detail {
std::string Prefixed(std::string_view section, std::string_view key);
[[noreturn]] void ThrowProblems(const std::string& source, const std::vector<std::string>& problems);
}  // namespace detail

/// Every problem with a struct's values (out of sanity range, not finite), one line each.
template <typename T>
std::vector<std::string> Validate(const T& value, FieldList<T> fields) {
  std::vector<std::string> problems;
  for (const auto& field : fields) {
    double number = 0.0;
    if (auto* d = std::get_if<double T::*>(&field.member)) {
      number = value.*(*d);
    } else if (auto* i = std::get_if<int T::*>(&field.member)) {
      number = value.*(*i);
    } else {
      continue;
    }
    if (!std::isfinite(number) || number < field.sanity_lo || number > field.sanity_hi) {
      problems.push_back(fmt::format("`{}` = {} is outside the accepted range [{}, {}] {}",
                                     field.key, number, field.sanity_lo, field.sanity_hi,
                                     field.unit));
    }
  }
  return problems;
}

/// Loads every field of T from `doc` (keys "section.key", or "key" when section is empty).
/// Strict: a missing key, a wrong type or an out-of-range value is an error; all problems are
/// reported together. Keys are marked consumed so `RejectUnconsumed` finds unknown ones.
template <typename T>
T LoadStruct(const Document& doc, FieldList<T> fields, std::string_view section = {}) {
  T out{};
  std::vector<std::string> problems;
  for (const auto& field : fields) {
    const std::string key = detail::Prefixed(section, field.key);
    const DocumentEntry* entry = doc.Find(key);
    if (!entry) {
      problems.push_back(fmt::format("missing key `{}` ({}{}{}); every key must be stated", key,
                                     field.doc, field.unit.empty() ? "" : ", in ", field.unit));
      continue;
    }
    doc.MarkConsumed(key);
    const FieldValue& v = entry->value;
    std::visit(
        [&](auto member) {
          using M = std::remove_reference_t<decltype(out.*member)>;
          if constexpr (std::is_same_v<M, double>) {
            if (auto* d = std::get_if<double>(&v)) {
              out.*member = *d;
            } else if (auto* i = std::get_if<int64_t>(&v)) {
              out.*member = static_cast<double>(*i);
            } else {
              problems.push_back(fmt::format("{}: `{}` = {} is a {}; a number is accepted",
                                             entry->origin, key, FormatValue(v), TypeName(v)));
              return;
            }
          } else if constexpr (std::is_same_v<M, int>) {
            if (auto* i = std::get_if<int64_t>(&v)) {
              out.*member = static_cast<int>(*i);
            } else {
              problems.push_back(fmt::format("{}: `{}` = {} is a {}; an integer is accepted",
                                             entry->origin, key, FormatValue(v), TypeName(v)));
              return;
            }
          } else if constexpr (std::is_same_v<M, bool>) {
            if (auto* b = std::get_if<bool>(&v)) {
              out.*member = *b;
            } else {
              problems.push_back(fmt::format("{}: `{}` = {} is a {}; true or false is accepted",
                                             entry->origin, key, FormatValue(v), TypeName(v)));
              return;
            }
          } else {
            if (auto* s = std::get_if<std::string>(&v)) {
              out.*member = *s;
            } else {
              problems.push_back(fmt::format("{}: `{}` = {} is a {}; a string is accepted",
                                             entry->origin, key, FormatValue(v), TypeName(v)));
              return;
            }
          }
          if constexpr (std::is_same_v<M, double> || std::is_same_v<M, int>) {
            const double number = static_cast<double>(out.*member);
            if (!std::isfinite(number) || number < field.sanity_lo || number > field.sanity_hi) {
              problems.push_back(fmt::format(
                  "{}: `{}` = {} is outside the accepted range [{}, {}] {}", entry->origin, key,
                  FormatValue(v), field.sanity_lo, field.sanity_hi, field.unit));
            }
          }
        },
        field.member);
  }
  if (!problems.empty()) detail::ThrowProblems(doc.source(), problems);
  return out;
}

/// TOML text for a struct, one `key = value  # unit, meaning` line per field, in list order.
template <typename T>
std::string SaveStruct(const T& value, FieldList<T> fields) {
  std::string out;
  for (const auto& field : fields) {
    std::string text;
    std::visit(
        [&](auto member) {
          using M = std::remove_reference_t<decltype(value.*member)>;
          if constexpr (std::is_same_v<M, std::string>) {
            text = FormatValue(FieldValue(value.*member));
          } else if constexpr (std::is_same_v<M, bool>) {
            text = value.*member ? "true" : "false";
          } else if constexpr (std::is_same_v<M, int>) {
            text = fmt::format("{}", value.*member);
          } else {
            text = FormatValue(FieldValue(value.*member));
          }
        },
        field.member);
    out += fmt::format("{} = {}", field.key, text);
    if (!field.unit.empty() || !field.doc.empty()) {
      out += fmt::format("  # {}{}{}", field.unit.empty() ? "" : "[", field.unit,
                         field.unit.empty() ? "" : "] ");
      out += field.doc;
    }
    out += '\n';
  }
  return out;
}

/// The keys of a field list, in order.
template <typename T>
std::vector<std::string> FieldKeys(FieldList<T> fields) {
  std::vector<std::string> keys;
  for (const auto& field : fields) keys.emplace_back(field.key);
  return keys;
}

namespace detail {
template <typename T>
double T::*DoubleMember(FieldList<T> fields, std::string_view key) {
  for (const auto& field : fields) {
    if (field.key == key) {
      if (auto* d = std::get_if<double T::*>(&field.member)) return *d;
      throw UsageError("`{}` is not a real-valued field and cannot be optimised", key);
    }
  }
  throw UsageError("unknown field `{}`{}", key, DidYouMean(key, FieldKeys(fields)));
}
}  // namespace detail

/// The named double fields as a vector (the vector an optimiser works on).
template <typename T>
std::vector<double> ToVector(const T& value, FieldList<T> fields,
                             const std::vector<std::string>& keys) {
  std::vector<double> out;
  for (const auto& key : keys) out.push_back(value.*detail::DoubleMember(fields, key));
  return out;
}

/// Writes a vector back into the named double fields of a copy of `base`.
template <typename T>
T FromVector(T base, FieldList<T> fields, const std::vector<std::string>& keys,
             const std::vector<double>& values) {
  if (values.size() != keys.size())
    throw RuntimeError("vector of {} values for {} keys", values.size(), keys.size());
  for (size_t i = 0; i < keys.size(); ++i) base.*detail::DoubleMember(fields, keys[i]) = values[i];
  return base;
}

}  // namespace core
