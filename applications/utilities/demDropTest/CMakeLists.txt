# SPDX-License-Identifier: GPL-3.0-or-later
# demDropTest: immersed sphere-wall impacts swept over Stokes number
# (tutorials/dropTest). Pure C++ on slurryDem; no OpenFOAM.
add_executable(demDropTest
    demDropTest.cpp
    DropTestParameters.cpp
    ImmersedImpact.cpp
)
target_link_libraries(demDropTest PRIVATE slurry::dem)
target_compile_options(demDropTest PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
