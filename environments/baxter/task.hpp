#pragma once
// Geometry of the powder-transfer task shared by the demonstrator, the scenarios and the checker.
//
// The spoon is modelled as a ladle: a straight shaft along the hand's z axis whose cup, at the
// tip, opens opposite to the shaft. With the shaft pointing straight down the cup faces up and
// holds the powder ("level"); the spoon's tilt is the angle between the shaft and straight down.
// Tipping the shaft by more than Params::dump_tilt_deg pours the powder out.
#include <Eigen/Geometry>

#include "core/types.hpp"
#include "environments/baxter/kinematics.hpp"
#include "environments/baxter/params.hpp"

namespace strm::environments::baxter {

/// Tilt of the spoon (rad, 0..pi): angle between the tip's z axis and straight down.
double spoonTilt(const Eigen::Isometry3d& tip);

/// A tool rotation whose z axis is tilted by `tilt` (rad) from straight down towards the
/// horizontal direction at yaw `lean_yaw` (rad, about base z; 0 = forward, +x): z = sin(tilt) d -
/// cos(tilt) e_z. Only the z axis is meant to matter (IK with free yaw).
Eigen::Matrix3d toolRotation(double tilt, double lean_yaw);

/// The IK seed of the task: upper arm level and rolled, elbow low and out of the lamp shade's way.
Joints taskSeed();

/// The start configuration of every demonstration and scenario: the spoon level, its tip 0.12 m
/// above the bucket's rim, 5 cm behind and 5 cm left of the bucket's centre. Collision-free in the
/// fixed scene.
Joints readyConfiguration(const Params& params, const Arm& arm);

/// The landmark of the task: the bowl centre at its rim height (k = 3).
Eigen::Vector3d bowlLandmark(const Params& params, const Eigen::Vector2d& bowl_xy);

/// True when the spoon tip is inside the bucket: horizontally within the inner radius less the
/// spoon's radius, and at least Params::scoop_depth below the rim (above the table top).
bool tipInsideBucket(const Params& params, const Eigen::Vector3d& tip);

/// Horizontal distance (m) from the tip to the bowl's centre.
double horizontalDistance(const Eigen::Vector3d& tip, const Eigen::Vector2d& bowl_xy);

/// Random bowl centre in the permissible region.
Eigen::Vector2d sampleRegion(const Params& params, core::Rng& rng);

}  // namespace strm::environments::baxter
