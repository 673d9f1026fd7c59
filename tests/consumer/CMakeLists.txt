# A project that uses the installed charcoal package the way a team's CI would: one golden-image test.
# tests/consumer/run_consumer_test.cmake copies this file, the bunny and a golden into a scratch source
# directory and builds it against a fresh install of the main build.
cmake_minimum_required(VERSION 3.21)
project(charcoal_consumer LANGUAGES CXX)
enable_testing()

find_package(charcoal CONFIG REQUIRED)

# The tolerance a team sharing goldens between machines needs (docs/determinism.md): lavapipe compiles
# for the host CPU, so another CPU may move pixels by an 8-bit step; a real change moves many by more.
charcoal_add_image_test(NAME bunny_default COMMAND charcoal render bunny.obj -o ${OUT} --size 256x256
                        GOLDEN goldens/bunny.png FAIL 0.006 FAIL_PERCENT 1)
