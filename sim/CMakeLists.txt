# sim_wire: the plain messages that cross the wall between world and team (header only). Its
# include root holds sim/wire alone (a link into the source tree), so a target that links only
# sim_wire, as every stp layer does, cannot reach sim/truth.h or any other part of the world.
add_library(sim_wire INTERFACE)
file(MAKE_DIRECTORY ${STP_INCLUDE_ROOTS}/sim_wire/sim)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/wire ${STP_INCLUDE_ROOTS}/sim_wire/sim/wire SYMBOLIC)
target_include_directories(sim_wire INTERFACE ${STP_INCLUDE_ROOTS}/sim_wire)
target_compile_features(sim_wire INTERFACE cxx_std_20)

# sim: the world (Box2D physics, robots, ball, radio, referee, cameras). Knows ground truth.
add_library(sim STATIC
  physics.cpp
  ball.cpp
  robot.cpp
  radio.cpp
  gilbert_elliott.cpp
  camera_faults.cpp
  referee.cpp
  world.cpp
  camera.cpp
  detection_camera.cpp
  camera_link.cpp
)
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim PUBLIC sim_wire box2d::box2d)
