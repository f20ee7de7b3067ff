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
    STP_ARENA_BINARY="$<TARGET_FILE:arena_cli>")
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
  endforeach()
endif()

# The house's behaviour guard: every shipped scenario and the default tournament give the log
# digests committed in tests/golden/house_digests.txt (scripts/house-digests; --update rewrites it
# when a change alters behaviour on purpose).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME HouseDigests.ShippedScenariosAndDefaultTournament
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/house-digests
          --arena $<TARGET_FILE:arena_cli> --jobs 2)
set_tests_properties(HouseDigests.ShippedScenariosAndDefaultTournament PROPERTIES TIMEOUT 600)

# The scripts' own tests (Python standard library only), each given the built arena.
file(GLOB script_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*_test.py)
foreach(test ${script_tests})
  get_filename_component(name ${test} NAME_WE)
  add_test(NAME Scripts.${name} COMMAND ${Python3_EXECUTABLE} ${test} $<TARGET_FILE:arena_cli>)
endforeach()

# The arena's rooms (arena/CMakeLists.txt): no file includes a room above its own. The build runs
# the same check before compiling them; the test says so in the suite's results too.
add_test(NAME ArenaRooms.NoFileIncludesARoomAboveIts
  COMMAND ${CMAKE_COMMAND} -DARENA_DIR=${PROJECT_SOURCE_DIR}/arena
          -P ${PROJECT_SOURCE_DIR}/arena/check_rooms.cmake)
