# SPDX-License-Identifier: GPL-3.0-or-later
# Unit tests of the DEM library (GoogleTest, seconds in total).

find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
include(GoogleTest)

add_executable(demUnitTests
    testMain.cpp
    testContactLaws.cpp
    testContactSchema.cpp
    testCollisions.cpp
    testFriction.cpp
    testNeighbourSearch.cpp
    testImmersedImpact.cpp
    testCouplingApi.cpp
    testDragClosures.cpp
    testWalls.cpp
    testDomainExchange.cpp
    testFreeFlight.cpp
    testActiveList.cpp
    testPlanarPairs.cpp
)
target_link_libraries(demUnitTests PRIVATE slurry::dem GTest::gtest Threads::Threads)
target_compile_options(demUnitTests PRIVATE $<$<CONFIG:Release>:-O2>)
gtest_discover_tests(demUnitTests TEST_PREFIX "dem." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS unit)
