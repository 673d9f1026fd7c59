// charcoal: the command line. Each subcommand lives in its own tools/charcoal/command_*.cpp and is a client
// of the same public API an engine uses; tools/charcoal/command_line.cpp parses and dispatches.
#include "offline/io/atomic_file.h"
#include "tools/charcoal/command_line.h"

#include <string>
#include <vector>

int main(int argc, char** argv) {
    // A run killed mid-write (Ctrl-C, a farm scheduler's SIGTERM) leaves no temporary file behind.
    charcoal::io::removeTemporariesOnSignal();
    return charcoal::tools::runCommandLine(std::vector<std::string>(argv + 1, argv + argc), {});
}
