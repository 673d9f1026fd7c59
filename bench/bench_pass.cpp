// charcoal_bench_pass: what the charcoal pass costs, always as a ratio against a trivial fullscreen pass
// over the same G-buffer and output measured in the same run (bench/bench_scene.h), at three sizes; what
// each of its stages costs (bench/ablation.h); and what record() costs the render thread
// (bench/record_timings.h). docs/performance.md records the figures.
#include "bench/ablation.h"
#include "bench/bench_scene.h"
#include "bench/record_timings.h"

#include "charcoal/error.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

using namespace charcoal;

namespace {

const char* const kUsage =
    "usage: charcoal_bench_pass [--sizes WxH[,WxH...]] [--iterations N] [--ablation-size WxH]\n"
    "                           [--tables pass,reads,ablation,record] [--clock wall|cpu]\n"
    "\n"
    "Times the charcoal pass against a trivial fullscreen pass over the same G-buffer (the Stanford bunny)\n"
    "and output, alternating them in one loop so machine load affects both alike, and prints median\n"
    "submit-to-fence times and their ratio, with the coherent pass on a page that moves every frame (as\n"
    "dynamic paper under a moving camera: rebaked each time); then the engine API's two ways of reading\n"
    "the G-buffer side by side (through samplers, the default, and as storage images,\n"
    "ContextCreateInfo::gbufferStorageFormat); then the pass without each of its stages; then the CPU time\n"
    "of record() on the render thread. Defaults: --sizes 1280x720,1920x1080,3840x2160 --iterations 20\n"
    "--ablation-size 1920x1080, all four tables, --clock wall. --clock cpu times the\n"
    "process's CPU time instead (lavapipe's threads are the process's): steadier on a machine loaded by\n"
    "other work.\n";

struct Options {
    std::vector<VkExtent2D> sizes{{1280, 720}, {1920, 1080}, {3840, 2160}};
    VkExtent2D ablationSize{1920, 1080};
    int iterations = 20;
    std::string tables = "pass,reads,ablation,record"; // which of the four tables to print
    bench::Clock clock = bench::Clock::Wall;
    bool prints(std::string_view table) const;
};

VkExtent2D parseSize(const std::string& text) {
    VkExtent2D extent{};
    char tail = 0;
    if (std::sscanf(text.c_str(), "%ux%u%c", &extent.width, &extent.height, &tail) != 2 || !extent.width ||
        !extent.height)
        throw Error("expected a size WIDTHxHEIGHT, got '" + text + "'");
    return extent;
}

std::vector<std::string> splitList(const std::string& list) {
    std::vector<std::string> items;
    for (size_t start = 0, comma; start <= list.size(); start = comma + 1) {
        comma = list.find(',', start);
        if (comma == std::string::npos) comma = list.size();
        items.push_back(list.substr(start, comma - start));
    }
    return items;
}

bool Options::prints(std::string_view table) const {
    for (const std::string& listed : splitList(tables))
        if (listed == table) return true;
    return false;
}

Options parseOptions(int argc, char** argv) {
    Options options;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw Error(arg + " needs a value");
            return argv[++i];
        };
        if (arg == "-h" || arg == "--help") {
            std::fputs(kUsage, stdout);
            std::exit(0);
        } else if (arg == "--sizes") {
            options.sizes.clear();
            for (const std::string& size : splitList(value()))
                options.sizes.push_back(parseSize(size));
        } else if (arg == "--iterations") {
            options.iterations = std::atoi(value().c_str());
            if (options.iterations < 3) throw Error("--iterations must be at least 3");
        } else if (arg == "--tables") {
            options.tables = value();
            for (const std::string& table : splitList(options.tables))
                if (table != "pass" && table != "reads" && table != "ablation" && table != "record")
                    throw Error("--tables: unknown table '" + table +
                                "' (expected pass, reads, ablation, record)");
        } else if (arg == "--clock") {
            const std::string clock = value();
            if (clock != "wall" && clock != "cpu")
                throw Error("--clock takes wall or cpu, got '" + clock + "'");
            options.clock = clock == "cpu" ? bench::Clock::ProcessCpu : bench::Clock::Wall;
        } else if (arg == "--ablation-size") {
            options.ablationSize = parseSize(value());
        } else {
            throw Error("unknown argument '" + arg + "'\n" + kUsage);
        }
    }
    return options;
}

