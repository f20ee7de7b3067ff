# stp: one team's brain (paper, Fig. 2 and Table 1). Links sim_wire only: the wall of
# DESIGN.md section 1 is enforced here.
add_library(stp STATIC
  team_frame.cpp
)
target_link_libraries(stp PUBLIC sim_wire Eigen3::Eigen)
