#include "tools/charcoal/parse_errors.h"

#include "tools/charcoal/cli_common.h"
#include "tools/charcoal/suggest.h"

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
    // CLI11 puts the option's name before a check's message; ours (finiteIn) start with the flag and its
    // value already: "--fov: --fov 180: ..." is said once.
    if (dynamic_cast<const CLI::ValidationError*>(&error)) {
        const size_t colon = message.find(": ");
        if (colon != std::string::npos && message.compare(colon + 2, colon, message, 0, colon) == 0 &&
            message.size() > 2 * colon + 2 && message[2 * colon + 2] == ' ')
            message.erase(0, colon + 2);
    }
    return message;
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
