#pragma once
// CompiledNet: the immutable runtime form of a NetSpec (the model of the model/data split; the
// mutable data is NetState). Neurons live at dense positions: INPUT neurons first, then HIDDEN,
// then OUTPUT, each group in ascending id order. Row r of the weight matrix belongs to the
// non-input neuron at position n_input + r; column c is the presynaptic neuron at position c.
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hinton/core/net_spec.hpp"

namespace hinton {

// How the synaptic weight matrix is stored; Auto picks by density (see kSparseMaxDensity).
enum class Representation : std::uint8_t { Auto, Dense, Sparse };

// Auto uses the sparse (CSR) matrix when nnz / (n_non_input * n_neuron) is at most this.
// bench_net_step (docs/network.md): sparse is 1.1-3.5x faster from 20 to 500 neurons at 2-20 %
// density; dense wins at 30 % (100 neurons) and 40 % (500 neurons).
inline constexpr double kSparseMaxDensity = 0.25;

struct CompileOptions {
  Representation representation = Representation::Auto;
};

using DenseWeights = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using SparseWeights = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

class CompiledNet {
 public:
  std::size_t n_neuron() const { return neuron_id_.size(); }
  std::size_t n_input() const { return n_input_; }
  std::size_t n_hidden() const { return n_hidden_; }
  std::size_t n_output() const { return n_output_; }
  std::size_t n_non_input() const { return n_neuron() - n_input_; }
  std::size_t n_synapse() const { return n_synapse_; }
  // Dense positions of the groups: inputs [0, n_input), hidden [hidden_begin, output_begin),
  // outputs [output_begin, n_neuron).
  std::size_t hidden_begin() const { return n_input_; }
  std::size_t output_begin() const { return n_input_ + n_hidden_; }

  // Either Dense or Sparse, never Auto.
  Representation representation() const { return representation_; }
  // nnz / (n_non_input * n_neuron); 0 for a net without non-input neurons.
  double density() const { return density_; }

  std::uint32_t id_at(std::size_t position) const { return neuron_id_[position]; }
  Role role_at(std::size_t position) const { return neuron_role_[position]; }
  const std::string& name_at(std::size_t position) const { return neuron_name_[position]; }
  // Dense position of neuron `id`, nullopt if there is none.
  std::optional<std::size_t> position_of(std::uint32_t id) const;
  // Dense positions in ascending id order (the column order of `hinton run-net`).
  const std::vector<std::size_t>& positions_by_id() const { return positions_by_id_; }

  // theta of the non-input neurons, (n_non_input).
  const Eigen::VectorXd& bias() const { return bias_; }
  // w[target row, source column], (n_non_input x n_neuron); only the one of representation().
  const DenseWeights& dense_weights() const { return dense_weights_; }
  const SparseWeights& sparse_weights() const { return sparse_weights_; }

 private:
  friend CompiledNet compile(const NetSpec& spec, const CompileOptions& options);
  CompiledNet() = default;

  std::size_t n_input_ = 0;
  std::size_t n_hidden_ = 0;
  std::size_t n_output_ = 0;
  std::size_t n_synapse_ = 0;
  Representation representation_ = Representation::Dense;
  double density_ = 0.0;
  std::vector<std::uint32_t> neuron_id_;      // (n_neuron) position -> id
  std::vector<Role> neuron_role_;             // (n_neuron)
  std::vector<std::string> neuron_name_;      // (n_neuron) channel name ("" allowed for hidden)
  std::vector<std::size_t> positions_by_id_;  // (n_neuron) positions, ascending id
  Eigen::VectorXd bias_;
  DenseWeights dense_weights_;
  SparseWeights sparse_weights_;
};

// Builds the runtime network. Throws std::invalid_argument listing every validation_errors()
// message (one per line) if the spec is invalid.
CompiledNet compile(const NetSpec& spec, const CompileOptions& options = {});

// The representation Auto resolves to for a net of this shape (Dense if there is no weight).
Representation choose_representation(std::size_t n_neuron, std::size_t n_non_input, std::size_t n_synapse);

}  // namespace hinton
