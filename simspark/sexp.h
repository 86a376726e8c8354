#pragma once
// The project's one S-expression reader and writer, for SimSpark's agent protocol (perceptors
// and effectors), its monitor/trainer protocol and RoboViz-style logs.
//
// Grammar (what rcssserver3d's sfsexp-based parser and printer produce and accept):
//   message := item*            item := atom | list          list := '(' item* ')'
//   atom    := a byte other than whitespace, '(', ')' and '"', then bytes other than whitespace,
//              '(' and ')' (a '"' inside a bare atom is an ordinary byte: ab"cd)
//            | '"' (any byte but '"' and '\\', or '\\' followed by any byte)* '"'
// Whitespace is space, tab, CR and LF. NUL bytes after the last item are ignored (some agents
// terminate their messages with one); any other control byte is an error.
//
// The reader never crashes and never recurses on the input: malformed, truncated or hostile
// bytes give a simspark::MessageError naming the byte offset, an excerpt of the bytes there and
// what was expected. Limits (depth, item count, atom length) bound the work and memory a message
// can cause.
//
//   std::vector<simspark::Sexp> items = simspark::ReadSexps("(time (now 12.34))(GS (t 0.00))");
//   const simspark::Sexp* now = items[0].Find("now");   // (now 12.34)
//   double t = now->NumberAt(1);                          // 12.34, or MessageError
//
//   simspark::SexpWriter w;
//   w.Open("HJ").Open("n").Atom("hj1").Close().Open("ax").Number(-1.234).Close().Close();
//   w.str();  // "(HJ (n hj1) (ax -1.23))"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace simspark {

/// A message that cannot be read: the offset of the offending byte (from the start of the
/// message) is in the text and in offset().
class MessageError : public core::Error {
 public:
  MessageError(size_t offset, const std::string& message)
      : core::Error(core::ErrorKind::kRuntime, message), offset_(offset) {}
  size_t offset() const { return offset_; }

 private:
  size_t offset_;
};

/// Up to `max_chars` bytes of `text` around `offset`, printable, non-printable bytes as \xNN,
/// with "..." where it was cut. Used in every MessageError.
std::string Excerpt(std::string_view text, size_t offset, size_t max_chars = 40);

/// A MessageError "<what> at byte <offset> (`<excerpt>`)".
MessageError ErrorAt(std::string_view text, size_t offset, std::string_view what);

/// One S-expression: an atom or a list of S-expressions, with the byte offset where it began.
class Sexp {
 public:
  static Sexp Atom(std::string text, size_t offset = 0, bool quoted = false);
  static Sexp List(std::vector<Sexp> items, size_t offset = 0);

  bool is_atom() const { return !is_list_; }
  bool is_list() const { return is_list_; }
  /// The atom's text (without quotes; escapes resolved). Empty for a list.
  const std::string& text() const { return text_; }
  /// Whether the atom was written in double quotes.
  bool quoted() const { return quoted_; }
  /// The list's items. Empty for an atom.
  const std::vector<Sexp>& items() const { return items_; }
  std::vector<Sexp>& mutable_items() { return items_; }
  size_t size() const { return items_.size(); }
  const Sexp& operator[](size_t i) const { return items_[i]; }
  /// Byte offset of the atom's first byte or the list's '(' in the message it was read from.
  size_t offset() const { return offset_; }

  /// A list's first item when it is an atom (the predicate name); "" otherwise.
  std::string_view head() const;
  /// The first item of this list that is a list headed by `name`; nullptr when there is none.
  const Sexp* Find(std::string_view name) const;

  friend bool operator==(const Sexp& a, const Sexp& b);

 private:
  bool is_list_ = false;
  bool quoted_ = false;
  size_t offset_ = 0;
  std::string text_;
  std::vector<Sexp> items_;
};

/// Bounds on what one message may make the reader do.
struct ReadLimits {
  int max_depth = 256;              ///< nesting of lists (SimSpark's agent messages use 4)
  size_t max_items = 1'000'000;     ///< atoms and lists in one message
  size_t max_atom_bytes = 65'536;   ///< length of one atom
};

/// Reads every top-level item of a message. Throws MessageError on malformed input: an
/// unbalanced ')' or '(', an unterminated quote, a control byte, a limit exceeded.
std::vector<Sexp> ReadSexps(std::string_view message, const ReadLimits& limits = {});

/// Parses an atom as a finite number (decimal or scientific, optional sign). `message` is the
/// text the atom came from, for the error's excerpt ("" gives the atom alone). Throws
/// MessageError naming the atom, its offset and `what` (e.g. "the angle of (HJ (n hj1))").
double ParseNumber(const Sexp& atom, std::string_view message, std::string_view what);
/// As ParseNumber, but an integer in [lo, hi].
int64_t ParseInteger(const Sexp& atom, std::string_view message, std::string_view what,
                     int64_t lo, int64_t hi);

/// Builds S-expression text the way SimSpark prints it: "(name a b (c d))", items separated by
/// one space, numbers fixed-point with a set number of decimals (SimSpark: 2, from float).
class SexpWriter {
 public:
  /// `decimals`: digits after the point for Number().
  explicit SexpWriter(int decimals = 2) : decimals_(decimals) {}

  /// Opens a list whose first item is `name` ("" opens a list with no name).
  SexpWriter& Open(std::string_view name = {});
  SexpWriter& Close();
  /// An atom; quoted (with \" and \\ escapes) when it is empty, starts with '"' or holds a byte
  /// a bare atom may not.
  SexpWriter& Atom(std::string_view text);
  /// A number with the writer's decimals; non-finite values are written as 0.
  SexpWriter& Number(double value);
  /// A number as SimSpark prints it: rounded through float first, then fixed-point.
  SexpWriter& Float(double value);
  SexpWriter& Integer(int64_t value);
  /// A whole item written by another writer or ToText (no separator logic is skipped).
  SexpWriter& Raw(std::string_view text);

  /// Lists still open.
  int depth() const { return depth_; }
  const std::string& str() const { return out_; }
  std::string take() { return std::move(out_); }
  void clear();

 private:
  void Separate();

  int decimals_;
  int depth_ = 0;
  bool need_space_ = false;
  std::string out_;
};

/// One S-expression as text (atoms quoted where needed).
std::string ToText(const Sexp& sexp);

/// Whether `text` can be written as a bare atom (non-empty, not starting with '"', no
/// whitespace, parentheses or control bytes).
bool IsBareAtom(std::string_view text);

}  // namespace simspark
