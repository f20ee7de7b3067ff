// The run profile as JSON; see profile.h.
#include "arena/run/profile.h"

#include "arena/io/number_format.h"

namespace arena {

Json to_json(const RunProfile& p) {
  Json j = Json::object();
  j["setup_s"] = round_for_log(p.setup_s);
  j["physics_s"] = round_for_log(p.physics_s);
  j["render_s"] = round_for_log(p.render_s);
  j["vision_s"] = round_for_log(p.vision_s);
  j["tracking_s"] = round_for_log(p.tracking_s);
  j["log_s"] = round_for_log(p.log_s);
  j["total_s"] = round_for_log(p.total_s);
  return j;
}

}  // namespace arena
