#pragma once
// Reads a transcript written by scripts/simspark-capture (format: tests/simspark/data/README.md):
// one message per line, "> " client to server, "< " server to client, backslash escapes.

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace test_support {

struct TranscriptMessage {
  bool from_client = false;
  std::string payload;
};

inline std::string UnescapeTranscript(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\\' || i + 1 >= text.size()) {
      out += text[i];
      continue;
    }
    const char c = text[++i];
    if (c == 'n') out += '\n';
    else if (c == 'r') out += '\r';
    else if (c == 't') out += '\t';
    else if (c == 'x' && i + 2 < text.size()) {
      out += static_cast<char>(std::stoi(text.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else out += c;
  }
  return out;
}

inline std::vector<TranscriptMessage> ReadTranscript(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read transcript " + path);
  std::vector<TranscriptMessage> messages;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line.size() < 2 || (line[0] != '>' && line[0] != '<') || line[1] != ' ')
      throw std::runtime_error("transcript " + path + ": a line that is not '> ' or '< ': " +
                               line.substr(0, 40));
    messages.push_back({line[0] == '>', UnescapeTranscript(line.substr(2))});
  }
  return messages;
}

inline std::string SimsparkDataPath(const std::string& name) {
  return std::string(HOLOWALK_SOURCE_DIR) + "/tests/simspark/data/" + name;
}

}  // namespace test_support
