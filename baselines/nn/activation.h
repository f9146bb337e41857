// Hidden-layer nonlinearities, chosen by name in the configs ("tanh", "relu").
#pragma once

#include <string>

namespace safegym::baselines::nn {

enum class Activation { Tanh, Relu };

// Throws std::invalid_argument naming the valid names.
Activation parse_activation(const std::string& name);

}  // namespace safegym::baselines::nn
