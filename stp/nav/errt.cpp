// The ERRT loop on OMPL's state space, validity checking and sampling interfaces, with its own
// linear nearest-neighbour search (see errt.h).
#include "stp/nav/errt.h"

#include "stp/nav/detour.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <utility>

namespace stp::nav {

namespace ob = ompl::base;
using sim::wire::RandomStream;

namespace {

using R2State = ob::RealVectorStateSpace::StateType;

Vec2 to_vec(const ob::State* s) {
  const double* v = s->as<R2State>()->values;
  return {v[0], v[1]};
}

void set_state(ob::State* s, Vec2 p) {
  double* v = s->as<R2State>()->values;
  v[0] = p.x;
  v[1] = p.y;
}

// Uniform samples in the space's bounds drawn from the planner's stream, never from
// ompl::RNG (see errt.h). Only uniform sampling is used by the planner; the near and Gaussian
// variants are given for completeness of the interface, on the same stream.
class StreamSampler : public ob::StateSampler {
 public:
  StreamSampler(const ob::StateSpace* space, RandomStream* stream)
      : ob::StateSampler(space), stream_(stream) {}

  void sampleUniform(ob::State* state) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    set_state(state,
              {stream_->uniform(b.low[0], b.high[0]), stream_->uniform(b.low[1], b.high[1])});
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const Vec2 c = to_vec(near);
    set_state(state, {stream_->uniform(c.x - distance, c.x + distance),
                      stream_->uniform(c.y - distance, c.y + distance)});
    space_->enforceBounds(state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    const Vec2 c = to_vec(mean);
    set_state(state, {stream_->normal(c.x, std_dev), stream_->normal(c.y, std_dev)});
    space_->enforceBounds(state);
  }

 private:
  RandomStream* stream_;
};

// Validity of one state: outside every inflated obstacle and inside the walls.
class ObstacleValidityChecker : public ob::StateValidityChecker {
 public:
  ObstacleValidityChecker(const ob::SpaceInformationPtr& si, const ObstacleSet* const* obstacles)
      : ob::StateValidityChecker(si), obstacles_(obstacles) {}
  bool isValid(const ob::State* state) const override {
    return !(*obstacles_)->blocked(to_vec(state));
  }

 private:
  const ObstacleSet* const* obstacles_;  // the current query's set, owned by the caller
};

// Exact straight-segment validity (no discretisation: obstacles.h).
class ObstacleMotionValidator : public ob::MotionValidator {
 public:
  ObstacleMotionValidator(const ob::SpaceInformationPtr& si, const ObstacleSet* const* obstacles)
      : ob::MotionValidator(si), obstacles_(obstacles) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool free = (*obstacles_)->segment_free(to_vec(s1), to_vec(s2));
    (free ? valid_ : invalid_)++;
    return free;
  }
  // The planner does not ask where a blocked motion stops; the answer is conservative: at
  // its start.
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    if (last_valid.first != nullptr) si_->copyState(last_valid.first, s1);
    last_valid.second = 0.0;
    return false;
  }

 private:
  const ObstacleSet* const* obstacles_;
};

struct Node {
  ob::State* state = nullptr;  // owned by the planner's SpaceInformation
  Vec2 p;                      // the same point, read without a virtual call
  int parent = -1;
};

}  // namespace

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kDirect:
      return "direct";
    case PlanStatus::kPlanned:
      return "planned";
    case PlanStatus::kNoPath:
      return "no_path";
    case PlanStatus::kGoalBlocked:
      return "goal_blocked";
    case PlanStatus::kStartBlocked:
      return "start_blocked";
  }
  return "unknown";
}

std::vector<Vec2> simplify_path(std::span<const Vec2> path, const ObstacleSet& obstacles) {
  if (path.size() < 3) return {path.begin(), path.end()};
  std::vector<Vec2> out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !obstacles.segment_free(path[i], path[j])) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

struct ErrtPlanner::Impl {
  ErrtConfig config;
  RandomStream stream;
  const ObstacleSet* obstacles = nullptr;  // valid during plan() only
  std::shared_ptr<ob::RealVectorStateSpace> space;
  ob::SpaceInformationPtr si;
  ob::StateSamplerPtr sampler;
  std::vector<Node> nodes;  // preallocated states: no allocation per query; the tree is a prefix
  Node query;               // scratch node for samples
  Node goal_node;           // the goal, for connection checks
  std::vector<Vec2> cache;
  std::vector<Vec2> kept;  // the last planned (not direct) path from its root, for keep_path

