#include "simspark/sexp.h"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace simspark {

namespace {

bool IsSpace(unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// A byte that may continue a bare atom ('"' only starts a quoted atom at the start of one:
// SimSpark forwards say messages such as ab"cd unchanged).
bool IsAtomByte(unsigned char c) { return c > 0x20 && c != 0x7f && c != '(' && c != ')'; }

// One list being read: its items so far and where its '(' was.
struct OpenList {
  size_t offset = 0;
  std::vector<Sexp> items;
};

// The reader's state over one message.
class Reader {
 public:
  Reader(std::string_view message, const ReadLimits& limits) : m_(message), limits_(limits) {}

  std::vector<Sexp> Run() {
    const size_t end = EndWithoutTrailingNuls();
    stack_.push_back(OpenList{});
    while (pos_ < end) {
      const auto c = static_cast<unsigned char>(m_[pos_]);
      if (IsSpace(c)) {
        ++pos_;
      } else if (c == '(') {
        OpenAt(pos_++);
      } else if (c == ')') {
        CloseAt(pos_++);
      } else if (c == '"') {
        Add(ReadQuoted(end));
      } else if (IsAtomByte(c)) {
        Add(ReadBare(end));
      } else {
        throw ErrorAt(m_, pos_, fmt::format("control byte 0x{:02x} outside a quoted atom", c));
      }
    }
    if (stack_.size() > 1) {
      throw ErrorAt(m_, stack_.back().offset,
                    fmt::format("unterminated list: {} '(' still open at the end of the {}-byte "
                                "message, the innermost",
                                stack_.size() - 1, m_.size()));
    }
    return std::move(stack_.back().items);
  }

 private:
  size_t EndWithoutTrailingNuls() const {
    size_t end = m_.size();
    while (end > 0 && m_[end - 1] == '\0') --end;
    return end;
  }

  void Count(size_t offset) {
    if (++items_ > limits_.max_items)
      throw ErrorAt(m_, offset, fmt::format("more than {} items in one message", limits_.max_items));
  }

  void OpenAt(size_t offset) {
    Count(offset);
    if (static_cast<int>(stack_.size()) > limits_.max_depth)
      throw ErrorAt(m_, offset, fmt::format("lists nested deeper than {}", limits_.max_depth));
    stack_.push_back(OpenList{offset, {}});
  }

  void CloseAt(size_t offset) {
    if (stack_.size() == 1) throw ErrorAt(m_, offset, "')' without a matching '('");
    OpenList done = std::move(stack_.back());
    stack_.pop_back();
    stack_.back().items.push_back(Sexp::List(std::move(done.items), done.offset));
  }

  void Add(Sexp atom) { stack_.back().items.push_back(std::move(atom)); }

  void CheckAtomLength(size_t start, size_t length) const {
    if (length > limits_.max_atom_bytes)
      throw ErrorAt(m_, start, fmt::format("an atom longer than {} bytes", limits_.max_atom_bytes));
  }

  Sexp ReadBare(size_t end) {
    const size_t start = pos_;
    Count(start);
    while (pos_ < end && IsAtomByte(static_cast<unsigned char>(m_[pos_]))) ++pos_;
    CheckAtomLength(start, pos_ - start);
    // An atom must end at whitespace, a parenthesis, a quote or the end; a control byte right
    // after it is reported by the main loop.
    return Sexp::Atom(std::string(m_.substr(start, pos_ - start)), start);
  }

  Sexp ReadQuoted(size_t end) {
    const size_t start = pos_++;
    Count(start);
    std::string text;
    while (pos_ < end) {
      const char c = m_[pos_++];
      if (c == '"') {
        CheckAtomLength(start, text.size());
        return Sexp::Atom(std::move(text), start, /*quoted=*/true);
      }
      if (c == '\\') {
        if (pos_ >= end) break;
        text.push_back(m_[pos_++]);
      } else {
        text.push_back(c);
      }
      CheckAtomLength(start, text.size());
    }
    throw ErrorAt(m_, start, "unterminated quoted atom");
  }

  std::string_view m_;
  const ReadLimits& limits_;
  size_t pos_ = 0;
  size_t items_ = 0;
  std::vector<OpenList> stack_;
};

}  // namespace

std::string Excerpt(std::string_view text, size_t offset, size_t max_chars) {
  offset = std::min(offset, text.size());
  const size_t before = std::min(offset, max_chars / 4);
  const size_t begin = offset - before;
  const size_t end = std::min(text.size(), begin + max_chars);
  std::string out = begin > 0 ? "..." : "";
  for (size_t i = begin; i < end; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f && c != '`') {
      out.push_back(static_cast<char>(c));
    } else {
      out += fmt::format("\\x{:02x}", c);
    }
  }
  if (end < text.size()) out += "...";
  return out;
}

MessageError ErrorAt(std::string_view text, size_t offset, std::string_view what) {
  return MessageError(offset, fmt::format("{} at byte {} (`{}`)", what, offset, Excerpt(text, offset)));
}

