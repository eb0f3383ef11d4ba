// kicker calibrate: the camera-to-table homography from frames of the
// ball laid on known marks (hardware/camera/calibrate.h explains the options).
#include "commands.h"
#include "kicker/hardware/camera/calibrate.h"

namespace kicker::cli {

int cmd_calibrate(int argc, char** argv) { return kicker::calibrate_main(argc, argv); }

}  // namespace kicker::cli
