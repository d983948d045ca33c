#include "tools/bench_inputs.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "fba/fap_file.h"
#include "synthesis/synthesize.h"
#include "synthesis/timeline.h"
#include "tools/data/embedded.h"

namespace fba::bench {
namespace {

Result<BenchInput> Synthesized(std::string name, const synthesis::Timeline& timeline) {
  synthesis::SynthOptions options;
  options.seed = kDefaultSeed;
  options.track_name = name;
  FBA_ASSIGN_OR_RETURN(FapTrack track, synthesis::SynthesizeTimeline(timeline, options));
  return BenchInput{std::move(name), std::move(track)};
}

Status AddFile(const std::string& path, const std::string& name, LoadedInputs& out) {
  FapReadOptions options;
  options.source_name = path;
  FBA_ASSIGN_OR_RETURN(FapReadResult read, ReadFapFile(path, options));
  out.warnings.insert(out.warnings.end(), read.warnings.begin(), read.warnings.end());
  out.inputs.push_back({name, std::move(read.track)});
  return Status::Ok();
}

}  // namespace

Result<LoadedInputs> DefaultInputs() {
  LoadedInputs out;
  FapReadOptions options;
  options.source_name = "demo.fap (embedded)";
  FBA_ASSIGN_OR_RETURN(FapReadResult demo, ReadFapText(cli::embedded::DemoFap(), options));
  out.warnings = demo.warnings;
  out.inputs.push_back({"demo.fap", std::move(demo.track)});
  for (int e = 1; e < kNumExpressions; ++e) {
    synthesis::EmotionRequest request;
    request.name = std::string(ExpressionName(e));
    FBA_ASSIGN_OR_RETURN(BenchInput input, Synthesized("synth:" + request.name,
                                                       synthesis::SingleEmotionTimeline(request, kArchetypeSeconds)));
    out.inputs.push_back(std::move(input));
  }
  FBA_ASSIGN_OR_RETURN(BenchInput mixed, Synthesized("synth:mixed", synthesis::DefaultMixedTimeline()));
  out.inputs.push_back(std::move(mixed));
  FBA_ASSIGN_OR_RETURN(const synthesis::Timeline holds, synthesis::ParseTimeline(kHoldsTimeline, "synth:holds"));
  FBA_ASSIGN_OR_RETURN(BenchInput held, Synthesized("synth:holds", holds));
  out.inputs.push_back(std::move(held));
  return out;
}

Result<std::vector<std::filesystem::path>> FilesBelow(const std::string& folder, std::string_view extension) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (it->is_regular_file(ec) && it->path().extension() == extension) files.push_back(it->path());
  if (ec) return IoError(folder + ": cannot list the folder: " + ec.message());
  std::sort(files.begin(), files.end());
  return files;
}

Result<LoadedInputs> LoadInputs(const std::vector<std::string>& paths) {
  namespace fs = std::filesystem;
  LoadedInputs out;
  for (const std::string& path : paths) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      FBA_ASSIGN_OR_RETURN(const std::vector<fs::path> files, FilesBelow(path, ".fap"));
      if (files.empty()) return InvalidArgument(path + ": no .fap files in the folder");
      for (const fs::path& f : files)
        FBA_RETURN_IF_ERROR(AddFile(f.string(), f.lexically_relative(path).generic_string(), out));
    } else {
      FBA_RETURN_IF_ERROR(AddFile(path, fs::path(path).filename().string(), out));
    }
  }
  return out;
}

}  // namespace fba::bench
