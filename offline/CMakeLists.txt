# The offline layer: what the command line, the viewer, the benchmarks and the tests share, and what an
# engine never links. It owns Vulkan devices (device/), rasterizes meshes into the G-buffer (raster/),
# reads and writes PNG and EXR files (io/), gives EXR channels their G-buffer meaning (exr/), runs frame
# sequences through decode -> GPU -> encode (frames/), drives the public charcoal::Context on a device it
# owns (render/) and compares images (imagediff/). Not installed; its targets reach the library's
# internals through the source root.
add_library(charcoal_internal INTERFACE)
target_include_directories(charcoal_internal INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(charcoal_internal INTERFACE charcoal charcoal_settings glm::glm)

# Devices the tools own: the headless one, and (for the viewer alone) one that presents to a window.
add_library(charcoal_device STATIC device/headless_device.cpp device/pipeline_cache_file.cpp
    device/validation_log.cpp)
target_link_libraries(charcoal_device PUBLIC charcoal_internal PRIVATE ${CMAKE_DL_LIBS})

add_library(charcoal_raster STATIC raster/camera.cpp raster/isolated_import.cpp raster/mesh.cpp raster/mesh_stream.cpp
    raster/paper_follow.cpp
    raster/raster_pass.cpp raster/scene_import.cpp raster/smooth_normals.cpp)
charcoal_embed_shaders(charcoal_raster ${PROJECT_SOURCE_DIR}/shaders/gbuffer.vert ${PROJECT_SOURCE_DIR}/shaders/gbuffer.frag
    ${PROJECT_SOURCE_DIR}/shaders/gbuffer_resolve.frag)
target_link_libraries(charcoal_raster PUBLIC charcoal_internal PRIVATE charcoal_io assimp::assimp)

add_library(charcoal_io STATIC io/apng.cpp io/atomic_file.cpp io/exr_image.cpp io/png.cpp io/exr_channels.cpp io/exr_memory.cpp io/quoted.cpp
    io/exr_precheck.cpp io/exr_writer.cpp io/regular_file.cpp io/small_file.cpp)
target_link_libraries(charcoal_io PUBLIC charcoal_internal OpenEXR::OpenEXR PRIVATE OpenEXR::OpenEXRCore PNG::PNG
    ZLIB::ZLIB)

add_library(charcoal_render STATIC render/offline_renderer.cpp)
target_link_libraries(charcoal_render PUBLIC charcoal_device charcoal_raster charcoal_io)

# EXR channels as G-buffer roles: the profile table, Blender's names, our own profile, the decoding.
add_library(charcoal_exr STATIC
    exr/blender_names.cpp
    exr/camera_track.cpp
    exr/channel_index.cpp
    exr/channel_profiles.cpp
    exr/charcoal_profile.cpp
    exr/colour_space.cpp
    exr/cryptomatte.cpp
    exr/figure_ground.cpp
    exr/gbuffer_from_exr.cpp
    exr/profile_table.cpp
    exr/paper_motion.cpp
    exr/surface_position.cpp
    exr/roles.cpp)
# OpenColorIO: the beauty's colour space (exr/colour_space.h), privately: its types stay in the .cpp.
# nlohmann-json: the camera track files (exr/camera_track.h) and Cryptomatte manifests (exr/cryptomatte.h).
target_link_libraries(charcoal_exr PUBLIC charcoal_render PRIVATE PkgConfig::OCIO nlohmann_json::nlohmann_json)

# Frame sequences: patterns and lists, the bounded decode/GPU/encode pipeline, compositing one frame.
add_library(charcoal_frames STATIC frames/compositor.cpp frames/frame_sequence.cpp)
target_link_libraries(charcoal_frames PUBLIC charcoal_exr Threads::Threads)

# Image comparison for `charcoal diff` and the golden-image tests: numeric metrics, FLIP, heat maps.
add_library(charcoal_imagediff STATIC
    imagediff/diff.cpp
    imagediff/flip.cpp
    imagediff/drawing_metrics.cpp
    imagediff/grain_metrics.cpp
    imagediff/heatmap.cpp
    imagediff/image.cpp
    imagediff/metrics.cpp
    imagediff/report.cpp)
target_link_libraries(charcoal_imagediff PUBLIC charcoal_internal charcoal_io PRIVATE PNG::PNG)
