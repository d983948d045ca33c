// `fba demo`: plays the track that ships inside the binary (tools/data/demo.fap). For now it
// reads and summarises it; later issues put synthesis, the codec and the rasterizer behind it.
#include <iostream>

#include "fba/fap_file.h"
#include "tools/commands.h"
#include "tools/data/embedded.h"
#include "tools/track_summary.h"

namespace fba::cli {
namespace {

void RunDemo() {
  FapReadOptions options;
  options.source_name = "demo.fap (embedded)";
  const FapReadResult read = ValueOrThrow(ReadFapText(embedded::DemoFap(), options));
  std::cout << "fba demo: the embedded smile-and-blink track\n\n";
  TrackOrigin origin;
  origin.source = options.source_name;
  origin.format = "FAP text, version " + read.track.version;
  origin.declared_frames = read.declared_frames;
  PrintTrackSummary(std::cout, read.track, SummarizeTrack(read.track), origin);
  PrintWarnings(std::cerr, read.warnings);
}

}  // namespace

void AddDemoCommand(CLI::App& app) {
  CLI::App* demo = app.add_subcommand("demo", "Summarize the embedded demo track (smile building up, then a blink)");
  demo->callback(RunDemo);
}

}  // namespace fba::cli
