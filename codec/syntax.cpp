#include "codec/syntax.h"

#include <cmath>

namespace fba::codec {

Status ErrorAt(StatusCode code, const ErrorContext& ctx, uint64_t bit, const std::string& what) {
  std::string msg = ctx.source ? *ctx.source : std::string("<stream>");
  msg += ": bit " + std::to_string(bit) + " (plane " + std::to_string(ctx.plane) + "): " + what;
  return {code, std::move(msg)};
}

Status ReadVisitor::EndsInside(const char* name) const {
  return ErrorAt(StatusCode::kTruncated, ctx_, in_.position(), std::string("stream ends inside ") + name);
}

Status WriteVisitor::Bits(int count, int& field, const char* name) {
  if (field < 0 || (count < 31 && field >= (1 << count)))
    return InvalidArgument(std::string("encoder: ") + name + " = " + std::to_string(field) + " does not fit " +
                           std::to_string(count) + " bits");
  out_.PutBits(static_cast<uint32_t>(field), count);
  return Status::Ok();
}

double FrameRateOf(const TemporalHeader& h) {
  const double rate = h.frame_rate + h.rate_sixteenths / 16.0;
  return h.frequency_offset ? rate * 1000.0 / 1001.0 : rate;
}

Status SetFrameRate(double fps, TemporalHeader& h) {
  if (!(fps > 0) || fps > 255.0 + 15.0 / 16.0 + 1e-9)
    return InvalidArgument("frame rate " + std::to_string(fps) + " cannot be sent (0 < rate < 256)");
  double best_error = 1e300;
  for (int offset = 0; offset <= 1; ++offset) {
    const double target = offset ? fps * 1001.0 / 1000.0 : fps;
    int sixteenths = static_cast<int>(std::lround(target * 16.0));
    if (sixteenths < 1) sixteenths = 1;
    if (sixteenths > 255 * 16 + 15) sixteenths = 255 * 16 + 15;
    TemporalHeader candidate = h;
    candidate.has_frame_rate = true;
    candidate.frame_rate = sixteenths / 16;
    candidate.rate_sixteenths = sixteenths % 16;
    candidate.frequency_offset = offset;
    const double error = std::fabs(FrameRateOf(candidate) - fps);
    if (error < best_error - 1e-12) {  // ties keep the plain rate
      best_error = error;
      h = candidate;
    }
  }
  return Status::Ok();
}

std::array<int, kNumGroups + 1> ChooseMaskTypes(const FapMask& mask, int partial_type, bool explicit_full_groups) {
  std::array<int, kNumGroups + 1> types{};
  for (const FapGroupInfo& g : AllFapGroups()) {
    int on = 0;
    for (int fap = g.first_fap; fap <= g.last_fap; ++fap) on += mask.test(static_cast<size_t>(fap - 1));
    int type = partial_type;
    if (on == 0) type = kGroupAbsent;
    else if (on == g.size() && !explicit_full_groups) type = kGroupAll;
    types[static_cast<size_t>(g.number)] = type;
  }
  return types;
}

}  // namespace fba::codec
