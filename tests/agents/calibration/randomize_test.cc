// kicker train --randomize: the fit's overlay says each value's σ; every
// draw moves each value by at most the cut, differs from draw to draw, is
// the same for the same seed, and is an overlay the configs accept.
#include "kicker/agents/calibration/randomize.h"

#include <cmath>

#include <gtest/gtest.h>

#include "kicker/agents/calibration/fit_overlay.h"
#include "kicker/env/world/config_error.h"
#include "kicker/env/world/paths.h"
#include "kicker/env/world/table_config.h"

namespace kicker {
namespace {

ConfigOverlay fitted_overlay() {
  std::vector<FittedParam> params = {
      {"rolling deceleration", "table.json", "contacts.ball_field.friction", 2, false, 0.0004, 0.00002, 0.0003, "", ""},
      {"defender slide acceleration", "table.json", "rods.defender.slide_accel", -1, false, 3.1, 0.1, 3.8, "", ""}};
  return ConfigOverlay::parse(fit_overlay(params, data_path("configs")).dump(), "fit.json");
}

TEST(Randomize, EachDrawStaysWithinTheCutAndDiffers) {
  const ConfigOverlay fit = fitted_overlay();
  const std::vector<RandomizedParam> params = randomized_params(fit);
  ASSERT_EQ(params.size(), 2u);
  std::mt19937_64 rng(5);
  std::vector<double> accels;
  for (int k = 0; k < 20; ++k) {
    ScopedOverlays scope({draw_overlay(fit, params, rng, 2.0, 0.1)});
    const TableConfig t = TableConfig::load(data_path("configs/table.json"));
    const double a = t.rods[static_cast<int>(RodRole::Defender)].slide_accel;
    EXPECT_LE(std::abs(a - 3.1), 2.0 * 0.1 + 1e-12);
    EXPECT_LE(std::abs(t.contacts.ball_field.friction[2] - 0.0004), 2.0 * 0.00002 + 1e-12);
    accels.push_back(a);
  }
  std::sort(accels.begin(), accels.end());
  EXPECT_GT(accels.back() - accels.front(), 0.1);  // the draws spread
}

TEST(Randomize, TheSameSeedDrawsTheSameTables) {
  const ConfigOverlay fit = fitted_overlay();
  const std::vector<RandomizedParam> params = randomized_params(fit);
  std::mt19937_64 a(9), b(9);
  EXPECT_EQ(draw_overlay(fit, params, a, 2.0, 0.1).json(), draw_overlay(fit, params, b, 2.0, 0.1).json());
}

TEST(Randomize, AnOverlayWithoutFitNotesIsRefusedNamingIt) {
  const ConfigOverlay plain = ConfigOverlay::parse(R"({"sim.json": {"camera": {"latency_cycles": 2}}})", "plain.json");
  try {
    randomized_params(plain);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("plain.json: key '_fit'"), std::string::npos) << e.what();
  }
  const ConfigOverlay bad = ConfigOverlay::parse(
      R"({"sim.json": {"camera": {"noise_sigma": 0.002}}, "_fit": {"sim.json": {"camera.noise": {"value": 1, "sigma": 0.1}}}})",
      "bad.json");
  try {
    randomized_params(bad);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("camera.noise"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kicker
