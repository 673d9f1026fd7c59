// charcoal textures -o DIR: the three generated textures of the pass, as PNG files to look at.
#include "tools/charcoal/cli_common.h"

#include "charcoal/error.h"
#include "offline/io/atomic_file.h"
#include "offline/io/png.h"
#include "textures/noise_textures.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace charcoal::tools {

namespace {

struct TexturesOptions {
    float alpha = Params{}.alpha;
    uint32_t seed = Params{}.seed;
    std::string paperPattern = "wove";
    std::string directory;
    bool quiet = false;
};

// The paper patterns' names, from the table the library checks them with (charcoal::paramChoices()).
const ParamChoice& paperPatternChoice() {
    for (const ParamChoice& choice : paramChoices())
        if (std::string(choice.name) == "paper-pattern") return choice;
    throw std::logic_error("paramChoices() has no paper-pattern row");
}

int runTextures(const TexturesOptions& options) {
    // Checked as `render` checks it, so the message names the flag and its range, not a function.
    Params params;
    params.alpha = options.alpha;
    const ParamChoice& patterns = paperPatternChoice();
    for (uint32_t i = 0; i < patterns.values.size(); ++i)
        if (options.paperPattern == patterns.values[i]) patterns.set(params, i);
    if (std::string problem = validateParams(params); !problem.empty()) throw UsageError("--" + problem);
    std::filesystem::path directory = options.directory;
    if (std::filesystem::exists(directory) && !std::filesystem::is_directory(directory))
        throw Error("output '" + directory.string() + "' exists and is not a directory");
    // As the other commands' outputs: the missing directories are made (and said), like Blender's.
    const std::string created = createdNote(prepareOutputDirectory(directory / "random_noise.png"));
    if (!options.quiet && !created.empty())
        std::printf("writing into %s%s\n", directory.string().c_str(), created.c_str());
    struct Named {
        const char* file;
        textures::TextureImage image;
    };
    std::vector<Named> outputs;
    outputs.push_back({"random_noise.png", textures::makeRandomNoise(options.seed)});
    outputs.push_back(
        {"contrast_noise.png", textures::makeContrastEnhancedNoise(options.seed, options.alpha)});
    outputs.push_back({"paper_normals.png", textures::makePaperNormalMap(options.seed, textures::kPaperSize,
                                                                         params.paperPattern)});
    // All three or none: a full disk on the last must not leave the first two behind.
    std::vector<io::AtomicWrite> writes;
    for (Named& named : outputs) {
        std::filesystem::path path = directory / named.file;
        io::checkOutputWritable(path);
        const textures::MipLevel& top = named.image.levels.front();
        writes.push_back({path, [&top](const std::filesystem::path& temp) {
                              io::writePng(temp, {top.width, top.height, top.rgba});
                          }});
    }
    io::writeAllAtomically(writes);
    if (!options.quiet)
        for (Named& named : outputs) {
            const textures::MipLevel& top = named.image.levels.front();
            std::printf("wrote %s (%ux%u)\n", (directory / named.file).string().c_str(), top.width,
                        top.height);
        }
    return kExitOk;
}

} // namespace

Command addTexturesCommand(CLI::App& root) {
    auto options = std::make_shared<TexturesOptions>();
    CLI::App* app = root.add_subcommand("textures", "write the generated noise and paper textures as PNG");
    app->description(
        "Writes the three textures the charcoal pass generates from a seed, at full resolution:\n"
        "  random_noise.png    RGBA noise, an independent random value in each channel (256x256)\n"
        "  contrast_noise.png  black spots on white, their y mapped by y = x^alpha: alpha < 1 leaves the "
        "top\n"
        "                      whiter, alpha > 1 the bottom (256x256)\n"
        "  paper_normals.png   tileable paper: RGB = normal * 0.5 + 0.5, A = fibre/grain height (512x512)\n"
        "The same seed and alpha give the same bytes on every machine.");
    // The pass's own defaults, so the files show what `charcoal render` draws with.
    app->add_option("--alpha", options->alpha,
                    "contrast-enhancement exponent, 0.1..8 [default " + shortestDecimal(Params{}.alpha) +
                        ", the pass's]")
        ->option_text("A");
    app->add_option("--seed", options->seed, "texture seed [default " + std::to_string(Params{}.seed) + "]")
        ->option_text("N");
    app->add_option("--paper-pattern", options->paperPattern,
                    "the paper's make, wove or laid (the ribs of Ingres paper) [default wove]")
        ->check(CLI::IsMember(
            std::vector<std::string>(paperPatternChoice().values.begin(), paperPatternChoice().values.end())))
        ->option_text("NAME");
    app->add_option("-o,--output", options->directory, "output directory (created with its missing parents)")
        ->required()
        ->option_text("DIR");
    app->add_flag("-q,--quiet", options->quiet, "print nothing on success");
    app->footer("Example:\n  charcoal textures --alpha 4.5 --seed 7 -o out/textures/\n\n" + exitStatusHelp());
    return {app, [options] { return runTextures(*options); }};
}

} // namespace charcoal::tools
