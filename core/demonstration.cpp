#include "core/demonstration.hpp"

#include "core/json_io.hpp"

namespace strm::core {

using json_io::Json;

void DemoSet::validate(const std::string& where, int min_frames) const {
  features.validate(where + ": features");
  if (!(dt > 0.0)) throw InputError(where + ": dt must be a positive number");
  if (demos.size() < 2)
    throw InputError(where + ": need at least two demonstrations, got " +
                     std::to_string(demos.size()));
  const int d = features.config_dim, k = features.point_dim;
  for (std::size_t i = 0; i < demos.size(); ++i) {
    const Demonstration& demo = demos[i];
    const std::string at = where + ": demonstrations[" + std::to_string(i) + "]";
    if (demo.configurations.rows() != d)
      throw InputError(at + ".configurations: expected " + std::to_string(d) +
                       " numbers per frame");
    if (demo.frames() < min_frames)
      throw InputError(at + ": has " + std::to_string(demo.frames()) + " frames, need at least " +
                       std::to_string(min_frames));
    if (demo.points.rows() != k || demo.points.cols() != demo.configurations.cols())
      throw InputError(at + ".points: expected one " + std::to_string(k) + "-vector per frame");
    if (demo.landmarks.rows() != k || demo.landmarks.cols() < features.landmarksRequired())
      throw InputError(at + ".landmarks: expected at least " +
                       std::to_string(features.landmarksRequired()) + " landmarks of dimension " +
                       std::to_string(k));
    if (!demo.configurations.allFinite() || !demo.points.allFinite() || !demo.landmarks.allFinite())
      throw InputError(at + ": contains a non-finite number");
    // A demonstration that never moves has no path length, so no spatial weight and no task.
    if (demo.frames() > 0 &&
        (demo.configurations.colwise() - demo.configurations.col(0)).cwiseAbs().maxCoeff() == 0.0)
      throw InputError(at + ": never moves (every frame has the same configuration)");
  }
}

double meanTaskPointSpeed(const DemoSet& set) {
  if (!(set.dt > 0.0) || set.demos.empty())
    throw InputError("demonstrations: the mean task-point speed needs dt > 0 and a demonstration");
  double total = 0.0;
  for (const Demonstration& d : set.demos) {
    if (d.points.cols() < 2)
      throw InputError(
          "demonstrations: the mean task-point speed needs two frames a demonstration");
    double length = 0.0;
    for (Eigen::Index t = 1; t < d.points.cols(); ++t)
      length += (d.points.col(t) - d.points.col(t - 1)).norm();
    total += length / (static_cast<double>(d.points.cols() - 1) * set.dt);
  }
  return total / static_cast<double>(set.demos.size());
}

Mat DemoSet::featureMatrix(std::size_t i) const {
  const Demonstration& demo = demos.at(i);
  Mat f(features.dim(), demo.frames());
  for (int t = 0; t < demo.frames(); ++t)
    f.col(t) = features.phi(demo.configurations.col(t), demo.points.col(t), demo.landmarks);
  return f;
}

DemoSet parseDemoSet(const std::string& text, const std::string& where,
                     const PointFunction& point_fn) {
  using namespace json_io;
  const Json j = parse(text, where);
  if (!j.is_object()) throw InputError(where + ": expected a JSON object");
  const Json& fmt = field(j, "format", where);
  if (!fmt.is_string() || fmt.get<std::string>() != "strm-demos")
    throw InputError(where + ": field 'format' must be \"strm-demos\"");
  if (integer(field(j, "version", where), where + ": version", 0, 1000000) != 1)
    throw InputError(where + ": unsupported version (this build reads version 1)");
  DemoSet set;
  const Json& robot = field(j, "robot", where);
  if (!robot.is_string()) throw InputError(where + ": field 'robot' must be a string");
  set.robot = robot.get<std::string>();
  set.dt = number(field(j, "dt", where), where + ": dt");
  set.features.config_dim = static_cast<int>(integer(
      field(j, "config_dim", where), where + ": config_dim", 1, FeatureSpec::kMaxDimension));
  set.features.point_dim = static_cast<int>(
      integer(field(j, "point_dim", where), where + ": point_dim", 1, FeatureSpec::kMaxDimension));
  const Json& feats = field(j, "features", where);
  const Json& use_config = field(feats, "config", where + ": features");
  if (!use_config.is_boolean()) throw InputError(where + ": features.config must be true or false");
  set.features.use_config = use_config.get<bool>();
  const Json& lms = field(feats, "landmarks", where + ": features");
  if (!lms.is_array()) throw InputError(where + ": features.landmarks must be an array");
  for (std::size_t i = 0; i < lms.size(); ++i)
    set.features.landmarks.push_back(
        static_cast<int>(integer(lms[i], where + ": features.landmarks[" + std::to_string(i) + "]",
                                 0, FeatureSpec::kMaxDimension)));
  set.features.validate(where + ": features");
  if (auto it = j.find("landmark_names"); it != j.end()) {
    if (!it->is_array()) throw InputError(where + ": landmark_names must be an array of strings");
    for (const Json& n : *it) {
      if (!n.is_string()) throw InputError(where + ": landmark_names must be an array of strings");
      set.landmark_names.push_back(n.get<std::string>());
    }
  }
  const int d = set.features.config_dim, k = set.features.point_dim;
  const Json& demos = field(j, "demonstrations", where);
  if (!demos.is_array()) throw InputError(where + ": demonstrations must be an array");
  for (std::size_t i = 0; i < demos.size(); ++i) {
    const std::string at = where + ": demonstrations[" + std::to_string(i) + "]";
    Demonstration demo;
    demo.configurations = columns(field(demos[i], "configurations", at), at + ".configurations", d);
    demo.landmarks = columns(field(demos[i], "landmarks", at), at + ".landmarks", k);
    if (auto it = demos[i].find("points"); it != demos[i].end()) {
      demo.points = columns(*it, at + ".points", k, demo.frames());
    } else if (point_fn) {
      demo.points.resize(k, demo.frames());
      for (int t = 0; t < demo.frames(); ++t) {
        const Vec p = point_fn(demo.configurations.col(t));
        if (p.size() != k) throw InputError(at + ": robot's task point has the wrong dimension");
        demo.points.col(t) = p;
      }
    } else {
      throw InputError(at + ": missing field 'points' (and robot '" + set.robot +
                       "' has no known task point function)");
    }
    set.demos.push_back(std::move(demo));
  }
  set.validate(where);
  return set;
}

DemoSet loadDemoSet(const std::string& path, const PointFunction& point_fn) {
  return parseDemoSet(json_io::readFile(path), path, point_fn);
}

std::string demoSetToJson(const DemoSet& set) {
  using namespace json_io;
  Json j;
  j["format"] = "strm-demos";
  j["version"] = 1;
  j["robot"] = set.robot;
  j["dt"] = set.dt;
  j["config_dim"] = set.features.config_dim;
  j["point_dim"] = set.features.point_dim;
  j["features"] = {{"config", set.features.use_config}, {"landmarks", set.features.landmarks}};
  if (!set.landmark_names.empty()) j["landmark_names"] = set.landmark_names;
  Json demos = Json::array();
  for (const Demonstration& demo : set.demos)
    demos.push_back({{"landmarks", columnsToJson(demo.landmarks)},
                     {"configurations", columnsToJson(demo.configurations)},
                     {"points", columnsToJson(demo.points)}});
  j["demonstrations"] = std::move(demos);
  return j.dump(1);
}

void saveDemoSet(const DemoSet& set, const std::string& path) {
  json_io::writeFile(path, demoSetToJson(set));
}

}  // namespace strm::core
