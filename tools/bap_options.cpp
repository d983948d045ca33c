#include "tools/bap_options.h"

#include <vector>

#include "tools/commands.h"

namespace fba::cli {
namespace {

template <typename Value, size_t N, typename NameOf>
std::vector<std::string> NamesOf(const std::array<Value, N>& values, NameOf name_of) {
  std::vector<std::string> names;
  for (Value v : values) names.emplace_back(name_of(v));
  return names;
}

std::string JoinedWithOr(const std::vector<std::string>& names) {
  std::string joined;
  for (size_t i = 0; i < names.size(); ++i) joined += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return joined;
}

std::vector<std::string> AngleUnitOptionNames() { return NamesOf(kBapAngleUnits, BapAngleUnitOption); }
std::vector<std::string> BqpTableNames() { return NamesOf(kBqpTables, BqpTableName); }

}  // namespace

CLI::Option* AddBapAngleUnitOption(CLI::App* command, std::string& unit, const std::string& help) {
  return command->add_option("--bap-angle-unit", unit, help)->check(CLI::IsMember(AngleUnitOptionNames()));
}

CLI::Option* AddBqpTableOption(CLI::App* command, std::string& table, const std::string& help) {
  return command->add_option("--bqp-table", table, help)->check(CLI::IsMember(BqpTableNames()));
}

std::optional<BapAngleUnit> ParseBapAngleUnit(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const std::optional<BapAngleUnit> unit = BapAngleUnitByName(text);
  if (!unit) throw CliError("--bap-angle-unit '" + text + "': expected " + JoinedWithOr(AngleUnitOptionNames()));
  return unit;
}

BqpTable ParseBqpTable(const std::string& text) {
  const std::optional<BqpTable> table = BqpTableByName(text);
  if (!table) throw CliError("--bqp-table '" + text + "': expected " + JoinedWithOr(BqpTableNames()));
  return *table;
}

}  // namespace fba::cli
