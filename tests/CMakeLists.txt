# SPDX-License-Identifier: GPL-3.0-or-later
# Every test of slurryFoam, run by ctest (tests/Alltest).
#   unit tests of src/dem      -> tests/dem
#   OpenFOAM case tests        -> tests/cases/<name>/run, registered below
add_subdirectory(dem)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/dem/CMakeLists.txt)
    add_subdirectory(benchmarks/dem)
endif()

# A case test is a script run in the slurryFoam environment; its output
# reports the measured figures, its exit code the verdict.
function(slurry_case_test name script)
    add_test(NAME ${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/${script} ${ARGN})
    set_tests_properties(${name} PROPERTIES LABELS case TIMEOUT 600)
endfunction()

# Plane Poiseuille flow, 2 mm slot of water (foundation verification)
slurry_case_test(poiseuille_pressure_n20_dp100  poiseuille/run -n 20 -p 100  -d pressure -t 1)
slurry_case_test(poiseuille_pressure_n40_dp1000 poiseuille/run -n 40 -p 1000 -d pressure -t 1)
slurry_case_test(poiseuille_periodic_n20_dp100  poiseuille/run -n 20 -p 100  -d periodic -t 1)
slurry_case_test(poiseuille_drives_agree        poiseuille/compareDrives -n 20 -p 1000 -t 1)
slurry_case_test(poiseuille_reference_mesh_n2   poiseuille/run -n 2  -p 100  -d pressure -t 0)

# Coupling: one grain settling in quiescent water (Schiller-Naumann), with
# momentum exchange and solid volume checked every step
slurry_case_test(settling_single_particle       settling/run -n 3 -t 3)
slurry_case_test(settling_cells_as_small_as_particle settling/run -n 50 -t 0)
