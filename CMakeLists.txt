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

# CI gates (.ci/run): warnings as errors, and a Debug build under
# AddressSanitizer + UndefinedBehaviorSanitizer. Eigen and GoogleTest come
# in as imported targets, so their headers are system includes and their
# warnings are not ours.
option(SLURRY_WERROR "Treat compiler warnings as errors" OFF)
option(SLURRY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    add_compile_options(-Wall -Wextra)
    if(SLURRY_WERROR)
        add_compile_options(-Werror)
    endif()
    if(SLURRY_SANITIZE)
        add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                            -fno-omit-frame-pointer)
        add_link_options(-fsanitize=address,undefined)
    endif()
endif()

enable_testing()
add_subdirectory(src/dem)
add_subdirectory(applications/utilities/demDropTest)
add_subdirectory(tests)
