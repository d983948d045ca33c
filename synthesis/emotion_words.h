// The emotion-word table: Whissell's activation and evaluation ratings and emotion-wheel angle
// of about 140 words (C. M. Whissell, "The dictionary of affect in language", 1989, as tabulated
// for the emotion wheel of Cowie et al. 2001), each optionally tied to an archetype category.
// Users add or override words from a text file (format in synthesis/README.md).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "fba/status.h"

namespace fba::synthesis {

struct EmotionWord {
  std::string word;                  // lowercase
  std::optional<double> activation;  // Whissell scale, about 1..7
  std::optional<double> evaluation;  // Whissell scale, about 1..7
  std::optional<double> angle;       // degrees on the emotion wheel
  int category = 0;                  // archetype 1..6 the word belongs to; 0 = placed by angle
  std::string source;                // provenance, printed by `fba profiles`
};

inline constexpr size_t kMaxEmotionWords = 10000;

class WordTable {
 public:
  WordTable();  // the built-in table

  // Adds the words of a word file; a word already in the table is replaced.
  Status LoadText(std::string_view text, std::string_view source_name);

  const EmotionWord* Find(std::string_view word) const;  // case-insensitive
  const std::vector<EmotionWord>& all() const { return words_; }

 private:
  void Put(EmotionWord word);
  std::vector<EmotionWord> words_;
  std::unordered_map<std::string, size_t> index_;
};

}  // namespace fba::synthesis
