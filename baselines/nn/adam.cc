#include "baselines/nn/adam.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace safegym::baselines::nn {

template <typename T>
Adam<T>::Adam(Eigen::Index size, AdamSettings settings)
    : settings_(settings), first_moment_(Vector<T>::Zero(size)), second_moment_(Vector<T>::Zero(size)) {}

template <typename T>
void Adam<T>::step(Parameters<T>& parameters) {
  if (parameters.size() != first_moment_.size()) {
    throw std::invalid_argument("adam: " + std::to_string(parameters.size()) + " parameters, optimizer built for " +
                                std::to_string(first_moment_.size()));
  }
  ++steps_;
  const T lr = static_cast<T>(settings_.learning_rate);
  const T beta1 = static_cast<T>(settings_.beta1);
  const T beta2 = static_cast<T>(settings_.beta2);
  if (settings_.weight_decay > 0) parameters.values *= T(1) - lr * static_cast<T>(settings_.weight_decay);
  first_moment_ = beta1 * first_moment_ + (T(1) - beta1) * parameters.gradients;
  second_moment_ = beta2 * second_moment_ + (T(1) - beta2) * parameters.gradients.array().square().matrix();
  const T first_correction = T(1) - static_cast<T>(std::pow(settings_.beta1, static_cast<double>(steps_)));
  const T second_correction = T(1) - static_cast<T>(std::pow(settings_.beta2, static_cast<double>(steps_)));
  const T step_size = lr / first_correction;
  parameters.values.array() -= step_size * first_moment_.array() /
                               ((second_moment_.array() / second_correction).sqrt() + static_cast<T>(settings_.epsilon));
}

template <typename T>
void Adam<T>::serialize(harness::StateArchive& archive) {
  archive.section("adam");
  archive.f64(settings_.learning_rate);
  archive.integer(steps_);
  serialize_values(archive, first_moment_, "adam first moment");
  serialize_values(archive, second_moment_, "adam second moment");
}

template class Adam<float>;
template class Adam<double>;

}  // namespace safegym::baselines::nn
