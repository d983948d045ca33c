// --bap-angle-unit and --bqp-table: declared once for every command that takes them (encode,
// decode, info, render, compare, convert). The allowed names come from the library's own name
// tables (fba/bap_track.h, fba/bap_table.h), so a new unit or table reaches every command.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "fba/bap_table.h"
#include "fba/bap_track.h"

namespace fba::cli {

// `help` says what the value means for that command; the allowed names are appended to the check.
CLI::Option* AddBapAngleUnitOption(CLI::App* command, std::string& unit, const std::string& help);
CLI::Option* AddBqpTableOption(CLI::App* command, std::string& table, const std::string& help);

// The parsed values (CliError naming the option on an unknown name). An empty unit means "by the
// file" (std::nullopt).
std::optional<BapAngleUnit> ParseBapAngleUnit(const std::string& text);
BqpTable ParseBqpTable(const std::string& text);

}  // namespace fba::cli
