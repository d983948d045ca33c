// `fba bench --recognition`: how well the profiles, inverted, recognise what they synthesise, and
// what they say about real labelled FAP tracks (synthesis/README.md §7 gives the definitions).
//
//  * Closed loop: every archetype at its own activation and at activations 2..7, and every word of
//    the word table with a published activation, synthesised (onset, apex, offset between neutral
//    stretches) at several seeds, reduced to the FAPs the feature-point analysis measures (Table 2,
//    which are exactly Table 3's FAPs), with Gaussian noise in FAP units equivalent to landmark
//    noise of sigma pixels on the default face rendered at 512 x 512, then recognised frame by frame.
//  * The threshold: the calibration seeds give the table of neutral frames called "none" and apex
//    frames recognised right against the threshold, and the documented rule picks one.
//  * Real tracks: the per-file majority label and the frames per label of .fap files under a folder.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fba/status.h"
#include "synthesis/profile.h"

namespace fba::bench {

// How the closed loop's synthesised tracks reach the recognizer:
//  * kFapUnits: the FAPs Table 2 measures, with the landmark noise expressed in FAP units (each
//    Table 2 distance carries sqrt(2) sigma pixels; the model of synthesis/README.md §7.4);
//  * kPoints: through feature points — every feature point of the default face posed as the
//    rasterizer poses it (`fba render --points-out`), with Gaussian landmark noise of sigma
//    pixels of a 512 x 512 render on each coordinate (3-D, model units), then the feature-point
//    analysis (fba/analysis, the model fit, the neutral reference the mean of the neutral lead-in)
//    and the recognizer.
enum class LoopPath { kFapUnits, kPoints };
std::string_view LoopPathName(LoopPath path);  // "fap-units", "points"

// Each closed-loop track is neutral for its first 0.6 s at 25 fps (before the onset): 15 frames.
inline constexpr int kLeadInFrames = 15;

struct RecognitionBenchOptions {
  std::vector<LoopPath> paths = {LoopPath::kFapUnits, LoopPath::kPoints};
  std::vector<uint64_t> seeds = {1, 2, 3};         // the measured (test) seeds
  std::vector<uint64_t> calibration_seeds = {101};  // the seeds the threshold is chosen on (none: the default)
  std::vector<double> noise_px = {0, 1, 2};
  double calibration_noise_px = 1;  // the threshold rule is applied at this noise
  std::string corpus_dir;           // folder with xface/ and catalan/ .fap files; empty: none
  bool timing = true;
  synthesis::LowerLipReading lower_lip = synthesis::LowerLipReading::kAsPrinted;
  bool wheel_blends = true;
  // Only the six archetypes, each at activations 2 and 7, and every tenth word: the check set that
  // tests recompute quickly (CheckOptions()).
  bool item_subset = false;
  // kPoints: the analysis' neutral reference is the mean of this many first frames (all neutral:
  // at most kLeadInFrames); those frames are not scored, their estimates sharing its noise.
  int neutral_frames = kLeadInFrames;
};

// The check set: the points loop on the item subset, seed 1, noise 0 and 1 px, no calibration
// (the library's default threshold). Its CSV is committed beside the full run and recomputed by
// tests/bench.
RecognitionBenchOptions CheckOptions();

// Pixels per FAP unit of each FAPU on the default face rendered at size x size with the framing
// camera (fba/render): IRISD, ES, ENS, MNS, MW in that order.
struct FapUnitPixels {
  double irisd = 0, es = 0, ens = 0, mns = 0, mw = 0;
};
FapUnitPixels DefaultFacePixelsPerUnit(int size);

struct RecognitionBenchResult {
  // Long form: table,set,noise_px,row,column,value. set: the path and the seeds, "fap-units" or
  // "points" (the test seeds) and "fap-units-calibration" or "points-calibration".
  std::string csv;
  std::string svg;
  std::string report;            // the readable tables for stdout
  double chosen_threshold = 0;   // what the rule picks from the fap-units calibration table
  double points_chosen_threshold = -1;  // the same rule on the points loop's calibration (-1: not run)
  double frames_per_second = 0;  // Recognizer::Recognize, one thread (0 without timing)
  double analysis_frames_per_second = 0;  // the points loop's analysis (fit), one thread
};

Result<RecognitionBenchResult> RunRecognitionBench(const RecognitionBenchOptions& options);

}  // namespace fba::bench
