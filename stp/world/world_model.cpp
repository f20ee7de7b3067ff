// The world model: tracking's world-frame estimate to the team-frame belief; see world_model.h.
#include "stp/world/world_model.h"

namespace stp::world {

WorldModel::WorldModel(sim::wire::TeamColour us, const sim::wire::FieldGeometry& field,
                       const WorldModelConfig& config)
    : field_(field), config_(config), game_(us, config.game, field.penalty_mark(+1).x) {
  belief_.field = field_;
  belief_.robot_radius_m = config_.robot_radius_m;
  belief_.ball_radius_m = config_.ball_radius_m;
  belief_.goalie_id = config_.goalie_id;
  belief_.rate = config_.rate;
}

void WorldModel::on_referee(sim::wire::RefereeCommand command, sim::wire::Time now) {
  game_.on_referee(command, now);
  belief_.game = game_.state();
}

BallProximity ball_proximity(const Belief& belief) {
  BallProximity p;
  if (!belief.ball.valid) return p;
  const Vec2 ball = belief.ball.pos_m;
  // Strictly closer wins, so a tie keeps the lower id (robots are listed by id).
  for (const OwnRobot& r : belief.own) {
    const double d = (r.pos_m - ball).norm();
    if (d < p.closest_own_m) {
      p.closest_own_m = d;
      p.closest_own_id = r.id;
    }
  }
  for (const Opponent& o : belief.opponents) {
    const double d = (o.pos_m - ball).norm();
    if (d < p.closest_opponent_m) {
      p.closest_opponent_m = d;
      p.closest_opponent_track = o.track_id;
    }
  }
  return p;
}

const Belief& WorldModel::update(const tracking::TrackedWorld& tracked, const TeamFrame& frame,
                                 double dt_s) {
  Belief& b = belief_;
  b.time = tracked.time;
  b.dt_s = dt_s;
  b.field = field_;
  b.robot_radius_m = config_.robot_radius_m;
  b.ball_radius_m = config_.ball_radius_m;
  b.goalie_id = config_.goalie_id;
  b.rate = config_.rate;

  // Vectors turn with the frame (to_team is the half turn or nothing); covariances do not.
  const tracking::BallBelief& tb = tracked.ball;
  b.ball = BallView{tb.valid,      frame.to_team(tb.pos_m), frame.to_team(tb.vel_mps),
                    tb.pos_cov_m2, tb.vel_cov_m2ps2,        tb.seen,
                    tb.age_s,      tb.on_dribbler_of};

  b.own.clear();
  b.own.reserve(tracked.own.size());
  for (const tracking::OwnRobotBelief& r : tracked.own) {
    b.own.push_back(OwnRobot{r.id, frame.to_team(r.pos_m), frame.angle_to_team(r.theta_rad),
                             frame.to_team(r.vel_mps), r.omega_radps, r.pos_std_m, r.seen,
                             r.age_s});
  }
  b.opponents.clear();
  b.opponents.reserve(tracked.opponents.size());
  for (const tracking::OpponentBelief& o : tracked.opponents) {
    b.opponents.push_back(Opponent{o.track_id, frame.to_team(o.pos_m), frame.to_team(o.vel_mps),
                                   o.pos_std_m, o.seen, o.age_s});
  }

  game_.on_ball(b.ball.valid ? std::optional<Vec2>(b.ball.pos_m) : std::nullopt, b.time);
  b.game = game_.state();
  b.proximity = ball_proximity(b);
  return b;
}

}  // namespace stp::world
