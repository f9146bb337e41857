// safegym::VectorEnv forwards every call to its VectorEnvImpl (core/vector_env_impl.h), which owns the envs, the
// batch buffers and the worker pool.
#include <safegym/vector_env.h>

#include "core/vector_env_impl.h"

namespace safegym {

VectorEnv::VectorEnv(const std::string& id, int num_envs, VectorEnvOptions options)
    : impl_(std::make_unique<VectorEnvImpl>(id, num_envs, std::move(options))) {}
VectorEnv::~VectorEnv() = default;
VectorEnv::VectorEnv(VectorEnv&&) noexcept = default;
VectorEnv& VectorEnv::operator=(VectorEnv&&) noexcept = default;

VectorStep VectorEnv::reset() { return impl_->reset(); }
VectorStep VectorEnv::reset(std::span<const std::uint64_t> seeds) { return impl_->reset(seeds); }
std::span<const double> VectorEnv::reset_one(int env_id, std::uint64_t seed) { return impl_->reset_one(env_id, seed); }
Env& VectorEnv::env(int env_id) { return impl_->env(env_id); }
VectorStep VectorEnv::step(std::span<const double> actions) { return impl_->step(actions); }
void VectorEnv::send(std::span<const double> actions, std::span<const int> env_ids) { impl_->send(actions, env_ids); }
VectorStep VectorEnv::recv() { return impl_->recv(); }

int VectorEnv::num_envs() const { return impl_->num_envs(); }
int VectorEnv::num_threads() const { return impl_->num_threads(); }
int VectorEnv::batch_size() const { return impl_->batch_size(); }
AutoresetMode VectorEnv::autoreset_mode() const { return impl_->autoreset_mode(); }
const EnvSpec& VectorEnv::spec() const { return impl_->spec(); }
const Space& VectorEnv::observation_space() const { return impl_->observation_space(); }
std::size_t VectorEnv::obs_bytes_dim() const { return impl_->obs_bytes_dim(); }
const ObsParts& VectorEnv::observation_parts() const { return impl_->observation_parts(); }
const Space& VectorEnv::action_space() const { return impl_->action_space(); }
std::span<const ObsSlice> VectorEnv::observation_layout() const { return impl_->observation_layout(); }
const std::vector<std::string>& VectorEnv::info_names() const { return impl_->info_names(); }
std::size_t VectorEnv::obs_dim() const { return impl_->obs_dim(); }
std::size_t VectorEnv::act_dim() const { return impl_->act_dim(); }
std::size_t VectorEnv::info_dim() const { return impl_->info_dim(); }

}  // namespace safegym
