// kicker_consumer: uses an installed Kicker through kicker::env.
//   kicker_consumer <prefix>/share/kicker/configs/rod_env.json
// reset, 50 steps with zero actions, one rendered image; prints OK.
#include <cstddef>
#include <cstdio>
#include <exception>
#include <vector>

#include <kicker/env/gym/rod_env.h>

namespace {

int fail(const char* what) {
  std::fprintf(stderr, "kicker_consumer: %s\n", what);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return fail("usage: kicker_consumer <path to rod_env.json>");
  try {
    kicker::RodEnv env(kicker::RodEnvConfig::load(argv[1]));
    const auto n_obs = static_cast<std::size_t>(env.observation_space().shape[0]);
    const auto n_action = static_cast<std::size_t>(env.action_space().shape[0]);

    auto [obs, info] = env.reset(42);
    if (obs.size() != n_obs) return fail("reset: observation size differs from observation_space().shape[0]");

    std::vector<double> action(n_action, 0.0);
    double sim_time = info.sim_time;
    for (int i = 0; i < 50; ++i) {
      kicker::StepResult r = env.step(action);
      obs = r.observation;
      sim_time = r.info.sim_time;
      if (obs.size() != n_obs) return fail("step: observation size differs from observation_space().shape[0]");
    }

    kicker::Image image = env.render();
    if (image.width <= 0 || image.height <= 0 || image.rgb.empty()) return fail("render: empty image");
    if (image.rgb.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3)
      return fail("render: image size is not width x height x 3");

    std::printf("obs %zu, action %zu, t = %.3f s, image %dx%d\n", obs.size(), n_action, sim_time, image.width,
                image.height);
    std::printf("OK\n");
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
