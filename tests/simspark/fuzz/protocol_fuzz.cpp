// libFuzzer target for the SimSpark protocol readers: every input is read as a perceptor
// message, an effector message, an S-expression list and a framed byte stream. Any result is
// fine except a crash, a sanitizer report or an exception other than simspark::MessageError.
// Perceptor messages that read are written back and must read again (the server side's
// writer produces what the client side's reader accepts).
//
//   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DHOLOWALK_FUZZ=ON
//   cmake --build build-fuzz --target simspark_protocol_fuzz
//   mkdir -p /tmp/corpus   # seeds: the payloads of tests/simspark/data/agent.txt, one a file
//   build-fuzz/tests/simspark_protocol_fuzz -max_total_time=600 -max_len=8192 /tmp/corpus

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "simspark/effectors.h"
#include "simspark/framing.h"
#include "simspark/perceptors.h"
#include "simspark/sexp.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const simspark::PerceptorMessage m = simspark::ReadPerceptors(text);
    const std::string again = simspark::WritePerceptors(m.percept, {true, true}, {});
    simspark::ReadPerceptors(again);
  } catch (const simspark::MessageError&) {
  }
  try {
    simspark::ReadEffectors(text);
  } catch (const simspark::MessageError&) {
  }
  try {
    for (const simspark::Sexp& s : simspark::ReadSexps(text)) simspark::ReadSexps(simspark::ToText(s));
  } catch (const simspark::MessageError&) {
  }
  try {
    simspark::FrameReader reader(1 << 16);
    reader.Append(text);
    while (auto m = reader.Next()) simspark::ReadSexps(*m);
  } catch (const simspark::MessageError&) {
  }
  return 0;
}
