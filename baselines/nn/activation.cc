#include "baselines/nn/activation.h"

#include <stdexcept>

namespace safegym::baselines::nn {

Activation parse_activation(const std::string& name) {
  if (name == "tanh") return Activation::Tanh;
  if (name == "relu") return Activation::Relu;
  throw std::invalid_argument("activation: unknown '" + name + "', expected tanh or relu");
}

}  // namespace safegym::baselines::nn
