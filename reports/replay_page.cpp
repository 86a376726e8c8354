#include "reports/replay_page.h"

#include <array>

#include "core/error.h"

namespace reports {

// Embedded at build time (cmake/embed_assets.cmake, reports/CMakeLists.txt).
extern const std::string_view kViewerHtml;
extern const std::string_view kViewerCss;
extern const std::string_view kViewerJs;
extern const std::string_view kThreeJs;
extern const std::string_view kThreeLicense;

namespace {

std::string HtmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Inline scripts must not contain "</script" (the HTML parser would end the element there).
std::string InlineScript(std::string_view js) {
  std::string out(js);
  for (size_t at = out.find("</script"); at != std::string::npos; at = out.find("</script", at + 2))
    out.replace(at, 2, "<\\/");
  return out;
}

// Fills {{NAME}} placeholders of the template once each, never re-scanning what was inserted.
std::string Fill(std::string_view tpl,
                 std::span<const std::pair<std::string_view, std::string>> values) {
  std::string out;
  size_t at = 0;
  while (true) {
    const size_t open = tpl.find("{{", at);
    if (open == std::string_view::npos) break;
    const size_t close = tpl.find("}}", open);
    HOLOWALK_CHECK(close != std::string_view::npos, "viewer.html: unclosed placeholder");
    const std::string_view key = tpl.substr(open + 2, close - open - 2);
    out.append(tpl.substr(at, open - at));
    bool found = false;
    for (const auto& [name, value] : values)
      if (name == key) {
        out += value;
        found = true;
      }
    HOLOWALK_CHECK(found, "viewer.html: unknown placeholder {}", key);
    at = close + 2;
  }
  out.append(tpl.substr(at));
  return out;
}

}  // namespace

std::string Base64(std::span<const uint8_t> bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t b0 = bytes[i];
    const uint32_t b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0;
    const uint32_t b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

std::string ReplayViewerPage(std::span<const uint8_t> replay_bytes, std::string_view source) {
  const std::array<std::pair<std::string_view, std::string>, 7> values = {{
      {"TITLE", HtmlEscape(source)},
      {"SOURCE", HtmlEscape(source)},
      {"CSS", std::string(kViewerCss)},
      {"THREE_LICENSE", HtmlEscape(kThreeLicense)},
      {"THREE", InlineScript(kThreeJs)},
      {"REPLAY_BASE64", Base64(replay_bytes)},
      {"VIEWER", InlineScript(kViewerJs)},
  }};
  return Fill(kViewerHtml, values);
}

}  // namespace reports
