#include "codec/syntax.h"

namespace fba::codec {

Status ErrorAt(StatusCode code, const ErrorContext& ctx, uint64_t bit, const std::string& what) {
  std::string msg = ctx.source ? *ctx.source : std::string("<stream>");
  msg += ": bit " + std::to_string(bit) + " (plane " + std::to_string(ctx.plane) + "): " + what;
  return {code, std::move(msg)};
}

Status WriteVisitor::Bits(int count, int& field, const char* name) {
  if (field < 0 || (count < 31 && field >= (1 << count)))
    return InvalidArgument(std::string("encoder: ") + name + " = " + std::to_string(field) + " does not fit " +
                           std::to_string(count) + " bits");
  out_.PutBits(static_cast<uint32_t>(field), count);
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
