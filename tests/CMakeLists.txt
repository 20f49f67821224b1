# SPDX-License-Identifier: GPL-3.0-or-later
# Every test of slurryFoam, run by ctest (tests/Alltest).
#   unit tests of src/dem      -> tests/dem
#   OpenFOAM case tests        -> tests/cases/<name>/run, registered below
add_subdirectory(dem)
# The pure C++ side is formatted by .clang-format (tests/format/run -i fixes)
add_test(NAME format_cpp_side COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format/run)
set_tests_properties(format_cpp_side PROPERTIES LABELS gate TIMEOUT 120)
# The repository is self-contained: no reference to documents outside it,
# every relative Markdown link resolves (and the checker catches both)
add_test(NAME selfContained_references COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/selfContained/run)
add_test(NAME selfContained_checker_catches
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/selfContained/run --self-test)
set_tests_properties(selfContained_references selfContained_checker_catches
    PROPERTIES LABELS gate TIMEOUT 60)
# etc/python/slurryfoam.py, the readers the scripts share (particles file,
# .dat columns, dictionary entries): exact expectations on hand-written files
add_test(NAME python_readers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python/run)
set_tests_properties(python_readers PROPERTIES LABELS gate TIMEOUT 60)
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

# Plane Poiseuille flow, 2 mm slot of water (foundation verification), with
# the tutorials' coarse-mesh wall law (poiseuilleWall walls): within 1 % of
# W^2 dp/(12 mu L) on 2, 4, 8, 20 (and 40) cells across, both drives. The
# wall law makes the discrete solution exact; 1 % is the issue's target.
foreach(n 2 4 8 20)
    slurry_case_test(poiseuille_pressure_n${n}_dp100 poiseuille/run -n ${n} -p 100 -d pressure -t 1)
    slurry_case_test(poiseuille_periodic_n${n}_dp100 poiseuille/run -n ${n} -p 100 -d periodic -t 1)
endforeach()
slurry_case_test(poiseuille_pressure_n40_dp1000 poiseuille/run -n 40 -p 1000 -d pressure -t 1)
slurry_case_test(poiseuille_drives_agree        poiseuille/compareDrives -n 20 -p 1000 -t 1)
# Baseline, the wall law off (noSlip): the two-point wall gradient of the
# reference's two cells gives 1 + 2/N^2 = 1.5 times the analytic velocity;
# asserted at +50 % within 1 %
slurry_case_test(poiseuille_reference_mesh_n2_noSlip poiseuille/run -n 2 -p 100 -d pressure -w noSlip -e 50 -t 1)
# 40 cells across take 2-5 min on a busy 2-core VM
set_tests_properties(poiseuille_pressure_n40_dp1000 PROPERTIES TIMEOUT 1200)

# The channel and grain Reynolds numbers printed at every write and the
# laminar-range warning: clear water (2 W U/nu within 1 % of the analytic,
# no warning) and the 4 mm tutorial at 5000 Pa (warned exactly once, after
# a channel Reynolds number above 2300)
slurry_case_test(reynolds_water_n2             reynolds/run -c water)
slurry_case_test(reynolds_channel4mm_dp5000    reynolds/run -c slurry)
# Turbulent plane channel of clear water (periodic, RAS with wall functions,
# Re_Dh = 2 W U/nu about 1e4) against Dean's friction law, 10 %: k-epsilon
# on 4 cells across (y+ 41) and on 2 (y+ 82, the coarsest mesh the wall
# functions allow), k-omega SST on 4; OpenFOAM's nutkWallFunction reported
# (u_tau from the coarse wall cell's k: 14 % low); poiseuilleWall walls
# under a RAS model refused, naming the patch
slurry_case_test(turbulentChannel_kEpsilon_n4_Re1e4  turbulentChannel/run -m kEpsilon -n 4 -r 1e4 -t 10)
slurry_case_test(turbulentChannel_kEpsilon_n2_Re1e4  turbulentChannel/run -m kEpsilon -n 2 -r 1e4 -t 10)
slurry_case_test(turbulentChannel_kOmegaSST_n4_Re1e4 turbulentChannel/run -m kOmegaSST -n 4 -r 1e4 -t 10)
slurry_case_test(turbulentChannel_nutk_n4_Re1e4      turbulentChannel/run -m kEpsilon -n 4 -r 1e4 -f nutkWallFunction -t 0)
slurry_case_test(turbulentChannel_poiseuilleWall_refused turbulentChannel/run -w poiseuilleWall)
# The grains' side of the wall law (wallProfile true): two tracer grains in
# the wall cells of the two-cell slot move at the parabola's local velocity
# (1.5 U at the centreline, 1.125 U at W/4) within 1 %; exchange every step
slurry_case_test(wallProfile_tracers_n2        wallProfile/run -w true)
# the water case runs in poiseuille_pressure_n2_dp100's folder
set_tests_properties(reynolds_water_n2 poiseuille_pressure_n2_dp100 PROPERTIES RESOURCE_LOCK poiseuille_n2)

