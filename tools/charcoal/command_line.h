// tools/charcoal/command_line.h — `charcoal ARGS...`, parsed and run: what the executable's main() does, and
// what the Python module's Renderer.run does in its own process, on its own device (docs/python.md).
#pragma once

#include "tools/charcoal/cli_common.h"

#include <string>
#include <vector>

namespace charcoal::tools {

// `args` without the program name, as typed: {"composite", "in.exr", "-o", "out.png"}. Prints what the
// command prints to stdout and stderr and returns its exit status (cli_common.h's, diff's own).
int runCommandLine(std::vector<std::string> args, const CommandEnvironment& environment);

} // namespace charcoal::tools
