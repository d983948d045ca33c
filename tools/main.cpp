#include <cstdio>
#include <exception>

#include "tools/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"fba: MPEG-4 face animation toolkit (FAP codec, synthesis, reference rasterizer)", "fba"};
  app.set_version_flag("--version", std::string("fba ") + FBA_VERSION);
  // Not require_subcommand(): CLI11 would then report a missing subcommand before naming an
  // unknown flag or word, which hides the actual mistake.
  app.require_subcommand(0, 1);
  app.failure_message([](const CLI::App*, const CLI::Error& e) { return std::string(e.what()) + "\n"; });

  fba::cli::AddInfoCommand(app);
  fba::cli::AddCodecCommands(app);
  fba::cli::AddSynthCommands(app);
  fba::cli::AddRenderCommands(app);
  fba::cli::AddBenchCommand(app);
  fba::cli::AddDemoCommand(app);
  fba::cli::AddRecognizeCommand(app);
  fba::cli::AddAnalyzeCommand(app);

  try {
    app.parse(argc, argv);
    if (app.get_subcommands().empty()) {
      std::fprintf(stderr, "fba: a subcommand is required (try 'fba --help')\n");
      return 2;
    }
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::fprintf(stderr, "fba: %s\n", e.what());
    return 2;
  } catch (const fba::cli::CliError& e) {
    std::fprintf(stderr, "fba: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fba: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}