# Coupling: one grain settling in quiescent water (Schiller-Naumann), with
# momentum exchange and solid volume checked every step
slurry_case_test(settling_single_particle       settling/run -n 3 -t 3)
slurry_case_test(settling_cells_as_small_as_particle settling/run -n 50 -t 0)

# Throughflow: exact particle counts every step, outflow removed or recycled
slurry_case_test(throughflow_outflow_removed    throughflow/run -r false)
slurry_case_test(throughflow_outflow_recycled   throughflow/run -r true)
# no water through the walls where the sand presses on them (UEqn.H)
slurry_case_test(wallFlux_periodic_implicit    wallFlux/run -k periodic -p implicit)
slurry_case_test(wallFlux_periodic_explicit    wallFlux/run -k periodic -p explicit)
slurry_case_test(wallFlux_open_implicit        wallFlux/run -k open -p implicit)

# particleBoundaryModel feed (tests/cases/feed/run documents each): the fed
# volume is cv x the inflow within 2 %; no grain placed on another or a
# wall; serial and parallel counts equal at every step; bad settings stop
# naming the file, keyword and range; the old recycleOutflow still runs;
# a restart continues the feed exactly; channelProfile agrees with the file
slurry_case_test(feed_volume_cv005            feed/run -m volume)
slurry_case_test(feed_no_insertion_overlap    feed/run -m overlap)
slurry_case_test(feed_parallel_counts         feed/run -m parallel)
slurry_case_test(feed_bad_settings            feed/run -m badInput)
slurry_case_test(feed_restart_exact          feed/run -m restart)
# the feed's momentum: added drives the water past clear water's speed on
# this segment, fromFluid (taken from the water) does not
slurry_case_test(feed_momentum_from_fluid    feed/run -m momentum)
# placement packed (the relaxed template advected through the inlet): cv
# 0.40 fed within 3 % with the downstream free, no insertion overlap;
# blocked in under a third of random's steps at cv 0.30; the same counts
# serial and parallel; a restart continues it exactly; in a 3D duct cv 0.30
# fed within 3 % and cv 0.5 refused (bad settings: in feed_bad_settings)
slurry_case_test(feed_packed_cv040_fed       feed/run -m packedVolume)
slurry_case_test(feed_packed_fewer_blocked   feed/run -m packedBlocked)
slurry_case_test(feed_parallel_counts_packed feed/run -m parallel -p packed)
slurry_case_test(feed_restart_exact_packed   feed/run -m restart -p packed)
slurry_case_test(feed_packed_3D_duct         feed/run -m packed3D)

# seedParticles: cv, overlaps, walls, reproducibility, refusal (tutorials/channel2mm mesh)
slurry_case_test(seed_channel2mm_cv014           seedParticles/run -c 0.14)
slurry_case_test(seed_channel2mm_cv028           seedParticles/run -c 0.28)
slurry_case_test(seed_channel2mm_cv028_periodic  seedParticles/run -c 0.28 -p)
slurry_case_test(seed_channel2mm_uniform         seedParticles/run -c 0.28 -d uniform)
slurry_case_test(seed_channel2mm_normal          seedParticles/run -c 0.28 -d normal)
slurry_case_test(seed_channel2mm_region          seedParticles/run -c 0.28 -d uniform -r "0.1 0.2")
slurry_case_test(seed_channel2mm_region_periodic seedParticles/run -c 0.2 -p -r "-1 0.05")
slurry_case_test(seed_reproducible               seedParticles/reproducible)
slurry_case_test(seed_impossible_cv07            seedParticles/impossible -c 0.7)
slurry_case_test(seed_jammed_cv034               seedParticles/impossible -c 0.34 -m "insertion jammed")
slurry_case_test(seed_checker_catches            seedParticles/checkerCatches)

