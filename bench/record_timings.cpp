#include "bench/record_timings.h"

#include <chrono>

namespace charcoal::bench {
namespace {

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

std::vector<RecordTiming> measureRecordTimings(offline::HeadlessDevice& device, const BenchScene& scene) {
    std::vector<RecordTiming> out;
    const ContextCreateInfo info = scene.contextInfo(2);
    auto start = std::chrono::steady_clock::now();
    Context context(info);
    out.push_back({"Context creation (pipelines, textures for ContextCreateInfo::params)", msSince(start)});

    FrameInfo frame = scene.frame();
    uint32_t frameIndex = 0;
    // record() alone is timed; the submission and the wait are the GPU's.
    auto recordOnMs = [&](Context& on, const Params& params) {
        double ms = 0;
        frame.params = params;
        offline::submitAndWait(device, [&](VkCommandBuffer cmd) {
            frame.commandBuffer = cmd;
            frame.frameIndex = frameIndex++;
            auto begin = std::chrono::steady_clock::now();
            on.record(frame);
            ms = msSince(begin);
        });
        return ms;
    };
    auto recordMs = [&](const Params& params) { return recordOnMs(context, params); };
    Params params;
    out.push_back({"first record() (uploads the textures, bakes the paper)", recordMs(params)});
    std::vector<double> steady;
    for (int i = 0; i < 20; ++i)
        steady.push_back(recordMs(params));
    out.push_back({"steady state (median of 20)", median(steady)});
    frame.paperMotion.zoom = 1.01f;
    out.push_back({"first turned or magnified page, not prepared (compiles its bake)", recordMs(params)});
    frame.paperMotion.zoom = 1.02f;
    out.push_back({"the page moving on (rebakes it)", recordMs(params)});
    frame.paperMotion = {};
    recordMs(params); // the still page again

    Params seed = params;
    seed.seed = params.seed + 1;
    out.push_back({"seed change, not prepared (generates on the render thread)", recordMs(seed)});
    seed.seed = params.seed + 2;
    start = std::chrono::steady_clock::now();
    context.prepare(seed);
    double prepareMs = msSince(start);
    out.push_back({"  prepare() of the next seed, on any thread", prepareMs});
    out.push_back({"seed change after prepare()", recordMs(seed)});
    Params alpha = seed;
    alpha.alpha = seed.alpha + 0.5f;
    start = std::chrono::steady_clock::now();
    context.prepare(alpha);
    prepareMs = msSince(start);
    out.push_back({"  prepare() of a new alpha, on any thread", prepareMs});
    out.push_back({"alpha change after prepare()", recordMs(alpha)});
    Params paper = alpha;
    paper.paperRelief = alpha.paperRelief + 0.1f;
    out.push_back({"paper change (rebakes the paper on the GPU)", recordMs(paper)});
    Params look = paper;
    look.debugView = DebugView::Normal;
    out.push_back({"a debug view, not prepared (compiles its pipeline)", recordMs(look)});
    look = paper;
    look.grain = GrainModel::Classic;
    start = std::chrono::steady_clock::now();
    context.prepare(look);
    prepareMs = msSince(start);
    out.push_back({"  prepare() of the other grain model, on any thread", prepareMs});
    out.push_back({"grain model change after prepare()", recordMs(look)});
    frame.gbuffer.hasIntensity = false;
    out.push_back({"a G-buffer layout not declared at creation (compiles its pipeline)", recordMs(paper)});
    frame.gbuffer.hasIntensity = true;
    GBufferLayout octahedral = frame.gbuffer;
    octahedral.normalEncoding = NormalEncoding::SignedOctahedral;
    start = std::chrono::steady_clock::now();
    context.prepare(paper, std::span(&octahedral, 1));
    prepareMs = msSince(start);
    out.push_back({"  prepare() of another layout, on any thread", prepareMs});
    frame.gbuffer = octahedral;
    out.push_back({"that layout's first record() after prepare()", recordMs(paper)});
    frame.gbuffer = scene.layout();

    // A Context whose prepare() ran before its page first moves: prepare() makes the moving page's bake.
    Context prepared(info);
    prepared.prepare(params);
    recordOnMs(prepared, params);
    frame.paperMotion.zoom = 1.01f;
    out.push_back(
        {"first turned or magnified page after prepare() (on a new Context)", recordOnMs(prepared, params)});
    frame.paperMotion = {};
    return out;
}

} // namespace charcoal::bench
