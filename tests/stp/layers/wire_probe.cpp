// The control for the two probes beside it: the top of the brain does see the wire and every
// layer, so their failures come from the include roots and not from a broken probe setup.
#include "sim/wire/camera_frame.h"
#include "stp/team.h"
#include "stp/vision/vision.h"

int wire_probe_width() {
  return sim::wire::CameraFrame{}.width_px;
}
