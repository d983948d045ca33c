// Rotations about the three body axes and their composition into (and decomposition from)
// Euler-angle sequences: the one piece of angle arithmetic the humanoid, the BVH reader and the
// converter share. Conventions: right-handed, angles in radians, a sequence (a0, a1, a2) means
// R = R_a0(t0) * R_a1(t1) * R_a2(t2), so a vector in the child frame is turned about a2 first
// (intrinsic a0, then a1', then a2'').
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fba::body {

enum class Axis : uint8_t { kX = 0, kY = 1, kZ = 2 };
char AxisLetter(Axis axis);  // 'X', 'Y', 'Z'
inline Eigen::Vector3d AxisVector(Axis axis) { return Eigen::Vector3d::Unit(static_cast<int>(axis)); }

Eigen::Matrix3d AxisRotation(Axis axis, double radians);

// R = R_axes[0](angles[0]) * R_axes[1](angles[1]) * ... for 0..3 axes.
Eigen::Matrix3d ComposeEuler(std::span<const Axis> axes, std::span<const double> radians);

// The angles (t0, t1, t2) with R = R_a0(t0) * R_a1(t1) * R_a2(t2) for a sequence of three
// distinct axes: t1 in [-pi/2, pi/2], t0 and t2 in (-pi, pi]; at the singularity (t1 = +-pi/2)
// t2 is 0 and t0 takes the whole turn about the aligned axes. Exact up to rounding.
std::array<double, 3> DecomposeEuler(const Eigen::Matrix3d& R, const std::array<Axis, 3>& sequence);

// A sequence of 1..3 distinct axes completed to three: the missing axes follow in x, y, z order.
std::array<Axis, 3> CompleteSequence(std::span<const Axis> axes);

// The rotation angle of R in [0, pi] (how far apart two orientations are: AngleOf(A^T B)).
double AngleOf(const Eigen::Matrix3d& R);

// The smallest rotation that turns unit direction `from` onto `to` (identity if either is zero).
Eigen::Matrix3d RotationBetween(const Eigen::Vector3d& from, const Eigen::Vector3d& to);

inline constexpr double kPi = 3.14159265358979323846;
inline double Degrees(double radians) { return radians * (180.0 / kPi); }
inline double Radians(double degrees) { return degrees * (kPi / 180.0); }

}  // namespace fba::body