  Impl(const ErrtConfig& c, RandomStream s) : config(c), stream(s) {
    // OMPL's console is global; warnings only, set with each planner, never per frame. Only
    // read once set, so that planners built in parallel threads (tournament workers, after the
    // harness set the level once) never write it concurrently.
    if (ompl::msg::getLogLevel() != ompl::msg::LOG_WARN)
      ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    space = std::make_shared<ob::RealVectorStateSpace>(2);
    set_bounds(field_bounds(sim::wire::FieldGeometry{}, 0.09, 0.0));
    space->setStateSamplerAllocator(
        [this](const ob::StateSpace* sp) { return std::make_shared<StreamSampler>(sp, &stream); });
    si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<ObstacleValidityChecker>(si, &obstacles));
    si->setMotionValidator(std::make_shared<ObstacleMotionValidator>(si, &obstacles));
    si->setup();
    sampler = si->allocStateSampler();
    nodes.resize(static_cast<std::size_t>(std::max(config.max_nodes, 1)));
    for (Node& n : nodes) n.state = si->allocState();
    query.state = si->allocState();
    goal_node.state = si->allocState();
  }
  ~Impl() {
    for (Node& n : nodes) si->freeState(n.state);
    si->freeState(query.state);
    si->freeState(goal_node.state);
  }

  void set_bounds(const Box& box) {
    ob::RealVectorBounds b(2);
    b.setLow(0, box.min_m.x);
    b.setLow(1, box.min_m.y);
    b.setHigh(0, std::max(box.max_m.x, box.min_m.x + 1e-9));
    b.setHigh(1, std::max(box.max_m.y, box.min_m.y + 1e-9));
    space->setBounds(b);
  }
  void update_bounds(const Box& box) {
    const auto& b = space->getBounds();
    if (b.low[0] != box.min_m.x || b.low[1] != box.min_m.y || b.high[0] != box.max_m.x ||
        b.high[1] != box.max_m.y) {
      set_bounds(box);
    }
  }

  bool motion_free(const Node& a, const Node& b) const { return si->checkMotion(a.state, b.state); }

  int add_node(int count, Vec2 p, int parent) {
    Node& n = nodes[static_cast<std::size_t>(count)];
    n.p = p;
    n.parent = parent;
    set_state(n.state, p);
    return count;
  }

  // The tree node nearest to `p` among the first `count`: the first of the nearest in the order
  // they were added, by squared distance (monotone in distance), as OMPL's
  // NearestNeighborsLinear picks it, without its std::function call per node.
  const Node& nearest(Vec2 p, int count) const {
    std::size_t best = 0;
    double best_d2 = (nodes[0].p - p).squared_norm();
    for (std::size_t i = 1; i < static_cast<std::size_t>(count); ++i) {
      const double d2 = (nodes[i].p - p).squared_norm();
      if (best_d2 > d2) {
        best = i;
        best_d2 = d2;
      }
    }
    return nodes[best];
  }

  // The point to grow toward: goal, a cached way-point or a uniform sample (errt.h).
  Vec2 choose_target(Vec2 goal) {
    const double r = stream.uniform();
    if (r < config.goal_bias) return goal;
    if (r < config.goal_bias + config.waypoint_bias && !cache.empty()) {
      return cache[stream.below(cache.size())];
    }
    sampler->sampleUniform(query.state);
    return to_vec(query.state);
  }

  std::vector<Vec2> branch(int leaf) const {
    std::vector<Vec2> out;
    for (int i = leaf; i >= 0; i = nodes[static_cast<std::size_t>(i)].parent) {
      out.push_back(nodes[static_cast<std::size_t>(i)].p);
    }
    std::reverse(out.begin(), out.end());
    return out;
  }

  // Tree states of the new plan go into the cache, replacing random entries when it is full
  // (the ERRT paper's policy: the cache keeps a mix of recent plans).
  void remember(std::span<const Vec2> raw) {
    const std::size_t capacity = static_cast<std::size_t>(std::max(config.cache_size, 0));
    if (capacity == 0) return;
    for (std::size_t i = 1; i < raw.size(); ++i) {
      if (cache.size() < capacity) {
        cache.push_back(raw[i]);
      } else {
        cache[stream.below(capacity)] = raw[i];
      }
    }
  }

  struct Growth {
    std::vector<Vec2> raw;  // root to reached (or nearest) node
    bool reached = false;
    int nodes = 0;
    int iterations = 0;
  };

  Growth grow(Vec2 root, Vec2 goal) {
    int count = 1;
    add_node(0, root, -1);
    goal_node.p = goal;
    set_state(goal_node.state, goal);
    int best = 0;
    double best_d2 = (root - goal).squared_norm();
    Growth g;
    for (; g.iterations < config.max_iterations && count < config.max_nodes; ++g.iterations) {
      const Vec2 target = choose_target(goal);
      const Node& near = nearest(target, count);
      const Vec2 d = target - near.p;
      const double len = d.norm();
      if (len < 1e-9) continue;
      const Vec2 p = len > config.step_m ? near.p + d * (config.step_m / len) : target;
      Node& candidate = nodes[static_cast<std::size_t>(count)];
      candidate.p = p;
      set_state(candidate.state, p);
      if (!motion_free(near, candidate)) continue;
      const int id = add_node(count++, p, static_cast<int>(&near - nodes.data()));
      const double d2 = (p - goal).squared_norm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = id;
      }
      if (motion_free(candidate, goal_node)) {
        g.raw = branch(id);
        if (d2 > 0.0) g.raw.push_back(goal);
        g.reached = true;
        break;
      }
    }
    if (!g.reached) g.raw = branch(best);
    g.nodes = count;
    return g;
  }

  PlanResult plan(Vec2 start, Vec2 goal, const ObstacleSet& set) {
    obstacles = &set;
    update_bounds(set.bounds);
    PlanResult result = validate(start, goal, set);
    if (result.status == PlanStatus::kDirect) {
      const Vec2 root = result.start_moved ? result.path.back() : start;
      if (set.segment_free(root, result.goal_m)) {
        kept.clear();
        finish(result, std::vector<Vec2>{root, result.goal_m});
      } else {
        kept = plan_around(root, result, set);
        finish(result, kept);
      }
    }
    obstacles = nullptr;
    return result;
  }

  // A blocked straight segment: the shortest single bend when one is free (detour.h), else
  // the tree; then the path kept from the last query, when it is still free and not
  // clearly longer (errt.h: keep_path_gain). Returns the path from the root.
  std::vector<Vec2> plan_around(Vec2 root, PlanResult& result, const ObstacleSet& set) {
    const Vec2 goal = result.goal_m;
    std::vector<Vec2> fresh;
    bool reached = true;
    if (const auto d = shortest_detour(root, goal, set, config.clear_m)) {
      fresh = {root, d->waypoint_m, goal};
      remember(fresh);
    } else {
      Growth g = grow(root, goal);
      reached = g.reached;
      result.nodes = g.nodes;
      result.iterations = g.iterations;
      remember(g.raw);
      fresh = simplify_path(g.raw, set);
    }
    result.status = reached ? PlanStatus::kPlanned : PlanStatus::kNoPath;
    const std::optional<std::vector<Vec2>> old = kept_path(root, goal, set);
    if (old &&
        (!reached || path_length(fresh) >= (1.0 - config.keep_path_gain) * path_length(*old))) {
      result.status = PlanStatus::kPlanned;
      return *old;
    }
    return fresh;
  }

  // The kept path re-anchored at the root and ending at the goal, shortened, when every
  // segment of it is still free.
  std::optional<std::vector<Vec2>> kept_path(Vec2 root, Vec2 goal, const ObstacleSet& set) const {
    if (kept.size() < 3) return std::nullopt;
    std::vector<Vec2> p{root};
    p.insert(p.end(), kept.begin() + 1, kept.end() - 1);
    p.push_back(goal);
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      if (!set.segment_free(p[i], p[i + 1])) return std::nullopt;
    }
    return simplify_path(p, set);
  }

  static double path_length(const std::vector<Vec2>& p) {
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) length += (p[i + 1] - p[i]).norm();
    return length;
  }

  // Start and goal checks (errt.h). Leaves kDirect when planning may go on, with the path
  // holding the start and, when it had to move, its escape point.
  PlanResult validate(Vec2 start, Vec2 goal, const ObstacleSet& set) const {
    PlanResult r;
    r.path = {start};
    r.next_waypoint_m = start;
    r.goal_m = goal;
    if (set.blocked(start)) {
      const auto escape = set.nearest_free(start, config.max_start_shift_m, config.clear_m);
      if (!escape) {
        r.status = PlanStatus::kStartBlocked;
        return r;
      }
      r.start_moved = true;
      r.path.push_back(*escape);
      r.next_waypoint_m = *escape;
    }
    if (set.blocked(goal)) {
      const auto moved = config.move_blocked_goal
                             ? set.nearest_free(goal, config.max_goal_shift_m, config.clear_m)
                             : std::nullopt;
      if (!moved) {
        // Stay put, unless escaping an obstacle: getting out is always the safe move.
        r.status = PlanStatus::kGoalBlocked;
        return r;
      }
      r.goal_moved = true;
      r.goal_m = *moved;
    }
    return r;
  }

  // Appends the planned path (from the root) to the start (and escape point) in `result`.
  static void finish(PlanResult& result, const std::vector<Vec2>& from_root) {
    result.path.insert(result.path.end(), from_root.begin() + 1, from_root.end());
    result.next_waypoint_m = result.path.size() > 1 ? result.path[1] : result.path[0];
  }
};

ErrtPlanner::ErrtPlanner(const ErrtConfig& config, RandomStream stream)
    : impl_(std::make_unique<Impl>(config, stream)) {}
ErrtPlanner::~ErrtPlanner() = default;
ErrtPlanner::ErrtPlanner(ErrtPlanner&&) noexcept = default;
ErrtPlanner& ErrtPlanner::operator=(ErrtPlanner&&) noexcept = default;

PlanResult ErrtPlanner::plan(Vec2 start_m, Vec2 goal_m, const ObstacleSet& obstacles) {
  return impl_->plan(start_m, goal_m, obstacles);
}

std::span<const Vec2> ErrtPlanner::cache() const {
  return impl_->cache;
}
void ErrtPlanner::clear_cache() {
  impl_->cache.clear();
  impl_->kept.clear();
}
const ErrtConfig& ErrtPlanner::config() const {
  return impl_->config;
}

}  // namespace stp::nav
