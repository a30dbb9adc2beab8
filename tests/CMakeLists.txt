include(Catch)

add_executable(bics_tests
  main.cpp
  sh/test_legendre.cpp
  sh/test_transform.cpp
  sh/test_rotation.cpp
  surface/test_geometry.cpp
  surface/test_shapes.cpp
  surface/test_parallel.cpp
  surface/test_closest_point.cpp
  membrane/test_consistency.cpp
  membrane/test_analytic.cpp
  kernels/test_blake.cpp
  kernels/test_two_wall.cpp
  quadrature/test_singular.cpp
  quadrature/test_near.cpp
  solver/test_velocity.cpp
  solver/test_drop.cpp
  solver/test_capsule.cpp
  solver/test_integrators.cpp
  solver/test_rigid.cpp
  solver/test_probe.cpp
  solver/test_simulation.cpp
  solver/test_wall.cpp
  solver/test_two_walls.cpp
  solver/test_hard.cpp
  solver/test_stresslet.cpp
  solver/test_semi_implicit.cpp
  scene/test_scene.cpp
  scene/test_effects.cpp
  io/test_checkpoint.cpp
)
target_include_directories(bics_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bics_tests PRIVATE bics_core Catch2::Catch2 bics_warnings)

set(BICS_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

# Every test case at np = 1, one ctest entry each; a name that matches no test case fails
# (--warn NoTests) instead of passing without running anything.
catch_discover_tests(bics_tests EXTRA_ARGS --warn NoTests PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}")

# Tests tagged [parallel] again at np = 2: they must give the same numbers.
add_test(NAME "parallel:np2" COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
         $<TARGET_FILE:bics_tests> "[parallel]")
set_tests_properties("parallel:np2" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" PROCESSORS 2)

# The command line: the accuracy study runs and prints its CSV header.
add_test(NAME "cli:accuracy-surface" COMMAND bics accuracy surface --csv --pmax 8)
set_tests_properties("cli:accuracy-surface" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "^case,quantity,param,value,error,seconds")
add_test(NAME "cli:accuracy-membrane" COMMAND bics accuracy membrane --csv --pmax 8)
set_tests_properties("cli:accuracy-membrane" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "capsule:skalak-C1,load-max-rel,8,")
add_test(NAME "cli:accuracy-quadrature-bad-pmax" COMMAND bics accuracy quadrature --pmax 99)
set_tests_properties("cli:accuracy-quadrature-bad-pmax" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "--pmax must lie in \\[8, 36\\]")
# the cells' mean velocities change by about 7.5e-7 at q = p - 2 (sources on the order-p grid)
add_test(NAME "cli:accuracy-wall-grid" COMMAND bics accuracy wall-grid --csv --pmax 6)
set_tests_properties("cli:accuracy-wall-grid" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "wall-grid:p=6,cell-mean,4,4,[0-9.]+e-0[67],")
add_test(NAME "cli:accuracy-drag-bad-pmax" COMMAND bics accuracy drag --pmax 2)
set_tests_properties("cli:accuracy-drag-bad-pmax" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "--pmax must lie in \\[4, 16\\]")
# bics green: the one-wall regular part at the source is diag(-3/(2h), -3/(4h), -3/(4h)); h = 2 here
add_test(NAME "cli:green-one-wall-regular" COMMAND bics green --walls one --source 2,0,0 --target 2,0,0 --regular)
set_tests_properties("cli:green-one-wall-regular" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "-7.5000000000000000e-01 +-?0.0000000000000000e\\+00 +-?0.0000000000000000e\\+00")
add_test(NAME "cli:green-target-in-wall" COMMAND bics green --walls one --source 1,0,0 --target -1,0,0)
set_tests_properties("cli:green-target-in-wall" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "must lie in the fluid")
add_test(NAME "cli:green-bad-point" COMMAND bics green --walls none --source 1,0 --target 0,0,0)
set_tests_properties("cli:green-bad-point" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "three comma-separated numbers")
# bics check: shipped scenes are valid, a bad one fails with its message and exit status 1
file(GLOB shipped_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/scenes/*.toml)
foreach(path ${shipped_scenes})
  get_filename_component(scene ${path} NAME_WE)
  add_test(NAME "cli:check-${scene}" COMMAND bics check ${PROJECT_SOURCE_DIR}/data/scenes/${scene}.toml)
  set_tests_properties("cli:check-${scene}" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" PASS_REGULAR_EXPRESSION "scene is valid")
endforeach()
# the scenes of the saved pair states in data/states (what `bics run SCENE --from STATE` takes)
file(GLOB shipped_state_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/states/*/scene-*.toml)
foreach(path ${shipped_state_scenes})
  get_filename_component(study_dir ${path} DIRECTORY)
  get_filename_component(study ${study_dir} NAME)
  add_test(NAME "cli:check-state-${study}" COMMAND bics check ${path})
  set_tests_properties("cli:check-state-${study}" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" PASS_REGULAR_EXPRESSION "scene is valid")
endforeach()
add_test(NAME "cli:check-missing-file" COMMAND bics check ${PROJECT_SOURCE_DIR}/data/scenes/no-such-scene.toml)
set_tests_properties("cli:check-missing-file" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" WILL_FAIL TRUE)
# bics run end to end: outputs, no silent overwrite, resume (at np = 2) equal to the uninterrupted run
add_test(NAME "cases:run-from" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/run_from.sh $<TARGET_FILE:bics>)
set_tests_properties("cases:run-from" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}")
add_test(NAME "cases:run-resume" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/run_resume.sh $<TARGET_FILE:bics> ${MPIEXEC_EXECUTABLE})
set_tests_properties("cases:run-resume" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" PROCESSORS 2
                     PASS_REGULAR_EXPRESSION "run_resume: all checks passed")
# bics pair continued from a saved state (at np = 2, with a raised --t-max) equal to the uninterrupted study
add_test(NAME "cases:pair-resume" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/pair_resume.sh $<TARGET_FILE:bics> ${MPIEXEC_EXECUTABLE})
set_tests_properties("cases:pair-resume" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" PROCESSORS 2
                     PASS_REGULAR_EXPRESSION "pair_resume: all checks passed")
add_test(NAME "cli:unknown-study" COMMAND bics accuracy nosuchstudy)
set_tests_properties("cli:unknown-study" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" WILL_FAIL TRUE)
# bics green --walls two: the mid-plane regular part along the walls, -(3/4) l G' = 1.00412 for W = 2
add_test(NAME "cli:green-two-walls-regular" COMMAND bics green --walls two --gap 2 --source 0,0,0 --target 0,0,0 --regular --tol 1e-8)
set_tests_properties("cli:green-two-walls-regular" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "-1.33882811[0-9]*e\\+00 *\n")
add_test(NAME "cli:green-two-walls-outside" COMMAND bics green --walls two --gap 2 --source 0,0,0 --target 1.2,0,0)
set_tests_properties("cli:green-two-walls-outside" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "must lie between the walls")
# the periodic stress kernel through bics green (its values are tested in tests/kernels)
add_test(NAME "cli:green-periodic-stress" COMMAND bics green --walls two --gap 3 --source 0.2,0.5,-1 --target -0.3,0,1 --periodic 9,16 --stress)
set_tests_properties("cli:green-periodic-stress" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "stress kernel")
add_test(NAME "cli:accuracy-green" COMMAND bics accuracy green --csv --pairs 10 --tolmin 1e-6)
set_tests_properties("cli:accuracy-green" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "two-wall-fast,ns-per-tensor,(1e-06|9[.]9+[0-9]*e-07),")
# bics pair: a short study writes its table (reported as not stationary) and refuses bad input
add_test(NAME "cli:pair-short" COMMAND bash -c "rm -rf pair-short && $<TARGET_FILE:bics> pair -o pair-short --gaps 3 --t-max 0.3 --window 0.1 && test -s pair-short/orbit-W3.00.csv && grep -q ',no$' pair-short/pair.csv"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli:pair-short" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "W = 3 R: dZ0 = 3[.][0-9]+ R = 1[.]2[0-9]+ W, dX0 = [+]0[.]05[0-9]* R after 0[.]3 strain units [(]NOT stationary[)]")
add_test(NAME "cli:pair-periodic-short" COMMAND bash -c "rm -rf pair-periodic-short && $<TARGET_FILE:bics> pair -o pair-periodic-short --gaps 3 --box 9,16 --t-max 0.3 --window 0.1 && grep -q '^3,3[.][0-9]*,1[.]2' pair-periodic-short/pair.csv"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli:pair-periodic-short" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}")
add_test(NAME "cli:pair-bad-wall-order" COMMAND bics pair --p 6 --wall-order 7)
set_tests_properties("cli:pair-bad-wall-order" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "--wall-order must lie in \\[2, p\\]")
add_test(NAME "cli:pair-bad-gap" COMMAND bics pair --gaps 1.5)
set_tests_properties("cli:pair-bad-gap" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "each gap must lie in")
# the rigid control (completed double layer, GMRES) at low resolution, and a refused option
add_test(NAME "cli:pair-rigid-short" COMMAND bash -c "rm -rf pair-rigid-short && $<TARGET_FILE:bics> pair -o pair-rigid-short --model rigid --p 4 --gaps 3 --integrator heun --dt 0.1 --t-max 0.3 --window 0.1 && grep -q '^3,3[.][0-9]*,1[.]2' pair-rigid-short/pair.csv"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli:pair-rigid-short" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "W = 3 R: dZ0 = 3[.][0-9]+ R")
add_test(NAME "cli:pair-rigid-no-ca" COMMAND bics pair --model rigid --ca 0.1)
set_tests_properties("cli:pair-rigid-no-ca" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "do not apply to rigid spheres")
# the seed's Skalak membrane (C = 200) in semi-implicit ROS2 steps, and the options it refuses
add_test(NAME "cli:pair-skalak-short" COMMAND bash -c "rm -rf pair-skalak-short && $<TARGET_FILE:bics> pair -o pair-skalak-short --gaps 3 --law skalak --integrator ros2 --dt 0.02 --t-max 0.3 --window 0.1 && grep -q '^3,3[.][0-9]*,1[.]2' pair-skalak-short/pair.csv"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli:pair-skalak-short" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "W = 3 R: dZ0 = 3[.][0-9]+ R = 1[.]2[0-9]+ W, dX0 = [+]0[.]05[0-9]* R after 0[.]3 strain units")
add_test(NAME "cli:pair-c-needs-skalak" COMMAND bics pair --c 100)
set_tests_properties("cli:pair-c-needs-skalak" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "--c is Skalak's area dilation; add --law skalak")
add_test(NAME "cli:pair-rigid-not-implicit" COMMAND bics pair --model rigid --integrator ros2)
set_tests_properties("cli:pair-rigid-not-implicit" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "rigid spheres have no membrane to step implicitly")
# --volume-correction: the cells' volumes restored whenever |dV/V0| passes 1e-5 (uncorrected: 3e-5 by t = 0.5)
add_test(NAME "cli:pair-volume-correction" COMMAND bash -c "rm -rf pair-vc && $<TARGET_FILE:bics> pair -o pair-vc --gaps 3 --p 4 --t-max 0.5 --window 0.2 --volume-correction 1e-5 && awk -F, 'NR > 1 && $4 > 1.2e-5 { exit 1 }' pair-vc/orbit-W3.00.csv"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli:pair-volume-correction" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "volume error up to [0-9.]+e-06 [(][1-9][0-9]* corrections[)]")
add_test(NAME "cli:pair-bad-model" COMMAND bics pair --model blob)
set_tests_properties("cli:pair-bad-model" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "--model must be capsule, rbc or rigid")
foreach(cmd run check pair accuracy green)
  add_test(NAME "cli:help-${cmd}" COMMAND bics ${cmd} --help)
  set_tests_properties("cli:help-${cmd}" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" PASS_REGULAR_EXPRESSION "usage: bics ${cmd}")
endforeach()
add_test(NAME "cli:run-bad-max-steps" COMMAND bics run ${PROJECT_SOURCE_DIR}/data/scenes/default.toml -o run-bad-max-steps --max-steps ten)
set_tests_properties("cli:run-bad-max-steps" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "--max-steps takes a whole number")
add_test(NAME "cli:pair-mean-rule-short" COMMAND bash -c "rm -rf pair-mean-short && $<TARGET_FILE:bics> pair -o pair-mean-short --gaps 3 --t-max 0.5 --window 0.2 --rule mean && grep -q '^3,3[.][0-9]*,1[.]2' pair-mean-short/pair.csv")
set_tests_properties("cli:pair-mean-rule-short" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "means over the last 0.2")
add_test(NAME "cli:pair-bad-rule" COMMAND bics pair --rule median)
set_tests_properties("cli:pair-bad-rule" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "--rule must be range or mean")
add_test(NAME "cli:pair-bad-dx-rel" COMMAND bics pair --dx-rel 1.5)
set_tests_properties("cli:pair-bad-dx-rel" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "--dx-rel must lie in")
# scripts/plot_pair.py --summary (tumbles, period means) on a made-up pair with known answers; by
# /usr/bin/python3, the interpreter scripts/setup.sh gives numpy (another python3 may come first on PATH)
add_test(NAME "scripts:plot-pair-summary" COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/plot_pair_summary.py ${PROJECT_SOURCE_DIR}/scripts/plot_pair.py)
set_tests_properties("scripts:plot-pair-summary" PROPERTIES PASS_REGULAR_EXPRESSION "plot_pair_summary: all checks passed")
# bics probe: the flow at points of a saved pair state (symmetry), and bad points refused
add_test(NAME "cases:probe" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/probe.sh $<TARGET_FILE:bics> ${PROJECT_SOURCE_DIR})
set_tests_properties("cases:probe" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" PASS_REGULAR_EXPRESSION "probe: all checks passed")
