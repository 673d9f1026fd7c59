# The dozen-line consumer of docs/integration.md: the installed package, found from CMAKE_PREFIX_PATH.
cmake_minimum_required(VERSION 3.20)
project(my_engine LANGUAGES CXX)
# No CMAKE_CXX_STANDARD: the exported target asks for C++20 itself (cxx_std_20), as it must for a consumer
# at its compiler's default.

find_package(charcoal 0.1 CONFIG REQUIRED) # brings Vulkan's headers along
find_package(Vulkan 1.3 REQUIRED)          # the engine's own loader

add_executable(my_engine main.cpp)
target_link_libraries(my_engine PRIVATE charcoal::charcoal Vulkan::Vulkan)
