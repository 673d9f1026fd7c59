// Every command's --help examples run as written from the source tree's root (issue 28: a newcomer pasted
// them and met files that were not there): each input they name exists there (or is written by an example
// before it), each output goes under out/, and a file that is the user's own is a placeholder in capitals.
// Running them is `charcoal` at work; this reads them.
#include "cli_runner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace charcoal::testing {
namespace {

// The examples of a command's --help: the lines after "Example" that start with "  charcoal ", a line
// ending in a backslash joined to the next.
std::vector<std::string> examplesOf(const std::string& help) {
    std::vector<std::string> examples;
    std::istringstream lines(help);
    std::string line;
    bool inExamples = false;
    while (std::getline(lines, line)) {
        if (line.rfind("Example", 0) == 0) {
            inExamples = true;
            continue;
        }
        if (!inExamples || line.rfind("  charcoal ", 0) != 0) continue;
        std::string joined = line;
        while (!joined.empty() && joined.back() == '\\' && std::getline(lines, line))
            joined = joined.substr(0, joined.size() - 1) + " " + line;
        examples.push_back(joined);
    }
    return examples;
}

std::vector<std::string> wordsOf(const std::string& example) {
    std::vector<std::string> words;
    std::istringstream in(example.substr(0, example.find(" #"))); // a trailing comment is not a word
    for (std::string word; in >> word;) {
        if (word.size() >= 2 && word.front() == '\'' && word.back() == '\'')
            word = word.substr(1, word.size() - 2);
        words.push_back(word);
    }
    return words;
}

TEST(HelpExamples, RunFromTheSourceRootAndWriteUnderOut) {
    const std::filesystem::path root =
        std::filesystem::path(CHARCOAL_TEST_DATA_DIR).parent_path().parent_path();
    const std::regex file(R"(.*\.(obj|3ds|glb|exr|ocio|json|png)$)");
    const std::regex placeholder(R"(.*[A-Z]{3,}.*)"); // SHOT, BLEND: the user's own file
    std::set<std::string> written;                    // outputs of the examples so far, patterns as given
    size_t checked = 0;
    // In the order a newcomer would run them: the G-buffer sequence before what composites and animates it.
    for (const char* command :
         {"gbuffer", "render", "composite", "sweep", "textures", "animate", "presets"}) {
        const CliResult help = runCli({command, "--help"});
        ASSERT_EQ(help.exitCode, 0) << command;
        const std::vector<std::string> examples = examplesOf(help.out);
        EXPECT_FALSE(examples.empty()) << "charcoal " << command << " --help has no examples";
        for (const std::string& example : examples) {
            SCOPED_TRACE(example);
            const std::vector<std::string> words = wordsOf(example);
            for (size_t i = 2; i < words.size(); ++i) {
                const std::string& word = words[i];
                const std::string& before = words[i - 1];
                if (before == "-o" || before == ">") {
                    EXPECT_EQ(word.rfind("out/", 0), 0u) << "an output outside out/: " << word;
                    written.insert(word);
                    continue;
                }
                if (word.front() == '-' || !std::regex_match(word, file) ||
                    std::regex_match(word, placeholder))
                    continue;
                ++checked;
                if (word.rfind("out/", 0) == 0)
                    EXPECT_TRUE(written.count(word)) << word << " is read before an example writes it";
                else
                    EXPECT_TRUE(std::filesystem::exists(root / word)) << word << " is not in the source tree";
            }
        }
    }
    EXPECT_GT(checked, 10u) << "the examples name fewer files than they did: is the parsing still right?";
}

} // namespace
} // namespace charcoal::testing
