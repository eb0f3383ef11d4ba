// kicker fit: the simulator fitted to a table's own recordings (kicker run
// --record, kicker virtual-table --record). Ball-only free rolls give the
// rolling deceleration (→ the table's rolling friction) and the camera's
// noise; commanded vs encoder trajectories give the slide drives' speed and
// acceleration limits and the rotary drives' speed; bounces off the side
// walls give their restitution (→ the walls' damping ratio); kicks of a
// still ball, timed on the encoders and on the camera, the camera's latency
// in cycles. The walls are fitted last, on the table with every other value
// fitted. With --games, the action games recorded on the table (their
// JSON outputs) give the contact parameters (ball–figure and ball–field
// friction, the figures' restitution, the rotary drives' torque scale):
// chosen, on top of the values fitted from the recordings, so that the games
// played in simulation reproduce the recorded rates (NLopt, derivative-free).
// Each value comes with its uncertainty and the data it came from; the
// result is an overlay of configs (--out) that every command takes with
// --overlay.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli_args.h"
#include "commands.h"
#include "progress.h"
#include "kicker/agents/calibration/action_fit.h"
#include "kicker/agents/calibration/ball_fit.h"
#include "kicker/agents/calibration/drive_fit.h"
#include "kicker/agents/calibration/fit_overlay.h"
#include "kicker/agents/calibration/latency_fit.h"
#include "kicker/agents/calibration/roll_reference.h"
#include "kicker/agents/calibration/wall_fit.h"
#include "kicker/agents/calibration/wall_reference.h"
#include "kicker/env/sim/sim_config.h"
#include "kicker/env/world/atomic_file.h"
#include "kicker/env/world/config_overlay.h"
#include "kicker/env/world/paths.h"

namespace kicker::cli {

namespace {

std::vector<std::string> list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string p; std::getline(in, p, ',');)
    if (!p.empty()) out.push_back(p);
  return out;
}

std::string pm(double v, double s, const char* unit) {
  char b[128];
  std::snprintf(b, sizeof b, "%.4g ± %.2g %s", v, s, unit);
  return b;
}

// the simulator config of `sim_file` with `fitted` on top of the active overlays
SimConfig with_fitted(const std::filesystem::path& sim_file, const std::vector<FittedParam>& fitted,
                      const std::filesystem::path& config_dir) {
  std::vector<ConfigOverlay> overlays = active_overlays();
  overlays.push_back(ConfigOverlay::parse(fit_overlay(fitted, config_dir).dump(), "the values fitted"));
  ScopedOverlays scope(std::move(overlays));
  return SimConfig::load(sim_file);
}

}  // namespace

