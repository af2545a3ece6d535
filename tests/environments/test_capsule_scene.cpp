// The analytic Baxter backend (CapsuleScene) against the FCL reference (Scene) on the same padded
// planning scenes: state decisions on 100,000 seeded configurations (uniform in the joint limits,
// jittered around the demonstrations, and bisected to within 1e-7 rad of FCL's contact boundary)
// and motion decisions on random short segments. The two may differ only where the contact is
// within kBand of touching (the kernel's clearance), which covers FCL's GJK/MPR tolerances on
// capsule-box and capsule-cylinder pairs; everywhere else they must agree exactly.
//
// Under the sanitizer presets (STRM_SANITIZED) the counts are a quarter of these.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <tuple>

#include "environments/baxter/baxter.hpp"
#include "environments/baxter/capsule_scene.hpp"
#include "environments/plane/plane.hpp"
#include "tests/support/sanitized.hpp"
#include "variants/collision/ignored.hpp"

namespace strm::environments::baxter {
namespace {

namespace plane = environments::plane;

/// m: |clearance| below which the backends may decide differently.
constexpr double kBand = 1e-6;

Joints uniformJoints(core::Rng& rng) {
  Joints q;
  for (int i = 0; i < kJoints; ++i)
    q[i] = std::uniform_real_distribution<double>(Arm::lower()[i], Arm::upper()[i])(rng);
  return q;
}

Joints jitter(const Joints& q, double sigma, core::Rng& rng) {
  std::normal_distribution<double> n(0.0, sigma);
  Joints out = q;
  for (int i = 0; i < kJoints; ++i) out[i] += n(rng);
  return Arm::clamp(out);
}

struct Tally {
  long configurations = 0, colliding = 0, in_band = 0, disagreements_in_band = 0;
  long fcl_free_only = 0;  ///< disagreements where FCL says free and the kernel says contact
  double widest = 0.0;     ///< largest |clearance| of a disagreement (m)
  std::vector<std::string> failures;  ///< disagreements outside the band (first few)
};

// Compares the two backends at q; returns FCL's decision (true = contact).
bool compare(const Scene& fcl, const CapsuleScene& capsule, const Joints& q, Tally& t) {
  const bool ref = fcl.firstContact(q).has_value();
  const bool ana = capsule.inContact(q);
  const double clearance = capsule.clearance(q);
  ++t.configurations;
  t.colliding += ref;
  const bool band = std::abs(clearance) < kBand;
  t.in_band += band;
  if (ref != ana) {
    t.widest = std::max(t.widest, std::abs(clearance));
    t.fcl_free_only += !ref;
    if (band) {
      ++t.disagreements_in_band;
    } else if (t.failures.size() < 10) {
      const auto c = fcl.firstContact(q);
      std::ostringstream os;
      os.precision(17);
      os << "FCL " << (ref ? "contact (" + c->link + " with " + c->object + ")" : "free")
         << ", capsule " << (ana ? "contact" : "free") << ", clearance " << clearance << " at q "
         << q.transpose();
      t.failures.push_back(os.str());
    }
  }
  return ref;
}

// The planning scenes compared: three seeded scenarios (roll present, padded), the padded scene
// without the roll, and a true (unpadded) scene.
struct Case {
  std::string name;
  std::unique_ptr<BaxterScenario> scenario;  // when the case is a scenario's planning scene
  std::unique_ptr<Scene> own;
  const Scene* fcl = nullptr;
  const CapsuleScene* capsule = nullptr;
  std::unique_ptr<CapsuleScene> own_capsule;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const long seed : {0L, 1L, 2L}) {
    Case c;
    c.name = "scenario " + std::to_string(seed);
    c.scenario = std::make_unique<BaxterScenario>(Params{}, seed);
    c.fcl = &dynamic_cast<const Scene&>(c.scenario->planningEnvironment());
    c.capsule = &dynamic_cast<const CapsuleScene&>(
        c.scenario->planningEnvironment(core::CollisionBackend::kAnalytic));
    out.push_back(std::move(c));
  }
  Params padded;
  padded.collision_margin = padded.planning_margin;
  for (const auto& [name, params, layout] :
       {std::tuple{"padded, no roll", padded, Layout{}},
        std::tuple{"true scene, roll", Params{}, Layout{true, {0.70, 0.05}}}}) {
    Case c;
    c.name = name;
    c.own = std::make_unique<Scene>(params, layout);
    c.own_capsule = std::make_unique<CapsuleScene>(*c.own);
    c.fcl = c.own.get();
    c.capsule = c.own_capsule.get();
    out.push_back(std::move(c));
  }
  return out;
}

TEST(CapsuleScene, AgreesWithFclOnEveryConfigurationOutsideTheToleranceBand) {
  const core::DemoSet demos = makeDemonstrations(Params{}, 0);
  std::vector<Joints> frames;
  for (const core::Demonstration& d : demos.demos)
    for (int f = 0; f < d.frames(); ++f) frames.emplace_back(d.configurations.col(f));
  ASSERT_FALSE(frames.empty());
  Tally total;
  const int per_case = strm::testing::unlessSanitized(20000, 4);
  std::uint64_t seed = 1234;
  for (Case& c : cases()) {
    Tally t;
    core::Rng rng(seed++);
    std::normal_distribution<double> n01;
    const int uniform = per_case * 3 / 10, near_demo = per_case * 3 / 10;
    std::vector<Joints> free;
    for (int n = 0; n < uniform; ++n) {
      const Joints q = uniformJoints(rng);
      if (!compare(*c.fcl, *c.capsule, q, t)) free.push_back(q);
    }
    for (int n = 0; n < near_demo; ++n) {
      const double sigma = std::array{0.01, 0.05, 0.2}[n % 3];
      const Joints q = jitter(frames[rng() % frames.size()], sigma, rng);
      if (!compare(*c.fcl, *c.capsule, q, t)) free.push_back(q);
    }
    ASSERT_FALSE(free.empty()) << c.name;
    // Near contact: from a free configuration step up to 0.4 rad in a random direction; where FCL
    // finds that colliding, bisect on FCL's decision down to a width of 1e-8 to 1e-3 rad
    // (log-uniform) and compare both ends.
    int bisected = 0;
    while (t.configurations < per_case) {
      const Joints a = free[rng() % free.size()];
      Joints dir;
      for (int i = 0; i < kJoints; ++i) dir[i] = n01(rng);
      Joints b =
          Arm::clamp(a + dir.normalized() * 0.4 * std::uniform_real_distribution<>(0.1, 1.0)(rng));
      if (!c.fcl->firstContact(b)) continue;
      Joints lo = a, hi = b;
      const double width = std::pow(10.0, std::uniform_real_distribution<>(-8.0, -3.0)(rng));
      while ((hi - lo).norm() > width) {
        const Joints mid = 0.5 * (lo + hi);
        (c.fcl->firstContact(mid) ? hi : lo) = mid;
      }
      compare(*c.fcl, *c.capsule, lo, t);
      compare(*c.fcl, *c.capsule, hi, t);
      ++bisected;
    }
    std::printf(
        "%-18s %6ld configurations (%ld colliding, %d near-contact pairs): %ld within "
        "%.0e m of contact, %ld disagreements there (%ld FCL free, kernel contact; largest "
        "|clearance| %.2e m), %zu outside\n",
        c.name.c_str(), t.configurations, t.colliding, bisected, t.in_band, kBand,
        t.disagreements_in_band, t.fcl_free_only, t.widest, t.failures.size());
    for (const std::string& f : t.failures) ADD_FAILURE() << c.name << ": " << f;
    EXPECT_GT(t.colliding, t.configurations / 5) << c.name;
    EXPECT_LT(t.colliding, t.configurations * 4 / 5) << c.name;
    total.configurations += t.configurations;
    total.in_band += t.in_band;
    total.disagreements_in_band += t.disagreements_in_band;
    total.widest = std::max(total.widest, t.widest);
    total.fcl_free_only += t.fcl_free_only;
  }
  std::printf(
      "total %ld configurations, band |clearance| < %.0e m: %ld in it, %ld disagreements "
      "(%ld FCL free, kernel contact; largest |clearance| %.2e m)\n",
      total.configurations, kBand, total.in_band, total.disagreements_in_band, total.fcl_free_only,
      total.widest);
  EXPECT_GE(total.configurations, strm::testing::unlessSanitized(100000, 4));
}

TEST(CapsuleScene, AgreesWithFclOnMotionsOutsideTheToleranceBand) {
  const core::DemoSet demos = makeDemonstrations(Params{}, 0);
  std::vector<Joints> frames;
  for (const core::Demonstration& d : demos.demos)
    for (int f = 0; f < d.frames(); ++f) frames.emplace_back(d.configurations.col(f));
  long motions = 0, valid = 0, in_band = 0;
  for (Case& c : cases()) {
    core::Rng rng(99);
    std::normal_distribution<double> n01;
    for (int n = 0; n < strm::testing::unlessSanitized(1000, 4); ++n) {
      const Joints a =
          n % 2 ? jitter(frames[rng() % frames.size()], 0.05, rng) : uniformJoints(rng);
      Joints dir;
      for (int i = 0; i < kJoints; ++i) dir[i] = n01(rng);
      const Joints b =
          Arm::clamp(a + dir.normalized() * 0.3 * std::uniform_real_distribution<>(0.2, 1.0)(rng));
      const bool ref = c.fcl->isMotionValid(a, b), ana = c.capsule->isMotionValid(a, b);
      ++motions;
      valid += ref;
      if (ref == ana) continue;
      // They may differ only through a sample (ends included) inside the band.
      const int steps = static_cast<int>(std::ceil((b - a).norm() / c.fcl->motionResolution()));
      bool explained = false;
      for (int k = 0; k <= steps && !explained; ++k) {
        const Joints q = a + (b - a) * (static_cast<double>(k) / std::max(steps, 1));
        explained = c.fcl->firstContact(q).has_value() != c.capsule->inContact(q) &&
                    std::abs(c.capsule->clearance(q)) < kBand;
      }
      in_band += explained;
      EXPECT_TRUE(explained) << c.name << ": FCL " << ref << " capsule " << ana << " from "
                             << a.transpose() << " to " << b.transpose();
    }
  }
  std::printf("%ld motions (%ld valid), %ld decided differently through a sample in the band\n",
              motions, valid, in_band);
  EXPECT_GT(valid, motions / 5);
  EXPECT_LT(valid, motions * 4 / 5);
}

TEST(CapsuleScene, TaskPointToWritesTaskPointsValuesOnBothBackendsAndTheBlindWrapper) {
  // The edge moments take the tip through taskPointTo (no allocation); the values must be
  // taskPoint's, bit for bit.
  const BaxterScenario sc(Params{}, 0);
  const variants::ObstacleBlindEnvironment blind(sc.planningEnvironment());
  core::Rng rng(5);
  for (const core::Environment* env : {&sc.planningEnvironment(core::CollisionBackend::kReference),
                                       &sc.planningEnvironment(core::CollisionBackend::kAnalytic),
                                       static_cast<const core::Environment*>(&blind)}) {
    for (int n = 0; n < 200; ++n) {
      const core::Vec q = uniformJoints(rng);
      const core::Vec want = env->taskPoint(q);
      ASSERT_EQ(want.size(), 3);
      double got[4] = {0.0, 0.0, 0.0, -1.0};
      env->taskPointTo(q, got);
      for (int i = 0; i < 3; ++i) ASSERT_EQ(got[i], want[i]) << n << " " << i;
      ASSERT_EQ(got[3], -1.0) << "wrote past pointDim()";
    }
  }
}

TEST(CapsuleScene, MatchesTheSceneItWasBuiltFrom) {
  const BaxterScenario sc(Params{}, 0);
  const core::Environment& ref = sc.planningEnvironment(core::CollisionBackend::kReference);
  const core::Environment& ana = sc.planningEnvironment(core::CollisionBackend::kAnalytic);
  EXPECT_EQ(&ref, &sc.planningEnvironment());
  EXPECT_NE(&ana, &ref);
  EXPECT_EQ(ana.dim(), ref.dim());
  EXPECT_EQ(ana.lowerBounds(), ref.lowerBounds());
  EXPECT_EQ(ana.upperBounds(), ref.upperBounds());
  EXPECT_EQ(ana.motionResolution(), ref.motionResolution());
  const core::Vec a = sc.start(), b = a + core::Vec::Constant(7, 0.05);
  EXPECT_EQ(ana.taskPoint(a), ref.taskPoint(a));
  EXPECT_EQ(ana.travelTime(a, b), ref.travelTime(a, b));
  EXPECT_TRUE(ana.isStateValid(sc.start()));
  EXPECT_FALSE(ana.isStateValid(core::Vec::Zero(6)));
  core::Vec out = a;
  out[3] = Arm::upper()[3] + 0.01;
  EXPECT_FALSE(ana.isStateValid(out));
}

TEST(CapsuleScene, HonoursThePlanningMarginOfThePaddedScene) {
  // A pose just clear of the roll in the true scene but inside its 3 mm padding: the analytic
  // backend of the planning scene rejects it as FCL's planning scene does.
  Params padded;
  padded.collision_margin = 0.003;
  const Eigen::Vector2d roll(0.72, 0.05);
  const Scene true_scene(Params{}, Layout{true, roll});
  const Scene planning(padded, Layout{true, roll});
  const CapsuleScene true_capsule(true_scene), planning_capsule(planning);
  Eigen::Matrix3d down;
  down << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  const Joints seed = (Joints() << -0.5, 0.0, -1.6, 1.45, 1.6, 1.6, 0.0).finished();
  const double z = Params{}.table_top + 0.05;
  int padded_only = 0;
  for (double dy = 0.0; dy < 0.12; dy += 0.0005) {
    const IkResult r =
        true_scene.arm().solve(IkTarget{{0.72, 0.05 + 0.06 + 0.012 + dy, z}, down, true}, seed);
    const bool t = true_capsule.inContact(r.q), p = planning_capsule.inContact(r.q);
    EXPECT_EQ(t, true_scene.firstContact(r.q).has_value()) << dy;
    EXPECT_EQ(p, planning.firstContact(r.q).has_value()) << dy;
    padded_only += p && !t;
  }
  EXPECT_GT(padded_only, 0);
}

// A family that has no analytic kernel keeps the reference and names itself when asked for one.
class PlainScenario : public core::Scenario {
 public:
  std::string family() const override { return "plain"; }
  long seed() const override { return 0; }
  const core::Environment& environment() const override { return world_; }
  core::Vec start() const override { return core::Vec::Constant(2, 0.5); }
  core::Landmarks landmarks() const override { return core::Landmarks::Zero(2, 1); }
  void advance(const core::Vec&, int, int, double) override {}
  bool landmarksMoved() const override { return false; }
  core::Verdict judge(const core::ExecutedTrace&) const override { return {true, ""}; }
  double traceResolution() const override { return 0.01; }

 private:
  plane::PlaneWorld world_;
};

TEST(CollisionBackend, AFamilyWithoutAnAnalyticKernelKeepsTheReferenceAndSaysSo) {
  const PlainScenario sc;
  EXPECT_EQ(&sc.planningEnvironment(core::CollisionBackend::kReference), &sc.environment());
  try {
    sc.planningEnvironment(core::CollisionBackend::kAnalytic);
    ADD_FAILURE() << "no exception";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "plain: no analytic collision backend");
  }
}

}  // namespace
}  // namespace strm::environments::baxter
