// The Box2D world and the field's static geometry; see physics.h.
#include "sim/physics.h"

#include <mutex>

namespace sim {
namespace {

// Box2D 2.4 fills its process-wide table of contact kinds the first time any world creates a
// contact, guarded by a plain flag (b2Contact::s_initialized): two matches on two threads doing
// it at once would race. Two overlapping bodies stepped once here, under std::call_once before any
// match's world exists, fill it. The table holds only function pointers, so no result changes.
void fill_box2d_contact_table() {
  static std::once_flag once;
  std::call_once(once, [] {
    b2World world(b2Vec2(0.0f, 0.0f));
    b2CircleShape circle;
    circle.m_radius = 1.0f;
    for (int i = 0; i < 2; ++i) {
      b2BodyDef def;
      def.type = b2_dynamicBody;
      world.CreateBody(&def)->CreateFixture(&circle, 1.0f);
    }
    world.Step(0.01f, 1, 1);
  });
}

}  // namespace

Physics::Physics(const PhysicsConfig& config, const wire::FieldGeometry& field)
    : config_(config), world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
  fill_box2d_contact_table();
  world_->SetAllowSleeping(false);
  world_->SetContinuousPhysics(true);
  build_walls(field);
}

void Physics::step() {
  world_->Step(static_cast<float>(dt_s()), config_.velocity_iterations,
               config_.position_iterations);
}

void Physics::add_wall_box(wire::Vec2 centre_m, wire::Vec2 half_extent_m) {
  b2PolygonShape box;
  box.SetAsBox(to_b2_length(half_extent_m.x), to_b2_length(half_extent_m.y), to_b2(centre_m), 0.0f);
  b2FixtureDef def;
  def.shape = &box;
  def.friction = static_cast<float>(config_.wall_friction);
  def.restitution = 0.0f;  // the ball's own restitution sets the ball-wall bounce (max rule)
  def.restitutionThreshold = to_b2_length(1.0);
  def.userData.pointer = static_cast<std::uintptr_t>(BodyKind::kWall);
  walls_->CreateFixture(&def);
}

// Side walls run between the corners; end walls leave the goal mouth open, and each goal is a
// box of a back wall and two side walls behind the goal line.
void Physics::build_walls(const wire::FieldGeometry& f) {
  b2BodyDef def;
  def.type = b2_staticBody;
  walls_ = world_->CreateBody(&def);

  const double hl = f.half_length(), hw = f.half_width(), t = f.wall_thickness_m;
  const double gw = f.goal_width_m / 2, gd = f.goal_depth_m, gt = f.goal_wall_thickness_m;
  for (int sign : {-1, 1}) {
    add_wall_box({0.0, sign * (hw + t / 2)}, {hl + t, t / 2});  // side wall, corner to corner
    const double end_half = (hw - gw) / 2;  // each end wall segment beside the goal mouth
    for (int side : {-1, 1}) {
      add_wall_box({sign * (hl + t / 2), side * (gw + end_half)}, {t / 2, end_half});
      add_wall_box({sign * (hl + gd / 2), side * (gw + gt / 2)}, {gd / 2, gt / 2});  // goal side
    }
    add_wall_box({sign * (hl + gd + gt / 2), 0.0}, {gt / 2, gw + gt});  // goal back wall
  }
}

}  // namespace sim
