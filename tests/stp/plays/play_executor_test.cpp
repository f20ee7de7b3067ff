// Tests for play execution (stp/plays/play_executor.cpp, paper section 5.3): role assignment in
// priority order by each role's tactic cost, the goalie left out; role switching only past the
// bias (Fig. 7); sequencing of every role together on the active tactic's success (Table 8:
// pass, receive_pass, shoot); the ends of a play (sequence finished, active tactic failed, DONE
// in file order, TIMEOUT); opportunism taking over a robot's role and giving it back; and the
// opponent roles (OROLE) that `mark` follows.
//
// Beliefs are drawn by hand on the default field (their goal at x = 1.4, ours at -1.4) and
// stepped as 30 Hz camera frames (8 ticks of 240 Hz). Costs are the tactics' estimates: the
// straight-line time to a point with the motion limits of 2 m/s and 3 m/s^2, which from rest
// over d <= 4/3 m is 2 sqrt(d / 3) s. Active tactics' approach points are 0.15 m behind the ball
// on the line from their aim; `steal` with no coordinate aims at their goal's centre (1.4, 0).
#include "stp/plays/play_executor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "stp/plays/language/play_parser.h"
#include "stp/world/world_model.h"

namespace stp::plays {
namespace {

using sim::wire::Vec2;

constexpr double kOnFront = 0.0965;  // robot centre to ball centre with the ball on the kicker

Play parse(const char* text) {
  const PlayParse p = parse_play(text, "test.play");
  EXPECT_TRUE(p.play.has_value()) << (p.errors.empty() ? "" : p.errors[0].what());
  return p.play.value_or(Play{});
}

// From rest over d <= 4/3 m the speed limit is never reached: d = 2 (a/2) (t/2)^2.
double rest_time(double d) {
  return 2.0 * std::sqrt(d / 3.0);
}

Vec2 unit(double theta) {
  return {std::cos(theta), std::sin(theta)};
}

// One team's frames: the belief, the predicates and the decision stream a play runs on.
struct Frames {
  world::Belief belief;
  world::Predicates predicates;
  DecisionStreams rng{sim::wire::RandomStream{11, "test/play-executor"}, 6};
  std::vector<int> robots;  // the field robots offered to the play, in id order
  int frame = 0;

