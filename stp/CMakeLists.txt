# stp: one team's brain (paper, Fig. 2 and Table 1). Links sim_wire only: the wall of
# DESIGN.md section 1 is enforced here. Sources are found by folder (one concept per file,
# DESIGN.md section 2), so a new tactic or filter needs no edit here.
file(GLOB_RECURSE stp_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stp STATIC ${stp_sources})
# OMPL for ERRT (stp/nav/). Its config's OMPL_LIBRARIES also names Boost libraries whose
# development files are not installed, so only the OMPL library file itself is linked (its
# own runtime dependencies come with it). Its headers are SYSTEM: they are not -Wpedantic clean.
find_package(ompl REQUIRED)
find_library(OMPL_LIB ompl REQUIRED)
target_include_directories(stp SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(stp PUBLIC sim_wire Eigen3::Eigen ${OMPL_LIB})
