#include "kicker/env/world/ball_filter.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>  // inverse() of the 2×2 innovation covariance

namespace kicker {

namespace {

using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;
using Mat2 = Eigen::Matrix2d;
using Mat42 = Eigen::Matrix<double, 4, 2>;

// a ball centre this close to a line (m) is on it: rounding, not motion
constexpr double kOnLine = 1e-9;

}  // namespace

BallFilterConfig BallFilterConfig::read(const JsonConfig::Node& node) {
  BallFilterConfig c;
  c.measurement_sigma = node.number("measurement_sigma", 1e-5, 0.1);
  c.accel_sigma = node.number("accel_sigma", 0.0, 1000.0);
  c.initial_speed_sigma = node.number("initial_speed_sigma", 1e-3, 100.0);
  c.gate_sigma = node.number("gate_sigma", 1.0, 100.0);
  c.surprises_to_reinit = node.integer("surprises_to_reinit", 1, 100);
  c.jump_distance = node.positive("jump_distance");
  c.max_coast = node.positive("max_coast");
  c.min_crossing_speed = node.positive("min_crossing_speed");
  return c;
}

BallFilter::BallFilter(const BallFilterConfig& config) : config_(config) {}

void BallFilter::reset() {
  x_.setZero();
  P_.setZero();
  time_ = 0;
  last_seen_ = 0;
  initialised_ = false;
  reinit_ = false;
  missed_ = 0;
  surprises_ = 0;
  fresh_ = false;
  last_measurement_.reset();
  last_measurement_time_ = 0;
}

void BallFilter::initialise(double time, Vec2 p) {
  const double r = config_.measurement_sigma * config_.measurement_sigma;
  const double v = config_.initial_speed_sigma * config_.initial_speed_sigma;
  x_ << p.x, p.y, 0, 0;
  P_ = Vec4(r, r, v, v).asDiagonal();
  time_ = time;
  last_seen_ = time;
  initialised_ = true;
  surprises_ = 0;
  fresh_ = true;
}

void BallFilter::initialise_from_two(double t0, Vec2 p0, double t1, Vec2 p1) {
  // x = p1, v = (p1 − p0)/Δ with independent noise r on p0 and p1:
  // var x = r, cov(x, v) = r/Δ, var v = 2r/Δ² (per axis)
  const double r = config_.measurement_sigma * config_.measurement_sigma;
  const double dt = t1 - t0;
  x_ << p1.x, p1.y, (p1.x - p0.x) / dt, (p1.y - p0.y) / dt;
  P_.setZero();
  for (int i = 0; i < 2; ++i) {
    P_(i, i) = r;
    P_(i, i + 2) = P_(i + 2, i) = r / dt;
    P_(i + 2, i + 2) = 2 * r / (dt * dt);
  }
  time_ = t1;
  last_seen_ = t1;
  initialised_ = true;
  surprises_ = 0;
  fresh_ = false;
}

void BallFilter::predict_to(double time) {
  const double dt = time - time_;
  if (dt <= 0) return;
  // constant velocity: x ← F x, P ← F P Fᵀ + Q, with Q from a piecewise
  // constant white acceleration of σ = accel_sigma over the interval
  Mat4 F = Mat4::Identity();
  F(0, 2) = F(1, 3) = dt;
  const double q = config_.accel_sigma * config_.accel_sigma;
  const double dt2 = dt * dt;
  Mat4 Q = Mat4::Zero();
  for (int i = 0; i < 2; ++i) {
    Q(i, i) = q * dt2 * dt2 / 4;
    Q(i, i + 2) = Q(i + 2, i) = q * dt2 * dt / 2;
    Q(i + 2, i + 2) = q * dt2;
  }
  x_ = F * x_;
  P_ = F * P_ * F.transpose() + Q;
  time_ = time;
}

void BallFilter::update(double time, std::optional<Vec2> measurement) {
  reinit_ = false;

  // a dropped frame: coast (never backwards in time)
  if (!measurement) {
    if (initialised_ && time > time_) predict_to(time);
    ++missed_;
    return;
  }

  // nothing to continue from: start over at the measurement
  if (!initialised_ || time - last_seen_ > config_.max_coast) {
    initialise(time, *measurement);
    reinit_ = true;
    missed_ = 0;
    last_measurement_ = measurement;
    last_measurement_time_ = time;
    return;
  }

  // a frame no newer than the estimate (repeated or out of order): ignore
  if (time <= time_) return;

  predict_to(time);
  missed_ = 0;

  // innovation ν = z − H x, its covariance S = H P Hᵀ + R, and its
  // normalised size d² = νᵀ S⁻¹ ν
  const Eigen::Vector2d z(measurement->x, measurement->y);
  const Eigen::Vector2d nu = z - x_.head<2>();
  const double r = config_.measurement_sigma * config_.measurement_sigma;
  const Mat2 S = P_.topLeftCorner<2, 2>() + r * Mat2::Identity();
  const Mat2 S_inv = S.inverse();
  const double d2 = nu.dot(S_inv * nu);
  const bool jump = nu.norm() > config_.jump_distance;
  const bool surprise = jump || d2 > config_.gate_sigma * config_.gate_sigma;

  if (!surprise) {
    // fuse: K = P Hᵀ S⁻¹; Joseph form keeps P symmetric positive definite
    const Mat42 K = P_.leftCols<2>() * S_inv;
    x_ += K * nu;
    Mat4 IKH = Mat4::Identity();
    IKH.leftCols<2>() -= K;
    P_ = IKH * P_ * IKH.transpose() + r * K * K.transpose();
    last_seen_ = time;
    surprises_ = 0;
    fresh_ = false;
  } else {
    // a surprise is not fused; re-initialise on a jump, on repeated
    // surprises, or when the track holds a single point (nothing to trust
    // more than the new measurement)
    const bool previous_surprising = surprises_ > 0 || fresh_;
    ++surprises_;
    if (jump || fresh_ || surprises_ >= config_.surprises_to_reinit) {
      // the previous measurement belongs to the new motion when it too
      // disagreed with the old track (or was the whole track)
      const double dt = time - last_measurement_time_;
      if (previous_surprising && last_measurement_ && dt > 0 && dt <= config_.max_coast)
        initialise_from_two(last_measurement_time_, *last_measurement_, time, *measurement);
      else
        initialise(time, *measurement);
      reinit_ = true;
    }
  }
  last_measurement_ = measurement;
  last_measurement_time_ = time;
}

bool BallFilter::valid() const {
  return initialised_ && time_ - last_seen_ <= config_.max_coast;
}

Vec2 BallFilter::position() const { return {x_(0), x_(1)}; }

Vec2 BallFilter::velocity() const { return {x_(2), x_(3)}; }

double BallFilter::speed() const { return x_.tail<2>().norm(); }

double BallFilter::position_sigma() const { return std::sqrt(std::max(P_(0, 0), P_(1, 1))); }

Vec2 BallFilter::predict(double t) const {
  const double dt = t - time_;
  return {x_(0) + x_(2) * dt, x_(1) + x_(3) * dt};
}

std::optional<double> BallFilter::time_to_x(double c) const {
  if (!valid()) return std::nullopt;
  const double dx = c - x_(0);
  if (std::abs(dx) <= kOnLine) return 0.0;
  const double vx = x_(2);
  if (std::abs(vx) < config_.min_crossing_speed || dx * vx < 0) return std::nullopt;
  return dx / vx;
}

}  // namespace kicker
