// A reach-up that must not build: navigation sits below skills (paper, section 3.2: a skill
// commands the robot through navigation), so stp_nav's include path holds no skill header.
// Built only by the ctest StpLayers.NavCannotIncludeSkills, which expects this include to fail.
#include "stp/skills/skill.h"
