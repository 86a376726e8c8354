#pragma once
// Transcripts of SimSpark connections (tests/simspark/data/README.md): one message a line,
// "> " sent by the client, "< " sent by the server, backslash escapes, '#' comments.

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace test_support {

struct TranscriptLine {
  bool from_client = false;
  std::string payload;
};

inline std::string Unescape(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\' || i + 1 >= s.size()) {
      out.push_back(s[i]);
      continue;
    }
    const char c = s[++i];
    if (c == 'n') out.push_back('\n');
    else if (c == 'r') out.push_back('\r');
    else if (c == 't') out.push_back('\t');
    else if (c == 'x' && i + 2 < s.size() + 0) {
      out.push_back(static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16)));
      i += 2;
    } else out.push_back(c);
  }
  return out;
}

inline std::vector<TranscriptLine> ReadTranscript(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read transcript " + path);
  std::vector<TranscriptLine> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 2 || (line[0] != '>' && line[0] != '<') || line[1] != ' ') continue;
    lines.push_back({line[0] == '>', Unescape(line.substr(2))});
  }
  return lines;
}

/// The agent transcript captured from rcssserver3d 0.7.1.
inline std::string AgentTranscriptPath() {
  return std::string(HOLOWALK_SOURCE_DIR) + "/tests/simspark/data/agent.txt";
}

}  // namespace test_support
