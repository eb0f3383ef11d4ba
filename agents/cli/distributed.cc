#include "distributed.h"

#include <cstdio>
#include <exception>

#ifdef KICKER_HAVE_MPI
#include "kicker/agents/training/mpi/mpi_evaluate.h"
#include "kicker/agents/training/mpi/mpi_round_envs.h"
#endif

namespace kicker::cli {

#ifdef KICKER_HAVE_MPI
namespace {

class MpiDistributed : public Distributed {
 public:
  explicit MpiDistributed(std::unique_ptr<MpiWorld> world) : world_(std::move(world)) {}
  int rank() const override { return world_->rank(); }
  int size() const override { return world_->size(); }
  std::unique_ptr<RoundEnvs> round_envs(const MdpEnvConfig& env, const TrainOptions& o) override {
    return std::make_unique<MpiRoundEnvs>(world_->world(), env, o);
  }
  void serve_round_envs(const MdpEnvConfig& env, const TrainOptions& o) override {
    try {
      kicker::serve_round_envs(world_->world(), env, o);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "kicker: rank %d: %s\n", rank(), e.what());
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
  }
  PlayStats evaluate(const MdpEnvConfig& env, const SelectorFactory& make, const EvalOptions& o,
                     const std::function<void(int)>& on_game) override {
    return evaluate_distributed(world_->world(), env, make, o, on_game);
  }

 private:
  std::unique_ptr<MpiWorld> world_;
};

}  // namespace

std::unique_ptr<Distributed> Distributed::join() {
  std::unique_ptr<MpiWorld> world = MpiWorld::join();
  if (!world) return nullptr;
  return std::make_unique<MpiDistributed>(std::move(world));
}
#else
std::unique_ptr<Distributed> Distributed::join() { return nullptr; }
#endif

}  // namespace kicker::cli
