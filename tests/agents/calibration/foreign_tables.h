// The foreign tables of the recovery tests: physics the tests choose — a
// stickier cloth (rolling and sliding), deader side walls (a higher contact
// damping ratio), grippier and bouncier figures (ball–figure friction up, their
// damping ratio down), slower slide drives, slower and weaker rotary drives
// (a torque scale below 1), a camera a cycle later — that neither the
// robot's configs nor the fit's defaults know. kForeignContacts is the part
// the action-level fit takes (configs/calibration.json "contacts"),
// kForeignTrajectories the rest (what the recordings' fits take).
#pragma once

#include <nlohmann/json.hpp>

namespace kicker::test {

inline const nlohmann::json kForeignTable = {
    {"table.json",
     {{"contacts",
       {{"ball_field", {{"friction", {0.28, 0.005, 0.00042}}}},
        {"ball_figure", {{"friction", {0.45, 0.005, 0.0001}}, {"solref", {0.004, 0.5}}}},
        {"ball_wall", {{"solref", {0.01, 0.3}}}}}},
      {"rods",
       {{"goalkeeper", {{"slide_speed", 0.88}, {"slide_accel", 3.4}}},
        {"defender", {{"slide_speed", 0.76}, {"slide_accel", 3.1}}},
        {"midfield", {{"slide_speed", 0.58}, {"slide_accel", 2.9}}},
        {"attacker", {{"slide_speed", 0.72}, {"slide_accel", 3.0}}}}},
      {"rotary", {{"speed", 75.0}, {"torque_scale", 0.7}}}}},
    {"sim.json", {{"camera", {{"latency_cycles", 2}}}}}};

// the foreign table's values the action-level fit takes, by its params'
// names (configs/calibration.json "contacts.params")
inline const nlohmann::json kForeignContacts = {{"ball-figure friction", 0.45},
                                                {"ball-field friction", 0.28},
                                                {"ball-figure restitution", 0.5},
                                                {"torque scale", 0.7}};

// the foreign table without them: the field's sliding friction, the
// figures' contacts and the torque scale at their defaults
inline const nlohmann::json kForeignTrajectories = [] {
  nlohmann::json t = kForeignTable;
  t["table.json"]["contacts"]["ball_field"]["friction"][0] = 0.2;
  t["table.json"]["contacts"].erase("ball_figure");
  t["table.json"]["rotary"].erase("torque_scale");
  return t;
}();

}  // namespace kicker::test
