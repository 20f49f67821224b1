# SPDX-License-Identifier: GPL-3.0-or-later
# DEM benchmark: a program that prints figures (never a timed test).

add_executable(demBenchmark demBenchmark.cpp DenseBed.cpp)
target_link_libraries(demBenchmark PRIVATE slurry::dem)
target_compile_options(demBenchmark PRIVATE $<$<CONFIG:Release>:-O3>)

# Smoke run only (about a second): the program starts, steps and prints.
add_test(NAME dem.benchmarkSmoke COMMAND demBenchmark --smoke)
set_tests_properties(dem.benchmarkSmoke PROPERTIES TIMEOUT 60)