// The pass through the public API, as an engine records it.
std::function<void(VkCommandBuffer)> contextPass(Context& context, FrameInfo& frame, uint32_t& frameIndex) {
    return [&](VkCommandBuffer cmd) {
        frame.commandBuffer = cmd;
        frame.frameIndex = frameIndex++;
        context.record(frame);
    };
}

// The same with a page that moves every frame (dynamic paper under a moving camera: slid, magnified and
// turned a little each time), so each record() rebakes the paper before the pass.
std::function<void(VkCommandBuffer)> movingPagePass(Context& context, FrameInfo& frame,
                                                    uint32_t& frameIndex) {
    return [&](VkCommandBuffer cmd) {
        const float step = float(frameIndex % 16);
        frame.paperMotion = PaperMotion{{0.75f * step, -0.5f * step}, 1.0f + 0.01f * step, 0.002f * step};
        frame.commandBuffer = cmd;
        frame.frameIndex = frameIndex++;
        context.record(frame);
    };
}

void passCostTable(offline::HeadlessDevice& device, const raster::Mesh& mesh, const Options& options) {
    std::printf(
        "\nThe pass against the trivial pass (median submit-to-fence %s of %d alternating iterations):\n",
        options.clock == bench::Clock::Wall ? "wall time" : "process CPU time", options.iterations);
    std::printf("  %-11s %12s %14s %7s %14s %7s %18s %7s\n", "size", "trivial ms", "coherent ms", "ratio",
                "classic ms", "ratio", "page moving ms", "ratio");
    for (VkExtent2D extent : options.sizes) {
        bench::BenchScene scene(device, mesh, extent);
        const ContextCreateInfo info = scene.contextInfo(1);
        Context context(info);
        // Its own Context: on the first one, the still page of the passes it alternates with would rebake too.
        Context movingContext(info);
        FrameInfo coherent = scene.frame(), classic = scene.frame(), moving = scene.frame();
        classic.params.grain = GrainModel::Classic;
        uint32_t frameIndex = 0;
        std::vector<double> ms = bench::interleavedMedians(
            device,
            {[&](VkCommandBuffer cmd) { scene.recordTrivial(cmd); },
             contextPass(context, coherent, frameIndex), contextPass(context, classic, frameIndex),
             movingPagePass(movingContext, moving, frameIndex)},
            options.iterations, options.clock);
        std::printf("  %5ux%-5u %12.2f %14.2f %7.2f %14.2f %7.2f %18.2f %7.2f\n", extent.width, extent.height,
                    ms[0], ms[1], ms[1] / ms[0], ms[2], ms[2] / ms[0], ms[3], ms[3] / ms[0]);
        device.device.vk.vkDeviceWaitIdle(device.device.device);
    }
}

// The engine API's two G-buffer reads, the same frames through two Contexts: one sampling the G-buffer (the
// default), one reading it as storage images (ContextCreateInfo::gbufferStorageFormat; the bench scene's
// images have STORAGE usage). Their pictures are the same to the byte (EngineStorageReads.* tests).
void readsTable(offline::HeadlessDevice& device, const raster::Mesh& mesh, const Options& options) {
    std::printf("\nThe G-buffer read through samplers and as storage images (median %s of %d alternating "
                "iterations):\n",
                options.clock == bench::Clock::Wall ? "wall time" : "process CPU time", options.iterations);
    std::printf("  %-11s %12s %18s %7s %18s %7s %18s %7s %18s %7s\n", "size", "trivial ms",
                "coherent sampled", "ratio", "coherent storage", "ratio", "classic sampled", "ratio",
                "classic storage", "ratio");
    for (VkExtent2D extent : options.sizes) {
        bench::BenchScene scene(device, mesh, extent);
        ContextCreateInfo info = scene.contextInfo(1);
        Context sampled(info);
        info.gbufferStorageFormat = raster::kNormalCoverageFormat;
        Context storage(info);
        FrameInfo coherent = scene.frame(), classic = scene.frame();
        classic.params.grain = GrainModel::Classic;
        if (storage.requirements(coherent.gbuffer).gbuffer.layout != VK_IMAGE_LAYOUT_GENERAL)
            throw Error("the bench scene's G-buffer does not allow storage reads on this device");
        uint32_t frameIndex = 0;
        std::vector<double> ms = bench::interleavedMedians(
            device,
            {[&](VkCommandBuffer cmd) { scene.recordTrivial(cmd); },
             contextPass(sampled, coherent, frameIndex), contextPass(storage, coherent, frameIndex),
             contextPass(sampled, classic, frameIndex), contextPass(storage, classic, frameIndex)},
            options.iterations, options.clock);
        std::printf("  %5ux%-5u %12.2f %18.2f %7.2f %18.2f %7.2f %18.2f %7.2f %18.2f %7.2f\n", extent.width,
                    extent.height, ms[0], ms[1], ms[1] / ms[0], ms[2], ms[2] / ms[0], ms[3], ms[3] / ms[0],
                    ms[4], ms[4] / ms[0]);
        device.device.vk.vkDeviceWaitIdle(device.device.device);
    }
}

