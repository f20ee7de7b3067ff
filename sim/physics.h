// The Box2D world of the arena: the field's walls and goal boxes as static bodies, and the
// unit conversion between the arena's metres and Box2D's internal lengths.
//
// Box2D 2.4 is tuned for objects of 0.1-10 units and keeps a fixed collision skin (linear slop
// 5 mm, polygon radius 10 mm at 1 unit = 1 m). A 21.5 mm ball would then carry half its radius
// as skin, so the arena simulates at 1 unit = 1 dm: the skin becomes 1 mm, and Box2D's largest
// move per step (2 units) is still 0.2 m, i.e. 48 m/s at 240 Hz. Sleeping is off, so a resting
// ball reacts to the first touch. Gravity is zero: the simulation is top-down.
#pragma once

#include <box2d/box2d.h>

#include <memory>

#include "sim/wire/field_geometry.h"
#include "sim/wire/time.h"
#include "sim/wire/vec2.h"

namespace sim {

struct PhysicsConfig {
  int physics_hz = 240;         // ticks per second (DESIGN.md section 4)
  int velocity_iterations = 8;  // Box2D's recommended values
  int position_iterations = 3;
  double wall_friction = 0.2;  // Coulomb friction of wall contacts (walls are painted wood)
  bool operator==(const PhysicsConfig&) const = default;
};

// Box2D lengths per metre; see the file comment.
inline constexpr double kUnitsPerMetre = 10.0;

inline b2Vec2 to_b2(wire::Vec2 v) {
  return {static_cast<float>(v.x * kUnitsPerMetre), static_cast<float>(v.y * kUnitsPerMetre)};
}
inline wire::Vec2 from_b2(b2Vec2 v) {
  return {static_cast<double>(v.x) / kUnitsPerMetre, static_cast<double>(v.y) / kUnitsPerMetre};
}
inline float to_b2_length(double metres) {
  return static_cast<float>(metres * kUnitsPerMetre);
}

// What a fixture belongs to, stored in its user data so contacts can be classified.
enum class BodyKind : std::uintptr_t { kWall = 1, kBall = 2, kRobot = 3 };

class Physics {
 public:
  Physics(const PhysicsConfig& config, const wire::FieldGeometry& field);
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  b2World& world() { return *world_; }
  const b2World& world() const { return *world_; }
  void step();
  double dt_s() const { return 1.0 / config_.physics_hz; }
  wire::TickRate rate() const { return {config_.physics_hz}; }

 private:
  void add_wall_box(wire::Vec2 centre_m, wire::Vec2 half_extent_m);
  void build_walls(const wire::FieldGeometry& field);

  PhysicsConfig config_;
  std::unique_ptr<b2World> world_;
  b2Body* walls_ = nullptr;
};

}  // namespace sim
