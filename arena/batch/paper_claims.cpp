// The paper's claims and tables, as the paper prints them (paper_claims.h).
#include "arena/batch/paper_claims.h"

namespace arena {

std::vector<FigureClaim> figure_claims() {
  return {
      {"fig5",
       "Fig. 5: a deflection goal",
       "Image (a) shows the shooting robot unable to take a shot, robot 5 begins moving to a good "
       "deflection point. Image (b) shows the kicker lined up and its target zone on robot 5. "
       "Image (c) and (d) show the kick and resulting deflection to score a goal. The entire "
       "sequence takes less than one second.",
       "one logged goal against ToinAlbatross; the sequence under 1 s",
       "scenarios/paper/fig5_deflection.json",
       "deflection_goal",
       0.6,
       {"(c) the kick at the deflector", "(d) the deflection scores"}},
      {"fig6",
       "Fig. 6: opportunism",
       "The robot gets the ball in image (a). Unexpectedly, a gap opens on goal. The robot moves "
       "and shoots ((b) and (c)) to score. The entire sequence takes 15 frames, or 0.5 seconds.",
       "one logged goal against RoboDragons; 15 frames, 0.5 s",
       "scenarios/paper/fig6_opportunism.json",
       "shot_at_gap",
       0.8,
       {"(a)-(b) the gap opens, the ball at the robot", "(c) the shot"}},
      {"fig7",
       "Fig. 7: dynamic role switching",
       "Here the first robot is the active player, but the ball rolls too fast away from it. The "
       "second player smoothly takes over this task, while the first player moves out to receive "
       "a deflection.",
       "one logged instance against RoboDragons",
       "scenarios/paper/fig7_role_switch.json",
       "switch_then_play_goes_on",
       0.8,
       {"the active role switches", "the new active player has the ball"}},
      {"fig8",
       "Fig. 8: the shoot tactic's skill sequence",
       "The robot first executes the steal_ball skill (image (a) and (b)), followed by goto_ball "
       "(image (c)). Once the ball is safely on the robot's dribbler, it begins drive_to_goal, "
       "image (d) ... Upon being in position to take a good shot (image (e)), it kicks leading "
       "to a scored goal. ... the entire sequence occurs in only a few seconds.",
       "one logged goal against RoboDragons; a few seconds",
       "scenarios/paper/fig8_shoot_sequence.json",
       "skill_order_then_goal",
       0.6,
       {"(a)-(b) steal_ball", "(c) goto_ball", "(d) drive_to_goal", "(e) kick", "the goal"}},
  };
}

std::vector<PaperTransition> paper_table_11() {
  return {
      {"GotoBall", "Command", "Position", 209, 62.39},
      {"GotoBall", "GotAShot", "Kick", 3, 0.90},
      {"GotoBall", "WithinDriveRange", "DriveToGoal", 67, 20.00},
      {"GotoBall", "CanSteal", "StealBall", 33, 9.85},
      {"GotoBall", "SpinOffWall", "SpinAtBall", 3, 0.90},
      {"GotoBall", "CanBump", "BumpToGoal", 20, 5.97},
      {"StealBall", "Command", "Position", 1, 3.03},
      {"StealBall", "BallAwayFromMe", "GotoBall", 14, 42.42},
      {"StealBall", "BallAwayFromOpp", "GotoBall", 18, 54.55},
      {"DriveToGoal", "CanKick", "Kick", 15, 22.39},
      {"DriveToGoal", "BallTooFarToSide", "GotoBall", 52, 77.61},
      {"BumpToGoal", "Command", "Position", 1, 5.00},
      {"BumpToGoal", "TargetTooFar", "GotoBall", 19, 95.00},
      {"Kick", "Command", "Position", 1, 5.56},
      {"Kick", "BallNotOnFront", "GotoBall", 17, 94.44},
      {"SpinAtBall", "Command", "Position", 1, 33.33},
      {"SpinAtBall", "BallMoved", "GotoBall", 2, 66.67},
      {"Position", "Command", "GotoBall", 212, 100.00},
  };
}

std::vector<PaperPlayRow> paper_table_9() {
  return {{"o1_deep_stagger", 0.021, 6, 10.3},
          {"o1_points_deep", 2.631, 11, 19.0},
          {"o2_deflection_deep", 0.280, 40, 69.0},
          {"o1_points_deep_deflections", 0.015, 1, 1.7}};
}

std::vector<PaperPlayRow> paper_table_10() {
  return {{"o1_deep_stagger", 1.080, 23, 50.00},
          {"o1_points_deep", 0.098, 2, 4.35},
          {"o2_deflection_deep", 1.123, 17, 36.96},
          {"o1_points_deep_deflections", 0.657, 4, 8.70}};
}

}  // namespace arena