  Frames() {
    belief.game.run = world::RunState::kRunning;
    belief.ball.valid = true;
    belief.ball.seen = true;
  }
  Frames& ball(Vec2 p, Vec2 v = {}) {
    belief.ball.pos_m = p;
    belief.ball.vel_mps = v;
    return *this;
  }
  // Adds robot `id`, or moves it when it is there.
  Frames& own(int id, Vec2 p, double theta = 0.0) {
    for (world::OwnRobot& r : belief.own) {
      if (r.id == id) {
        r.pos_m = p;
        r.theta_rad = theta;
        return *this;
      }
    }
    world::OwnRobot r;
    r.id = id;
    r.pos_m = p;
    r.theta_rad = theta;
    r.seen = true;
    belief.own.push_back(r);
    return *this;
  }
  Frames& opponent(int track, Vec2 p) {
    world::Opponent o;
    o.track_id = track;
    o.pos_m = p;
    o.seen = true;
    belief.opponents.push_back(o);
    return *this;
  }
  // The belief of the current frame (the executor's start).
  const world::Belief& now() {
    belief.time = sim::wire::Time{static_cast<std::int64_t>(frame) * 8};
    belief.proximity = world::ball_proximity(belief);
    return belief;
  }
  // Runs the current frame and moves on to the next.
  ExecutionFrame step(PlayExecutor& executor) {
    const world::Belief& b = now();
    predicates.update(b);
    ExecutionFrame out = executor.step(b, predicates, robots, rng);
    ++frame;
    return out;
  }
};

const RobotTask* task_of(const ExecutionFrame& f, int robot) {
  for (const RobotTask& t : f.tasks)
    if (t.robot_id == robot) return &t;
  return nullptr;
}

const RobotTask* task_for_role(const ExecutionFrame& f, int role) {
  for (const RobotTask& t : f.tasks)
    if (t.role == role) return &t;
  return nullptr;
}

using Assignment = std::vector<std::optional<int>>;

// --- Role assignment and switching ---------------------------------------------------------

TEST(PlayExecutorTest, AssignsTheCheapestRobotPerRoleInPriorityOrderAndNeverTheGoalie) {
  const Play play = parse(
      "PLAY Assign\nAPPLICABLE offense\n"
      "ROLE 1\n steal\n none\n"
      "ROLE 2\n position {-1000 0} 0\n none\n"
      "ROLE 3\n position {0 800} 0\n none\n"
      "ROLE 4\n position {0 -800} 0\n none\n");
  Frames f;
  // Ball at the centre: steal's approach point is (-0.15, 0). The goalie (5) stands nearest to
  // it, 0.05 m, but the team never offers it to a play.
  f.ball({0.0, 0.0});
  f.belief.goalie_id = 5;
  f.own(1, {-0.9, 0.1}).own(2, {0.1, -0.7}).own(3, {-0.4, 0.0}).own(4, {0.2, 0.7});
  f.own(5, {-0.2, 0.0});
  f.robots = {1, 2, 3, 4};
  PlayExecutor executor(play, f.now(), {});
  const ExecutionFrame out = f.step(executor);
  // Role 1 (steal) from all four: robot 3 is 0.25 m from (-0.15, 0); robots 2, 1 and 4 are
  // 0.743, 0.757 and 0.783 m. Role 2, (-1, 0), from the rest: robot 1 at 0.141 m. Role 3,
  // (0, 0.8): robot 4 at 0.224 m (robot 2 at 1.503). Role 4 is left robot 2.
  EXPECT_EQ(executor.assignment(), (Assignment{3, 1, 4, 2}));
  ASSERT_EQ(out.tasks.size(), 4u);
  EXPECT_EQ(task_of(out, 5), nullptr);
  const RobotTask* shooter = task_of(out, 3);
  ASSERT_NE(shooter, nullptr);
  EXPECT_EQ(shooter->role, 1);
  EXPECT_EQ(shooter->tactic_line, "steal");
  EXPECT_EQ(task_of(out, 1)->tactic_line, "position {-1000 0} 0");
  EXPECT_EQ(task_of(out, 4)->tactic_line, "position {0 800} 0");
  EXPECT_EQ(task_of(out, 2)->tactic_line, "position {0 -800} 0");
  EXPECT_FALSE(out.ended.has_value());
}

TEST(PlayExecutorTest, AHigherPriorityRoleTakesItsRobotFirst) {
  // Robot 1 stands exactly on role 2's target (cost 0) but is also the cheapest for role 1's
  // steal (0.15 m from (-0.15, 0) against robot 2's 0.75 m): role 1 chooses first and takes it,
  // and role 2 gets robot 2 although robot 1 would have done it at once.
  const Play play = parse(
      "PLAY Priority\nAPPLICABLE offense\n"
      "ROLE 1\n steal\n none\n"
      "ROLE 2\n position {-300 0} 0\n none\n");
  Frames f;
  f.ball({0.0, 0.0}).own(1, {-0.3, 0.0}).own(2, {-0.9, 0.0});
  f.robots = {1, 2};
  PlayExecutor executor(play, f.now(), {});
  f.step(executor);
  EXPECT_EQ(executor.assignment(), (Assignment{1, 2}));
}

TEST(PlayExecutorTest, TheActiveRoleSwitchesOnlyWhenAnotherRobotIsClearlyBetter) {
  // Fig. 7: the active player's ball rolls away toward a teammate, who takes the role over
  // while the first robot moves to the teammate's old role. Robot 1 at (-0.6, -0.4), robot 2
  // at (0.6, -0.4); the ball rolls along y = 0, so steal's approach point is (bx - 0.15, 0).
  const Play play = parse(
      "PLAY Switch\nAPPLICABLE offense\n"
      "ROLE 1\n steal\n none\n"
      "ROLE 2\n position {-1000 -400} 0\n none\n");
  Frames f;
  f.own(1, {-0.6, -0.4}).own(2, {0.6, -0.4});
  f.robots = {1, 2};

  // Ball at x = -0.3: robot 1 is 0.427 m from (-0.45, 0) (0.755 s), robot 2 1.124 m (1.224 s).
  f.ball({-0.3, 0.0});
  PlayExecutor executor(play, f.now(), {});
  f.step(executor);
  EXPECT_EQ(executor.assignment(), (Assignment{1, 2}));

  // Ball at x = 0.2: robot 1 is 0.763 m from (0.05, 0), 1.009 s; robot 2 0.680 m, 0.952 s.
  // Robot 2 is now the faster, by 0.057 s: inside the 0.3 s bias, the holder keeps the role.
  f.ball({0.2, 0.0});
  EXPECT_NEAR(tactics::time_to_reach(f.now(), 1, {0.05, 0.0}), rest_time(0.7632), 1e-3);
  EXPECT_NEAR(tactics::time_to_reach(f.now(), 2, {0.05, 0.0}), rest_time(0.6801), 1e-3);
  EXPECT_NEAR(rest_time(0.7632), 1.009, 1e-3);
  EXPECT_NEAR(rest_time(0.6801), 0.952, 1e-3);
  ExecutionFrame out = f.step(executor);
  EXPECT_EQ(executor.assignment(), (Assignment{1, 2}));
  EXPECT_EQ(task_of(out, 1)->tactic_line, "steal");

  // Ball at x = 0.5: robot 1 is 1.031 m from (0.35, 0), 1.172 s; robot 2 0.472 m, 0.793 s.
  // Robot 2 gains 0.379 s, more than the 0.3 s bias and more than 20 % of 1.172 s (0.234 s):
  // it takes role 1, and robot 1, the only one left, takes role 2.
  f.ball({0.5, 0.0});
  EXPECT_NEAR(rest_time(1.0308), 1.172, 1e-3);
  EXPECT_NEAR(rest_time(0.4717), 0.793, 1e-3);
  out = f.step(executor);
  EXPECT_EQ(executor.assignment(), (Assignment{2, 1}));
  EXPECT_EQ(task_of(out, 2)->tactic_line, "steal");
  EXPECT_EQ(task_of(out, 2)->role, 1);
  EXPECT_EQ(task_of(out, 1)->tactic_line, "position {-1000 -400} 0");
  EXPECT_EQ(task_of(out, 1)->role, 2);
}

// --- Sequencing and termination ------------------------------------------------------------

// Table 8 cut down to three roles: the passer, the receiver who then shoots, and a defender.
constexpr const char* kPassPlay =
    "PLAY Pass\nAPPLICABLE offense\n"
    "ROLE 1\n pass 2\n position {-500 0} 0\n none\n"
    "ROLE 2\n position {500 300} 0\n receive_pass\n shoot A\n none\n"
    "ROLE 3\n defend_point {-1400 0} 0 700\n none\n";

// The receiver stands at R = (0.5, 0.3), 0.5831 m from the ball at the centre along
// u = (0.8575, 0.5145) (heading 0.5404 rad). The passer (robot 1) stands behind the ball on that
// line with the ball on its kicker; the defender (robot 3) is at (-1, 0). Opportunism is on (the
// default).
struct PassSetUp {
  static constexpr Vec2 kReceiver{0.5, 0.3};
  double heading = std::atan2(kReceiver.y, kReceiver.x);
  Vec2 u = unit(heading);

