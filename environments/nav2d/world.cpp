// nav2d world: bounds, Box2D-backed obstacle queries, travel time.
#include <box2d/box2d.h>

#include <cmath>
#include <stdexcept>
#include <utility>

#include "environments/nav2d/detail/common.hpp"
#include "environments/nav2d/nav2d.hpp"

namespace strm::environments::nav2d {

namespace {

b2Vec2 toB2(double x, double y) { return b2Vec2(static_cast<float>(x), static_cast<float>(y)); }

// Broad phase reported a fixture whose (fattened) AABB overlaps the query box; the narrow phase
// decides. Stops at the first fixture that really contains the point.
class PointQuery : public b2QueryCallback {
 public:
  explicit PointQuery(const b2Vec2& p) : p_(p) {}
  bool ReportFixture(b2Fixture* fixture) override {
    if (fixture->TestPoint(p_)) {
      hit_ = true;
      return false;
    }
    return true;
  }
  bool hit() const { return hit_; }

 private:
  b2Vec2 p_;
  bool hit_ = false;
};

// b2World::RayCast calls this only for fixtures the ray really crosses (the narrow phase is the
// fixture's own RayCast); any report is a collision, so stop at once.
class AnyHit : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture*, const b2Vec2&, const b2Vec2&, float) override {
    hit_ = true;
    return 0.0f;
  }
  bool hit() const { return hit_; }

 private:
  bool hit_ = false;
};

using detail::requireSize2;

}  // namespace

bool Region::contains(const Vec2& p) const {
  return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y();
}

Vec2 Region::sample(core::Rng& rng) const {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double a = u(rng);
  const double b = u(rng);
  return {lo.x() + a * (hi.x() - lo.x()), lo.y() + b * (hi.y() - lo.y())};
}

void validate(const Params& p) {
  auto fail = [](const std::string& field, const std::string& why) {
    throw core::InputError("nav2d params: " + field + " " + why);
  };
  auto positive = [&](double v, const char* field) {
    if (!(v > 0.0) || !std::isfinite(v)) fail(field, "must be a positive number");
  };
  auto nonNegative = [&](double v, const char* field) {
    if (!(v >= 0.0) || !std::isfinite(v)) fail(field, "must be a non-negative number");
  };
  positive(p.width, "width");
  nonNegative(p.landmark_speed, "landmark_speed");
  positive(p.max_speed, "max_speed");
  positive(p.beacon_radius, "beacon_radius");
  positive(p.motion_resolution, "motion_resolution");
  positive(p.demo_dt, "demo_dt");
  positive(p.loop_radius_min, "loop_radius_min");
  positive(p.demo_speed_min, "demo_speed_min");
  positive(p.obstacle_radius_min, "obstacle_radius_min");
  positive(p.goal_tolerance, "goal_tolerance");
  positive(p.trace_resolution, "trace_resolution");
  nonNegative(p.loop_growth, "loop_growth");
  nonNegative(p.demo_speed_wobble, "demo_speed_wobble");
  nonNegative(p.demo_path_noise, "demo_path_noise");
  nonNegative(p.demo_frame_noise, "demo_frame_noise");
  nonNegative(p.start_clearance, "start_clearance");
  nonNegative(p.beacon_clearance, "beacon_clearance");
  nonNegative(p.jump_fraction, "jump_fraction");
  nonNegative(p.robot_jump_margin, "robot_jump_margin");
  nonNegative(p.passage_width, "passage_width");
  nonNegative(p.obstacle_speed, "obstacle_speed");
  positive(p.moving_radius, "moving_radius");
  if (p.moving_obstacles < 0) fail("moving_obstacles", "must be non-negative");
  if (p.obstacle_motion == core::MotionKind::kJump)
    fail("obstacle_motion", "must be a motion that goes on (jump is the beacon's)");
  if (p.moving_obstacles > 0) {
    const double d = p.moving_radius + p.start_clearance;
    for (int i = 0; i < 2; ++i)
      if (!(p.start[i] + d < p.goal_region.lo[i] - d))
        fail("moving_radius", "leaves no room for moving discs between the start and the goal");
  }
  if (p.loop_radius_max < p.loop_radius_min) fail("loop_radius_max", "must be >= loop_radius_min");
  if (p.loop_radius_min <= 1.0) fail("loop_radius_min", "must exceed 1 (loops outside the beacon)");
  if (p.demo_speed_max < p.demo_speed_min) fail("demo_speed_max", "must be >= demo_speed_min");
  if (p.demo_speed_max * (1.0 + p.demo_speed_wobble) > 1.0)
    fail("demo_speed_max", "times (1 + demo_speed_wobble) must not exceed 1 (the speed limit)");
  if (p.demo_speed_wobble >= 1.0) fail("demo_speed_wobble", "must be below 1");
  if (p.obstacle_radius_max < p.obstacle_radius_min)
    fail("obstacle_radius_max", "must be >= obstacle_radius_min");
  if (p.demonstrations < 2) fail("demonstrations", "must be at least 2");
  if (p.obstacles < 0) fail("obstacles", "must be non-negative");
  if (!(p.jump_trigger >= 0.0 && p.jump_trigger <= 1.0)) fail("jump_trigger", "must be in [0, 1]");
  const Region world{{0.0, 0.0}, {p.width, p.width}};
  if (!p.start.allFinite() || !world.contains(p.start)) fail("start", "must lie inside the world");
  for (const auto& [r, name] :
       {std::pair{p.beacon_region, "beacon_region"}, std::pair{p.goal_region, "goal_region"}}) {
    if (!r.lo.allFinite() || !r.hi.allFinite() || r.lo.x() > r.hi.x() || r.lo.y() > r.hi.y())
      fail(name, "must have lo <= hi");
    if (!world.contains(r.lo) || !world.contains(r.hi)) fail(name, "must lie inside the world");
  }
}

