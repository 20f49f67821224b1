# SPDX-License-Identifier: GPL-3.0-or-later
# slurryDem: the DEM library of slurryFoam (pure C++17 + Eigen, no OpenFOAM).
# Built static and position independent so wmake can link it into the
# OpenFOAM coupling library from build/src/dem/libslurryDem.a.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Opt-in only: CI machines may have another CPU than the developer's.
option(SLURRYDEM_NATIVE "Compile slurryDem with -march=native" OFF)

add_library(slurryDem STATIC
    src/contact/ContactParameters.cpp
    src/contact/ContactSchema.cpp
    src/walls/Walls.cpp
    src/neighbours/NeighbourList.cpp
    src/system/TimeStepGuard.cpp
    src/system/System.cpp
    src/system/SystemDecomposition.cpp
    src/system/SystemActiveList.cpp
    src/system/FreeFlight.cpp
    src/system/ForceKernels.cpp
    src/contact/PlanarPairs.cpp
    src/system/SystemState.cpp
)
add_library(slurry::dem ALIAS slurryDem)

target_include_directories(slurryDem PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(slurryDem PUBLIC Eigen3::Eigen)
target_compile_features(slurryDem PUBLIC cxx_std_17)
set_target_properties(slurryDem PROPERTIES POSITION_INDEPENDENT_CODE ON)
# -fno-math-errno: sqrt becomes one instruction (errno is never read).
target_compile_options(slurryDem PRIVATE
    $<$<CONFIG:Release>:-O3>
    $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
# The 2D pair law's file only: its selects may become vector blends (every
# lane is guarded; see src/contact/PlanarPairs.cpp).
set_source_files_properties(src/contact/PlanarPairs.cpp PROPERTIES COMPILE_OPTIONS
    $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-trapping-math>)
if(SLURRYDEM_NATIVE)
    target_compile_options(slurryDem PRIVATE -march=native)
endif()