# Porosity split of one grain over cells (tests/porositySplit): divided is
# exact against an integration (5e-6 of the grain volume), conservative
# (1e-12) and continuous (no cell changes faster than 2 pi r^2 per unit
# displacement) through a corner, along a wall and across a cyclic seam,
# in 2D and on a 3D mesh (a cell corner, three cyclic directions' seams);
# centreCell jumps by the whole grain and must fail the same check
add_test(NAME porositySplit_divided_exact_continuous
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/porositySplit/run -m divided)
add_test(NAME porositySplit_divided_3D_corner
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/porositySplit/run -m divided -3)
set_tests_properties(porositySplit_divided_3D_corner PROPERTIES LABELS case TIMEOUT 120)
add_test(NAME porositySplit_centreCell_jumps
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/porositySplit/run -m centreCell)
set_tests_properties(porositySplit_divided_exact_continuous PROPERTIES LABELS case TIMEOUT 120)
set_tests_properties(porositySplit_centreCell_jumps PROPERTIES LABELS case TIMEOUT 120
    PASS_REGULAR_EXPRESSION "path through a corner \\(centreCell[^\n]*largest change of a cell [0-9][0-9][0-9]")

# Fixed bed (frozen grains, porosity 0.43, doubly periodic): dp/L vs Ergun;
# solid volume conserved by every porosity model, grains straddling cells
# and periodic boundaries
slurry_case_test(fixedBed_ergun_divided          fixedBed/run -m divided -t 5)
slurry_case_test(fixedBed_conservation_centreCell fixedBed/run -m centreCell -t 0)
slurry_case_test(fixedBed_conservation_diffusion fixedBed/run -m diffusion -t 0)

# Restart from latestTime continues as the uninterrupted run (binary fluid
# fields, full DEM state in <time>/particles): positions to 1e-12 m
slurry_case_test(restart_continues_exactly      restart/run -t 1e-12)

# Hindered settling (periodic box, cv 0.03/0.06/0.12): Richardson-Zaki
# exponent within 15% of Garside & Al-Dibouni, with the default pressure
# force (implicit, theta 0.75: the grains moved by the pressure of the
# step's end)
slurry_case_test(hinderedSettling_richardsonZaki hinderedSettling/run -t 15)
# The same with the explicit force: a steady state, so the same exponent
slurry_case_test(hinderedSettling_explicitPressure hinderedSettling/run -t 15 -e "pressureCoupling explicit")
# The coarse-grained exchange (diffusion over 3 grain diameters with
# smoothExchange, tests/benchmarks/meshConvergence) keeps the tolerances on
# the meshes of 2, 4, 8 (fixed bed) cells across the 4 mm channel: cells of
# 2, 1, 0.5 mm (finer ones measured by hand: README)
foreach(n 6 12 24)
    slurry_case_test(fixedBed_ergun_diffusion_exchange_n${n} fixedBed/run -m diffusion -c "bandwidth 3, smoothExchange true" -n ${n} -t 5)
endforeach()
foreach(n 15 30)
    slurry_case_test(settling_diffusion_exchange_n${n} settling/run -m diffusion -c "bandwidth 3, smoothExchange true" -n ${n} -t 3)
endforeach()
slurry_case_test(hinderedSettling_diffusion_exchange_n6 hinderedSettling/run -p diffusion -k "bandwidth 3, smoothExchange true" -n 6 -t 15)

# tutorials/dropTest: Allrun in a temporary copy; columns, no rebound at St < 5,
# e/e_dry within 0.15 of exp(-35/St) for 30 <= St <= 1000 (0.20 for the 0.6 mm pair), PNG
add_test(NAME tutorial_dropTest
         COMMAND ${CMAKE_SOURCE_DIR}/tutorials/dropTest/check --run --binary $<TARGET_FILE:demDropTest>)
set_tests_properties(tutorial_dropTest PROPERTIES LABELS tutorial TIMEOUT 300)
# Every front end reads the same contact defaults: the coupling's dump, demDropTest --print-defaults
add_test(NAME contactDefaults_frontEndsAgree
         COMMAND ${CMAKE_SOURCE_DIR}/tests/cases/contactDefaults/run $<TARGET_FILE:demDropTest>)
