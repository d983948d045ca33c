// Each subcommand lives in its own cmd_*.cpp and registers itself on the root app.
#pragma once

#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "fba/bap_table.h"
#include "fba/status.h"

namespace fba::cli {

// Thrown by subcommands for any failure; main prints "fba: <message>" and exits 1.
struct CliError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Turns a library Status into a CliError carrying its message.
inline void ThrowIfError(const Status& status) {
  if (!status.ok()) throw CliError(status.message());
}
template <typename T>
T ValueOrThrow(Result<T> result) {
  if (!result.ok()) throw CliError(result.status().message());
  return std::move(result).value();
}

void AddInfoCommand(CLI::App& app);
void AddCodecCommands(CLI::App& app);      // encode, decode
void AddSynthCommands(CLI::App& app);      // synth, profiles
void AddRenderCommands(CLI::App& app);     // render, compare
void AddBenchCommand(CLI::App& app);       // bench
void AddDemoCommand(CLI::App& app);        // demo
void AddRecognizeCommand(CLI::App& app);   // recognize
void AddAnalyzeCommand(CLI::App& app);     // analyze
void AddConvertCommand(CLI::App& app);     // convert (BVH <-> BAP)

// `fba info FILE.fba`: implemented beside the codec commands. Body planes are decoded with
// `bqp_table` (not in the stream).
void PrintStreamInfo(const std::string& path, BqpTable bqp_table = BqpTable::kReference);

}  // namespace fba::cli
