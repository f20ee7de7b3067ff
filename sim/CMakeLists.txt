# sim_wire: the plain messages that cross the wall between world and team (header only).
add_library(sim_wire INTERFACE)
target_include_directories(sim_wire INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(sim_wire INTERFACE cxx_std_20)

# sim: the world (Box2D physics, robots, ball, radio, referee, cameras). Knows ground truth.
add_library(sim STATIC
  physics.cpp
  ball.cpp
  robot.cpp
  radio.cpp
  referee.cpp
  world.cpp
  camera.cpp
  detection_camera.cpp
)
target_link_libraries(sim PUBLIC sim_wire box2d::box2d)
