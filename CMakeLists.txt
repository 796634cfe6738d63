cmake_minimum_required(VERSION 3.25)
project(auvtune VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Benchmarking suite for controller tuners on a 3-DOF AUV")

# Release with optimisation unless the caller says otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the libraries also go into the Python module

option(AUVTUNE_BUILD_TESTS "Build the GoogleTest suite (needs GoogleTest, fuzzylite)" ON)
option(AUVTUNE_BUILD_BENCHMARKS "Build the Google Benchmark binaries (needs Google Benchmark, fuzzylite)" ON)
option(AUVTUNE_WITH_MPI "Let `compare` spread runs over MPI ranks when MPI is found" ON)
option(AUVTUNE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Bit-for-bit determinism between the scalar and the batched (SIMD lane) rollout needs
# the compiler to never fuse a*b+c on one path and not the other: contraction is off
# everywhere. The ISA level is fixed at configure time (x86-64-v3 = AVX2 + FMA) so two
# machines of this kind produce the same bits. -mno-fma as well: GCC 12's SLP vectoriser
# emits vfmaddsub (a fused a*b±c) even under -ffp-contract=off, which made the double
# rollout differ from the Jet rollout in the last bit (found by tests/plant_test.cpp).
set(AUVTUNE_ARCH "x86-64-v3" CACHE STRING "value for -march (empty: compiler default)")
add_compile_options(-ffp-contract=off -fno-math-errno -Wall -Wextra -Wno-unused-parameter)
# Functions start on a 64-byte boundary, so a kernel's inner layout (loop and branch
# alignment) does not depend on where the linker puts it. Measured on the 2-core EPYC: the
# same object code of the 16-lane STA kernel ran a 40 s chunk in 14.2 or 17.1 ms depending
# on its link position (GCC's default: 16 bytes); with 64 it is 14.2 at both.
add_compile_options(-falign-functions=64)
if(AUVTUNE_ARCH)
  add_compile_options(-march=${AUVTUNE_ARCH} -mno-fma)
endif()
# Eigen vectorises fixed-size objects it cannot align (Eigen::DontAlign) with unaligned
# loads unless this is 0. The rollout's state vector is such an object (closed_loop/rollout.hpp
# says why), so its RK4 arithmetic stays scalar. The macro changes no type's layout and no
# result: Eigen's element-wise operations give the same bits either way, and no reduction
# runs on an unaligned fixed-size object. Every target and every consumer of the installed
# package gets it (auvtune_controllers below), so all see the same Eigen.
set(AUVTUNE_EIGEN_DEFINITIONS EIGEN_UNALIGNED_VECTORIZE=0)
add_compile_definitions(${AUVTUNE_EIGEN_DEFINITIONS})

if(AUVTUNE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_definitions(AUVTUNE_NO_FLATTEN)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(NLopt REQUIRED)
find_package(Ceres REQUIRED)
find_package(pagmo 2.18 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET GLOBAL tomlplusplus)
if(AUVTUNE_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()

# ---------------------------------------------------------------------------------------
# One target per layer, explicit sources, each linking only the layers below it
# (tests/layering_test.py checks the #include lines against the same order).
#   support → paper → plant → controllers → closed_loop → objectives → problems → experiments
#   → reports → cli;  tuners depends on support only.
# ---------------------------------------------------------------------------------------
set(AUVTUNE_INCLUDE_DIR "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/auvtune>")

function(auvtune_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS" ${ARGN})
  add_library(auvtune_${name} STATIC ${L_SOURCES})
  add_library(auvtune::${name} ALIAS auvtune_${name})
  set_target_properties(auvtune_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(auvtune_${name} PUBLIC ${AUVTUNE_INCLUDE_DIR})
  target_link_libraries(auvtune_${name} PUBLIC ${L_DEPS})
endfunction()

# support/: CSV, number format, all-or-nothing files, ordered parallel-for, data folder.
auvtune_layer(support SOURCES support/binary_dir.cpp support/data_dir.cpp DEPS OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS})
target_compile_definitions(auvtune_support PRIVATE
  AUVTUNE_INSTALL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/auvtune")
# paper/: the paper's printed tables, read from paper/*.csv.
auvtune_layer(paper SOURCES paper/paper_data.cpp DEPS auvtune_support Eigen3::Eigen)
# plant/ + controllers/: header templates (the model and the laws) on any scalar type.
add_library(auvtune_controllers INTERFACE)
add_library(auvtune::controllers ALIAS auvtune_controllers)
set_target_properties(auvtune_controllers PROPERTIES EXPORT_NAME controllers)
target_include_directories(auvtune_controllers INTERFACE ${AUVTUNE_INCLUDE_DIR})
target_link_libraries(auvtune_controllers INTERFACE auvtune_paper Eigen3::Eigen)
target_compile_definitions(auvtune_controllers INTERFACE ${AUVTUNE_EIGEN_DEFINITIONS})
# closed_loop/: scenario (+ file), indices, rollout, batched rollout, family registry.
auvtune_layer(closed_loop
  SOURCES closed_loop/scenario_file.cpp closed_loop/batch_rollout.cpp closed_loop/controller_family.cpp
  DEPS auvtune_controllers PkgConfig::TOMLPP OpenMP::OpenMP_CXX)
# tuners/: box-constrained minimisers; know nothing about vehicles.
auvtune_layer(tuners
  SOURCES tuners/ceres_tuner.cpp tuners/evaluation_budget.cpp tuners/nlopt_tuner.cpp tuners/pso.cpp tuners/tuner_options.cpp
          tuners/random_search.cpp tuners/trace.cpp tuners/tuner.cpp tuners/tuner_registry.cpp
          tuners/pagmo_catalog.cpp tuners/pagmo_plugin.cpp tuners/restart_tuner.cpp tuners/evaluation_broker.cpp
          tuners/non_dominated_set.cpp tuners/hypervolume.cpp tuners/multi_objective_budget.cpp
          tuners/multi_objective_tuner.cpp tuners/multi_objective_registry.cpp
  DEPS auvtune_support Eigen3::Eigen OpenMP::OpenMP_CXX NLopt::nlopt Ceres::ceres)
# pagmo2 in a plugin, libauvtune_pagmo.so, loaded by the first pagmo tuner run (tuners/pagmo_plugin.hpp):
# linking libpagmo costs every process its static initialisers, about 50 ms. The plugin holds
# tuners/pagmo_*.cpp (pagmo's headers, and the Boost ones they pull in, stay there), links its own
# private copy of the pagmo-free layers it calls, and exports none of auvtune's symbols but its two C functions.
file(RELATIVE_PATH AUVTUNE_PLUGIN_BIN_RELPATH "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}/auvtune")
target_compile_definitions(auvtune_tuners PRIVATE AUVTUNE_PLUGIN_VERSION="${PROJECT_VERSION}"
  AUVTUNE_PLUGIN_BIN_RELPATH="${AUVTUNE_PLUGIN_BIN_RELPATH}"
  AUVTUNE_INSTALL_PLUGINDIR="${CMAKE_INSTALL_FULL_LIBDIR}/auvtune")
add_library(auvtune_pagmo MODULE tuners/pagmo_plugin_exports.cpp tuners/pagmo_tuner.cpp tuners/pagmo_es.cpp
            tuners/pagmo_multi_objective.cpp tuners/pagmo_hypervolume.cpp)
target_link_libraries(auvtune_pagmo PRIVATE auvtune_tuners Pagmo::pagmo)
target_compile_definitions(auvtune_pagmo PRIVATE AUVTUNE_PLUGIN_VERSION="${PROJECT_VERSION}")
set_target_properties(auvtune_pagmo PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(auvtune_pagmo PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined -Wl,--as-needed)
# pagmo's CMA-ES and xNES objects hold Eigen arrays allocated inside libpagmo, which Debian
# builds for the x86-64 baseline: the file that destroys them must allocate as libpagmo does
# (tuners/pagmo_es.cpp says why). The later -march wins over AUVTUNE_ARCH's.
# Under the sanitizers it is also built without them: ASan changes how Eigen allocates, and
# this file must allocate exactly as the (unsanitised) libpagmo does.
if(AUVTUNE_SANITIZE)
  set_source_files_properties(tuners/pagmo_es.cpp PROPERTIES COMPILE_OPTIONS "-march=x86-64;-mtune=generic;-fno-sanitize=all")
else()
  set_source_files_properties(tuners/pagmo_es.cpp PROPERTIES COMPILE_OPTIONS "-march=x86-64;-mtune=generic")
endif()
# objectives/: θ ↦ ITAE sum of a closed-loop rollout, as a tuner objective (+ Jet gradient).
auvtune_layer(objectives
  SOURCES objectives/auv_objective.cpp objectives/auv_gradient.cpp objectives/objective_spec.cpp objectives/auv_multi_objective.cpp
  DEPS auvtune_closed_loop auvtune_tuners Ceres::ceres)
# problems/: suites of (family × scenario class × objective) with seeded instances.
auvtune_layer(problems SOURCES problems/problem.cpp problems/reference_value.cpp DEPS auvtune_objectives)
# experiments/: tuning runs, tournaments, reproduction studies; write CSV/JSON.
auvtune_layer(experiments
  SOURCES experiments/tuning_run.cpp experiments/trace_recorder.cpp experiments/compare_plan.cpp experiments/compare_runner.cpp
          experiments/reproduce_run.cpp experiments/parameters_io.cpp experiments/run_store.cpp
          experiments/landscape_slice.cpp experiments/peak_force.cpp experiments/front_run.cpp
  DEPS auvtune_problems nlohmann_json::nlohmann_json)
target_compile_definitions(auvtune_experiments PRIVATE AUVTUNE_VERSION="${PROJECT_VERSION}")
if(MPI_CXX_FOUND)
  target_link_libraries(auvtune_experiments PUBLIC MPI::MPI_CXX)
  target_compile_definitions(auvtune_experiments PUBLIC AUVTUNE_HAVE_MPI=1)
endif()
# reports/: tables, plots, markdown from the files experiments wrote (never simulate).
auvtune_layer(reports
  SOURCES reports/compare_report.cpp reports/compare_stats.cpp reports/report_reproduction.cpp reports/suite_report.cpp
          reports/front_report.cpp
  DEPS auvtune_experiments)
# cli/: the auvtune command.
auvtune_layer(cli
  SOURCES cli/cli.cpp cli/simulate_command.cpp cli/tune_command.cpp cli/front_command.cpp cli/compare_command.cpp
          cli/reproduce_command.cpp cli/problems_command.cpp
  DEPS auvtune_reports CLI11::CLI11)
target_compile_definitions(auvtune_cli PRIVATE AUVTUNE_VERSION="${PROJECT_VERSION}")

add_executable(auvtune cli/main.cpp)
target_link_libraries(auvtune PRIVATE auvtune_cli)
add_dependencies(auvtune auvtune_pagmo)

# The data the programs read at run time, copied beside the binaries of the build tree
# (support/data_dir.hpp looks in <binary dir>/share/auvtune).
set(AUVTUNE_PAPER_FILES paper/table2.csv paper/table3.csv paper/table4.csv paper/bounds.csv)
foreach(f ${AUVTUNE_PAPER_FILES})
  configure_file(${f} ${PROJECT_BINARY_DIR}/share/auvtune/${f} COPYONLY)
endforeach()
configure_file(scenarios/paper.toml ${PROJECT_BINARY_DIR}/share/auvtune/scenarios/paper.toml COPYONLY)
# The committed reproduction's PSO-tuned FSMC (the paper prints no FSMC parameters): one of
# the four controllers `front` places beside the non-dominated set.
configure_file(results/reproduction/params/fsmc-pso.json ${PROJECT_BINARY_DIR}/share/auvtune/reproduction/fsmc-pso.json
               COPYONLY)
file(GLOB AUVTUNE_SUITE_FILES RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS suites/*.toml suites/*_reference.csv)
foreach(f ${AUVTUNE_SUITE_FILES})
  configure_file(${f} ${PROJECT_BINARY_DIR}/share/auvtune/${f} COPYONLY)
endforeach()

# ---------------------------------------------------------------------------------------
# python/: the `auvtune` Python module (pybind11, numpy), built when pybind11 and Python's
# headers are found (docs/python.md). The interpreter is the first of $Python3_EXECUTABLE,
# `python3` on PATH and /usr/bin/python3 that imports numpy (a pyenv python3 first on PATH
# often lacks it; Debian's python3-numpy is for /usr/bin/python3).
# ---------------------------------------------------------------------------------------
set(AUVTUNE_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "where `cmake --install` puts the Python module, relative to the prefix")
if(NOT CMAKE_DISABLE_FIND_PACKAGE_Python3 AND NOT DEFINED Python3_EXECUTABLE)
  find_program(AUVTUNE_PATH_PYTHON3 python3)
  foreach(candidate ${AUVTUNE_PATH_PYTHON3} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE has_numpy OUTPUT_QUIET ERROR_QUIET)
      if(has_numpy EQUAL 0)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "the Python interpreter (one that imports numpy)")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
option(AUVTUNE_BUILD_PYTHON "Build the auvtune Python module (needs pybind11 and Python's headers)" ${pybind11_FOUND})
if(AUVTUNE_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "AUVTUNE_BUILD_PYTHON is ON but pybind11 (or Python's headers) was not found")
  endif()
  # The installed module finds the installed data by this path from its own folder
  # (support/data_dir.hpp); both ends are relative to the prefix, so any --prefix works.
  file(RELATIVE_PATH AUVTUNE_MODULE_DATA_RELPATH "/prefix/${AUVTUNE_PYTHON_INSTALL_DIR}"
       "/prefix/${CMAKE_INSTALL_DATADIR}/auvtune")
  target_compile_definitions(auvtune_support PRIVATE AUVTUNE_MODULE_DATA_RELPATH="${AUVTUNE_MODULE_DATA_RELPATH}")
  # And the pagmo plugin (tuners/pagmo_plugin.hpp).
  file(RELATIVE_PATH AUVTUNE_MODULE_PLUGIN_RELPATH "/prefix/${AUVTUNE_PYTHON_INSTALL_DIR}"
       "/prefix/${CMAKE_INSTALL_LIBDIR}/auvtune")
  target_compile_definitions(auvtune_tuners PRIVATE AUVTUNE_MODULE_PLUGIN_RELPATH="${AUVTUNE_MODULE_PLUGIN_RELPATH}")
  add_subdirectory(python)
endif()

# ---------------------------------------------------------------------------------------
# Install: libraries, headers, the CLI, the data; an exported auvtune:: package.
# ---------------------------------------------------------------------------------------
set(AUVTUNE_LAYERS support paper controllers closed_loop tuners objectives problems experiments reports cli)
set(AUVTUNE_TARGETS)
foreach(layer ${AUVTUNE_LAYERS})
  list(APPEND AUVTUNE_TARGETS auvtune_${layer})
endforeach()
install(TARGETS ${AUVTUNE_TARGETS} EXPORT auvtuneTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS auvtune RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS auvtune_pagmo LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/auvtune)
foreach(dir support paper plant controllers closed_loop tuners objectives problems experiments reports cli)
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/auvtune/${dir}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(FILES ${AUVTUNE_PAPER_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/auvtune/paper)
install(FILES scenarios/paper.toml DESTINATION ${CMAKE_INSTALL_DATADIR}/auvtune/scenarios)
install(FILES results/reproduction/params/fsmc-pso.json DESTINATION ${CMAKE_INSTALL_DATADIR}/auvtune/reproduction)
install(FILES ${AUVTUNE_SUITE_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/auvtune/suites)
install(EXPORT auvtuneTargets NAMESPACE auvtune:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auvtune)
configure_package_config_file(cmake/auvtuneConfig.cmake.in ${PROJECT_BINARY_DIR}/auvtuneConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auvtune)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/auvtuneConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/auvtuneConfig.cmake ${PROJECT_BINARY_DIR}/auvtuneConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auvtune)

# ---------------------------------------------------------------------------------------
# Benchmarks and tests (optional; the library and the CLI need neither).
# ---------------------------------------------------------------------------------------
if(AUVTUNE_BUILD_TESTS OR AUVTUNE_BUILD_BENCHMARKS)
  find_library(FUZZYLITE_LIB NAMES fuzzylite REQUIRED)
  find_path(FUZZYLITE_INCLUDE fl/Headers.h REQUIRED)
endif()

if(AUVTUNE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  foreach(name rollout_benchmark controller_step_benchmark fuzzy_inference_benchmark)
    add_executable(${name} bench/${name}.cpp)
    target_link_libraries(${name} PRIVATE auvtune_objectives benchmark::benchmark ${FUZZYLITE_LIB})
    target_include_directories(${name} PRIVATE ${FUZZYLITE_INCLUDE})
  endforeach()
  # A fixed short rollout workload whose instruction count under valgrind's callgrind is a
  # deterministic regression check against a committed baseline (scripts/callgrind_check.sh).
  add_executable(callgrind_rollout bench/callgrind_rollout.cpp)
  target_link_libraries(callgrind_rollout PRIVATE auvtune_closed_loop)
endif()

if(AUVTUNE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS tests/*_test.cpp)
  foreach(src ${TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE auvtune_cli GTest::gtest GTest::gtest_main ${FUZZYLITE_LIB})
    target_include_directories(${name} PRIVATE ${FUZZYLITE_INCLUDE})
    target_compile_definitions(${name} PRIVATE AUVTUNE_BINARY="$<TARGET_FILE:auvtune>"
                               AUVTUNE_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(${name} auvtune auvtune_pagmo)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endforeach()
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  # The layers only depend downward: every #include checked against the declared order.
  add_test(NAME layering COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/layering_test.py
                                 ${PROJECT_SOURCE_DIR})
  add_test(NAME layering_self_test COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/layering_test.py
                                           --self-test ${PROJECT_SOURCE_DIR})
  # No fused multiply-add in the project's code (bit-identity of the scalar, 4-lane and
  # 16-lane paths); the self-test shows the check finds them (libm has FMA variants).
  add_test(NAME no_fused_multiply_add COMMAND bash ${PROJECT_SOURCE_DIR}/tests/no_fma_test.sh
                                              $<TARGET_FILE:auvtune> $<TARGET_FILE:batch_rollout_test>)
  if(EXISTS /lib/x86_64-linux-gnu/libm.so.6)
    add_test(NAME no_fused_multiply_add_self_test COMMAND bash ${PROJECT_SOURCE_DIR}/tests/no_fma_test.sh
                                                          /lib/x86_64-linux-gnu/libm.so.6)
    set_tests_properties(no_fused_multiply_add_self_test PROPERTIES
                         PASS_REGULAR_EXPRESSION "libm.so.6: [0-9]+ fused multiply-add instruction")
  endif()
  # The A/B benchmark comparison (scripts/bench_ab.sh) on synthetic samples.
  add_test(NAME bench_ab_compare COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/bench_ab_compare_test.py
                                         ${PROJECT_SOURCE_DIR})
  # scripts/bench_summary.py and scripts/core_check.py on synthetic inputs: ratios of medians, an
  # empty benchmark file, the per-CPU line; each CPU pinned in turn.
  add_test(NAME bench_summary COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/bench_summary_test.py
                                      ${PROJECT_SOURCE_DIR})
  # scripts/bench_ab_inprocess.sh: bad usage exit 2; one version twice gives the same bits; a
  # rollout that computes other bits is DIFFERENT, exit 1. Skipped outside a git checkout.
  add_test(NAME bench_ab_inprocess COMMAND bash ${PROJECT_SOURCE_DIR}/tests/bench_ab_inprocess_test.sh
                                           ${PROJECT_SOURCE_DIR})
  set_tests_properties(bench_ab_inprocess PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
  # scripts/fresh_copy.bash: a new byte-identical copy of build/auvtune per call that finds the
  # data folder and the pagmo plugin, removed on exit; bench/early_abandoning.sh from copies.
  add_test(NAME fresh_copy COMMAND bash ${PROJECT_SOURCE_DIR}/tests/fresh_copy_test.sh ${PROJECT_SOURCE_DIR}
                                   $<TARGET_FILE:auvtune>)
  # scripts/reference_from_runs.py: the paper suite's committed f_ref rows re-derived, bad runs refused.
  add_test(NAME reference_from_runs COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/reference_from_runs_test.py
                                           $<TARGET_FILE:auvtune> ${PROJECT_SOURCE_DIR})
  # scripts/suite_reference.sh: f_ref rows are the lower kept run, which re-simulates; resumable, bad input exit 2.
  add_test(NAME suite_reference COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/suite_reference_test.py
                                        $<TARGET_FILE:auvtune> ${PROJECT_SOURCE_DIR})
  # scripts/reference_plot.py: the plotted table is the reference files' rows; bad input exit 2.
  add_test(NAME reference_plot COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/reference_plot_test.py
                                       ${PROJECT_SOURCE_DIR})
  # scripts/transfer_table.py: each tournament's best run re-simulated gives its recorded cost; bad input exit 2.
  add_test(NAME transfer_table COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/transfer_table_test.py
                                       $<TARGET_FILE:auvtune> ${PROJECT_SOURCE_DIR})
  # Seeded random corruptions of the scenario file, --set and a params file: exit 0 or 2, never a crash.
  add_test(NAME mutation COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tests/mutation_test.py
                                 $<TARGET_FILE:auvtune> ${PROJECT_SOURCE_DIR} 240)
  # The library and the CLI configure without GoogleTest, Google Benchmark and fuzzylite.
  add_test(NAME configure_without_test_dependencies
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/configure_minimal.sh ${PROJECT_SOURCE_DIR})
  if(AUVTUNE_BUILD_BENCHMARKS)
    add_test(NAME callgrind_regression
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/callgrind_check.sh $<TARGET_FILE:callgrind_rollout>)
    set_tests_properties(callgrind_regression PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
  endif()
  # `cmake --install` into a prefix, then a consumer project built with find_package.
  set(AUVTUNE_INSTALL_PYTHON_ARGS)  # the installed Python module is checked too, if it is built
  if(AUVTUNE_BUILD_PYTHON)
    set(AUVTUNE_INSTALL_PYTHON_ARGS ${Python3_EXECUTABLE} ${AUVTUNE_PYTHON_INSTALL_DIR})
  endif()
  add_test(NAME install_consumer
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install_consumer/run.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR}/tests/install_consumer ${AUVTUNE_INSTALL_PYTHON_ARGS})
  set_tests_properties(install_consumer PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
  if(AUVTUNE_BUILD_PYTHON)
    include(python/tests.cmake)
  endif()
endif()
