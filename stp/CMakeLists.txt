# stp: one team's brain (paper, Fig. 2 and Table 1), one library per layer in the paper's order:
# vision, tracking, world, eval, nav, skills, tactics, plays, team. Each layer links only the
# layer below it (and so everything below that), and each exports an include root that holds
# only its own folder: a header of a higher layer is not on a lower layer's include path, so a
# reach-up is a compile error. sim_wire (the wall of DESIGN.md section 1) is the only part of
# sim/ on any of these paths. scripts/check-layers adds what include paths cannot say (a layer
# that reaches past the one below it, e.g. tactics into nav) and runs before any layer builds.
# docs/architecture.md lists what each layer may include.

# OMPL for ERRT (stp/nav/). Its config's OMPL_LIBRARIES also names Boost libraries whose
# development files are not installed, so only the OMPL library file itself is linked (its
# own runtime dependencies come with it). Its headers are SYSTEM: they are not -Wpedantic clean.
find_package(ompl REQUIRED)
find_library(OMPL_LIB ompl REQUIRED)

# The layer check: every include line of stp/ and sim/wire/ against the layer table.
set(stp_layer_stamp ${CMAKE_CURRENT_BINARY_DIR}/layer_check.stamp)
file(GLOB_RECURSE stp_layer_files CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${PROJECT_SOURCE_DIR}/sim/wire/*.h)
add_custom_command(OUTPUT ${stp_layer_stamp}
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers
          --root ${PROJECT_SOURCE_DIR}
  COMMAND ${CMAKE_COMMAND} -E touch ${stp_layer_stamp}
  DEPENDS ${stp_layer_files} ${PROJECT_SOURCE_DIR}/scripts/check-layers
  COMMENT "Checking stp's layers (scripts/check-layers)"
  VERBATIM)
add_custom_target(stp_layer_check DEPENDS ${stp_layer_stamp})

# stp_layer(<layer> <sources> [BELOW <target>]): library stp_<layer> from stp/<layer>/, its
# include root holding stp/<layer> alone, linking the layer below it.
function(stp_layer layer)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "BELOW" "")
  set(root ${STP_INCLUDE_ROOTS}/stp_${layer})
  file(MAKE_DIRECTORY ${root}/stp)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${layer} ${root}/stp/${layer} SYMBOLIC)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  add_library(stp_${layer} STATIC ${sources})
  target_include_directories(stp_${layer} PUBLIC ${root})
  if(arg_BELOW)
    target_link_libraries(stp_${layer} PUBLIC ${arg_BELOW})
  else()
    target_link_libraries(stp_${layer} PUBLIC sim_wire Eigen3::Eigen)
  endif()
  add_dependencies(stp_${layer} stp_layer_check)
endfunction()

stp_layer(vision)
stp_layer(tracking BELOW stp_vision)
stp_layer(world BELOW stp_tracking)
stp_layer(eval BELOW stp_world)
stp_layer(nav BELOW stp_eval)
target_include_directories(stp_nav SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(stp_nav PUBLIC ${OMPL_LIB})
stp_layer(skills BELOW stp_nav)
stp_layer(tactics BELOW stp_skills)
stp_layer(plays BELOW stp_tactics)

# The team (Table 1) sits on top: stp/team.h is the whole brain's surface.
set(team_root ${STP_INCLUDE_ROOTS}/stp_team)
file(MAKE_DIRECTORY ${team_root}/stp)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/team.h ${team_root}/stp/team.h SYMBOLIC)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/team_probe.h ${team_root}/stp/team_probe.h SYMBOLIC)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/warm_start.h ${team_root}/stp/warm_start.h SYMBOLIC)
add_library(stp_team STATIC team.cpp team_probe.cpp)
target_include_directories(stp_team PUBLIC ${team_root})
target_link_libraries(stp_team PUBLIC stp_plays)
add_dependencies(stp_team stp_layer_check)

# `stp`: the whole brain, as the arena and the tests link it.
add_library(stp INTERFACE)
target_link_libraries(stp INTERFACE stp_team)
