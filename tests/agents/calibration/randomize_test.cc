// kicker train --randomize: the fit's overlay says each value's σ; every
// draw moves each value by at most the cut, differs from draw to draw, is
// the same for the same seed, and is an overlay the configs accept. Drawn
// across tables, a value's σ also holds its distance from the default.
#include "kicker/agents/calibration/randomize.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "kicker/agents/calibration/calibration_config.h"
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
  const std::vector<RandomizedParam> params = randomized_params(fit, RandomizeAcross::Fit);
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
  const std::vector<RandomizedParam> params = randomized_params(fit, RandomizeAcross::Fit);
  std::mt19937_64 a(9), b(9);
  EXPECT_EQ(draw_overlay(fit, params, a, 2.0, 0.1).json(), draw_overlay(fit, params, b, 2.0, 0.1).json());
}

TEST(Randomize, AnOverlayWithoutFitNotesIsRefusedNamingIt) {
  const ConfigOverlay plain = ConfigOverlay::parse(R"({"sim.json": {"camera": {"latency_cycles": 2}}})", "plain.json");
  try {
    randomized_params(plain, RandomizeAcross::Fit);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("plain.json: key '_fit'"), std::string::npos) << e.what();
  }
  const ConfigOverlay bad = ConfigOverlay::parse(
      R"({"sim.json": {"camera": {"noise_sigma": 0.002}}, "_fit": {"sim.json": {"camera.noise": {"value": 1, "sigma": 0.1}}}})",
      "bad.json");
  try {
    randomized_params(bad, RandomizeAcross::Fit);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("camera.noise"), std::string::npos) << e.what();
  }
}

TEST(Randomize, AcrossTablesEachSigmaAlsoHoldsTheFittedValuesDistanceFromItsDefault) {
  const ConfigOverlay fit = fitted_overlay();
  const std::vector<RandomizedParam> params = randomized_params(fit, RandomizeAcross::Tables);
  ASSERT_EQ(params.size(), 2u);
  // rolling deceleration 0.0004 ± 0.00002 fitted from 0.0003; the defender's 3.1 ± 0.1 from 3.8
  EXPECT_NEAR(params[0].sigma, std::hypot(0.00002, 0.0001), 1e-12);
  EXPECT_NEAR(params[1].sigma, std::hypot(0.1, 0.7), 1e-12);
  std::mt19937_64 rng(5);
  double lo = 1e9, hi = -1e9;
  for (int k = 0; k < 40; ++k) {
    ScopedOverlays scope({draw_overlay(fit, params, rng, 2.0, 0.1)});
    const double a = TableConfig::load(data_path("configs/table.json")).rods[static_cast<int>(RodRole::Defender)].slide_accel;
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  EXPECT_LT(lo, 3.1 - 0.3);  // far wider than the fit's ±0.2 cut
  EXPECT_GT(hi, 3.1 + 0.3);
}

TEST(Randomize, AcrossTablesANoteWithoutItsDefaultIsRefusedNamingIt) {
  const ConfigOverlay bare = ConfigOverlay::parse(
      R"({"sim.json": {"camera": {"latency_cycles": 2}}, "_fit": {"sim.json": {"camera.latency_cycles": {"value": 2, "sigma": 0.01}}}})",
      "bare.json");
  EXPECT_EQ(randomized_params(bare, RandomizeAcross::Fit).size(), 1u);
  try {
    randomized_params(bare, RandomizeAcross::Tables);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bare.json: key '_fit.sim.json.camera.latency_cycles'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("default"), std::string::npos) << e.what();
  }
}

TEST(Randomize, ADrawTheConfigsRefuseIsDrawnAgainUntilOneIsAccepted) {
  const ConfigOverlay fit = fitted_overlay();
  const std::vector<RandomizedParam> params = randomized_params(fit, RandomizeAcross::Tables);
  std::mt19937_64 rng(3);
  int tried = 0;
  double taken = 0;
  // a table accepting only defender accelerations above the fitted 3.1: about every second draw
  draw_accepted(fit, params, rng, 2.0, 0.1, 100, [&](const ConfigOverlay& drawn) {
    ++tried;
    ScopedOverlays scope({drawn});
    const double a = TableConfig::load(data_path("configs/table.json")).rods[static_cast<int>(RodRole::Defender)].slide_accel;
    if (a <= 3.1) throw ConfigError("table.json: key 'rods.defender.slide_accel': refused");
    taken = a;
  });
  EXPECT_GT(taken, 3.1);
  EXPECT_GE(tried, 1);
  // a table the configs never accept: the last refusal, after the attempts
  tried = 0;
  try {
    draw_accepted(fit, params, rng, 2.0, 0.1, 7, [&](const ConfigOverlay&) {
      ++tried;
      throw ConfigError("table.json: key 'rotary.torque_scale': out of range");
    });
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(tried, 7);
    EXPECT_NE(std::string(e.what()).find("rotary.torque_scale"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("7 tables"), std::string::npos) << e.what();
  }
}

TEST(Randomize, TheCalibrationConfigSaysHowWideAndRefusesAnythingElse) {
  EXPECT_EQ(parse_randomize_across("fit"), RandomizeAcross::Fit);
  EXPECT_EQ(parse_randomize_across("tables"), RandomizeAcross::Tables);
  EXPECT_THROW(parse_randomize_across("both"), std::invalid_argument);
  EXPECT_EQ(CalibrationConfig::load(data_path("configs/calibration.json")).randomize.across, RandomizeAcross::Tables);
  ScopedOverlays scope({ConfigOverlay::parse(R"({"calibration.json": {"randomize": {"across": "both"}}})", "o.json")});
  try {
    CalibrationConfig::load(data_path("configs/calibration.json"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("across"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("both"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kicker
