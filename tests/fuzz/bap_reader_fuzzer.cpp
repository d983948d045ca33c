// Fuzz target: the tolerant .bap reader. Any bytes must give a track or a clean one-line error;
// a track that was read must survive write -> read in every dialect: unchanged in the lossless
// ones, within 2 units of 1e-5 rad on rotations in VREng's 100000 = 180 deg (3 at int32's edge).
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fba/bap_file.h"

namespace {

void CheckRoundTrip(const fba::BapTrack& track, fba::BapWriteOptions options) {
  options.drop_unwritable = true;
  auto written = fba::WriteBapText(track, options);
  if (!written.ok()) std::abort();  // every track the reader makes can be written
  auto back = fba::ReadBapText(written->text);
  if (!back.ok() || back->track.fps != track.fps || back->track.frames.size() != track.frames.size()) std::abort();
  const fba::BapLayout layout = options.layout ? *options.layout : fba::LayoutForDialect(options.dialect, track);
  const bool lossy = layout.angle_unit == fba::BapAngleUnit::kHalfTurn1e5;
  for (size_t i = 0; i < track.frames.size(); ++i) {
    const fba::BapFrame& a = track.frames[i];
    const fba::BapFrame& b = back->track.frames[i];
    if (a.frame_number != b.frame_number) std::abort();
    for (int bap = 1; bap <= fba::kNumBaps; ++bap) {
      const bool kept = bap <= layout.mask_entries && a.has(bap);
      if (b.has(bap) != kept) std::abort();
      if (!kept) continue;
      const int64_t error = std::llabs(int64_t{a.value(bap)} - b.value(bap));
      const bool rotation = fba::Bap(bap).kind == fba::BapKind::kRotation;
      if (error > (lossy && rotation ? 3 : 0)) std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto first = fba::ReadBapText(text, {});
  if (!first.ok()) {
    const std::string& message = first.status().message();
    if (message.empty() || message.find('\n') != std::string::npos) std::abort();
    return 0;
  }
  for (fba::BapDialect d : {fba::BapDialect::kCanonical, fba::BapDialect::kVisage, fba::BapDialect::kVreng,
                            fba::BapDialect::kGreta}) {
    fba::BapWriteOptions options;
    options.dialect = d;
    CheckRoundTrip(first->track, options);
  }
  fba::BapWriteOptions own;
  own.layout = first->layout;
  CheckRoundTrip(first->track, own);
  return 0;
}
