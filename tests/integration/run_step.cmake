# One step of the integration tests (tests/integration/CMakeLists.txt), run by ctest as
#   cmake -DSTEP=<install|build|pkg-config|window> -D... -P run_step.cmake
#   install:    MAIN_BUILD PREFIX                     a fresh prefix from `cmake --install`
#   build:      SOURCE BINARY GENERATOR [PREFIX] [RUN] [CONFIGURE_ARGS]
#                                                     a fresh configure + build (Release), then RUN from it;
#                                                     with PREFIX, charcoal must come from that prefix
#   pkg-config: PREFIX LIBDIR PKG_CONFIG CXX SOURCE BINARY [CC C_SOURCE]
#                                                     every installed header compiles alone with pkg-config's
#                                                     flags, and SOURCE compiles, links and runs with them; so
#                                                     does C_SOURCE with the C compiler CC, the flags alone
#   window:     PROGRAM ARGS (space-separated)        under xvfb-run (or the current DISPLAY); skipped with a
#                                                     message when no X server can be had
cmake_minimum_required(VERSION 3.21)

include("${CMAKE_CURRENT_LIST_DIR}/../run_command.cmake") # run()

function(require)
    foreach(name IN LISTS ARGN)
        if(NOT DEFINED ${name} OR "${${name}}" STREQUAL "")
            message(FATAL_ERROR "run_step(${STEP}): -D${name}=... is required")
        endif()
    endforeach()
endfunction()

if(STEP STREQUAL "install")
    require(MAIN_BUILD PREFIX)
    file(REMOVE_RECURSE "${PREFIX}")
    run("install the main build" "${CMAKE_COMMAND}" --install "${MAIN_BUILD}" --prefix "${PREFIX}")
    # The exported link interface names what a consumer links and nothing empty: a build-only dependency
    # linked PRIVATE once left two `$<LINK_ONLY:>` entries in it (issue 28).
    file(GLOB_RECURSE exported "${PREFIX}/*/charcoalTargets.cmake")
    if(NOT exported)
        message(FATAL_ERROR "no charcoalTargets.cmake installed under ${PREFIX}")
    endif()
    foreach(file IN LISTS exported)
        file(READ "${file}" text)
        if(text MATCHES "\\$<LINK_ONLY:>")
            message(FATAL_ERROR "${file}: the exported link interface has an empty $<LINK_ONLY:> entry")
        endif()
        if(NOT text MATCHES "INTERFACE_LINK_LIBRARIES \"Vulkan::Headers")
            message(FATAL_ERROR "${file}: the exported link interface does not start with Vulkan::Headers")
        endif()
    endforeach()

elseif(STEP STREQUAL "build")
    require(SOURCE BINARY GENERATOR)
    file(REMOVE_RECURSE "${BINARY}") # a fresh tree every time: nothing cached from an earlier run
    set(configure "${CMAKE_COMMAND}" -S "${SOURCE}" -B "${BINARY}" -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release)
    if(PREFIX)
        list(APPEND configure "-DCMAKE_PREFIX_PATH=${PREFIX}")
    endif()
    run("configure ${SOURCE}" ${configure} ${CONFIGURE_ARGS})
    if(PREFIX)
        # The package must be the installed one, never a source or build tree found some other way.
        file(STRINGS "${BINARY}/CMakeCache.txt" found REGEX "^charcoal_DIR:")
        string(FIND "${found}" "${PREFIX}/" at)
        if(NOT at GREATER -1)
            message(FATAL_ERROR "charcoal was not found in ${PREFIX}: ${found}")
        endif()
    endif()
    run("build ${SOURCE}" "${CMAKE_COMMAND}" --build "${BINARY}")
    if(RUN)
        run("run ${RUN}" "${BINARY}/${RUN}")
    endif()

elseif(STEP STREQUAL "pkg-config")
    require(PREFIX LIBDIR PKG_CONFIG CXX SOURCE BINARY)
    set(ENV{PKG_CONFIG_PATH} "${PREFIX}/${LIBDIR}/pkgconfig")
    run("pkg-config --cflags" "${PKG_CONFIG}" --cflags charcoal)
    separate_arguments(cflags UNIX_COMMAND "${output}")
    run("pkg-config --libs" "${PKG_CONFIG}" --libs charcoal)
    separate_arguments(libs UNIX_COMMAND "${output}")
    file(GLOB headers "${PREFIX}/include/charcoal/*.h")
    if(NOT headers)
        message(FATAL_ERROR "no headers installed in ${PREFIX}/include/charcoal")
    endif()
    file(MAKE_DIRECTORY "${BINARY}")
    foreach(header IN LISTS headers)
        get_filename_component(name "${header}" NAME_WE)
        file(WRITE "${BINARY}/only_${name}.cpp" "#include <charcoal/${name}.h>\n")
        run("charcoal/${name}.h compiles on its own" "${CXX}" -std=c++20 -Wall -Wextra -Wpedantic -Werror
            -fsyntax-only ${cflags} "${BINARY}/only_${name}.cpp")
    endforeach()
    run("compile and link with pkg-config's flags" "${CXX}" -std=c++20 ${cflags} "${SOURCE}" -o "${BINARY}/consumer"
        ${libs})
    run("run the pkg-config build" "${BINARY}/consumer")
    if(C_SOURCE)
        # A C program links with the C driver: pkg-config's Libs must name the C++ runtime itself.
        get_filename_component(c_dir "${C_SOURCE}" DIRECTORY)
        run("compile and link C with pkg-config's flags" "${CC}" -std=c11 -Wall -Werror -Wno-missing-field-initializers
            ${cflags} -I${c_dir} "${C_SOURCE}" -o "${BINARY}/consumer_c" ${libs})
        run("run the C pkg-config build" "${BINARY}/consumer_c")
    endif()

elseif(STEP STREQUAL "window")
    require(PROGRAM ARGS)
    separate_arguments(arguments UNIX_COMMAND "${ARGS}")
    include("${CMAKE_CURRENT_LIST_DIR}/../window_command.cmake")
    # 24-bit, not xvfb-run's 8-bit default screen.
    charcoal_run_in_window(output "the windowed run" "presented [1-9][0-9]* frame" 1024x768x24 "${PROGRAM}"
        ${arguments})

else()
    message(FATAL_ERROR "run_step: unknown -DSTEP='${STEP}'")
endif()
