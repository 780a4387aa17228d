#include "takt/sim/discrete_lti.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cassert>
#include <unsupported/Eigen/MatrixFunctions>

namespace takt {

DiscreteLti::DiscreteLti(std::span<const double> m, int states, int inputs, double dt)
    : n_(states), m_(inputs) {
  const int size = states + inputs;
  assert(m.size() == size_t(size * size));
  const Eigen::MatrixXd e =
      (Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(m.data(),
                                                                                                size, size) *
       dt)
          .exp();
  phi_.resize(size_t(n_ * n_));
  gamma_.resize(size_t(n_ * m_));
  for (int r = 0; r < n_; ++r) {
    for (int c = 0; c < n_; ++c) phi_[size_t(r * n_ + c)] = e(r, c);
    for (int c = 0; c < m_; ++c) gamma_[size_t(r * m_ + c)] = e(r, n_ + c);
  }
  state_.assign(size_t(n_), 0.0);
  next_.assign(size_t(n_), 0.0);
}

std::span<const double> DiscreteLti::step(std::span<const double> inputs) {
  for (int r = 0; r < n_; ++r) {
    double s = 0.0;
    for (int c = 0; c < m_; ++c) s += gamma_[size_t(r * m_ + c)] * inputs[size_t(c)];
    for (int c = 0; c < n_; ++c) s += phi_[size_t(r * n_ + c)] * state_[size_t(c)];
    next_[size_t(r)] = s;
  }
  std::swap(state_, next_);
  return state_;
}

void DiscreteLti::reset() {
  std::fill(state_.begin(), state_.end(), 0.0);
}

}  // namespace takt