World::World(const Params& params, std::vector<Circle> obstacles)
    : params_(params), obstacles_(std::move(obstacles)) {
  validate(params_);
  for (std::size_t i = 0; i < obstacles_.size(); ++i)
    if (!obstacles_[i].centre.allFinite() || !(obstacles_[i].radius > 0.0) ||
        !std::isfinite(obstacles_[i].radius))
      throw core::InputError("nav2d: obstacle " + std::to_string(i) +
                             " needs a finite centre and a positive radius");
  build();
}

World::World(const Params& params) : World(params, {}) {}

World::World(const World& other) : params_(other.params_), obstacles_(other.obstacles_) { build(); }

World& World::operator=(const World& other) {
  if (this != &other) {
    params_ = other.params_;
    obstacles_ = other.obstacles_;
    build();
  }
  return *this;
}

World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;
World::~World() = default;

void World::build() {
  lower_ = core::Vec::Zero(2);
  upper_ = core::Vec::Constant(2, params_.width);
  // A static world that is never stepped: it only serves queries.
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  b2BodyDef def;
  def.type = b2_staticBody;
  b2Body* body = world_->CreateBody(&def);
  for (const Circle& c : obstacles_) {
    b2CircleShape shape;
    shape.m_p = toB2(c.centre.x(), c.centre.y());
    shape.m_radius = static_cast<float>(c.radius);
    body->CreateFixture(&shape, 0.0f);
  }
}

bool World::inBounds(const core::Vec& q) const {
  requireSize2(q, "configuration");
  return q.allFinite() && q[0] >= 0.0 && q[0] <= params_.width && q[1] >= 0.0 &&
         q[1] <= params_.width;
}

bool World::inObstacle(const core::Vec& q) const {
  requireSize2(q, "configuration");
  const b2Vec2 p = toB2(q[0], q[1]);
  PointQuery query(p);
  b2AABB box;
  box.lowerBound = p;
  box.upperBound = p;
  world_->QueryAABB(&query, box);
  return query.hit();
}

bool World::segmentHitsObstacle(const core::Vec& a, const core::Vec& b) const {
  // The ray cast ignores a shape containing its origin, and Box2D skips very short rays, so the
  // ends are tested as points first; together they are exact for a point robot.
  if (inObstacle(a) || inObstacle(b)) return true;
  const b2Vec2 pa = toB2(a[0], a[1]);
  const b2Vec2 pb = toB2(b[0], b[1]);
  if (pa == pb) return false;
  AnyHit hit;
  world_->RayCast(&hit, pa, pb);
  return hit.hit();
}

bool World::isStateValid(const core::Vec& q) const { return inBounds(q) && !inObstacle(q); }

bool World::isMotionValid(const core::Vec& a, const core::Vec& b) const {
  // The square is convex: both ends inside keep the whole segment inside.
  return inBounds(a) && inBounds(b) && !segmentHitsObstacle(a, b);
}

double World::travelTime(const core::Vec& a, const core::Vec& b) const {
  return distance(a, b) / params_.max_speed;
}

core::FeatureSpec featureSpec() {
  core::FeatureSpec f;
  f.config_dim = 2;
  f.point_dim = 2;
  f.use_config = true;
  f.landmarks = {0, 1};
  return f;
}

core::LearnSettings learnSettings() {
  core::LearnSettings s;
  s.states = 40;
  s.shrinkage = 1e-3;
  return s;
}

bool World::motionClearOfBall(const core::Vec& a, const core::Vec& b, const core::Vec& c,
                              double r) const {
  return detail::segmentClearOfDisc(a, b, c, r);
}

bool World::sweptBox(const core::Vec& a, const core::Vec& b, double* lo, double* hi) const {
  return detail::segmentBox(a, b, lo, hi);
}

}  // namespace strm::environments::nav2d
