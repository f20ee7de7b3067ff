# One GoogleTest executable per part; test files are found by name so that adding a suite
# (tests/<part>/<concept>_test.cpp) needs no edit here.
include(GoogleTest)

function(stp_arena_test_suite part)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${part}_tests ${sources})
  target_link_libraries(${part}_tests PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${part}_tests PRIVATE
    STP_ARENA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STP_ARENA_BINARY="$<TARGET_FILE:arena_cli>"
    STP_ARENA_PROTOC="$<TARGET_FILE:protobuf::protoc>")
  gtest_discover_tests(${part}_tests DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

stp_arena_test_suite(sim sim)
stp_arena_test_suite(stp stp sim)  # sim renders frames and ground truth for the tests
stp_arena_test_suite(arena arena ZLIB::ZLIB)  # zlib inflates the PNGs arena writes

if(STP_ARENA_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cpp)
  foreach(src ${bench_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE sim stp arena benchmark::benchmark)
    target_compile_definitions(${name} PRIVATE STP_ARENA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

# The house's behaviour guard: every shipped scenario and the default tournament give the log
# digests committed in tests/golden/house_digests.txt (scripts/house-digests; --update rewrites it
# when a change alters behaviour on purpose).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME HouseDigests.ShippedScenariosAndDefaultTournament
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/house-digests
          --arena $<TARGET_FILE:arena_cli> --jobs 2)
# A sanitized build (scripts/test --sanitize) runs the same matches about five times slower.
if(STP_ARENA_SANITIZE)
  set(house_digests_timeout 3600)
else()
  set(house_digests_timeout 600)
endif()
set_tests_properties(HouseDigests.ShippedScenariosAndDefaultTournament PROPERTIES
  TIMEOUT ${house_digests_timeout})

# Two whole short matches between acting playbook teams (pixels, detections), pinned with their
# score, plays and line digests in tests/golden/matches/ (scripts/update-golden re-pins them and
# says what changed); each is played in two processes at once, address-space randomisation on,
# which must give one digest.
add_test(NAME GoldenMatches.PixelsAndDetectionsAsPinnedAcrossProcesses
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/update-golden --check
          --arena $<TARGET_FILE:arena_cli>)
set_tests_properties(GoldenMatches.PixelsAndDetectionsAsPinnedAcrossProcesses PROPERTIES
  TIMEOUT 300)

# scripts/tables-9-10's own tests (Python standard library only), given the built arena.
add_test(NAME Scripts.tables_9_10_test
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tables_9_10_test.py
          $<TARGET_FILE:arena_cli>)

# The replay page (`arena view`) in a real browser: Debian's headless Chromium driven by
# python3-selenium, which is a package of Debian's own Python (scripts/setup installs them).
find_program(STP_ARENA_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME ReplayPage.InChromium
  COMMAND ${STP_ARENA_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/arena/replay_page_test.py
          --arena $<TARGET_FILE:arena_cli>)
set_tests_properties(ReplayPage.InChromium PROPERTIES TIMEOUT 180)

# scripts/parallel_tournament.sh for real: 3 shards with GNU parallel (scripts/setup installs it),
# merged, equal to a single-process run but for "wall".
add_test(NAME Scripts.parallel_tournament_test
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/parallel_tournament_test.py
          $<TARGET_FILE:arena_cli>)

# scripts/slurm_tournament.sh for real: a one-node Slurm cluster (Debian's slurm-wlm and munge,
# which scripts/setup installs) started by the test in a temporary folder, a 3-task job array,
# merged, equal to a single-process run but for "wall". Exit code 77 (skipped, with the reason
# printed) when the daemons cannot run here: without root, or in a container that forbids them.
add_test(NAME Scripts.slurm_tournament_test
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/slurm_tournament_test.py
          $<TARGET_FILE:arena_cli>)
set_tests_properties(Scripts.slurm_tournament_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# The arena's rooms (arena/CMakeLists.txt): no file includes a room above its own. The build runs
# the same check before compiling them; the test says so in the suite's results too.
add_test(NAME ArenaRooms.NoFileIncludesARoomAboveIts
  COMMAND ${CMAKE_COMMAND} -DARENA_DIR=${PROJECT_SOURCE_DIR}/arena
          -P ${PROJECT_SOURCE_DIR}/arena/check_rooms.cmake)

# stp's layers (stp/CMakeLists.txt, scripts/check-layers): the tree keeps the layer table, the
# check catches what it must, and the include roots make a reach-up and a breach of the wall
# compile errors (two probes that must fail to build, and a control that must build).
add_test(NAME StpLayers.TreeKeepsTheLayerTable
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers
          --root ${PROJECT_SOURCE_DIR})
add_test(NAME StpLayers.CheckFindsEveryBreak
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_layers_test.py)
function(stp_layer_probe name source layer)
  add_library(${name} OBJECT EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/stp/layers/${source})
  target_link_libraries(${name} PRIVATE ${layer})
endfunction()
stp_layer_probe(stp_probe_reach_up reach_up_probe.cpp stp_nav)
stp_layer_probe(stp_probe_truth truth_probe.cpp stp)
stp_layer_probe(stp_probe_wire wire_probe.cpp stp)
add_test(NAME StpLayers.NavCannotIncludeSkills
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target stp_probe_reach_up)
set_tests_properties(StpLayers.NavCannotIncludeSkills PROPERTIES
  PASS_REGULAR_EXPRESSION "stp/skills/skill\\.h(: No such file or directory|' file not found)")
add_test(NAME StpLayers.BrainCannotIncludeGroundTruth
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target stp_probe_truth)
set_tests_properties(StpLayers.BrainCannotIncludeGroundTruth PROPERTIES
  PASS_REGULAR_EXPRESSION "sim/truth\\.h(: No such file or directory|' file not found)")
add_test(NAME StpLayers.BrainSeesTheWireAndItsLayers
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target stp_probe_wire)
set_tests_properties(StpLayers.NavCannotIncludeSkills StpLayers.BrainCannotIncludeGroundTruth
  StpLayers.BrainSeesTheWireAndItsLayers PROPERTIES RESOURCE_LOCK stp_build_tree)
