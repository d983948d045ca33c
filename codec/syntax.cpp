#include "codec/syntax.h"

#include <cmath>
#include <numeric>

namespace fba::codec {
namespace {

// The face's mask groups: FAP numbers in ascending order, cut at the group boundaries.
struct FaceGroups {
  std::array<uint16_t, kNumFaps> numbers{};
  std::array<std::span<const uint16_t>, kNumGroups> groups{};
  FaceGroups() {
    std::iota(numbers.begin(), numbers.end(), uint16_t{1});
    for (const FapGroupInfo& g : AllFapGroups())
      groups[static_cast<size_t>(g.number - 1)] =
          std::span<const uint16_t>(numbers).subspan(static_cast<size_t>(g.first_fap - 1), static_cast<size_t>(g.size()));
  }
};

// The body's: the 24 groups of the BAP table, members in coding order.
struct BodyGroups {
  std::array<std::span<const uint16_t>, kNumBapGroups> groups{};
  BodyGroups() {
    for (const BapGroupInfo& g : AllBapGroups()) groups[static_cast<size_t>(g.number - 1)] = g.members;
  }
};

}  // namespace

const PartSyntax& FaceSyntax() {
  static const FaceGroups groups;
  static const PartSyntax syntax{"fap_quant",
                                 "marker_bit before fap_mask_type",
                                 "fap_mask_type",
                                 "fap_group_mask",
                                 "fba_suggested_gender",
                                 "fba_object_coding_type",
                                 "fba_object_coding_type 1 (DCT/segment coding) is not supported; only predictive "
                                 "coding is",
                                 groups.groups,
                                 /*first_range_group=*/1,  // group 1 (visemes, expressions) has no ranges
                                 /*mask_type_2_legal=*/true};
  return syntax;
}

const PartSyntax& BodySyntax() {
  static const BodyGroups groups;
  static const PartSyntax syntax{"bap_quant",
                                 "marker_bit before bap_mask_type",
                                 "bap_mask_type",
                                 "bap_group_mask",
                                 "suggested_gender (body)",
                                 "coding_type (body)",
                                 "body coding_type 1 (DCT) is not supported; only predictive coding is",
                                 groups.groups,
                                 /*first_range_group=*/0,
                                 /*mask_type_2_legal=*/false};
  return syntax;
}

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

namespace {

template <size_t kGroups, class Mask>
std::array<int, kGroups + 1> MaskTypesOf(const PartSyntax& syntax, const Mask& mask, int partial_type,
                                         bool explicit_full_groups) {
  std::array<int, kGroups + 1> types{};
  for (size_t g = 0; g < syntax.groups.size(); ++g) {
    size_t on = 0;
    for (const uint16_t slot : syntax.groups[g]) on += mask.test(static_cast<size_t>(slot - 1));
    int type = partial_type;
    if (on == 0) type = kGroupAbsent;
    else if (on == syntax.groups[g].size() && !explicit_full_groups) type = kGroupAll;
    types[g + 1] = type;
  }
  return types;
}

}  // namespace

std::array<int, kNumGroups + 1> ChooseMaskTypes(const FapMask& mask, int partial_type, bool explicit_full_groups) {
  return MaskTypesOf<kNumGroups>(FaceSyntax(), mask, partial_type, explicit_full_groups);
}

std::array<int, kNumBapGroups + 1> ChooseBapMaskTypes(const BapMask& mask, bool explicit_full_groups) {
  return MaskTypesOf<kNumBapGroups>(BodySyntax(), mask, kGroupMask, explicit_full_groups);
}

}  // namespace fba::codec
