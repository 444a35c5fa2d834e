#include "command.hpp"

#include <iostream>
#include <type_traits>

#include "rotviz/pipeline/terminal.hpp"

namespace rotviz::cli {

int fail(const std::string& message) {
  std::cerr << "rotviz: " << terminalSafe(message) << "\n";
  return 2;
}

int fail(const Error& error) {
  return fail(error.message());
}

std::vector<CLI::Option*> addOptions(CLI::App& command, const std::vector<OptionRow>& rows) {
  std::vector<CLI::Option*> added;
  added.reserve(rows.size());
  for (const OptionRow& row : rows) {
    added.push_back(std::visit(
        [&](auto* value) -> CLI::Option* {
          if constexpr (std::is_same_v<std::remove_pointer_t<decltype(value)>, bool>) {
            return command.add_flag(row.names, *value, row.help);
          } else {
            CLI::Option* option = command.add_option(row.names, *value, row.help);
            return row.typeName.empty() ? option : option->type_name(row.typeName);
          }
        },
        row.value));
  }
  return added;
}

}  // namespace rotviz::cli
