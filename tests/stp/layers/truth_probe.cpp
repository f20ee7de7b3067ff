// A breach of the wall that must not build: the whole brain (target stp) sees sim/wire and
// nothing else of sim (DESIGN.md section 1), so ground truth is not on its include path.
// Built only by the ctest StpLayers.BrainCannotIncludeGroundTruth, which expects this to fail.
#include "sim/truth.h"
