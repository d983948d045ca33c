#include "synthesis/emotion_words.h"

#include "fba/fap_table.h"
#include "synthesis/archetype_data.h"
#include "synthesis/text_lines.h"

namespace fba::synthesis {
namespace {

constexpr double kNo = -1;  // the published table has no value here

struct BuiltInWord {
  const char* word;
  double activation, evaluation, angle;
  int category;
  const char* note;
};

// Whissell 1989 as tabulated for the emotion wheel (activation, evaluation, angle in degrees).
// The tabulation names each archetype with an alternative form (fear/afraid, joy/happy, ...);
// both forms are rows here. Misspellings of the tabulation are corrected (the note says how it
// was printed). Categories: each archetype word and its alternative form, and the paper's §4.1
// examples: worried/terrified in fear (disdain, repulsion in disgust are added below).
constexpr BuiltInWord kWhissellWords[] = {
    {"accepting", kNo, kNo, 0, 0, ""},
    {"adventurous", 4.2, 5.9, 270.7, 0, ""},
    {"affectionate", 4.7, 5.4, 52.3, 0, ""},
    {"afraid", 4.9, 3.4, 70.3, kFear, ""},
    {"aggressive", 5.9, 2.9, 232, 0, "printed 'agressive'"},
    {"agreeable", 4.3, 5.2, 5, 0, ""},
    {"amazed", 5.9, 5.5, 152, 0, ""},
    {"ambivalent", 3.2, 4.2, 144.7, 0, ""},
    {"amused", 4.9, 5, 321, 0, ""},
    {"anger", 4.2, 2.7, 212, kAnger, ""},
    {"angry", 4.2, 2.7, 212, kAnger, ""},
    {"annoyed", 4.4, 2.5, 200.6, 0, ""},
    {"antagonistic", 5.3, 2.5, 220, 0, ""},
    {"anticipatory", 3.9, 4.7, 257, 0, ""},
    {"anxious", 6, 2.3, 78.3, 0, ""},
    {"apathetic", 3, 4.3, 90, 0, ""},
    {"apprehensive", kNo, kNo, 83.3, 0, ""},
    {"ashamed", 3.2, 2.3, 83.3, 0, ""},
    {"astonished", 5.9, 4.7, 148, 0, ""},
    {"attentive", 5.3, 4.3, 322.4, 0, ""},
    {"awed", kNo, kNo, 156.7, 0, ""},
    {"bashful", 2, 2.7, 74.7, 0, ""},
    {"bewildered", 3.1, 2.3, 140.3, 0, ""},
    {"bitter", 6.6, 4, 186, 0, ""},
    {"boastful", 3.7, 3, 257.3, 0, ""},
    {"bored", 2.7, 3.2, 136, 0, ""},
    {"calm", 2.5, 5.5, 37, 0, ""},
    {"cautious", 3.3, 4.9, 77.7, 0, ""},
    {"cheerful", 5.2, 5, 25.7, 0, ""},
    {"confused", 4.8, 3, 141.3, 0, ""},
    {"contemptuous", 3.8, 2.4, 192, 0, "printed 'contemtuous'"},
    {"content", 4.8, 5.5, 338.3, 0, ""},
    {"contrary", 2.9, 3.7, 184.3, 0, ""},
    {"cooperative", 3.1, 5.1, 340.7, 0, ""},
    {"critical", 4.9, 2.8, 193.7, 0, ""},
    {"curious", 5.2, 4.2, 261, 0, ""},
    {"daring", 5.3, 4.4, 260.1, 0, ""},
    {"defiant", 4.4, 2.8, 230.7, 0, ""},
    {"delighted", 4.2, 6.4, 318.6, 0, ""},
    {"demanding", 5.3, 4, 244, 0, ""},
    {"depressed", 4.2, 3.1, 125.3, 0, ""},
    {"despairing", 4.1, 2, 133, 0, ""},
    {"disagreeable", 5, 3.7, 176.4, 0, ""},
    {"disappointed", 5.2, 2.4, 136.7, 0, ""},
    {"discouraged", 4.2, 2.9, 138, 0, "printed 'disciuraged'"},
    {"disgust", 5, 3.2, 161.3, kDisgust, ""},
    {"disgusted", 5, 3.2, 161.3, kDisgust, ""},
    {"disinterested", 2.1, 2.4, 127.3, 0, ""},
    {"disobedient", kNo, kNo, 242.7, 0, ""},
    {"displeased", kNo, kNo, 181.5, 0, ""},
    {"dissatisfied", 4.6, 2.7, 183, 0, ""},
    {"distrustful", 3.8, 2.8, 185, 0, ""},
    {"eager", 5, 5.1, 311, 0, ""},
    {"ecstatic", 5.2, 5.5, 286, 0, ""},
    {"elated", kNo, kNo, 311, 0, ""},
    {"embarrassed", 4.4, 3.1, 75.3, 0, ""},
    {"empty", 3.1, 3.8, 120.3, 0, ""},
    {"enthusiastic", 5.1, 4.8, 313.7, 0, ""},
    {"envious", 5.3, 2, 160.3, 0, ""},
    {"exasperated", kNo, kNo, 239.7, 0, ""},
    {"expectant", kNo, kNo, 257.3, 0, ""},
    {"fear", 4.9, 3.4, 70.3, kFear, ""},
    {"forlorn", kNo, kNo, 85, 0, ""},
    {"furious", 5.6, 3.7, 221.3, 0, ""},
    {"generous", kNo, kNo, 328, 0, ""},
    {"gleeful", 5.3, 4.8, 307, 0, ""},
    {"gloomy", 2.4, 3.2, 132.7, 0, ""},
    {"greedy", 4.9, 3.4, 249, 0, ""},
    {"grief-stricken", kNo, kNo, 127.3, 0, ""},
    {"grouchy", 4.4, 2.9, 230, 0, ""},
    {"guilty", 4, 1.1, 102.3, 0, ""},
    {"happy", 5.3, 5.3, 323.7, kJoy, ""},
    {"helpless", 3.5, 2.8, 80, 0, ""},
    {"hesitant", kNo, kNo, 134, 0, "printed 'hesistant'"},
    {"hopeful", 4.7, 5.2, 298, 0, ""},
    {"hopeless", 4, 3.1, 124.7, 0, ""},
    {"hostile", 4, 1.7, 222, 0, ""},
    {"humiliated", kNo, kNo, 84, 0, ""},
    {"impatient", 3.4, 3.2, 230.3, 0, ""},
    {"impulsive", 3.1, 4.8, 255, 0, ""},
    {"indecisive", 3.4, 2.7, 134, 0, ""},
    {"indignant", kNo, kNo, 175, 0, ""},
    {"inquisitive", kNo, kNo, 267.7, 0, ""},
    {"interested", kNo, kNo, 315.7, 0, ""},
    {"intolerant", 3.1, 2.7, 185, 0, ""},
    {"irritated", 5.5, 3.3, 202.3, 0, ""},
    {"jealous", 6.1, 3.4, 184.7, 0, ""},
    {"joy", 5.3, 5.3, 323.7, kJoy, "the archetype joy itself uses 5.4, see ArchetypeActivation"},
    {"joyful", 5.4, 6.1, 323.4, 0, ""},
    {"loath", 3.5, 2.9, 193, 0, ""},
    {"lonely", 3.9, 3.3, 88.3, 0, ""},
    {"meek", 3, 4.3, 91, 0, ""},
    {"nervous", 5.9, 3.1, 86, 0, ""},
    {"obedient", 3.1, 4.7, 57.7, 0, ""},
    {"obliging", 2.7, 3, 43.3, 0, ""},
    {"outraged", 4.3, 3.2, 225.3, 0, "printed 'outgraged'"},
    {"panicky", 5.4, 3.6, 67.7, 0, "printed 'panickly'"},
    {"patient", 3.3, 3.8, 39.7, 0, ""},
    {"pensive", 3.2, 5, 76.7, 0, ""},
    {"playful", kNo, kNo, 269.7, 0, ""},
    {"pleased", 5.3, 5.1, 328, 0, ""},
    {"possessive", 4.7, 2.8, 247.7, 0, "printed 'possesive'"},
    {"proud", 4.7, 5.3, 262, 0, ""},
    {"puzzled", 2.6, 3.8, 138, 0, ""},
    {"quarrelsome", 4.6, 2.6, 229.7, 0, ""},
    {"rebellious", 5.2, 4, 237, 0, ""},
    {"rejected", 5, 2.9, 136, 0, ""},
    {"remorseful", 3.1, 2.2, 123.3, 0, ""},
    {"resentful", 5.1, 3, 176.7, 0, ""},
    {"revolted", kNo, kNo, 181.3, 0, ""},
    {"sad", 3.8, 2.4, 108.5, kSadness, ""},
    {"sadness", 3.8, 2.4, 108.5, kSadness, ""},
    {"sarcastic", 4.8, 2.7, 235.3, 0, ""},
    {"satisfied", 4.1, 4.9, 326.7, 0, ""},
    {"scared", kNo, kNo, 66.7, 0, ""},
    {"scornful", 5.4, 4.9, 227, 0, ""},
    {"self-conscious", kNo, kNo, 83.3, 0, ""},
    {"self-controlled", 4.4, 5.5, 326.3, 0, ""},
    {"serene", 4.3, 4.4, 12.3, 0, ""},
    {"shy", kNo, kNo, 72, 0, ""},
    {"sociable", 4.8, 5.3, 296.7, 0, ""},
    {"sorrowful", 4.5, 3.1, 112.7, 0, ""},
    {"stubborn", 4.9, 3.1, 190.4, 0, ""},
    {"submissive", 3.4, 3.1, 73, 0, ""},
    {"surprise", 6.5, 5.2, 146.7, kSurprise, ""},
    {"surprised", 6.5, 5.2, 146.7, kSurprise, ""},
    {"suspicious", 4.4, 3, 182.7, 0, ""},
    {"sympathetic", 3.6, 3.2, 331.3, 0, ""},
    {"terrified", 6.3, 3.4, 75.7, kFear, ""},
    {"timid", kNo, kNo, 65, 0, ""},
    {"tolerant", kNo, kNo, 350.7, 0, ""},
    {"trusting", 3.4, 5.2, 345.7, 0, ""},
    {"unaffectionate", 3.6, 2.1, 227.3, 0, ""},
    {"uncertain", kNo, kNo, 139.7, 0, ""},
    {"uncooperative", kNo, kNo, 191.7, 0, ""},
    {"unfriendly", 4.3, 1.6, 188, 0, ""},
    {"unhappy", kNo, kNo, 129, 0, ""},
    {"unreceptive", kNo, kNo, 170, 0, ""},
    {"unsympathetic", kNo, kNo, 165.6, 0, ""},
    {"vacillating", kNo, kNo, 137.3, 0, ""},
    {"vengeful", kNo, kNo, 186, 0, ""},
    {"watchful", kNo, kNo, 133.3, 0, ""},
    {"wondering", 3.3, 5.2, 249.7, 0, ""},
    {"worried", 3.9, 2.9, 126, kFear, ""},
};

// Words the paper names that the tabulation lacks: noun forms share the figures of their
// adjective; disdain and repulsion (paper §4.1, disgust category) have no published activation.
constexpr BuiltInWord kPaperWords[] = {
    {"worry", 3.9, 2.9, 126, kFear, "Whissell 1989, figures of 'worried'; fear category per paper section 4.1"},
    {"terror", 6.3, 3.4, 75.7, kFear,
     "Whissell 1989, figures of 'terrified'; fear category per paper section 4.1"},
    {"happiness", 5.3, 5.3, 323.7, kJoy, "Whissell 1989, figures of 'happy'"},
    {"delight", 4.2, 6.4, 318.6, 0, "Whissell 1989, figures of 'delighted'"},
    {"patience", 3.3, 3.8, 39.7, 0, "Whissell 1989, figures of 'patient'"},
    {"bashfulness", 2, 2.7, 74.7, 0, "Whissell 1989, figures of 'bashful'"},
    {"guilt", 4, 1.1, 102.3, 0, "Whissell 1989, figures of 'guilty'"},
    {"disdain", kNo, kNo, kNo, kDisgust, "disgust category per paper section 4.1; not in Whissell's table"},
    {"repulsion", kNo, kNo, kNo, kDisgust, "disgust category per paper section 4.1; not in Whissell's table"},
};

std::optional<double> Known(double value) { return value == kNo ? std::nullopt : std::optional<double>(value); }

std::optional<int> ParseCategory(std::string_view field) {
  const std::string lower = Lowercase(field);
  for (int archetype = 1; archetype <= kNumArchetypes; ++archetype)
    if (lower == ExpressionName(archetype)) return archetype;
  return std::nullopt;
}

}  // namespace

WordTable::WordTable() {
  for (const BuiltInWord& w : kWhissellWords) {
    std::string source = "Whissell 1989";
    if (*w.note) source += std::string(" (") + w.note + ")";
    Put({w.word, Known(w.activation), Known(w.evaluation), Known(w.angle), w.category, source});
  }
  for (const BuiltInWord& w : kPaperWords)
    Put({w.word, Known(w.activation), Known(w.evaluation), Known(w.angle), w.category, w.note});
}

void WordTable::Put(EmotionWord word) {
  if (const auto it = index_.find(word.word); it != index_.end()) {
    words_[it->second] = std::move(word);
    return;
  }
  index_[word.word] = words_.size();
  words_.push_back(std::move(word));
}

const EmotionWord* WordTable::Find(std::string_view word) const {
  const auto it = index_.find(Lowercase(word));
  return it == index_.end() ? nullptr : &words_[it->second];
}

Status WordTable::LoadText(std::string_view text, std::string_view source_name) {
  FBA_ASSIGN_OR_RETURN(std::vector<TextLine> lines, SplitTextLines(text, source_name));
  std::vector<EmotionWord> parsed;
  for (const TextLine& line : lines) {
    const auto& f = line.fields;
    auto error = [&](const std::string& message) { return LineError(source_name, line.number, message); };
    if (f.size() != 4 && f.size() != 5)
      return error("expected 'WORD ACTIVATION EVALUATION ANGLE [CATEGORY]' ('-' for an unknown number)");
    EmotionWord word;
    word.word = Lowercase(f[0]);
    for (char c : word.word)
      if (!((c >= 'a' && c <= 'z') || c == '-' || c == '_'))
        return error("word '" + std::string(f[0]) + "' may hold only letters, '-' and '_'");
    if (word.word.size() > 64) return error("word longer than 64 characters");
    if (word.word == "neutral") return error("'neutral' is reserved");
    auto number = [&](std::string_view field, const char* what, double low,
                      double high) -> Result<std::optional<double>> {
      if (field == "-") return std::optional<double>();
      const auto value = ParseDouble(field);
      if (!value || *value < low || *value > high)
        return error(std::string(what) + " '" + std::string(field) + "' is not '-' or a number in [" +
                     std::to_string(static_cast<int>(low)) + ", " + std::to_string(static_cast<int>(high)) + "]");
      return std::optional<double>(*value);
    };
    FBA_ASSIGN_OR_RETURN(word.activation, number(f[1], "activation", 0, 10));
    FBA_ASSIGN_OR_RETURN(word.evaluation, number(f[2], "evaluation", 0, 10));
    FBA_ASSIGN_OR_RETURN(word.angle, number(f[3], "angle", 0, 360));
    if (word.activation && *word.activation <= 0) return error("activation must be greater than 0");
    if (f.size() == 5) {
      const auto category = ParseCategory(f[4]);
      if (!category)
        return error("category '" + std::string(f[4]) +
                     "' is not an archetype (joy, sadness, anger, fear, disgust, surprise)");
      word.category = *category;
    }
    if (!word.category && !word.angle)
      return error("word '" + word.word + "' needs an angle or a category to be placed");
    if (parsed.size() + words_.size() >= kMaxEmotionWords)
      return error("more than " + std::to_string(kMaxEmotionWords) + " words");
    word.source = std::string(source_name) + ":" + std::to_string(line.number);
    parsed.push_back(std::move(word));
  }
  for (EmotionWord& word : parsed) Put(std::move(word));
  return Status::Ok();
}

}  // namespace fba::synthesis