set_tests_properties(contactDefaults_frontEndsAgree PROPERTIES LABELS case TIMEOUT 300)
add_test(NAME demDropTest_rejects_bad_input
         COMMAND ${CMAKE_SOURCE_DIR}/tests/cases/demDropTest/badInput $<TARGET_FILE:demDropTest>)
add_test(NAME demDropTest_rejects_bad_option COMMAND demDropTest --viscosity -1)
set_tests_properties(demDropTest_rejects_bad_option PROPERTIES
    PASS_REGULAR_EXPRESSION "option --viscosity: -1 is outside the range; valid range \\(0, 10\\] Pa s")

# channelStats function object: window means, section flux, clog detection, dictionary errors
slurry_case_test(channelStats_fluid_mean         channelStats/fluidMean -t 1e-6)
slurry_case_test(channelStats_section_flux       channelStats/sectionFlux -t 5)
slurry_case_test(channelStats_clog_valve         channelStats/clogDetection -c valve)
slurry_case_test(channelStats_no_clog_flowing    channelStats/clogDetection -c flowing)
slurry_case_test(channelStats_bad_keyword        channelStats/badKeyword -k typo)
slurry_case_test(channelStats_bad_window_keyword channelStats/badKeyword -k window)
slurry_case_test(channelStats_out_of_range       channelStats/badKeyword -k range)
slurry_case_test(channelStats_window_outside     channelStats/badKeyword -k outside)
foreach(k integer section switch direction)
    slurry_case_test(channelStats_bad_${k} channelStats/badKeyword -k ${k})
endforeach()
slurry_case_test(channelStats_short_run_warned channelStats/shortRunWarning)
slurry_case_test(channelStats_stop_at_steady     channelStats/stopAtSteady)
slurry_case_test(channelStats_steady_spin_up     channelStats/spinUp -t 2)

# channelFlowState (tests/cases/flowState/run documents each): on a 0.1 m
# fed channel the front follows the integral of the sand's mean velocity
# within 10 %; the fed channel to 0.82 s is flowing; a random pack seeded at
# cv 0.32 in 0.04-0.06 m and held by a valve that stops the
# water is a clog there (within a 5 mm bin); a valve that stops the water
# for 0.03 s makes the front stall and restart: intermittent; bad keywords
# stop naming the file, keyword, value and range
slurry_case_test(flowState_front_integral   flowState/run -m front)
slurry_case_test(flowState_flowing          flowState/run -m flowing)
slurry_case_test(flowState_clog_place       flowState/run -m clog)
slurry_case_test(flowState_stop_go          flowState/run -m stopGo)
slurry_case_test(flowState_bad_input        flowState/run -m badInput)

# Bad input: non-zero exit, message naming file, keyword and valid range, no time written
foreach(row demKeywordMisspelt couplingKeywordMisspelt densityMissing densityZero densityNegative
        radiusZero radiusNegative viscosityZero viscosityNegative stiffnessZero stiffnessNegative
        restitutionZero restitutionAboveOne apparentRadiusSmaller hMinZero hMinNegative
        overlapping overlappingRelaxed outsideMesh stepAboveCritical meshNotOneCellThick
        noWallPatches particlesMissing particlesTruncated particlesGarbage
        restartParticlesTruncated restartParticlesGarbage particleNaNVelocity
        particleRunawayVelocity divergingRun dragCouplingUnknown dragCouplingWrongCase
        pressureCouplingUnknown pressureImplicitnessAboveOne
        # issue 17
        emptyChannel lastGrainLeaves seedNoParticle seedKeywordMisspelt seedSubKeywordMisspelt
        demPropertiesMissing demPropertiesEmpty demPropertiesBrokenHeader
        demPropertiesRemovedAtRestart coeffsKeywordMisspelt coeffsOfModelWithout
        coeffsOfModelNotSelected bandwidthHuge smoothExchangeWithWallProfile smoothExchangeNotSwitch
        grainInsideWall grainWiderThanChannel
        duplicateParticleId radiusTiny spinHuge coincidentRelaxed particlesUnknownKeyword
        nParticlesNonInteger restartWaitingInconsistent restartHistoryUnequal
        restartHistoryPartnerMissing restartNegativeCounter restartNegativeTime
        nSubstepsNonInteger duplicateKey collisionTimeWithStiffness gravityAlongEmpty
        contactNotNumber writeIntervalNegative endTimeNegative serialRestartOfDecomposed
        # red team of the turbulence, free-flight and flow-state inputs
        turbulentCarrier turbulencePropertiesEmpty turbulencePropertiesBrokenHeader
        turbulencePropertiesMisspeltName turbulenceDuplicateKey turbulenceCoeffsMisspelt
        turbulenceKeywordMisspelt turbulenceKeywordMisplaced turbulenceSubDictNotSelected
        freeFlightOneSubstep freeFlightFrozen flowStateWaterOnly feedVelocityHuge
        # red team 2: vectors, transportProperties, the wall law's dictionary
        seedVelocityNotVector seedRegionTwoComponents wallLawKeywordMisspelt wallLawMovingValue
        transportKeywordMisspelt drivingGradientAlongEmpty transportDuplicateKey rhoNotNumber rhoHuge
        particleBoundaryModelNumber recycleInletWall
        particleOffSlab particleVelocityAlongEmpty particleSpinInPlane
        maxCoZero maxDeltaTZero adjustTimeStepWord writePrecisionZero)
    slurry_case_test(badInput_${row} badInput/run ${row})
