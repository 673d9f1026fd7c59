# charcoal_embed_shaders(<target> <shader>...)
#
# Compiles each GLSL source to SPIR-V with glslangValidator at build time and embeds it in <target> as a
# generated header "shaders/<name>.h" declaring `const uint32_t <name>_spirv[]` (name: file name with
# '.' replaced by '_', e.g. charcoal_frag_spirv). Included headers are tracked through glslang's depfile,
# so editing shaders/shared/*.h rebuilds the shaders that include it. Nothing is looked up at run time.
find_program(CHARCOAL_GLSLANG_VALIDATOR glslangValidator REQUIRED)
# -Os: glslang runs SPIRV-Tools' optimizer (inlining, load/store elimination, dead code) on GLSL only when
# asked. Without it a driver that translates SPIR-V on every pipeline creation, as lavapipe does (Mesa
# keeps the machine code on disk, not the translation), redoes that work each run: with it the command
# line's cold start fell 12-15 % and the coherent pass's 1080p frame 6 % on lavapipe, the same pictures
# to within float rounding (docs/performance.md, "Cold start of the command line").
set(CHARCOAL_GLSLANG_OPTIONS --quiet --target-env vulkan1.3 -Os)
# shaders/shared/*.h, whichever directory calls the function.
set(CHARCOAL_SHADER_INCLUDE_DIR "${CMAKE_CURRENT_LIST_DIR}/../shaders")

# charcoal_embed_shader_variant(<target> <shader> <name> DEFINES <NAME>...): the same, for one shader
# compiled with the given preprocessor macros defined, embedded as "shaders/<name>.h" / <name>_spirv
# (benchmark ablations).
function(charcoal_embed_shader_variant target shader name)
    cmake_parse_arguments(PARSE_ARGV 3 arg "" "" "DEFINES")
    set(outputDir "${CMAKE_CURRENT_BINARY_DIR}/generated")
    file(MAKE_DIRECTORY "${outputDir}/shaders")
    get_filename_component(source "${shader}" ABSOLUTE)
    string(MAKE_C_IDENTIFIER "${name}" identifier)
    set(output "${outputDir}/shaders/${name}.h")
    set(defines)
    foreach(define IN LISTS arg_DEFINES)
        list(APPEND defines "-D${define}")
    endforeach()
    add_custom_command(
        OUTPUT "${output}"
        COMMAND "${CHARCOAL_GLSLANG_VALIDATOR}" ${CHARCOAL_GLSLANG_OPTIONS} ${defines}
                "-I${CHARCOAL_SHADER_INCLUDE_DIR}" --vn "${identifier}_spirv"
                --depfile "${output}.d" -o "${output}" "${source}"
        DEPENDS "${source}"
        DEPFILE "${output}.d"
        COMMENT "Compiling shader variant ${name}"
        VERBATIM)
    target_sources(${target} PRIVATE "${output}")
    target_include_directories(${target} PRIVATE "${outputDir}")
endfunction()

function(charcoal_embed_shaders target)
    set(outputDir "${CMAKE_CURRENT_BINARY_DIR}/generated")
    set(outputs)
    # glslangValidator does not create the folder; Ninja does so for any output, Make does not.
    file(MAKE_DIRECTORY "${outputDir}/shaders")
    foreach(shader IN LISTS ARGN)
        get_filename_component(source "${shader}" ABSOLUTE)
        get_filename_component(name "${shader}" NAME)
        string(MAKE_C_IDENTIFIER "${name}" identifier)
        set(output "${outputDir}/shaders/${name}.h")
        add_custom_command(
            OUTPUT "${output}"
            COMMAND "${CHARCOAL_GLSLANG_VALIDATOR}" ${CHARCOAL_GLSLANG_OPTIONS}
                    "-I${CHARCOAL_SHADER_INCLUDE_DIR}" --vn "${identifier}_spirv"
                    --depfile "${output}.d" -o "${output}" "${source}"
            DEPENDS "${source}"
            DEPFILE "${output}.d"
            COMMENT "Compiling shader ${name}"
            VERBATIM)
        list(APPEND outputs "${output}")
    endforeach()
    target_sources(${target} PRIVATE ${outputs})
    target_include_directories(${target} PRIVATE "${outputDir}")
endfunction()
