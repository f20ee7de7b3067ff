// The bounds on every number a user gives (configs, scenarios, tournament specs and flags): the
// one place that says which durations, latencies, rates, counts and seeds are allowed, and the
// one message that names the key or flag and the allowed range when a value is not.
//
// The upper bounds keep every conversion exact: with physics.physics_hz at most 100000 and every
// duration at most a day (86400 s), a count of ticks is at most 8.64e9, far below 2^53, so
// seconds -> ticks -> seconds is exact in a double and cannot overflow an int64 (DESIGN.md
// section 4: time is an integer count of ticks). A value beyond them was a typo or a probe:
// 1e300 s used to overflow into a match of 0 ticks.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace arena::bounds {

inline constexpr int kMaxPhysicsHz = 100000;
inline constexpr double kMaxDurationS = 86400.0;  // a day of simulated time: far beyond any use
inline constexpr double kMaxLatencyS = 60.0;  // a minute: far beyond any camera, radio or RefBox
inline constexpr std::uint64_t kMaxSeeds = 1'000'000;  // seeds of one run; a typo guard
inline constexpr int kMaxJobs = 4096;                  // worker threads of one run

// The physical constants of the world (field, robots, ball, physics, camera image), each far
// beyond any Small-Size value but small enough that Box2D's bodies, the camera's projection and
// every product of two of them stay finite and well inside a double's exact range. Without them a
// 1e300 m/s top speed made the first tick's velocity infinite and the log's numbers "inf".
inline constexpr double kMaxLengthM =
    100.0;  // a field, a robot or a reach; the 2004 field is 2.8 m
inline constexpr double kMaxMassKg = 1000.0;         // a robot is 2.5 kg, the ball 46 g
inline constexpr double kMaxSpeedMps = 100.0;        // a robot drives 2 m/s, kicks reach 4 m/s
inline constexpr double kMaxAccelMps2 = 10000.0;     // a robot accelerates 3 m/s^2
inline constexpr double kMaxOmegaRadps = 1000.0;     // a robot turns 10 rad/s
inline constexpr double kMaxAlphaRadps2 = 100000.0;  // 40 rad/s^2
inline constexpr double kMaxForceN = 10000.0;        // the dribbler holds with 0.25 N
inline constexpr double kMaxFriction = 100.0;        // Coulomb coefficients are 0 to about 1
inline constexpr double kMaxGreyLevels = 255.0;  // a noise or jitter sigma in 8-bit image levels

// A closed or half-open interval of allowed values.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;  // (lo, hi] instead of [lo, hi]
  std::string lo_text;   // how messages write lo, when not as a number ("1/240 s (one tick)")

  bool contains(double v) const { return v <= hi && (lo_open ? v > lo : v >= lo); }
};

// "(0, 86400]", "[0, 1]" or "[1/240 s (one tick), 86400]".
std::string to_string(const Range& range);

// A length of simulated time (a half, a break, a timeout, a scenario) at `physics_hz`: at least
// one tick, at most kMaxDurationS.
Range duration_s(int physics_hz);
// A duration that may be zero (a break, a delay, a recharge): [0, kMaxDurationS].
Range optional_duration_s();
// A duration that must not be zero but may be shorter than a tick (a time constant, a
// watchdog): (0, kMaxDurationS].
Range positive_duration_s();
// A latency (camera, radio, referee): [0, kMaxLatencyS].
Range latency_s();
// A probability (a drop or loss rate): [0, 1].
Range rate();
// A count of things from `lo` to `hi`.
Range count(double lo, double hi);
// A physical quantity that must be positive (a length, a mass, a top speed): (0, hi].
Range positive_up_to(double hi);
// One that may be zero (a reach, a deceleration, a friction coefficient): [0, hi].
Range up_to(double hi);

// The message for a value outside its range ("must be in (0, 86400], got 1e+300"); none when the
// value is allowed. Not-a-number and infinities are never allowed.
std::optional<std::string> out_of_range(double value, const Range& range);

// The same as a whole message that names the key or flag: "--half-s: must be in ...".
std::optional<std::string> check(std::string_view name, double value, const Range& range);

}  // namespace arena::bounds
