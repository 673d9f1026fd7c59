// tools/charcoal/parse_errors.h — CLI11's parse failures in the tools' one error style:
//   charcoal render: error: unknown flag --sise (did you mean --size?)
// instead of CLI11's own "The following arguments were not expected: 512x512 --sise".
#pragma once

#include "tools/charcoal/cli_fwd.h"

#include <string>

namespace charcoal::tools {

// The message for `error`, raised while `app` (the innermost command being parsed) read its arguments.
std::string parseErrorMessage(const CLI::App& app, const CLI::ParseError& error);

// Prints "PROGRAM: error: MESSAGE" on stderr and returns kExitUsage.
int reportParseError(const std::string& program, const CLI::App& app, const CLI::ParseError& error);

// The innermost parsed subcommand of `root` (root itself when none was reached).
const CLI::App& innermostParsed(const CLI::App& root);

// "charcoal render" for the subcommand `app` of the program `root`.
std::string programName(const CLI::App& root, const CLI::App& app);

} // namespace charcoal::tools