endforeach()
# A run killed while writing: last complete time readable and restartable
slurry_case_test(killWhileWriting_restartable killWhileWriting/run -n 4)
# The red team (tests/cases/redTeam/inputs, all: tests/cases/redTeam/run -j 2):
# a fast representative subset, 0 bad and 0 poor
slurry_case_test(redTeam_subset redTeam/run
    "^(densityWord|contactDuplicate|nSubstepsExp|positionNaN|idAboveNextId|seedRegionTypo|gravityHuge|statisticsTypo|lubricationOff|channelStatsBadTolerance|recycleInletIsOutlet|gravityNaN|feedRampNegativeLater|deltaTTiny|thetaWithExplicit|nCorrectorsZero|latestTimeTruncatedU|nuHuge|UInitialHuge|seedTimeNaN|restartStaleParticles|pimpleTypo|ddtSteadyState|functionObjectTypeTypo|deltaTBeyondEnd|timeFormatFixed|feedThroughCyclic|interpolationSchemeTypo)$")
# The red team of the parallel inputs (tests/cases/redTeam/parallelInputs,
# mpirun -np 2 on the segment decomposed in two): the launch against
# -parallel and the decomposition, stale processor meshes, one rank's bad
# mesh or field, the particles, restarts with processors out of step, a
# rank killed mid-run (every process ends, the case restarts); 0 bad
slurry_case_test(redTeam_parallel redTeam/parallel)
# One solver per case folder, no stale lock after a kill
slurry_case_test(caseLock_secondSolverRefused caseLock/run)
# A full disk under the log ends a run with exit 1, not OpenFOAM's error
# recursion (exit 139), and leaves no header-only result file
slurry_case_test(fullDisk_exitCode fullDisk/run)
# A blank in the case path stops before OpenFOAM drops it, naming the way out
slurry_case_test(casePath_blankRefused casePath/run)
# ... with purgeWrite 1: the old time removed only after the new one is complete
slurry_case_test(killWhileWriting_purgeWrite killWhileWriting/run -n 3 -p 1)

# Channel tutorials: Allrun -short in a temporary copy; channelStats.dat header
# and rows (sand slower than the fluid), report lines, plots/channelStats.png, VTK indexes
slurry_case_test(tutorial_channel2mm_short tutorials/run -c channel2mm)
slurry_case_test(tutorial_channel4mm_short tutorials/run -c channel4mm)
slurry_case_test(tutorial_channel2mmFeed_short tutorials/run -c channel2mmFeed)
# the main job's parallel path (Allrun -np 2: decomposePar, mpirun, reconstructPar)
slurry_case_test(tutorial_channel4mm_short_np2 tutorials/run -c channel4mm -n 2)
# ... and where MPI cannot start: Allrun says so and runs serially
slurry_case_test(tutorial_channel4mm_noMpi tutorials/run -c channel4mm -f)
set_tests_properties(tutorial_channel2mm_short tutorial_channel4mm_short tutorial_channel2mmFeed_short
    tutorial_channel4mm_short_np2 tutorial_channel4mm_noMpi
    PROPERTIES LABELS "case;tutorial")

