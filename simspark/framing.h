#pragma once
// SimSpark's message framing on its agent and monitor ports: every message is its payload's
// length as a 4-byte big-endian unsigned integer, then the payload (simspark-2011.md 5.1).
//
//   std::string bytes = simspark::Frame("(syn)");          // "\0\0\0\x05(syn)"
//   simspark::FrameReader reader;                           // bytes in, whole payloads out
//   reader.Append(chunk);  while (auto m = reader.Next()) Handle(*m);

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace simspark {

/// The largest payload accepted by default: 4 MiB (an agent message is a few KB; a monitor's
/// full scene a few hundred KB).
inline constexpr uint32_t kDefaultMaxFrameBytes = 4u << 20;

/// Length prefix plus payload. Throws core::Error for a payload over 4 GiB - 1.
std::string Frame(std::string_view payload);

/// Reassembles payloads from a byte stream cut anywhere.
class FrameReader {
 public:
  explicit FrameReader(uint32_t max_frame_bytes = kDefaultMaxFrameBytes)
      : max_frame_bytes_(max_frame_bytes) {}

  void Append(std::string_view bytes);
  /// The next whole payload, or nullopt until more bytes arrive. Throws simspark::MessageError
  /// when a length prefix exceeds the maximum (naming the prefix's bytes and the stream offset).
  std::optional<std::string> Next();
  /// Whether Next() would return a payload (or throw for a broken prefix) without more bytes.
  bool HasFrame() const;
  /// Bytes held that do not yet form a whole message.
  size_t pending_bytes() const { return buffer_.size() - start_; }
  /// Payloads returned so far.
  uint64_t frames() const { return frames_; }

 private:
  uint32_t max_frame_bytes_;
  std::string buffer_;
  size_t start_ = 0;
  uint64_t consumed_ = 0;  ///< stream offset of buffer_[start_]
  uint64_t frames_ = 0;
};

}  // namespace simspark
