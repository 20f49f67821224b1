# SPDX-License-Identifier: GPL-3.0-or-later
# The C++ (non-OpenFOAM) side of slurryFoam: the DEM library, its unit tests
# and benchmarks, and the registration of every test with ctest. The OpenFOAM
# side (src/coupling, applications) is built by wmake from Allwmake.
cmake_minimum_required(VERSION 3.18)
project(slurryFoam CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

enable_testing()
add_subdirectory(src/dem)
add_subdirectory(applications/utilities/demDropTest)
add_subdirectory(tests)
