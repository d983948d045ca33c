// The state the encoder and the decoder both keep between planes, one per part: D's ranges, the
// models, the closed-loop reconstruction and the current mask. Both sides change it through the
// same calls, so what the encoder assumes is what the decoder has. The low-level part of each is
// a channel (channel.h); the face adds its high-level values and D's left/right copy.
#pragma once

#include <cstdint>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "codec/channel.h"
#include "codec/plane_data.h"
#include "codec/prediction.h"
#include "codec/syntax.h"

namespace fba::codec {

// FAPs 3..68 in coding order (ascending: the face's order is its number order, §2.2).
std::span<const uint16_t> LowLevelFapOrder();

struct CodingState {
  RangeState ranges;
  CodingModels models;
  Reconstruction recon;
  FapMask mask;
  ChannelTables<kNumFaps + 1> low;           // the masked FAPs 3..68 (ascending), their tables and runs
  std::array<int64_t, kNumFaps + 1> step{};  // QP_i * fap_quant, [FAP number]
  // Left/right pairs with exactly one side masked: {from, to} (D's interpolateLR, §5.5).
  std::vector<std::pair<uint8_t, uint8_t>> mirror_copies;
  int fap_quant = 0;
  bool have_intra = false;

  const std::vector<uint16_t>& active_low() const { return low.active; }

  // An intra plane's face header takes effect: D's default reload test, the transmitted
  // min/max, the new mask, fresh models (§5.4, §6.4). Returns true if defaults were reloaded.
  bool ApplyIntraHeader(const IntraFaceHeader& h);

  int active_count() const {
    return static_cast<int>(low.active.size()) + (mask.test(0) ? 1 : 0) + (mask.test(1) ? 1 : 0);
  }
};

// Symbols of a frame from its values (encoder), updating the reconstruction. `frame_label`
// prefixes any error ("frame 12: ...").
Status FrameToSymbols(const FapFrame& frame, bool intra, CodingState& state, PlaneSymbols& symbols,
                      const std::string& frame_label);
// True when coding `frame` as a P plane would leave the reconstruction as it is (every
// low-level level and every high-level difference 0) and its def/init_face flags are 0: a
// decoder that skips the frame (skip_frames) then outputs exactly what coding it would give.
bool PredictedFrameIsStatic(const FapFrame& frame, const CodingState& state);
// Values from decoded symbols (decoder), updating the reconstruction: the high-level ones,
// then the low-level ones. The low-level step is all or nothing: a value that leaves the
// 32-bit range leaves the reconstruction (which is also the held output) as it was.
Status HighLevelSymbolsToRecon(const PlaneSymbols& symbols, bool intra, CodingState& state);
Status LowLevelSymbolsToRecon(const PlaneSymbols& symbols, bool intra, CodingState& state);

// The body's state (fba-bap.md §1.4, §3): kept apart from the face's and touched only by planes
// with body data, so an intra face plane does not reset the body nor the other way round.
struct BodyCodingState {
  BodyRanges ranges;   // D has no default BAP ranges: only transmitted codes set them (§2.4)
  BodyModels models;
  std::array<int32_t, kNumBaps + 1> recon{};  // [BAP number]: the prediction, and D's held output
  BapMask mask;
  ChannelTables<kNumBaps + 1> tables;         // the masked BAPs in coding order, their tables and runs
  std::array<int64_t, kNumBaps + 1> step{};   // BQP * bap_pred_scale[bap_quant], [BAP number]
  int bap_quant = 0;
  BqpTable table = BqpTable::kReference;  // nothing in the stream says which (§6.2): the caller's choice
  bool have_intra = false;
  std::array<BapMask, kNumMinMaxSets> ranges_sent{};  // [set]: the BAPs whose codes that set has carried

  explicit BodyCodingState(BqpTable bqp_table = BqpTable::kReference) : table(bqp_table) {}
  const std::vector<uint16_t>& active() const { return tables.active; }

  // An intra plane's body header takes effect: the transmitted min/max (ranges not sent are kept,
  // unrescaled), the new mask, bap_quant and steps, fresh models (§2.4, §3.2).
  void ApplyIntraHeader(const IntraBodyHeader& h);
  // The first BAP (in coding order) that `h` masks although one of its four ranges was never
  // transmitted, in this header or an earlier one, or 0. D has no default BAP ranges and its
  // initial ones are unknown (§2.4, §3.6): a stream that relies on them cannot be decoded.
  int FirstBapWithoutRanges(const IntraBodyHeader& h) const;
};

// The body's twins of FrameToSymbols and LowLevelSymbolsToRecon.
Status BodyFrameToSymbols(const BapFrame& frame, bool intra, BodyCodingState& state, BodySymbols& symbols,
                          const std::string& frame_label);
Status BodySymbolsToRecon(const BodySymbols& symbols, bool intra, BodyCodingState& state);
// PredictedFrameIsStatic for the body part: every masked BAP's P level is 0.
bool PredictedBodyFrameIsStatic(const BapFrame& frame, const BodyCodingState& state);

}  // namespace fba::codec
