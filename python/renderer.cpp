#include "python/renderer.h"

#include "charcoal/error.h"
#include "tools/charcoal/cli_common.h"
#include "tools/charcoal/command_line.h"
#include "tools/charcoal/paper_option.h"

#include <algorithm>
#include <cstdio>

namespace charcoal::python {

namespace {

render::OutputEncoding encodingOf(PixelFormat format) {
    return format == PixelFormat::Srgb8 ? render::OutputEncoding::Srgb8 : render::OutputEncoding::LinearHalf;
}

std::string sizeText(VkExtent2D size) {
    return std::to_string(size.width) + "x" + std::to_string(size.height);
}

} // namespace

Renderer::Renderer(const RendererOptions& options) {
    offline::HeadlessDeviceOptions deviceOptions;
    deviceOptions.validation = options.validation;
    deviceOptions.deviceIndex = options.device;
    // As the command line: a process that starts again skips compilation (CHARCOAL_PIPELINE_CACHE).
    deviceOptions.persistentPipelineCache = true;
    device_ = offline::createHeadlessDevice(deviceOptions);
}

Renderer::~Renderer() {
    for (auto& renderer : composite_)
        renderer.reset();
    for (MeshRenderer& mesh : mesh_)
        mesh.renderer.reset();
    offline::destroyHeadlessDevice(device_);
}

Drawing Renderer::composite(const io::ExrFile& file, const CompositeRequest& request) {
    std::lock_guard lock(mutex_);
    frames::CompositeSettings settings;
    tools::applyInputOptions(request.read, settings.profile, settings.interpretation);
    settings.params = request.params;
    if (request.lightGiven) settings.interpretation.light = request.params.light;
    // A float picture is an EXR's (premultiplied ink), a byte one a PNG's (straight ink).
    settings.format =
        request.format == PixelFormat::Srgb8 ? frames::OutputFormat::Png8 : frames::OutputFormat::ExrFloat;
    tools::applyPaperOption(request.paper, request.format == PixelFormat::LinearFloat, settings.params);
    Drawing drawing;
    frames::DecodedFrame frame =
        frames::decodeOpenFile(file, exr::CameraTrack::kSingleFileFrame, settings, &drawing.description);
    for (const frames::FrameWarning& warning : frames::frameWarnings(file.path(), frame.gbuffer, settings))
        drawing.warnings.push_back(warning.text);
    std::unique_ptr<frames::FrameRenderer>& renderer = composite_[size_t(request.format)];
    if (!renderer) renderer = std::make_unique<frames::FrameRenderer>(device_, encodingOf(request.format));
    drawing.image = renderer->render(frame, settings.params).image;
    checkValidation();
    return drawing;
}

Renderer::MeshRenderer& Renderer::meshRenderer(const std::filesystem::path& model,
                                               const MeshRequest& request) {
    tools::checkExtentFits(device_, request.size, sizeText(request.size));
    if (model_.loads == 0 || model_.path != model || model_.up != request.up) {
        model_.mesh = raster::loadMesh(model, request.up);
        model_.path = model;
        model_.up = request.up;
        ++model_.loads;
    }
    MeshRenderer& m = mesh_[size_t(request.format)];
    // Recreated for a larger picture or another sample count; a smaller picture draws in the larger one.
    if (!m.renderer || request.size.width > m.extent.width || request.size.height > m.extent.height ||
        request.samples != m.samples) {
        m.renderer.reset();
        m.extent = {std::max(m.extent.width, request.size.width),
                    std::max(m.extent.height, request.size.height)};
        m.samples = request.samples;
        m.renderer = std::make_unique<render::OfflineRenderer>(device_, m.extent, encodingOf(request.format),
                                                               m.samples, request.params);
        m.uploaded = 0;
    }
    if (m.uploaded != model_.loads) {
        m.renderer->setMesh(model_.mesh);
        m.uploaded = model_.loads;
    }
    return m;
}

Drawing Renderer::render(const std::filesystem::path& model, const MeshRequest& request) {
    std::lock_guard lock(mutex_);
    Params params = request.params;
    tools::applyPaperOption(request.paper, request.format == PixelFormat::LinearFloat, params);
    MeshRenderer& m = meshRenderer(model, request);
    Drawing drawing;
    drawing.image =
        m.renderer->renderMesh(request.size, request.camera, params, nullptr, request.dynamicPaper);
    checkValidation();
    return drawing;
}

render::HostGBuffer Renderer::gbuffer(const std::filesystem::path& model, const MeshRequest& request) {
    std::lock_guard lock(mutex_);
    MeshRenderer& m = meshRenderer(model, request);
    m.renderer->renderMesh(request.size, request.camera, request.params);
    render::HostGBuffer gbuffer = m.renderer->readGBuffer();
    checkValidation();
    return gbuffer;
}

int Renderer::run(const std::vector<std::string>& args) {
    std::lock_guard lock(mutex_);
    const int status = tools::runCommandLine(args, {&device_});
    std::fflush(stdout); // before Python writes to the same descriptor
    std::fflush(stderr);
    // The command has judged its own run (checkValidation, counting from its start).
    validationSeen_ = device_.validationLog ? device_.validationLog->count() : 0;
    return status;
}

void Renderer::checkValidation() {
    if (!device_.validationLog) return;
    const std::vector<std::string> messages = device_.validationLog->messages();
    if (messages.size() == validationSeen_) return;
    const size_t fresh = messages.size() - validationSeen_;
    const std::string first = messages[validationSeen_];
    validationSeen_ = messages.size();
    throw Error("the Vulkan validation layers reported " + std::to_string(fresh) +
                " message(s); the first: " + first);
}

} // namespace charcoal::python