int cmd_fit(int argc, char** argv) {
  CliArgs args("fit",
               "Fit the simulator to a table's recordings; write the fitted values as an overlay of configs\n"
               "(--out), with each value's uncertainty and the data it came from.\n"
               "PARAMS: rolling (rolling deceleration → table.json rolling friction), noise (camera noise →\n"
               "sim.json), slide (each slide drive's speed and acceleration), hinge (the rotary drives' speed),\n"
               "wall (side-wall restitution → table.json walls' damping ratio), latency (the camera's latency in\n"
               "cycles → sim.json). The calibration routine's recordings excite all of them (docs/calibration.md).\n"
               "contacts (with --games): the contact parameters of configs/calibration.json \"contacts\" matched to\n"
               "the action games' recorded rates, on top of the other values fitted.",
               {{"record", "DIR[,DIR...]", "recordings of kicker run --record / kicker virtual-table --record", ""},
                {"games", "DIR|FILE[,...]", "the action games recorded on the table: their JSON outputs (kicker run|virtual-table\n"
                                            "--game NAME --json, or kicker game --json), files or directories of *.json", ""},
                {"params", "LIST", "what to fit, comma-separated (contacts only with --games)",
                 "rolling,noise,slide,hinge,wall,latency,contacts"},
                {"out", "FILE", "the overlay written (atomically)", ""},
                {"sim", "FILE", "the simulator config the fit starts from", "configs/sim.json"},
                {"calibration", "FILE", "how recordings are cut into segments", "configs/calibration.json"},
                {"json", "", "print the fitted values as JSON", ""}});
  if (!args.parse(argc, argv)) {
    std::cout << args.help();
    return 0;
  }
  const std::vector<std::string> dirs = list(args.optional_str("record"));
  const std::vector<std::string> game_files = list(args.optional_str("games"));
  if (dirs.empty() && game_files.empty()) throw UsageError("kicker fit: --record DIR or --games DIR is required");
  const std::string out = args.optional_str("out");
  if (out.empty()) throw UsageError("kicker fit: --out FILE is required");
  bool rolling = false, noise = false, slide = false, hinge = false, wall = false, latency = false, contacts = false;
  const bool default_params = !args.has("params") || args.str("params") == "rolling,noise,slide,hinge,wall,latency,contacts";
  for (const std::string& p : list(args.str("params"))) {
    if (p == "rolling") rolling = true;
    else if (p == "noise") noise = true;
    else if (p == "slide") slide = true;
    else if (p == "hinge") hinge = true;
    else if (p == "wall") wall = true;
    else if (p == "latency") latency = true;
    else if (p == "contacts") contacts = true;
    else throw UsageError("kicker fit: unknown parameter '" + p + "' (rolling, noise, slide, hinge, wall, latency, contacts)");
  }
  // by default each fit its data: the recordings' without --record, the games' without --games
  if (default_params && dirs.empty()) rolling = noise = slide = hinge = wall = latency = false;
  if (default_params && game_files.empty()) contacts = false;
  if (contacts && game_files.empty()) throw UsageError("kicker fit: contacts needs --games (the action games' JSON outputs)");
  if ((rolling || noise || slide || hinge || wall || latency) && dirs.empty())
    throw UsageError("kicker fit: --record DIR is required for rolling, noise, slide, hinge, wall and latency");
  const std::filesystem::path sim_file = data_path(args.str("sim"));
  const SimConfig sim = SimConfig::load(sim_file);
  const CalibrationConfig calibration = CalibrationConfig::load(data_path(args.str("calibration")));
  std::vector<Recording> recs;
  std::size_t cycles = 0;
  for (const std::string& d : dirs) {
    recs.push_back(Recording::load(d));
    cycles += recs.back().cycles.size();
    if (recs.back().truncated_bytes)
      std::fprintf(stderr, "kicker fit: %s: an incomplete last record (%zu bytes) left out\n", d.c_str(),
                   recs.back().truncated_bytes);
  }
  if (!recs.empty())
    std::fprintf(stderr, "kicker fit: %zu recordings, %zu cycles (%.1f min)\n", recs.size(), cycles,
                 static_cast<double>(cycles) * sim.control_period / 60.0);

  std::vector<FittedParam> fitted;
  nlohmann::ordered_json report = nlohmann::ordered_json::object();
  std::vector<std::string> missing;
  const std::filesystem::path config_dir = sim_file.parent_path();
  const std::string table_name = "table.json";

  if (rolling || noise) {
    std::vector<RollWindow> windows;
    for (const Recording& r : recs) {
      std::vector<RollWindow> w = free_roll_windows(r, sim.table, calibration.ball);
      windows.insert(windows.end(), w.begin(), w.end());
    }
    const BallFit ball = fit_ball_rolls(windows, calibration.ball);
    if (rolling && ball.deceleration.ok()) {
      const double d_sim = simulated_roll_deceleration(sim, calibration);
      const double mu = sim.table.contacts.ball_field.friction[2];
      fitted.push_back({"rolling deceleration", table_name, "contacts.ball_field.friction", 2, false,
                        mu * ball.deceleration.value / d_sim, mu * ball.deceleration.sigma / d_sim, mu,
                        pm(ball.deceleration.value, ball.deceleration.sigma, "m/s²") + " (the defaults roll at " +
                            pm(d_sim, 0, "m/s²") + ")",
                        ball.deceleration.data});
    } else if (rolling) {
      missing.push_back("rolling deceleration: no free rolls in the recordings");
    }
    if (noise && ball.noise.ok()) {
      fitted.push_back({"camera noise", "sim.json", "camera.noise_sigma", -1, false, ball.noise.value, ball.noise.sigma,
                        sim.camera.noise_sigma, pm(1e3 * ball.noise.value, 1e3 * ball.noise.sigma, "mm"),
                        ball.noise.data});
    } else if (noise) {
      missing.push_back("camera noise: no free rolls in the recordings");
    }
  }
  if (slide || hinge) {
    const DriveFit drives = fit_drives(recs, sim.table, calibration);
    auto add = [&](const std::string& name, const std::string& key, const Estimate& e, double def, const char* unit) {
      if (!e.ok() || !std::isfinite(e.sigma)) {
        missing.push_back(name + ": " + (e.ok()             ? "not identified by the data (" + e.data + ")"
                                         : e.data.empty() ? std::string("no runs in the recordings")
                                                          : "not identified: " + e.data));
        return;
      }
      fitted.push_back({name, table_name, key, -1, false, e.value, e.sigma, def, pm(e.value, e.sigma, unit), e.data});
    };
    if (slide) {
      for (int r = 0; r < kRodsPerTeam; ++r) {
        const std::string rod = rod_role_name(static_cast<RodRole>(r));
        const RodTypeConfig& rt = sim.table.rods[static_cast<std::size_t>(r)];
        add(rod + " slide speed", "rods." + rod + ".slide_speed", drives.slide[static_cast<std::size_t>(r)].speed,
            rt.slide_speed, "m/s");
        add(rod + " slide acceleration", "rods." + rod + ".slide_accel", drives.slide[static_cast<std::size_t>(r)].accel,
            rt.slide_accel, "m/s²");
      }
    }
    if (hinge) add("hinge speed", "rotary.speed", drives.hinge.speed, sim.table.rotary.speed, "rad/s");
  }

  if (latency) {
    std::vector<KickTiming> kicks;
    for (const Recording& r : recs) {
      std::vector<KickTiming> k = kick_timings(r, sim.table, calibration.latency);
      kicks.insert(kicks.end(), k.begin(), k.end());
    }
    const LatencyFit l = fit_latency(kicks, sim.control_period, calibration.latency);
    if (l.cycles.ok()) {
      fitted.push_back({"camera latency", "sim.json", "camera.latency_cycles", -1, true, l.cycles.value, l.cycles.sigma,
                        static_cast<double>(sim.camera.latency_cycles),
                        pm(1e3 * l.seconds.value, 1e3 * l.seconds.sigma, "ms"), l.cycles.data});
    } else {
      missing.push_back("camera latency: " + std::to_string(l.kicks) + " kicks of a still ball, " +
                        std::to_string(calibration.latency.min_kicks) + " needed");
    }
  }

  nlohmann::ordered_json action_report;
  if (contacts) {
    std::vector<std::filesystem::path> paths(game_files.begin(), game_files.end());
    const std::vector<RecordedGame> recorded =
        games_in_order(load_recorded_games(paths), calibration.contacts.games);
    // the games played with every value fitted above in place
    const ActionGameSim games(config_dir, fitted, calibration.contacts.params);
    const int budget = calibration.contacts.max_evaluations + 1 + 2 * static_cast<int>(calibration.contacts.params.size());
    Progress bar("contact fit", budget, "evaluations");
    const ContactFit c = fit_contacts(games, recorded, calibration.contacts, [&](int done, double m, double best) {
      char note[96];
      std::snprintf(note, sizeof note, "mismatch %.3f, best %.3f", m, best);
      bar.set_note(note);
      bar.update(done);
    });
    bar.finish();
    char measured[160];
    std::snprintf(measured, sizeof measured, "the games' summed rate mismatch %.3f at the start, %.3f fitted",
                  c.mismatch_start, c.mismatch_fitted);
    for (std::size_t i = 0; i < calibration.contacts.params.size(); ++i) {
      const CalibrationConfig::ContactParam& p = calibration.contacts.params[i];
      const Estimate& e = c.values[i];
      std::string data = e.data + "; recorded:";
      for (const RecordedGame& g : recorded) data += " " + g.file;
      fitted.push_back({p.name, p.file, p.key, p.index, false, e.value, e.sigma, c.start[i], measured, data});
    }
    action_report = {{"games", calibration.contacts.games},
                     {"recorded", nlohmann::ordered_json::array()},
                     {"rates_start", c.rates_start},
                     {"rates_fitted", c.rates_fitted},
                     {"mismatch_start", c.mismatch_start},
                     {"mismatch_fitted", c.mismatch_fitted},
                     {"evaluations", c.evaluations},
                     {"stop", c.stop}};
    for (const RecordedGame& g : recorded) action_report["recorded"].push_back(g.rate());
    std::fprintf(stderr, "kicker fit: contacts: mismatch %.3f -> %.3f in %d evaluations (%s)\n", c.mismatch_start,
                 c.mismatch_fitted, c.evaluations, c.stop.c_str());
  }

  // the walls last, on the simulated table with every value fitted above (a
  // bounce's rebound depends on the field's friction, which the contacts fit)
  if (wall) {
    const SimConfig fitted_sim = with_fitted(sim_file, fitted, config_dir);
    std::vector<Bounce> bounces;
    for (const Recording& r : recs) {
      std::vector<Bounce> b = side_wall_bounces(camera_track(r, calibration.wall.up_tolerance), fitted_sim.table, calibration.wall, r.period);
      bounces.insert(bounces.end(), b.begin(), b.end());
    }
    const WallFit w = fit_wall_bounces(bounces, calibration.wall);
    const Estimate zeta = wall_damping_ratio(fitted_sim, calibration, w);
    if (zeta.ok()) {
      fitted.push_back({"wall restitution", table_name, "contacts.ball_wall.solref", 1, false, zeta.value, zeta.sigma,
                        sim.table.contacts.ball_wall.solref[1],
                        pm(w.restitution.value, w.restitution.sigma, "restitution") + " at " +
                            pm(w.normal_speed, 0, "m/s") + " (the walls' damping ratio, with the values fitted above)",
                        zeta.data});
    } else {
      missing.push_back("wall restitution: " + std::to_string(w.bounces) + " clean side-wall bounces (of " +
                        std::to_string(w.candidates) + "), " + std::to_string(calibration.wall.min_bounces) +
                        " needed" + (w.restitution.ok() ? "; no damping ratio reproduces it" : ""));
    }
  }
  nlohmann::ordered_json overlay = fit_overlay(fitted, config_dir);
  if (contacts) overlay["_action_games"] = action_report;  // a note: the rates behind the contact values
  write_file_atomic(out, overlay.dump(2) + "\n");
  if (args.flag("json")) {
    nlohmann::ordered_json j = {{"overlay", out}, {"fitted", overlay["_fit"]}, {"not_fitted", missing}};
    if (contacts) j["action_games"] = action_report;
    std::cout << j.dump(2) << "\n";
  } else {
    for (const FittedParam& p : fitted)
      std::printf("%-28s %-14s %s %s%s = %.6g ± %.2g (default %.6g); %s\n", p.name.c_str(), p.measured.c_str(),
                  p.file.c_str(), p.key.c_str(), p.index >= 0 ? ("[" + std::to_string(p.index) + "]").c_str() : "",
                  p.value, p.sigma, p.default_value, p.data.c_str());
    for (const std::string& m : missing) std::printf("not fitted: %s\n", m.c_str());
    if (contacts) {
      std::printf("action games (rate recorded / at the start / fitted):\n");
      for (std::size_t k = 0; k < calibration.contacts.games.size(); ++k)
        std::printf("  %-16s %.3f / %.3f / %.3f\n", calibration.contacts.games[k].c_str(),
                    action_report["recorded"][k].get<double>(), action_report["rates_start"][k].get<double>(),
                    action_report["rates_fitted"][k].get<double>());
      std::printf("  summed mismatch %.3f -> %.3f\n", action_report["mismatch_start"].get<double>(),
                  action_report["mismatch_fitted"].get<double>());
    }
    std::printf("wrote %s\n", out.c_str());
  }
  return 0;
}

}  // namespace kicker::cli
