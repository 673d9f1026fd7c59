# A C program that knows charcoal only through charcoal/charcoal_c.h and the installed package
# (docs/integration.md, "The C interface"). Built by ctest in a fresh tree against a fresh install, and run.
cmake_minimum_required(VERSION 3.20)
# C alone: the package names the C++ runtime the static library needs when the consumer enables no C++
# (charcoalConfig.cmake).
project(c_consumer LANGUAGES C)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

find_package(charcoal 0.1 CONFIG REQUIRED)
find_package(Vulkan 1.3 REQUIRED) # the program's own loader

add_executable(c_consumer main.c)
# Vulkan's structures are zero-filled from their sType on, as C allows.
target_compile_options(c_consumer PRIVATE -Wall -Wextra -Wpedantic -Werror -Wno-missing-field-initializers)
target_link_libraries(c_consumer PRIVATE charcoal::charcoal Vulkan::Vulkan)
