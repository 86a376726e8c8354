#include "simspark/framing.h"

#include <fmt/format.h>

#include "simspark/sexp.h"

namespace simspark {

std::string Frame(std::string_view payload) {
  if (payload.size() > 0xffffffffu)
    throw core::RuntimeError("message of {} bytes is too long to frame", payload.size());
  const auto n = static_cast<uint32_t>(payload.size());
  std::string out;
  out.reserve(payload.size() + 4);
  out.push_back(static_cast<char>((n >> 24) & 0xff));
  out.push_back(static_cast<char>((n >> 16) & 0xff));
  out.push_back(static_cast<char>((n >> 8) & 0xff));
  out.push_back(static_cast<char>(n & 0xff));
  out.append(payload);
  return out;
}

void FrameReader::Append(std::string_view bytes) {
  if (start_ > 0 && start_ == buffer_.size()) {
    buffer_.clear();
    start_ = 0;
  } else if (start_ > (1u << 16) && start_ * 2 > buffer_.size()) {
    buffer_.erase(0, start_);
    start_ = 0;
  }
  buffer_.append(bytes);
}

bool FrameReader::HasFrame() const {
  if (pending_bytes() < 4) return false;
  const auto* p = reinterpret_cast<const unsigned char*>(buffer_.data() + start_);
  const uint32_t n = (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
  return n > max_frame_bytes_ || pending_bytes() >= 4 + size_t{n};
}

std::optional<std::string> FrameReader::Next() {
  if (pending_bytes() < 4) return std::nullopt;
  const auto* p = reinterpret_cast<const unsigned char*>(buffer_.data() + start_);
  const uint32_t n = (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
  if (n > max_frame_bytes_) {
    throw MessageError(
        consumed_,
        fmt::format("message length prefix {:02x} {:02x} {:02x} {:02x} at stream byte {} says {} "
                    "bytes, more than the {} accepted (the peer does not speak SimSpark's "
                    "length-prefixed protocol, or the stream lost its framing)",
                    p[0], p[1], p[2], p[3], consumed_, n, max_frame_bytes_));
  }
  if (pending_bytes() < 4 + size_t{n}) return std::nullopt;
  std::string payload = buffer_.substr(start_ + 4, n);
  start_ += 4 + size_t{n};
  consumed_ += 4 + uint64_t{n};
  ++frames_;
  return payload;
}

}  // namespace simspark
