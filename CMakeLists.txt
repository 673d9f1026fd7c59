cmake_minimum_required(VERSION 3.25)
project(charcoal VERSION 0.1.0 DESCRIPTION "Charcoal rendering of G-buffers on Vulkan" LANGUAGES CXX)

# The layers (docs/architecture.md): the drop-in library charcoal::charcoal below; the offline layer
# (offline/: devices it owns, mesh raster, EXR and PNG I/O, frame sequences, image comparison); the tools
# (tools/: the charcoal command line and the viewer); benchmarks, tests and the samples that use only the
# installed package.
option(CHARCOAL_BUILD_TOOLS "Build the offline layer and the charcoal command line" ${PROJECT_IS_TOP_LEVEL})
option(CHARCOAL_BUILD_TESTS "Build the tests (needs the tools)" ${PROJECT_IS_TOP_LEVEL})
option(CHARCOAL_BUILD_BENCHMARKS "Build the benchmarks (not run by ctest)" ${PROJECT_IS_TOP_LEVEL})
option(CHARCOAL_INSTALL "Install the library, its headers, CMake package and pkg-config file" ${PROJECT_IS_TOP_LEVEL})
option(CHARCOAL_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(CHARCOAL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CHARCOAL_FUZZ "Build the libFuzzer targets of fuzz/ (clang, with CHARCOAL_SANITIZE)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Release unless told otherwise, but only for our own build: as a subproject the parent's choice stands.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(CharcoalShaders)
include(GNUInstallDirs)

find_package(Vulkan 1.3 REQUIRED)
find_package(glm REQUIRED)

# Project-wide compile settings, applied to our targets only (never to consumers).
add_library(charcoal_settings INTERFACE)
target_compile_options(charcoal_settings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)
target_compile_definitions(charcoal_settings INTERFACE VK_NO_PROTOTYPES GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
if(CHARCOAL_WARNINGS_AS_ERRORS)
    target_compile_options(charcoal_settings INTERFACE -Werror)
endif()
if(CHARCOAL_SANITIZE)
    target_compile_options(charcoal_settings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(charcoal_settings INTERFACE -fsanitize=address,undefined)
endif()

# charcoal/version.h: the version the headers were installed with; charcoal::version() is the library's.
configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/charcoal/version.h @ONLY)

# --- the drop-in library: public API, the pass, its textures and the Vulkan plumbing they stand on ----------
# It borrows the caller's device and never owns one: no loader, no dlopen, no environment, no files
# (tests/library_boundary.cmake checks the archive's symbols).
add_library(charcoal STATIC
    capi/charcoal_c.cpp
    core/baked_image.cpp
    core/barriers.cpp
    core/device.cpp
    core/fullscreen_pass.cpp
    core/pipeline.cpp
    core/resources.cpp
    core/samplers.cpp
    core/transfer.cpp
    core/vk_check.cpp
    core/vk_functions.cpp
    passes/charcoal_descriptors.cpp
    passes/charcoal_pass.cpp
    passes/drawing_uniforms.cpp
    passes/gbuffer_reads.cpp
    passes/input_formats.cpp
    passes/output_encoding.cpp
    passes/paper_bake.cpp
    passes/params.cpp
    passes/pipeline_variants.cpp
    passes/push_constants.cpp
    passes/tone_abstraction.cpp
    passes/tone_curve.cpp
    passes/tone_key.cpp
    passes/version.cpp
    textures/grain_noise.cpp
    textures/noise_textures.cpp
    textures/staged_texels.cpp
    textures/texel_cache.cpp
    textures/texture_set.cpp)
add_library(charcoal::charcoal ALIAS charcoal)
charcoal_embed_shaders(charcoal shaders/fullscreen.vert shaders/charcoal.frag shaders/paper_bake.frag shaders/tone_curve.frag
    shaders/tone_abstraction_rows.frag shaders/tone_abstraction_columns.frag shaders/tone_key.frag)
# The charcoal pass reading the G-buffer as storage images of one format (ContextCreateInfo::
# gbufferStorageFormat: passes/gbuffer_reads.h).
charcoal_embed_shader_variant(charcoal shaders/charcoal.frag charcoal_gbuffer_rgba16f.frag
    DEFINES CHARCOAL_GBUFFER_FORMAT=rgba16f)
charcoal_embed_shader_variant(charcoal shaders/charcoal.frag charcoal_gbuffer_rgba32f.frag
    DEFINES CHARCOAL_GBUFFER_FORMAT=rgba32f)
target_include_directories(charcoal
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Threads: Context creation makes the textures on a second thread while the pipelines compile.
find_package(Threads REQUIRED)
target_link_libraries(charcoal PUBLIC Vulkan::Headers PRIVATE Threads::Threads)
# The public headers are C++20 (designated initializers, std::span): a consumer at its compiler's default
# (gcc 12: gnu++17) gets -std=gnu++20 from the exported target instead of a dozen errors.
target_compile_features(charcoal PUBLIC cxx_std_20)
# Build-only settings and glm (header-only) as usage requirements, not link items: linked PRIVATE, even in
# $<BUILD_INTERFACE:>, each leaves an empty $<LINK_ONLY:> in the exported link interface.
foreach(build_only IN ITEMS charcoal_settings glm::glm)
    target_compile_options(charcoal PRIVATE $<TARGET_PROPERTY:${build_only},INTERFACE_COMPILE_OPTIONS>)
    target_compile_definitions(charcoal PRIVATE $<TARGET_PROPERTY:${build_only},INTERFACE_COMPILE_DEFINITIONS>)
    target_include_directories(charcoal SYSTEM PRIVATE
        $<TARGET_PROPERTY:${build_only},INTERFACE_INCLUDE_DIRECTORIES>)
endforeach()
# But a sanitized archive needs the sanitizer's runtime wherever the tree links it (the tests, the
# boundary probe that links it alone): the settings' link options, for the build tree only.
target_link_options(charcoal INTERFACE
    $<BUILD_INTERFACE:$<TARGET_PROPERTY:charcoal_settings,INTERFACE_LINK_OPTIONS>>)
set_target_properties(charcoal PROPERTIES EXPORT_NAME charcoal)

if(CHARCOAL_BUILD_TOOLS)
    # Found here, not in the subdirectories, so their imported targets are visible to tests and benchmarks.
    find_package(assimp REQUIRED)
    find_package(PNG REQUIRED)
    find_package(ZLIB REQUIRED)
    find_package(OpenEXR REQUIRED)
    # OpenColorIO by pkg-config: Debian 12's CMake package file sits where it computes a wrong prefix.
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO>=2.1)
    find_package(CLI11 REQUIRED)
    find_package(nlohmann_json 3.10 REQUIRED) # presets and camera tracks (Debian's nlohmann-json3-dev)
    find_package(glfw3 3.3 CONFIG QUIET)
    add_subdirectory(offline)
    add_subdirectory(tools)
    # The Python module (python/, docs/python.md): on by default where pybind11 is installed for Debian's
    # Python (python3-pybind11, pybind11-dev).
    # Python's found first, so pybind11 builds for that interpreter (its FindPython mode).
    find_program(CHARCOAL_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
    set(Python3_EXECUTABLE ${CHARCOAL_PYTHON})
    find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
    if(Python3_FOUND)
        find_package(pybind11 2.10 CONFIG QUIET)
    endif()
    option(CHARCOAL_BUILD_PYTHON "Build the charcoal Python module (needs pybind11)" ${pybind11_FOUND})
    if(CHARCOAL_BUILD_PYTHON)
        add_subdirectory(python)
    endif()
endif()

if(CHARCOAL_BUILD_BENCHMARKS AND CHARCOAL_BUILD_TOOLS)
    add_subdirectory(bench)
endif()

if(CHARCOAL_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(CHARCOAL_FUZZ AND CHARCOAL_BUILD_TESTS)
    add_subdirectory(fuzz) # after enable_testing(): its bounded runs are ctest tests (label fuzz)
endif()

# --- install and export: find_package(charcoal CONFIG) -> charcoal::charcoal ---------------------------------
if(CHARCOAL_INSTALL)
    include(CMakePackageConfigHelpers)
    install(TARGETS charcoal EXPORT charcoalTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(DIRECTORY include/charcoal DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/charcoal/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/charcoal)
    install(EXPORT charcoalTargets NAMESPACE charcoal:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/charcoal)
    configure_package_config_file(cmake/charcoalConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/charcoalConfig.cmake
        INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/charcoal)
    write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/charcoalConfigVersion.cmake
        COMPATIBILITY SameMinorVersion)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/charcoalConfig.cmake
        ${CMAKE_CURRENT_BINARY_DIR}/charcoalConfigVersion.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/charcoal)
    # charcoal_add_image_test() for users' golden-image tests (docs/image-tests.md).
    install(FILES cmake/CharcoalImageTest.cmake cmake/CharcoalRunImageTest.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/charcoal)
    # pkg-config for builds without CMake: `pkg-config --cflags --libs charcoal`. The library borrows the
    # caller's Vulkan entry points, so it links nothing of its own; the prefix is found from the file.
    file(RELATIVE_PATH CHARCOAL_PC_PREFIX_FROM_PCDIR "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
    string(REGEX REPLACE "/$" "" CHARCOAL_PC_PREFIX_FROM_PCDIR "${CHARCOAL_PC_PREFIX_FROM_PCDIR}")
    configure_file(cmake/charcoal.pc.in ${CMAKE_CURRENT_BINARY_DIR}/charcoal.pc @ONLY)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/charcoal.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
