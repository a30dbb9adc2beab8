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
  membrane/test_aliasing.cpp
  kernels/test_blake.cpp
  kernels/test_two_wall.cpp
  kernels/test_screened.cpp
  kernels/test_two_wall_spectral.cpp
  quadrature/test_singular.cpp
  quadrature/test_near.cpp
  solver/test_velocity.cpp
  solver/test_krylov.cpp
  solver/test_terms.cpp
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
  scene/test_fuzz.cpp
  io/test_checkpoint.cpp
  io/test_output_times.cpp
  diagnostics/test_relaxation.cpp
  diagnostics/test_stationarity.cpp
)
target_include_directories(bics_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(bics_tests PRIVATE BICS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bics_tests PRIVATE bics_core Catch2::Catch2 bics_warnings)

set(BICS_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

# Every test case at np = 1, one ctest entry each; a name that matches no test case fails
# (--warn NoTests) instead of passing without running anything.
# Labels: unit (the quick tier, `ctest -L unit`), slow ([slow]: unit tests of more than a few
# seconds), hard ([hard]: stiff and ill-conditioned cases), validation ([validation]: against
# published values), cli (the command line), parallel (np = 2).
catch_discover_tests(bics_tests TEST_SPEC "~[hard]~[validation]~[slow]" EXTRA_ARGS --warn NoTests
                     PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" LABELS unit)
catch_discover_tests(bics_tests TEST_SPEC "[slow]~[hard]~[validation]" EXTRA_ARGS --warn NoTests
                     PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" LABELS slow)
catch_discover_tests(bics_tests TEST_SPEC "[hard]" EXTRA_ARGS --warn NoTests
                     PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" LABELS hard)
catch_discover_tests(bics_tests TEST_SPEC "[validation]~[hard]" EXTRA_ARGS --warn NoTests
                     PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" LABELS validation)

# Tests tagged [parallel] again at np = 2: they must give the same numbers.
add_test(NAME "parallel:np2" COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
         $<TARGET_FILE:bics_tests> "[parallel]")
set_tests_properties("parallel:np2" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" PROCESSORS 2 LABELS parallel)


# Command-line checks. Each passes only by its exit status: bics_expect(NAME STATUS REGEX ARGS...)
# runs `bics ARGS...` through cases/expect.sh, which also requires REGEX ('' for none) in its
# output; scripts in cases/ exit non-zero on any failed check.
function(bics_expect name status regex)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/expect.sh ${status} "${regex}" $<TARGET_FILE:bics> ${ARGN}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" LABELS cli)
endfunction()
# bics_case(NAME SCRIPT [LABELS...]): a script of cases/ with the bics binary and the source tree
function(bics_case name script)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/${script} $<TARGET_FILE:bics> ${MPIEXEC_EXECUTABLE}
           ${PROJECT_SOURCE_DIR} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(labels cli ${ARGN})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" LABELS "${labels}")
  if("parallel" IN_LIST labels)
    set_tests_properties(${name} PROPERTIES PROCESSORS 2)
  endif()
endfunction()

# the accuracy studies run and print their CSV, and refuse bad ranges
bics_expect("cli:accuracy-surface" 0 "^case,quantity,param,value,error,seconds" accuracy surface --csv --pmax 8)
bics_expect("cli:accuracy-membrane" 0 "capsule:skalak-C1,load-max-rel,8," accuracy membrane --csv --pmax 8)
bics_expect("cli:accuracy-quadrature-bad-pmax" 1 "--pmax: takes a whole number in \\[8, 36\\]" accuracy quadrature --pmax 99)
bics_expect("cli:accuracy-drag-bad-pmax" 1 "--pmax: takes a whole number in \\[4, 16\\]" accuracy drag --pmax 2)
bics_expect("cli:accuracy-green" 0 "two-wall-fast,ns-per-tensor,(1e-06|9[.]9+[0-9]*e-07)," accuracy green --csv --pairs 10 --tolmin 1e-6)
bics_expect("cli:accuracy-wall-spectral" 0 "two-wall-spectral,modes,1e-10,[0-9]+," accuracy wall-spectral --csv --pairs 4)
bics_expect("cli:unknown-study" 1 "unknown" accuracy nosuchstudy)
bics_expect("cli:green-target-in-wall" 1 "must lie in the fluid" green --walls one --source 1,0,0 --target -1,0,0)
bics_expect("cli:green-bad-point" 1 "three comma-separated numbers" green --walls none --source 1,0 --target 0,0,0)
bics_expect("cli:green-two-walls-outside" 1 "must lie between the walls" green --walls two --gap 2 --source 0,0,0 --target 1.2,0,0)
# the periodic stress kernel through bics green (its values are tested in tests/kernels)
bics_expect("cli:green-periodic-stress" 0 "stress kernel"
            green --walls two --gap 3 --source 0.2,0.5,-1 --target -0.3,0,1 --periodic 9,16 --stress)
# bics check: shipped scenes are valid, a bad one fails with its message and exit status 1
file(GLOB shipped_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/scenes/*.toml)
foreach(path ${shipped_scenes})
  get_filename_component(scene ${path} NAME_WE)
  bics_expect("cli:check-${scene}" 0 "scene is valid" check ${path})
endforeach()
# the scenes of the saved pair states in data/states (what `bics run SCENE --from STATE` takes)
file(GLOB shipped_state_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/states/*/scene-*.toml)
foreach(path ${shipped_state_scenes})
  get_filename_component(study_dir ${path} DIRECTORY)
  get_filename_component(study ${study_dir} NAME)
  get_filename_component(scene ${path} NAME_WLE)
  bics_expect("cli:check-state-${study}-${scene}" 0 "scene is valid" check ${path})
endforeach()
bics_expect("cli:check-missing-file" 1 "no-such-scene.toml" check ${PROJECT_SOURCE_DIR}/data/scenes/no-such-scene.toml)
foreach(cmd run check pair probe accuracy green)
  bics_expect("cli:help-${cmd}" 0 "usage: bics ${cmd}" ${cmd} --help)
endforeach()
# the README's command-line section names only commands and options that --help lists
add_test(NAME cases:readme-help COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/readme_help.py
         $<TARGET_FILE:bics> ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(cases:readme-help PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" LABELS cli)
bics_expect("cli:run-bad-max-steps" 1 "--max-steps: takes a whole number" run ${PROJECT_SOURCE_DIR}/data/scenes/default.toml -o run-bad-max-steps --max-steps ten)
# bics pair: options it refuses, with nothing written
bics_expect("cli:pair-bad-wall-order" 1 "--wall-order must lie in \\[2, p\\]" pair --p 6 --wall-order 7)
bics_expect("cli:pair-bad-gap" 1 "--gaps: takes a number in \\[2.5, 100\\]" pair --gaps 1.5)
bics_expect("cli:pair-rigid-no-ca" 1 "do not apply to rigid spheres" pair --model rigid --ca 0.1)
bics_expect("cli:pair-c-needs-skalak" 1 "--c is Skalak's area dilation; add --law skalak" pair --c 100)
bics_expect("cli:pair-rigid-not-implicit" 1 "rigid spheres have no membrane to step implicitly" pair --model rigid --integrator ros2)
bics_expect("cli:pair-bad-model" 1 "--model: must be capsule, rbc or rigid" pair --model blob)
bics_expect("cli:pair-bad-rule" 1 "--rule: must be fit, range or mean" pair --rule median)
bics_expect("cli:pair-fit-no-tol" 1 "--window, --tol and --dx-rel belong to --rule range or mean" pair --tol 1e-4)
bics_expect("cli:pair-range-no-accuracy" 1 "--accuracy and --fit-window belong to --rule fit" pair --rule range --accuracy 0.01)
bics_expect("cli:pair-bad-accuracy" 1 "--accuracy: takes a number in [(]0, 0.5[)]" pair --accuracy 1)
bics_expect("cli:pair-bad-box" 1 "--box takes two positive lengths Ly,Lz, e.g. 18,36, or none" pair --box 18)
bics_expect("cli:pair-bad-dx-rel" 1 "--dx-rel: takes a number in \\[0, 1[)]" pair --rule range --dx-rel 1.5)

# scripts: each exits non-zero on any failed check
bics_case("cases:run-from" run_from.sh)
bics_case("cases:run-resume" run_resume.sh parallel)
bics_case("cases:output-units" output_units.sh)
bics_case("cases:pair-resume" pair_resume.sh parallel)
bics_case("cases:probe" probe.sh)
bics_case("cases:accuracy-wall-grid" accuracy_wall_grid.sh)
bics_case("cases:green-values" green_values.sh)
bics_case("cases:bad-input" bad_input.sh)
bics_case("cases:kill-resume" kill_resume.sh)
# scripts/plot_pair.py --summary (tumbles, period means) on a made-up pair with known answers; by
# /usr/bin/python3, the interpreter scripts/setup.sh gives numpy (another python3 may come first on PATH)
add_test(NAME "scripts:plot-pair-summary" COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cases/plot_pair_summary.py ${PROJECT_SOURCE_DIR}/scripts/plot_pair.py)
set_tests_properties("scripts:plot-pair-summary" PROPERTIES LABELS cli)
foreach(c unbounded periodic default-box load-upsample rigid skalak mean-rule volume-correction)
  add_test(NAME "cases:pair-short-${c}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cases/pair_short.sh $<TARGET_FILE:bics>
           ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR} ${c})
  set_tests_properties("cases:pair-short-${c}" PROPERTIES ENVIRONMENT "${BICS_TEST_ENV}" LABELS cli)
endforeach()

# The Python readers (python/bics) against what bics writes: pytest on python/tests.
add_test(NAME python:readers COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python:readers PROPERTIES ENVIRONMENT "${BICS_TEST_ENV};BICS=$<TARGET_FILE:bics>" LABELS "cli;python")
