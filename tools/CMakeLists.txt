# The tools: the `charcoal` command line (tools/charcoal) and the interactive viewer (tools/viewer).
# What every command-line front end shares: exit codes, the Params, device and camera flags.
# presets.cpp reads and writes the preset files (nlohmann-json, Debian's nlohmann-json3-dev).
add_library(charcoal_cli_common STATIC
    charcoal/camera_options.cpp
    charcoal/cli_common.cpp
    charcoal/input_options.cpp
    charcoal/paper_follow_options.cpp
    charcoal/paper_option.cpp
    charcoal/param_options.cpp
    charcoal/parse_errors.cpp
    charcoal/presets.cpp
    charcoal/suggest.cpp)
target_link_libraries(charcoal_cli_common PUBLIC charcoal_device charcoal_raster charcoal_io charcoal_exr CLI11::CLI11
    PRIVATE nlohmann_json::nlohmann_json)

# The commands and their dispatch (command_line.h): the executable's main() and the Python module's
# Renderer.run both run them.
add_library(charcoal_commands STATIC
    charcoal/bitmap_font.cpp
    charcoal/command_animate.cpp
    charcoal/command_composite.cpp
    charcoal/command_devices.cpp
    charcoal/command_diff.cpp
    charcoal/command_gbuffer.cpp
    charcoal/command_line.cpp
    charcoal/command_presets.cpp
    charcoal/command_render.cpp
    charcoal/command_sweep.cpp
    charcoal/command_textures.cpp
    charcoal/contact_sheet.cpp
    charcoal/progress.cpp
    charcoal/sequence_options.cpp
    charcoal/sweep_axis.cpp)
target_link_libraries(charcoal_commands PUBLIC charcoal_cli_common charcoal_render charcoal_frames charcoal_imagediff
    Threads::Threads)

add_executable(charcoal_cli charcoal/main.cpp)
target_link_libraries(charcoal_cli PRIVATE charcoal_commands)
set_target_properties(charcoal_cli PROPERTIES OUTPUT_NAME charcoal RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# charcoal::cli names the executable in this tree and in the installed package alike
# (charcoal_add_image_test runs it).
set_target_properties(charcoal_cli PROPERTIES EXPORT_NAME cli)
add_executable(charcoal::cli ALIAS charcoal_cli)
if(CHARCOAL_INSTALL)
    install(TARGETS charcoal_cli EXPORT charcoalTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# --- charcoal_viewer: a model as a charcoal drawing in a window, Params tuned live (docs/viewer.md) ---------
# Default ON when GLFW is there; the windowed device (offline/device/window_device.cpp) is compiled into it
# alone.
option(CHARCOAL_BUILD_VIEWER "Build charcoal_viewer, the interactive GLFW viewer (needs GLFW 3.3)" ${glfw3_FOUND})
if(CHARCOAL_BUILD_VIEWER)
    if(NOT glfw3_FOUND)
        message(FATAL_ERROR "CHARCOAL_BUILD_VIEWER needs GLFW 3.3 (Debian: libglfw3-dev)")
    endif()
    # The panel: Dear ImGui 1.86 and its GLFW and Vulkan backends, as Debian builds them (libimgui-dev, a
    # static library). Its Vulkan backend calls the loader's own symbols, so the viewer links libvulkan: the
    # same libvulkan.so.1 the window device dlopens, so the handles are the loader's either way.
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
    # libimgui.a's backends call Vulkan and GLFW: they link after it.
    set_property(TARGET PkgConfig::IMGUI APPEND PROPERTY INTERFACE_LINK_LIBRARIES Vulkan::Vulkan glfw)
    add_executable(charcoal_viewer
        ${PROJECT_SOURCE_DIR}/offline/device/window_device.cpp
        viewer/command_line.cpp
        viewer/controls.cpp
        viewer/exr_scene.cpp
        viewer/frame_loop.cpp
        viewer/imgui_overlay.cpp
        viewer/main.cpp
        viewer/mesh_scene.cpp
        viewer/panel.cpp
        viewer/screenshot.cpp
        viewer/script.cpp
        viewer/swapchain.cpp
        viewer/window.cpp)
    target_link_libraries(charcoal_viewer PRIVATE charcoal_cli_common charcoal_frames charcoal_raster charcoal_io
        glfw PkgConfig::IMGUI)
    set_target_properties(charcoal_viewer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
