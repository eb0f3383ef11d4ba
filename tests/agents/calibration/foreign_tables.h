// The foreign tables of the recovery tests: physics the tests choose — a
// stickier cloth, deader side walls (a higher contact damping ratio),
// slower slide drives, slower rotary drives, a camera a cycle later — that
// neither the robot's configs nor the fit's defaults know.
#pragma once

#include <nlohmann/json.hpp>

namespace kicker::test {

inline const nlohmann::json kForeignTable = {
    {"table.json",
     {{"contacts",
       {{"ball_field", {{"friction", {0.2, 0.005, 0.00042}}}},
        {"ball_wall", {{"solref", {0.01, 0.3}}}}}},
      {"rods",
       {{"goalkeeper", {{"slide_speed", 0.88}, {"slide_accel", 3.4}}},
        {"defender", {{"slide_speed", 0.76}, {"slide_accel", 3.1}}},
        {"midfield", {{"slide_speed", 0.58}, {"slide_accel", 2.9}}},
        {"attacker", {{"slide_speed", 0.72}, {"slide_accel", 3.0}}}}},
      {"rotary", {{"speed", 75.0}}}}},
    {"sim.json", {{"camera", {{"latency_cycles", 2}}}}}};

}  // namespace kicker::test
