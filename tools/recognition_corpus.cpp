#include "tools/recognition_corpus.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "fba/fap_file.h"
#include "fba/fap_table.h"
#include "synthesis/profile.h"

namespace fba::bench {
namespace {

namespace syn = fba::synthesis;

struct CorpusFile {
  std::string name;      // relative path
  int expected = -1;     // -1: the name gives no archetype
  syn::LabelCounts counts;
};

// An archetype named by the file: a token of its stem equal to an archetype's name, or its first
// three letters or more ("dis", "surp" in the catalan files).
int ExpectedFromName(const std::filesystem::path& path) {
  std::string stem = path.stem().string();
  for (char& c : stem) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  size_t start = 0;
  while (start <= stem.size()) {
    size_t end = stem.find_first_of("_-. ", start);
    if (end == std::string::npos) end = stem.size();
    const std::string token = stem.substr(start, end - start);
    for (int a = 1; a <= syn::kNumArchetypes && token.size() >= 3; ++a)
      if (std::string(ExpressionName(a)).starts_with(token)) return a;
    start = end + 1;
  }
  return -1;
}

Result<std::vector<CorpusFile>> RunCorpus(const std::string& dir, const syn::Recognizer& recognizer) {
  std::vector<std::filesystem::path> paths;
  std::error_code ec;
  for (const char* sub : {"catalan", "xface"}) {
    const std::filesystem::path folder = std::filesystem::path(dir) / sub;
    if (!std::filesystem::is_directory(folder, ec)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
      if (entry.path().extension() == ".fap") paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());
  std::vector<CorpusFile> files;
  for (const auto& path : paths) {
    FBA_ASSIGN_OR_RETURN(const FapReadResult read, ReadFapFile(path.string()));
    const syn::TrackRecognition recognition = syn::RecognizeTrack(read.track, recognizer);
    CorpusFile file;
    file.name = path.parent_path().filename().string() + "/" + path.filename().string();
    file.expected = ExpectedFromName(path);
    file.counts = syn::CountLabels(read.track, recognition, recognizer);
    files.push_back(file);
  }
  return files;
}

}  // namespace

Status AppendCorpusTables(const std::string& dir, const syn::WordTable& words, const syn::RecognizerOptions& options,
                          const BenchRow& row, std::string& report) {
  // The real tracks under both readings of Table 3's F5 column (profile.h, LowerLipReading).
  for (const syn::LowerLipReading reading : {syn::LowerLipReading::kAsPrinted, syn::LowerLipReading::kPhysical}) {
    const std::string set = reading == syn::LowerLipReading::kPhysical ? "lower-lip-physical" : "lower-lip-printed";
    FBA_ASSIGN_OR_RETURN(const syn::Recognizer corpus_recognizer,
                         syn::Recognizer::Create(syn::ProfileSet(reading), words, options));
    FBA_ASSIGN_OR_RETURN(const std::vector<CorpusFile> files, RunCorpus(dir, corpus_recognizer));
    report += "Real tracks (" + dir + ", " + set +
              "): the majority among the recognised frames of those showing an expression\n";
    for (const CorpusFile& f : files) {
      const std::string expected = f.expected > 0 ? std::string(ExpressionName(f.expected)) : "-";
      const std::string majority(syn::LabelName(f.counts.recognised_majority));
      row("corpus", set, "", f.name, "expected", expected);
      row("corpus", set, "", f.name, "majority_recognised", majority);
      row("corpus", set, "", f.name, "majority_with_none", std::string(syn::LabelName(f.counts.majority)));
      row("corpus", set, "", f.name, "expressive_frames", std::to_string(f.counts.expressive_frames));
      if (f.expected > 0) row("corpus", set, "", f.name, "right", f.counts.recognised_majority == f.expected ? "1" : "0");
      char line[200];
      std::snprintf(line, sizeof line, "  %-24s expected %-9s majority %-9s (%zu of %zu frames recognised)  ",
                    f.name.c_str(), expected.c_str(), majority.c_str(), f.counts.recognised_frames,
                    f.counts.expressive_frames);
      report += line;
      for (int label = 0; label <= syn::kNumArchetypes; ++label) {
        const size_t count = f.counts.frames[static_cast<size_t>(label)];
        row("corpus_frames", set, "", f.name, std::string(syn::LabelName(label)), std::to_string(count));
        if (count) report += std::string(syn::LabelName(label)) + " " + std::to_string(count) + " ";
      }
      report += "\n";
    }
    report += "\n";
  }
  return Status::Ok();
}

}  // namespace fba::bench
