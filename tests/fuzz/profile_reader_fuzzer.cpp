// Fuzz target: the profile-file reader and the recognizer built on what it reads. Any bytes give a
// profile set or a clean one-line error; a set that loads must recognise any frame with beliefs in
// [0, 1] and an activation inside the searched range.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "synthesis/recognize.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fba::synthesis::ProfileSet profiles;
  const fba::Status status = profiles.LoadText(text, "fuzz.profiles");
  if (!status.ok()) {
    if (status.message().empty() || status.message().find('\n') != std::string::npos) std::abort();
    return 0;
  }
  auto recognizer = fba::synthesis::Recognizer::Create(profiles, fba::synthesis::WordTable(), {});
  if (!recognizer.ok()) std::abort();
  // Frames built from the input bytes themselves: every low-level FAP, values spread wide.
  for (int variant = 0; variant < 3; ++variant) {
    fba::FapFrame frame;
    for (int fap = fba::kFirstLowLevelFap; fap <= fba::kNumFaps; ++fap) {
      const uint8_t byte = size ? data[static_cast<size_t>(fap + variant) % size] : 0;
      if (variant == 2 && byte % 3 == 0) continue;  // some FAPs absent
      frame.set(fap, (static_cast<int32_t>(byte) - 128) * (variant == 0 ? 1 : 97));
    }
    const fba::synthesis::FrameRecognition r = recognizer->Recognize(frame);
    for (double b : r.belief)
      if (!(b >= 0 && b <= 1)) std::abort();
    if (r.top && !(r.activation >= fba::synthesis::kMinRecognisedActivation - 1e-9 &&
                   r.activation <= fba::synthesis::kMaxRecognisedActivation + 1e-9))
      std::abort();
  }
  return 0;
}
