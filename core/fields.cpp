#include "core/fields.h"

#include <fstream>
#include <sstream>

#include <toml++/toml.h>

namespace core {

namespace detail {

std::string Prefixed(std::string_view section, std::string_view key) {
  if (section.empty()) return std::string(key);
  return fmt::format("{}.{}", section, key);
}

void ThrowProblems(const std::string& source, const std::vector<std::string>& problems) {
  std::string message =
      fmt::format("{} has {} problem{}:", source, problems.size(), problems.size() == 1 ? "" : "s");
  for (const auto& p : problems) message += "\n  " + p;
  throw Error(ErrorKind::kUsage, message);
}

}  // namespace detail

std::string FormatValue(const FieldValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, std::string>) {
          std::string quoted = "\"";
          for (char c : v) {
            if (c == '"' || c == '\\') quoted += '\\';
            quoted += c;
          }
          return quoted + "\"";
        } else if constexpr (std::is_same_v<V, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<V, double>) {
          // Shortest text that reads back to the same double; always with a decimal point or
          // exponent so TOML reads it as a float.
          std::string text = fmt::format("{}", v);
          if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
          return text;
        } else {
          return fmt::format("{}", v);
        }
      },
      value);
}

std::string TypeName(const FieldValue& value) {
  switch (value.index()) {
    case 0: return "number";
    case 1: return "integer";
    case 2: return "boolean";
    default: return "string";
  }
}

class DocumentBuilder {
 public:
  explicit DocumentBuilder(Document& doc) : doc_(doc) {}

  void AddTable(const toml::table& table, const std::string& prefix) {
    for (const auto& [k, node] : table) {
      const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      const auto line = node.source().begin.line;
      const std::string origin = fmt::format("{}:{}", doc_.source_, line);
      if (const auto* sub = node.as_table()) {
        AddTable(*sub, key);
      } else if (const auto* array = node.as_array()) {
        std::vector<std::string> items;
        for (const auto& item : *array) {
          if (const auto* s = item.as_string()) {
            items.push_back(s->get());
          } else {
            throw UsageError("{}: `{}` must be a list of strings", origin, key);
          }
        }
        doc_.lists_[key] = items;
        doc_.entries_[key] = DocumentEntry{FieldValue(Join(items, ",")), origin, false};
      } else if (const auto* f = node.as_floating_point()) {
        doc_.entries_[key] = DocumentEntry{FieldValue(f->get()), origin, false};
      } else if (const auto* i = node.as_integer()) {
        doc_.entries_[key] = DocumentEntry{FieldValue(static_cast<int64_t>(i->get())), origin, false};
      } else if (const auto* b = node.as_boolean()) {
        doc_.entries_[key] = DocumentEntry{FieldValue(b->get()), origin, false};
      } else if (const auto* s = node.as_string()) {
        doc_.entries_[key] = DocumentEntry{FieldValue(s->get()), origin, false};
      } else {
        throw UsageError("{}: `{}` has a type holowalk does not read (dates and times)", origin, key);
      }
    }
  }

 private:
  Document& doc_;
};

Document Document::ParseToml(std::string_view text, const std::string& source) {
  Document doc(source);
  toml::table table;
  try {
    table = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw UsageError("{}:{}:{}: not valid TOML: {}", source, e.source().begin.line,
                     e.source().begin.column, e.description());
  }
  DocumentBuilder(doc).AddTable(table, "");
  return doc;
}

Document Document::LoadToml(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw UsageError("cannot read `{}`: {}", path.string(),
                     std::filesystem::exists(path) ? "permission denied or not a file"
                                                   : "no such file");
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseToml(buffer.str(), path.string());
}

const DocumentEntry* Document::Find(const std::string& key) const {
  const auto it = entries_.find(key);
  return it == entries_.end() ? nullptr : &it->second;
}

DocumentEntry* Document::FindMutable(const std::string& key) {
  const auto it = entries_.find(key);
  return it == entries_.end() ? nullptr : &it->second;
}

void Document::Set(const std::string& key, FieldValue value, std::string origin) {
  entries_[key] = DocumentEntry{std::move(value), std::move(origin), false};
}

std::vector<std::string> Document::Keys() const {
  std::vector<std::string> keys;
  for (const auto& [k, _] : entries_) keys.push_back(k);
  return keys;
}

std::vector<std::string> Document::KeysUnder(std::string_view prefix) const {
  std::vector<std::string> keys;
  const std::string p = std::string(prefix) + ".";
  for (const auto& [k, _] : entries_) {
    if (k.rfind(p, 0) == 0) keys.push_back(k.substr(p.size()));
  }
  return keys;
}

void Document::MarkConsumed(const std::string& key) const {
  const auto it = entries_.find(key);
  if (it != entries_.end()) const_cast<DocumentEntry&>(it->second).consumed = true;
}

namespace {
const DocumentEntry& Require(const Document& doc, const std::string& key) {
  const DocumentEntry* entry = doc.Find(key);
  if (!entry) throw UsageError("{}: missing key `{}`", doc.source(), key);
  doc.MarkConsumed(key);
  return *entry;
}
}  // namespace

double Document::GetDouble(const std::string& key) const {
  const auto& e = Require(*this, key);
  if (auto* d = std::get_if<double>(&e.value)) return *d;
  if (auto* i = std::get_if<int64_t>(&e.value)) return static_cast<double>(*i);
  throw UsageError("{}: `{}` = {} is a {}; a number is accepted", e.origin, key,
                   FormatValue(e.value), TypeName(e.value));
}

int64_t Document::GetInt(const std::string& key) const {
  const auto& e = Require(*this, key);
  if (auto* i = std::get_if<int64_t>(&e.value)) return *i;
  throw UsageError("{}: `{}` = {} is a {}; an integer is accepted", e.origin, key,
                   FormatValue(e.value), TypeName(e.value));
}

bool Document::GetBool(const std::string& key) const {
  const auto& e = Require(*this, key);
  if (auto* b = std::get_if<bool>(&e.value)) return *b;
  throw UsageError("{}: `{}` = {} is a {}; true or false is accepted", e.origin, key,
                   FormatValue(e.value), TypeName(e.value));
}

std::string Document::GetString(const std::string& key) const {
  const auto& e = Require(*this, key);
  if (auto* s = std::get_if<std::string>(&e.value)) return *s;
  throw UsageError("{}: `{}` = {} is a {}; a string is accepted", e.origin, key,
                   FormatValue(e.value), TypeName(e.value));
}

std::optional<std::string> Document::GetOptionalString(const std::string& key) const {
  if (!Has(key)) return std::nullopt;
  return GetString(key);
}

std::vector<std::string> Document::GetStringList(const std::string& key) const {
  const auto& e = Require(*this, key);
  const auto it = lists_.find(key);
  if (it != lists_.end()) return it->second;
  if (auto* s = std::get_if<std::string>(&e.value)) return {*s};
  throw UsageError("{}: `{}` = {} is a {}; a list of strings is accepted", e.origin, key,
                   FormatValue(e.value), TypeName(e.value));
}

void Document::RejectUnconsumed(const std::vector<std::string>& known_keys) const {
  std::vector<std::string> problems;
  for (const auto& [key, entry] : entries_) {
    if (entry.consumed) continue;
    problems.push_back(
        fmt::format("{}: unknown key `{}`{}", entry.origin, key, DidYouMean(key, known_keys)));
  }
  if (!problems.empty()) detail::ThrowProblems(source_, problems);
}

}  // namespace core
