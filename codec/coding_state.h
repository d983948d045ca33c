// The state the encoder and the decoder both keep between planes: D's ranges, the models, the
// closed-loop reconstruction and the current mask. Both sides change it through the same calls,
// so what the encoder assumes is what the decoder has.
#pragma once

#include <cstdint>
#include <array>
#include <utility>
#include <vector>

#include "codec/plane_data.h"
#include "codec/prediction.h"
#include "codec/syntax.h"

namespace fba::codec {

struct CodingState {
  RangeState ranges;
  CodingModels models;
  Reconstruction recon;
  FapMask mask;
  std::vector<uint8_t> active_low;  // masked FAPs 3..68, ascending
  std::array<int64_t, kNumFaps + 1> step{};  // QP_i * fap_quant, [FAP number]
  // What reconstructing the i-th masked FAP from its symbol takes, in coding order: level =
  // symbol + min, value = level * scale (plus the prediction in P planes), scale = the step or
  // 1 when lossless. |level * scale| <= 1860 * 512 for any symbol of the range. Set with
  // active_low at each intra plane.
  std::array<int32_t, kNumFaps + 1> low_intra_min{};
  std::array<int32_t, kNumFaps + 1> low_pred_min{};
  std::array<int32_t, kNumFaps + 1> low_scale{};
  // The masked FAPs as runs of consecutive numbers (a face mask has a handful): the run's
  // FAPs first_fap.. are coded as first_index.., so the P-plane reconstruction walks both the
  // coding-order tables and the reconstruction in memory order, and vectorises.
  struct MaskRun {
    uint8_t first_fap;
    uint8_t first_index;
    uint8_t length;
  };
  std::vector<MaskRun> mask_runs;
  // Left/right pairs with exactly one side masked: {from, to} (D's interpolateLR, §5.5).
  std::vector<std::pair<uint8_t, uint8_t>> mirror_copies;
  int fap_quant = 0;
  bool have_intra = false;

  // An intra plane's face header takes effect: D's default reload test, the transmitted
  // min/max, the new mask, fresh models (§5.4, §6.4). Returns true if defaults were reloaded.
  bool ApplyIntraHeader(const IntraFaceHeader& h);

  int active_count() const {
    return static_cast<int>(active_low.size()) + (mask.test(0) ? 1 : 0) + (mask.test(1) ? 1 : 0);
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

}  // namespace fba::codec
