// One run of a scenario, tick by tick; see scenario_run.h for the order of events.
#include "arena/run/scenario_run.h"

#include <algorithm>
#include <fstream>
#include <system_error>

namespace arena {

namespace {

using sim::wire::TeamColour;

void place_everything(const Scenario& s, sim::World& world, const EventSchedule& schedule) {
  for (const RobotStart& r : s.robots) world.place_robot(r.team, r.id, r.pos_m, r.theta_rad);
  world.place_ball(s.ball.pos_m, s.ball.vel_mps);
  if (s.start == ScenarioStart::kMatch) {
    world.start_match();
  } else if (!schedule.referee_at_start()) {
    world.start_running();
  }
}

TeamSetups setups_of(const ScenarioTeams& teams) {
  TeamSetups setups;
  setups[sim::wire::index(TeamColour::kYellow)] = teams.yellow;
  setups[sim::wire::index(TeamColour::kBlue)] = teams.blue;
  return setups;
}

}  // namespace

// ---- scripted events -----------------------------------------------------------------------

EventSchedule::EventSchedule(const std::vector<ScenarioEvent>& events, sim::wire::TickRate rate) {
  for (const ScenarioEvent& e : events) entries_.push_back({rate.ticks(e.t_s), &e});
  std::stable_sort(entries_.begin(), entries_.end(),
                   [](const Entry& a, const Entry& b) { return a.tick < b.tick; });
}

std::vector<const ScenarioEvent*> EventSchedule::take_due(sim::wire::Time now) {
  std::vector<const ScenarioEvent*> due;
  while (next_ < entries_.size() && entries_[next_].tick <= now.tick)
    due.push_back(entries_[next_++].event);
  return due;
}

bool EventSchedule::referee_at_start() const {
  return std::any_of(entries_.begin(), entries_.end(), [](const Entry& e) {
    return e.tick == 0 && std::holds_alternative<RefereeInjection>(e.event->action);
  });
}

void ScriptedRadio::command(const RobotCommand& c, sim::wire::Time now) {
  current_[{sim::wire::index(c.team), c.packet.robot_id}] = {c.packet, now};
}

bool ScriptedRadio::drives(TeamColour team, int robot_id) const {
  return current_.find({sim::wire::index(team), robot_id}) != current_.end();
}

std::array<std::vector<sim::wire::RadioPacket>, 2> ScriptedRadio::send_due(sim::World& world) {
  std::array<std::vector<sim::wire::RadioPacket>, 2> sent;
  for (TeamColour team : sim::wire::kBothTeams) {
    std::vector<sim::wire::RadioPacket>& packets = sent[sim::wire::index(team)];
    for (auto& [key, scripted] : current_) {
      if (key.first != sim::wire::index(team) || scripted.next_send > world.now()) continue;
      packets.push_back(scripted.packet);
      scripted.next_send = scripted.next_send + period_;
    }
    if (!packets.empty()) world.send_radio(team, packets);
  }
  return sent;
}

// ---- the run -------------------------------------------------------------------------------

ScenarioRun::ScenarioRun(const Scenario& s, std::uint64_t seed, LogSink& sink,
                         const RunStart* start)
    : total_(),
      scenario_(s),
      seed_(seed),
      world_(s.config, seed),
      period_(world_.camera_period_ticks()),
      end_tick_(last_frame_tick(s.config, s.duration_s) + (start ? start->world.now.tick : 0)),
      schedule_(s.events, world_.rate()),
      radio_(period_),
      log_(sink),
      quality_(GameQualityConfig{}, s.config),
      events_(s.config, gap_widths(s.expect)) {
  if (start) {
    world_.restore(start->world);
  } else {
    place_everything(s, world_, schedule_);
  }
  for (TeamColour colour : sim::wire::kBothTeams) {
    if (!s.teams.of(colour).has_team()) continue;
    Stopwatch watch;
    world_.attach_camera(colour, camera_output(s.perception.mode), s.perception.detection_noise);
    profile_.setup_s += watch.lap_s();
    teams_.push_back(std::make_unique<PerceivingTeam>(
        colour, team_config_for(s.teams.of(colour), s.config, colour), s.config, s.perception.mode,
        seed));
    teams_.back()->set_up(*world_.camera(colour), world_.now());
    if (start && start->teams[sim::wire::index(colour)])
      teams_.back()->warm_start(*start->teams[sim::wire::index(colour)]);
  }
  // A scenario that starts running starts as after a force start: the teams are told so, or an
  // acting team would wait for a RefBox character that never comes (its game state starts
  // halted, game_state.h). With no team nothing is delivered and the log is as before.
  if (!start && s.start == ScenarioStart::kRunning && !schedule_.referee_at_start() &&
      !teams_.empty()) {
    for (auto& t : teams_) t->on_referee(sim::wire::RefereeCommand::kForceStart);
    log_.add_delivered(sim::wire::RefereeCommand::kForceStart);
  }
  TeamCalibrations calibrations;
  for (auto& t : teams_) calibrations[sim::wire::index(t->colour())] = t->calibration();
  log_.write_header(seed, s.name, s.config, s.perception, setups_of(s.teams), calibrations);
}

PerceivingTeam* ScenarioRun::team(TeamColour colour) {
  for (auto& t : teams_) {
    if (t->colour() == colour) return t.get();
  }
  return nullptr;
}

void ScenarioRun::apply(const ScenarioEvent& event) {
  if (const auto* c = std::get_if<RobotCommand>(&event.action)) {
    radio_.command(*c, world_.now());
  } else if (const auto* r = std::get_if<RefereeInjection>(&event.action)) {
    world_.inject_referee(r->command);
  } else if (const auto* b = std::get_if<BallPlacement>(&event.action)) {
    world_.place_ball(b->ball.pos_m, b->ball.vel_mps);
  }
}

void ScenarioRun::handle_tick() {
  const sim::wire::Time now = world_.now();
  const bool camera_tick = now.tick % period_ == 0;
  for (const ScenarioEvent* e : schedule_.take_due(now)) apply(*e);  // 1
  sim::WorldTruth truth;
  if (camera_tick) {
    truth = world_.truth();
    for (auto& t : teams_) t->capture(*world_.camera(t->colour()), truth, now.tick / period_);  // 2
  }
  for (auto& t : teams_) {  // 3
    std::vector<sim::wire::RadioPacket> packets = t->deliver_due(*world_.camera(t->colour()), now);
    std::erase_if(packets, [&](const sim::wire::RadioPacket& p) {
      return radio_.drives(t->colour(), p.robot_id);
    });
    if (!packets.empty()) world_.send_radio(t->colour(), packets);
  }
  const auto scripted = radio_.send_due(world_);  // 4
  for (auto& t : teams_) {
    const std::vector<sim::wire::RadioPacket>& packets = scripted[sim::wire::index(t->colour())];
    if (!packets.empty()) t->on_commands_sent(packets, now);
  }
  if (!camera_tick) return;
  std::vector<TeamBelief> beliefs;  // 5
  for (auto& t : teams_) beliefs.push_back(t->observe(truth, now));
  Stopwatch watch;
  log_.write_frame(world_, truth, beliefs);
  profile_.log_s += watch.lap_s();
}

void ScenarioRun::step() {
  Stopwatch watch;
  const sim::TickEvents events = world_.step();
  profile_.physics_s += watch.lap_s();
  log_.add_tick(events);
  observe_quality();
  for (auto& t : teams_) {
    for (sim::wire::RefereeCommand c : events.referee) {
      t->on_referee(c);
      // Tables 9 and 10 at half time: the team's usage when it hears the break begin.
      if (c == sim::wire::RefereeCommand::kHalfTime) t->snapshot_half_time();
    }
  }
  for (sim::wire::RefereeCommand c : events.referee) {
    if (c == sim::wire::RefereeCommand::kHalt &&
        world_.referee().phase() == sim::GamePhase::kEnded && !end_heard_)
      end_heard_ = world_.now();
  }
}

// The tick's truth, the referee's phase and new decisions, and (when a team has reported a new
// frame) its tactics.
void ScenarioRun::observe_quality() {
  const sim::Referee& referee = world_.referee();
  world_.fill_truth(tick_truth_);
  for (auto& t : teams_) {
    const stp::TeamReport& report = t->team().report();
    std::int64_t& seen = report_frames_[sim::wire::index(t->colour())];
    if (report.frames == seen) continue;
    seen = report.frames;
    quality_.set_tactics(t->colour(), robot_tactics(report));
    if (!scenario_.expect.empty())
      events_.observe_team(t->colour(), t->team(), tick_truth_.now.tick);
  }
  QualityContext context;
  context.phase = referee.phase();
  context.last_command = referee.last_command();
  context.events = std::span(referee.events()).subspan(quality_events_);
  quality_events_ = referee.events().size();
  for (TeamColour team : sim::wire::kBothTeams) {
    context.defended_goal_sign[sim::wire::index(team)] = referee.defended_goal_sign(team);
    context.placed[sim::wire::index(team)] = referee.team_placed(tick_truth_, team);
  }
  quality_.observe(tick_truth_, context);
  if (scenario_.expect.empty()) return;
  events_.observe_quality(quality_);
  if (tick_truth_.now.tick % period_ == 0)
    events_.observe_truth(tick_truth_, context.defended_goal_sign);
}

bool ScenarioRun::at_end() const {
  const sim::wire::Time now = world_.now();
  if (now.tick >= end_tick_) return true;
  // A match ends once every team has heard the end ('H') and acted on a frame after it, so that
  // the teams' last plays are closed in the log (play_engine.h: the end is a break).
  return scenario_.start == ScenarioStart::kMatch && now.tick % period_ == 0 && end_heard_ &&
         now.tick >=
             end_heard_->tick + period_ + world_.rate().ticks(scenario_.config.camera.latency_s);
}

MatchSummary ScenarioRun::finish() {
  MatchSummary summary;
  summary.scenario = scenario_.name;
  summary.description = scenario_.description;
  summary.seed = seed_;
  summary.duration_s = world_.rate().seconds(world_.now().tick);
  summary.rate = world_.rate();
  summary.ticks = world_.now().tick;
  summary.frames = log_.frames();
  summary.score = world_.referee().score();
  summary.referee_events = world_.referee().events();
  for (TeamColour team : sim::wire::kBothTeams) {
    summary.radio[sim::wire::index(team)] = world_.radio(team).stats();
  }
  summary.log_digest = log_.digest();
  summary.quality = quality_.result();
  for (const ExpectCriterion& c : scenario_.expect)
    summary.expect.push_back(evaluate(c, events_.events(), world_.rate()));
  summary.teams = setups_of(scenario_.teams);
  RunProfile profile = profile_;
  for (const auto& t : teams_) {
    summary.perception.push_back(t->report());
    std::vector<stp::RobotSkillStats> skills = t->skill_stats();
    if (!skills.empty()) summary.skills.push_back({t->colour(), std::move(skills)});
    if (std::optional<TeamPlaySummary> plays = t->play_summary()) {
      summary.plays.push_back(std::move(*plays));
    }
    const PerceptionTiming& timing = t->timing();
    profile.setup_s += timing.setup_s;
    profile.render_s += timing.render_s;
    profile.vision_s += timing.vision_s;
    profile.tracking_s += timing.tracking_s;
  }
  profile.total_s = total_.lap_s();
  summary.profile = profile;
  summary.wall_time_s = profile.total_s;
  return summary;
}

// ---- whole runs ----------------------------------------------------------------------------

MatchSummary run_scenario(const Scenario& s, std::uint64_t seed, LogSink& sink) {
  ScenarioRun run(s, seed, sink);
  while (true) {
    run.handle_tick();
    if (run.at_end()) break;
    run.step();
  }
  return run.finish();
}

Result<MatchSummary> run_scenario_to_dir(const Scenario& s, std::uint64_t seed,
                                         const std::filesystem::path& out_dir,
                                         LogCompression compression) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec)
    return InputError(out_dir.string() + ": cannot create the output folder: " + ec.message());
  const std::filesystem::path log_path = log_file_path(out_dir / "log.jsonl", compression);
  FileLogSink sink(log_path, compression);
  if (!sink.ok()) return InputError(log_path.string() + ": cannot open for writing");

  MatchSummary summary = run_scenario(s, seed, sink);
  if (!sink.close()) return InputError(log_path.string() + ": write failed");
  summary.log_file = log_path.filename().string();

  const std::filesystem::path summary_path = out_dir / "summary.json";
  std::ofstream out(summary_path, std::ios::binary | std::ios::trunc);
  out << to_json(summary).dump(2) << "\n";
  out.close();
  if (!out) return InputError(summary_path.string() + ": write failed");
  return summary;
}

}  // namespace arena
