// Fuzz target: the tolerant .bap reader. Any bytes must give a track or a clean one-line error;
// a track that was read must survive write -> read in every dialect: unchanged where the dialect
// keeps the track's angle unit; where it converts, the same angles: 1e-5 rad -> half turns within
// 3 units of 1e-5 rad once converted back, half turns -> 1e-5 rad exactly (or refused with a
// one-line error when a value would leave int32).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numbers>
#include <string>
#include <string_view>

#include "fba/bap_file.h"

namespace {

void CheckRoundTrip(const fba::BapTrack& track, fba::BapWriteOptions options) {
  options.drop_unwritable = true;
  const fba::BapLayout layout = options.layout ? *options.layout : fba::LayoutForDialect(options.dialect, track);
  auto written = fba::WriteBapText(track, options);
  if (!written.ok()) {
    // Only a conversion that multiplies (half turns -> 1e-5 rad) can fail, with one line.
    const std::string& message = written.status().message();
    const bool multiplies = track.angle_unit == fba::BapAngleUnit::kHalfTurn1e5 &&
                            layout.angle_unit == fba::BapAngleUnit::kRadian1e5;
    if (!multiplies || written.status().code() != fba::StatusCode::kOutOfRange ||
        message.find('\n') != std::string::npos)
      std::abort();
    return;
  }
  auto back = fba::ReadBapText(written->text);
  if (!back.ok() || back->track.fps != track.fps || back->track.frames.size() != track.frames.size()) std::abort();
  if (back->track.angle_unit != layout.angle_unit) std::abort();
  const bool lossy = track.angle_unit == fba::BapAngleUnit::kRadian1e5 && layout.angle_unit != track.angle_unit;
  for (size_t i = 0; i < track.frames.size(); ++i) {
    const fba::BapFrame& a = track.frames[i];
    const fba::BapFrame& b = back->track.frames[i];
    if (a.frame_number != b.frame_number) std::abort();
    for (int bap = 1; bap <= fba::kNumBaps; ++bap) {
      const bool kept = bap <= layout.mask_entries && a.has(bap);
      if (b.has(bap) != kept) std::abort();
      if (!kept) continue;
      const bool rotation = fba::Bap(bap).kind == fba::BapKind::kRotation;
      const auto again = fba::ConvertBapValue(bap, b.value(bap), back->track.angle_unit, track.angle_unit);
      int64_t error = 0;
      if (again) {
        error = std::llabs(int64_t{a.value(bap)} - *again);
      } else if (lossy && rotation) {  // at int32's edge the half turns read back beyond int32 in 1e-5 rad
        error = std::llround(std::fabs(static_cast<double>(a.value(bap)) - b.value(bap) * std::numbers::pi));
      } else {
        std::abort();
      }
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