# Where methods fail (issue 9): each provocation finishes finite or stops
# with a clear message; never runs on with NaN
foreach(row lubricationGapToZero cellsSmallerThanGrains largeFluidStep
        largeFluidStepImplicitPressure explicitLargeFluidStep hertzStepAboveCritical
        demStepAboveCritical veryHighPressure)
    slurry_case_test(stability_${row} stability/run ${row})
endforeach()

# Parallel runs (mpirun -np 2, decomposePar simple along x) against serial:
# counts exact, positions to 1e-9 m over 30-40 fluid steps (round-off
# measured 1e-12 to 2e-11 m; a single wrong contact substep moves a grain
# ~5e-8 m); porosity of moving grains to 2e-7 (a grain across a face moved
# by 1e-9 m changes its cell's porosity by pi a^2 1e-9 m / V_cell = 1.2e-7),
# of frozen grains to 1e-12 (round-off); contact forces across the processor
# boundary to 1e-12 (relative) after one fluid step, 1e-9 after four; restart in parallel and of the parallel
# output serially
slurry_case_test(parallel_matches_serial        parallel/run -m match -t 1e-9 -f 2e-7)
slurry_case_test(parallel_matches_serial_3d     parallel/run -m match3d -t 1e-9)
slurry_case_test(parallel_porosity_divided      parallel/run -m porosity -p divided -f 1e-12)
slurry_case_test(parallel_porosity_diffusion    parallel/run -m porosity -p diffusion -f 1e-12)
# the coarse-grained exchange: the diffused drag source (particleDragCoeff)
# and porosity match serial; the grains' filtered fluid velocity too (the
# frozen grains' drag, from it, is what particleDragCoeff holds)
slurry_case_test(parallel_porosity_diffusion_exchange parallel/run -m porosity -p diffusion -c "smoothExchange true" -f 1e-12)
# a 3D slot periodic in depth and along (processorCyclic) on 2 ranks, grains
# at the corners of processor faces with cyclic, internal and wall faces:
# split exactly (the corner parts across a processor face to the other
# side; they once were written out of bounds), the volume conserved, as serial
slurry_case_test(parallel_porosity_corners3d    parallel/run -m corners3d -p divided -f 1e-12)
slurry_case_test(parallel_migration_periodic    parallel/run -m migration -t 1e-9)
# the same with dragCoupling explicit: the drag a grain held, its slip and
# reversal count travel with it (the new owner gives the fluid that drag)
slurry_case_test(parallel_migration_periodic_explicit parallel/run -m migration -t 1e-9 -d explicit)
# pressureCoupling implicit: the correction moves the grains (and migrates
# them); 2 ranks as serial. The correction turns the pressure's round-off
# straight into displacement, so the migration scene's chaos grows faster
# (1.5e-10 m after 30 steps against 1.2e-12 explicit; a serial restart of
# the parallel output 1.4e-9 m; the match scene 2.2e-9 m after 40 steps
# against 5e-11 explicit): 1e-8 m
slurry_case_test(parallel_matches_serial_implicitPressure parallel/run -m match -t 1e-8 -f 2e-7 -e "pressureCoupling implicit")
slurry_case_test(parallel_migration_periodic_implicitPressure parallel/run -m migration -t 1e-8 -e "pressureCoupling implicit")
slurry_case_test(parallel_contact_across_boundary parallel/run -m contact -t 1e-12)
# open inlet and outlet on different processors: counts exact every step,
# outflow removed, or re-injected at the inlet by the other processor
slurry_case_test(parallel_throughflow_removed   parallel/run -m throughflow -r false)
slurry_case_test(parallel_throughflow_recycled  parallel/run -m throughflow -r true)
# The reference study's driver (tutorials/study/Allrun): two tiny cases in a
# temporary copy; CSV columns and rows, plots, REPORT.md sections, resume
# (finished cases kept), a failing case recorded without stopping the other
slurry_case_test(study_driver_smoke study/run)
set_tests_properties(study_driver_smoke PROPERTIES LABELS "case;tutorial")
