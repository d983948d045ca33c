// Fuzz target: the profile-file reader and the recognizer built on what it reads. Any bytes give a
// profile set or a clean one-line error; a set that loads must recognise any frame with beliefs in
// [0, 1] and an activation inside the searched range, and the neutral hypothesis may only turn a
// label into none.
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
    // The neutral hypothesis, with a noise from the bytes (unknown, exact or wide per FAP): it only
    // ever turns a label into none, and its degree is a degree.
    fba::synthesis::FapNoise noise;
    for (int fap = fba::kFirstLowLevelFap; fap <= fba::kNumFaps; ++fap) {
      const uint8_t byte = size ? data[static_cast<size_t>(fap * 7 + variant) % size] : 0;
      noise.stddev[static_cast<size_t>(fap - 1)] = byte % 4 == 0 ? -1.0 : byte % 4 == 1 ? 0.0 : byte * 3.0;
    }
    const fba::synthesis::FrameRecognition n = recognizer->Recognize(frame, &noise);
    if (n.top != r.top || n.belief != r.belief) std::abort();
    if (!(n.neutral == -1 || (n.neutral >= 0 && n.neutral <= 1))) std::abort();
    if (n.label != r.label && n.label != fba::synthesis::kNone) std::abort();
    if (n.top && n.neutral >= n.belief[static_cast<size_t>(n.top)] && n.label != fba::synthesis::kNone) std::abort();
  }
  return 0;
}