void ablationTable(offline::HeadlessDevice& device, const raster::Mesh& mesh, const Options& options) {
    const VkExtent2D extent = options.ablationSize;
    bench::BenchScene scene(device, mesh, extent);
    bench::AblatedPass ablated(device, extent);
    FrameInfo frame = scene.frame();
    std::vector<std::function<void(VkCommandBuffer)>> passes{
        [&](VkCommandBuffer cmd) { scene.recordTrivial(cmd); }};
    for (size_t v = 0; v < bench::ablationVariants().size(); ++v)
        passes.push_back([&, v](VkCommandBuffer cmd) { ablated.record(cmd, frame, v); });
    std::vector<double> ms = bench::interleavedMedians(device, passes, options.iterations, options.clock);
    std::printf("\nWhat each stage costs, at %ux%u (the pass with one stage replaced by a constant):\n",
                extent.width, extent.height);
    std::printf("  %-40s %8s %14s %14s\n", "variant", "ms", "x trivial", "stage costs");
    std::printf("  %-40s %8.2f %14.2f %14s\n", "trivial pass (floor)", ms[0], 1.0, "");
    double whole = 0;
    for (size_t v = 0; v < bench::ablationVariants().size(); ++v) {
        const bench::AblationVariant& variant = bench::ablationVariants()[v];
        const double variantMs = ms[v + 1];
        char cost[32] = "";
        if (variant.name[0] != ' ') // a whole pass: the rows below are without one of its stages
            whole = variantMs;
        else if (variant.alone != bench::AblationVariant::Alone::No)
            std::snprintf(cost, sizeof cost, "%.2f ms", variantMs);
        else
            std::snprintf(cost, sizeof cost, "%.2f ms", whole - variantMs);
        std::printf("  %-40s %8.2f %14.2f %14s\n", variant.name, variantMs, variantMs / ms[0], cost);
    }
}

void recordTable(offline::HeadlessDevice& device, const raster::Mesh& mesh) {
    bench::BenchScene scene(device, mesh, {1920, 1080});
    std::printf("\nCPU time of record() on the render thread (1920x1080, two frames in flight):\n");
    for (const bench::RecordTiming& timing : bench::measureRecordTimings(device, scene))
        std::printf("  %-72s %8.2f ms\n", timing.what.c_str(), timing.ms);
}

} // namespace

int main(int argc, char** argv) {
    try {
        Options options = parseOptions(argc, argv);
        offline::HeadlessDevice device = offline::createHeadlessDevice({});
        std::printf("device: %s (%s %s)\n", device.info.name.c_str(), device.info.driverName.c_str(),
                    device.info.driverInfo.c_str());
        raster::Mesh mesh = raster::loadMesh("/usr/share/glmark2/models/bunny.obj");
        if (options.prints("pass")) passCostTable(device, mesh, options);
        if (options.prints("reads")) readsTable(device, mesh, options);
        if (options.prints("ablation")) ablationTable(device, mesh, options);
        if (options.prints("record")) recordTable(device, mesh);
        offline::destroyHeadlessDevice(device);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "charcoal_bench_pass: error: %s\n", e.what());
        return 1;
    }
}
