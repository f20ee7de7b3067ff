// The Kalman steps shared by the ball, own-robot and opponent filters (paper, section 2.2.1).
// Each object's Kalman-Bucy filter is discretised per camera frame: the continuous model is
// integrated exactly (or at the physics tick) from one frame's capture time to the next, and
// its white-acceleration noise is integrated over the same interval. The measurement is always
// the first M state components (positions, and the heading for own robots), so H = [I 0] and
// the update works on blocks of P. Fixed-size Eigen types only: no allocation per update.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

namespace stp::tracking {

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;
template <int N>
using Mat = Eigen::Matrix<double, N, N>;

// Adds the noise of a white acceleration of spectral density q (units^2/s^3) acting on the
// position component `pos` through the velocity component `vel` over dt seconds.
template <int N>
void add_white_accel_noise(Mat<N>& P, int pos, int vel, double q, double dt_s) {
  const double dt2 = dt_s * dt_s;
  P(pos, pos) += q * dt2 * dt_s / 3.0;
  P(pos, vel) += q * dt2 / 2.0;
  P(vel, pos) += q * dt2 / 2.0;
  P(vel, vel) += q * dt_s;
}

// Covariance through a constant-velocity step: the first N/2 components are integrated from
// the second N/2 over dt (F = [I dt*I; 0 I]), written out on blocks.
template <int N>
void propagate_constant_velocity(Mat<N>& P, double dt_s) {
  constexpr int H = N / 2;
  const Mat<H> pp = P.template topLeftCorner<H, H>();
  const Mat<H> pv = P.template topRightCorner<H, H>();
  const Mat<H> vv = P.template bottomRightCorner<H, H>();
  const Mat<H> new_pv = pv + dt_s * vv;
  P.template topLeftCorner<H, H>() = pp + dt_s * (pv + pv.transpose()) + dt_s * dt_s * vv;
  P.template topRightCorner<H, H>() = new_pv;
  P.template bottomLeftCorner<H, H>() = new_pv.transpose();
}

template <int M>
struct Innovation {
  Vec<M> y;             // measurement minus prediction (angles already wrapped)
  Mat<M> s_inv;         // inverse of the innovation covariance
  double mahalanobis2;  // y' S^-1 y, for gating
};

// The innovation of a measurement of the first M components with noise covariance R.
template <int N, int M>
Innovation<M> innovation(const Mat<N>& P, const Vec<M>& y, const Mat<M>& R) {
  const Mat<M> S = P.template topLeftCorner<M, M>() + R;
  const Mat<M> s_inv = S.inverse();  // closed form for M <= 4
  return {y, s_inv, y.dot(s_inv * y)};
}

// The Kalman update with that innovation; P is kept symmetric against rounding.
template <int N, int M>
void correct(Vec<N>& x, Mat<N>& P, const Innovation<M>& inn) {
  const Eigen::Matrix<double, N, M> K = P.template leftCols<M>() * inn.s_inv;
  x += K * inn.y;
  const Mat<N> KHP = K * P.template topRows<M>();
  P -= KHP;
  P = 0.5 * (P + P.transpose()).eval();
}

}  // namespace stp::tracking
