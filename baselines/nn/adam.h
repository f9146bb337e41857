// Adam (Kingma and Ba) and AdamW (Loshchilov and Hutter: weight decay applied to the parameters directly, not
// through the gradient), with PyTorch's defaults and update order, over a flat parameter vector.
#pragma once

#include "baselines/nn/parameters.h"

namespace safegym::baselines::nn {

struct AdamSettings {
  double learning_rate = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
  double weight_decay = 0.0;  // 0 = Adam; > 0 = AdamW's decoupled decay
};

template <typename T>
class Adam {
 public:
  Adam(Eigen::Index size, AdamSettings settings);

  // One step on parameters.values from parameters.gradients.
  void step(Parameters<T>& parameters);
  void set_learning_rate(double learning_rate) { settings_.learning_rate = learning_rate; }
  double learning_rate() const { return settings_.learning_rate; }

  void serialize(harness::StateArchive& archive);

 private:
  AdamSettings settings_;
  Vector<T> first_moment_;
  Vector<T> second_moment_;
  long long steps_ = 0;
};

extern template class Adam<float>;
extern template class Adam<double>;

}  // namespace safegym::baselines::nn
