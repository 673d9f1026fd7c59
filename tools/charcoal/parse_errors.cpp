#include "tools/charcoal/parse_errors.h"

#include "tools/charcoal/cli_common.h"
#include "tools/charcoal/suggest.h"

#include <CLI/CLI.hpp>
#include <cctype>
#include <iostream>

namespace charcoal::tools {

namespace {

bool looksLikeFlag(const std::string& token) {
    // "-1,2,3" is a value (a light direction), "-o" and "--sise" are flags.
    return token.size() > 1 && token[0] == '-' && !std::isdigit(static_cast<unsigned char>(token[1])) &&
           token[1] != '.';
}

std::vector<std::string> flagNames(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* option : app.get_options()) {
        for (const std::string& name : option->get_lnames())
            names.push_back("--" + name);
        for (const std::string& name : option->get_snames())
            names.push_back("-" + name);
    }
    return names;
}

std::vector<std::string> commandNames(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
        names.push_back(sub->get_name());
    return names;
}

// The arguments nothing claimed, as sentences: an unknown flag swallows the value after it, which would
// otherwise be reported as a stray argument of its own.
std::string describeExtras(const CLI::App& app, const std::vector<std::string>& extras) {
    std::string message;
    auto add = [&](const std::string& text) { message += (message.empty() ? "" : "; ") + text; };
    const std::vector<std::string> flags = flagNames(app);
    const std::vector<std::string> commands = commandNames(app);
    for (size_t i = 0; i < extras.size(); ++i) {
        const std::string& token = extras[i];
        if (looksLikeFlag(token)) {
            std::string name = token.substr(0, token.find('='));
            // "-size" for "--size": one dash short is the commonest slip after a typo.
            std::string hint = didYouMean(name, flags);
            if (hint.empty() && name.rfind("--", 0) != 0) hint = didYouMean("-" + name, flags);
            add("unknown flag " + name + hint);
            if (token.find('=') == std::string::npos && i + 1 < extras.size() &&
                !looksLikeFlag(extras[i + 1]))
                ++i;
        } else if (!commands.empty()) {
            add("unknown command '" + token + "'" + didYouMean(token, commands));
            break; // what follows is the mistyped command's own arguments
        } else {
            add("unexpected argument '" + token + "'");
        }
    }
    return message.empty() ? "unexpected arguments" : message;
}

// What a flag of CLI11's type name `type` ("UINT", "INT", "FLOAT": what CLI11 calls the C++ type) takes, for
// the messages in which CLI11 names no type or range; empty for the others.
std::string expectedForType(const std::string& type) {
    if (type == "UINT") return "a whole number from 0 to 4294967295"; // every unsigned flag is 32-bit
    if (type == "INT") return "a whole number";
    if (type == "FLOAT") return "a number";
    return {};
}

// CLI11's own wording for a value of the wrong type, "Could not convert: --seed = -1", and for an integer
// out of a CLI::Range, "--threads: Value 2.5 not in range 1 to 256", said as every other refusal is: the
// flag, its value, and what it takes. Anything else is returned as it came.
std::string withTypeAndRange(const CLI::App& app, const CLI::ParseError& error, const std::string& message) {
    std::string name, value, range;
    if (dynamic_cast<const CLI::ConversionError*>(&error)) {
        const std::string prefix = "Could not convert: ";
        const size_t equals = message.find(" = ");
        if (message.rfind(prefix, 0) != 0 || equals == std::string::npos) return message;
        name = message.substr(prefix.size(), equals - prefix.size());
        value = message.substr(equals + 3);
    } else if (dynamic_cast<const CLI::ValidationError*>(&error)) {
        const size_t colon = message.find(": Value "), notIn = message.find(" not in range ");
        if (colon == std::string::npos || notIn == std::string::npos || notIn < colon) return message;
        name = message.substr(0, colon);
        value = message.substr(colon + 8, notIn - colon - 8);
        range = message.substr(notIn + 14);
        const size_t to = range.find(" to ");
        if (to == std::string::npos) return message;
        range = " from " + range.substr(0, to) + " to " + range.substr(to + 4);
    } else {
        return message;
    }
    const CLI::Option* option = app.get_option_no_throw(name);
    if (!option) return message;
    const std::string typeName = option->get_type_name();
    std::string expected = expectedForType(typeName.substr(0, typeName.find(':')));
    if (expected.empty()) return message;
    // In a range the bounds say the sign: "a whole number from 1 to 256".
    if (!range.empty()) expected = (expected == "a number" ? "a number" : "a whole number") + range;
    return name + " " + value + ": expected " + expected;
}

// CLI11's "--ratio: At Most 1 required but received 2", for a flag given more than once: which value was
// meant is not for the parser to guess, and the message says so plainly.
std::string givenTwice(const std::string& message) {
    const size_t colon = message.find(": At Most 1 required but received ");
    if (colon == std::string::npos) return message;
    const std::string times = message.substr(colon + 34);
    return message.substr(0, colon) + " given " + times + " times: give it once";
}

} // namespace

std::string parseErrorMessage(const CLI::App& app, const CLI::ParseError& error) {
    if (dynamic_cast<const CLI::ExtrasError*>(&error)) return describeExtras(app, app.remaining());
    if (dynamic_cast<const CLI::RequiredError*>(&error) && !app.get_subcommands({}).empty() &&
        std::string(error.what()).find("subcommand") != std::string::npos) {
        if (!app.remaining().empty()) return describeExtras(app, app.remaining()); // "charcoal rendr"
        std::string list;
        for (const std::string& name : commandNames(app))
            list += (list.empty() ? "" : ", ") + name;
        return "a command is required: " + list + " (see --help)";
    }
    std::string message = error.what();
    if (dynamic_cast<const CLI::ArgumentMismatch*>(&error)) return givenTwice(message);
    // CLI11 puts the option's name before a check's message; ours (finiteIn) start with the flag and its
    // value already: "--fov: --fov 180: ..." is said once.
    if (dynamic_cast<const CLI::ValidationError*>(&error)) {
        const size_t colon = message.find(": ");
        if (colon != std::string::npos && message.compare(colon + 2, colon, message, 0, colon) == 0 &&
            message.size() > 2 * colon + 2 && message[2 * colon + 2] == ' ')
            message.erase(0, colon + 2);
    }
    return withTypeAndRange(app, error, message);
}

int reportParseError(const std::string& program, const CLI::App& app, const CLI::ParseError& error) {
    std::cerr << program << ": error: " << parseErrorMessage(app, error) << "\n";
    return kExitUsage;
}

const CLI::App& innermostParsed(const CLI::App& root) {
    for (const CLI::App* sub : root.get_subcommands([](const CLI::App*) { return true; }))
        if (sub->parsed()) return innermostParsed(*sub);
    return root;
}

std::string programName(const CLI::App& root, const CLI::App& app) {
    return &root == &app ? root.get_name() : root.get_name() + " " + app.get_name();
}

} // namespace charcoal::tools
