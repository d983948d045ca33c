// `fba bench --recognition --corpus DIR`: the real FAP tracks whose file names give the emotion
// (DIR/xface/*.fap, DIR/catalan/*.fap), labelled per file by the majority over the frames that show
// an expression, under both readings of Table 3's F5 column (synthesis/README.md §7.5).
#pragma once

#include <functional>
#include <string>

#include "fba/status.h"
#include "synthesis/emotion_words.h"
#include "synthesis/recognize.h"

namespace fba::bench {

// One row of the benchmark's long CSV: table, set, noise_px, row, column, value.
using BenchRow = std::function<void(const std::string&, const std::string&, const std::string&, const std::string&,
                                    const std::string&, const std::string&)>;

// Appends the tables `corpus` and `corpus_frames` (sets lower-lip-printed, lower-lip-physical) and
// their readable form to `report`.
Status AppendCorpusTables(const std::string& dir, const synthesis::WordTable& words,
                          const synthesis::RecognizerOptions& options, const BenchRow& row, std::string& report);

}  // namespace fba::bench
