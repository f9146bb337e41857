// A multilayer perceptron with a hand-written backward pass and a forward-mode derivative (for Fisher-vector
// products). It owns no storage: its weights are a slice of a model's flat Parameters, starting at `offset`, so one
// model may hold several networks and a log-std vector in one vector.
//
// Layer l maps a_l (in x batch) to z_l = W_l a_l + b_l; hidden layers apply the activation, the last is linear.
// In the flat vector each layer is W_l (column-major, out x in) followed by b_l.
#pragma once

#include <vector>

#include <safegym/safegym.h>

#include "baselines/nn/activation.h"
#include "baselines/nn/eigen_types.h"

namespace safegym::baselines::nn {

// {input, hidden..., output}: the layer sizes of a network with the given hidden layers.
std::vector<int> mlp_sizes(int input_size, const std::vector<int>& hidden_sizes, int output_size);

template <typename T>
class Mlp {
 public:
  // What forward() keeps for backward() and jvp(): the input and each layer's output.
  struct Cache {
    std::vector<Matrix<T>> activations;  // a_0 (the input) ... a_L (the output)
  };

  // sizes = {input, hidden..., output}; at least input and output.
  Mlp(std::vector<int> sizes, Activation activation, Eigen::Index offset = 0);

  Eigen::Index parameter_count() const { return parameter_count_; }
  int input_size() const { return sizes_.front(); }
  int output_size() const { return sizes_.back(); }

  // Orthogonal weights (gain sqrt(2) for hidden layers, `output_gain` for the last) and zero biases: the usual
  // initialisation of PPO implementations, drawn from `rng` so a seed fixes the network.
  void initialize(Vector<T>& values, Rng& rng, double output_gain) const;

  // Returns the output (output_size x batch), which lives in the cache.
  const Matrix<T>& forward(const Vector<T>& values, const Matrix<T>& input, Cache& cache) const;
  // Adds dLoss/dparameters to `gradients` given dLoss/doutput; writes dLoss/dinput if `input_gradient` is set.
  void backward(const Vector<T>& values, const Cache& cache, const Matrix<T>& output_gradient, Vector<T>& gradients,
                Matrix<T>* input_gradient = nullptr) const;
  // dLoss/dinput alone (no parameter gradients): what an actor needs from a critic, dQ/daction.
  Matrix<T> input_gradient(const Vector<T>& values, const Cache& cache, const Matrix<T>& output_gradient) const;
  // The derivative of the output along a direction in parameter space (the whole flat vector; this network reads
  // its own slice): J v, at the point of the last forward() into `cache`.
  Matrix<T> jvp(const Vector<T>& values, const Cache& cache, const Vector<T>& direction) const;

  // Sum of squared weights (biases excluded) and its gradient, for an L2 penalty.
  T weight_square_sum(const Vector<T>& values) const;
  void add_weight_decay_gradient(const Vector<T>& values, T coefficient, Vector<T>& gradients) const;

 private:
  void backpropagate(const Vector<T>& values, const Cache& cache, const Matrix<T>& output_gradient,
                     Vector<T>* gradients, Matrix<T>* input_gradient) const;
  int layer_count() const { return static_cast<int>(sizes_.size()) - 1; }
  Eigen::Index weight_offset(int layer) const { return layer_offsets_[layer]; }
  Eigen::Index bias_offset(int layer) const { return layer_offsets_[layer] + sizes_[layer + 1] * sizes_[layer]; }
  Eigen::Map<const Matrix<T>> weights(const Vector<T>& values, int layer) const;
  Eigen::Map<const Vector<T>> bias(const Vector<T>& values, int layer) const;

  std::vector<int> sizes_;
  Activation activation_;
  Eigen::Index offset_;
  std::vector<Eigen::Index> layer_offsets_;
  Eigen::Index parameter_count_ = 0;
};

extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace safegym::baselines::nn
