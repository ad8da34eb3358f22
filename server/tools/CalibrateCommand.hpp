#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace scorpion::server::tools {

// `scorpion calibrate --dir DIR --board 9x6 --square 0.025 [--out FILE.yml] [--json]`: finds
// the chessboard in every PNG/JPEG of DIR, solves the camera and prints fx, fy, cx, cy, the
// distortion, the RMS and each view's error (the views without the board too), and stores the
// result as OpenCV YAML (default DIR/calibration.yml; put it at
// <calibration.dir>/<camera>.yml for scorpiond to publish it). Exit 0 on a solve, 3 when it
// cannot solve (too few views with the board), 2 on bad options. args[0] is "calibrate".
int calibrate_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace scorpion::server::tools
