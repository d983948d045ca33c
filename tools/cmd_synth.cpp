// `fba synth`: FAP tracks from one emotion or a keyframe timeline (synthesis/README.md), and
// `fba profiles`: the FAP ranges an archetype or emotion word resolves to.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fba/fap_file.h"
#include "fba/fap_table.h"
#include "fba/file_io.h"
#include "synthesis/synthesize.h"
#include "synthesis/text_lines.h"
#include "tools/commands.h"
#include "tools/text_format.h"
#include "tools/track_summary.h"

namespace fba::cli {
namespace {

namespace syn = fba::synthesis;

// Options shared by synth and profiles: where profiles and words come from, which angles.
struct EmotionSources {
  std::vector<std::string> profile_files;
  std::vector<std::string> word_files;
  std::string angles = "whissell";
  std::string lower_lip = "printed";

  void AddTo(CLI::App* command) {
    command->add_option("--lower-lip", lower_lip,
                        "Table 3's raise_b_midlip sign: printed (default) or physical (synthesis/README.md)")
        ->check(CLI::IsMember({"printed", "physical"}));
    command->add_option("--profiles", profile_files, "profile file(s) adding profiles (synthesis/README.md)");
    command->add_option("--words", word_files, "word file(s) adding or overriding emotion words");
    command->add_option("--angles", angles, "archetype angles on the emotion wheel: whissell (default) or grid")
        ->check(CLI::IsMember({"whissell", "grid"}));
  }
  void Load(syn::ProfileSet& profiles, syn::WordTable& words) const {
    for (const std::string& path : profile_files)
      ThrowIfError(profiles.LoadText(ValueOrThrow(ReadWholeFile(path, syn::kMaxTextBytes + 1)), path));
    for (const std::string& path : word_files)
      ThrowIfError(words.LoadText(ValueOrThrow(ReadWholeFile(path, syn::kMaxTextBytes + 1)), path));
  }
  syn::LowerLipReading lower_lip_reading() const {
    return lower_lip == "physical" ? syn::LowerLipReading::kPhysical : syn::LowerLipReading::kAsPrinted;
  }
  syn::AngleSet angle_set() const { return angles == "grid" ? syn::AngleSet::kGrid : syn::AngleSet::kWhissell; }
};

struct SynthArgs {
  std::string timeline_path;
  std::string emotion;
  std::optional<double> angle;
  std::optional<double> activation;
  double intensity = 1;
  double duration = 4;
  double fps = 25;
  uint64_t seed = 1;
  bool blinks = false;
  bool mixed = false;
  std::string fap2 = "off";
  std::string output;
  EmotionSources sources;
};

void RunSynth(const SynthArgs& args) {
  const int modes = !args.timeline_path.empty() + !args.emotion.empty() + args.angle.has_value() + args.mixed;
  if (modes != 1) throw CliError("synth: give exactly one of TIMELINE, --emotion NAME, --angle DEG or --mixed");
  syn::ProfileSet profiles(args.sources.lower_lip_reading());
  syn::WordTable words;
  args.sources.Load(profiles, words);

  syn::Timeline timeline;
  if (!args.timeline_path.empty()) {
    if (args.activation)
      throw CliError("synth: --activation applies to --emotion/--angle; a timeline sets activation= per line");
    const std::string text = ValueOrThrow(ReadWholeFile(args.timeline_path, syn::kMaxTextBytes + 1));
    timeline = ValueOrThrow(syn::ParseTimeline(text, args.timeline_path));
  } else if (args.mixed) {
    timeline = syn::DefaultMixedTimeline();
  } else {
    syn::EmotionRequest request;
    request.name = args.emotion;
    request.angle = args.angle;
    request.activation = args.activation;
    timeline = syn::SingleEmotionTimeline(request, args.duration, args.intensity);
  }

  syn::SynthOptions options;
  options.fps = args.fps;
  options.seed = args.seed;
  options.blinks = args.blinks;
  options.output = args.fap2 == "only"   ? syn::FapOutput::kExpression
                   : args.fap2 == "also" ? syn::FapOutput::kBoth
                                         : syn::FapOutput::kLowLevel;
  options.angles = args.sources.angle_set();
  options.profiles = &profiles;
  options.words = &words;
  const auto resolved = ValueOrThrow(syn::ResolveTimeline(timeline, options));
  const FapTrack track = ValueOrThrow(syn::SynthesizeTimeline(timeline, options));
  PrintWarnings(std::cerr, FapPlayerWarnings(track, args.output == "-" ? "<stdout>" : args.output, "a whole --fps"));
  ThrowIfError(WriteFileAtomic(args.output, WriteFapText(track)));

  // The summary goes to stdout, unless stdout carries the track itself.
  std::ostream& out = args.output == "-" ? std::cerr : std::cout;
  out << "fba synth: wrote " << args.output << " (seed " << args.seed << ", " << syn::AngleSetName(options.angles)
      << " angles" << (args.blinks ? ", blinks" : "") << ")\n";
  for (size_t k = 0; k < timeline.keys.size(); ++k) {
    const syn::Keyframe& key = timeline.keys[k];
    out << "  " << FormatFixed(key.time, 2) << " s  " << resolved[k].label << ": " << resolved[k].rule << '\n';
  }
  out << '\n';
  TrackOrigin origin;
  origin.source = args.output;
  origin.format = "FAP text, version " + track.version + " (synthesized)";
  origin.declared_frames = static_cast<int64_t>(track.frames.size());
  PrintTrackSummary(out, track, SummarizeTrack(track), origin);
}

struct ProfilesArgs {
  std::string name;
  std::optional<double> activation;
  bool list = false;
  EmotionSources sources;
};

void PrintProfile(const syn::ResolvedEmotion& emotion) {
  std::cout << emotion.label << ": " << emotion.rule << "\n";
  std::cout << "  activation " << FormatFixed(emotion.activation, 2) << ", " << emotion.profile.ranges.size()
            << " FAPs\n";
  if (emotion.profile.ranges.empty()) return;
  std::printf("  %3s  %-22s %-5s %9s %9s\n", "FAP", "name", "unit", "low", "high");
  std::cout.flush();
  for (const syn::FapRange& range : emotion.profile.ranges) {
    const FapInfo& fap = Fap(range.fap);
    std::printf("  %3d  %-22s %-5s %9.1f %9.1f\n", range.fap, std::string(fap.name).c_str(),
                std::string(FapUnitName(fap.unit)).c_str(), range.low, range.high);
  }
  std::fflush(stdout);
}

void RunProfiles(const ProfilesArgs& args) {
  syn::ProfileSet profiles(args.sources.lower_lip_reading());
  syn::WordTable words;
  args.sources.Load(profiles, words);
  const syn::EmotionContext context{profiles, words, args.sources.angle_set()};
  if (args.list) {
    std::printf("%-16s %10s %10s %7s  %-9s %s\n", "word", "activation", "evaluation", "angle", "category",
                "source");
    auto cell = [](const std::optional<double>& v) { return v ? FormatFixed(*v, 1) : std::string("-"); };
    for (const syn::EmotionWord& w : words.all())
      std::printf("%-16s %10s %10s %7s  %-9s %s\n", w.word.c_str(), cell(w.activation).c_str(),
                  cell(w.evaluation).c_str(), cell(w.angle).c_str(),
                  w.category ? std::string(ExpressionName(w.category)).c_str() : "-", w.source.c_str());
    return;
  }
  auto resolve_and_print = [&](const std::string& name) {
    syn::EmotionRequest request;
    request.name = name;
    request.activation = args.activation;
    PrintProfile(ValueOrThrow(syn::ResolveEmotion(request, context)));
  };
  // An archetype: its primary profile, then its other profiles (the paper has several per archetype).
  auto print_archetype = [&](int archetype) {
    const std::string name(ExpressionName(archetype));
    resolve_and_print(name);
    const syn::Profile& primary = profiles.Primary(archetype);
    for (const syn::Profile* other : profiles.OfArchetype(archetype)) {
      if (other == &primary) continue;
      syn::ResolvedEmotion alternative;
      alternative.label = other->name;
      alternative.activation = args.activation.value_or(other->activation);
      alternative.profile = syn::ScaleProfile(*other, alternative.activation / other->activation);
      alternative.rule = "another " + name + " profile (" + other->source + "), not the primary";
      std::cout << '\n';
      PrintProfile(alternative);
    }
  };
  if (args.name.empty()) {
    for (int archetype = 1; archetype <= syn::kNumArchetypes; ++archetype) {
      if (archetype > 1) std::cout << '\n';
      print_archetype(archetype);
    }
    return;
  }
  const auto archetype = ExpressionByName(syn::Lowercase(args.name));
  if (archetype && syn::IsArchetype(*archetype)) {
    print_archetype(*archetype);
  } else {
    resolve_and_print(args.name);
  }
}

}  // namespace

void AddSynthCommands(CLI::App& app) {
  auto args = std::make_shared<SynthArgs>();
  CLI::App* synth = app.add_subcommand("synth", "Synthesize a .fap track from an emotion or a keyframe timeline");
  synth->add_option("TIMELINE", args->timeline_path, "keyframe timeline file (format: synthesis/README.md)");
  synth->add_option("-e,--emotion", args->emotion, "one emotion: an archetype, a profile or an emotion word");
  synth->add_option("--angle", args->angle, "one emotion by its angle on the emotion wheel (degrees)")
      ->check(CLI::Range(-360.0, 720.0));
  synth->add_flag("--mixed", args->mixed, "the built-in mixed timeline (synthesis/examples/mixed.timeline)");
  synth->add_option("-a,--activation", args->activation, "activation (Whissell scale, about 1..7)")
      ->check(CLI::Range(0.01, 10.0));
  synth->add_option("--intensity", args->intensity, "intensity of the single emotion, 0..1 (default 1)")
      ->check(CLI::Range(0.0, 1.0));
  synth->add_option("-d,--duration", args->duration, "length of a single-emotion track in seconds (default 4)")
      ->check(CLI::Range(0.04, syn::kMaxTimelineSeconds));
  synth->add_option("--fps", args->fps, "frame rate (default 25)")->check(CLI::Range(0.1, syn::kMaxFps));
  synth->add_option("--seed", args->seed, "seed of the variation inside the ranges (default 1)");
  synth->add_flag("--blinks", args->blinks, "add natural blinks (top lids, every 2.8-4.8 s)");
  synth->add_option("--fap2", args->fap2, "expression FAP 2: off (default), only (instead of low-level), also")
      ->check(CLI::IsMember({"off", "only", "also"}));
  synth->add_option("-o,--output", args->output, "output .fap file, or - for standard output")->required();
  args->sources.AddTo(synth);
  synth->callback([args] { RunSynth(*args); });

  auto pargs = std::make_shared<ProfilesArgs>();
  CLI::App* profiles = app.add_subcommand(
      "profiles", "Print the FAP ranges of an archetype or emotion word (all profiles without NAME)");
  profiles->add_option("NAME", pargs->name, "archetype, profile or emotion word");
  profiles->add_option("-a,--activation", pargs->activation, "activation to resolve the word at")
      ->check(CLI::Range(0.01, 10.0));
  profiles->add_flag("--list", pargs->list, "list the emotion-word table instead");
  pargs->sources.AddTo(profiles);
  profiles->callback([pargs] { RunProfiles(*pargs); });
}

}  // namespace fba::cli