  Frames frames() const {
    Frames f;
    f.ball({0.0, 0.0});
    f.own(1, -u * kOnFront, heading).own(2, kReceiver, heading - std::numbers::pi);
    f.own(3, {-1.0, 0.0});
    f.robots = {1, 2, 3};
    return f;
  }
};

TEST(PlayExecutorTest, AllRolesStepTogetherOnTheActiveTacticsSuccessUntilTheSequenceCompletes) {
  const PassSetUp pass;
  const Vec2 receiver = PassSetUp::kReceiver;
  const Vec2 u = pass.u;
  Frames f = pass.frames();
  PlayExecutor executor(parse(kPassPlay), f.now(), {});

  // Frame 0, step 0: the passer is at the ball (cheapest for `pass 2`), the receiver on its
  // position's target (cost 0), the defender left for role 3. Nothing ends.
  ExecutionFrame out = f.step(executor);
  EXPECT_EQ(executor.assignment(), (Assignment{1, 2, 3}));
  EXPECT_EQ(task_of(out, 1)->tactic_line, "pass 2");
  EXPECT_EQ(task_of(out, 2)->tactic_line, "position {500 300} 0");
  EXPECT_FALSE(task_of(out, 1)->opportunistic);
  EXPECT_EQ(executor.step_index(), 0u);

  // Frame 1: the ball has left the passer, 0.3 m along u at 3 m/s, straight at the receiver:
  // the pass's kick watch sees the kick (it was at the robot last frame, now 0.3965 m away and
  // faster than 1 m/s toward the receiver). Every role steps at once.
  f.ball(u * 0.3, u * 3.0);
  out = f.step(executor);
  EXPECT_FALSE(out.ended.has_value());
  EXPECT_EQ(executor.step_index(), 1u);

  // Frame 2: the ball has reached the receiver's kicker (it faces the passer) and stopped.
  // The tasks are step 1's: role 1 `position`, role 2 `receive_pass`, role 3 still its only
  // tactic. receive_pass succeeds (the ball 0.0965 m from it, not moving): the play steps on.
  f.ball(receiver - u * kOnFront);
  out = f.step(executor);
  EXPECT_EQ(task_of(out, 1)->tactic_line, "position {-500 0} 0");
  EXPECT_EQ(task_of(out, 2)->tactic_line, "receive_pass");
  EXPECT_EQ(task_of(out, 3)->tactic_line, "defend_point {-1400 0} 0 700");
  EXPECT_EQ(executor.assignment(), (Assignment{1, 2, 3}));
  EXPECT_FALSE(out.ended.has_value());
  EXPECT_EQ(executor.step_index(), 2u);

  // Frame 3: the receiver has turned to the goal's centre, heading atan2(-0.3, 0.9) =
  // -0.3218 rad, the ball on its kicker at (0.5915, 0.2695). Role 1 has no third tactic and
  // keeps its second; role 3 keeps its first. The goal is open from the ball between -0.654 and
  // 0.099 rad and the robot faces inside it, so this is also a shooting chance; but its role
  // already shoots, so it keeps its role's tactic (and its kick watch) rather than a new one.
  const double shot_heading = std::atan2(-0.3, 0.9);
  f.own(2, receiver, shot_heading).ball(receiver + unit(shot_heading) * kOnFront);
  out = f.step(executor);
  EXPECT_EQ(task_of(out, 1)->tactic_line, "position {-500 0} 0");
  EXPECT_EQ(task_of(out, 2)->tactic_line, "shoot A");
  EXPECT_EQ(task_of(out, 2)->role, 2);
  EXPECT_FALSE(task_of(out, 2)->opportunistic);
  EXPECT_EQ(task_of(out, 3)->tactic_line, "defend_point {-1400 0} 0 700");
  EXPECT_FALSE(out.ended.has_value());

  // Frame 4: the shot is away, 0.3 m along the heading at 4 m/s, toward the open goal: the last
  // active tactic of the sequence has succeeded, so the play has completed.
  f.ball(receiver + unit(shot_heading) * (kOnFront + 0.3), unit(shot_heading) * 4.0);
  out = f.step(executor);
  ASSERT_TRUE(out.ended.has_value());
  EXPECT_EQ(*out.ended, (PlayEnd{PlayResult::kCompleted, EndCause::kSequenceFinished}));
  EXPECT_EQ(out.tasks.size(), 3u);  // the tasks still run on the frame the play ends
  EXPECT_TRUE(executor.ended());
}

// The passer's role ends with its pass; the receiver's role goes on to receive it. The paper
// (section 5.3): the play completes when "the final active tactic in the play's sequence"
// completes, which here is the receiver's receive_pass, not the passer's last tactic.
constexpr const char* kPassOnlyPlay =
    "PLAY PassOnly\nAPPLICABLE offense\n"
    "ROLE 1\n pass 2\n none\n"
    "ROLE 2\n position {500 300} 0\n receive_pass\n none\n"
    "ROLE 3\n defend_point {-1400 0} 0 700\n none\n";

TEST(PlayExecutorTest, ThePlayRunsOnWhileAnotherRoleHasALaterActiveTactic) {
  const PassSetUp pass;
  const Vec2 receiver = PassSetUp::kReceiver;
  const Vec2 u = pass.u;
  Frames f = pass.frames();
  PlayExecutor executor(parse(kPassOnlyPlay), f.now(), {});
  ExecutionFrame out = f.step(executor);
  EXPECT_EQ(task_of(out, 1)->tactic_line, "pass 2");

  // The pass is away: role 1 has no tactic after it, but role 2's receive_pass is the next
  // step's active tactic, so the play steps instead of completing.
  f.ball(u * 0.3, u * 3.0);
  out = f.step(executor);
  EXPECT_FALSE(out.ended.has_value());
  EXPECT_EQ(executor.step_index(), 1u);

  // The ball reaches the receiver: role 1 keeps its pass line, but the step's active tactic is
  // the receiver's, and its success is the last active one of the sequence.
  f.ball(receiver - u * kOnFront);
  out = f.step(executor);
  EXPECT_EQ(task_of(out, 2)->tactic_line, "receive_pass");
  ASSERT_TRUE(out.ended.has_value());
  EXPECT_EQ(*out.ended, (PlayEnd{PlayResult::kCompleted, EndCause::kSequenceFinished}));
}

TEST(PlayExecutorTest, AFailedActiveTacticAbortsThePlay) {
  // receive_pass fails when the pass, once seen, is 0.25 m past the robot and still moving.
  const Play play = parse(
      "PLAY Receive\nAPPLICABLE offense\n"
      "ROLE 1\n receive_pass\n none\n"
      "ROLE 2\n position {-500 0} 0\n none\n");
  Frames f;
  f.own(1, {0.5, 0.15}).own(2, {-0.6, 0.0});
  f.robots = {1, 2};
  // Frame 0: a still ball; receive_pass's estimate is 0 for both (each would wait where it
  // stands) and the tie goes to robot 1, which from then on waits at (0.5, 0.15).
  f.ball({-0.5, 0.0});
  PlayExecutor executor(play, f.now(), {});
  f.step(executor);
  EXPECT_EQ(executor.assignment(), (Assignment{1, 2}));
  // Frame 1: the pass comes along y = 0 at 2 m/s, its line 0.15 m from the robot.
  f.ball({0.2, 0.0}, {2.0, 0.0});
  ExecutionFrame out = f.step(executor);
  EXPECT_FALSE(out.ended.has_value());
  // Frame 2: it has rolled past, 0.3 m beyond the robot along the pass, still at 2 m/s.
  f.ball({0.8, 0.0}, {2.0, 0.0});
  out = f.step(executor);
  ASSERT_TRUE(out.ended.has_value());
  EXPECT_EQ(*out.ended, (PlayEnd{PlayResult::kAborted, EndCause::kActiveFailed}));
}

// Two DONE lines that can both hold: the first in file order decides.
constexpr const char* kDonePlay =
    "PLAY Done\nAPPLICABLE offense\n"
    "DONE succeeded ball_x_gt 1000\n"
    "DONE aborted ball_x_gt 500\n"
    "ROLE 1\n position {-500 0} 0\n none\n";

TEST(PlayExecutorTest, ADoneConditionEndsThePlayWithItsResult) {
  Frames f;
  f.own(1, {-0.5, 0.0}).ball({0.0, 0.0});
  f.robots = {1};
  PlayExecutor executor(parse(kDonePlay), f.now(), {});
  EXPECT_FALSE(f.step(executor).ended.has_value());
  // x = 0.8: past 500 mm and its 50 mm band, short of 1000 mm: the second line holds.
  f.ball({0.8, 0.0});
  const ExecutionFrame out = f.step(executor);
  ASSERT_TRUE(out.ended.has_value());
  EXPECT_EQ(*out.ended, (PlayEnd{PlayResult::kAborted, EndCause::kDone}));
  EXPECT_EQ(out.tasks.size(), 1u);
}

TEST(PlayExecutorTest, TheFirstDoneConditionThatHoldsWins) {
  Frames f;
  f.own(1, {-0.5, 0.0}).ball({0.0, 0.0});
  f.robots = {1};
  PlayExecutor executor(parse(kDonePlay), f.now(), {});
  EXPECT_FALSE(f.step(executor).ended.has_value());
  // x = 1.2: both lines hold; the first, `succeeded`, is the play's result.
  f.ball({1.2, 0.0});
  const ExecutionFrame out = f.step(executor);
  ASSERT_TRUE(out.ended.has_value());
  EXPECT_EQ(*out.ended, (PlayEnd{PlayResult::kSucceeded, EndCause::kDone}));
}

TEST(PlayExecutorTest, ThePlaysTimeoutOverridesTheDefaultAndAborts) {
  // Default 1 s, the play's TIMEOUT 2 s. The play starts at frame 0 (t = 0); frame n is at
  // n * 8 / 240 s: frame 30 is 1 s (the default would end it), frame 59 is 1.967 s, frame 60 is
  // 2 s, which ends it.
  const Play play = parse(
      "PLAY Slow\nAPPLICABLE offense\nTIMEOUT 2\n"
      "ROLE 1\n position {-500 0} 0\n none\n");
  PlayExecutorConfig config;
  config.default_timeout_s = 1.0;
  Frames f;
  f.own(1, {-0.5, 0.0}).ball({0.0, 0.0});
  f.robots = {1};
  PlayExecutor executor(play, f.now(), config);
  for (int frame = 0; frame <= 59; ++frame)
    ASSERT_FALSE(f.step(executor).ended.has_value()) << "frame " << frame;
  const ExecutionFrame out = f.step(executor);
  ASSERT_TRUE(out.ended.has_value());
  EXPECT_EQ(*out.ended, (PlayEnd{PlayResult::kAborted, EndCause::kTimeout}));
}

TEST(PlayExecutorTest, WithoutTimeoutTheDefaultAborts) {
  const Play play = parse(
      "PLAY Plain\nAPPLICABLE offense\n"
      "ROLE 1\n position {-500 0} 0\n none\n");
  PlayExecutorConfig config;
  config.default_timeout_s = 1.0;
  Frames f;
  f.own(1, {-0.5, 0.0}).ball({0.0, 0.0});
  f.robots = {1};
  PlayExecutor executor(play, f.now(), config);
  for (int frame = 0; frame <= 29; ++frame)
    ASSERT_FALSE(f.step(executor).ended.has_value()) << "frame " << frame;
  const ExecutionFrame out = f.step(executor);  // frame 30: t = 1 s
  ASSERT_TRUE(out.ended.has_value());
  EXPECT_EQ(*out.ended, (PlayEnd{PlayResult::kAborted, EndCause::kTimeout}));
}

TEST(PlayExecutorTest, TimeoutZeroNeverTimesOut) {
  // CMDragons'02's `TIMEOUT 0`: 3 s of frames against a 1 s default, and the play goes on.
  const Play play = parse(
      "PLAY Patient\nAPPLICABLE offense\nTIMEOUT 0\n"
      "ROLE 1\n position {-500 0} 0\n none\n");
  PlayExecutorConfig config;
  config.default_timeout_s = 1.0;
  Frames f;
  f.own(1, {-0.5, 0.0}).ball({0.0, 0.0});
  f.robots = {1};
  PlayExecutor executor(play, f.now(), config);
  for (int frame = 0; frame <= 90; ++frame)
    ASSERT_FALSE(f.step(executor).ended.has_value()) << "frame " << frame;
}

// The opponent `mark 0 ball` follows under each CMDragons'02 criterion: its target is within a
// marking distance (0.225 m) of that opponent. Ball at the centre; opponents 10 (-0.8, 0.5),
// 11 (0.6, 0.1), 12 (1.3, 0) in their defense area (their goalie), 13 (0.2, -0.6).
Vec2 marked_under(const char* criterion, const std::vector<Vec2>& own_extra = {}) {
  const std::string text = std::string("PLAY Mark\nAPPLICABLE defense\nOROLE 0 ") + criterion +
                           "\nROLE 1\n mark 0 ball\n none\n";
  const Play play = parse(text.c_str());
  Frames f;
  f.ball({0.0, 0.0}).opponent(10, {-0.8, 0.5}).opponent(11, {0.6, 0.1});
  f.opponent(12, {1.3, 0.0}).opponent(13, {0.2, -0.6}).own(1, {0.0, -1.0});
  int id = 2;
  for (const Vec2 p : own_extra) f.own(id++, p);
  f.robots = {1};
  PlayExecutor executor(play, f.now(), {});
  return task_of(f.step(executor), 1)->output.request.params.target_m;
}

double distance(Vec2 a, Vec2 b) {
  return (a - b).norm();
}

TEST(PlayExecutorTest, ReleaseOpponentCriteriaBindTheirOpponent) {
  // most_upfield: the smallest x, 10.
  EXPECT_LT(distance(marked_under("most_upfield"), {-0.8, 0.5}), 0.3);
  // most_downfield: the largest x is their goalie 12, left out: 11.
  EXPECT_LT(distance(marked_under("most_downfield"), {0.6, 0.1}), 0.3);
  // closest_to_shot: nearest the line ball-(1.4, 0): 12 is on it but their goalie; 11 at 0.1 m.
  EXPECT_LT(distance(marked_under("closest_to_shot"), {0.6, 0.1}), 0.3);
  // best_shot: 10, 0.6 m from our goal line, sees the widest mouth...
  EXPECT_LT(distance(marked_under("best_shot"), {-0.8, 0.5}), 0.3);
  // ...until one of our robots stands 0.2 m in front of it, in the middle of its view of the goal
  // (the mouth spans 40.8 degrees from 10, the robot 53.5): then 13 has the widest shot.
  EXPECT_LT(distance(marked_under("best_shot", {{-0.966, 0.388}}), {0.2, -0.6}), 0.3);
  // goalie: the one in their defense area, 12; the marker keeps out of that area (to x <= 1.0),
  // beyond anyone else's marking distance.
  EXPECT_GT(marked_under("goalie").x, 0.9);
  // best_pass: nearest the ball (0.608 m) of those with 14 degrees of our goal open, 11...
  EXPECT_LT(distance(marked_under("best_pass"), {0.6, 0.1}), 0.3);
  // ...but with one of our robots 0.2 m in front of 11, toward our goal, the next one, 13.
  EXPECT_LT(distance(marked_under("best_pass", {{0.4, 0.09}}), {0.2, -0.6}), 0.3);
}

// --- Opportunism ---------------------------------------------------------------------------

// Robot 1 at (0.5, 0) facing +x with the ball on its kicker at (0.5965, 0): the goal's posts
// are +-atan(0.35 / 0.8035) = +-0.411 rad from the ball, all open, heading 0 at the centre.
constexpr Vec2 kShooter{0.5, 0.0};
constexpr Vec2 kShotBall{0.5965, 0.0};

TEST(PlayExecutorTest, APositionRoleTakesAShotChanceAndGoesBackAfterHold) {
  const Play play = parse(
      "PLAY Hold\nAPPLICABLE offense\n"
      "ROLE 1\n position {500 0} 0\n none\n");
  Frames f;
  f.own(1, kShooter, 0.0).ball(kShotBall);
  f.robots = {1};
  PlayExecutor executor(play, f.now(), {});
  ExecutionFrame out = f.step(executor);
  const RobotTask* t = task_of(out, 1);
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->tactic_line, "shoot A");
  EXPECT_TRUE(t->opportunistic);
  EXPECT_EQ(t->role, 0);  // an opportunist plays no role of the play
  EXPECT_EQ(t->output.request.machine, skills::Machine::kMoveBall);
  EXPECT_EQ(t->output.request.params.kick, skills::KickMode::kKickIfWeCan);
  // The chance is gone (an opponent knocked the ball away). It is held for hold_s = 0.3 s
  // after it was last seen at t = 0: still taken through frame 9 (t = 0.3 s), given up at
  // frame 10 (0.333 s), when the robot is back on its role's tactic.
  f.ball({0.0, -0.8});
  int back_at = -1;
  for (int frame = 1; frame <= 12 && back_at < 0; ++frame) {
    out = f.step(executor);
    if (!task_of(out, 1)->opportunistic) back_at = frame;
  }
  EXPECT_EQ(back_at, 10);
  EXPECT_EQ(task_of(out, 1)->tactic_line, "position {500 0} 0");
  EXPECT_EQ(task_of(out, 1)->role, 1);
}

TEST(PlayExecutorTest, APassRoleShootsWhenTheGoalOpensWithoutSteppingThePlay) {
  // Fig. 6: the robot meant to pass finds the goal open in front of it and shoots instead.
  const Play play = parse(
      "PLAY Fig6\nAPPLICABLE offense\n"
      "ROLE 1\n pass 2\n position {-500 0} 0\n none\n"
      "ROLE 2\n position {500 600} 0\n none\n");
  Frames f;
  // The receiver at (0.5, 0.6) is 1.73 rad off the goal's direction: no obstacle to the shot.
  f.own(1, kShooter, 0.0).own(2, {0.5, 0.6}).ball(kShotBall);
  f.robots = {1, 2};
  PlayExecutor executor(play, f.now(), {});
  const ExecutionFrame out = f.step(executor);
  EXPECT_EQ(executor.assignment(), (Assignment{1, 2}));
  EXPECT_EQ(task_of(out, 1)->tactic_line, "shoot A");
  EXPECT_TRUE(task_of(out, 1)->opportunistic);
  EXPECT_EQ(task_of(out, 2)->tactic_line, "position {500 600} 0");
  EXPECT_EQ(executor.step_index(), 0u);
}

TEST(PlayExecutorTest, NoChanceWhenTheGoalIsBlockedOrTheRobotFacesAway) {
  const Play play = parse(
      "PLAY Hold\nAPPLICABLE offense\n"
      "ROLE 1\n position {500 0} 0\n none\n");
  {
    // An opponent 0.2535 m in front of the ball shadows +-asin(0.1115 / 0.2535) = +-0.455 rad,
    // more than the goal's +-0.411.
    Frames f;
    f.own(1, kShooter, 0.0).ball(kShotBall).opponent(7, {0.85, 0.0});
    f.robots = {1};
    PlayExecutor executor(play, f.now(), {});
    const ExecutionFrame out = f.step(executor);
    EXPECT_EQ(task_of(out, 1)->tactic_line, "position {500 0} 0");
    EXPECT_FALSE(task_of(out, 1)->opportunistic);
  }
  {
    // Facing +y with the ball on the kicker at (0.5, 0.0965): the goal is open but not ahead.
    Frames f;
    f.own(1, kShooter, std::numbers::pi / 2).ball(kShooter + Vec2{0.0, kOnFront});
    f.robots = {1};
    PlayExecutor executor(play, f.now(), {});
    const ExecutionFrame out = f.step(executor);
    EXPECT_EQ(task_of(out, 1)->tactic_line, "position {500 0} 0");
    EXPECT_FALSE(task_of(out, 1)->opportunistic);
  }
}

TEST(PlayExecutorTest, ARobotDeepInOurHalfWithTheBallClears) {
  // Robot at (-1, 0.5) facing 0.5 rad, the ball on its kicker at (-0.915, 0.546): the goal is
  // seen between -0.369 and -0.085 rad, not ahead; the ball is behind x = -0.5 and the robot
  // faces up-field: clear.
  const Play play = parse(
      "PLAY Back\nAPPLICABLE defense\n"
      "ROLE 1\n position {-1000 500} 0\n none\n");
  Frames f;
  f.own(1, {-1.0, 0.5}, 0.5).ball(Vec2{-1.0, 0.5} + unit(0.5) * kOnFront);
  f.robots = {1};
  PlayExecutor executor(play, f.now(), {});
  const ExecutionFrame out = f.step(executor);
  EXPECT_EQ(task_of(out, 1)->tactic_line, "clear");
  EXPECT_TRUE(task_of(out, 1)->opportunistic);
  EXPECT_EQ(task_of(out, 1)->output.request.params.kick, skills::KickMode::kKickAnywhere);
}

// --- Opponent roles ------------------------------------------------------------------------

TEST(PlayExecutorTest, OpponentRolesBindByTheirCriteriaAndMarkFollowsThem) {
  // Ball at (-0.4, 0). Opponent 10 at (-0.7, 0) is 0.3 m from the ball and 0.7 m from our goal;
  // 11 at (-0.6, 0.7) is 0.728 and 1.063 m; 12 at (0.8, -0.5) is 1.30 and 2.25 m.
  // OROLE 0 closest_to_ball takes 10; OROLE 1 closest_to_our_goal takes 11 from the rest (10
  // would be closer to our goal, but it is taken).
  const Play play = parse(
      "PLAY Marks\nAPPLICABLE defense\n"
      "OROLE 0 closest_to_ball\n"
      "OROLE 1 closest_to_our_goal\n"
      "ROLE 1\n mark 0 ball\n none\n"
      "ROLE 2\n mark 1 our_goal\n none\n");
  Frames f;
  f.ball({-0.4, 0.0});
  f.opponent(10, {-0.7, 0.0}).opponent(11, {-0.6, 0.7}).opponent(12, {0.8, -0.5});
  f.own(1, {-0.5, -0.4}).own(2, {-0.9, 0.6});
  f.robots = {1, 2};
  PlayExecutor executor(play, f.now(), {});
  ExecutionFrame out = f.step(executor);
  // mark 0 ball: from 10 toward the ball, 0.3 m away; the marker stands min(2.5 R = 0.225,
  // 0.3 - (R + ball radius) = 0.1885) = 0.1885 m from it: (-0.5115, 0).
  const RobotTask* m0 = task_for_role(out, 1);
  ASSERT_NE(m0, nullptr);
  EXPECT_NEAR(m0->output.request.params.target_m.x, -0.5115, 1e-6);
  EXPECT_NEAR(m0->output.request.params.target_m.y, 0.0, 1e-6);
  // mark 1 our_goal: from 11 toward (-1.4, 0), direction (-0.8, -0.7) / 1.0630, at 0.225 m:
  // (-0.6 - 0.1693, 0.7 - 0.1482) = (-0.7693, 0.5518).
  const RobotTask* m1 = task_for_role(out, 2);
  ASSERT_NE(m1, nullptr);
  EXPECT_NEAR(m1->output.request.params.target_m.x, -0.7693, 1e-4);
  EXPECT_NEAR(m1->output.request.params.target_m.y, 0.5518, 1e-4);

  // The ball at (-0.6, 0.38): 11 is now nearer it (0.32 m against 10's 0.393 m), by 0.073 m,
  // less than the 0.15 m switch margin: OROLE 0 stays 10. Mark 0 ball stands 0.225 m from 10
  // toward the ball: (-0.7, 0) + (0.1, 0.38) * 0.225 / 0.3929 = (-0.6427, 0.2176).
  f.ball({-0.6, 0.38});
  out = f.step(executor);
  m0 = task_for_role(out, 1);
  EXPECT_NEAR(m0->output.request.params.target_m.x, -0.6427, 1e-4);
  EXPECT_NEAR(m0->output.request.params.target_m.y, 0.2176, 1e-4);

  // The ball at (-0.6, 0.45): 11 is 0.25 m from it, 10 0.461 m: clearly nearer, OROLE 0 moves
  // to 11. Marking 11 from the ball: the gap less the room is 0.1385, under the two-radii floor
  // of 0.18 m, so the marker stands 0.18 m from 11 toward the ball: (-0.6, 0.52). OROLE 1 is
  // then filled from 10 and 12: 10 (0.7 m from our goal). Mark 1 our_goal from 10 toward
  // (-1.4, 0): 0.225 m along -x: (-0.925, 0).
  f.ball({-0.6, 0.45});
  out = f.step(executor);
  m0 = task_for_role(out, 1);
  EXPECT_NEAR(m0->output.request.params.target_m.x, -0.6, 1e-6);
  EXPECT_NEAR(m0->output.request.params.target_m.y, 0.52, 1e-6);
  m1 = task_for_role(out, 2);
  EXPECT_NEAR(m1->output.request.params.target_m.x, -0.925, 1e-6);
  EXPECT_NEAR(m1->output.request.params.target_m.y, 0.0, 1e-6);
}

TEST(PlayExecutorTest, ClosestToTheirGoalBindsTheOpponentNearestTheirGoal) {
  // Opponent 10 at (0.6, 0.2) is 0.8246 m from their goal (1.4, 0); 11 at the centre is 1.4 m.
  // mark 0 their_goal stands 0.225 m from 10 toward (1.4, 0), direction (0.8, -0.2) / 0.8246:
  // (0.6 + 0.2183, 0.2 - 0.0546) = (0.8183, 0.1454).
  const Play play = parse(
      "PLAY Forward\nAPPLICABLE offense\n"
      "OROLE 0 closest_to_their_goal\n"
      "ROLE 1\n mark 0 their_goal\n none\n");
  Frames f;
  f.ball({-0.2, 0.0}).opponent(11, {0.0, 0.0}).opponent(10, {0.6, 0.2}).own(1, {0.5, -0.5});
  f.robots = {1};
  PlayExecutor executor(play, f.now(), {});
  const ExecutionFrame out = f.step(executor);
  const Vec2 t = task_of(out, 1)->output.request.params.target_m;
  EXPECT_NEAR(t.x, 0.8183, 1e-4);
  EXPECT_NEAR(t.y, 0.1454, 1e-4);
}

TEST(PlayExecutorTest, WithoutOroleLinesOpponentRoleNIsTheNthClosestToTheBall) {
  // Ball at the centre: 10 at (0.3, 0) is 0.3 m away, 11 at (-0.5, 0.5) 0.707 m, 12 at
  // (1.0, -0.5) 1.118 m. `mark 1 ball` follows 11: 0.225 m from it toward the ball,
  // (-0.5, 0.5) + (0.5, -0.5) / 0.7071 * 0.225 = (-0.3409, 0.3409).
  // The play checker wants an OROLE for every opponent role a tactic names; a play built in
  // code may still leave them out, and the executor then binds them by distance to the ball.
  Play play = parse(
      "PLAY Second\nAPPLICABLE defense\nOROLE 1 closest_to_ball\n"
      "ROLE 1\n mark 1 ball\n none\n");
  play.oroles.clear();
  Frames f;
  f.ball({0.0, 0.0}).opponent(12, {1.0, -0.5}).opponent(10, {0.3, 0.0});
  f.opponent(11, {-0.5, 0.5}).own(1, {-0.5, -0.5});
  f.robots = {1};
  PlayExecutor executor(play, f.now(), {});
  const ExecutionFrame out = f.step(executor);
  const Vec2 t = task_of(out, 1)->output.request.params.target_m;
  EXPECT_NEAR(t.x, -0.3409, 1e-4);
  EXPECT_NEAR(t.y, 0.3409, 1e-4);
}

}  // namespace
}  // namespace stp::plays