Sexp Sexp::Atom(std::string text, size_t offset, bool quoted) {
  Sexp s;
  s.text_ = std::move(text);
  s.offset_ = offset;
  s.quoted_ = quoted;
  return s;
}

Sexp Sexp::List(std::vector<Sexp> items, size_t offset) {
  Sexp s;
  s.is_list_ = true;
  s.items_ = std::move(items);
  s.offset_ = offset;
  return s;
}

std::string_view Sexp::head() const {
  if (!is_list_ || items_.empty() || !items_.front().is_atom()) return {};
  return items_.front().text();
}

const Sexp* Sexp::Find(std::string_view name) const {
  for (const Sexp& item : items_)
    if (item.is_list() && item.head() == name) return &item;
  return nullptr;
}

bool operator==(const Sexp& a, const Sexp& b) {
  return a.is_list_ == b.is_list_ && a.text_ == b.text_ && a.items_ == b.items_;
}

std::vector<Sexp> ReadSexps(std::string_view message, const ReadLimits& limits) {
  return Reader(message, limits).Run();
}

double ParseNumber(const Sexp& atom, std::string_view message, std::string_view what) {
  const std::string_view source = message.empty() ? std::string_view(atom.text()) : message;
  const size_t at = message.empty() ? 0 : atom.offset();
  if (!atom.is_atom())
    throw ErrorAt(source, at, fmt::format("{}: expected a number, found a list", what));
  const std::string& t = atom.text();
  const char* first = t.data();
  const char* last = t.data() + t.size();
  if (first != last && *first == '+') ++first;
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last || first == last || !std::isfinite(value)) {
    throw ErrorAt(source, at,
                  fmt::format("{}: `{}` is not a finite number", what, Excerpt(t, 0, 24)));
  }
  return value;
}

int64_t ParseInteger(const Sexp& atom, std::string_view message, std::string_view what,
                     int64_t lo, int64_t hi) {
  const std::string_view source = message.empty() ? std::string_view(atom.text()) : message;
  const size_t at = message.empty() ? 0 : atom.offset();
  const std::string& t = atom.is_atom() ? atom.text() : std::string();
  int64_t value = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (!atom.is_atom() || ec != std::errc() || ptr != t.data() + t.size() || t.empty() ||
      value < lo || value > hi) {
    throw ErrorAt(source, at,
                  fmt::format("{}: `{}` is not an integer in {}..{}", what,
                              atom.is_atom() ? Excerpt(t, 0, 24) : "(list)", lo, hi));
  }
  return value;
}

bool IsBareAtom(std::string_view text) {
  if (text.empty() || text.front() == '"') return false;
  for (const char c : text)
    if (!IsAtomByte(static_cast<unsigned char>(c))) return false;
  return true;
}

void SexpWriter::Separate() {
  if (need_space_) out_.push_back(' ');
  need_space_ = true;
}

SexpWriter& SexpWriter::Open(std::string_view name) {
  Separate();
  out_.push_back('(');
  ++depth_;
  need_space_ = false;
  if (!name.empty()) Atom(name);
  return *this;
}

SexpWriter& SexpWriter::Close() {
  HOLOWALK_CHECK(depth_ > 0, "SexpWriter::Close without an open list in `{}`", out_);
  out_.push_back(')');
  --depth_;
  need_space_ = depth_ > 0;
  return *this;
}

SexpWriter& SexpWriter::Atom(std::string_view text) {
  Separate();
  if (IsBareAtom(text)) {
    out_ += text;
    return *this;
  }
  out_.push_back('"');
  for (const char c : text) {
    if (c == '"' || c == '\\') out_.push_back('\\');
    out_.push_back(c);
  }
  out_.push_back('"');
  return *this;
}

SexpWriter& SexpWriter::Number(double value) {
  Separate();
  out_ += fmt::format("{:.{}f}", std::isfinite(value) ? value : 0.0, decimals_);
  return *this;
}

SexpWriter& SexpWriter::Float(double value) {
  Separate();
  const float f = std::isfinite(value) ? static_cast<float>(value) : 0.0f;
  out_ += fmt::format("{:.{}f}", f, decimals_);
  return *this;
}

SexpWriter& SexpWriter::Integer(int64_t value) {
  Separate();
  out_ += fmt::format("{}", value);
  return *this;
}

SexpWriter& SexpWriter::Raw(std::string_view text) {
  Separate();
  out_ += text;
  return *this;
}

void SexpWriter::clear() {
  out_.clear();
  depth_ = 0;
  need_space_ = false;
}

namespace {

void WriteTo(SexpWriter& w, const Sexp& s) {
  if (s.is_atom()) {
    w.Atom(s.text());
    return;
  }
  w.Open();
  for (const Sexp& item : s.items()) WriteTo(w, item);
  w.Close();
}

}  // namespace

std::string ToText(const Sexp& sexp) {
  SexpWriter w;
  WriteTo(w, sexp);
  return w.take();
}

}  // namespace simspark
