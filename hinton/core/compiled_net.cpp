#include "hinton/core/compiled_net.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "hinton/core/validate.hpp"

namespace hinton {
namespace {

int role_rank(Role role) { return role == Role::Input ? 0 : role == Role::Hidden ? 1 : 2; }

[[noreturn]] void throw_invalid(const std::vector<std::string>& errors) {
  std::string message =
      "invalid network (" + std::to_string(errors.size()) + " problem" + (errors.size() == 1 ? "" : "s") + "):";
  for (const auto& e : errors) message += "\n  " + e;
  throw std::invalid_argument(message);
}

}  // namespace

std::optional<std::size_t> CompiledNet::position_of(std::uint32_t id) const {
  // positions_by_id_ is sorted by id: binary search keeps the lookup allocation-free.
  const auto it = std::lower_bound(positions_by_id_.begin(), positions_by_id_.end(), id,
                                   [this](std::size_t p, std::uint32_t v) { return neuron_id_[p] < v; });
  if (it == positions_by_id_.end() || neuron_id_[*it] != id) return std::nullopt;
  return *it;
}

Representation choose_representation(std::size_t n_neuron, std::size_t n_non_input, std::size_t n_synapse) {
  const double cells = static_cast<double>(n_neuron) * static_cast<double>(n_non_input);
  if (cells == 0) return Representation::Dense;  // nothing to multiply
  const double density = static_cast<double>(n_synapse) / cells;
  return density <= kSparseMaxDensity ? Representation::Sparse : Representation::Dense;
}

CompiledNet compile(const NetSpec& spec, const CompileOptions& options) {
  if (const auto errors = validation_errors(spec); !errors.empty()) throw_invalid(errors);

  // Spec positions ordered by (role group, id): that order is the dense layout.
  std::vector<std::size_t> order(spec.neurons.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Neuron& x = spec.neurons[a];
    const Neuron& y = spec.neurons[b];
    const int rx = role_rank(x.role), ry = role_rank(y.role);
    return rx != ry ? rx < ry : x.id < y.id;
  });

  CompiledNet net;
  const std::size_t n = order.size();
  net.neuron_id_.reserve(n);
  net.neuron_role_.reserve(n);
  net.neuron_name_.reserve(n);
  for (std::size_t p : order) {
    const Neuron& neuron = spec.neurons[p];
    net.neuron_id_.push_back(neuron.id);
    net.neuron_role_.push_back(neuron.role);
    net.neuron_name_.push_back(neuron.name);
    if (neuron.role == Role::Input) ++net.n_input_;
    if (neuron.role == Role::Hidden) ++net.n_hidden_;
    if (neuron.role == Role::Output) ++net.n_output_;
  }
  net.positions_by_id_.resize(n);
  std::iota(net.positions_by_id_.begin(), net.positions_by_id_.end(), std::size_t{0});
  std::sort(net.positions_by_id_.begin(), net.positions_by_id_.end(),
            [&](std::size_t a, std::size_t b) { return net.neuron_id_[a] < net.neuron_id_[b]; });

  const std::size_t rows = net.n_non_input();
  net.bias_.resize(static_cast<Eigen::Index>(rows));
  for (std::size_t r = 0; r < rows; ++r) {
    net.bias_[static_cast<Eigen::Index>(r)] = spec.neurons[order[net.n_input_ + r]].bias;
  }

  std::vector<Eigen::Triplet<double, int>> triplets;
  triplets.reserve(spec.synapses.size());
  for (const Synapse& s : spec.synapses) {
    const auto row = *net.position_of(s.target) - net.n_input_;  // validated: exists, not an input
    const auto col = *net.position_of(s.source);
    triplets.emplace_back(static_cast<int>(row), static_cast<int>(col), s.weight);
  }
  net.n_synapse_ = triplets.size();
  const double cells = static_cast<double>(rows) * static_cast<double>(n);
  net.density_ = cells > 0 ? static_cast<double>(net.n_synapse_) / cells : 0.0;

  net.representation_ = options.representation == Representation::Auto ? choose_representation(n, rows, net.n_synapse_)
                                                                       : options.representation;
  const auto r = static_cast<Eigen::Index>(rows), c = static_cast<Eigen::Index>(n);
  if (net.representation_ == Representation::Sparse) {
    net.sparse_weights_.resize(r, c);
    net.sparse_weights_.setFromTriplets(triplets.begin(), triplets.end());
    net.sparse_weights_.makeCompressed();
  } else {
    net.dense_weights_ = DenseWeights::Zero(r, c);
    for (const auto& t : triplets) net.dense_weights_(t.row(), t.col()) = t.value();
  }
  return net;
}

}  // namespace hinton
