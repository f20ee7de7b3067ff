// A match log to an SSL log file; see ssl_export.h.
#include "arena/ssl/ssl_export.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <system_error>
#include <vector>

#include "arena/log/log_stream.h"
#include "arena/ssl/ssl_detection.h"
#include "arena/ssl/ssl_geometry.h"
#include "arena/ssl/ssl_log_file.h"
#include "arena/ssl/ssl_referee.h"
#include "ssl_vision_wrapper.pb.h"

namespace arena::ssl {

namespace {

using sim::wire::TeamColour;

std::int64_t ns(double s) {
  return std::llround(s * 1e9);
}

// One exported camera: the team whose camera it is, the model the geometry gives for it, its
// rotation and its calibration message (both computed once).
struct Camera {
  TeamColour team;
  sim::wire::CameraModel model;
  sim::wire::Mat3 rotation;
  SSL_GeometryCameraCalibration calibration;

  Camera(TeamColour t, const sim::wire::CameraModel& m)
      : team(t),
        model(m),
        rotation(m.rotation()),
        calibration(to_ssl(m, static_cast<unsigned>(sim::wire::index(t)))) {}
};

// The cameras to export and their models: with the vision source the perceiving teams' (the
// model each estimated; the true one in the detections mode, where nothing is estimated), with
// the truth source every selected team's camera with its true model.
std::vector<Camera> cameras_of(const LogStreamHeader& header, const ExportOptions& options) {
  std::vector<Camera> cameras;
  for (TeamColour team : sim::wire::kBothTeams) {
    if (options.team && *options.team != team) continue;
    const std::size_t i = sim::wire::index(team);
    if (options.source == Source::kVision && !header.perceives[i]) {
      if (!options.team) continue;
      throw InputError(options.log.string() + ": team " + std::string(sim::wire::to_string(team)) +
                       " does not perceive in this log (it is \"none\"): its camera saw nothing; "
                       "use --source truth");
    }
    const auto& estimated = header.calibrations[i];
    const bool true_model = options.source == Source::kTruth || !estimated;
    cameras.emplace_back(team, true_model ? header.config.camera.models[i] : *estimated);
  }
  if (cameras.empty()) {
    throw InputError(options.log.string() +
                     ": no team perceives in this log, so no camera saw it; use --source truth");
  }
  return cameras;
}

// The records of one frame line before they are written in order of time.
struct Pending {
  std::int64_t time_ns;
  MessageType type;
  std::string bytes;
};

// The file is written under this name beside the output and renamed when complete, so that a
// failed export leaves no half-written file and an existing file of that name as it was.
std::filesystem::path partial_name(const std::filesystem::path& out) {
  std::string name(1, '.');  // not "." + std::string: GCC 12 warns falsely (-Wrestrict)
  name += out.filename().string();
  name += ".part";
  return out.parent_path() / name;
}

class Exporter {
 public:
  Exporter(const ExportOptions& options, LogStream& log)
      : options_(options),
        log_(log),
        config_(log.header().config),
        cameras_(cameras_of(log.header(), options)),
        referee_(log.header()),
        period_ticks_(config_.physics.physics_hz / config_.camera.frame_hz),
        rate_{config_.physics.physics_hz},
        latency_ticks_(rate_.ticks(config_.camera.latency_s)),
        writer_(partial_name(options.out), options.out.extension() == ".gz") {}

  ExportCounts run() {
    LogFrameLine line;
    LogParts parts;
    parts.robots = options_.source == Source::kTruth;
    parts.detections = {false, false};
    for (const Camera& camera : cameras_)
      parts.detections[sim::wire::index(camera.team)] = options_.source == Source::kVision;
    try {
      while (log_.next(line, parts)) {
        add_line(line);
        flush();
      }
      writer_.close();
      if (options_.source == Source::kVision && counts_.frame_lines > 0 &&
          counts_.detection_frames[0] + counts_.detection_frames[1] == 0) {
        throw InputError(options_.log.string() +
                         ": the log holds no team's camera frames (\"detections\"; a log written "
                         "before it carried them?); use --source truth");
      }
    } catch (const InputError&) {
      std::error_code ignored;
      std::filesystem::remove(partial_name(options_.out), ignored);
      throw;
    }
    std::error_code error;
    std::filesystem::rename(partial_name(options_.out), options_.out, error);
    if (error)
      throw InputError(options_.out.string() + ": cannot write the file: " + error.message());
    counts_.records = writer_.records();
    return counts_;
  }

