# Fuzz targets (libFuzzer; scripts/fuzz builds them with clang and runs them): one per reader of
# outside input. Built only with -DSTP_ARENA_FUZZ=ON and a compiler that has -fsanitize=fuzzer.
set(fuzz_targets play_parser tactic_line playbook scenario match_config team_config
    tournament_spec journal log)
foreach(name ${fuzz_targets})
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE arena)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()
