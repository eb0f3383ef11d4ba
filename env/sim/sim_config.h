// SimConfig: the simulated table (configs/sim.json): which model and table
// geometry, the control period, and the sensor model of SPEC §2.
#pragma once

#include <filesystem>

#include "kicker/env/world/table_config.h"

namespace kicker {

struct SimConfig {
  std::filesystem::path model_file;  // MJCF (assets/table.xml)
  TableConfig table;
  double control_period = 0.02;      // s; an integer multiple of the physics timestep
  struct Camera {
    double noise_sigma;        // m, Gaussian per axis
    int latency_cycles;        // ≥ 0 cycles between the world and the frame read
    double drop_probability;   // per frame
  } camera{};
  struct Encoders {
    double slide_noise, angle_noise;  // m, rad (Gaussian)
  } encoders{};
  struct OutOfPlay {
    double margin, min_z, max_z;  // m
  } out_of_play{};

  int substeps() const;  // physics steps per control cycle
  static SimConfig load(const std::filesystem::path& file);
};

// the MJCF model generated from `table`, written once into the system's
// temporary folder and named by its content; returns its path
std::filesystem::path generated_model_file(const TableConfig& table);

}  // namespace kicker
