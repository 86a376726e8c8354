#pragma once
// The replay viewer page (`holowalk view`): ONE self-contained HTML file that needs no network.
// It carries the replay file's bytes (base64) and decodes them itself, so the page and the file
// format cannot drift apart; it also opens other replay files (file button or drag and drop) and
// shows a bad one's error in the page. The page's CSS and JavaScript (reports/viewer/) and three.js
// (npm, pinned in reports/viewer/package-lock.json, with its MIT licence) are embedded in the
// executable at build time.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace reports {

/// The page for the bytes of a replay file (the caller has checked them with DecodeReplay).
/// `source` names the file in the page.
std::string ReplayViewerPage(std::span<const uint8_t> replay_bytes, std::string_view source);

/// RFC 4648 base64.
std::string Base64(std::span<const uint8_t> bytes);

}  // namespace reports