 private:
  void add_line(const LogFrameLine& line) {
    if (counts_.frame_lines == 0 || line.t_s >= next_geometry_s_) {
      add_geometry(line.t_s);
      next_geometry_s_ = line.t_s + options_.geometry_period_s;
    }
    for (std::size_t c = 0; c < cameras_.size(); ++c) add_frames(line, static_cast<unsigned>(c));
    add_referee(line);
    ++counts_.frame_lines;
    counts_.duration_s = line.t_s;
  }

  void add_geometry(double t_s) {
    SSL_WrapperPacket packet;
    fill_field(config_, *packet.mutable_geometry());
    for (const Camera& camera : cameras_)
      *packet.mutable_geometry()->add_calib() = camera.calibration;
    push(ns(t_s), MessageType::kVision2014, packet);
    ++counts_.geometry_packets;
  }

  void add_frames(const LogFrameLine& line, unsigned c) {
    const Camera& camera = cameras_[c];
    const unsigned id = camera_id(camera.team);
    CameraShot shot{id, &camera.model, &camera.rotation, 0, 0.0, 0.0};
    if (options_.source == Source::kTruth) {
      shot.frame_number = static_cast<std::uint32_t>(line.tick / period_ticks_);
      shot.t_capture_s = shot.t_sent_s = line.t_s;
      fill_truth(line, config_, shot, *packet_.mutable_detection());
      push(ns(line.t_s), MessageType::kVision2014, packet_);
      ++counts_.detection_frames[id];
      return;
    }
    for (const sim::wire::DetectionFrame& d : line.detections[sim::wire::index(camera.team)]) {
      const std::int64_t capture_tick = d.sequence * period_ticks_;
      shot.frame_number = static_cast<std::uint32_t>(d.sequence);
      shot.t_capture_s = rate_.seconds(capture_tick);
      shot.t_sent_s = rate_.seconds(capture_tick + latency_ticks_);
      fill_vision(d, camera.team, config_, shot, *packet_.mutable_detection());
      push(ns(shot.t_sent_s), MessageType::kVision2014, packet_);
      ++counts_.detection_frames[id];
    }
  }

  void add_referee(const LogFrameLine& line) {
    referee_.advance(line);
    const std::int64_t time_us = std::llround(line.t_s * 1e6);
    bool sent = false;
    for (char c : line.delivered) {
      if (!referee_.deliver(c, time_us)) continue;
      push(time_us * 1000, MessageType::kRefbox2013, referee_.message(time_us));
      ++counts_.referee_messages;
      sent = true;
    }
    if (sent || line.t_s >= next_referee_s_) {
      if (!sent) {
        push(time_us * 1000, MessageType::kRefbox2013, referee_.message(time_us));
        ++counts_.referee_messages;
      }
      next_referee_s_ = line.t_s + options_.referee_period_s - 1e-9;
    }
  }

  template <typename Message>
  void push(std::int64_t time_ns, MessageType type, const Message& message) {
    if (pending_used_ == pending_.size()) pending_.emplace_back();
    Pending& p = pending_[pending_used_++];
    p.time_ns = time_ns;
    p.type = type;
    message.SerializeToString(&p.bytes);
  }

  // Within a line the records are written in order of time (a camera frame was sent before
  // the line's referee message); across lines times only grow.
  void flush() {
    order_.resize(pending_used_);
    for (std::size_t i = 0; i < pending_used_; ++i) order_[i] = i;
    std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
      return pending_[a].time_ns < pending_[b].time_ns;
    });
    for (std::size_t i : order_)
      writer_.write(pending_[i].time_ns, pending_[i].type, pending_[i].bytes);
    pending_used_ = 0;
  }

  static unsigned camera_id(TeamColour team) {
    return static_cast<unsigned>(sim::wire::index(team));
  }

  const ExportOptions& options_;
  LogStream& log_;
  const sim::WorldConfig& config_;
  std::vector<Camera> cameras_;
  RefereeTranslator referee_;
  std::int64_t period_ticks_;
  sim::wire::TickRate rate_;
  std::int64_t latency_ticks_;
  SslLogWriter writer_;
  SSL_WrapperPacket packet_;
  std::vector<Pending> pending_;
  std::size_t pending_used_ = 0;
  std::vector<std::size_t> order_;
  double next_geometry_s_ = 0.0;
  double next_referee_s_ = 0.0;
  ExportCounts counts_;
};

}  // namespace

ExportCounts export_ssl(const ExportOptions& options) {
  LogStream log(options.log);
  Exporter exporter(options, log);
  return exporter.run();
}

}  // namespace arena::ssl
