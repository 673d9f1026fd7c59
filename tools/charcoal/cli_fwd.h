// tools/charcoal/cli_fwd.h — CLI11's classes as the tools' headers name them, declared, not defined: a
// translation unit that only calls a command's helpers does not compile CLI11's 10,000 inline lines
// (some 4.5 s each at -O2); the files that build command lines include <CLI/CLI.hpp> themselves.
#pragma once

namespace CLI {
class App;
class Validator;
class ParseError;
} // namespace CLI
